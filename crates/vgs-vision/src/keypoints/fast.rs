//! FAST-9 segment test (Rosten & Drummond): a pixel is a corner when 9 contiguous pixels of the
//! 16 on a radius-3 Bresenham circle are all brighter than `centre + t` or all darker than
//! `centre − t`.
//!
//! Implementation (measured, see `benches/keypoints.rs`): one row at a time, 16 branch-free passes
//! over row slices build per-pixel 16-bit "brighter" / "darker" masks — the compiler vectorises
//! them — and a run of 9 set bits is found with 8 shift-and-steps. A scalar early-exit version
//! (compass pre-test, then the 16 pixels) was 4× slower on textured frames: most pixels pass the
//! pre-test, and its branches mispredict. The corner score used for the optional 3×3 suppression
//! is the sum of `|p − centre| − t` over the arc's pixels (Rosten's SAD score).

use image::GrayImage;

/// The 16 circle offsets `(dx, dy)`, clockwise from the top.
pub const CIRCLE: [(i32, i32); 16] = [
    (0, -3),
    (1, -3),
    (2, -2),
    (3, -1),
    (3, 0),
    (3, 1),
    (2, 2),
    (1, 3),
    (0, 3),
    (-1, 3),
    (-2, 2),
    (-3, 1),
    (-3, 0),
    (-3, -1),
    (-2, -2),
    (-1, -3),
];

/// A pixel that passed the segment test.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FastCorner {
    /// Column of the pixel.
    pub x: u32,
    /// Row of the pixel.
    pub y: u32,
    /// Sum of absolute differences beyond the threshold (≥ 1).
    pub score: u16,
}

/// Row buffers of the vectorised segment test.
#[derive(Debug, Default)]
struct RowMasks {
    high: Vec<u8>,
    low: Vec<u8>,
    /// Bits 0–7 / 8–15 of the "brighter" masks, one byte per pixel (16 SIMD lanes, not 8).
    bright_low: Vec<u8>,
    bright_high: Vec<u8>,
    dark_low: Vec<u8>,
    dark_high: Vec<u8>,
    /// Full 16-bit masks, assembled from the halves.
    bright: Vec<u16>,
    dark: Vec<u16>,
    /// 1 where the pixel is a corner (either polarity).
    corner: Vec<u8>,
}

impl RowMasks {
    /// Fills the masks and corner flags for the pixels `first .. width − first` of row `y`.
    ///
    /// Bit `k` of `bright[i]` / `dark[i]` is set when circle pixel `k` is brighter than
    /// `centre + t` / darker than `centre − t`. Every loop runs over equal-length slices without
    /// branches, so it vectorises; saturating arithmetic is exact (nothing is brighter than 255
    /// or darker than 0).
    fn compute(&mut self, pixels: &[u8], width: usize, y: usize, first: usize, threshold: u8) {
        let count = width - 2 * first;
        let row = &pixels[y * width + first..y * width + first + count];
        self.high.clear();
        self.high.extend(row.iter().map(|&c| c.saturating_add(threshold)));
        self.low.clear();
        self.low.extend(row.iter().map(|&c| c.saturating_sub(threshold)));
        for half in [&mut self.bright_low, &mut self.bright_high, &mut self.dark_low, &mut self.dark_high] {
            half.clear();
            half.resize(count, 0);
        }
        for (k, &(dx, dy)) in CIRCLE.iter().enumerate() {
            let start = ((y as i64 + dy as i64) * width as i64 + first as i64 + dx as i64) as usize;
            let ring = &pixels[start..start + count];
            let (bright, dark, bit) = if k < 8 {
                (&mut self.bright_low, &mut self.dark_low, k)
            } else {
                (&mut self.bright_high, &mut self.dark_high, k - 8)
            };
            // A constant flag and-ed with an all-ones/all-zeros byte: no per-lane shifts.
            let flag = 1u8 << bit;
            let inputs = ring.iter().zip(&self.high).zip(&self.low);
            for (((&value, &high), &low), (bright, dark)) in inputs.zip(bright.iter_mut().zip(dark.iter_mut())) {
                *bright |= flag & ((value > high) as u8).wrapping_neg();
                *dark |= flag & ((value < low) as u8).wrapping_neg();
            }
        }
        self.bright.clear();
        let bright_halves = self.bright_low.iter().zip(&self.bright_high);
        self.bright.extend(bright_halves.map(|(&low, &high)| low as u16 | (high as u16) << 8));
        self.dark.clear();
        let dark_halves = self.dark_low.iter().zip(&self.dark_high);
        self.dark.extend(dark_halves.map(|(&low, &high)| low as u16 | (high as u16) << 8));
        self.corner.clear();
        let masks = self.bright.iter().zip(&self.dark);
        self.corner.extend(masks.map(|(&b, &d)| (has_run_of_nine_u16(b) | has_run_of_nine_u16(d)) as u8));
    }
}

/// Rotates a 16-bit circular mask right by `s` bits.
#[inline(always)]
fn rotate_right(mask: u16, s: u32) -> u16 {
    mask.rotate_right(s)
}

/// Run-of-9 test on a circular 16-bit mask by doubling: runs of 2, 4, 8, then 8 + 1 more.
#[inline(always)]
fn has_run_of_nine_u16(mask: u16) -> bool {
    let runs_2 = mask & rotate_right(mask, 1);
    let runs_4 = runs_2 & rotate_right(runs_2, 2);
    let runs_8 = runs_4 & rotate_right(runs_4, 4);
    runs_8 & rotate_right(mask, 8) != 0
}

/// All FAST-9 corners at least `border` (≥ 3) pixels from the image edge, in raster order.
///
/// `scores` is scratch space (one `u16` per pixel) reused between calls; with `nonmax_3x3` a
/// corner is kept only if no 8-neighbour scores higher (ties keep the first in raster order).
pub fn detect_fast9(
    gray: &GrayImage,
    threshold: u8,
    border: u32,
    nonmax_3x3: bool,
    scores: &mut Vec<u16>,
    corners: &mut Vec<FastCorner>,
) {
    corners.clear();
    let (width, height) = (gray.width() as usize, gray.height() as usize);
    let border = border.max(3) as usize;
    if width <= 2 * border || height <= 2 * border {
        return;
    }
    let pixels = gray.as_raw();
    let offsets: [isize; 16] = CIRCLE.map(|(dx, dy)| dy as isize * width as isize + dx as isize);
    let t = threshold as i32;
    if nonmax_3x3 {
        scores.clear();
        scores.resize(width * height, 0);
    }
    let mut masks = RowMasks::default();
    for y in border..height - border {
        masks.compute(pixels, width, y, border, threshold);
        // Skip eight flags at a time: corners are a few percent of the pixels.
        let flagged = masks.corner.chunks(8).enumerate().flat_map(|(chunk, flags)| {
            let any = flags.iter().fold(0u8, |acc, &f| acc | f) != 0;
            let positions = flags.iter().enumerate().filter(|&(_, &f)| f != 0);
            positions.map(move |(j, _)| chunk * 8 + j).take(if any { 8 } else { 0 })
        });
        for i in flagged {
            let (bright, dark) = (masks.bright[i], masks.dark[i]);
            let is_bright = has_run_of_nine_u16(bright);
            let x = border + i;
            let centre_index = y * width + x;
            let centre = pixels[centre_index] as i32;
            // Rosten's score: summed excess over the threshold of the arc's polarity.
            let (mask, sign) = if is_bright { (bright, 1) } else { (dark, -1) };
            let mut score = 0i32;
            for (k, offset) in offsets.iter().enumerate() {
                if mask & (1 << k) != 0 {
                    let value = pixels[(centre_index as isize + offset) as usize] as i32;
                    score += sign * (value - centre) - t;
                }
            }
            let score = score.clamp(1, u16::MAX as i32) as u16;
            if nonmax_3x3 {
                scores[centre_index] = score;
            }
            corners.push(FastCorner { x: x as u32, y: y as u32, score });
        }
    }
    if nonmax_3x3 {
        corners.retain(|c| is_local_max_3x3(scores, width, c));
    }
}

fn is_local_max_3x3(scores: &[u16], width: usize, corner: &FastCorner) -> bool {
    let index = corner.y as usize * width + corner.x as usize;
    let score = corner.score;
    let before = [index - width - 1, index - width, index - width + 1, index - 1];
    let after = [index + 1, index + width - 1, index + width, index + width + 1];
    before.iter().all(|&i| scores[i] < score) && after.iter().all(|&i| scores[i] <= score)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference run test: shift-and over the mask doubled to 32 bits.
    #[inline]
    fn has_run_of_nine(mask: u32) -> bool {
        let mut run = mask | (mask << 16);
        for _ in 0..8 {
            run &= run >> 1;
        }
        run != 0
    }

    #[test]
    fn both_run_tests_agree_on_every_mask() {
        for mask in 0..=u16::MAX {
            assert_eq!(has_run_of_nine(mask as u32), has_run_of_nine_u16(mask), "{mask:#06x}");
        }
    }

    #[test]
    fn runs_of_nine_wrap_around() {
        assert!(has_run_of_nine(0x01FF));
        assert!(!has_run_of_nine(0x00FF));
        // Bits 12..15 and 0..4: nine bits across the wrap.
        assert!(has_run_of_nine(0xF01F));
        assert!(!has_run_of_nine(0xF00F));
    }

    /// The textbook segment test, pixel by pixel.
    fn reference_fast9(gray: &GrayImage, threshold: u8, border: u32) -> Vec<(u32, u32)> {
        let mut corners = Vec::new();
        for y in border..gray.height() - border {
            for x in border..gray.width() - border {
                let centre = gray.get_pixel(x, y).0[0] as i32;
                let (mut bright, mut dark) = (0u32, 0u32);
                for (k, (dx, dy)) in CIRCLE.iter().enumerate() {
                    let v = gray.get_pixel((x as i32 + dx) as u32, (y as i32 + dy) as u32).0[0] as i32;
                    bright |= ((v > centre + threshold as i32) as u32) << k;
                    dark |= ((v < centre - threshold as i32) as u32) << k;
                }
                if has_run_of_nine(bright) || has_run_of_nine(dark) {
                    corners.push((x, y));
                }
            }
        }
        corners
    }

    #[test]
    fn vectorised_test_matches_the_reference_on_noise() {
        let mut state = 12345u32;
        let gray = GrayImage::from_fn(97, 61, |_, _| {
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            image::Luma([(state >> 24) as u8])
        });
        for threshold in [0u8, 10, 40, 250] {
            let (mut scores, mut corners) = (Vec::new(), Vec::new());
            detect_fast9(&gray, threshold, 4, false, &mut scores, &mut corners);
            let found: Vec<(u32, u32)> = corners.iter().map(|c| (c.x, c.y)).collect();
            assert_eq!(found, reference_fast9(&gray, threshold, 4), "threshold {threshold}");
        }
    }

    #[test]
    fn a_bright_dot_is_a_corner_and_flat_is_not() {
        let mut gray = GrayImage::new(20, 20);
        gray.put_pixel(10, 10, image::Luma([200]));
        let (mut scores, mut corners) = (Vec::new(), Vec::new());
        detect_fast9(&gray, 20, 3, true, &mut scores, &mut corners);
        assert_eq!(corners.len(), 1);
        assert_eq!((corners[0].x, corners[0].y), (10, 10));
        let flat = GrayImage::from_pixel(20, 20, image::Luma([90]));
        detect_fast9(&flat, 20, 3, false, &mut scores, &mut corners);
        assert!(corners.is_empty());
    }
}

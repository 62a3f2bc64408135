//! FAST-9 segment test (Rosten & Drummond): a pixel is a corner when 9 contiguous pixels of the
//! 16 on a radius-3 Bresenham circle are all brighter than `centre + t` or all darker than
//! `centre − t`.
//!
//! Implementation: a 2-of-4 compass test (pixels 0, 4, 8, 12: any arc of 9 covers two adjacent
//! compass pixels) rejects most pixels with 4 loads; survivors build 16-bit "brighter" /
//! "darker" masks whose 9-runs are found with shifts. The corner score used for the optional 3×3
//! suppression is the sum of `|p − centre| − t` over the pixels that passed (Rosten's SAD score).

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

/// Whether a circular 16-bit mask holds a run of at least 9 set bits.
#[inline]
fn has_run_of_nine(mask: u32) -> bool {
    let mut run = mask | (mask << 16);
    for _ in 0..8 {
        run &= run >> 1;
    }
    run != 0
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
    let t = threshold as i16;
    if nonmax_3x3 {
        scores.clear();
        scores.resize(width * height, 0);
    }
    for y in border..height - border {
        let row_start = y * width;
        for x in border..width - border {
            let centre_index = row_start + x;
            let centre = pixels[centre_index] as i16;
            let at = |k: usize| pixels[(centre_index as isize + offsets[k]) as usize] as i16;
            let (high, low) = (centre + t, centre - t);
            let compass = [at(0), at(4), at(8), at(12)];
            let mut bright = 0u8;
            let mut dark = 0u8;
            for (bit, &value) in compass.iter().enumerate() {
                bright |= ((value > high) as u8) << bit;
                dark |= ((value < low) as u8) << bit;
            }
            // Adjacent compass pairs (0,4), (4,8), (8,12), (12,0) as bit pairs of a 4-bit ring.
            let adjacent = |m: u8| (m & ((m << 1) | (m >> 3))) & 0xF != 0;
            if !adjacent(bright) && !adjacent(dark) {
                continue;
            }
            let mut bright_mask = 0u32;
            let mut dark_mask = 0u32;
            let mut bright_sum = 0u32;
            let mut dark_sum = 0u32;
            for k in 0..16 {
                let value = at(k);
                if value > high {
                    bright_mask |= 1 << k;
                    bright_sum += (value - high) as u32;
                } else if value < low {
                    dark_mask |= 1 << k;
                    dark_sum += (low - value) as u32;
                }
            }
            let score = if has_run_of_nine(bright_mask) {
                bright_sum
            } else if has_run_of_nine(dark_mask) {
                dark_sum
            } else {
                continue;
            };
            let score = score.clamp(1, u16::MAX as u32) as u16;
            if nonmax_3x3 {
                scores[centre_index] = score;
            }
            corners.push(FastCorner {
                x: x as u32,
                y: y as u32,
                score,
            });
        }
    }
    if nonmax_3x3 {
        corners.retain(|c| is_local_max_3x3(scores, width, c));
    }
}

fn is_local_max_3x3(scores: &[u16], width: usize, corner: &FastCorner) -> bool {
    let index = corner.y as usize * width + corner.x as usize;
    let score = corner.score;
    let before = [
        index - width - 1,
        index - width,
        index - width + 1,
        index - 1,
    ];
    let after = [
        index + 1,
        index + width - 1,
        index + width,
        index + width + 1,
    ];
    before.iter().all(|&i| scores[i] < score) && after.iter().all(|&i| scores[i] <= score)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_of_nine_wrap_around() {
        assert!(has_run_of_nine(0x01FF));
        assert!(!has_run_of_nine(0x00FF));
        // Bits 12..15 and 0..4: nine bits across the wrap.
        assert!(has_run_of_nine(0xF01F));
        assert!(!has_run_of_nine(0xF00F));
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

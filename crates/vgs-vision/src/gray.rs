//! Grey-level conversion and image gradients shared by the detectors, descriptors and tracker.
//!
//! Decisions: luma is BT.601 in 8-bit fixed point, `(77 R + 150 G + 29 B + 128) >> 8` (what
//! OpenCV and most JPEG code use; exact enough and ≈ 10× faster than floats). Gradients are the
//! 3×3 Sobel operator in `i16` (raw, i.e. 8× the per-pixel derivative); the one-pixel border of
//! a gradient image is zero.

use image::{GrayImage, RgbImage};

/// The BT.601 luma of an RGB image.
pub fn to_gray(rgb: &RgbImage) -> GrayImage {
    let (width, height) = rgb.dimensions();
    let mut gray = Vec::with_capacity(width as usize * height as usize);
    // u32 arithmetic measured faster than u16 (≈ 0.2 vs 0.3 ms at 640×480).
    gray.extend(rgb.as_raw().chunks_exact(3).map(|px| {
        let luma = 77 * px[0] as u32 + 150 * px[1] as u32 + 29 * px[2] as u32 + 128;
        (luma >> 8) as u8
    }));
    // The buffer has exactly width × height bytes, so `from_raw` cannot fail.
    GrayImage::from_raw(width, height, gray).unwrap_or_else(|| GrayImage::new(width, height))
}

/// The two opponent-colour channels of an RGB image, each offset to mid-grey and scaled into
/// `u8`: red–green `O1 = (R − G) / 2 + 128` and yellow–blue `O2 = (R + G − 2B) / 4 + 128`
/// (rounded, clamped to 0–255).
///
/// With the luma they span RGB, so together they see every colour edge; alone they see the
/// edges luma misses, two surfaces of the same brightness and different hue (a shaded label
/// against wood: luma 106 against 108, `O2` 128 against 159). The colour keypoint detector
/// ([`crate::DetectorConfig::colour`]) runs FAST on all three and sums their structure tensors.
pub fn to_opponent(rgb: &RgbImage) -> [GrayImage; 2] {
    let (width, height) = rgb.dimensions();
    let pixels = rgb.as_raw().chunks_exact(3);
    let red_green: Vec<u8> =
        pixels.clone().map(|px| ((px[0] as i32 - px[1] as i32 + 257) >> 1).clamp(0, 255) as u8).collect();
    let yellow_blue: Vec<u8> =
        pixels.map(|px| ((px[0] as i32 + px[1] as i32 - 2 * px[2] as i32 + 514) >> 2).clamp(0, 255) as u8).collect();
    // Each buffer has exactly width × height bytes, so `from_raw` cannot fail.
    let image = |raw: Vec<u8>| GrayImage::from_raw(width, height, raw).unwrap_or_else(|| GrayImage::new(width, height));
    [image(red_green), image(yellow_blue)]
}

/// Sobel gradients of a grey image, row-major, same size as the image.
#[derive(Debug, Clone, Default)]
pub struct Gradients {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Horizontal Sobel response (positive where intensity grows to the right).
    pub gx: Vec<i16>,
    /// Vertical Sobel response (positive where intensity grows downwards).
    pub gy: Vec<i16>,
}

/// Scale that turns a raw Sobel value into a per-pixel derivative on a [0, 1] intensity scale.
pub const SOBEL_TO_UNIT_DERIVATIVE: f32 = 1.0 / (8.0 * 255.0);

impl Gradients {
    /// Computes the Sobel gradients of `gray`, reusing this value's buffers.
    pub fn compute_into(&mut self, gray: &GrayImage) {
        let (width, height) = (gray.width() as usize, gray.height() as usize);
        self.width = width;
        self.height = height;
        self.gx.clear();
        self.gx.resize(width * height, 0);
        self.gy.clear();
        self.gy.resize(width * height, 0);
        if width < 3 || height < 3 {
            return;
        }
        let pixels = gray.as_raw();
        let mut smooth = vec![0i16; width];
        let mut diff = vec![0i16; width];
        for y in 1..height - 1 {
            let above = &pixels[(y - 1) * width..y * width];
            let row = &pixels[y * width..(y + 1) * width];
            let below = &pixels[(y + 1) * width..(y + 2) * width];
            for x in 0..width {
                let (a, r, b) = (above[x] as i16, row[x] as i16, below[x] as i16);
                smooth[x] = a + 2 * r + b;
                diff[x] = b - a;
            }
            let gx_row = &mut self.gx[y * width..(y + 1) * width];
            let gy_row = &mut self.gy[y * width..(y + 1) * width];
            for x in 1..width - 1 {
                gx_row[x] = smooth[x + 1] - smooth[x - 1];
                gy_row[x] = diff[x - 1] + 2 * diff[x] + diff[x + 1];
            }
        }
    }

    /// The Sobel gradients of `gray`.
    pub fn of(gray: &GrayImage) -> Self {
        let mut gradients = Gradients::default();
        gradients.compute_into(gray);
        gradients
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Red, green, blue and a light grey, one pixel each.
    fn primaries_and_grey() -> RgbImage {
        let mut rgb = RgbImage::new(4, 1);
        for (x, colour) in [[255, 0, 0], [0, 255, 0], [0, 0, 255], [200, 200, 200]].into_iter().enumerate() {
            rgb.put_pixel(x as u32, 0, image::Rgb(colour));
        }
        rgb
    }

    #[test]
    fn luma_of_primaries_and_grey() {
        let rgb = primaries_and_grey();
        let gray = to_gray(&rgb);
        assert_eq!(gray.as_raw(), &vec![77, 149, 29, 200]);
    }

    #[test]
    fn opponent_channels_of_primaries_and_grey() {
        let rgb = primaries_and_grey();
        let [red_green, yellow_blue] = to_opponent(&rgb);
        assert_eq!(red_green.as_raw(), &vec![255, 1, 128, 128]);
        assert_eq!(yellow_blue.as_raw(), &vec![192, 192, 1, 128]);
    }

    #[test]
    fn sobel_of_a_horizontal_ramp() {
        let gray = GrayImage::from_fn(8, 5, |x, _| image::Luma([(10 * x) as u8]));
        let g = Gradients::of(&gray);
        // Derivative 10 per pixel → Sobel 8 × 10.
        assert_eq!(g.gx[2 * 8 + 3], 80);
        assert_eq!(g.gy[2 * 8 + 3], 0);
        assert_eq!(g.gx[0], 0);
    }
}

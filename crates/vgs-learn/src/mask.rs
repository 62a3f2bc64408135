//! Surface masking: the table hidden from the scorer, in training and at inference alike
//! ([`SurfaceMask`], on in [`crate::FrontEndConfig`]'s default since session 12).
//!
//! **Why.** One demo shows one table, and a patch around a pen tip or a block corner is mostly
//! table. The scorer learned the table as part of what a part looks like: Insertion p2p
//! scored 0–12 % on every `background` video for eleven sessions, with a correct candidate on
//! nearly every frame. Re-colouring the table in training only ([`crate::surface`]) or
//! colour augmentation ([`crate::augment`]) did not help. Masking takes the table out of the
//! input instead: the patches then show the parts on one grey, whatever the table.
//!
//! **What is masked.** Every video fits its own dominant colours on the first frame the front
//! end sees ([`SurfaceColours::fit`], the colours holding ≥ 8 % of the pixels: the table and
//! the wall), and every patch pixel within [`SurfaceMask::distance`] (0.12 on the [0, 1] RGB
//! scale) of one of them is set to [`MASKED_GREY`] before patches are cropped (only the
//! pixels inside patch windows are tested). Seen on the rendered scenes: the parts stay, and
//! so does the sleeve; a skin close to the table's colour is masked with it (the demo's tan
//! hand on wood). Where a part has the table's colour, it is masked too (the blue cap on blue
//! fabric loses most of its pixels, the white pen on marble its body).
//!
//! **Detecting on the masked frame** ([`SurfaceMask::detect_on_masked`], off): a textured
//! table (tiles) gives the strongest corners of the frame, and the parts then get no keypoint
//! at all (Insertion `background` 14: no frame with a correct candidate, masked or not).
//! Running the detectors on the masked frame fixes that video, but the ragged edge of a
//! half-masked hand then gives the strongest corners, and on random-target 24 the pen tip
//! loses its keypoint (measured in the crate docs, session 12). So the detectors see the
//! frame as it is by default.
//!
//! Inference masks the same way (the settings are stored in the model). A front end serving
//! several videos must be told where one starts ([`crate::FrontEnd::new_video`],
//! [`crate::Inference::new_video`]); `Demo`'s constructors and `vgs infer` do it.

use image::RgbImage;
use serde::{Deserialize, Serialize};

use crate::surface::SurfaceColours;

/// The grey a masked surface pixel gets.
pub const MASKED_GREY: [u8; 3] = [128; 3];

/// Surface-masking settings (stored in model files with the front end).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SurfaceMask {
    /// Mask the surface in the patches. Default true (a front end without the entry — files
    /// written before session 12 — reads [`SurfaceMask::off`]).
    pub enabled: bool,
    /// Colour distance to a dominant colour (on the [0, 1] RGB scale) within which a pixel
    /// is surface. Default 0.12 (the surface randomisation's).
    pub distance: f32,
    /// Run the detectors (keypoints, segments, ellipses) on the masked frame too (module
    /// docs). Default false.
    pub detect_on_masked: bool,
}

impl Default for SurfaceMask {
    fn default() -> Self {
        Self { enabled: true, distance: 0.12, detect_on_masked: false }
    }
}

impl SurfaceMask {
    /// No masking: what a front end without the entry reads (files written before session 12).
    pub fn off() -> Self {
        Self { enabled: false, ..Self::default() }
    }
}

/// `image` with every pixel within `distance` of a dominant colour of `colours` set to
/// [`MASKED_GREY`] (what the patches see, for a whole frame).
pub fn mask_surface(image: &RgbImage, colours: &SurfaceColours, distance: f32) -> RgbImage {
    let mut out = image.clone();
    for pixel in out.pixels_mut() {
        mask_pixel(&mut pixel.0, colours, distance);
    }
    out
}

/// Masks the surface pixels of the `size × size` windows patches are cropped from around
/// `anchors` (the crop of `vgs_vision::PatchExtractor`: left column `floor(x) − size/2`).
/// Idempotent, so windows shared by kernels may be masked twice.
pub fn mask_surface_windows(
    image: &mut RgbImage,
    colours: &SurfaceColours,
    distance: f32,
    anchors: &[vgs_vision::Keypoint],
    size: usize,
) {
    let (width, height) = (image.width() as i64, image.height() as i64);
    for anchor in anchors {
        if !(anchor.x.is_finite() && anchor.y.is_finite() && anchor.x.abs() < 1e7 && anchor.y.abs() < 1e7) {
            continue;
        }
        let left = anchor.x.floor() as i64 - (size / 2) as i64;
        let top = anchor.y.floor() as i64 - (size / 2) as i64;
        for y in top.max(0)..(top + size as i64).min(height) {
            for x in left.max(0)..(left + size as i64).min(width) {
                mask_pixel(&mut image.get_pixel_mut(x as u32, y as u32).0, colours, distance);
            }
        }
    }
}

fn mask_pixel(pixel: &mut [u8; 3], colours: &SurfaceColours, distance: f32) {
    if colours.matching(pixel.map(|v| v as f32 / 255.0), distance).is_some() {
        *pixel = MASKED_GREY;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgb;

    /// A brown table with a blue square: masking turns the table grey and leaves the square;
    /// the window mask touches only a patch's pixels.
    #[test]
    fn the_table_turns_grey_and_the_part_stays() {
        let brown = Rgb([140u8, 95, 55]);
        let mut image = RgbImage::from_pixel(64, 64, brown);
        for v in 20..40 {
            for u in 20..40 {
                image.put_pixel(u, v, Rgb([30, 60, 200]));
            }
        }
        let colours = SurfaceColours::fit(&image, 0.3);
        assert_eq!(colours.centres.len(), 1, "{colours:?}");
        let masked = mask_surface(&image, &colours, 0.12);
        assert_eq!(masked.get_pixel(8, 8).0, MASKED_GREY);
        assert_eq!(masked.get_pixel(30, 30).0, [30, 60, 200]);
        let mut windows = image.clone();
        let anchor = vgs_vision::Keypoint { x: 10.0, y: 10.0, score: 0.0 };
        mask_surface_windows(&mut windows, &colours, 0.12, &[anchor], 8);
        assert_eq!(windows.get_pixel(6, 6).0, MASKED_GREY);
        assert_eq!(windows.get_pixel(13, 13).0, MASKED_GREY);
        assert_eq!(windows.get_pixel(14, 14).0, brown.0);
        assert_eq!(windows.get_pixel(5, 5).0, brown.0);
        // A non-finite anchor masks nothing.
        let mut untouched = image.clone();
        mask_surface_windows(&mut untouched, &colours, 0.12, &[vgs_vision::Keypoint { x: f32::NAN, ..anchor }], 8);
        assert_eq!(untouched, image);
    }
}

//! Surface masking: the table hidden from the scorer, in training and at inference alike
//! ([`SurfaceMask`], in [`crate::FrontEndConfig`]; off by default: measured in the crate
//! docs, session 12 — it learns the protocol's new tables, and fails on the held-out scenes
//! of seeds 31 and 32).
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
//! Running the detectors on the masked frame fixes that video, but (first build, the plain
//! mask) the ragged edge of a half-masked hand then gives the strongest corners, and on
//! random-target 24 the pen tip loses its keypoint. So the detection frame is masked by its
//! own rule ([`mask_surface_for_detection`]: table colours and blends of two, then a 3 × 3
//! majority vote), and the detectors see the frame as it is unless asked (measured in the
//! [`crate::history`], session 12).
//!
//! **The surface check** ([`surface_is_new`], since session 17): a model keeps the demo's
//! dominant colours ([`crate::infer::ModelDemo`]), and the front end of a skill with masked
//! members compares each video's first frame with them. Where the demo's colours cover less
//! than half of what the video's own cover, the video shows a table the demo did not; there
//! the masked halves answer every frame ([`crate::infer::kernel_relevance`]) and, with
//! [`SurfaceMask::detect_on_new_surface`], the detectors see the frame masked by the
//! detection rule. The plain networks learned the demo's table as part of the parts'
//! appearance, so on another table their confidence means little: on Insertion's
//! `background` 11 the plain half was the more confident on 146 of 150 frames and wrong
//! ([`crate::history`], session 14). On the demo's table the per-frame gate decides as before.
//!
//! Inference masks the same way (the settings are stored in the model). A front end serving
//! several videos must be told where one starts ([`crate::FrontEnd::new_video`],
//! [`crate::Inference::new_video`]); `Demo`'s constructors do it, and `vgs infer` builds
//! one front end per video.

use image::RgbImage;
use serde::{Deserialize, Serialize};

use crate::surface::{unit_rgb, SurfaceColours};

/// The grey a masked surface pixel gets.
pub const MASKED_GREY: [u8; 3] = [128; 3];

/// Surface-masking settings (stored in model files with the front end).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SurfaceMask {
    /// Mask the surface in the patches. Default false ([`crate::history`], session 12).
    pub enabled: bool,
    /// Colour distance to a dominant colour (on the [0, 1] RGB scale) within which a pixel
    /// is surface. Default 0.12 (the surface randomisation's).
    pub distance: f32,
    /// Run the detectors (keypoints, segments, ellipses) on the masked frame too (module
    /// docs). Default false.
    pub detect_on_masked: bool,
    /// With masking off: run the detectors on the frame masked by the detection rule on a
    /// video the surface check finds new ([`surface_is_new`]; only a skill with masked members
    /// checks, and there its masked halves answer). The detectors serve every kernel of the
    /// skill, so a kernel without masked members beside them also gets the masked frame's
    /// candidates there (no built-in skill mixes the two). Default true ([`crate::history`], session
    /// 17); no effect on training, where the check never runs.
    pub detect_on_new_surface: bool,
}

impl Default for SurfaceMask {
    fn default() -> Self {
        Self { enabled: false, distance: 0.12, detect_on_masked: false, detect_on_new_surface: true }
    }
}

impl SurfaceMask {
    /// No masking: the default, and what a front end without the entry reads (files written
    /// before session 12).
    pub fn off() -> Self {
        Self { enabled: false, ..Self::default() }
    }

    /// Masking the patches (distance 0.12, the detectors on the frame as it is).
    pub fn on() -> Self {
        Self { enabled: true, ..Self::default() }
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

/// The frame the detectors see with [`SurfaceMask::detect_on_masked`]: surface pixels
/// (dominant colours or blends of two, [`SurfaceColours::matching_blend`], so the seams of
/// tiles go too) set to [`MASKED_GREY`], after a 3 × 3 majority vote over the surface map so
/// that a part only partly of the table's colour (a hand) keeps a smooth outline instead of a
/// ragged one.
pub fn mask_surface_for_detection(image: &RgbImage, colours: &SurfaceColours, distance: f32) -> RgbImage {
    let surface: Vec<bool> = image.pixels().map(|p| colours.matching_blend(unit_rgb(p.0), distance)).collect();
    vote_and_mask(image, &surface)
}

/// [`mask_surface_for_detection`] with the colour test answered by `lookup` (the same
/// answers, remembered per colour across a video's frames).
pub fn mask_surface_for_detection_with(image: &RgbImage, lookup: &mut SurfaceLookup) -> RgbImage {
    let surface: Vec<bool> = image.pixels().map(|p| lookup.is_surface(p.0)).collect();
    vote_and_mask(image, &surface)
}

/// The detection rule's colour test ([`SurfaceColours::matching_blend`]) remembered for every
/// 24-bit colour met, for one video's colours and distance.
///
/// Why: the test compares a pixel with every dominant colour and every blend of two (up to
/// 6 + 15 comparisons), for all 307,200 pixels of a 640 × 480 frame; measured, that made
/// detection on the masked frame cost ≈ 40 ms a frame (BENCHMARKS.md, session 17). A video's
/// frames share most of their colours, so each is tested once (a video's first frame still
/// pays the whole test); the table is 16 MiB of lazily zeroed memory, one byte a colour.
#[derive(Clone)]
pub struct SurfaceLookup {
    colours: SurfaceColours,
    distance: f32,
    /// Per colour `r << 16 | g << 8 | b`: 0 not tested yet, 1 not surface, 2 surface.
    states: Vec<u8>,
}

impl std::fmt::Debug for SurfaceLookup {
    /// The colours and distance, and how many colours are known (not the 16 MiB table).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SurfaceLookup")
            .field("colours", &self.colours)
            .field("distance", &self.distance)
            .field("known", &self.states.iter().filter(|&&s| s != 0).count())
            .finish()
    }
}

impl SurfaceLookup {
    /// An empty table for `colours` within `distance`.
    pub fn new(colours: SurfaceColours, distance: f32) -> Self {
        Self { colours, distance, states: vec![0; 1 << 24] }
    }

    /// Whether `pixel` is surface by the detection rule ([`SurfaceColours::matching_blend`]).
    pub fn is_surface(&mut self, pixel: [u8; 3]) -> bool {
        let index = (pixel[0] as usize) << 16 | (pixel[1] as usize) << 8 | pixel[2] as usize;
        match self.states[index] {
            0 => {
                let surface = self.colours.matching_blend(unit_rgb(pixel), self.distance);
                self.states[index] = 1 + u8::from(surface);
                surface
            }
            state => state == 2,
        }
    }
}

/// `image` with every pixel whose 3 × 3 neighbourhood is mostly `surface` set to
/// [`MASKED_GREY`].
fn vote_and_mask(image: &RgbImage, surface: &[bool]) -> RgbImage {
    let (width, height) = (image.width() as usize, image.height() as usize);
    let mut out = image.clone();
    for y in 0..height {
        for x in 0..width {
            let (mut votes, mut count) = (0usize, 0usize);
            for v in y.saturating_sub(1)..(y + 2).min(height) {
                for u in x.saturating_sub(1)..(x + 2).min(width) {
                    votes += usize::from(surface[v * width + u]);
                    count += 1;
                }
            }
            if 2 * votes > count {
                out.put_pixel(x as u32, y as u32, image::Rgb(MASKED_GREY));
            }
        }
    }
    out
}

/// Masks the surface pixels of the `size × size` windows patches are cropped from around
/// `anchors` (the crop of `vgs_vision::PatchExtractor`, [`vgs_vision::patches::patch_origin`]).
/// Idempotent, so windows shared by kernels may be masked twice.
pub fn mask_surface_windows(
    image: &mut RgbImage,
    colours: &SurfaceColours,
    distance: f32,
    anchors: &[vgs_vision::Keypoint],
    size: usize,
) {
    let (width, height) = (image.width() as i64, image.height() as i64);
    for (left, top) in anchors.iter().filter_map(|anchor| vgs_vision::patches::patch_origin(anchor, size)) {
        for y in top.max(0)..(top + size as i64).min(height) {
            for x in left.max(0)..(left + size as i64).min(width) {
                mask_pixel(&mut image.get_pixel_mut(x as u32, y as u32).0, colours, distance);
            }
        }
    }
}

/// A video's surface is new when the demo's colours cover less than this share of what its
/// own colours cover on its first frame ([`surface_is_new`]).
pub const NEW_SURFACE_COVERAGE_RATIO: f32 = 0.5;

/// The chromaticity distance within which the surface check counts a pixel as covered by a
/// colour ([`SurfaceColours::chroma_coverage`]).
pub const NEW_SURFACE_CHROMA_DISTANCE: f32 = 0.02;

/// The surface check: whether the video whose first frame is `image` (its dominant colours
/// `own`, [`SurfaceColours::fit`]) shows a surface the demo (its colours `demo`) did not —
/// the demo's colours cover less than [`NEW_SURFACE_COVERAGE_RATIO`] of what the video's own
/// cover, by chromaticity within [`NEW_SURFACE_CHROMA_DISTANCE`]
/// ([`SurfaceColours::chroma_coverage`]: hue and saturation, not brightness, so the demo's
/// table under another light is not new). `None` when either set of colours covers nothing
/// (no dominant colour was found), so nothing is known.
///
/// Measured on the rendered scenes' first frames (Insertion, Sorting, Rim; demo seed 1;
/// `--example surface_check`): the ratio is 0.00–0.03 on every new table (`background`,
/// the protocol's seeds 11–15 and the held-out 31–32), 0.92–1.01 on every scene with the
/// demo's wood under the demo's light (`random-target`, `camera`, `occlusion`, human and
/// robot) and 0.65–0.85 under the spotlight (`illumination`, human and robot). By RGB distance (the
/// first build) the spotlight's wood read as new (0.00–0.01), and on Insertion's human
/// `illumination` videos 61 and 62 the masked half then scored 0 and 8.7 % where the gate
/// scores 2.7 and 26.7 %.
pub fn surface_is_new(demo: &SurfaceColours, own: &SurfaceColours, image: &RgbImage) -> Option<bool> {
    let own_coverage = own.chroma_coverage(image, NEW_SURFACE_CHROMA_DISTANCE);
    if demo.centres.is_empty() || own_coverage <= 0.0 {
        return None;
    }
    Some(demo.chroma_coverage(image, NEW_SURFACE_CHROMA_DISTANCE) < NEW_SURFACE_COVERAGE_RATIO * own_coverage)
}

fn mask_pixel(pixel: &mut [u8; 3], colours: &SurfaceColours, distance: f32) {
    if colours.matching(unit_rgb(*pixel), distance).is_some() {
        *pixel = MASKED_GREY;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgb;

    const SURFACE_SHARE_FOR_TESTS: f32 = 0.3;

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

    /// The surface check: the demo's own frame and one with the part moved show the demo's
    /// surface; a frame with a blue table does not; colours that cover nothing decide
    /// nothing.
    #[test]
    fn the_surface_check_tells_a_new_table_from_the_demos() {
        let scene = |table: [u8; 3], part_at: u32| {
            let mut image = RgbImage::from_pixel(64, 64, Rgb(table));
            for v in part_at..part_at + 16 {
                for u in part_at..part_at + 16 {
                    image.put_pixel(u, v, Rgb([200, 40, 40]));
                }
            }
            image
        };
        let demo_frame = scene([140, 95, 55], 10);
        let demo = SurfaceColours::fit(&demo_frame, SURFACE_SHARE_FOR_TESTS);
        let check =
            |image: &RgbImage| surface_is_new(&demo, &SurfaceColours::fit(image, SURFACE_SHARE_FOR_TESTS), image);
        assert_eq!(check(&demo_frame), Some(false));
        assert_eq!(check(&scene([140, 95, 55], 40)), Some(false));
        assert_eq!(check(&scene([150, 100, 62], 40)), Some(false), "a slightly lighter wood is the same table");
        assert_eq!(check(&scene([210, 142, 82], 40)), Some(false), "the wood under a brighter light too");
        assert_eq!(check(&scene([128, 128, 128], 10)), Some(true), "a grey table is new");
        assert_eq!(check(&scene([40, 60, 130], 10)), Some(true));
        let none = SurfaceColours::default();
        assert_eq!(surface_is_new(&none, &demo, &demo_frame), None);
        assert_eq!(surface_is_new(&demo, &none, &demo_frame), None);
        assert_eq!(demo.coverage(&RgbImage::new(0, 0), 0.12), 0.0);
    }

    /// Tiles of two table colours with a blended seam between them: the detection mask takes
    /// the seam (a blend) with the tiles, the patch mask leaves it; the majority vote turns a
    /// lone part-coloured pixel on the table grey and keeps a lone table-coloured pixel inside
    /// a part.
    #[test]
    fn the_detection_mask_takes_the_seams_and_smooths_the_outline() {
        let (dark, light) = (Rgb([90u8, 84, 77]), Rgb([204u8, 198, 184]));
        let seam = Rgb([147u8, 141, 130]); // halfway
        let mut image = RgbImage::from_fn(64, 64, |u, _| if u < 31 { dark } else { light });
        for v in 0..64 {
            image.put_pixel(31, v, seam);
            image.put_pixel(32, v, seam);
        }
        for v in 40..60 {
            for u in 5..25 {
                image.put_pixel(u, v, Rgb([30, 60, 200]));
            }
        }
        image.put_pixel(15, 50, dark); // a table-coloured pixel inside the part
        image.put_pixel(10, 10, Rgb([30, 60, 200])); // a part-coloured pixel on the table
        let colours = SurfaceColours::fit(&image, 0.2);
        assert_eq!(colours.centres.len(), 2, "{colours:?}");
        assert!(colours.matching(unit_rgb(seam.0), 0.12).is_none());
        assert!(colours.matching_blend(unit_rgb(seam.0), 0.12));
        assert!(!colours.matching_blend(unit_rgb([30, 60, 200]), 0.12));
        let detection = mask_surface_for_detection(&image, &colours, 0.12);
        let patches = mask_surface(&image, &colours, 0.12);
        assert_eq!(detection.get_pixel(31, 5).0, MASKED_GREY);
        assert_eq!(patches.get_pixel(31, 5).0, seam.0);
        assert_eq!(detection.get_pixel(10, 10).0, MASKED_GREY);
        assert_eq!(patches.get_pixel(10, 10).0, [30, 60, 200]);
        assert_eq!(detection.get_pixel(15, 50).0, dark.0);
        assert_eq!(patches.get_pixel(15, 50).0, MASKED_GREY);
        assert_eq!(detection.get_pixel(20, 45).0, [30, 60, 200]);
        // The remembered test gives the same frame, twice.
        let mut lookup = SurfaceLookup::new(colours.clone(), 0.12);
        assert_eq!(mask_surface_for_detection_with(&image, &mut lookup), detection);
        assert_eq!(mask_surface_for_detection_with(&image, &mut lookup), detection);
        // Colours within ±40 of the seam, so both answers are tested (seeded LCG).
        let (mut state, mut surface) = (12345u32, 0);
        for _ in 0..20_000 {
            let mut pixel = seam.0;
            for channel in &mut pixel {
                state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                *channel = (*channel as i32 + (state >> 24) as i32 % 81 - 40).clamp(0, 255) as u8;
            }
            let expected = colours.matching_blend(unit_rgb(pixel), 0.12);
            assert_eq!(lookup.is_surface(pixel), expected, "{pixel:?}");
            surface += usize::from(expected);
        }
        assert!((2_000..18_000).contains(&surface), "{surface} of 20,000 surface");
    }
}

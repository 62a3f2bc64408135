//! From frames to what the networks consume, computed once per frame: per kernel the node
//! points, their patches, every valid candidate and its geometric error `E_j` (pixels).
//!
//! [`FrontEnd`] runs the detectors of a skill on one image ([`FrontEnd::frame`]); [`Demo`]
//! holds a whole demonstration ([`Demo::from_source`] reads a video file or a frame directory
//! through `vgs_vision::open`; [`Demo::from_images`] takes images in memory). Keypoints are
//! detected once per frame with `N` = the largest keypoint kernel's `max_points`; each kernel
//! uses its strongest `max_points`. l2l kernels with `source = segments` take the endpoints of
//! the longest `max_points` line segments; p2c kernels with `source = keypoints+ellipses` add
//! five points on each of the `max_ellipses` best detected ellipses
//! (`vgs_vision::EllipseDetector`). A candidate whose error is undefined (a degenerate
//! conic, …) is dropped here, so every stored candidate has an error.

use std::path::Path;

use image::{GrayImage, RgbImage};
use serde::{Deserialize, Serialize};
use vgs_geometry::candidates::{
    enumerate_point_candidates, enumerate_point_conic_candidates, enumerate_point_line_candidates,
    enumerate_segment_pairs, segment_endpoints,
};
use vgs_geometry::{kernel_error, ErrorVec, KernelKind, Point2};
use vgs_vision::{
    DetectorConfig, EllipseConfig, EllipseDetector, KeypointDetector, LineConfig, LineDetector, PatchConfig,
    PatchExtractor,
};

use crate::error::{LearnError, Result};
pub use crate::mask::SurfaceMask;
use crate::mask::{mask_surface_for_detection_with, mask_surface_windows, surface_is_new, SurfaceLookup};
use crate::skill::{KernelSettings, PointSource, Skill};
use crate::surface::{SurfaceColours, SURFACE_SHARE};

/// Detector, patch and line settings shared by a skill's kernels (stored in model files).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FrontEndConfig {
    /// Keypoint detector (`max_keypoints` is raised to the largest keypoint kernel's
    /// `max_points`).
    pub detector: DetectorConfig,
    /// Patches (side, normalisation). Default: `vgs_vision`'s, but **standardised per
    /// channel** ([`PatchConfig::standardise`], since session 9: with the credit fit it raised
    /// Insertion p2p's and Rim's new target poses over weights seeds, [`crate::history`]), except for
    /// kernels with [`KernelSettings::plain_patches`] (line kinds by default). A model file
    /// written before then has no `standardise` entry and reads it as false, so it infers as
    /// it was trained.
    pub patch: PatchConfig,
    /// Line segments (l2l kernels).
    pub lines: LineConfig,
    /// Ellipses (p2c kernels with `source = "keypoints+ellipses"`).
    pub ellipses: EllipseConfig,
    /// Surface masking of the patches ([`SurfaceMask`], off by default). A model file or
    /// checkpoint written before session 12 has no entry and reads it as off.
    #[serde(default = "SurfaceMask::off")]
    pub surface_mask: SurfaceMask,
    /// The trainer's KLT follows points on colour: the luma and the two opponent-colour
    /// channels ([`vgs_vision::klt::Pyramid::colour`]; the demo keeps them,
    /// [`Demo::opponent`]). Off by default; training only (inference tracks nothing). It
    /// follows a corner between surfaces of one brightness (Sorting's block on the table) for
    /// about 70 frames where grey KLT loses it within 16; Sorting's `vgs learn` takes 93 s
    /// with it against 69 s without (session 16; session 15: 195 against 111 s, two runs
    /// sharing the cores). Not a default: it lifted
    /// Sorting on one weights seed of four ([`crate::history`], session 15). A model file written
    /// before it reads it as off.
    pub colour_tracking: bool,
}

impl Default for FrontEndConfig {
    fn default() -> Self {
        Self {
            detector: DetectorConfig::default(),
            patch: PatchConfig { standardise: true, ..PatchConfig::default() },
            lines: LineConfig::default(),
            ellipses: EllipseConfig::default(),
            surface_mask: SurfaceMask::default(),
            colour_tracking: false,
        }
    }
}

/// One kernel's view of one frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct KernelFrame {
    /// Node points (pixels): keypoints (`keypoints`); segment endpoints `2s, 2s + 1`
    /// (`segments`); keypoints, then segment endpoints (`keypoints+segments`); or keypoints,
    /// then five points per ellipse (`keypoints+ellipses`).
    pub points: Vec<Point2<f64>>,
    /// Their patches, `[points.len()][3][S][S]`.
    pub patches: Vec<f32>,
    /// The same points' patches with the video's surface colours set to grey
    /// ([`crate::mask`]), for a kernel with masked members
    /// ([`KernelSettings::masked_members`]); empty otherwise.
    pub masked_patches: Vec<f32>,
    /// Valid candidates, flat (stride = the kernel's node count), into `points`.
    pub candidates: Vec<u32>,
    /// `E_j` of each candidate.
    pub errors: Vec<ErrorVec>,
    /// `‖E_j‖` of each candidate (pixels).
    pub norms: Vec<f32>,
    /// Index of the first node of a fitted feature, after the keypoints: the five points per
    /// ellipse of `source = keypoints+ellipses` ([`PointSource::fitted_nodes`]); `None`
    /// otherwise. The chained reward snaps these nodes to detections instead of trusting KLT
    /// ([`crate::chain`]).
    pub detected_nodes_from: Option<usize>,
    /// The video shows a surface the demo did not (the front end's surface check,
    /// [`crate::mask::surface_is_new`], on the video's first frame, against the demo's
    /// colours [`FrontEnd::set_demo_surface`] gave): a kernel with masked members then
    /// answers with its masked half ([`crate::infer::kernel_relevance`]). False when the
    /// check did not run (no demo colours, no masked members) or found nothing.
    pub new_surface: bool,
}

impl KernelFrame {
    /// Number of candidates.
    pub fn len(&self) -> usize {
        self.norms.len()
    }

    /// Whether the frame has no candidate.
    pub fn is_empty(&self) -> bool {
        self.norms.is_empty()
    }

    /// The point indices of candidate `c` (`None` past the end).
    pub fn candidate(&self, c: usize) -> Option<&[u32]> {
        let k = self.candidates.len().checked_div(self.norms.len())?;
        self.candidates.get(c * k..(c + 1) * k)
    }

    /// The plain patches (`masked = false`) or the surface-masked ones; an error when the
    /// masked ones were asked for and the front end did not make them (a kernel without
    /// masked members).
    pub fn patches_for(&self, masked: bool) -> Result<&[f32]> {
        match masked {
            false => Ok(&self.patches),
            true if self.masked_patches.len() == self.patches.len() => Ok(&self.masked_patches),
            true => Err(LearnError::InvalidConfig(
                "a masked member needs masked patches: the frame was prepared for a kernel without masked members"
                    .into(),
            )),
        }
    }

    /// The frame with its masked patches as its patches (what a masked member trains on).
    pub fn masked_view(&self) -> Result<KernelFrame> {
        let patches = self.patches_for(true)?.to_vec();
        Ok(KernelFrame { patches, masked_patches: Vec::new(), ..self.clone() })
    }

    /// Where the nodes of fitted features start in [`KernelFrame::points`] (its length when
    /// there are none).
    pub fn fitted_from(&self) -> usize {
        self.detected_nodes_from.unwrap_or(self.points.len()).min(self.points.len())
    }

    /// The points of candidate `c`, in kernel node (role) order.
    pub fn candidate_points(&self, c: usize) -> Vec<Point2<f64>> {
        self.candidate(c).map(|idx| idx.iter().map(|&i| self.points[i as usize]).collect()).unwrap_or_default()
    }
}

/// Detectors for one skill.
#[derive(Debug)]
pub struct FrontEnd {
    config: FrontEndConfig,
    skill: Skill,
    detector: KeypointDetector,
    patches: PatchExtractor,
    /// Patches without the standardisation, for kernels with
    /// [`KernelSettings::plain_patches`] (only built when the front end standardises).
    plain_patches: Option<PatchExtractor>,
    lines: Option<LineDetector>,
    ellipses: Option<EllipseDetector>,
    /// The current video's dominant colours, when masking (fitted on its first frame).
    surface: Option<SurfaceColours>,
    /// The demo's dominant colours, for the surface check ([`FrontEnd::set_demo_surface`]).
    demo_surface: Option<SurfaceColours>,
    /// The surface check of the current video (with `surface`).
    surface_is_new: Option<bool>,
    /// The detection rule's colour test for the current video, remembered per colour (made
    /// when the detectors first see a masked frame).
    detection_lookup: Option<SurfaceLookup>,
}

impl FrontEnd {
    /// Detectors for `skill` (validated).
    pub fn new(config: &FrontEndConfig, skill: &Skill) -> Result<Self> {
        skill.validate()?;
        let distance = config.surface_mask.distance;
        if !(distance.is_finite() && distance >= 0.0) {
            return Err(LearnError::InvalidConfig(format!(
                "surface_mask.distance must be finite and ≥ 0 (got {distance})"
            )));
        }
        let mut config = config.clone();
        let keypoints_needed =
            skill.kernels.iter().filter(|k| k.source != PointSource::Segments).map(|k| k.max_points).max().unwrap_or(0);
        config.detector.max_keypoints = config.detector.max_keypoints.max(keypoints_needed);
        let segments_needed = skill
            .kernels
            .iter()
            .filter_map(|k| match k.source {
                PointSource::Keypoints | PointSource::KeypointsEllipses => None,
                PointSource::Segments => Some(k.max_points),
                PointSource::KeypointsSegments => Some(k.max_segments),
            })
            .max();
        let lines = match segments_needed {
            Some(n) => {
                config.lines.max_lines = config.lines.max_lines.max(n);
                Some(LineDetector::new(config.lines.clone())?)
            }
            None => None,
        };
        let ellipses_needed =
            skill.kernels.iter().filter(|k| k.source == PointSource::KeypointsEllipses).map(|k| k.max_ellipses).max();
        let ellipses = match ellipses_needed {
            Some(n) => {
                config.ellipses.max_ellipses = config.ellipses.max_ellipses.max(n);
                Some(EllipseDetector::new(config.ellipses.clone())?)
            }
            None => None,
        };
        let plain_patches = match config.patch.standardise && skill.kernels.iter().any(|k| k.plain_patches) {
            true => Some(PatchExtractor::new(PatchConfig { standardise: false, ..config.patch.clone() })?),
            false => None,
        };
        Ok(Self {
            ellipses,
            detector: KeypointDetector::new(config.detector.clone())?,
            patches: PatchExtractor::new(config.patch.clone())?,
            plain_patches,
            lines,
            skill: skill.clone(),
            config,
            surface: None,
            demo_surface: None,
            surface_is_new: None,
            detection_lookup: None,
        })
    }

    /// The demo's dominant colours ([`Demo::surface`]; a model stores them,
    /// [`crate::infer::ModelDemo`]): with them, and masked members in the skill, every video's
    /// first frame is checked for a surface the demo did not show
    /// ([`crate::mask::surface_is_new`]; [`KernelFrame::new_surface`]). `None` turns the check
    /// off. Takes effect from the next video ([`FrontEnd::new_video`]).
    pub fn set_demo_surface(&mut self, colours: Option<SurfaceColours>) {
        self.demo_surface = colours;
    }

    /// The surface check of the current video: `Some(true)` when it shows a surface the demo
    /// did not, `None` before its first frame or when the check does not run.
    pub fn surface_is_new(&self) -> Option<bool> {
        self.surface_is_new
    }

    /// The next frame starts a new video: surface masking fits its colours again.
    pub fn new_video(&mut self) {
        self.surface = None;
        self.surface_is_new = None;
        self.detection_lookup = None;
    }

    /// The settings in use (after raising the counts).
    pub fn config(&self) -> &FrontEndConfig {
        &self.config
    }

    /// The skill.
    pub fn skill(&self) -> &Skill {
        &self.skill
    }

    /// Every kernel's view of `image`, in skill order.
    pub fn frame(&mut self, image: &RgbImage) -> Result<Vec<KernelFrame>> {
        Ok(self.frame_and_gray(image)?.0)
    }

    /// [`FrontEnd::frame`], and the luma of `image` when the detectors saw `image` itself
    /// (not a masked copy), so a caller that needs it ([`Demo`]) need not convert again.
    fn frame_and_gray(&mut self, image: &RgbImage) -> Result<(Vec<KernelFrame>, Option<GrayImage>)> {
        let mask_config = self.config.surface_mask.clone();
        let masked_members = self.skill.has_masked_members();
        if (mask_config.enabled || masked_members) && self.surface.is_none() {
            let own = SurfaceColours::fit(image, SURFACE_SHARE);
            self.surface_is_new = match (&self.demo_surface, masked_members) {
                (Some(demo), true) => surface_is_new(demo, &own, image),
                _ => None,
            };
            self.surface = Some(own);
        }
        let new_surface = self.surface_is_new == Some(true);
        let mask = self.surface.as_ref().filter(|_| mask_config.enabled);
        // With `detect_on_masked` the detectors see the whole frame masked by the detection
        // rule; so they do on a surface the demo did not show with `detect_on_new_surface`
        // (the masked half answers there). The patches see only the pixels they are cropped
        // from masked, by the patch rule (idempotent, so windows shared by kernels may be
        // masked twice).
        let detect_masked = match mask {
            Some(_) => mask_config.detect_on_masked,
            None => new_surface && mask_config.detect_on_new_surface,
        };
        let for_detection = match (&self.surface, detect_masked) {
            (Some(colours), true) => {
                let lookup = self
                    .detection_lookup
                    .get_or_insert_with(|| SurfaceLookup::new(colours.clone(), mask_config.distance));
                Some(mask_surface_for_detection_with(image, lookup))
            }
            _ => None,
        };
        let detected_on = for_detection.as_ref().unwrap_or(image);
        // One luma image for all three detectors.
        let gray = vgs_vision::gray::to_gray(detected_on);
        let keypoints = self.detector.detect_frame(detected_on, &gray);
        let segments = match &mut self.lines {
            Some(detector) => detector.detect_gray(&gray),
            None => Vec::new(),
        };
        let ellipses = match &mut self.ellipses {
            Some(detector) => detector.detect_gray(&gray),
            None => Vec::new(),
        };
        let gray_of_image = for_detection.is_none().then_some(gray);
        let mut windows = mask.map(|colours| (image.clone(), colours));
        // Masked members' patches: the frame's windows masked by the patch rule, whether or
        // not the plain patches are (`KernelSettings::masked_members`).
        let mut masked_windows = self.surface.as_ref().filter(|_| masked_members).map(|c| (image.clone(), c));
        let mut out = Vec::with_capacity(self.skill.kernels.len());
        for settings in &self.skill.kernels {
            // The kernel's keypoints, then its segments, then its ellipses: the point list is
            // the keypoints' positions, the segments' endpoints (`segment_endpoints`), then five
            // points on each ellipse (`enumerate_point_conic_candidates`).
            let used_keypoints = |n: usize| &keypoints[..keypoints.len().min(n)];
            let used_ends = |n: usize| -> Vec<[Point2<f64>; 2]> {
                segments[..segments.len().min(n)].iter().map(|s| s.endpoints()).collect()
            };
            let (kept, ends, used_ellipses) = match settings.source {
                PointSource::Keypoints => (used_keypoints(settings.max_points), Vec::new(), &ellipses[..0]),
                PointSource::Segments => (&keypoints[..0], used_ends(settings.max_points), &ellipses[..0]),
                PointSource::KeypointsSegments => {
                    (used_keypoints(settings.max_points), used_ends(settings.max_segments), &ellipses[..0])
                }
                PointSource::KeypointsEllipses => (
                    used_keypoints(settings.max_points),
                    Vec::new(),
                    &ellipses[..ellipses.len().min(settings.max_ellipses)],
                ),
            };
            let mut points: Vec<Point2<f64>> = kept.iter().map(|k| k.position()).collect();
            points.extend(segment_endpoints(&ends));
            points.extend(used_ellipses.iter().flat_map(|e| e.conic_points()));
            let mut anchors = kept.to_vec();
            anchors.extend(points[kept.len()..].iter().map(|p| vgs_vision::Keypoint {
                x: p.x as f32,
                y: p.y as f32,
                score: 0.0,
            }));
            let extractor = match (&self.plain_patches, settings.plain_patches) {
                (Some(plain), true) => plain,
                _ => &self.patches,
            };
            let size = self.config.patch.size;
            // The kernel's windows masked into a frame copy, then its patches cropped (from
            // the copy or the frame) and turned for segment endpoints when it asks.
            let mask_windows = |copy: &mut (RgbImage, &SurfaceColours)| {
                mask_surface_windows(&mut copy.0, copy.1, mask_config.distance, &anchors, size);
            };
            let crop = |from: &RgbImage| {
                let mut patches = extractor.extract(from, &anchors).data;
                if settings.oriented_segment_patches {
                    orient_segment_patches(&mut patches, size, kept.len(), &ends);
                }
                patches
            };
            let patches = match &mut windows {
                Some(copy) => {
                    mask_windows(copy);
                    crop(&copy.0)
                }
                None => crop(image),
            };
            let masked_patches = match (&mut masked_windows, settings.masked_members > 0) {
                (Some(copy), true) => {
                    mask_windows(copy);
                    crop(&copy.0)
                }
                _ => Vec::new(),
            };
            let detected_nodes_from = settings.source.fitted_nodes().then_some(kept.len());
            let mut frame = KernelFrame {
                points,
                patches,
                masked_patches,
                detected_nodes_from,
                new_surface,
                ..KernelFrame::default()
            };
            fill_candidates(settings, kept.len(), &ends, used_ellipses.len(), &mut frame)?;
            out.push(frame);
        }
        Ok((out, gray_of_image))
    }
}

/// Turns the patches of segment endpoints (nodes `first + 2s` and `first + 2s + 1` for
/// segment `s`) so that each one's segment runs along +x, towards the other endpoint
/// ([`KernelSettings::oriented_segment_patches`]).
fn orient_segment_patches(patches: &mut [f32], size: usize, first: usize, segments: &[[Point2<f64>; 2]]) {
    let len = 3 * size * size;
    for (s, [a, b]) in segments.iter().enumerate() {
        for (node, from, to) in [(first + 2 * s, a, b), (first + 2 * s + 1, b, a)] {
            let toward = to - from;
            if let Some(patch) = patches.get_mut(node * len..(node + 1) * len) {
                crate::augment::rotate_patch(patch, size, -(toward.y.atan2(toward.x) as f32));
            }
        }
    }
}

/// Enumerates the candidates of `frame.points` — its first `keypoint_count` points keypoints,
/// then the endpoints of `segments`, then five points on each of `ellipse_count` ellipses —
/// and keeps those with a defined error.
fn fill_candidates(
    settings: &KernelSettings,
    keypoint_count: usize,
    segments: &[[Point2<f64>; 2]],
    ellipse_count: usize,
    frame: &mut KernelFrame,
) -> Result<()> {
    let config = settings.candidate_config();
    let chunks: Box<dyn Iterator<Item = vgs_geometry::CandidateChunk>> = match settings.source {
        PointSource::Keypoints => Box::new(enumerate_point_candidates(settings.kind, &frame.points, &config)?),
        PointSource::Segments => Box::new(enumerate_segment_pairs(segments, &config)?),
        PointSource::KeypointsSegments => {
            Box::new(enumerate_point_line_candidates(&frame.points[..keypoint_count], segments, &config)?)
        }
        PointSource::KeypointsEllipses => {
            Box::new(enumerate_point_conic_candidates(keypoint_count, ellipse_count, &config)?.into_iter())
        }
    };
    let kind: KernelKind = settings.kind;
    let mut scratch = Vec::with_capacity(kind.spec().node_count());
    for chunk in chunks {
        for candidate in chunk.iter() {
            scratch.clear();
            scratch.extend(candidate.iter().map(|&i| frame.points[i as usize]));
            if let Ok(error) = kernel_error(kind, &scratch) {
                let norm = error.norm();
                if norm.is_finite() {
                    frame.candidates.extend_from_slice(candidate);
                    frame.errors.push(error);
                    frame.norms.push(norm as f32);
                }
            }
        }
    }
    Ok(())
}

/// A whole demonstration: `frames[t][kernel]`.
#[derive(Debug, Clone, Default)]
pub struct Demo {
    /// Per frame, per kernel (skill order).
    pub frames: Vec<Vec<KernelFrame>>,
    /// Index of each frame in its source.
    pub source_indices: Vec<usize>,
    /// The grey (BT.601 luma) frames, kept for the trainer's tracked error changes
    /// ([`crate::motion`]): 0.3 MB per 640×480 frame.
    pub grays: Vec<GrayImage>,
    /// The opponent-colour channels of every frame ([`vgs_vision::gray::to_opponent`]),
    /// kept when the front end tracks on colour ([`FrontEndConfig::colour_tracking`]): the
    /// trainer's KLT then follows points on colour ([`crate::motion::tracking_pyramid`]).
    /// Empty otherwise; 0.6 MB per 640×480 frame.
    pub opponent: Vec<[GrayImage; 2]>,
    /// The dominant colours of the first frame (the table, the wall), for the training
    /// augmentation's surface randomisation ([`crate::surface`]).
    pub surface: SurfaceColours,
}

impl Demo {
    /// Runs the front end on images in memory; `progress(done)` after each frame.
    pub fn from_images<I>(images: I, front: &mut FrontEnd, progress: &mut dyn FnMut(usize)) -> Result<Self>
    where
        I: IntoIterator<Item = RgbImage>,
    {
        let mut demo = Demo::default();
        front.new_video();
        for (i, image) in images.into_iter().enumerate() {
            demo.push(i, &image, front)?;
            progress(i + 1);
        }
        Ok(demo)
    }

    /// Appends source frame `index`: its front-end view and grey image (the first frame also
    /// fits the surface colours).
    fn push(&mut self, index: usize, image: &RgbImage, front: &mut FrontEnd) -> Result<()> {
        if self.frames.is_empty() {
            self.surface = SurfaceColours::fit(image, SURFACE_SHARE);
        }
        let (frames, gray) = front.frame_and_gray(image)?;
        self.frames.push(frames);
        self.grays.push(gray.unwrap_or_else(|| vgs_vision::gray::to_gray(image)));
        if front.config().colour_tracking {
            self.opponent.push(vgs_vision::gray::to_opponent(image));
        }
        self.source_indices.push(index);
        Ok(())
    }

    /// Reads a video file or frame directory and runs the front end on every frame.
    pub fn from_source(
        path: impl AsRef<Path>,
        options: &vgs_vision::SourceOptions,
        front: &mut FrontEnd,
        progress: &mut dyn FnMut(usize),
    ) -> Result<Self> {
        let mut demo = Demo::default();
        front.new_video();
        for frame in vgs_vision::open(path, options)? {
            let frame = frame?;
            demo.push(frame.index, &frame.image, front)?;
            progress(demo.frames.len());
        }
        if demo.frames.len() < 2 {
            return Err(LearnError::BadDemo(format!("{} frame(s): a demo needs at least 2", demo.frames.len())));
        }
        Ok(demo)
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// Whether the demo has no frame.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Kernel `kernel` of every frame.
    pub fn kernel_frames(&self, kernel: usize) -> Vec<&KernelFrame> {
        self.frames.iter().filter_map(|f| f.get(kernel)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Surface masking is off by default, a front end written before it (no entry) reads it
    /// as off, and one written with it on reads it on.
    #[test]
    fn surface_masking_reads_as_written_and_old_files_read_it_off() {
        assert!(!FrontEndConfig::default().surface_mask.enabled);
        let masked = FrontEndConfig { surface_mask: SurfaceMask::on(), ..FrontEndConfig::default() };
        let read: FrontEndConfig = serde_json::from_value(serde_json::to_value(&masked).unwrap()).unwrap();
        assert_eq!(read, masked);
        let mut old = serde_json::to_value(masked).unwrap();
        old.as_object_mut().unwrap().remove("surface_mask");
        let read: FrontEndConfig = serde_json::from_value(old).unwrap();
        assert_eq!(read.surface_mask, SurfaceMask::off());
        assert!(!read.surface_mask.enabled);
        assert_eq!(read.patch, FrontEndConfig::default().patch);
    }

    /// A vertical segment's endpoint patches, turned: what lay down the segment (increasing
    /// rows) lies along +x for the top endpoint, and along −x for the bottom one.
    #[test]
    fn segment_patches_turn_to_their_segment() {
        let size = 8;
        let plane = size * size;
        // Two patches, each channel's value its row.
        let one: Vec<f32> = (0..3 * plane).map(|i| ((i % plane) / size) as f32).collect();
        let mut patches = [one.clone(), one].concat();
        let segment = [Point2::new(10.0, 10.0), Point2::new(10.0, 40.0)];
        orient_segment_patches(&mut patches, size, 0, &[segment]);
        let at = |node: usize, row: usize, col: usize| patches[node * 3 * plane + row * size + col];
        for row in 1..size - 1 {
            for col in 1..size - 1 {
                assert!((at(0, row, col) - col as f32).abs() < 1e-4, "top {row} {col}: {}", at(0, row, col));
                assert!((at(1, row, col) - (size - 1 - col) as f32).abs() < 1e-4, "bottom {row} {col}");
            }
        }
    }
}

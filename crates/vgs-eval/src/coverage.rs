//! Front-end coverage: does the candidate set of each kernel contain a correct association?
//!
//! The bar (front-end issue): *on every task scene at N = 60, at least one candidate association
//! of each kernel the task uses is correct by the ground truth on ≥ 95 % of frames where all
//! the kernel's role points are visible.* Per frame, [`frame_coverage`]:
//! 1. detects keypoints with [`CoverageConfig::detector`] (N = `max_keypoints`, default 60);
//! 2. per kernel, skips the frame unless every point of every role of the kernel is visible
//!    (`vgs_sim::truth` `visible`);
//! 3. enumerates the kernel's candidates with `vgs-geometry`'s enumeration and
//!    [`CoverageConfig::candidates`] (its duplicate filter and cap included, so what is
//!    measured is what a learner would be offered) — for l2l either pairs of detected line
//!    segments, endpoints as each line's two points ([`LineSource::Segments`]), or the point
//!    enumeration over keypoints ([`LineSource::Points`]); for p2c either five keypoints
//!    ([`ConicSource::Points`]) or each keypoint onto five points of each detected ellipse
//!    ([`ConicSource::Ellipses`], `vgs_vision::EllipseDetector`, the learner's
//!    `source = "keypoints+ellipses"`);
//! 4. stops at the first candidate the [`crate::correct`] predicate accepts. The search is
//!    pruned but exact: only the enumeration's used points near one of the kernel's regions
//!    can form a correct candidate, so only candidates over them are visited (and none when a
//!    counting bound, [`KernelJudge::could_be_correct`], already fails). p2c over 60 points
//!    (3·10⁸ candidates) thus costs milliseconds. Segment pairs also take the direction test
//!    of line roles (a segment counts for a line role only within
//!    [`crate::correct::LINE_ANGLE_DEG`] of its projected segment); lines from keypoint pairs
//!    take the region test alone.
//!
//! The default configuration lifts the enumeration cap: the bar is about the candidates over
//! all N = 60 keypoints, while the cap is a compute budget of the learner (with it, p2c keeps
//! only the 18 strongest keypoints and misses the rim; crate docs' table).
//!
//! [`scene_coverage`] runs every frame (in parallel, one detector per worker) and returns the
//! per-kernel fraction of covered frames among the counted ones.
//!
//! Measured (default configuration, human demonstrator, default setting, 640×480, 75 frames,
//! seed 1): see the crate docs' table.

use image::RgbImage;
use nalgebra::Point2;
use rayon::prelude::*;
use serde::Serialize;
use vgs_geometry::candidates::{
    enumerate_point_candidates, enumerate_point_conic_candidates, enumerate_segment_pairs, segment_endpoints,
};
use vgs_geometry::{CandidateChunk, CandidateConfig, KernelKind};
use vgs_sim::raster::RenderedImage;
use vgs_sim::truth::{frame_truth, scene_truth};
use vgs_sim::Scene;
use vgs_vision::{DetectorConfig, EllipseConfig, EllipseDetector, KeypointDetector, LineConfig, LineDetector};

use crate::correct::{KernelJudge, LabelSet, SceneJudge};
use crate::EvalError;

/// Where l2l candidates come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum LineSource {
    /// Pairs of detected line segments, each segment's endpoints as its line's two points.
    Segments,
    /// The point enumeration over the keypoints (two keypoints per line).
    Points,
}

/// Where p2c candidates take their conic from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum ConicSource {
    /// Five keypoints (the point enumeration over the keypoints).
    Points,
    /// Five points on a detected ellipse (`vgs_vision::EllipseDetector`), each keypoint onto
    /// each ellipse (`vgs_geometry::candidates::enumerate_point_conic_candidates`).
    Ellipses,
}

/// What [`scene_coverage`] measures with.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageConfig {
    /// The keypoint detector (N = `max_keypoints`).
    pub detector: DetectorConfig,
    /// The line detector (l2l with [`LineSource::Segments`]).
    pub lines: LineConfig,
    /// Candidate enumeration: duplicate filter, minimum line length, cap.
    pub candidates: CandidateConfig,
    /// Where l2l candidates come from.
    pub line_source: LineSource,
    /// The ellipse detector (p2c with [`ConicSource::Ellipses`]).
    pub ellipses: EllipseConfig,
    /// Where p2c candidates take their conic from.
    pub conic_source: ConicSource,
    /// Measure every `frame_stride`-th frame (≥ 1).
    pub frame_stride: u32,
}

impl Default for CoverageConfig {
    /// The bar's configuration: [`bar_detector`] (N = 60), the default line detector, the
    /// default candidate filters with the cap lifted ([`uncapped_candidates`]), l2l from
    /// points, every frame.
    fn default() -> Self {
        Self {
            detector: bar_detector(),
            lines: LineConfig::default(),
            candidates: uncapped_candidates(),
            line_source: LineSource::Points,
            ellipses: EllipseConfig::default(),
            conic_source: ConicSource::Points,
            frame_stride: 1,
        }
    }
}

/// The detector the bar is measured with: `vgs-vision`'s defaults (N = 60, NMS radius 8 px,
/// FAST threshold 8, chosen here). The screwdriver tip of Screw differs from the
/// table by fewer than 20 grey levels, so at 20 no corner fires there (53 % coverage); at 12
/// it is 97 %, at 8 100 %. A larger NMS radius spreads points but removes one of the two
/// points of a p2p association at the end of a demonstration, where both roles meet (NMS 12:
/// Insertion 94 %, Edge 92 %).
pub fn bar_detector() -> DetectorConfig {
    DetectorConfig::default()
}

/// `vgs-geometry`'s default candidate filters without the cap: the bar asks about the
/// candidates over all N = 60 keypoints. The default cap (120,000 candidates) keeps p2p, p2l
/// whole but limits l2l from points to the 32 strongest keypoints and p2c to the 18
/// strongest; the search is pruned (see [`frame_coverage`]) so lifting it costs little.
pub fn uncapped_candidates() -> CandidateConfig {
    CandidateConfig { max_candidates: u64::MAX, ..CandidateConfig::default() }
}

/// Coverage of one kernel over a scene.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KernelCoverage {
    /// The kernel kind (serialised as its short name).
    #[serde(serialize_with = "crate::serialize_kind")]
    pub kind: KernelKind,
    /// Its roles, in the kernel's role order.
    pub roles: Vec<String>,
    /// Frames where all the kernel's role points are visible (the ones counted).
    pub visible_frames: u32,
    /// Counted frames with at least one correct candidate.
    pub covered_frames: u32,
    /// Counted frames without one.
    pub missed_frames: Vec<u32>,
}

impl KernelCoverage {
    /// `covered / visible`, `None` when no frame was counted.
    pub fn fraction(&self) -> Option<f64> {
        (self.visible_frames > 0).then(|| self.covered_frames as f64 / self.visible_frames as f64)
    }
}

/// Coverage of every kernel of a scene.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneCoverage {
    /// Task name.
    pub task: String,
    /// Frames measured.
    pub frames: u32,
    /// One entry per kernel of the task, in the truth's order.
    pub kernels: Vec<KernelCoverage>,
}

/// One frame's verdict per kernel: `None` when not all the kernel's role points are visible,
/// else whether some candidate is correct.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct FrameCoverage {
    /// The frame.
    pub frame: u32,
    /// Per kernel, in the truth's order.
    pub covered: Vec<Option<bool>>,
}

/// The detectors of one worker (they keep scratch buffers between frames).
#[derive(Debug, Clone)]
pub struct Detectors {
    keypoints: KeypointDetector,
    lines: LineDetector,
    ellipses: EllipseDetector,
}

impl Detectors {
    /// Detectors with `config`'s settings.
    pub fn new(config: &CoverageConfig) -> Result<Self, EvalError> {
        Ok(Self {
            keypoints: KeypointDetector::new(config.detector.clone())?,
            lines: LineDetector::new(config.lines.clone())?,
            ellipses: EllipseDetector::new(config.ellipses.clone())?,
        })
    }
}

/// The RGB image of a render.
pub fn rgb_image(image: &RenderedImage, frame: u32) -> Result<RgbImage, EvalError> {
    RgbImage::from_raw(image.width, image.height, image.rgb.clone()).ok_or(EvalError::BadRender { frame })
}

/// Coverage of `frame`, given its render.
pub fn frame_coverage(
    scene: &Scene,
    judge: &SceneJudge,
    frame: u32,
    image: &RenderedImage,
    detectors: &mut Detectors,
    config: &CoverageConfig,
) -> Result<FrameCoverage, EvalError> {
    let truth = frame_truth(scene, frame, image);
    let rgb = rgb_image(image, frame)?;
    let regions = judge.regions(image)?;
    let points: Vec<Point2<f64>> = detectors.keypoints.detect(&rgb).iter().map(|k| k.position()).collect();
    let point_sets = regions.label_sets(&points);
    let mut covered = Vec::with_capacity(judge.kernels().len());
    for kernel in judge.kernels() {
        let visible = kernel.role_names().iter().all(|name| truth.roles.get(name).is_some_and(|r| r.visible));
        if !visible {
            covered.push(None);
            continue;
        }
        let hit = if kernel.kind() == KernelKind::L2l && config.line_source == LineSource::Segments {
            let segments: Vec<[Point2<f64>; 2]> = detectors.lines.detect(&rgb).iter().map(|s| s.endpoints()).collect();
            let mut sets = regions.label_sets(&segment_endpoints(&segments));
            // The direction test of line roles (`crate::correct`): a segment counts for a line
            // role only within LINE_ANGLE_DEG of the role's projected segment.
            let role_segments = crate::correct::line_segments(&truth, |name| {
                scene.roles.iter().find(|r| r.name == name).map(|r| r.label)
            });
            for (s, segment) in segments.iter().enumerate() {
                let keep = |label: u8| {
                    role_segments
                        .iter()
                        .find(|(l, _)| *l == label)
                        .is_none_or(|(_, role)| crate::correct::lines_agree(*segment, *role))
                };
                for end in [2 * s, 2 * s + 1] {
                    sets[end] = sets[end].iter().filter(|&l| keep(l)).collect();
                }
            }
            kernel.could_be_correct(&sets)
                && any_correct(kernel, &sets, enumerate_segment_pairs(&segments, &config.candidates)?)?
        } else if kernel.kind() == KernelKind::P2c && config.conic_source == ConicSource::Ellipses {
            // Every keypoint is a point candidate; the conic nodes are five points per ellipse.
            let ellipses = detectors.ellipses.detect(&rgb);
            let mut nodes = points.clone();
            nodes.extend(ellipses.iter().flat_map(|e| e.conic_points()));
            let sets = regions.label_sets(&nodes);
            kernel.could_be_correct(&sets)
                && any_correct(
                    kernel,
                    &sets,
                    enumerate_point_conic_candidates(points.len(), ellipses.len(), &config.candidates)?.into_iter(),
                )?
        } else {
            point_candidates_cover(kernel, &points, &point_sets, &config.candidates)?
        };
        covered.push(Some(hit));
    }
    Ok(FrameCoverage { frame, covered })
}

/// Whether some point candidate of `kernel` is correct, exactly as if the whole enumeration
/// over `points` with `config` were searched, but pruned: the enumeration's duplicate filter
/// and cap pick the used points; only those near one of the kernel's regions can take part in
/// a correct candidate, so the search enumerates candidates over them alone (they are already
/// pairwise separated and capped, so filter and cap are off for this second pass; the
/// minimum line length still applies). This makes p2c over all 60 keypoints feasible.
fn point_candidates_cover(
    kernel: &KernelJudge,
    points: &[Point2<f64>],
    sets: &[LabelSet],
    config: &CandidateConfig,
) -> Result<bool, EvalError> {
    let full = enumerate_point_candidates(kernel.kind(), points, config)?;
    let relevant = kernel.relevant_labels();
    let used: Vec<usize> =
        full.used_points().iter().map(|&i| i as usize).filter(|&i| sets[i].intersects(&relevant)).collect();
    let sub_sets: Vec<LabelSet> = used.iter().map(|&i| sets[i]).collect();
    if !kernel.could_be_correct(&sub_sets) {
        return Ok(false);
    }
    let sub_points: Vec<Point2<f64>> = used.iter().map(|&i| points[i]).collect();
    let sub_config = CandidateConfig { max_candidates: u64::MAX, min_point_separation_px: 0.0, ..config.clone() };
    any_correct(kernel, &sub_sets, enumerate_point_candidates(kernel.kind(), &sub_points, &sub_config)?)
}

/// Whether any candidate of the stream is correct (stops at the first).
fn any_correct(
    kernel: &KernelJudge,
    sets: &[LabelSet],
    chunks: impl Iterator<Item = CandidateChunk>,
) -> Result<bool, EvalError> {
    for chunk in chunks {
        for candidate in &chunk {
            if kernel.candidate_is_correct(sets, candidate)? {
                return Ok(true);
            }
        }
    }
    Ok(false)
}

/// Coverage of every kernel of `scene` over its frames (every `frame_stride`-th).
pub fn scene_coverage(scene: &Scene, config: &CoverageConfig) -> Result<SceneCoverage, EvalError> {
    let frames = measured_frames(scene.spec.frames, config.frame_stride)?;
    let judge = SceneJudge::from_truth(&scene_truth(scene))?;
    let prototype = Detectors::new(config)?;
    let per_frame = frames
        .par_iter()
        .map_init(
            || (prototype.clone(), RenderedImage::empty()),
            |(detectors, image), &frame| {
                scene.render_into(frame, image);
                frame_coverage(scene, &judge, frame, image, detectors, config)
            },
        )
        .collect::<Result<Vec<FrameCoverage>, EvalError>>()?;
    Ok(summarise(scene, &judge, &per_frame))
}

/// The frames `0, stride, 2·stride, …` below `count`.
pub(crate) fn measured_frames(count: u32, stride: u32) -> Result<Vec<u32>, EvalError> {
    if stride == 0 {
        return Err(EvalError::InvalidConfig("frame_stride must be at least 1".into()));
    }
    Ok((0..count).step_by(stride as usize).collect())
}

fn summarise(scene: &Scene, judge: &SceneJudge, per_frame: &[FrameCoverage]) -> SceneCoverage {
    let kernels = judge
        .kernels()
        .iter()
        .enumerate()
        .map(|(k, kernel)| {
            let mut coverage = KernelCoverage {
                kind: kernel.kind(),
                roles: kernel.role_names().to_vec(),
                visible_frames: 0,
                covered_frames: 0,
                missed_frames: Vec::new(),
            };
            for f in per_frame {
                match f.covered.get(k).copied().flatten() {
                    Some(true) => {
                        coverage.visible_frames += 1;
                        coverage.covered_frames += 1;
                    }
                    Some(false) => {
                        coverage.visible_frames += 1;
                        coverage.missed_frames.push(f.frame);
                    }
                    None => {}
                }
            }
            coverage
        })
        .collect();
    SceneCoverage { task: scene.spec.task.name().into(), frames: per_frame.len() as u32, kernels }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::correct::RegionMap;

    /// The pruned search agrees with searching the whole enumeration, on random points over a
    /// map with two small regions (so that some frames have a correct candidate, some not).
    #[test]
    fn pruned_search_equals_the_full_enumeration() {
        let (w, h) = (64u32, 48u32);
        let mut map = vec![0u8; (w * h) as usize];
        for y in 0..h {
            for x in 0..w {
                let label = match (x, y) {
                    (4..=12, 4..=12) => 1,
                    (40..=60, 30..=44) => 2,
                    _ => 0,
                };
                map[(y * w + x) as usize] = label;
            }
        }
        let regions = RegionMap::new(&map, w, h, 1.0).unwrap();
        let mut state = 12345u64;
        let mut next = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 33) as f64 / (1u64 << 31) as f64
        };
        let mut agreed = [0usize; 2];
        for trial in 0..60 {
            let n = 8 + trial % 14;
            let points: Vec<Point2<f64>> = (0..n).map(|_| Point2::new(next() * w as f64, next() * h as f64)).collect();
            let sets = regions.label_sets(&points);
            for kind in KernelKind::all() {
                let judge = KernelJudge::new(kind, &[1, 2]).unwrap();
                let config = CandidateConfig { max_candidates: 50_000, ..CandidateConfig::default() };
                let pruned = point_candidates_cover(&judge, &points, &sets, &config).unwrap();
                let full =
                    any_correct(&judge, &sets, enumerate_point_candidates(kind, &points, &config).unwrap()).unwrap();
                assert_eq!(pruned, full, "trial {trial}, {kind}, {n} points");
                agreed[usize::from(full)] += 1;
            }
        }
        assert!(agreed[0] > 20 && agreed[1] > 20, "both outcomes exercised: {agreed:?}");
    }
}

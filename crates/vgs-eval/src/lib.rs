//! # vgs-eval — measuring vgs against the synthetic world's ground truth
//!
//! The world (`vgs-sim`) knows, for every pixel, which object and which role region it shows.
//! This crate turns that into verdicts and numbers.
//!
//! | module | what it holds |
//! |---|---|
//! | [`correct`] | the correctness predicate of ALGORITHM.md §5.4: [`RegionMap`] (one frame's parts map + tolerance), [`KernelJudge`] (a kernel's role labels and allowed role orders), [`SceneJudge`] (all kernels of a scene, from its truth); line roles also by direction and conic roles also by their projected conic (`KernelJudge::is_correct_with_shapes`) |
//! | [`coverage`] | the front-end bar: per kernel, the fraction of frames (role points visible) whose candidate set holds a correct association ([`scene_coverage`], [`coverage::bar_detector`]) |
//! | [`repeatability`](mod@repeatability) | keypoint repeatability under the `camera` and `illumination` settings, by the known geometry ([`repeatability()`], [`map_point`]) |
//! | [`video`] | the video path: render → MP4 ([`vgs_vision::VideoWriter`]) → decode ([`vgs_vision::open`]), frame count and PSNR ([`round_trip`], [`psnr`]) |
//! | [`error`](mod@error) | [`EvalError`], the crate's one error type |
//!
//! Everything is deterministic: a scene is a pure function of its spec, detection and
//! enumeration are deterministic, and parallel loops collect in frame order.
//!
//! ```
//! use vgs_eval::SceneJudge;
//! use vgs_geometry::Point2;
//! use vgs_sim::{build_scene, truth, Demonstrator, SceneOptions, SceneSpec, Setting, Task};
//! let spec = SceneSpec { frames: 10, width: 160, height: 120, ..SceneSpec::new(Task::Sorting, Demonstrator::Human, Setting::Default, 7) };
//! let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
//! let judge = SceneJudge::from_truth(&truth::scene_truth(&scene)).unwrap(); // once per scene
//! let image = scene.render(0);
//! let regions = judge.regions(&image).unwrap(); // once per frame
//! let roles = truth::frame_truth(&scene, 0, &image).roles;
//! let [a, b] = ["block.corner", "slot.corner"].map(|r| Point2::new(roles[r].points[0][0], roles[r].points[0][1]));
//! assert!(judge.kernels()[0].is_correct(&regions, &[b, a]).unwrap()); // p2p: either order
//! ```
//!
//! ## Measured coverage (the front-end bar)
//!
//! [`CoverageConfig::default`]: N = 60, FAST threshold 8, NMS 8 px, candidates over all 60
//! keypoints, l2l from keypoint pairs. Human demonstrator, default setting, 640×480, 75 frames;
//! "frames" are those where all the kernel's role points are visible. Seed 1 is the test's;
//! "min over seeds 1–4" repeats it for both demonstrators.
//!
//! | task | kernel | seed 1 | min over seeds 1–4, human / robot | variants, seed 1 |
//! |---|---|---|---|---|
//! | sorting | p2p | 75/75 = 100 % | 100 % / 100 % | |
//! | insertion | p2p | 71/71 = 100 % | 100 % / 100 % | |
//! | insertion | l2l | 75/75 = 100 % | 100 % / 100 % | from segment pairs (what the skill uses), 150 frames: segments ≥ 8 px (the default since session 5) 150/150 = 100 %; ≥ 20 px 5/150 = 3.3 % (75 frames: 1/75, robot 0 %) |
//! | folding | p2p | 42/42 = 100 % | 100 % / 97.6 % | full-depth gingham (before vgs-sim 94ab5ab): 33/42 = 79 % |
//! | screw | p2p | 75/75 = 100 % | 98.7 % / 100 % | FAST 20: 40/75 = 53 %; FAST 12: 97 % |
//! | edge | p2l | 75/75 = 100 % | 100 % / 100 % | |
//! | rim | p2c | 56/56 = 100 % | 100 % / 100 % | front-end cap of 120,000 candidates (p2c over the 18 strongest keypoints): 10/56 = 18 % |
//!
//! Why these settings (see [`coverage`]): the screwdriver tip is within 20 grey levels of the
//! table; a larger NMS radius (12 px) drops one of the two points of p2p end states (Insertion
//! 94 %, Edge 92 %); the LSD-style detector breaks the silhouette of the ≈ 6-px-wide printed pen
//! and of the cap into 8–20 px pieces, so with segments of at least 20 px (the default until
//! session 5) segment pairs almost never held a pen–cap pair, with 8 px they do (segment pairs
//! on other seeds, 150 frames, with the direction test of line roles: random-target 21 / 22
//! 30 % / 100 %, background 11 / 12 100 % / 94.6 %); the rim's keypoints are weaker than the
//! hand's and the stylus print's, so a cap that keeps only the strongest points loses them.
//!
//! ## Measured repeatability
//!
//! [`RepeatabilityConfig::default`] (the bar's detector, re-detection within 2 px), human
//! demonstrator, 640×480, 96 frames, every 6th; keypoints of the default render in a role
//! region, visible in the other render. Seed 1 (the test's), then seeds 2 and 3:
//!
//! | task | camera | illumination | camera, seeds 2 / 3 | illumination, seeds 2 / 3 |
//! |---|---|---|---|---|
//! | sorting | 0.81 (63/78) | 0.90 (70/78) | 0.89 / 0.86 | 0.86 / 0.91 |
//! | insertion | 0.67 (134/200) | 0.44 (89/201) | 0.61 / 0.59 | 0.69 / 0.63 |
//! | folding | 0.76 (32/42) | 0.45 (19/42) | 0.66 / 0.56 | 0.51 / 0.39 |
//! | screw | 0.63 (39/62) | 0.06 (4/62) | 0.45 / 0.28 | 0.39 / 0.43 |
//! | edge | 0.44 (106/243) | 0.08 (20/243) | 0.25 / 0.40 | 0.33 / 0.15 |
//! | rim | 0.87 (96/110) | 0.61 (67/110) | 0.77 / 0.89 | 0.83 / 0.91 |
//!
//! Under `illumination` the spotlight and the ×1.4 gain clip the goal area to white in some
//! seeds (Screw's board and Edge's ruler ticks vanish at seed 1), so almost no keypoint there
//! survives; under `camera` Edge's repetitive ruler ticks re-rank. `tests/repeatability.rs`
//! asserts each seed-1 value stays above measured − max(0.1, 2σ), σ the binomial standard
//! error of the count (Folding has only ≈ 40 keypoints in its regions). Reproduce the tables with
//! the `coverage_report` and `repeatability_report` examples.
#![deny(missing_docs)]

pub mod correct;
pub mod coverage;
pub mod error;
pub mod repeatability;
pub mod video;

pub use correct::{KernelJudge, LabelSet, RegionMap, SceneJudge};
pub use coverage::{scene_coverage, ConicSource, CoverageConfig, KernelCoverage, LineSource, SceneCoverage};
pub use error::EvalError;
pub use repeatability::{map_point, repeatability, MappedPoint, Repeatability, RepeatabilityConfig};
pub use video::{psnr, round_trip, RoundTrip};

/// Serialises a kernel kind as its short name (`p2p`, …).
pub(crate) fn serialize_kind<S: serde::Serializer>(
    kind: &vgs_geometry::KernelKind,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    serializer.serialize_str(kind.name())
}

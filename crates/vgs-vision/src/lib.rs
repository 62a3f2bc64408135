//! # vgs-vision — pixels in, geometric features out
//!
//! Frames from files, the features VGS-IL builds its graphs from, the two baselines' hand-crafted
//! front ends, and drawing. Depends on `vgs-geometry` and `image` (plus `gif`, `rayon`, `serde`);
//! video goes through the `ffmpeg` command-line program (no FFI). `imageproc` was measured and is
//! only a dev-dependency: our FAST+Harris is ≈ 2× faster than its FAST-9 alone, and drawing and
//! the 5×7 font need no font file (see [`keypoints`], [`overlay`]).
//!
//! | module | what it holds |
//! |---|---|
//! | [`source`] | [`FrameSource`]: one iterator over image directories, animated GIFs and videos (ffmpeg), with stride and resize; [`VideoWriter`] encodes MP4 |
//! | [`keypoints`] | FAST-9 corners ranked by Harris, radius NMS, top-N, sub-pixel refinement ([`KeypointDetector`]); on luma, or on luma and the opponent-colour channels ([`DetectorConfig::colour`]) |
//! | [`patches`] | S×S RGB patches around keypoints, normalised, in one `[N, 3, S, S]` `f32` buffer ([`PatchBatch`]) |
//! | [`lines`] | LSD-style line segments (region growing + rectangle fit) for the l2l kernel ([`LineDetector`]) |
//! | [`ellipses`] | ellipses from edge contours (RANSAC on five-point conics, perimeter coverage) for the p2c kernel ([`EllipseDetector`]) |
//! | [`descriptors`] | Baseline2's hand-crafted descriptors: steered BRIEF (256 bits) and SIFT-like (128 floats), Hamming / L2 |
//! | [`klt`] | Baseline1's pyramidal Lucas–Kanade tracker ([`KltTracker`]) |
//! | [`overlay`] | drawing points, ranked associations, segments and 5×7-font labels; atomic PNG / GIF writers |
//! | [`features`](mod@features) | [`features()`]: per-frame keypoints + lines to `keypoints.jsonl` and `overlay.gif` |
//! | [`gray`] | BT.601 luma, the opponent-colour channels and Sobel gradients shared by the modules above |
//! | [`atomic`] | temp-file-then-rename writing used for every output file |
//! | [`error`] | [`VisionError`], the crate's only error type |
//!
//! Conventions: pixel coordinates `(u, v)` = `(x, y)` with `u` right and `v` down, the centre of
//! pixel `(i, j)` at `(i + 0.5, j + 0.5)` (as in `vgs-geometry`). Everything is deterministic: the
//! same input and configuration give the same output. Nothing a user, a file or a frame supplies
//! can panic: failures are [`VisionError`]s naming the file and frame.
#![deny(missing_docs)]

pub mod atomic;
pub mod descriptors;
pub mod ellipses;
pub mod error;
pub mod features;
pub mod gray;
pub mod keypoints;
pub mod klt;
pub mod lines;
pub mod overlay;
pub mod patches;
pub mod source;

pub use ellipses::{detect_ellipses, DetectedEllipse, EllipseConfig, EllipseDetector};
pub use error::VisionError;
pub use features::{features, FeaturesConfig, FeaturesProgress, FeaturesSummary, OverlayOptions};
pub use keypoints::{detect_keypoints, DetectorConfig, Keypoint, KeypointDetector};
pub use klt::{KltConfig, KltTracker, TrackStatus, TrackedPoint};
pub use lines::{detect_lines, LineConfig, LineDetector, LineSegment};
pub use patches::{extract_patches, PatchBatch, PatchConfig, PatchExtractor};
pub use source::{open, Frame, FrameSource, SourceFormat, SourceOptions, VideoWriter};

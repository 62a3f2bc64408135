//! # vgs-geometry — the bottom of the vgs stack
//!
//! Pure geometry, no images and no I/O; it depends on `nalgebra` only.
//!
//! | module | what it holds |
//! |---|---|
//! | [`camera`] | pinhole intrinsics `K`, a camera (intrinsics + world-to-camera pose), projection and back-projection, `look_at` |
//! | [`pose`] | rigid poses (`Isometry3<f64>`) and their 4×4 row-major array form used in files |
//! | [`motion`] | minimum-jerk profiles and pose interpolation shared by demonstrators and controllers |
//! | [`primitives`] | homogeneous points, unit-normal [`Line`]s (join, meet, signed distance), [`Conic`]s (conditioned 5-point fit, Sampson distance) |
//! | [`kernel`] | kernel kinds p2p / p2l / l2l / p2c as data: [`KernelKind`], the [`KernelSpec`] table (nodes, roles, symmetries, adjacency, grouped readout, error dimension) |
//! | [`candidates`] | streamed candidate enumeration per kernel (exactly once modulo symmetry), exact counts, cap and degenerate filter |
//! | [`error`] | per-kernel control errors in pixels, one entry point [`kernel_error`] |
//! | [`select`] | select-out on slices: stable softmax, top-p, residual sum of weights (RSW) |
//! | [`metrics`] | Acc and conAcc (lag-k Pearson autocorrelation) |
//! | [`geometry_error`] | [`GeometryError`], the one error type of the crate |
//!
//! Conventions (used by every vgs crate):
//! - world frame: right-handed, metres, `z` up, the table top is the plane `z = 0`;
//! - camera frame: OpenCV convention, `x` right, `y` down, `z` forward along the optical axis;
//! - pixels: `(u, v)` with `u` to the right and `v` down; the centre of pixel `(i, j)` is at
//!   `(i + 0.5, j + 0.5)`, so an image of width `W` spans `u ∈ [0, W)`;
//! - a pose named `a_to_b` maps coordinates in frame `a` to frame `b`
//!   (`camera.world_to_camera * X_world = X_camera`).
#![deny(missing_docs)]

pub mod camera;
pub mod candidates;
pub mod error;
pub mod geometry_error;
pub mod kernel;
pub mod metrics;
pub mod motion;
pub mod pose;
pub mod primitives;
pub mod select;

pub use camera::{Camera, Intrinsics};
pub use candidates::{CandidateChunk, CandidateConfig};
pub use error::{kernel_error, ErrorVec};
pub use geometry_error::GeometryError;
pub use kernel::{KernelKind, KernelSpec};
pub use nalgebra::{Isometry3, Point2, Point3, Translation3, UnitQuaternion, Vector2, Vector3};
pub use primitives::{Conic, Ellipse, Line};

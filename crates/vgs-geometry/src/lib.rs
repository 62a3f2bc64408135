//! # vgs-geometry — the bottom of the vgs stack
//!
//! Pure geometry, no images and no I/O; it depends on `nalgebra` only.
//!
//! | module | what it holds |
//! |---|---|
//! | [`camera`] | pinhole intrinsics `K`, a camera (intrinsics + world-to-camera pose), projection and back-projection, `look_at` |
//! | [`pose`] | rigid poses (`Isometry3<f64>`) and their 4×4 row-major array form used in files |
//! | [`motion`] | minimum-jerk profiles and pose interpolation shared by demonstrators and controllers |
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
pub mod motion;
pub mod pose;

pub use camera::{Camera, Intrinsics};
pub use nalgebra::{Isometry3, Point2, Point3, Translation3, UnitQuaternion, Vector2, Vector3};

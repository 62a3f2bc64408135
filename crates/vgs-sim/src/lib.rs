//! # vgs-sim — the synthetic demonstration world
//!
//! vgs learns from one demonstration video and is measured on how often it picks the right
//! feature association. No robot or labelled video exists here, so this crate renders its own
//! world, with exact ground truth for every pixel.
//!
//! | module | what it holds |
//! |---|---|
//! | [`raster`] | the software rasterizer: meshes and their builders, textures (procedural and image files), lights, the deferred renderer with id/surface/depth/label buffers |
//! | [`spec`] | what a scene is a function of: [`Task`], [`Demonstrator`], [`Setting`], seed, frames, size |
//! | [`world`] | a [`Scene`]: objects and their placements over time, demonstrator motion (human and robot), the cloth, the settings, roles and kernels, rendering a frame and the visibility of role points |
//! | [`task`] | the six task scenes and [`build_scene`] |
//! | [`truth`] | the ground-truth records (`truth.json`, `truth.jsonl`) — a stable contract |
//! | [`dataset`] | writing a scene to a directory: frames, parts maps, truth files, preview GIF, atomically |
//!
//! A scene is a pure function of `(task, demonstrator, setting, seed, frames, size)`: the same
//! spec gives byte-identical frames and truth. Each random choice draws from its own seeded
//! stream (task layout, target, camera, lights, occluder, demonstrator body, human motion), so
//! changing the setting changes only what the setting is about: the `camera` scene of a seed
//! shows the same motion as its `default` scene, seen from elsewhere.
//!
//! ## Decisions (where the issue was silent)
//! - **Units and time**: metres, 30 frames per second. The demonstrator rests for the first
//!   8 % of the frames (robot: 10 %), moves until 80 % (robot: 78 %) and holds the closed
//!   constraint for the rest, so every video ends with the task done whatever its length.
//! - **Camera**: 50° horizontal field of view, 0.64 m from the middle of the task, looking down
//!   about 39°; pixels follow the `vgs-geometry` convention (centre of pixel `(i, j)` at
//!   `(i + 0.5, j + 0.5)`).
//! - **Role regions**: spheres of 1.3–3 cm around a point role (the block's corner, the pen's
//!   tip, the cloth's corner…), capsules of 6–12 mm around a line role's segment, a 6 mm band
//!   around a rim; first region wins where they overlap (point roles before line roles).
//!   `tolerance_px` = 3.
//! - **Equally correct associations** (session 5): a square block in a square slot closes the
//!   task with any of its four bottom corners on the slot corner it lands on, and nothing in
//!   the demonstrator's error tells them apart. Sorting's kernel keeps `block.corner` →
//!   `slot.corner` (the corner the L mark points at) as its roles and lists the other three
//!   pairs (`block.corner.N` → `slot.corner.N`, N = 2..4) as `alternatives`; a selection is
//!   correct on any of them, never on a corner with another corner's landing. The other
//!   tasks have no such symmetry and list none.
//! - **Visibility** of a role point: a pixel within 2 px of its projection shows the role's
//!   object at a surface point within 1 cm of it. Line-role points lie on the axis inside a
//!   pen or cap; they count as visible when the body around them is seen.
//! - **Anti-aliasing**: textures are mip-mapped (one level per triangle from its texel density)
//!   and silhouettes are tent-filtered; no super-sampling (it would cost 4× the frame time).
//! - **Sensor noise**: Gaussian-like (Irwin–Hall), σ = 1.5/255, a pure function of seed and pixel.
//! - **Limits**: no near-plane clipping (scenes keep geometry ≥ 2 cm in front of the camera),
//!   no shadows.
//!
//! ```
//! use vgs_sim::{build_scene, SceneOptions, SceneSpec, Task, Demonstrator, Setting};
//! let spec = SceneSpec { frames: 20, width: 160, height: 120, ..SceneSpec::new(Task::Sorting, Demonstrator::Human, Setting::Default, 7) };
//! let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
//! let image = scene.render(0);
//! let truth = vgs_sim::truth::frame_truth(&scene, 0, &image);
//! assert!(truth.roles.contains_key("block.corner"));
//! ```
#![deny(missing_docs)]

pub mod dataset;
mod error;
pub mod raster;
pub mod spec;
pub mod task;
pub mod truth;
pub mod world;

pub use error::SimError;
pub use spec::{Demonstrator, SceneSpec, Setting, Task};
pub use task::{build_scene, SceneOptions};
pub use world::Scene;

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
//! spec gives byte-identical frames and truth.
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

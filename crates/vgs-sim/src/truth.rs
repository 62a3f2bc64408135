//! Ground truth: the records the evaluator and users' scripts read. **A stable contract**:
//! fields may be added, none renamed.
//!
//! `truth.json` (one per scene):
//! ```json
//! {"format_version": 1, "task": "insertion", "demonstrator": "human", "setting": "default",
//!  "seed": 7, "frames": 150, "width": 640, "height": 480, "fps": 30.0,
//!  "labels": {"1": "pen.tip", "2": "cap.opening", "3": "pen.axis", "4": "cap.axis"},
//!  "tolerance_px": 3.0,
//!  "kernels": [{"kind": "p2p", "roles": ["pen.tip", "cap.opening"]},
//!              {"kind": "l2l", "roles": ["pen.axis", "cap.axis"]}],
//!  "roles": {"pen.tip": {"object": "pen", "kind": "point", "label": 1}, ...},
//!  "object_ids": {"table": 1, "wall": 2, "cap": 3, ...}}
//! ```
//! `truth.jsonl` (one line per frame):
//! ```json
//! {"frame": 0,
//!  "roles": {"pen.tip": {"kind": "point", "points": [[u, v]], "visible": true, "points_visible": [true]},
//!            "pen.axis": {"kind": "line", "points": [[u1, v1], [u2, v2]], ...}, ...},
//!  "camera": {"K": [[fx, 0, cx], [0, fy, cy], [0, 0, 1]], "pose": [[4x4 world-to-camera]]},
//!  "objects": {"pen": [[4x4 object-to-world]], ...}}
//! ```
//! and `truth/parts/NNNNNN.png`, an 8-bit label image: each pixel holds the label of the role
//! region it shows (0 = none).
//!
//! Meaning of the fields:
//! - a role's `points` are pixels (`u` right, `v` down, pixel centres at `+0.5`): one for a
//!   point role, the line's two ends for a line role, five points on the curve for a conic;
//!   they are exact projections, also when hidden or outside the image;
//! - `points_visible[i]` is true when a pixel within two pixels of point `i` shows the role's
//!   object at a surface point within 1 cm of it (so it is in the image and not occluded);
//!   `visible` is true when all of them are;
//! - a selected association is correct when each of its points falls in its role's region of
//!   the parts map (interchangeable roles in either order) within `tolerance_px`, for the
//!   kernel's `roles` or for one of its `alternatives` (role tuples that state the same task
//!   equally well; the field is left out when empty — Sorting lists the block's other bottom
//!   corners, each with the slot corner it lands on);
//! - `object_ids` maps names to the ids of the library's per-pixel object buffer; the library
//!   also gives each pixel's object-frame surface point ([`crate::raster::RenderedImage`]).
//! - the cloth's surface points (and its roles) are its rest coordinates, its pose the
//!   placement of the flat cloth.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use vgs_geometry::pose::{to_rows, Matrix4Rows};

use crate::raster::RenderedImage;
use crate::world::motion::FPS;
use crate::world::Scene;

/// Version of the truth format written in `truth.json`.
pub const FORMAT_VERSION: u32 = 1;

/// One kernel and the roles it relates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KernelTruth {
    /// `p2p`, `p2l`, `l2l` or `p2c`.
    pub kind: String,
    /// Role names, in the kernel's role order.
    pub roles: Vec<String>,
    /// Other role tuples (same order) that state the same task equally well; a selection
    /// matching one of them is also correct. Absent (empty) for most tasks; Sorting lists the
    /// block's other three bottom corners, each with the slot corner it lands on.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub alternatives: Vec<Vec<String>>,
}

/// Static facts about a role.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoleInfo {
    /// Name of the object the role lies on.
    pub object: String,
    /// `point`, `line` or `conic`.
    pub kind: String,
    /// Label of its region in the parts maps.
    pub label: u8,
}

/// `truth.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneTruth {
    /// [`FORMAT_VERSION`].
    pub format_version: u32,
    /// Task name.
    pub task: String,
    /// Demonstrator name.
    pub demonstrator: String,
    /// Setting name.
    pub setting: String,
    /// Seed.
    pub seed: u64,
    /// Number of frames.
    pub frames: u32,
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Frames per second the motion is timed for.
    pub fps: f64,
    /// Label (as a decimal string) → role name.
    pub labels: BTreeMap<String, String>,
    /// Pixel tolerance of the region test.
    pub tolerance_px: f64,
    /// The task's kernels.
    pub kernels: Vec<KernelTruth>,
    /// Role name → static facts.
    pub roles: BTreeMap<String, RoleInfo>,
    /// Object name → id in the object buffer.
    pub object_ids: BTreeMap<String, u16>,
}

/// A role seen in one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoleTruth {
    /// `point`, `line` or `conic`.
    pub kind: String,
    /// Pixels of the role's points.
    pub points: Vec<[f64; 2]>,
    /// Whether all points are visible.
    pub visible: bool,
    /// Whether each point is visible.
    pub points_visible: Vec<bool>,
}

/// The camera of a frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CameraTruth {
    /// Intrinsics, row-major.
    #[serde(rename = "K")]
    pub k: [[f64; 3]; 3],
    /// World-to-camera pose, row-major 4×4.
    pub pose: Matrix4Rows,
}

/// One line of `truth.jsonl`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameTruth {
    /// Frame index.
    pub frame: u32,
    /// Role name → its view in this frame.
    pub roles: BTreeMap<String, RoleTruth>,
    /// Camera.
    pub camera: CameraTruth,
    /// Object name → object-to-world pose.
    pub objects: BTreeMap<String, Matrix4Rows>,
}

/// The scene-level truth of `scene`.
pub fn scene_truth(scene: &Scene) -> SceneTruth {
    let spec = &scene.spec;
    SceneTruth {
        format_version: FORMAT_VERSION,
        task: spec.task.name().into(),
        demonstrator: spec.demonstrator.name().into(),
        setting: spec.setting.name().into(),
        seed: spec.seed,
        frames: spec.frames,
        width: spec.width,
        height: spec.height,
        fps: FPS,
        labels: scene.roles.iter().map(|r| (r.label.to_string(), r.name.clone())).collect(),
        tolerance_px: scene.tolerance_px,
        kernels: scene
            .kernels
            .iter()
            .map(|k| KernelTruth {
                kind: k.kind.name().into(),
                roles: k.roles.clone(),
                alternatives: k.alternatives.clone(),
            })
            .collect(),
        roles: scene
            .roles
            .iter()
            .map(|r| {
                let info = RoleInfo {
                    object: scene.objects[r.object].name.clone(),
                    kind: r.kind.name().into(),
                    label: r.label,
                };
                (r.name.clone(), info)
            })
            .collect(),
        object_ids: scene.objects.iter().enumerate().map(|(i, o)| (o.name.clone(), (i + 1) as u16)).collect(),
    }
}

/// The truth of frame `frame`, given its render.
pub fn frame_truth(scene: &Scene, frame: u32, image: &RenderedImage) -> FrameTruth {
    let t = frame as f64;
    let views = scene.role_views(frame, image);
    let roles = scene
        .roles
        .iter()
        .zip(views)
        .map(|(role, view)| {
            let visible = view.visible();
            let truth = RoleTruth {
                kind: role.kind.name().into(),
                points: view.points.iter().map(|p| [p.x, p.y]).collect(),
                visible,
                points_visible: view.points_visible,
            };
            (role.name.clone(), truth)
        })
        .collect();
    FrameTruth {
        frame,
        roles,
        camera: CameraTruth { k: scene.camera.intrinsics.rows(), pose: to_rows(&scene.camera.world_to_camera) },
        objects: scene
            .objects
            .iter()
            .enumerate()
            .map(|(i, o)| (o.name.clone(), to_rows(&scene.object_pose(i, t))))
            .collect(),
    }
}

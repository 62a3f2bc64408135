//! The six task scenes and the scene builder that combines a task with a demonstrator and a
//! setting.
//!
//! | task | carried | target | kernels (role order) |
//! |---|---|---|---|
//! | `sorting` | a 5 cm label-printed block | a tray with a printed slot and an L mark | p2p `block.corner`, `slot.corner` |
//! | `insertion` | a printed pen | its cap, lying on the table | p2p `pen.tip`, `cap.opening`; l2l `pen.axis`, `cap.axis` |
//! | `folding` | the near-left cloth corner | the far-right cloth corner | p2p `cloth.corner`, `cloth.target_corner` |
//! | `screw` | a matte screwdriver | a screw head in a wooden board | p2p `screwdriver.tip`, `screw.head` |
//! | `edge` | a stylus | the front top edge of a ruler | p2l `stylus.tip`, `ruler.edge` |
//! | `rim` | a stylus | the rim of a round marker | p2c `stylus.tip`, `marker.rim` |
//!
//! Every role region is a few centimetres of the object around the point that must land (or
//! a band along the line/rim), so a pick inside it really is the task's association.

mod folding;
mod insertion;
mod rigid;

use std::path::PathBuf;
use std::sync::Arc;

use nalgebra::{Isometry3, Point3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use vgs_geometry::KernelKind;

use crate::raster::{LabelRegion, RegionShape, Texture};
use crate::spec::{Demonstrator, SceneSpec, Setting, Task};
use crate::world::cloth::ClothFold;
use crate::world::demonstrator::{self, Arm};
use crate::world::motion::{CarryPath, HumanMotion, Profile, Timing};
use crate::world::{settings, Carrier, KernelRoles, Placement, Role, RoleKind, Scene, SceneObject};
use crate::SimError;

/// Choices beyond the [`SceneSpec`] that don't change what the scene is about.
#[derive(Debug, Clone, Default)]
pub struct SceneOptions {
    /// A PNG/JPEG to use as the table texture (one copy per metre).
    pub table_image: Option<PathBuf>,
    /// Sub-frame renders per frame for motion blur (0 or 1 = none).
    pub motion_blur_samples: u32,
}

/// How the task's carried object moves.
pub(crate) enum TaskMotion {
    /// A rigid carry from `start` to `goal`, arcing `lift` metres up.
    Rigid { start: Isometry3<f64>, goal: Isometry3<f64>, lift: f64 },
    /// The cloth fold.
    Fold { cloth: ClothFold },
}

/// What a task contributes to a scene.
pub(crate) struct TaskLayout {
    pub motion: TaskMotion,
    /// Grip frame in the carried object's frame.
    pub grip: Isometry3<f64>,
    /// Width of the gripped part across the grip (metres).
    pub grip_width: f64,
    /// Where the camera looks.
    pub focus: Point3<f64>,
    /// The point the constraint closes on (spotlight and occluder aim here).
    pub goal_point: Point3<f64>,
}

/// The task's objects, roles and kernels under construction.
pub(crate) struct Build {
    pub objects: Vec<SceneObject>,
    pub roles: Vec<Role>,
    pub kernels: Vec<KernelRoles>,
}

impl Build {
    /// Adds an object; returns its index.
    pub fn add(&mut self, object: SceneObject) -> usize {
        self.objects.push(object);
        self.objects.len() - 1
    }

    /// Adds a role on object `object` with its region, also labelling that region on the
    /// `also` objects (which share `object`'s frame). Regions added first take precedence.
    pub fn role(
        &mut self,
        name: &str,
        object: usize,
        kind: RoleKind,
        points: Vec<Point3<f64>>,
        region: RegionShape,
        also: &[usize],
    ) {
        let label = (self.roles.len() + 1) as u8;
        for &o in std::iter::once(&object).chain(also) {
            self.objects[o].regions.push(LabelRegion { label, shape: region });
        }
        self.roles.push(Role { name: name.to_string(), object, label, kind, points, region });
    }

    /// Adds a kernel over the named roles.
    pub fn kernel(&mut self, kind: KernelKind, roles: &[&str]) {
        let roles = roles.iter().map(|r| r.to_string()).collect();
        self.kernels.push(KernelRoles { kind, roles, alternatives: Vec::new() });
    }

    /// Adds an equally correct role tuple to the last kernel added.
    pub fn alternative(&mut self, roles: &[&str]) {
        if let Some(kernel) = self.kernels.last_mut() {
            kernel.alternatives.push(roles.iter().map(|r| r.to_string()).collect());
        }
    }
}

/// FNV-1a of a stream name, so each random stream of a scene is independent of the others.
fn stream(seed: u64, name: &str) -> ChaCha8Rng {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in name.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
    }
    ChaCha8Rng::seed_from_u64(seed ^ h)
}

/// Builds the scene of `spec`.
pub fn build_scene(spec: &SceneSpec, options: &SceneOptions) -> Result<Scene, SimError> {
    spec.validate()?;
    let table_image = match &options.table_image {
        Some(path) => Some(Arc::new(Texture::from_file(path)?)),
        None => None,
    };
    let seed = spec.seed;
    let mut build = Build {
        objects: settings::environment(
            spec.setting == Setting::Background,
            table_image,
            &mut stream(seed, "background"),
        ),
        roles: Vec::new(),
        kernels: Vec::new(),
    };
    let target = if spec.setting == Setting::RandomTarget {
        settings::target_offset(&mut stream(seed, "target"))
    } else {
        Isometry3::identity()
    };
    let mut task_rng = stream(seed, spec.task.name());
    let layout = match spec.task {
        Task::Sorting => rigid::sorting(&mut build, &target, &mut task_rng),
        Task::Insertion => insertion::insertion(&mut build, &target, &mut task_rng),
        Task::Folding => folding::folding(&mut build, &target, &mut task_rng),
        Task::Screw => rigid::screw(&mut build, &target, &mut task_rng),
        Task::Edge => rigid::edge(&mut build, &target, &mut task_rng),
        Task::Rim => rigid::rim(&mut build, &target, &mut task_rng),
    };

    let last = (spec.frames - 1) as f64;
    let profile = match spec.demonstrator {
        Demonstrator::Human => Profile::Human(HumanMotion::draw(&mut stream(seed, "human-motion"))),
        Demonstrator::Robot => Profile::Robot,
    };
    let (start, end) = match spec.demonstrator {
        Demonstrator::Human => (0.08 * last, 0.80 * last),
        Demonstrator::Robot => (0.10 * last, 0.78 * last),
    };
    let out_of_view = spec.setting == Setting::OutOfView;
    let carrier = match layout.motion {
        TaskMotion::Rigid { start: from, goal, lift } => {
            let waypoints = if out_of_view {
                vec![from, settings::out_of_view_waypoint(&from, &goal), goal]
            } else {
                vec![from, goal]
            };
            let timing = Timing { start, end, legs: waypoints.len() - 1, profile };
            Carrier::Rigid(CarryPath { waypoints, lift, timing })
        }
        TaskMotion::Fold { mut cloth } => {
            if out_of_view {
                let home = cloth.placements[0];
                let mut away = home;
                away.translation.vector.x -= 0.5;
                cloth.placements = vec![home, away, home];
            }
            cloth.timing = Timing { start, end, legs: cloth.placements.len(), profile };
            Carrier::Fold(cloth)
        }
    };

    let mut body_rng = stream(seed, spec.demonstrator.name());
    let parts = match spec.demonstrator {
        Demonstrator::Human => demonstrator::human_hand(layout.grip_width, &mut body_rng),
        Demonstrator::Robot => demonstrator::robot_gripper(layout.grip_width, &mut body_rng),
    };
    for part in parts {
        build.add(SceneObject {
            name: part.name.into(),
            mesh: part.mesh,
            material: part.material,
            regions: vec![],
            placement: Placement::Gripped,
        });
    }
    let arm = (spec.demonstrator == Demonstrator::Robot).then(|| Arm::new(&mut body_rng));
    if let Some(arm) = &arm {
        build.add(SceneObject {
            name: "arm_column".into(),
            mesh: arm.column_mesh(),
            material: arm.material.clone(),
            regions: vec![],
            placement: Placement::Fixed(Isometry3::identity()),
        });
        for (link, (name, mesh)) in ["arm_upper", "arm_fore"].into_iter().zip(arm.link_meshes()).enumerate() {
            build.add(SceneObject {
                name: name.into(),
                mesh,
                material: arm.material.clone(),
                regions: vec![],
                placement: Placement::ArmLink(link),
            });
        }
    }

    let camera = settings::camera(
        spec.width,
        spec.height,
        &layout.focus,
        spec.setting == Setting::Camera,
        &mut stream(seed, "camera"),
    );
    let lighting =
        settings::lighting(spec.setting == Setting::Illumination, &layout.goal_point, &mut stream(seed, "light"));
    if spec.setting == Setting::Occlusion {
        build.add(settings::occluder(&camera, &layout.goal_point, last, &mut stream(seed, "occluder")));
    }

    Ok(Scene {
        spec: spec.clone(),
        objects: build.objects,
        carrier,
        grip: layout.grip,
        arm,
        roles: build.roles,
        kernels: build.kernels,
        camera,
        lighting,
        tolerance_px: 3.0,
        motion_blur_samples: options.motion_blur_samples.max(1),
    })
}

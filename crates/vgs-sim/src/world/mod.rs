//! The scene: objects, how each one is placed at any time, the camera and the lights, the
//! task's roles, and rendering a frame with its ground truth.

pub mod cloth;
pub mod demonstrator;
pub mod motion;
pub mod settings;

use std::borrow::Cow;

use nalgebra::{Isometry3, Point2, Point3};
use vgs_geometry::{Camera, ErrorVec, KernelKind};

use crate::raster::{self, DrawItem, LabelRegion, Lighting, Material, Mesh, RegionShape, RenderedImage};
use crate::spec::SceneSpec;
use cloth::ClothFold;
use demonstrator::Arm;
use motion::CarryPath;

/// How an object is placed at each time.
#[derive(Debug, Clone)]
pub enum Placement {
    /// Never moves.
    Fixed(Isometry3<f64>),
    /// The carried object: its pose is the carrier's.
    Carried,
    /// Part of the demonstrator's body, fixed in the grip frame.
    Gripped,
    /// The robot's upper arm (0) or forearm (1).
    ArmLink(usize),
    /// Moves through key poses at key frames (minimum-jerk between them), e.g. an occluder.
    Keyframed(Vec<(f64, Isometry3<f64>)>),
    /// The folding cloth (deformed every frame).
    Cloth,
}

/// One object of a scene.
#[derive(Debug, Clone)]
pub struct SceneObject {
    /// Name in the truth files.
    pub name: String,
    /// Mesh in the object frame (the rest mesh for the cloth).
    pub mesh: Mesh,
    /// Appearance.
    pub material: Material,
    /// Role regions on this object, first match wins.
    pub regions: Vec<LabelRegion>,
    /// Placement over time.
    pub placement: Placement,
}

/// What moves the carried object.
#[derive(Debug, Clone)]
pub enum Carrier {
    /// A rigid object carried along a path.
    Rigid(CarryPath),
    /// The cloth, folded.
    Fold(ClothFold),
}

/// The geometric kind of a role.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoleKind {
    /// One point.
    Point,
    /// A line, given by two points.
    Line,
    /// A conic, given by five points on it.
    Conic,
}

impl RoleKind {
    /// Name in the truth files.
    pub fn name(self) -> &'static str {
        match self {
            RoleKind::Point => "point",
            RoleKind::Line => "line",
            RoleKind::Conic => "conic",
        }
    }
}

/// One role of the task's correct association (e.g. `block.corner`).
#[derive(Debug, Clone)]
pub struct Role {
    /// Role name (`object.part`).
    pub name: String,
    /// Index of the object the role lies on.
    pub object: usize,
    /// Label in the parts maps (1-based).
    pub label: u8,
    /// Point, line or conic.
    pub kind: RoleKind,
    /// The role's points in the object's surface coordinates.
    pub points: Vec<Point3<f64>>,
    /// The region labelled with this role, surface coordinates.
    pub region: RegionShape,
}

/// One kernel of the task and the roles it relates, in the kernel's role order.
#[derive(Debug, Clone, PartialEq)]
pub struct KernelRoles {
    /// Kernel kind.
    pub kind: KernelKind,
    /// Role names in the kernel's role order.
    pub roles: Vec<String>,
    /// Other role tuples (same order) that state the same task equally well, e.g. each of the
    /// block's bottom corners with the slot corner it lands on: a selection matching one of them
    /// is also correct. Empty for most tasks.
    pub alternatives: Vec<Vec<String>>,
}

/// A role's points seen in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct RoleView {
    /// Pixel of each point (`NaN` for a point behind the camera).
    pub points: Vec<Point2<f64>>,
    /// Whether each point is in the image and not hidden.
    pub points_visible: Vec<bool>,
}

impl RoleView {
    /// Whether every point of the role is visible.
    pub fn visible(&self) -> bool {
        self.points_visible.iter().all(|&v| v)
    }
}

/// A pixel shows a role point when it shows the role's object at a surface point this close
/// (metres) to it, within [`VISIBILITY_WINDOW_PX`] pixels of the point's projection.
pub const VISIBILITY_RADIUS: f64 = 0.01;

/// Half size of the pixel window searched around a role point's projection (a window, not one
/// pixel, because thin tips such as a cone's apex cover less than a pixel).
pub const VISIBILITY_WINDOW_PX: i64 = 2;

/// A complete scene: a pure function of its [`SceneSpec`].
#[derive(Debug, Clone)]
pub struct Scene {
    /// What the scene was built from.
    pub spec: SceneSpec,
    /// Objects; object id `i + 1` in the id buffer is `objects[i]`.
    pub objects: Vec<SceneObject>,
    /// What moves the carried object.
    pub carrier: Carrier,
    /// The grip frame in the carried object's frame (the cloth corner frame for Folding).
    pub grip: Isometry3<f64>,
    /// The robot arm, for the robot demonstrator.
    pub arm: Option<Arm>,
    /// Roles of the task's correct association.
    pub roles: Vec<Role>,
    /// Kernels of the task.
    pub kernels: Vec<KernelRoles>,
    /// The camera (fixed over the video).
    pub camera: Camera,
    /// Lights and sensor.
    pub lighting: Lighting,
    /// A selected point counts as inside its role's region within this many pixels.
    pub tolerance_px: f64,
    /// Sub-frame renders averaged into each frame (1 = no motion blur).
    pub motion_blur_samples: u32,
}

impl Scene {
    /// The carried object's pose at frame `t` (the cloth's corner frame for Folding).
    pub fn carried_pose(&self, t: f64) -> Isometry3<f64> {
        match &self.carrier {
            Carrier::Rigid(path) => path.pose_at(t),
            Carrier::Fold(fold) => {
                let state = fold.state(t);
                state.pose * fold.corner_frame(&state)
            }
        }
    }

    /// Object `index`'s pose (object to world) at frame `t`.
    pub fn object_pose(&self, index: usize, t: f64) -> Isometry3<f64> {
        match &self.objects[index].placement {
            Placement::Fixed(pose) => *pose,
            Placement::Carried => self.carried_pose(t),
            Placement::Gripped => self.carried_pose(t) * self.grip,
            Placement::ArmLink(link) => match &self.arm {
                Some(arm) => {
                    let wrist = self.carried_pose(t) * self.grip * Point3::new(0.0, 0.0, demonstrator::WRIST_HEIGHT);
                    arm.link_poses(&wrist)[(*link).min(1)]
                }
                None => Isometry3::identity(),
            },
            Placement::Keyframed(keys) => keyframed_pose(keys, t),
            Placement::Cloth => match &self.carrier {
                Carrier::Fold(fold) => fold.state(t).pose,
                Carrier::Rigid(_) => Isometry3::identity(),
            },
        }
    }

    /// Object `index`'s mesh at frame `t` (the deformed cloth, or the rest mesh).
    pub fn object_mesh(&self, index: usize, t: f64) -> Cow<'_, Mesh> {
        let object = &self.objects[index];
        match (&object.placement, &self.carrier) {
            (Placement::Cloth, Carrier::Fold(fold)) => Cow::Owned(fold.deformed_mesh(&object.mesh, &fold.state(t))),
            _ => Cow::Borrowed(&object.mesh),
        }
    }

    /// World position at frame `t` of the point with surface coordinate `surface` on object
    /// `index`.
    pub fn surface_to_world(&self, index: usize, surface: &Point3<f64>, t: f64) -> Point3<f64> {
        let local = match (&self.objects[index].placement, &self.carrier) {
            (Placement::Cloth, Carrier::Fold(fold)) => fold.deform(surface, &fold.state(t)),
            _ => *surface,
        };
        self.object_pose(index, t) * local
    }

    /// Pixels of a role's points at frame `t` (`NaN` behind the camera).
    pub fn role_pixels(&self, role: &Role, t: f64) -> Vec<Point2<f64>> {
        role.points
            .iter()
            .map(|p| {
                self.camera
                    .project(&self.surface_to_world(role.object, p, t))
                    .unwrap_or_else(|| Point2::new(f64::NAN, f64::NAN))
            })
            .collect()
    }

    /// Renders frame `frame` (with motion blur when enabled).
    pub fn render(&self, frame: u32) -> RenderedImage {
        let mut image = RenderedImage::empty();
        self.render_into(frame, &mut image);
        image
    }

    /// [`Scene::render`] into `image`, reusing its buffers (for loops over many frames).
    pub fn render_into(&self, frame: u32, image: &mut RenderedImage) {
        let t = frame as f64;
        let noise_seed = self.spec.seed.wrapping_mul(0x100_0000_01B3) ^ frame as u64;
        self.render_at(t, noise_seed, image);
        let samples = self.motion_blur_samples.max(1);
        if samples > 1 {
            // Exposure spans the half frame before `t`; the truth buffers stay those at `t`.
            let mut sum: Vec<u32> = image.rgb.iter().map(|&b| b as u32).collect();
            for k in 1..samples {
                let mut sub = RenderedImage::empty();
                self.render_at(t - 0.5 * k as f64 / (samples - 1) as f64, noise_seed ^ k as u64, &mut sub);
                for (acc, b) in sum.iter_mut().zip(&sub.rgb) {
                    *acc += *b as u32;
                }
            }
            image.rgb = sum.iter().map(|&s| ((s + samples / 2) / samples) as u8).collect();
        }
    }

    fn render_at(&self, t: f64, noise_seed: u64, out: &mut RenderedImage) {
        let meshes: Vec<Cow<'_, Mesh>> = (0..self.objects.len()).map(|i| self.object_mesh(i, t)).collect();
        let items: Vec<DrawItem<'_>> = self
            .objects
            .iter()
            .enumerate()
            .map(|(i, o)| DrawItem {
                object_id: (i + 1) as u16,
                mesh: &meshes[i],
                pose: self.object_pose(i, t),
                material: &o.material,
                regions: &o.regions,
            })
            .collect();
        raster::render_into(&self.camera, &items, &self.lighting, self.spec.width, self.spec.height, noise_seed, out)
    }

    /// The roles' pixels and visibility at `frame`, given that frame's render.
    pub fn role_views(&self, frame: u32, image: &RenderedImage) -> Vec<RoleView> {
        let t = frame as f64;
        self.roles
            .iter()
            .map(|role| {
                let points = self.role_pixels(role, t);
                let points_visible = points
                    .iter()
                    .zip(&role.points)
                    .map(|(px, surface)| point_visible(image, (role.object + 1) as u16, px, surface))
                    .collect();
                RoleView { points, points_visible }
            })
            .collect()
    }

    /// The control error (pixels) of kernel `kernel` through the true association at frame
    /// `t`: the kernel's error function on the roles' exact pixels, in role order. `None` when
    /// the kernel index is out of range or the error is undefined (e.g. a degenerate conic).
    pub fn kernel_error(&self, kernel: usize, t: f64) -> Option<ErrorVec> {
        let k = self.kernels.get(kernel)?;
        let mut points = Vec::new();
        for name in &k.roles {
            let role = self.roles.iter().find(|r| &r.name == name)?;
            points.extend(self.role_pixels(role, t));
        }
        vgs_geometry::kernel_error(k.kind, &points).ok()
    }

    /// Index of the object named `name`.
    pub fn object_index(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }
}

/// Whether a pixel within [`VISIBILITY_WINDOW_PX`] of `px` shows object `id` at a surface point within
/// [`VISIBILITY_RADIUS`] of `surface`.
fn point_visible(image: &RenderedImage, id: u16, px: &Point2<f64>, surface: &Point3<f64>) -> bool {
    if !px.x.is_finite() || !px.y.is_finite() {
        return false;
    }
    let (cx, cy) = (px.x.floor() as i64, px.y.floor() as i64);
    for dy in -VISIBILITY_WINDOW_PX..=VISIBILITY_WINDOW_PX {
        for dx in -VISIBILITY_WINDOW_PX..=VISIBILITY_WINDOW_PX {
            let Some(i) = image.index(cx + dx, cy + dy) else {
                continue;
            };
            if image.object_id[i] != id {
                continue;
            }
            let s = image.surface[i];
            let d = Point3::new(s[0] as f64, s[1] as f64, s[2] as f64) - surface;
            if d.norm() <= VISIBILITY_RADIUS {
                return true;
            }
        }
    }
    false
}

/// Pose through key poses at key frames, minimum-jerk between consecutive keys.
fn keyframed_pose(keys: &[(f64, Isometry3<f64>)], t: f64) -> Isometry3<f64> {
    let Some(first) = keys.first() else {
        return Isometry3::identity();
    };
    if t <= first.0 {
        return first.1;
    }
    for pair in keys.windows(2) {
        let ((t0, a), (t1, b)) = (pair[0], pair[1]);
        if t <= t1 {
            let s = vgs_geometry::motion::minimum_jerk((t - t0) / (t1 - t0).max(1e-9));
            return vgs_geometry::motion::interpolate_pose(&a, &b, s);
        }
    }
    keys.last().map_or(first.1, |k| k.1)
}

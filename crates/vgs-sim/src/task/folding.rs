//! Folding: a cloth folded so its near-left corner lands on the far-right corner (p2p on a
//! deformable object). Roles are in the cloth's rest coordinates (see `world::cloth`).

use std::sync::Arc;

use nalgebra::{Isometry3, Point3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use vgs_geometry::KernelKind;

use super::rigid::{jitter, object, pose_deg};
use super::{Build, TaskLayout, TaskMotion};
use crate::raster::texture::PerlinNoise;
use crate::raster::{Material, RegionShape, Texture};
use crate::world::cloth::ClothFold;
use crate::world::motion::{Profile, Timing};
use crate::world::{Placement, RoleKind};

/// Grid cells along each side of the cloth mesh.
const CELLS: usize = 24;

/// Depth of the gingham's checks (1 = the darkest check is the base colour). At full depth the
/// ≈ 250 check corners of the flat, lit half of the cloth outrank everything else, so the 60
/// strongest keypoints of a frame missed the lifted, shaded flap and the pinched corner in up
/// to 42 % of the frames; printed pale, the cloth keeps its checks but its outline, corners and
/// fold stand out (vgs-eval coverage: 100 % on seeds 1–4).
const CHECK_CONTRAST: f32 = 0.25;

pub(super) fn folding(build: &mut Build, target: &Isometry3<f64>, rng: &mut ChaCha8Rng) -> TaskLayout {
    let size = 0.22;
    let home = jitter(target * pose_deg(0.0, 0.08, 0.0005, 0.0, 0.0, 0.0), 0.015, 10.0, rng);
    let cloth = ClothFold {
        size,
        placements: vec![home],
        timing: Timing { start: 0.0, end: 1.0, legs: 1, profile: Profile::Robot },
        curl: 0.35,
    };
    // Gingham: two crossing stripe sets over a woven grain, printed pale (CHECK_CONTRAST).
    let base = [rng.random_range(0.5..0.9), rng.random_range(0.1..0.4), rng.random_range(0.1..0.5)];
    let weave = PerlinNoise::new(32, rng.random());
    let gingham = Texture::from_fn(256, move |u, v| {
        let stripes = |t: f32| if (t * 8.0).fract() < 0.5 { 1.0 } else { 0.0 };
        let dark = CHECK_CONTRAST * 0.5 * (stripes(u) + stripes(v));
        let k = 1.0 + 0.06 * weave.at(u, v);
        [0, 1, 2].map(|c| (0.95 - dark * (0.95 - base[c])) * k)
    });
    let mesh = cloth.rest_mesh(CELLS);
    let cloth_index =
        build.add(object("cloth", mesh, Material::new(Arc::new(gingham), (1.0 / size) as f32), Placement::Cloth));

    let (corner, far) = (cloth.moving_corner(), cloth.target_corner());
    build.role(
        "cloth.corner",
        cloth_index,
        RoleKind::Point,
        vec![corner],
        RegionShape::Sphere { centre: corner, radius: 0.03 },
        &[],
    );
    build.role(
        "cloth.target_corner",
        cloth_index,
        RoleKind::Point,
        vec![far],
        RegionShape::Sphere { centre: far, radius: 0.03 },
        &[],
    );
    build.kernel(KernelKind::P2p, &["cloth.corner", "cloth.target_corner"]);

    // The hand pinches 2.5 cm in from the corner, palm a few centimetres up, arm to the left.
    let grip = Isometry3::translation(0.025, 0.025, 0.035)
        * Isometry3::rotation(nalgebra::Vector3::z() * std::f64::consts::FRAC_PI_2);
    TaskLayout {
        motion: TaskMotion::Fold { cloth },
        grip,
        grip_width: 0.0,
        focus: home * Point3::new(0.0, 0.0, 0.02),
        goal_point: home * far,
    }
}

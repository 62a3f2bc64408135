//! Insertion: a pen pushed into its cap — tip onto opening (p2p), axis onto axis (l2l).
//!
//! The cap lies on the table with its opening towards the approaching pen; its frame has the
//! origin at the centre of the opening and `+x` along the cap. The pen's frame has the origin
//! at the tip and the body along `−x`, so the goal pose of the pen *is* the cap's frame. The
//! axis roles are two points on each centre line, inside the bodies: their pixels show the
//! near surface of the pen or cap, within a body radius of the axis.
//!
//! The human's axis (l2l) error does not fall smoothly: the pen starts 6 cm to the cap's −y
//! side and arcs 3 cm up, which from the default camera carries it across the cap's line of
//! sight, so the true l2l error starts at 11–40 px, dips to 2–10 px at frames 30–50, rises to
//! 21–32 px and then closes (render seeds 1–8; `--example truth_inspect`). A start on the
//! +y side without the arc makes it fall from 70–130 px, but Insertion learned no better
//! there and its p2p kernel worse (measured in session 18, vgs-learn's crate docs), so the
//! world stays as it is.

use std::sync::Arc;

use nalgebra::{Isometry3, Point3, UnitQuaternion};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use vgs_geometry::KernelKind;

use super::rigid::{jitter, object, pose_deg};
use super::{Build, TaskLayout, TaskMotion};
use crate::raster::texture::{label_texture, PerlinNoise};
use crate::raster::{Material, Mesh, RegionShape, Texture};
use crate::world::{Placement, RoleKind};

/// `+z` meshes turned to lie along `+x`.
fn along_x() -> Isometry3<f64> {
    Isometry3::rotation(UnitQuaternion::from_euler_angles(0.0, std::f64::consts::FRAC_PI_2, 0.0).scaled_axis())
}

pub(super) fn insertion(build: &mut Build, target: &Isometry3<f64>, rng: &mut ChaCha8Rng) -> TaskLayout {
    let (cap_r, cap_len, pen_r, pen_len, cone_len) = (0.0068, 0.058, 0.005, 0.135, 0.016);
    let cap_pose = target * pose_deg(0.07, 0.05, cap_r, 0.0, 0.0, -8.0);

    // Cap: texture rows v < 0.85 are the coloured body, v ≥ 0.88 the dark opening; the front
    // disc's texture coordinates are moved into the dark rows.
    let colour = [rng.random_range(0.05..0.3), rng.random_range(0.2..0.5), rng.random_range(0.5..0.9)];
    let grain = PerlinNoise::new(8, rng.random());
    let cap_texture = Texture::from_fn(128, move |u, v| {
        if v >= 0.87 {
            [0.04, 0.04, 0.05]
        } else {
            let k = 1.0 + 0.12 * grain.fbm(u, v, 3);
            colour.map(|c| c * k)
        }
    });
    let repeats = 1.0 / 0.07f32;
    let mut cap_mesh = Mesh::cylinder(cap_r, cap_len, 24);
    for v in &mut cap_mesh.vertices {
        if v.normal[2] < -0.99 {
            v.uv = [0.01, 0.94 / repeats];
        }
    }
    let mut cap_mesh = cap_mesh.transformed(&along_x());
    // A pocket clip along the top of the cap.
    cap_mesh.append(&Mesh::cuboid([0.04, 0.003, 0.002]).transformed(&Isometry3::translation(0.03, 0.0, cap_r + 0.001)));
    let cap =
        build.add(object("cap", cap_mesh, Material::new(Arc::new(cap_texture), repeats), Placement::Fixed(cap_pose)));

    let accent = [rng.random_range(0.6..0.95), rng.random_range(0.1..0.6), rng.random_range(0.05..0.3)];
    let print = label_texture(256, [0.9, 0.9, 0.88], [0.05; 3], accent, rng.random());
    let tip_to_body = Isometry3::translation(-cone_len, 0.0, 0.0) * along_x();
    let mut pen_mesh = Mesh::cone(pen_r, cone_len, 20).transformed(&tip_to_body);
    pen_mesh.append(
        &Mesh::cylinder(pen_r, pen_len - cone_len, 20)
            .transformed(&(Isometry3::translation(-pen_len, 0.0, 0.0) * along_x())),
    );
    let pen = build.add(object("pen", pen_mesh, Material::new(Arc::new(print), 7.0), Placement::Carried));

    let origin = Point3::origin();
    build.role(
        "pen.tip",
        pen,
        RoleKind::Point,
        vec![origin],
        RegionShape::Sphere { centre: origin, radius: 0.015 },
        &[],
    );
    build.role(
        "cap.opening",
        cap,
        RoleKind::Point,
        vec![origin],
        RegionShape::Sphere { centre: origin, radius: 0.013 },
        &[],
    );
    let pen_axis = RegionShape::Capsule { a: Point3::new(-pen_len, 0.0, 0.0), b: origin, radius: 0.01 };
    build.role(
        "pen.axis",
        pen,
        RoleKind::Line,
        vec![Point3::new(-0.025, 0.0, 0.0), Point3::new(-0.06, 0.0, 0.0)],
        pen_axis,
        &[],
    );
    let cap_axis = RegionShape::Capsule { a: origin, b: Point3::new(cap_len, 0.0, 0.0), radius: 0.012 };
    build.role(
        "cap.axis",
        cap,
        RoleKind::Line,
        vec![Point3::new(0.02, 0.0, 0.0), Point3::new(0.05, 0.0, 0.0)],
        cap_axis,
        &[],
    );
    build.kernel(KernelKind::P2p, &["pen.tip", "cap.opening"]);
    build.kernel(KernelKind::L2l, &["pen.axis", "cap.axis"]);

    let start = jitter(cap_pose * pose_deg(-0.19, -0.06, 0.035, 0.0, 8.0, 25.0), 0.025, 12.0, rng);
    let goal = cap_pose;
    let m = (start.translation.vector + goal.translation.vector) / 2.0;
    TaskLayout {
        motion: TaskMotion::Rigid { start, goal, lift: 0.03 },
        grip: Isometry3::translation(-0.105, 0.0, pen_r),
        grip_width: 2.0 * pen_r,
        focus: Point3::new(m.x, m.y, 0.02),
        goal_point: goal * origin,
    }
}

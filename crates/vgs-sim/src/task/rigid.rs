//! The rigid-carry tasks: Sorting, Screw, Edge and Rim.

use std::f64::consts::PI;
use std::sync::Arc;

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use vgs_geometry::KernelKind;

use super::{Build, TaskLayout, TaskMotion};
use crate::raster::texture::{label_texture, matte_texture, stripe_texture};
use crate::raster::{Material, Mesh, RegionShape, Texture};
use crate::world::{Placement, RoleKind, SceneObject};

/// A pose from a position and roll–pitch–yaw in degrees.
pub(super) fn pose_deg(x: f64, y: f64, z: f64, roll: f64, pitch: f64, yaw: f64) -> Isometry3<f64> {
    vgs_geometry::pose::from_xyz_rpy(x, y, z, roll.to_radians(), pitch.to_radians(), yaw.to_radians())
}

/// `nominal` moved by up to `±reach` metres in x and y and `±turn` degrees about z.
pub(super) fn jitter(nominal: Isometry3<f64>, reach: f64, turn: f64, rng: &mut ChaCha8Rng) -> Isometry3<f64> {
    let offset = pose_deg(
        rng.random_range(-reach..reach),
        rng.random_range(-reach..reach),
        0.0,
        0.0,
        0.0,
        rng.random_range(-turn..turn),
    );
    Isometry3::from_parts(
        Translation3::from(nominal.translation.vector + offset.translation.vector),
        offset.rotation * nominal.rotation,
    )
}

pub(super) fn object(name: &str, mesh: Mesh, material: Material, placement: Placement) -> SceneObject {
    SceneObject { name: name.into(), mesh, material, regions: vec![], placement }
}

fn midpoint(a: &Isometry3<f64>, b: &Isometry3<f64>, z: f64) -> Point3<f64> {
    let m = (a.translation.vector + b.translation.vector) / 2.0;
    Point3::new(m.x, m.y, z)
}

/// The tray top print: a blue-grey tray, the dark slot where the block lands and a bright L
/// mark whose inner corner is where the block's corner lands. `side` is the tray side, `half`
/// the block's half side (metres, tray frame centred).
fn tray_texture(side: f64, half: f64, seed: u64) -> Texture {
    let grain = crate::raster::texture::PerlinNoise::new(8, seed);
    Texture::from_fn(256, |u, v| {
        let (x, y) = ((u as f64 - 0.5) * side, (v as f64 - 0.5) * side);
        let in_slot = x.abs() <= half && y.abs() <= half;
        let band = 0.01;
        let in_l = (x < -half && x >= -half - band && y >= -half - band && y <= 0.0)
            || (y < -half && y >= -half - band && x >= -half - band && x <= 0.0);
        let shade = 1.0 + 0.08 * grain.fbm(u, v, 3);
        let c = if in_l {
            [0.95, 0.8, 0.1]
        } else if in_slot {
            [0.12, 0.12, 0.14]
        } else {
            [0.35, 0.45, 0.6]
        };
        c.map(|k| k * shade)
    })
}

/// Sorting: a label-printed 5 cm block carried onto the slot of a tray (p2p).
pub(super) fn sorting(build: &mut Build, target: &Isometry3<f64>, rng: &mut ChaCha8Rng) -> TaskLayout {
    let (side, half, tray_h) = (0.14, 0.0275, 0.008);
    let tray_pose = target * pose_deg(0.08, 0.06, 0.0, 0.0, 0.0, -10.0);
    let tray_mesh = Mesh::cuboid([side, side, tray_h]).transformed(&Isometry3::translation(0.0, 0.0, tray_h / 2.0));
    let tray_material = Material::new(Arc::new(tray_texture(side, half, rng.random())), (1.0 / side) as f32);
    let tray = build.add(object("tray", tray_mesh, tray_material, Placement::Fixed(tray_pose)));

    let paper = [rng.random_range(0.8..0.95), rng.random_range(0.8..0.95), rng.random_range(0.75..0.9)];
    let accent = [rng.random_range(0.5..0.95), rng.random_range(0.1..0.4), rng.random_range(0.1..0.5)];
    let label = label_texture(256, paper, [0.08, 0.08, 0.1], accent, rng.random());
    let block_mesh = Mesh::cuboid([2.0 * half; 3]).transformed(&Isometry3::translation(0.0, 0.0, half));
    let block =
        build.add(object("block", block_mesh, Material::new(Arc::new(label), (0.5 / half) as f32), Placement::Carried));

    // The label's paper on the shaded side faces has the wood's luma, so grey detectors miss
    // the bottom corners; a dark base band printed on every side face makes them grey corners,
    // but Sorting learned no better with it (session 19, vgs-learn docs): the slot corner lies
    // under the block at the goal, so the true pair still ends 10–13 px apart.

    // The block's four bottom corners and the slot corners they land on. The first pair (the
    // corner the L mark points at) is the kernel's roles; each other pair closes the same task
    // as well — a square block in a square slot gives the demonstrator's error no way to tell
    // them apart — so it is listed as an equally correct alternative.
    let names = [
        ("block.corner", "slot.corner"),
        ("block.corner.2", "slot.corner.2"),
        ("block.corner.3", "slot.corner.3"),
        ("block.corner.4", "slot.corner.4"),
    ];
    let signs = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    for (&(block_role, slot_role), &(sx, sy)) in names.iter().zip(&signs) {
        let corner = Point3::new(sx * half, sy * half, 0.0);
        build.role(
            block_role,
            block,
            RoleKind::Point,
            vec![corner],
            RegionShape::Sphere { centre: corner, radius: 0.02 },
            &[],
        );
        let landing = Point3::new(sx * half, sy * half, tray_h);
        build.role(
            slot_role,
            tray,
            RoleKind::Point,
            vec![landing],
            RegionShape::Sphere { centre: landing, radius: 0.02 },
            &[],
        );
    }
    build.kernel(KernelKind::P2p, &["block.corner", "slot.corner"]);
    for &(block_role, slot_role) in &names[1..] {
        build.alternative(&[block_role, slot_role]);
    }

    let start = jitter(pose_deg(-0.17, -0.02, 0.0, 0.0, 0.0, 25.0), 0.03, 15.0, rng);
    let goal = tray_pose * Isometry3::translation(0.0, 0.0, tray_h);
    TaskLayout {
        motion: TaskMotion::Rigid { start, goal, lift: 0.06 },
        grip: Isometry3::translation(0.0, 0.012, 2.0 * half),
        grip_width: 2.0 * half,
        focus: midpoint(&start, &goal, 0.03),
        goal_point: goal * Point3::new(-half, -half, 0.0),
    }
}

/// Screw: a low-texture screwdriver whose tip is brought onto a screw head (p2p).
pub(super) fn screw(build: &mut Build, target: &Isometry3<f64>, rng: &mut ChaCha8Rng) -> TaskLayout {
    let board_h = 0.03;
    let board_pose = target * pose_deg(0.07, 0.06, 0.0, 0.0, 0.0, 8.0);
    let wood = stripe_texture(256, 7, [0.7, 0.55, 0.35], [0.6, 0.45, 0.28], 0.3, rng.random());
    let board_mesh = Mesh::cuboid([0.09, 0.09, board_h]).transformed(&Isometry3::translation(0.0, 0.0, board_h / 2.0));
    let board =
        build.add(object("board", board_mesh, Material::new(Arc::new(wood), 8.0), Placement::Fixed(board_pose)));
    let metal = matte_texture(32, [0.6, 0.6, 0.62], rng.random());
    let head_mesh = Mesh::cylinder(0.0065, 0.002, 24).transformed(&Isometry3::translation(0.0, 0.0, board_h));
    let head =
        build.add(object("screw", head_mesh, Material::new(Arc::new(metal), 10.0), Placement::Fixed(board_pose)));
    let slot_mesh =
        Mesh::cuboid([0.010, 0.0016, 0.0006]).transformed(&Isometry3::translation(0.0, 0.0, board_h + 0.0021));
    let slot = build.add(object(
        "screw_slot",
        slot_mesh,
        Material::new(Arc::new(Texture::solid([0.08; 3])), 1.0),
        Placement::Fixed(board_pose),
    ));

    // The screwdriver: frame at the tip, +z up the tool. Matte, nearly textureless.
    let mut shaft = Mesh::frustum(0.0009, 0.0025, 0.008, 12);
    shaft.append(&Mesh::cylinder(0.0025, 0.075, 12).transformed(&Isometry3::translation(0.0, 0.0, 0.008)));
    let steel = Material::new(Arc::new(matte_texture(32, [0.55, 0.56, 0.58], rng.random())), 10.0);
    let tool = build.add(object("screwdriver", shaft, steel, Placement::Carried));
    let handle_colour = [rng.random_range(0.6..0.9), rng.random_range(0.1..0.3), rng.random_range(0.05..0.2)];
    let handle_mesh = Mesh::frustum(0.011, 0.013, 0.1, 20).transformed(&Isometry3::translation(0.0, 0.0, 0.083));
    build.add(object(
        "screwdriver_handle",
        handle_mesh,
        Material::new(Arc::new(matte_texture(32, handle_colour, rng.random())), 10.0),
        Placement::Carried,
    ));

    let tip = Point3::origin();
    build.role(
        "screwdriver.tip",
        tool,
        RoleKind::Point,
        vec![tip],
        RegionShape::Sphere { centre: tip, radius: 0.015 },
        &[],
    );
    let top = Point3::new(0.0, 0.0, board_h + 0.002);
    build.role(
        "screw.head",
        head,
        RoleKind::Point,
        vec![top],
        RegionShape::Sphere { centre: top, radius: 0.015 },
        &[board, slot],
    );
    build.kernel(KernelKind::P2p, &["screwdriver.tip", "screw.head"]);

    let start = jitter(pose_deg(-0.15, -0.03, 0.07, -20.0, 15.0, 0.0), 0.03, 15.0, rng);
    let goal = board_pose * Isometry3::translation(0.0, 0.0, board_h + 0.002);
    TaskLayout {
        motion: TaskMotion::Rigid { start, goal, lift: 0.04 },
        grip: Isometry3::translation(0.0, 0.0, 0.183),
        grip_width: 0.026,
        focus: midpoint(&start, &goal, 0.05),
        goal_point: goal * Point3::origin(),
    }
}

/// A printed stylus: frame at the tip, `+z` up the tool (Edge and Rim).
fn stylus(build: &mut Build, rng: &mut ChaCha8Rng) -> usize {
    let mut mesh = Mesh::cone(0.005, 0.012, 16).transformed(&pose_deg(0.0, 0.0, 0.012, 180.0, 0.0, 0.0));
    mesh.append(&Mesh::cylinder(0.005, 0.13, 16).transformed(&Isometry3::translation(0.0, 0.0, 0.012)));
    let accent = [rng.random_range(0.1..0.5), rng.random_range(0.3..0.8), rng.random_range(0.2..0.9)];
    let print = label_texture(128, [0.92, 0.92, 0.9], [0.05; 3], accent, rng.random());
    build.add(object("stylus", mesh, Material::new(Arc::new(print), 9.0), Placement::Carried))
}

/// How the stylus of Edge and Rim moves and is held: from `start` to `goal`, gripped 11 cm up.
fn stylus_layout(start: Isometry3<f64>, goal: Isometry3<f64>) -> TaskLayout {
    TaskLayout {
        motion: TaskMotion::Rigid { start, goal, lift: 0.04 },
        grip: Isometry3::translation(0.0, 0.0, 0.11),
        grip_width: 0.01,
        focus: midpoint(&start, &goal, 0.04),
        goal_point: goal * Point3::origin(),
    }
}

/// Edge: a stylus tip brought onto the straight front top edge of a ruler (p2l).
pub(super) fn edge(build: &mut Build, target: &Isometry3<f64>, rng: &mut ChaCha8Rng) -> TaskLayout {
    let (length, width, height) = (0.30, 0.035, 0.004);
    let ruler_pose = target * pose_deg(0.04, 0.05, 0.0, 0.0, 0.0, -6.0);
    let ticks = Texture::from_fn(256, |u, v| {
        let cm = (u * 20.0).fract();
        let long = (u * 4.0).fract() < 0.012;
        let tick = (cm < 0.06 && v < 0.06) || (long && v < 0.11);
        if tick {
            [0.08; 3]
        } else {
            [0.86, 0.82, 0.6]
        }
    });
    let mesh = Mesh::cuboid([length, width, height]).transformed(&Isometry3::translation(0.0, 0.0, height / 2.0));
    let ruler = build.add(object("ruler", mesh, Material::new(Arc::new(ticks), 5.0), Placement::Fixed(ruler_pose)));
    let tool = stylus(build, rng);

    let tip = Point3::origin();
    build.role("stylus.tip", tool, RoleKind::Point, vec![tip], RegionShape::Sphere { centre: tip, radius: 0.015 }, &[]);
    let (y, z) = (-width / 2.0, height);
    let ends = vec![Point3::new(-0.10, y, z), Point3::new(0.10, y, z)];
    let band =
        RegionShape::Capsule { a: Point3::new(-length / 2.0, y, z), b: Point3::new(length / 2.0, y, z), radius: 0.006 };
    build.role("ruler.edge", ruler, RoleKind::Line, ends, band, &[]);
    build.kernel(KernelKind::P2l, &["stylus.tip", "ruler.edge"]);

    let along = rng.random_range(-0.05..0.05);
    let goal = ruler_pose * pose_deg(along, y, z, -10.0, 0.0, 0.0);
    // The tip starts low and well in front of the edge: from 6 cm up and 11 cm in front (the
    // layout until session 5) the two offsets cancelled in the image, so the tip began 21 px
    // from the edge's line and the demonstration's p2l error barely changed (21 → 3 → 28 → 0).
    // The carry's 4 cm lift still brings the tip onto the edge's line of sight halfway: the
    // true error reads 93 px at the start, 3.7 px at frame 60 of 150, then stays near 0 while
    // the tip slides along the edge. Without the lift it falls over the whole approach (93 →
    // 36 → 8.5 → 1.6 px at frames 0, 60, 90, 100), but Edge learned no better (session 19,
    // vgs-learn docs), so the lift stays.
    let start = jitter(ruler_pose * pose_deg(-0.13, -0.16, 0.015, -30.0, 15.0, 0.0), 0.03, 15.0, rng);
    stylus_layout(start, goal)
}

/// Rim: a stylus tip brought onto the circular rim of a round marker (p2c).
pub(super) fn rim(build: &mut Build, target: &Isometry3<f64>, rng: &mut ChaCha8Rng) -> TaskLayout {
    let (radius, height) = (0.04, 0.006);
    let marker_pose = target * pose_deg(0.06, 0.06, 0.0, 0.0, 0.0, 0.0);
    let print_seed = rng.random();
    let grain = crate::raster::texture::PerlinNoise::new(6, print_seed);
    // The top disc's texture coordinates are its (x, y) in metres; one repeat spans 0.1 m.
    let print = Texture::from_fn(256, move |u, v| {
        let (x, y) = (u as f64 * 0.1, v as f64 * 0.1);
        let (x, y) = (if x > 0.05 { x - 0.1 } else { x }, if y > 0.05 { y - 0.1 } else { y });
        let r = (x * x + y * y).sqrt();
        let shade = 1.0 + 0.05 * grain.at(u, v);
        let c = if r > radius - 0.006 {
            [0.1, 0.1, 0.12]
        } else if r > 0.018 && r < 0.022 || (x.abs() < 0.0015 || y.abs() < 0.0015) && r < 0.03 {
            [0.75, 0.15, 0.1]
        } else {
            [0.93, 0.93, 0.9]
        };
        c.map(|k| k * shade)
    });
    let mesh = Mesh::cylinder(radius, height, 48);
    let marker = build.add(object("marker", mesh, Material::new(Arc::new(print), 10.0), Placement::Fixed(marker_pose)));
    let tool = stylus(build, rng);

    let tip = Point3::origin();
    build.role("stylus.tip", tool, RoleKind::Point, vec![tip], RegionShape::Sphere { centre: tip, radius: 0.015 }, &[]);
    let phase = rng.random_range(0.0..2.0 * PI / 5.0);
    let points = (0..5)
        .map(|k| {
            let a = phase + 2.0 * PI * k as f64 / 5.0;
            Point3::new(radius * a.cos(), radius * a.sin(), height)
        })
        .collect();
    let band = RegionShape::Ring { centre: Point3::new(0.0, 0.0, height), radius, half_width: 0.006 };
    build.role("marker.rim", marker, RoleKind::Conic, points, band, &[]);
    build.kernel(KernelKind::P2c, &["stylus.tip", "marker.rim"]);

    // Front-left of the rim: from the default camera its outline there runs along the
    // stylus, so stylus points above the tip also lie on the rim's image ellipse at the goal.
    // A landing at the front (255–285°) avoids that but makes the tip cross the ellipse on the
    // way; Rim learned no better with it (session 19, vgs-learn docs).
    let angle = rng.random_range(200.0..250.0f64).to_radians();
    let landing = Vector3::new(radius * angle.cos(), radius * angle.sin(), height);
    let goal = marker_pose
        * Isometry3::from_parts(
            Translation3::from(landing),
            UnitQuaternion::from_euler_angles(-10f64.to_radians(), 0.0, 0.0),
        );
    let start = jitter(marker_pose * pose_deg(-0.16, -0.08, 0.07, -30.0, 15.0, 0.0), 0.03, 15.0, rng);
    stylus_layout(start, goal)
}

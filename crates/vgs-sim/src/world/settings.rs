//! The environment around a task and how each setting changes it: table and wall, camera,
//! lights, the passing occluder, the randomised target, the out-of-view detour.
//!
//! | setting | what changes (drawn from the seed) |
//! |---|---|
//! | `default` | nothing: wood table, camera in front and above, sun + ambient light |
//! | `background` | the table texture (marble, blue fabric or tiles instead of wood) |
//! | `random-target` | target moved up to ±7 cm on the table and turned up to ±35° |
//! | `camera` | camera moved up to ±12 cm, aimed up to ±4 cm off, rolled up to ±10°, field of view ±10 % |
//! | `occlusion` | a board glides in front of the goal, stays over it for ≈12 % of the video, leaves |
//! | `out-of-view` | the object is carried ≈45 cm sideways out of the frame and back |
//! | `illumination` | a spotlight on the goal, sensor gain ×1.4 and a warmer ambient light |

use std::f64::consts::PI;
use std::sync::Arc;

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use vgs_geometry::{Camera, Intrinsics};

use super::{Placement, SceneObject};
use crate::raster::texture::{checker_texture, matte_texture, noise_texture, stripe_texture};
use crate::raster::{Lighting, Material, Mesh, Spotlight, Texture};

/// Horizontal field of view of the default camera, radians.
pub const DEFAULT_HFOV: f64 = 50.0 * PI / 180.0;

/// Where the default camera stands relative to the point it looks at.
const EYE_OFFSET: [f64; 3] = [0.0, -0.50, 0.40];

/// The table top texture: wood by default, one of three others for `background`.
pub fn table_texture(alternative: bool, rng: &mut ChaCha8Rng) -> (Texture, f32) {
    if !alternative {
        return (stripe_texture(512, 14, [0.56, 0.40, 0.24], [0.47, 0.31, 0.17], 0.06, rng.random()), 1.2);
    }
    match rng.random_range(0..3) {
        0 => (noise_texture(512, 6, [0.85, 0.85, 0.82], [0.55, 0.56, 0.6], rng.random()), 1.2),
        1 => (noise_texture(256, 24, [0.12, 0.2, 0.45], [0.2, 0.3, 0.6], rng.random()), 3.0),
        _ => (checker_texture(256, 4, [0.8, 0.78, 0.72], [0.35, 0.33, 0.3]), 2.5),
    }
}

/// The table (1.4 × 1.0 m, top at `z = 0`) and the wall behind it, with an optional
/// user-supplied table texture.
pub fn environment(alternative: bool, table_image: Option<Arc<Texture>>, rng: &mut ChaCha8Rng) -> Vec<SceneObject> {
    let (drawn, repeats) = table_texture(alternative, rng);
    let table_material = match table_image {
        Some(t) => Material::new(t, 1.0),
        None => Material::new(Arc::new(drawn), repeats),
    };
    let wall_material = Material::new(Arc::new(matte_texture(64, [0.78, 0.8, 0.82], rng.random())), 1.0);
    let wall_pose = Isometry3::from_parts(
        nalgebra::Translation3::new(0.0, 0.62, 0.4),
        UnitQuaternion::from_euler_angles(PI / 2.0, 0.0, 0.0),
    );
    vec![
        SceneObject {
            name: "table".into(),
            mesh: Mesh::grid(1.4, 1.0, 1, 1),
            material: table_material,
            regions: vec![],
            placement: Placement::Fixed(Isometry3::translation(0.0, 0.12, 0.0)),
        },
        SceneObject {
            name: "wall".into(),
            mesh: Mesh::grid(1.4, 0.8, 1, 1),
            material: wall_material,
            regions: vec![],
            placement: Placement::Fixed(wall_pose),
        },
    ]
}

/// The default camera for a scene centred on `focus`, or a moved one for `camera`.
pub fn camera(width: u32, height: u32, focus: &Point3<f64>, moved: bool, rng: &mut ChaCha8Rng) -> Camera {
    let mut eye = focus + Vector3::from(EYE_OFFSET);
    let mut target = *focus;
    let mut hfov = DEFAULT_HFOV;
    let mut roll = 0.0;
    if moved {
        eye +=
            Vector3::new(rng.random_range(-0.12..0.12), rng.random_range(-0.08..0.08), rng.random_range(-0.08..0.08));
        target += Vector3::new(rng.random_range(-0.04..0.04), rng.random_range(-0.04..0.04), 0.0);
        hfov *= rng.random_range(0.9..1.1);
        roll = rng.random_range(-10.0..10.0f64).to_radians();
    }
    let intrinsics = Intrinsics::from_hfov(width, height, hfov);
    // `EYE_OFFSET` keeps the eye above and in front of the target, so look_at can't degenerate.
    let base = Camera::look_at(intrinsics, eye, target, Vector3::z())
        .unwrap_or(Camera { intrinsics, world_to_camera: Isometry3::look_at_rh(&eye, &target, &Vector3::z()) });
    let roll = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), roll);
    Camera {
        intrinsics,
        world_to_camera: Isometry3::from_parts(nalgebra::Translation3::identity(), roll) * base.world_to_camera,
    }
}

/// Lights: the default, or a spotlight on `goal` with a higher gain for `illumination`.
pub fn lighting(changed: bool, goal: &Point3<f64>, rng: &mut ChaCha8Rng) -> Lighting {
    let mut lighting = Lighting::default();
    if changed {
        let position = goal + Vector3::new(rng.random_range(0.15..0.3), rng.random_range(-0.3..-0.1), 0.55);
        lighting.spot = Some(Spotlight {
            position,
            direction: (goal - position).normalize(),
            inner_angle: 10f64.to_radians(),
            outer_angle: 22f64.to_radians(),
            colour: [0.55, 0.5, 0.4],
        });
        lighting.gain = 1.4;
        lighting.ambient = [0.38, 0.35, 0.3];
    }
    lighting
}

/// A target placement offset for `random-target`: up to ±7 cm and ±35° on the table.
pub fn target_offset(rng: &mut ChaCha8Rng) -> Isometry3<f64> {
    Isometry3::from_parts(
        nalgebra::Translation3::new(rng.random_range(-0.07..0.07), rng.random_range(-0.05..0.07), 0.0),
        UnitQuaternion::from_euler_angles(0.0, 0.0, rng.random_range(-35.0..35.0f64).to_radians()),
    )
}

/// The occluder: a board that glides between camera and `goal` over frames `[0.5, 0.8]·T`,
/// pausing over the goal in the middle.
pub fn occluder(camera: &Camera, goal: &Point3<f64>, frames: f64, rng: &mut ChaCha8Rng) -> SceneObject {
    let eye = camera.centre();
    let between = goal + (eye - goal) * 0.22;
    let right = (camera.world_to_camera.inverse_transform_vector(&Vector3::x())).normalize();
    let pose_at = |offset: f64| {
        Isometry3::from_parts(
            nalgebra::Translation3::from((between + right * offset).coords - Vector3::new(0.0, 0.0, 0.06)),
            UnitQuaternion::from_euler_angles(0.0, 0.0, right.y.atan2(right.x)),
        )
    };
    let keys = vec![
        (0.50 * frames, pose_at(-0.25)),
        (0.62 * frames, pose_at(0.0)),
        (0.68 * frames, pose_at(0.01)),
        (0.80 * frames, pose_at(0.25)),
    ];
    let colour = [rng.random_range(0.2..0.7), rng.random_range(0.2..0.7), rng.random_range(0.2..0.7)];
    SceneObject {
        name: "occluder".into(),
        mesh: Mesh::cuboid([0.06, 0.012, 0.24]),
        material: Material::new(Arc::new(noise_texture(128, 8, colour, colour.map(|c| c * 0.6), rng.random())), 4.0),
        regions: vec![],
        placement: Placement::Keyframed(keys),
    }
}

/// The detour for `out-of-view`: a way-point ≈45 cm to the side of `start`, away from `goal`.
pub fn out_of_view_waypoint(start: &Isometry3<f64>, goal: &Isometry3<f64>) -> Isometry3<f64> {
    let side = if start.translation.x <= goal.translation.x { -1.0 } else { 1.0 };
    let mut w = *start;
    w.translation.vector += Vector3::new(side * 0.45, 0.05, 0.08);
    w
}

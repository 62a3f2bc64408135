//! The two demonstrators' bodies: a human hand with forearm and a robot gripper on an arm.
//!
//! Both are built in a *grip frame*: origin where the palm (or gripper palm) touches the top of
//! the gripped part, `z` up, the grip closing across `y` (fingers or jaws at `±y`). A task
//! places the grip frame on its object; the hand's fingers wrap down the far side (`+y`), the
//! thumb down the near side (`−y`), so the hand covers part of the object as a real grip does,
//! and the forearm leaves towards `+y` and up. The robot's arm is a two-link chain from a base
//! behind the workspace to the wrist, solved in closed form every frame.

use std::sync::Arc;

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::raster::texture::{matte_texture, noise_texture};
use crate::raster::{Material, Mesh};

/// A rigid part of a demonstrator, placed relative to the grip frame.
#[derive(Debug, Clone)]
pub struct BodyPart {
    /// Object name in the truth files.
    pub name: &'static str,
    /// Mesh in the grip frame.
    pub mesh: Mesh,
    /// Appearance.
    pub material: Material,
}

/// Skin tones (linear RGB) a human hand is drawn from.
const SKIN_TONES: [[f32; 3]; 5] =
    [[0.93, 0.76, 0.65], [0.85, 0.64, 0.50], [0.72, 0.52, 0.38], [0.55, 0.38, 0.27], [0.38, 0.26, 0.19]];

/// A human hand with forearm gripping a part `width` metres across.
pub fn human_hand(width: f64, rng: &mut ChaCha8Rng) -> Vec<BodyPart> {
    let tone = SKIN_TONES[rng.random_range(0..SKIN_TONES.len())];
    let darker = tone.map(|c| c * 0.85);
    let skin = Material::new(Arc::new(noise_texture(64, 4, tone, darker, rng.random())), 20.0);
    let sleeve_colour = [rng.random_range(0.1..0.8), rng.random_range(0.1..0.8), rng.random_range(0.1..0.8)];
    let sleeve = Material::new(
        Arc::new(noise_texture(64, 8, sleeve_colour, sleeve_colour.map(|c| c * 0.7), rng.random())),
        12.0,
    );

    let v = Vector3::new;
    let half = width / 2.0;
    let finger_r = 0.008;
    let mut hand = Mesh::cuboid([0.075, 0.07, 0.022]).transformed(&Isometry3::translation(0.0, 0.0, 0.012));
    for (i, x) in [-0.027, -0.009, 0.009, 0.027].into_iter().enumerate() {
        let length = [0.040, 0.046, 0.044, 0.036][i];
        let side = half + finger_r;
        hand.append(&Mesh::tube(v(x, 0.028, 0.012), v(x, side.max(0.032), 0.012), finger_r, 10));
        hand.append(&Mesh::tube(v(x, side.max(0.032), 0.012), v(x, side, 0.012 - length), finger_r * 0.95, 10));
    }
    let thumb_side = -(half + 0.0095);
    hand.append(&Mesh::tube(v(0.03, -0.03, 0.012), v(0.024, thumb_side, 0.0), 0.0095, 10));
    hand.append(&Mesh::tube(v(0.024, thumb_side, 0.0), v(0.022, thumb_side, -0.026), 0.0088, 10));
    let wrist = v(0.0, 0.035, 0.016);
    let forearm_dir = v(0.0, 0.55, 0.83).normalize();
    hand.append(&Mesh::tube(wrist, wrist + forearm_dir * 0.07, 0.028, 16));
    let cuff = wrist + forearm_dir * 0.07;
    let arm = Mesh::tube(cuff, cuff + forearm_dir * 0.3, 0.036, 16);
    vec![
        BodyPart { name: "hand", mesh: hand, material: skin },
        BodyPart { name: "sleeve", mesh: arm, material: sleeve },
    ]
}

/// Colours of the robot.
const ROBOT_METAL: [f32; 3] = [0.62, 0.64, 0.67];
const ROBOT_JAW: [f32; 3] = [0.16, 0.16, 0.18];
const ROBOT_LINK: [f32; 3] = [0.92, 0.45, 0.08];

/// A parallel-jaw gripper closed on a part `width` metres across, with its wrist flange.
pub fn robot_gripper(width: f64, rng: &mut ChaCha8Rng) -> Vec<BodyPart> {
    let metal =
        Material::new(Arc::new(noise_texture(64, 6, ROBOT_METAL, ROBOT_METAL.map(|c| c * 0.9), rng.random())), 10.0);
    let jaw_material = Material::new(Arc::new(matte_texture(32, ROBOT_JAW, rng.random())), 10.0);
    let half = width / 2.0;
    let mut palm = Mesh::cuboid([0.05, width + 0.05, 0.03]).transformed(&Isometry3::translation(0.0, 0.0, 0.025));
    palm.append(&Mesh::cylinder(0.032, 0.04, 20).transformed(&Isometry3::translation(0.0, 0.0, 0.04)));
    let mut jaws = Mesh::default();
    for sign in [-1.0, 1.0] {
        let y = sign * (half + 0.007);
        jaws.append(&Mesh::cuboid([0.026, 0.014, 0.07]).transformed(&Isometry3::translation(0.0, y, -0.025)));
    }
    vec![
        BodyPart { name: "gripper", mesh: palm, material: metal },
        BodyPart { name: "jaws", mesh: jaws, material: jaw_material },
    ]
}

/// The wrist of the robot sits this far above the grip frame's origin (top of the flange).
pub const WRIST_HEIGHT: f64 = 0.08;

/// The robot arm: a fixed column and two links (shoulder → elbow → wrist).
#[derive(Debug, Clone)]
pub struct Arm {
    /// Base of the column on the table, world.
    pub base: Point3<f64>,
    /// Column height (the shoulder is on top).
    pub column: f64,
    /// Upper-arm length.
    pub upper: f64,
    /// Forearm length.
    pub fore: f64,
    /// Material of the links.
    pub material: Material,
}

impl Arm {
    /// An arm whose base stands behind the workspace.
    pub fn new(rng: &mut ChaCha8Rng) -> Self {
        let material = Material::new(Arc::new(matte_texture(32, ROBOT_LINK, rng.random())), 10.0);
        Self { base: Point3::new(0.05, 0.5, 0.0), column: 0.25, upper: 0.38, fore: 0.38, material }
    }

    /// The shoulder point.
    pub fn shoulder(&self) -> Point3<f64> {
        self.base + Vector3::new(0.0, 0.0, self.column)
    }

    /// The elbow for a wrist at `wrist`: the two-link solution with the elbow raised, in the
    /// vertical plane through shoulder and wrist. Out of reach, the arm points straight at the
    /// wrist.
    pub fn elbow(&self, wrist: &Point3<f64>) -> Point3<f64> {
        let s = self.shoulder();
        let to_wrist = wrist - s;
        let d = to_wrist.norm().max(1e-9);
        let u = to_wrist / d;
        let along =
            ((d * d + self.upper * self.upper - self.fore * self.fore) / (2.0 * d)).clamp(-self.upper, self.upper);
        let across = (self.upper * self.upper - along * along).max(0.0).sqrt();
        let up = Vector3::z() - u * u.z;
        let up = up.try_normalize(1e-9).unwrap_or_else(Vector3::x);
        s + u * along + up * across
    }

    /// The column mesh, world frame.
    pub fn column_mesh(&self) -> Mesh {
        Mesh::cylinder(0.05, self.column, 20).transformed(&Isometry3::translation(
            self.base.x,
            self.base.y,
            self.base.z,
        ))
    }

    /// Meshes of the upper arm and the forearm, each along `+z` from its own origin.
    pub fn link_meshes(&self) -> [Mesh; 2] {
        [Mesh::cylinder(0.026, self.upper, 16), Mesh::cylinder(0.022, self.fore, 16)]
    }

    /// World poses of the upper arm and the forearm for a wrist at `wrist`.
    pub fn link_poses(&self, wrist: &Point3<f64>) -> [Isometry3<f64>; 2] {
        let elbow = self.elbow(wrist);
        [Self::link_pose(&self.shoulder(), &elbow), Self::link_pose(&elbow, wrist)]
    }

    /// The pose placing a `+z` link at `from`, pointing at `to`.
    fn link_pose(from: &Point3<f64>, to: &Point3<f64>) -> Isometry3<f64> {
        let rotation = UnitQuaternion::rotation_between(&Vector3::z(), &(to - from))
            .unwrap_or_else(|| UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0));
        Isometry3::from_parts(Translation3::from(from.coords), rotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn elbow_keeps_link_lengths() {
        let arm = Arm::new(&mut ChaCha8Rng::seed_from_u64(1));
        let wrist = Point3::new(-0.1, -0.05, 0.12);
        let e = arm.elbow(&wrist);
        assert!(((e - arm.shoulder()).norm() - arm.upper).abs() < 1e-9);
        assert!(((wrist - e).norm() - arm.fore).abs() < 1e-9);
        assert!(e.z > arm.shoulder().z.min(wrist.z));
    }

    #[test]
    fn hand_wraps_the_part() {
        let parts = human_hand(0.05, &mut ChaCha8Rng::seed_from_u64(2));
        let hand = &parts[0].mesh;
        let max_y = hand.vertices.iter().map(|v| v.position[1]).fold(f32::MIN, f32::max);
        let min_z = hand.vertices.iter().map(|v| v.position[2]).fold(f32::MAX, f32::min);
        assert!(max_y > 0.025 && min_z < -0.02, "fingers reach over and down: {max_y} {min_z}");
    }
}

//! How demonstrators move: progress profiles (human and robot) and carry paths.
//!
//! A demonstration runs over frames `0..frames`. The carried object rests at its start pose
//! until the motion window opens, travels through its way-points while the window is open, and
//! rests at its goal (constraint closed) for the rest of the video.
//!
//! * **Robot**: each leg is one minimum-jerk blend; no tremor, no overshoot, no pauses.
//! * **Human**: each leg's clock is warped (speed varies sinusoidally and there is a pause in
//!   the middle of the video), the last leg overshoots the goal by a few percent before settling
//!   back, and physiological tremor (8–12 Hz, ≈1 mm) plus a slow drift (≈2 mm) are added, fading
//!   out as the object settles so the constraint really closes.
//!
//! Everything is a pure function of the parameters drawn from the seed.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use vgs_geometry::motion::minimum_jerk;

/// Frames per second the demonstrations are timed for.
pub const FPS: f64 = 30.0;

/// Who performs the demonstration, as far as motion is concerned.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per scene
pub enum Profile {
    /// Smooth minimum-jerk motion.
    Robot,
    /// Human motion with the drawn parameters.
    Human(HumanMotion),
}

/// The random parameters of a human's motion.
#[derive(Debug, Clone, PartialEq)]
pub struct HumanMotion {
    speed_wobble: f64,
    speed_phase: f64,
    pause_at: f64,
    pause_length: f64,
    overshoot: f64,
    tremor: [(f64, f64, Vector3<f64>); 3],
    drift: [(f64, f64, Vector3<f64>); 2],
}

impl HumanMotion {
    /// Draws a human's motion parameters.
    pub fn draw(rng: &mut ChaCha8Rng) -> Self {
        let unit = |rng: &mut ChaCha8Rng| {
            Vector3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
        };
        let tremor = [0, 1, 2].map(|_| {
            let f = rng.random_range(8.0..12.0);
            let phase = rng.random_range(0.0..std::f64::consts::TAU);
            (f, phase, unit(rng) * 0.0007)
        });
        let drift = [0, 1].map(|_| {
            let f = rng.random_range(0.4..1.2);
            let phase = rng.random_range(0.0..std::f64::consts::TAU);
            (f, phase, unit(rng) * 0.0018)
        });
        Self {
            speed_wobble: rng.random_range(0.25..0.45),
            speed_phase: rng.random_range(0.0..std::f64::consts::TAU),
            pause_at: rng.random_range(0.35..0.55),
            pause_length: rng.random_range(0.06..0.1),
            overshoot: rng.random_range(0.05..0.09),
            tremor,
            drift,
        }
    }

    /// Speed of the warped clock at normalised time `x ∈ [0, 1]` (un-normalised).
    fn speed(&self, x: f64) -> f64 {
        let wobble = 1.0 + self.speed_wobble * (std::f64::consts::TAU * 1.5 * x + self.speed_phase).sin();
        let in_pause = x > self.pause_at && x < self.pause_at + self.pause_length;
        if in_pause {
            0.05
        } else {
            wobble
        }
    }

    /// Warped clock: monotone map of `[0, 1]` onto itself with uneven speed and a pause.
    fn warp(&self, x: f64) -> f64 {
        const STEPS: usize = 256;
        let integrate = |to: f64| {
            let n = ((to.clamp(0.0, 1.0)) * STEPS as f64).ceil() as usize;
            let dx = if n == 0 { 0.0 } else { to / n as f64 };
            (0..n).map(|i| self.speed((i as f64 + 0.5) * dx) * dx).sum::<f64>()
        };
        integrate(x) / integrate(1.0)
    }

    /// Tremor and drift offset (metres) at time `seconds`, before the fade-out envelope.
    fn jitter(&self, seconds: f64) -> Vector3<f64> {
        let mut v = Vector3::zeros();
        for &(f, phase, amp) in self.tremor.iter().chain(self.drift.iter()) {
            v += amp * (std::f64::consts::TAU * f * seconds + phase).sin();
        }
        v
    }
}

/// Where in its path a demonstration is at some time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathProgress {
    /// Index of the current leg.
    pub leg: usize,
    /// Progress along the leg: 0 at its start, 1 at its end; above 1 while overshooting.
    pub along: f64,
    /// Tremor/drift offset to add to the carried point (metres, world).
    pub jitter: Vector3<f64>,
    /// Whether the demonstration has finished moving (the goal is held).
    pub settled: bool,
}

/// The timing of a demonstration: its motion window, legs and profile.
#[derive(Debug, Clone, PartialEq)]
pub struct Timing {
    /// First frame of motion.
    pub start: f64,
    /// Frame by which the goal is reached and held.
    pub end: f64,
    /// Number of legs (way-points minus one).
    pub legs: usize,
    /// Human or robot.
    pub profile: Profile,
}

impl Timing {
    /// Progress at (possibly fractional) frame `t`.
    pub fn progress(&self, t: f64) -> PathProgress {
        let legs = self.legs.max(1);
        let x = ((t - self.start) / (self.end - self.start).max(1e-9)).clamp(0.0, 1.0);
        let (warped, jitter) = match &self.profile {
            Profile::Robot => (x, Vector3::zeros()),
            Profile::Human(h) => {
                // Fade tremor in over the first 5 % of the window and out over the last 25 %.
                let envelope = (x / 0.05).min(1.0) * ((1.0 - x) / 0.25).clamp(0.0, 1.0);
                (h.warp(x), h.jitter(t / FPS) * envelope)
            }
        };
        let scaled = warped * legs as f64;
        let leg = (scaled.floor() as usize).min(legs - 1);
        let local = scaled - leg as f64;
        let mut along = minimum_jerk(local);
        if let (Profile::Human(h), true) = (&self.profile, leg == legs - 1) {
            // A bump that peaks late in the last leg and vanishes at its end: the overshoot.
            let bump = local.powi(4) * (1.0 - local) / (0.8f64.powi(4) * 0.2);
            along += h.overshoot * bump;
        }
        PathProgress { leg, along, jitter, settled: x >= 1.0 }
    }
}

/// A rigid carry through way-points, lifting `lift` metres over each leg's middle.
#[derive(Debug, Clone, PartialEq)]
pub struct CarryPath {
    /// Poses of the carried object: start, intermediate way-points, goal.
    pub waypoints: Vec<Isometry3<f64>>,
    /// Height of the arc over each leg (metres).
    pub lift: f64,
    /// Timing and profile.
    pub timing: Timing,
}

impl CarryPath {
    /// The carried object's pose at frame `t`.
    pub fn pose_at(&self, t: f64) -> Isometry3<f64> {
        let Some(first) = self.waypoints.first() else {
            return Isometry3::identity();
        };
        if self.waypoints.len() < 2 {
            return *first;
        }
        let p = self.timing.progress(t);
        let (a, b) = (&self.waypoints[p.leg], &self.waypoints[p.leg + 1]);
        let s = p.along;
        let mut position = a.translation.vector + (b.translation.vector - a.translation.vector) * s;
        let within = s.clamp(0.0, 1.0);
        position.z += self.lift * 4.0 * within * (1.0 - within);
        if s > 1.0 {
            // Overshoot: slightly high, so the object never dives through what it lands on.
            position.z += (s - 1.0) * 0.15;
        }
        position += p.jitter;
        let rotation: UnitQuaternion<f64> = a.rotation.slerp(&b.rotation, within);
        Isometry3::from_parts(Translation3::from(position), rotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn timing(profile: Profile) -> Timing {
        Timing { start: 10.0, end: 100.0, legs: 1, profile }
    }

    #[test]
    fn robot_progress_is_monotone_and_reaches_one() {
        let t = timing(Profile::Robot);
        let mut last = -1.0;
        for f in 0..=120 {
            let p = t.progress(f as f64);
            assert!(p.along >= last - 1e-12);
            last = p.along;
        }
        assert!((last - 1.0).abs() < 1e-12);
        assert!(t.progress(100.0).settled && !t.progress(99.0).settled);
    }

    #[test]
    fn human_progress_overshoots_and_settles_without_jitter() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let t = timing(Profile::Human(HumanMotion::draw(&mut rng)));
        let max = (0..=120).map(|f| t.progress(f as f64).along).fold(f64::MIN, f64::max);
        assert!(max > 1.02, "overshoot {max}");
        let end = t.progress(110.0);
        assert!((end.along - 1.0).abs() < 1e-12);
        assert!(end.jitter.norm() < 1e-12);
        assert!(t.progress(50.0).jitter.norm() > 0.0);
    }

    #[test]
    fn carry_path_starts_and_ends_at_its_waypoints() {
        let a = vgs_geometry::pose::from_xyz_rpy(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let b = vgs_geometry::pose::from_xyz_rpy(0.2, 0.1, 0.0, 0.0, 0.0, 0.3);
        let path = CarryPath { waypoints: vec![a, b], lift: 0.05, timing: timing(Profile::Robot) };
        assert!((path.pose_at(0.0).translation.vector - a.translation.vector).norm() < 1e-12);
        assert!((path.pose_at(120.0).translation.vector - b.translation.vector).norm() < 1e-12);
        assert!(path.pose_at(55.0).translation.z > 0.04);
    }
}

//! Time profiles and pose interpolation.

use nalgebra::{Isometry3, Translation3};

/// The minimum-jerk blend `10s³ − 15s⁴ + 6s⁵` of `s ∈ [0, 1]` (clamped): zero velocity and
/// acceleration at both ends.
pub fn minimum_jerk(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}

/// Pose on the straight-line / slerp path from `a` (at `s = 0`) to `b` (at `s = 1`);
/// `s` outside `[0, 1]` extrapolates the translation and clamps the rotation.
pub fn interpolate_pose(a: &Isometry3<f64>, b: &Isometry3<f64>, s: f64) -> Isometry3<f64> {
    let t = a.translation.vector + (b.translation.vector - a.translation.vector) * s;
    let r = a.rotation.slerp(&b.rotation, s.clamp(0.0, 1.0));
    Isometry3::from_parts(Translation3::from(t), r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimum_jerk_ends_and_middle() {
        assert_eq!(minimum_jerk(0.0), 0.0);
        assert!((minimum_jerk(1.0) - 1.0).abs() < 1e-12);
        assert!((minimum_jerk(0.5) - 0.5).abs() < 1e-12);
        assert_eq!(minimum_jerk(-1.0), 0.0);
        // Flat at the ends: a small step moves far less than linearly.
        assert!(minimum_jerk(0.01) < 1e-4);
    }

    #[test]
    fn interpolation_hits_the_ends() {
        let a = crate::pose::from_xyz_rpy(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let b = crate::pose::from_xyz_rpy(1.0, 2.0, 3.0, 0.3, 0.2, 0.1);
        assert!((interpolate_pose(&a, &b, 1.0).to_homogeneous() - b.to_homogeneous()).norm() < 1e-12);
        assert!((interpolate_pose(&a, &b, 0.0).to_homogeneous() - a.to_homogeneous()).norm() < 1e-12);
    }
}

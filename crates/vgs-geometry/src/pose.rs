//! Rigid poses and their file form.
//!
//! Poses are `nalgebra::Isometry3<f64>`. Files (the simulator's `truth.jsonl`) store them as
//! 4×4 homogeneous matrices, row-major, `[[r00, r01, r02, tx], …, [0, 0, 0, 1]]`.

use nalgebra::{Isometry3, Matrix4, Rotation3, Translation3, UnitQuaternion, Vector3};

/// A 4×4 homogeneous matrix as nested row-major arrays (the form written to JSON).
pub type Matrix4Rows = [[f64; 4]; 4];

/// The 4×4 row-major matrix of a pose.
pub fn to_rows(pose: &Isometry3<f64>) -> Matrix4Rows {
    let m: Matrix4<f64> = pose.to_homogeneous();
    let mut rows = [[0.0; 4]; 4];
    for (r, row) in rows.iter_mut().enumerate() {
        for (c, value) in row.iter_mut().enumerate() {
            *value = m[(r, c)];
        }
    }
    rows
}

/// The pose of a 4×4 row-major matrix; `None` unless its upper 3×3 block is a rotation
/// (orthonormal with determinant +1, to 1e-6) and its last row is `[0, 0, 0, 1]`.
pub fn from_rows(rows: &Matrix4Rows) -> Option<Isometry3<f64>> {
    let m = Matrix4::from_fn(|r, c| rows[r][c]);
    let last_row_ok = (m[(3, 0)].abs() + m[(3, 1)].abs() + m[(3, 2)].abs() + (m[(3, 3)] - 1.0).abs()) < 1e-9;
    let r = m.fixed_view::<3, 3>(0, 0).into_owned();
    let orthonormal = (r.transpose() * r - nalgebra::Matrix3::identity()).norm() < 1e-6;
    if !last_row_ok || !orthonormal || r.determinant() <= 0.0 {
        return None;
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    let t = Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
    Some(Isometry3::from_parts(Translation3::from(t), rotation))
}

/// A pose from a translation and roll–pitch–yaw angles (radians, applied as
/// `Rz(yaw)·Ry(pitch)·Rx(roll)`).
pub fn from_xyz_rpy(x: f64, y: f64, z: f64, roll: f64, pitch: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(roll, pitch, yaw))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_round_trip() {
        let pose = from_xyz_rpy(0.1, -0.2, 0.3, 0.4, -0.5, 0.6);
        let back = from_rows(&to_rows(&pose)).unwrap();
        assert!((back.to_homogeneous() - pose.to_homogeneous()).norm() < 1e-12);
    }

    #[test]
    fn rows_reject_non_rotation() {
        let mut rows = to_rows(&Isometry3::identity());
        rows[0][0] = 2.0;
        assert!(from_rows(&rows).is_none());
        let mut rows = to_rows(&Isometry3::identity());
        rows[3][0] = 1.0;
        assert!(from_rows(&rows).is_none());
    }
}

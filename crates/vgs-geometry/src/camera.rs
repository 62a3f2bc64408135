//! Pinhole cameras: intrinsics `K`, a world-to-camera pose, projection and back-projection.

use nalgebra::{Isometry3, Matrix3, Point2, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// Pinhole intrinsics (no distortion): focal lengths and principal point, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intrinsics {
    /// Focal length along `u`, pixels.
    pub fx: f64,
    /// Focal length along `v`, pixels.
    pub fy: f64,
    /// Principal point `u`, pixels.
    pub cx: f64,
    /// Principal point `v`, pixels.
    pub cy: f64,
}

impl Intrinsics {
    /// Square pixels, principal point at the image centre, horizontal field of view `hfov`
    /// (radians) across `width` pixels.
    pub fn from_hfov(width: u32, height: u32, hfov: f64) -> Self {
        let f = 0.5 * f64::from(width) / (0.5 * hfov).tan();
        Self { fx: f, fy: f, cx: 0.5 * f64::from(width), cy: 0.5 * f64::from(height) }
    }

    /// The 3×3 matrix `K`.
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(self.fx, 0.0, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0)
    }

    /// `K` as row-major nested arrays (the form written to files).
    pub fn rows(&self) -> [[f64; 3]; 3] {
        [[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]]
    }
}

/// A pinhole camera: intrinsics and the pose mapping world coordinates to camera coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Intrinsics `K`.
    pub intrinsics: Intrinsics,
    /// Pose mapping world points into the camera frame (OpenCV axes: x right, y down, z forward).
    pub world_to_camera: Isometry3<f64>,
}

impl Camera {
    /// A camera at `eye` looking at `target`, with `up` (world) pointing up in the image.
    /// Returns `None` when `eye == target` or `up` is parallel to the viewing direction.
    pub fn look_at(intrinsics: Intrinsics, eye: Point3<f64>, target: Point3<f64>, up: Vector3<f64>) -> Option<Self> {
        let forward = (target - eye).try_normalize(1e-12)?;
        let right = forward.cross(&up).try_normalize(1e-12)?;
        let down = forward.cross(&right);
        // Rows of the world-to-camera rotation are the camera axes expressed in the world.
        let r = Matrix3::from_rows(&[right.transpose(), down.transpose(), forward.transpose()]);
        let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
        let t = -(rotation * eye.coords);
        Some(Self { intrinsics, world_to_camera: Isometry3::from_parts(Translation3::from(t), rotation) })
    }

    /// The camera centre in world coordinates.
    pub fn centre(&self) -> Point3<f64> {
        self.world_to_camera.inverse() * Point3::origin()
    }

    /// A point in camera coordinates.
    pub fn to_camera(&self, world: &Point3<f64>) -> Point3<f64> {
        self.world_to_camera * world
    }

    /// Pixel of a camera-frame point; `None` when it is not in front of the camera (`z ≤ 1e-9`).
    pub fn project_camera_point(&self, p: &Point3<f64>) -> Option<Point2<f64>> {
        if p.z <= 1e-9 {
            return None;
        }
        let k = &self.intrinsics;
        Some(Point2::new(k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy))
    }

    /// Pixel of a world point (`K · pose · X`, dehomogenised); `None` behind the camera.
    pub fn project(&self, world: &Point3<f64>) -> Option<Point2<f64>> {
        self.project_camera_point(&self.to_camera(world))
    }

    /// The world point seen at `pixel` at camera depth `z` (distance along the optical axis).
    pub fn back_project(&self, pixel: &Point2<f64>, z: f64) -> Point3<f64> {
        let k = &self.intrinsics;
        let cam = Point3::new((pixel.x - k.cx) / k.fx * z, (pixel.y - k.cy) / k.fy * z, z);
        self.world_to_camera.inverse() * cam
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn camera() -> Camera {
        Camera::look_at(
            Intrinsics::from_hfov(640, 480, 60f64.to_radians()),
            Point3::new(0.0, -0.6, 0.5),
            Point3::new(0.0, 0.0, 0.0),
            Vector3::z(),
        )
        .unwrap()
    }

    #[test]
    fn target_projects_to_principal_point() {
        let cam = camera();
        let p = cam.project(&Point3::origin()).unwrap();
        assert_relative_eq!(p.x, 320.0, epsilon = 1e-9);
        assert_relative_eq!(p.y, 240.0, epsilon = 1e-9);
    }

    #[test]
    fn up_is_up_and_right_is_right() {
        let cam = camera();
        let above = cam.project(&Point3::new(0.0, 0.0, 0.05)).unwrap();
        let right = cam.project(&Point3::new(0.05, 0.0, 0.0)).unwrap();
        assert!(above.y < 240.0);
        assert!(right.x > 320.0);
    }

    #[test]
    fn back_projection_inverts_projection() {
        let cam = camera();
        let x = Point3::new(0.07, 0.03, 0.02);
        let z = cam.to_camera(&x).z;
        let back = cam.back_project(&cam.project(&x).unwrap(), z);
        assert_relative_eq!((back - x).norm(), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn degenerate_look_at_is_refused() {
        let k = Intrinsics::from_hfov(64, 48, 1.0);
        assert!(Camera::look_at(k, Point3::origin(), Point3::origin(), Vector3::z()).is_none());
        assert!(Camera::look_at(k, Point3::new(0.0, 0.0, 1.0), Point3::origin(), Vector3::z()).is_none());
    }

    #[test]
    fn behind_camera_is_none() {
        assert!(camera().project(&Point3::new(0.0, -2.0, 1.5)).is_none());
    }
}

//! The deformable cloth of the Folding task.
//!
//! A square cloth of side `size` lies flat; its near-left corner is lifted and folded over the
//! diagonal hinge `x + y = 0` (cloth frame) onto the far-right corner. The fold is a rotation
//! of the flap about the hinge by `θ = π·progress`, with the part near the hinge lagging behind
//! the corner mid-fold (`curl`) so the flap bends instead of turning as a plate; a human's
//! overshoot slides the flap a little past the target, and tremor moves the cloth around the
//! gripped corner. The hinge sits `layer` above the cloth so the folded layer rests on top of
//! the lower one, two cloth thicknesses above it.
//!
//! Surface coordinates of the cloth are its *rest* coordinates: a pixel on the folded flap
//! reports the point of the flat cloth it shows, which is what "the same point of the object"
//! means for a deformable object.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use super::motion::Timing;
use crate::raster::Mesh;

/// The cloth thickness the fold keeps between its layers (metres).
pub const LAYER: f64 = 0.00075;

/// The folding cloth and its timing.
#[derive(Debug, Clone)]
pub struct ClothFold {
    /// Side of the square cloth, metres.
    pub size: f64,
    /// Cloth placements: the first is where it is folded; extra ones are slid through first
    /// (the out-of-view setting drags the cloth out of the frame and back).
    pub placements: Vec<Isometry3<f64>>,
    /// Timing of the slide legs followed by the fold leg.
    pub timing: Timing,
    /// How much the flap near the hinge lags mid-fold (0 = a rigid flap).
    pub curl: f64,
}

/// The state of the cloth at one time.
#[derive(Debug, Clone, Copy)]
pub struct ClothState {
    /// Cloth-to-world pose.
    pub pose: Isometry3<f64>,
    /// Fold progress (0 flat, 1 folded; above 1 while overshooting).
    pub fold: f64,
    /// Tremor offset at the gripped corner (cloth frame).
    pub jitter: Vector3<f64>,
}

impl ClothFold {
    /// The rest position of the corner that is folded.
    pub fn moving_corner(&self) -> Point3<f64> {
        Point3::new(-self.size / 2.0, -self.size / 2.0, 0.0)
    }

    /// The rest position of the corner it lands on.
    pub fn target_corner(&self) -> Point3<f64> {
        Point3::new(self.size / 2.0, self.size / 2.0, 0.0)
    }

    /// The cloth's state at frame `t`.
    pub fn state(&self, t: f64) -> ClothState {
        let p = self.timing.progress(t);
        let slide_legs = self.placements.len().saturating_sub(1);
        let home = self.placements.first().copied().unwrap_or_else(Isometry3::identity);
        if p.leg < slide_legs {
            let pose =
                vgs_geometry::motion::interpolate_pose(&self.placements[p.leg], &self.placements[p.leg + 1], p.along);
            return ClothState { pose, fold: 0.0, jitter: Vector3::zeros() };
        }
        let pose = if slide_legs > 0 { self.placements[slide_legs] } else { home };
        ClothState { pose, fold: p.along, jitter: pose.rotation.inverse() * p.jitter }
    }

    /// Where the rest point `rest` is in the cloth frame in state `state`.
    pub fn deform(&self, rest: &Point3<f64>, state: &ClothState) -> Point3<f64> {
        let half_diagonal = self.size / std::f64::consts::SQRT_2;
        let signed = (rest.x + rest.y) / std::f64::consts::SQRT_2; // distance from the hinge, negative on the flap
        let mut p = *rest;
        if signed < 0.0 {
            let d = (-signed / half_diagonal).min(1.0);
            let folded = state.fold.clamp(0.0, 1.0);
            let lag = 1.0 - self.curl * (std::f64::consts::PI * folded).sin() * (1.0 - d);
            let angle = std::f64::consts::PI * folded * lag;
            let axis = nalgebra::Unit::new_normalize(Vector3::new(1.0, -1.0, 0.0));
            let hinge = Vector3::new(0.0, 0.0, LAYER);
            p = Point3::from(UnitQuaternion::from_axis_angle(&axis, -angle) * (p.coords - hinge) + hinge);
            let overshoot = (state.fold - 1.0).max(0.0);
            p += Vector3::new(1.0, 1.0, 0.0).normalize() * (overshoot * 0.25 * d);
        }
        let near_corner = (rest - self.moving_corner()).norm_squared() / (0.06 * 0.06);
        p + state.jitter * (-near_corner).exp()
    }

    /// The rest mesh: a `cells × cells` grid.
    pub fn rest_mesh(&self, cells: usize) -> Mesh {
        Mesh::grid(self.size, self.size, cells, cells)
    }

    /// The rest mesh deformed to `state`, normals recomputed (cloth frame).
    pub fn deformed_mesh(&self, rest: &Mesh, state: &ClothState) -> Mesh {
        let mut mesh = rest.clone();
        for v in &mut mesh.vertices {
            let s = Point3::new(v.surface[0] as f64, v.surface[1] as f64, v.surface[2] as f64);
            let p = self.deform(&s, state);
            v.position = [p.x as f32, p.y as f32, p.z as f32];
            v.normal = [0.0; 3];
        }
        for t in &rest.triangles {
            let p = t.map(|i| Vector3::from(mesh.vertices[i as usize].position));
            let n = (p[1] - p[0]).cross(&(p[2] - p[0]));
            for &i in t {
                let v = &mut mesh.vertices[i as usize];
                for k in 0..3 {
                    v.normal[k] += n[k];
                }
            }
        }
        for v in &mut mesh.vertices {
            let n = Vector3::from(v.normal);
            let n = n.try_normalize(1e-12).unwrap_or_else(Vector3::z);
            v.normal = [n.x, n.y, n.z];
        }
        mesh
    }

    /// A frame at the moving corner (cloth frame), turning with the flap: where the hand holds.
    pub fn corner_frame(&self, state: &ClothState) -> Isometry3<f64> {
        let corner = self.moving_corner();
        let at = self.deform(&corner, state);
        let inward = Point3::new(corner.x + 0.01, corner.y + 0.01, 0.0);
        let towards = self.deform(&inward, state) - at;
        let angle = towards.z.atan2((towards.x * towards.x + towards.y * towards.y).sqrt());
        let axis = nalgebra::Unit::new_normalize(Vector3::new(1.0, -1.0, 0.0));
        Isometry3::from_parts(Translation3::from(at.coords), UnitQuaternion::from_axis_angle(&axis, angle))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::motion::Profile;

    fn cloth() -> ClothFold {
        ClothFold {
            size: 0.22,
            placements: vec![Isometry3::identity()],
            timing: Timing { start: 0.0, end: 10.0, legs: 1, profile: Profile::Robot },
            curl: 0.3,
        }
    }

    #[test]
    fn fold_lands_the_corner_on_the_opposite_corner() {
        let c = cloth();
        let done = c.state(20.0);
        let corner = c.deform(&c.moving_corner(), &done);
        let target = c.target_corner();
        assert!((corner.x - target.x).abs() < 1e-9 && (corner.y - target.y).abs() < 1e-9);
        assert!((corner.z - 2.0 * LAYER).abs() < 1e-9);
    }

    #[test]
    fn flap_lifts_mid_fold_and_the_other_half_stays() {
        let c = cloth();
        let mid = c.state(5.0);
        assert!(c.deform(&c.moving_corner(), &mid).z > 0.05);
        let still = Point3::new(0.05, 0.05, 0.0);
        assert_eq!(c.deform(&still, &mid), still);
    }
}

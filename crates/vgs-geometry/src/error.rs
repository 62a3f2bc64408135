//! Per-kernel control errors `E_k`, in pixels (ALGORITHM.md §2.3, recommended forms).
//!
//! | kernel | `E` | d |
//! |---|---|---|
//! | p2p | `p_a − p_b` | 2 |
//! | p2l | `l̂(q1, q2) · p̃`: signed distance of `p` to the unit-normal line `q1 → q2` | 1 |
//! | l2l | `(l̂_B · ã1, l̂_B · ã2)`: distances of line A's points to line B (ViTa style) | 2 |
//! | p2c | Sampson distance `p̃ᵀCp̃ / (2‖(Cp̃)_{1:2}‖)` to the conic through `c1..c5` | 1 |
//!
//! Signs follow the node order and [`crate::primitives`]' line orientation: they are
//! consistent for a fixed candidate tuple, which is what the controllers need (UVS absorbs a
//! consistent sign). The l2l error is *not* symmetric in the two lines — swapping A and B gives
//! B's distances to A — so the candidate's (canonical) order decides which line is measured;
//! its norm is zero iff the lines are collinear either way.
//!
//! A candidate that has no error (coincident line points, a degenerate conic, a point at a
//! conic's centre) gives `Err`; callers skip it rather than invent a value.

use nalgebra::{Point2, Vector2};

use crate::geometry_error::{ensure_finite_points, GeometryError};
use crate::kernel::KernelKind;
use crate::primitives::{Conic, Line};

/// A kernel's control error: `dim()` components (pixels), stored inline (no allocation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorVec {
    components: [f64; ErrorVec::MAX_DIM],
    dim: usize,
}

impl ErrorVec {
    /// Largest error dimension a kernel may have (raise it for a kernel with more DOF).
    pub const MAX_DIM: usize = 4;

    /// A 1-D error.
    pub fn scalar(e: f64) -> Self {
        Self { components: [e, 0.0, 0.0, 0.0], dim: 1 }
    }

    /// A 2-D error.
    pub fn pair(v: Vector2<f64>) -> Self {
        Self { components: [v.x, v.y, 0.0, 0.0], dim: 2 }
    }

    /// From up to [`ErrorVec::MAX_DIM`] components; `Err(InvalidConfig)` beyond that.
    pub fn from_components(values: &[f64]) -> Result<Self, GeometryError> {
        if values.len() > Self::MAX_DIM {
            return Err(GeometryError::InvalidConfig { what: "error dimension exceeds ErrorVec::MAX_DIM" });
        }
        let mut components = [0.0; Self::MAX_DIM];
        components[..values.len()].copy_from_slice(values);
        Ok(Self { components, dim: values.len() })
    }

    /// Number of components `d`.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The components.
    pub fn as_slice(&self) -> &[f64] {
        &self.components[..self.dim]
    }

    /// Euclidean norm `‖E‖` (pixels).
    pub fn norm(&self) -> f64 {
        self.as_slice().iter().map(|c| c * c).sum::<f64>().sqrt()
    }
}

/// The error of `kind` for `points` in the kernel's node order (see [`crate::kernel`]).
/// `Err(WrongNodeCount)` when `points.len()` is not the kernel's node count.
pub fn kernel_error(kind: KernelKind, points: &[Point2<f64>]) -> Result<ErrorVec, GeometryError> {
    let spec = kind.spec();
    if points.len() != spec.node_count() {
        return Err(GeometryError::WrongNodeCount {
            kernel: spec.name,
            expected: spec.node_count(),
            got: points.len(),
        });
    }
    (spec.error_fn)(points)
}

/// p2p: `p_a − p_b`.
pub fn p2p_error(a: &Point2<f64>, b: &Point2<f64>) -> Vector2<f64> {
    a - b
}

/// p2l: signed distance of `p` to the line `q1 → q2` (positive right of the arrow on screen).
pub fn p2l_error(p: &Point2<f64>, q1: &Point2<f64>, q2: &Point2<f64>) -> Result<f64, GeometryError> {
    ensure_finite_points(&[*p], "point")?;
    Ok(Line::through(q1, q2)?.signed_distance(p))
}

/// l2l: `(d(a1, B), d(a2, B))`, signed distances of line A's points to line `b1 → b2`.
/// Both lines must be proper (`Err(DegenerateLine)` otherwise).
pub fn l2l_error(
    a1: &Point2<f64>,
    a2: &Point2<f64>,
    b1: &Point2<f64>,
    b2: &Point2<f64>,
) -> Result<Vector2<f64>, GeometryError> {
    Line::through(a1, a2)?;
    let line_b = Line::through(b1, b2)?;
    Ok(Vector2::new(line_b.signed_distance(a1), line_b.signed_distance(a2)))
}

/// p2c: Sampson distance of `p` to the conic through `conic_points` (positive outside an
/// ellipse). Errors: degenerate fit (see [`Conic::fit_five_points`]) or vanishing gradient.
pub fn p2c_error(p: &Point2<f64>, conic_points: &[Point2<f64>; 5]) -> Result<f64, GeometryError> {
    Conic::fit_five_points(conic_points)?.sampson_distance(p)
}

fn wrong_count(kind: KernelKind, got: usize) -> GeometryError {
    let spec = kind.spec();
    GeometryError::WrongNodeCount { kernel: spec.name, expected: spec.node_count(), got }
}

/// Table adapter for p2p (node order `p_a, p_b`).
pub(crate) fn p2p_error_vec(points: &[Point2<f64>]) -> Result<ErrorVec, GeometryError> {
    match points {
        [a, b] => Ok(ErrorVec::pair(p2p_error(a, b))),
        _ => Err(wrong_count(KernelKind::P2p, points.len())),
    }
}

/// Table adapter for p2l (node order `p, q1, q2`).
pub(crate) fn p2l_error_vec(points: &[Point2<f64>]) -> Result<ErrorVec, GeometryError> {
    match points {
        [p, q1, q2] => p2l_error(p, q1, q2).map(ErrorVec::scalar),
        _ => Err(wrong_count(KernelKind::P2l, points.len())),
    }
}

/// Table adapter for l2l (node order `a1, a2, b1, b2`).
pub(crate) fn l2l_error_vec(points: &[Point2<f64>]) -> Result<ErrorVec, GeometryError> {
    match points {
        [a1, a2, b1, b2] => l2l_error(a1, a2, b1, b2).map(ErrorVec::pair),
        _ => Err(wrong_count(KernelKind::L2l, points.len())),
    }
}

/// Table adapter for p2c (node order `p, c1..c5`).
pub(crate) fn p2c_error_vec(points: &[Point2<f64>]) -> Result<ErrorVec, GeometryError> {
    match points {
        [p, c1, c2, c3, c4, c5] => p2c_error(p, &[*c1, *c2, *c3, *c4, *c5]).map(ErrorVec::scalar),
        _ => Err(wrong_count(KernelKind::P2c, points.len())),
    }
}

#[cfg(test)]
mod tests;

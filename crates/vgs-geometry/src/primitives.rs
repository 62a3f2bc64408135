//! Homogeneous image primitives: points, lines, conics (ALGORITHM.md §2.3 notation).
//!
//! * A pixel `p = (u, v)` lifts to `p̃ = (u, v, 1)`; [`to_homogeneous`] / [`from_homogeneous`].
//! * A [`Line`] is always kept in **unit-normal form** `l̂ = l / sqrt(l1² + l2²)`, so
//!   `l̂ · p̃` is the signed perpendicular distance in pixels.
//!   *Orientation*: [`Line::through`]`(q1, q2)` has the same sign as the join `q̃1 × q̃2`, i.e.
//!   its normal is the direction `q2 − q1` turned by +90° in `(u, v)`. With `v` pointing down
//!   that means: **a point to the right of the arrow q1 → q2, as seen on screen, has a positive
//!   distance**. Swapping `q1` and `q2` flips the sign, never the magnitude.
//!   The line is computed from the difference `q2 − q1` rather than the raw cross product,
//!   which is the same line but avoids the cancellation in `u1 v2 − u2 v1` at pixel scale.
//! * A [`Conic`] is a symmetric 3×3 `C` with `p̃ᵀ C p̃ = 0` on the curve, stored at unit
//!   Frobenius norm with a fixed sign: the trace of its quadratic (top-left 2×2) part is
//!   positive, so for an ellipse points **outside are positive**. [`Conic::fit_five_points`]
//!   conditions the coordinates first (Hartley: centroid to the origin, mean distance √2),
//!   solves the 5×6 design system `[u², uv, v², u, v, 1]` by SVD in those coordinates and maps
//!   the conic back; a degenerate fit is an error, never a conic.
//! * [`Ellipse`] ([`Conic::ellipse`], [`Conic::fit_least_squares`]): a real ellipse's centre,
//!   semi-axes and orientation, for the ellipse detector of vgs-vision.

use nalgebra::{Matrix3, Matrix6, Point2, SymmetricEigen, Vector2, Vector3, SVD};

use crate::geometry_error::{ensure_finite_points, GeometryError};

/// Below this separation (relative to the coordinates' magnitude, at least 1 px) two points
/// do not define a line.
const LINE_RELATIVE_TOLERANCE: f64 = 1e-9;
/// `|w|` below this (relative to `‖h‖`) is a point at infinity; `|sin|` below it is parallel.
const INFINITY_TOLERANCE: f64 = 1e-12;
/// Rank test of the conic design matrix: second-smallest over largest singular value.
const CONIC_RANK_TOLERANCE: f64 = 1e-10;
/// Degeneracy test of a fitted conic: smallest over largest |eigenvalue| (normalised coords).
const CONIC_DEGENERACY_TOLERANCE: f64 = 1e-9;
/// The Sampson gradient is "zero" when it is this small relative to the terms that formed it.
const GRADIENT_CANCELLATION_TOLERANCE: f64 = 1e-12;
/// Iteration cap for the small decompositions (they converge in a few dozen).
const MAX_DECOMPOSITION_ITERATIONS: usize = 1000;

/// `(u, v) → (u, v, 1)`.
pub fn to_homogeneous(p: &Point2<f64>) -> Vector3<f64> {
    Vector3::new(p.x, p.y, 1.0)
}

/// `(x, y, w) → (x/w, y/w)`; `Err(PointAtInfinity)` when `w ≈ 0` relative to `‖h‖`.
pub fn from_homogeneous(h: &Vector3<f64>) -> Result<Point2<f64>, GeometryError> {
    if !h.iter().all(|c| c.is_finite()) {
        return Err(GeometryError::NonFinite { what: "homogeneous point" });
    }
    if h.z.abs() <= INFINITY_TOLERANCE * h.norm() || h.z == 0.0 {
        return Err(GeometryError::PointAtInfinity);
    }
    Ok(Point2::new(h.x / h.z, h.y / h.z))
}

/// The join of two homogeneous points, `a × b`: the line through both (unnormalised).
pub fn join(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    a.cross(b)
}

/// The meet of two homogeneous lines, `l × m`: their intersection (homogeneous, may be at
/// infinity).
pub fn meet(l: &Vector3<f64>, m: &Vector3<f64>) -> Vector3<f64> {
    l.cross(m)
}

/// An image line in unit-normal form: coefficients `(l1, l2, l3)` with `l1² + l2² = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    coefficients: Vector3<f64>,
}

impl Line {
    /// The line through `q1` and `q2`, oriented as `q̃1 × q̃2` (see the module docs).
    /// `Err(DegenerateLine)` when the points coincide (within a relative tolerance).
    pub fn through(q1: &Point2<f64>, q2: &Point2<f64>) -> Result<Self, GeometryError> {
        ensure_finite_points(&[*q1, *q2], "line point")?;
        let direction = q2 - q1;
        let length = direction.norm();
        let scale = 1.0_f64.max(q1.coords.amax()).max(q2.coords.amax());
        if length <= LINE_RELATIVE_TOLERANCE * scale {
            return Err(GeometryError::DegenerateLine { separation: length });
        }
        let normal = Vector2::new(-direction.y, direction.x) / length;
        let offset = -normal.dot(&q1.coords);
        Ok(Self { coefficients: Vector3::new(normal.x, normal.y, offset) })
    }

    /// Normalises any line `l` (e.g. a [`join`]) to unit-normal form, keeping its sign.
    /// `Err(LineAtInfinity)` when `l1 = l2 = 0` (relative to `|l3|`).
    pub fn from_coefficients(l: Vector3<f64>) -> Result<Self, GeometryError> {
        if !l.iter().all(|c| c.is_finite()) {
            return Err(GeometryError::NonFinite { what: "line coefficients" });
        }
        let normal_length = l.xy().norm();
        if normal_length == 0.0 || normal_length <= INFINITY_TOLERANCE * l.z.abs() {
            return Err(GeometryError::LineAtInfinity);
        }
        Ok(Self { coefficients: l / normal_length })
    }

    /// The unit-normal coefficients `l̂ = (l1, l2, l3)`.
    pub fn coefficients(&self) -> Vector3<f64> {
        self.coefficients
    }

    /// The unit normal `(l1, l2)`; positive distances lie on its side.
    pub fn normal(&self) -> Vector2<f64> {
        self.coefficients.xy()
    }

    /// Signed perpendicular distance of `p` to the line, pixels: `l̂ · p̃`.
    pub fn signed_distance(&self, p: &Point2<f64>) -> f64 {
        self.coefficients.dot(&to_homogeneous(p))
    }

    /// The same line with the opposite orientation.
    pub fn reversed(&self) -> Self {
        Self { coefficients: -self.coefficients }
    }

    /// Where two lines cross; `Err(ParallelLines)` when they are (nearly) parallel.
    pub fn meet(&self, other: &Line) -> Result<Point2<f64>, GeometryError> {
        let h = meet(&self.coefficients, &other.coefficients);
        // For unit normals h.z is the sine of the angle between the lines.
        if h.z.abs() <= INFINITY_TOLERANCE {
            return Err(GeometryError::ParallelLines);
        }
        Ok(Point2::new(h.x / h.z, h.y / h.z))
    }
}

/// A conic `p̃ᵀ C p̃ = 0`, `C` symmetric, unit Frobenius norm, sign fixed (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conic {
    matrix: Matrix3<f64>,
}

impl Conic {
    /// From any 3×3 matrix: its symmetric part (the same quadratic form), normalised.
    /// Degenerate conics are accepted here; only a zero or non-finite matrix is refused.
    pub fn from_matrix(m: Matrix3<f64>) -> Result<Self, GeometryError> {
        if !m.iter().all(|c| c.is_finite()) {
            return Err(GeometryError::NonFinite { what: "conic matrix" });
        }
        let symmetric = (m + m.transpose()) * 0.5;
        let norm = symmetric.norm();
        if norm == 0.0 {
            return Err(GeometryError::DegenerateConic { eigenvalue_ratio: 0.0 });
        }
        let mut matrix = symmetric / norm;
        if canonical_sign_is_negative(&matrix) {
            matrix = -matrix;
        }
        Ok(Self { matrix })
    }

    /// From `[a, b, c, d, e, f]` of `a u² + b uv + c v² + d u + e v + f = 0`.
    pub fn from_coefficients(k: [f64; 6]) -> Result<Self, GeometryError> {
        let [a, b, c, d, e, f] = k;
        Self::from_matrix(Matrix3::new(a, b / 2.0, d / 2.0, b / 2.0, c, e / 2.0, d / 2.0, e / 2.0, f))
    }

    /// The conic through five points (null vector of the 5×6 design matrix, in Hartley
    /// normalised coordinates). Errors: non-finite input; all points coincident; rank < 5
    /// (repeated points, four or more collinear); a degenerate conic (three collinear).
    pub fn fit_five_points(points: &[Point2<f64>; 5]) -> Result<Self, GeometryError> {
        ensure_finite_points(points, "conic point")?;
        let normaliser = hartley_normaliser(points)?;
        let mut design = Matrix6::<f64>::zeros(); // row 6 stays zero: a 6×6 SVD yields V fully
        for (row, p) in points.iter().enumerate() {
            let q = normaliser.apply(p);
            let monomials = [q.x * q.x, q.x * q.y, q.y * q.y, q.x, q.y, 1.0];
            for (col, value) in monomials.into_iter().enumerate() {
                design[(row, col)] = value;
            }
        }
        let svd = SVD::try_new_unordered(design, false, true, f64::EPSILON * 5.0, MAX_DECOMPOSITION_ITERATIONS)
            .ok_or(GeometryError::NumericalFailure { what: "conic SVD" })?;
        let v_t = svd.v_t.ok_or(GeometryError::NumericalFailure { what: "conic SVD" })?;
        let mut order: Vec<usize> = (0..6).collect();
        order.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
        let largest = svd.singular_values[order[5]];
        let second_smallest = svd.singular_values[order[1]];
        let singular_value_ratio = second_smallest / largest;
        if singular_value_ratio.is_nan() || singular_value_ratio < CONIC_RANK_TOLERANCE {
            return Err(GeometryError::ConicFitRankDeficient { singular_value_ratio });
        }
        let k = v_t.row(order[0]);
        let normalised = Conic::from_coefficients([k[0], k[1], k[2], k[3], k[4], k[5]])?;
        let eigen = SymmetricEigen::try_new(normalised.matrix, f64::EPSILON, MAX_DECOMPOSITION_ITERATIONS)
            .ok_or(GeometryError::NumericalFailure { what: "conic eigen-decomposition" })?;
        let magnitudes = eigen.eigenvalues.map(f64::abs);
        let eigenvalue_ratio = magnitudes.min() / magnitudes.max();
        if eigenvalue_ratio.is_nan() || eigenvalue_ratio < CONIC_DEGENERACY_TOLERANCE {
            return Err(GeometryError::DegenerateConic { eigenvalue_ratio });
        }
        // x_n = T x, so x_nᵀ C_n x_n = xᵀ (Tᵀ C_n T) x.
        let t = normaliser.matrix();
        Conic::from_matrix(t.transpose() * normalised.matrix * t)
    }

    /// The normalised symmetric matrix `C`.
    pub fn matrix(&self) -> &Matrix3<f64> {
        &self.matrix
    }

    /// `[a, b, c, d, e, f]` of `a u² + b uv + c v² + d u + e v + f` (same normalisation as
    /// [`Conic::matrix`]).
    pub fn coefficients(&self) -> [f64; 6] {
        let m = &self.matrix;
        [m[(0, 0)], 2.0 * m[(0, 1)], m[(1, 1)], 2.0 * m[(0, 2)], 2.0 * m[(1, 2)], m[(2, 2)]]
    }

    /// The algebraic residual `p̃ᵀ C p̃` (zero on the conic; not a distance).
    pub fn algebraic_residual(&self, p: &Point2<f64>) -> f64 {
        let h = to_homogeneous(p);
        h.dot(&(self.matrix * h))
    }

    /// Sampson distance `p̃ᵀCp̃ / (2‖(Cp̃)_{1:2}‖)`: the first-order (pixel) distance to the
    /// curve, signed as the conic (positive outside an ellipse). `Err(SampsonUndefined)` where
    /// the gradient vanishes, e.g. at the centre of a circle.
    pub fn sampson_distance(&self, p: &Point2<f64>) -> Result<f64, GeometryError> {
        ensure_finite_points(&[*p], "point")?;
        let h = to_homogeneous(p);
        let half_gradient = self.matrix * h;
        let gradient_norm = half_gradient.xy().norm();
        // The size of the terms whose sum is the gradient: cancellation below this is noise.
        let term_scale = (self.matrix.fixed_view::<2, 3>(0, 0).abs() * h.abs()).norm();
        if gradient_norm <= GRADIENT_CANCELLATION_TOLERANCE * term_scale || gradient_norm == 0.0 {
            return Err(GeometryError::SampsonUndefined);
        }
        Ok(h.dot(&half_gradient) / (2.0 * gradient_norm))
    }

    /// Whether `p` lies within `tolerance_px` of the curve by the Sampson distance
    /// ([`Conic::sampson_distance`]); false where that distance is undefined (the centre of
    /// a circle) or `p` is not finite.
    pub fn is_near(&self, p: &Point2<f64>, tolerance_px: f64) -> bool {
        self.sampson_distance(p).is_ok_and(|d| d.abs() <= tolerance_px)
    }
}

/// The sign rule: trace of the quadratic part positive; if zero, the first non-zero
/// coefficient `[a, b, c, d, e, f]` positive.
fn canonical_sign_is_negative(m: &Matrix3<f64>) -> bool {
    let trace = m[(0, 0)] + m[(1, 1)];
    if trace != 0.0 {
        return trace < 0.0;
    }
    [m[(0, 1)], m[(0, 2)], m[(1, 2)], m[(2, 2)]].into_iter().find(|&c| c != 0.0).is_some_and(|c| c < 0.0)
}

/// Similarity `x ↦ s (x − c)` taking a point set to centroid 0, mean distance √2.
struct HartleyNormaliser {
    centroid: Vector2<f64>,
    scale: f64,
}

impl HartleyNormaliser {
    fn apply(&self, p: &Point2<f64>) -> Vector2<f64> {
        (p.coords - self.centroid) * self.scale
    }

    fn matrix(&self) -> Matrix3<f64> {
        let s = self.scale;
        Matrix3::new(s, 0.0, -s * self.centroid.x, 0.0, s, -s * self.centroid.y, 0.0, 0.0, 1.0)
    }
}

fn hartley_normaliser(points: &[Point2<f64>]) -> Result<HartleyNormaliser, GeometryError> {
    let count = points.len() as f64;
    let centroid = points.iter().fold(Vector2::zeros(), |sum, p| sum + p.coords) / count;
    let mean_distance = points.iter().map(|p| (p.coords - centroid).norm()).sum::<f64>() / count;
    let magnitude = 1.0_f64.max(centroid.amax());
    if mean_distance <= LINE_RELATIVE_TOLERANCE * magnitude {
        return Err(GeometryError::CoincidentConicPoints);
    }
    Ok(HartleyNormaliser { centroid, scale: std::f64::consts::SQRT_2 / mean_distance })
}

mod ellipse;
pub use ellipse::Ellipse;

#[cfg(test)]
mod tests;

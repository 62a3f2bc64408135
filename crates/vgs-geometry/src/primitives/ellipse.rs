//! Ellipses: the conic of many points (least squares) and a conic's ellipse parameters.
//!
//! * [`Conic::fit_least_squares`] minimises `Σ (p̃ᵀ C p̃)²` over unit-norm conics, in Hartley
//!   normalised coordinates (the smallest eigenvector of the 6×6 scatter of the design rows
//!   `[u², uv, v², u, v, 1]`), and maps the conic back. With exactly five points it is the
//!   five-point fit. It is algebraic, not geometric: unbiased enough on the well-spread
//!   inliers of a detected ellipse, which is what it is for (vgs-vision's ellipse detector).
//! * [`Conic::fit_five_points_fast`] solves the five-point system by elimination, without
//!   the SVD's rank and degeneracy tests (for RANSAC hypotheses).
//! * [`Conic::ellipse`] reads centre, semi-axes and orientation off a conic that is a real
//!   ellipse (`b² − 4ac < 0` and the centre inside), and `None` for anything else.

use nalgebra::{Matrix2, Matrix6, Point2, SymmetricEigen, Vector2};

use super::{hartley_normaliser, Conic, MAX_DECOMPOSITION_ITERATIONS};
use crate::geometry_error::{ensure_finite_points, GeometryError};

/// A real ellipse in the image: centre, semi-axes (major first) and the direction of the major
/// axis (radians from `+u` towards `+v`, in `(−π/2, π/2]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    /// Centre, pixels.
    pub centre: Point2<f64>,
    /// Semi-major and semi-minor axis lengths, pixels (`semi_axes.0 ≥ semi_axes.1 > 0`).
    pub semi_axes: (f64, f64),
    /// Direction of the major axis, radians.
    pub angle: f64,
}

impl Ellipse {
    /// The point at parameter `t` (radians): `centre + a cos t · major + b sin t · minor`.
    pub fn point_at(&self, t: f64) -> Point2<f64> {
        let (major, minor) = self.axes();
        self.centre + major * (self.semi_axes.0 * t.cos()) + minor * (self.semi_axes.1 * t.sin())
    }

    /// `count` points at evenly spaced parameters starting at `t0`.
    pub fn points(&self, count: usize, t0: f64) -> Vec<Point2<f64>> {
        let step = std::f64::consts::TAU / count.max(1) as f64;
        (0..count).map(|k| self.point_at(t0 + step * k as f64)).collect()
    }

    /// Unit vectors along the major and minor axes.
    pub fn axes(&self) -> (Vector2<f64>, Vector2<f64>) {
        let (sin, cos) = self.angle.sin_cos();
        (Vector2::new(cos, sin), Vector2::new(-sin, cos))
    }

    /// Perimeter (Ramanujan's second approximation; exact for a circle).
    pub fn perimeter(&self) -> f64 {
        let (a, b) = self.semi_axes;
        let h = ((a - b) / (a + b)).powi(2);
        std::f64::consts::PI * (a + b) * (1.0 + 3.0 * h / (10.0 + (4.0 - 3.0 * h).sqrt()))
    }
}

impl Conic {
    /// The conic minimising the algebraic residuals of `points` (module docs). Errors:
    /// fewer than five points, non-finite input, all points coincident, or a numerical failure.
    pub fn fit_least_squares(points: &[Point2<f64>]) -> Result<Self, GeometryError> {
        if points.len() < 5 {
            return Err(GeometryError::ConicFitRankDeficient { singular_value_ratio: 0.0 });
        }
        ensure_finite_points(points, "conic point")?;
        let normaliser = hartley_normaliser(points)?;
        let mut scatter = Matrix6::<f64>::zeros();
        for p in points {
            let q = normaliser.apply(p);
            let row = nalgebra::Vector6::new(q.x * q.x, q.x * q.y, q.y * q.y, q.x, q.y, 1.0);
            scatter += row * row.transpose();
        }
        let eigen = SymmetricEigen::try_new(scatter, f64::EPSILON, MAX_DECOMPOSITION_ITERATIONS)
            .ok_or(GeometryError::NumericalFailure { what: "conic scatter eigen-decomposition" })?;
        let smallest = eigen.eigenvalues.imin();
        let k = eigen.eigenvectors.column(smallest);
        let normalised = Conic::from_coefficients([k[0], k[1], k[2], k[3], k[4], k[5]])?;
        let t = normaliser.matrix();
        Conic::from_matrix(t.transpose() * normalised.matrix * t)
    }

    /// The conic through five points by Gaussian elimination on the same normalised 5×6
    /// design system as [`Conic::fit_five_points`], without its SVD rank and degeneracy tests:
    /// `None` for coincident points or a pivot below 1e-10. For RANSAC hypotheses (vgs-vision's
    /// ellipse detector), where the SVD was ≈ 40 % of the detector's time (perf, four Rim
    /// frames) and a degenerate sample only costs a hypothesis that the ellipse test rejects.
    pub fn fit_five_points_fast(points: &[Point2<f64>; 5]) -> Option<Self> {
        let normaliser = hartley_normaliser(points).ok()?;
        let mut rows = [[0.0f64; 6]; 5];
        for (row, p) in rows.iter_mut().zip(points) {
            let q = normaliser.apply(p);
            *row = [q.x * q.x, q.x * q.y, q.y * q.y, q.x, q.y, 1.0];
        }
        // Reduced row echelon form with partial pivoting (Gauss–Jordan); the one column
        // without a pivot is free. Entries left of a pivot are not cleared: they are ≈ 0 by
        // then, and a near-degenerate sample only yields a conic the ellipse test rejects.
        let mut pivots = [usize::MAX; 5];
        let mut rank = 0;
        for column in 0..6 {
            if rank == 5 {
                break;
            }
            let best = (rank..5).max_by(|&a, &b| rows[a][column].abs().total_cmp(&rows[b][column].abs()))?;
            if rows[best][column].abs() < 1e-10 {
                continue;
            }
            rows.swap(rank, best);
            let pivot_row = rows[rank];
            for (r, row) in rows.iter_mut().enumerate() {
                if r != rank {
                    let factor = row[column] / pivot_row[column];
                    row.iter_mut().zip(&pivot_row).skip(column).for_each(|(v, p)| *v -= factor * p);
                }
            }
            pivots[rank] = column;
            rank += 1;
        }
        if rank < 5 {
            return None;
        }
        let free = (0..6).find(|c| !pivots.contains(c))?;
        let mut k = [0.0f64; 6];
        k[free] = 1.0;
        for (r, &column) in pivots.iter().enumerate() {
            k[column] = -rows[r][free] / rows[r][column];
        }
        let normalised = Conic::from_coefficients(k).ok()?;
        let t = normaliser.matrix();
        Conic::from_matrix(t.transpose() * normalised.matrix * t).ok()
    }

    /// Centre, semi-axes and orientation if this conic is a real, non-degenerate ellipse.
    pub fn ellipse(&self) -> Option<Ellipse> {
        let [a, b, c, d, e, _] = self.coefficients();
        if b * b - 4.0 * a * c >= 0.0 {
            return None;
        }
        let quadratic = Matrix2::new(a, b / 2.0, b / 2.0, c);
        let centre = quadratic.try_inverse()? * Vector2::new(-d / 2.0, -e / 2.0);
        let centre = Point2::from(centre);
        // The form's value at the centre: negative inside a real ellipse (trace > 0).
        let at_centre = self.algebraic_residual(&centre);
        let eigen = SymmetricEigen::new(quadratic);
        let (l0, l1) = (eigen.eigenvalues[0], eigen.eigenvalues[1]);
        if !(at_centre < 0.0 && l0 > 0.0 && l1 > 0.0) {
            return None;
        }
        // The smaller eigenvalue belongs to the major axis.
        let (major_index, l_major, l_minor) = if l0 <= l1 { (0, l0, l1) } else { (1, l1, l0) };
        let semi_axes = ((-at_centre / l_major).sqrt(), (-at_centre / l_minor).sqrt());
        let direction = eigen.eigenvectors.column(major_index);
        let mut angle = direction[1].atan2(direction[0]);
        if angle > std::f64::consts::FRAC_PI_2 {
            angle -= std::f64::consts::PI;
        } else if angle <= -std::f64::consts::FRAC_PI_2 {
            angle += std::f64::consts::PI;
        }
        let finite = centre.x.is_finite() && centre.y.is_finite() && semi_axes.0.is_finite() && semi_axes.1.is_finite();
        finite.then_some(Ellipse { centre, semi_axes, angle })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Ellipse {
        Ellipse { centre: Point2::new(320.0, 240.0), semi_axes: (60.0, 25.0), angle: 0.4 }
    }

    /// Points of a known ellipse give it back: by the least-squares fit of 40 points (with
    /// ±0.5 px of deterministic noise) and exactly by five.
    #[test]
    fn fits_recover_the_ellipse() {
        let truth = sample();
        let noisy: Vec<Point2<f64>> = truth
            .points(40, 0.1)
            .into_iter()
            .enumerate()
            .map(|(i, p)| {
                p + Vector2::new(0.5 * ((i * 7 % 5) as f64 / 2.0 - 1.0), 0.5 * ((i * 3 % 4) as f64 / 1.5 - 1.0))
            })
            .collect();
        let fitted = Conic::fit_least_squares(&noisy).unwrap().ellipse().unwrap();
        assert!((fitted.centre - truth.centre).norm() < 0.5, "{fitted:?}");
        assert!((fitted.semi_axes.0 - 60.0).abs() < 0.7 && (fitted.semi_axes.1 - 25.0).abs() < 0.7, "{fitted:?}");
        assert!((fitted.angle - 0.4).abs() < 0.02, "{fitted:?}");
        let five: [Point2<f64>; 5] = truth.points(5, 0.3).try_into().unwrap();
        let exact = Conic::fit_five_points(&five).unwrap().ellipse().unwrap();
        assert!((exact.centre - truth.centre).norm() < 1e-6 && (exact.semi_axes.1 - 25.0).abs() < 1e-6);
        // The fast five-point fit gives the same conic; coincident points give none.
        let fast = Conic::fit_five_points_fast(&five).unwrap();
        let checked = Conic::fit_five_points(&five).unwrap();
        assert!((fast.matrix() - checked.matrix()).norm() < 1e-9, "{fast:?} vs {checked:?}");
        assert!(Conic::fit_five_points_fast(&[truth.centre; 5]).is_none());
        // Every sampled point lies on the conic it came from.
        let conic = Conic::fit_least_squares(&truth.points(12, 0.0)).unwrap();
        for p in truth.points(9, 0.2) {
            assert!(conic.sampson_distance(&p).unwrap().abs() < 1e-6);
        }
    }

    /// A hyperbola, a parabola and a degenerate pair of lines are not ellipses; too few points
    /// are an error.
    #[test]
    fn only_real_ellipses_have_parameters() {
        let hyperbola = Conic::from_coefficients([1.0, 0.0, -1.0, 0.0, 0.0, -1.0]).unwrap();
        assert!(hyperbola.ellipse().is_none());
        let parabola = Conic::from_coefficients([1.0, 0.0, 0.0, 0.0, -1.0, 0.0]).unwrap();
        assert!(parabola.ellipse().is_none());
        // x² + y² + 1 = 0 has no real point.
        let imaginary = Conic::from_coefficients([1.0, 0.0, 1.0, 0.0, 0.0, 1.0]).unwrap();
        assert!(imaginary.ellipse().is_none());
        let circle = Conic::from_coefficients([1.0, 0.0, 1.0, 0.0, 0.0, -4.0]).unwrap().ellipse().unwrap();
        assert!((circle.semi_axes.0 - 2.0).abs() < 1e-9 && (circle.semi_axes.1 - 2.0).abs() < 1e-9);
        assert!((circle.perimeter() - 4.0 * std::f64::consts::PI).abs() < 1e-9);
        let four = sample().points(4, 0.0);
        assert!(Conic::fit_least_squares(&four).is_err());
    }
}

//! [`GeometryError`]: every way a geometric computation in this crate can refuse its input.
//!
//! Hand-written (`Display` + `std::error::Error`) because this crate depends on `nalgebra`
//! only. Callers that enumerate thousands of candidates are expected to *skip* a candidate whose
//! error function returns `Err` (and count it), never to substitute a value: every variant means
//! "there is no meaningful number here", not "the number is large".

use std::fmt;

/// Why a geometric quantity could not be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum GeometryError {
    /// An input coordinate or score was NaN or infinite; `what` names the input.
    NonFinite {
        /// Which input was not finite.
        what: &'static str,
    },
    /// Two points that should define a line coincide (closer than the tolerance).
    DegenerateLine {
        /// Distance between the two points, pixels.
        separation: f64,
    },
    /// Line coefficients `(l1, l2, l3)` with `l1 = l2 = 0`: the line at infinity (or zero).
    LineAtInfinity,
    /// A homogeneous point with `w = 0` has no pixel coordinates.
    PointAtInfinity,
    /// Two lines are parallel, so they meet at infinity.
    ParallelLines,
    /// The five conic points have (almost) no spread: all coincide.
    CoincidentConicPoints,
    /// The 5×6 conic design matrix has rank < 5: coincident points or four or more collinear
    /// points, so the conics through the points form a family, not a single conic.
    ConicFitRankDeficient {
        /// Smallest non-trivial singular value over the largest (normalised coordinates).
        singular_value_ratio: f64,
    },
    /// The fitted conic is degenerate (`det C ≈ 0`: a line pair, e.g. three points collinear).
    DegenerateConic {
        /// Smallest over largest absolute eigenvalue of `C` (normalised coordinates).
        eigenvalue_ratio: f64,
    },
    /// The conic's gradient vanishes at the point (e.g. the centre of a circle), so the
    /// Sampson distance is undefined.
    SampsonUndefined,
    /// An iterative decomposition (SVD / eigen) did not converge.
    NumericalFailure {
        /// Which decomposition failed.
        what: &'static str,
    },
    /// A kernel was handed the wrong number of points.
    WrongNodeCount {
        /// Kernel name (`"p2p"`, …).
        kernel: &'static str,
        /// Nodes the kernel has.
        expected: usize,
        /// Points supplied.
        got: usize,
    },
    /// A kernel name that is not in the kernel table.
    UnknownKernel(String),
    /// A configuration value is out of range.
    InvalidConfig {
        /// Which field, and what it must be.
        what: &'static str,
    },
    /// More points (or segments) than a `u32` candidate index can address.
    TooManyPoints {
        /// Number supplied.
        count: usize,
    },
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { what } => write!(f, "{what} is not finite"),
            Self::DegenerateLine { separation } => {
                write!(f, "the two points of a line coincide (separation {separation:e} px)")
            }
            Self::LineAtInfinity => write!(f, "line coefficients have l1 = l2 = 0"),
            Self::PointAtInfinity => write!(f, "homogeneous point has w = 0"),
            Self::ParallelLines => write!(f, "the lines are parallel and meet at infinity"),
            Self::CoincidentConicPoints => write!(f, "the five conic points coincide"),
            Self::ConicFitRankDeficient { singular_value_ratio } => write!(
                f,
                "conic fit is rank deficient (singular value ratio {singular_value_ratio:e}): \
                 coincident points or four collinear points"
            ),
            Self::DegenerateConic { eigenvalue_ratio } => write!(
                f,
                "fitted conic is degenerate (eigenvalue ratio {eigenvalue_ratio:e}): \
                 three of the points are collinear"
            ),
            Self::SampsonUndefined => {
                write!(f, "the conic gradient vanishes at the point (Sampson undefined)")
            }
            Self::NumericalFailure { what } => write!(f, "{what} did not converge"),
            Self::WrongNodeCount { kernel, expected, got } => {
                write!(f, "kernel {kernel} takes {expected} points, got {got}")
            }
            Self::UnknownKernel(name) => {
                write!(f, "unknown kernel {name:?} (known: {})", crate::kernel::KernelKind::names().join(", "))
            }
            Self::InvalidConfig { what } => write!(f, "invalid configuration: {what}"),
            Self::TooManyPoints { count } => {
                write!(f, "{count} points exceed the u32 candidate index range")
            }
        }
    }
}

impl std::error::Error for GeometryError {}

/// `Ok(())` when every coordinate of every point is finite.
pub(crate) fn ensure_finite_points(points: &[nalgebra::Point2<f64>], what: &'static str) -> Result<(), GeometryError> {
    if points.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
        Ok(())
    } else {
        Err(GeometryError::NonFinite { what })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_problem() {
        let e = GeometryError::WrongNodeCount { kernel: "p2l", expected: 3, got: 2 };
        assert_eq!(e.to_string(), "kernel p2l takes 3 points, got 2");
        let e = GeometryError::UnknownKernel("p2x".into());
        assert_eq!(e.to_string(), "unknown kernel \"p2x\" (known: p2p, p2l, l2l, p2c)");
        let boxed: Box<dyn std::error::Error> = Box::new(GeometryError::ParallelLines);
        assert!(boxed.to_string().contains("parallel"));
    }
}

//! [`EvalError`], the one error type of the crate.

use std::path::PathBuf;

use vgs_geometry::GeometryError;
use vgs_sim::SimError;
use vgs_vision::VisionError;

/// Everything that can go wrong while evaluating.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// A label map whose length is not `width × height`.
    #[error("label map holds {got} pixels, a {width}×{height} image needs {expected}")]
    LabelMapSize {
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
        /// `width × height`.
        expected: usize,
        /// Pixels supplied.
        got: usize,
    },
    /// A region tolerance that is negative, NaN or infinite.
    #[error("tolerance must be finite and ≥ 0 pixels, got {0}")]
    InvalidTolerance(f64),
    /// A kernel of the truth names a kind the kernel table does not know.
    #[error("kernel {index} of the truth: {source}")]
    UnknownKernel {
        /// Position of the kernel in the truth.
        index: usize,
        /// The parse error.
        #[source]
        source: GeometryError,
    },
    /// A kernel given a number of roles other than its kind has.
    #[error("{kernel} relates {expected} roles, {got} were given")]
    RoleCount {
        /// Kernel name.
        kernel: &'static str,
        /// Roles the kernel kind has.
        expected: usize,
        /// Roles given.
        got: usize,
    },
    /// A kernel names a role the truth does not describe.
    #[error("role '{0}' is named by a kernel but missing from the truth's roles")]
    UnknownRole(String),
    /// A role label of 0 (0 means "no role" in the parts maps).
    #[error("role '{0}' has label 0, which the parts maps reserve for 'no role'")]
    ZeroLabel(String),
    /// A candidate with the wrong number of points or indices.
    #[error("{kernel} candidates have {expected} points, got {got}")]
    WrongPointCount {
        /// Kernel name.
        kernel: &'static str,
        /// Nodes of the kernel.
        expected: usize,
        /// Points given.
        got: usize,
    },
    /// A candidate index past the end of its point list.
    #[error("candidate index {index} is out of range for {count} points")]
    IndexOutOfRange {
        /// The index.
        index: u32,
        /// Length of the point list.
        count: usize,
    },
    /// An evaluation parameter out of range.
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// Two scenes that should differ only in the setting differ in more.
    #[error("scenes cannot be compared: {0}")]
    MismatchedScenes(String),
    /// A render whose buffers do not match its size.
    #[error("render of frame {frame} has inconsistent buffers")]
    BadRender {
        /// The frame.
        frame: u32,
    },
    /// A decoded video that does not match what was encoded.
    #[error("{path}: {message}")]
    Video {
        /// The video file.
        path: PathBuf,
        /// What differs.
        message: String,
    },
    /// From `vgs-geometry`.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// From `vgs-vision`.
    #[error(transparent)]
    Vision(#[from] VisionError),
    /// From `vgs-sim`.
    #[error(transparent)]
    Sim(#[from] SimError),
}

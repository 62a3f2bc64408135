//! [`LearnError`], the one error type of the crate.

use std::path::PathBuf;

/// Everything that can go wrong preparing a demo, training, inferring or reading skills.
#[derive(Debug, thiserror::Error)]
pub enum LearnError {
    /// The network or a model file.
    #[error(transparent)]
    Model(#[from] vgs_model::ModelError),
    /// Frames, keypoints, patches or lines.
    #[error(transparent)]
    Vision(#[from] vgs_vision::VisionError),
    /// Candidate enumeration or kernel errors.
    #[error("geometry: {0}")]
    Geometry(#[from] vgs_geometry::GeometryError),
    /// A tensor operation failed.
    #[error("tensor operation failed: {0}")]
    Tensor(#[from] candle_core::Error),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A skill file is not valid.
    #[error("{path}: invalid skill: {message}")]
    Skill {
        /// The file (empty for an in-memory text).
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A configuration value is out of range or inconsistent.
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// The demonstration gives nothing to learn from.
    #[error("demo unusable: {0}")]
    BadDemo(String),
    /// A checkpoint is missing, unreadable or does not match the run.
    #[error("{path}: checkpoint: {message}")]
    Checkpoint {
        /// The checkpoint file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, LearnError>;

//! [`ModelError`], the one error type of the crate.

use std::path::PathBuf;

/// Everything that can go wrong building, running, saving or loading a model.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// A tensor operation failed (shape mismatch inside the network, device error, …).
    #[error("tensor operation failed: {0}")]
    Tensor(#[from] candle_core::Error),
    /// A configuration value is out of range.
    #[error("invalid model configuration: {0}")]
    InvalidConfig(String),
    /// An input handed to the network is malformed (wrong patch shape, index out of range, …).
    #[error("invalid model input: {0}")]
    InvalidInput(String),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The metadata file (`NAME.json`) is not valid JSON of the expected form.
    #[error("{path}: malformed model metadata: {message}")]
    BadMetadata {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The model files were written by another, incompatible format version.
    #[error(
        "{path}: model format version {found} is not supported (this build reads versions {oldest} to {supported})"
    )]
    UnsupportedVersion {
        /// The file.
        path: PathBuf,
        /// Version found in the file.
        found: u32,
        /// The oldest version this build reads.
        oldest: u32,
        /// The version this build writes (the newest it reads).
        supported: u32,
    },
    /// The weights file is not a readable safetensors file (truncated, corrupt, wrong type).
    #[error("{path}: unreadable weights file: {message}")]
    BadWeights {
        /// The file.
        path: PathBuf,
        /// What the safetensors reader said.
        message: String,
    },
    /// A tensor the metadata requires is absent from the weights file.
    #[error("{path}: missing tensor {name}")]
    MissingTensor {
        /// The file.
        path: PathBuf,
        /// Tensor name.
        name: String,
    },
    /// A tensor has another shape than the metadata's configuration implies.
    #[error("{path}: tensor {name} has shape {found:?}, expected {expected:?}")]
    ShapeMismatch {
        /// The file.
        path: PathBuf,
        /// Tensor name.
        name: String,
        /// Shape in the file.
        found: Vec<usize>,
        /// Shape the configuration implies.
        expected: Vec<usize>,
    },
    /// A tensor holds NaN or infinite values.
    #[error("{path}: tensor {name} holds non-finite values")]
    NonFiniteWeights {
        /// The file.
        path: PathBuf,
        /// Tensor name.
        name: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, ModelError>;

//! The simulator's error type.

use std::path::PathBuf;

/// What can go wrong building, rendering or writing a scene.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A scene specification that can't be rendered (zero frames, absurd size, …).
    #[error("invalid scene: {0}")]
    InvalidSpec(String),
    /// An unknown task, demonstrator or setting name.
    #[error("unknown {kind} '{name}' (expected one of: {expected})")]
    UnknownName {
        /// What was being named ("task", "setting", …).
        kind: &'static str,
        /// The name given.
        name: String,
        /// The accepted names.
        expected: &'static str,
    },
    /// A texture file that can't be read or decoded.
    #[error("texture: {0}")]
    Texture(String),
    /// The output directory exists and is not empty.
    #[error("output directory {0} exists and is not empty (use --force to overwrite)")]
    OutputNotEmpty(PathBuf),
    /// A file system error, with the path it concerns.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// An image that could not be encoded.
    #[error("{path}: {message}")]
    Encode {
        /// The file being written.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

//! The one error type of the crate.
//!
//! Every variant that comes from a file names the file; every variant that comes from a frame
//! names the frame index (its position in the source, before any stride), so a user can find the
//! bad input without a debugger.

use std::path::PathBuf;

/// How to install ffmpeg, repeated in every error that needs it.
pub const FFMPEG_INSTALL_HINT: &str =
    "install it with `apt-get update && apt-get install -y --no-install-recommends ffmpeg` \
     (Debian/Ubuntu), or point VGS_FFMPEG / VGS_FFPROBE at the binaries";

/// Everything that can go wrong in `vgs-vision`.
#[derive(Debug, thiserror::Error)]
pub enum VisionError {
    /// Reading or writing a file or directory failed.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory involved.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },

    /// An image file (a frame of a directory or an animated GIF) could not be decoded.
    #[error("{path}: cannot decode frame {frame}: {source}")]
    Decode {
        /// The file that failed.
        path: PathBuf,
        /// Index of the frame in the source.
        frame: usize,
        /// The decoder's error.
        #[source]
        source: image::ImageError,
    },

    /// The input holds no frame at all (an empty directory, a GIF without frames, an empty video).
    #[error("{path}: no frames found ({detail})")]
    NoFrames {
        /// The input that was opened.
        path: PathBuf,
        /// What was looked for.
        detail: String,
    },

    /// A frame has a different size from the first frame of its source (and no resize was asked).
    #[error(
        "{path}: frame {frame} is {found_width}x{found_height} but the first frame is \
         {width}x{height}; set a resize in SourceOptions to mix sizes"
    )]
    FrameSizeChanged {
        /// The file holding the frame.
        path: PathBuf,
        /// Index of the frame in the source.
        frame: usize,
        /// Width of the first frame.
        width: u32,
        /// Height of the first frame.
        height: u32,
        /// Width of this frame.
        found_width: u32,
        /// Height of this frame.
        found_height: u32,
    },

    /// The ffmpeg or ffprobe program could not be started because it is not installed.
    #[error("`{program}` was not found: video files need ffmpeg; {hint}", hint = FFMPEG_INSTALL_HINT)]
    FfmpegMissing {
        /// The program that was looked for.
        program: String,
    },

    /// ffmpeg or ffprobe ran but failed (bad, corrupt or unsupported video; encoder error).
    #[error("{path}: ffmpeg failed{at}: {message}", at = frame.map(|f| format!(" at frame {f}")).unwrap_or_default())]
    Ffmpeg {
        /// The video being read or written.
        path: PathBuf,
        /// The frame being decoded or encoded when it failed, if known.
        frame: Option<usize>,
        /// What ffmpeg said (its last stderr lines), or what was wrong with its output.
        message: String,
    },

    /// Encoding an image (PNG, GIF) failed.
    #[error("{path}: cannot encode: {source}")]
    Encode {
        /// The file being written.
        path: PathBuf,
        /// The encoder's error.
        #[source]
        source: image::ImageError,
    },

    /// A configuration value or argument is out of its valid range.
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),

    /// Serialising JSON failed.
    #[error("{path}: cannot write JSON: {source}")]
    Json {
        /// The file being written.
        path: PathBuf,
        /// The serialiser's error.
        #[source]
        source: serde_json::Error,
    },
}

impl VisionError {
    /// Wraps an I/O error with the path it concerns.
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        VisionError::Io { path: path.into(), source }
    }
}

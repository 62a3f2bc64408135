//! Encoding frames to a video file with the ffmpeg CLI.
//!
//! Frames are piped raw (RGB24) into `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i -`.
//! The container follows the file extension (`.mp4`, `.avi`, `.mkv`, …). The file appears
//! atomically: ffmpeg writes `.NAME.tmp-PID-N.EXT` in the same directory, and
//! [`VideoWriter::finish`] renames it; a writer dropped without `finish` kills ffmpeg and removes
//! the temporary file.
//!
//! Quality (decisions): H.264 through libx264 with a constant quantiser `-qp` (default 10: visually
//! lossless, ≈ 40 dB on textured frames) and `yuv420p` so every player reads it; when libx264 is
//! not compiled in, MPEG-4 part 2 with `-q:v 2`. 4:2:0 chroma needs an even width and height.

use super::ffmpeg::{spawn, FfmpegPaths, StderrTail};
use crate::VisionError;
use image::RgbImage;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Which encoder ffmpeg uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VideoCodec {
    /// H.264 if libx264 is available, else MPEG-4 part 2.
    Auto,
    /// H.264 (libx264), constant quantiser.
    H264,
    /// MPEG-4 part 2 (ffmpeg's own `mpeg4` encoder).
    Mpeg4,
    /// Motion JPEG (typically in `.avi`).
    Mjpeg,
}

/// Settings of a [`VideoWriter`].
#[derive(Debug, Clone)]
pub struct VideoWriterOptions {
    /// Frame rate written into the file.
    pub frames_per_second: f64,
    /// The encoder.
    pub codec: VideoCodec,
    /// H.264 constant quantiser (`-qp`, 1–51, lower is better). Default 10.
    pub h264_qp: u8,
    /// MPEG-4 / MJPEG quantiser scale (`-q:v`, 1–31, lower is better). Default 2.
    pub mpeg_qscale: u8,
    /// Where ffmpeg is.
    pub ffmpeg: FfmpegPaths,
}

impl Default for VideoWriterOptions {
    fn default() -> Self {
        VideoWriterOptions {
            frames_per_second: 30.0,
            codec: VideoCodec::Auto,
            h264_qp: 10,
            mpeg_qscale: 2,
            ffmpeg: FfmpegPaths::default(),
        }
    }
}

/// Encodes RGB frames of one size into a video file.
pub struct VideoWriter {
    path: PathBuf,
    temp_path: PathBuf,
    width: u32,
    height: u32,
    codec: VideoCodec,
    child: Child,
    stdin: Option<ChildStdin>,
    stderr: StderrTail,
    written: usize,
    finished: bool,
}

impl std::fmt::Debug for VideoWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VideoWriter")
            .field("path", &self.path)
            .field("size", &(self.width, self.height))
            .field("codec", &self.codec)
            .field("written", &self.written)
            .finish_non_exhaustive()
    }
}

static TEMP_COUNTER: AtomicUsize = AtomicUsize::new(0);

impl VideoWriter {
    /// Starts ffmpeg writing `width`×`height` frames to `path` (which needs an extension).
    pub fn create(
        path: impl AsRef<Path>,
        width: u32,
        height: u32,
        options: &VideoWriterOptions,
    ) -> Result<Self, VisionError> {
        let path = path.as_ref().to_path_buf();
        validate(&path, width, height, options)?;
        let codec = resolve_codec(options)?;
        let temp_path = temp_path_for(&path)?;
        let mut args: Vec<String> = vec![
            "-hide_banner".into(),
            "-nostdin".into(),
            "-v".into(),
            "error".into(),
            "-y".into(),
            "-f".into(),
            "rawvideo".into(),
            "-pix_fmt".into(),
            "rgb24".into(),
            "-s".into(),
            format!("{width}x{height}"),
            "-r".into(),
            format!("{}", options.frames_per_second),
            "-i".into(),
            "-".into(),
            "-an".into(),
        ];
        args.extend(codec_args(codec, options));
        let mut os_args: Vec<std::ffi::OsString> = args.into_iter().map(Into::into).collect();
        os_args.push(temp_path.as_os_str().to_os_string());
        let (mut child, stderr) = spawn(&options.ffmpeg.ffmpeg, &os_args, Stdio::piped(), Stdio::null())?;
        let stdin = child.stdin.take();
        Ok(VideoWriter { path, temp_path, width, height, codec, child, stdin, stderr, written: 0, finished: false })
    }

    /// The encoder in use (never [`VideoCodec::Auto`]).
    pub fn codec(&self) -> VideoCodec {
        self.codec
    }

    /// Number of frames written so far.
    pub fn frames_written(&self) -> usize {
        self.written
    }

    /// Sends one frame to the encoder; it must have the writer's size.
    pub fn write_frame(&mut self, image: &RgbImage) -> Result<(), VisionError> {
        if image.dimensions() != (self.width, self.height) {
            return Err(VisionError::InvalidConfig(format!(
                "{}: frame {} is {}x{}, the video is {}x{}",
                self.path.display(),
                self.written,
                image.width(),
                image.height(),
                self.width,
                self.height
            )));
        }
        let Some(stdin) = self.stdin.as_mut() else {
            return Err(self.failure("the writer is already closed".into()));
        };
        if let Err(error) = stdin.write_all(image.as_raw()) {
            self.stdin = None;
            let _ = self.child.wait();
            let said = self.stderr.finish();
            return Err(self.failure(format!("cannot send the frame ({error}): {said}")));
        }
        self.written += 1;
        Ok(())
    }

    /// Closes the stream, waits for ffmpeg and moves the file into place; returns its path.
    pub fn finish(mut self) -> Result<PathBuf, VisionError> {
        self.stdin = None;
        let status = self.child.wait().map_err(|e| VisionError::io(&self.path, e))?;
        let said = self.stderr.finish();
        if !status.success() {
            return Err(self.failure(format!("ffmpeg exited with {status}: {said}")));
        }
        if self.written == 0 {
            return Err(self.failure("no frame was written".into()));
        }
        std::fs::rename(&self.temp_path, &self.path).map_err(|e| VisionError::io(&self.path, e))?;
        self.finished = true;
        Ok(self.path.clone())
    }

    fn failure(&self, message: String) -> VisionError {
        VisionError::Ffmpeg { path: self.path.clone(), frame: Some(self.written), message }
    }
}

impl Drop for VideoWriter {
    fn drop(&mut self) {
        if self.finished {
            return;
        }
        self.stdin = None;
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
        let _ = std::fs::remove_file(&self.temp_path);
    }
}

fn validate(path: &Path, width: u32, height: u32, options: &VideoWriterOptions) -> Result<(), VisionError> {
    let invalid = |message: String| Err(VisionError::InvalidConfig(message));
    if path.extension().is_none() {
        return invalid(format!(
            "{}: a video path needs an extension such as .mp4 (it picks the container)",
            path.display()
        ));
    }
    if width == 0 || height == 0 || width % 2 == 1 || height % 2 == 1 {
        return invalid(format!(
            "{}: video size {width}x{height}: width and height must be even and positive (4:2:0)",
            path.display()
        ));
    }
    if !(options.frames_per_second.is_finite() && options.frames_per_second > 0.0) {
        return invalid(format!("frames_per_second must be positive, got {}", options.frames_per_second));
    }
    if !(1..=51).contains(&options.h264_qp) || !(1..=31).contains(&options.mpeg_qscale) {
        return invalid("h264_qp must be in 1..=51 and mpeg_qscale in 1..=31".into());
    }
    Ok(())
}

fn resolve_codec(options: &VideoWriterOptions) -> Result<VideoCodec, VisionError> {
    if options.codec != VideoCodec::Auto {
        return Ok(options.codec);
    }
    let has_x264 = options.ffmpeg.encoders()?.iter().any(|name| name == "libx264");
    Ok(if has_x264 { VideoCodec::H264 } else { VideoCodec::Mpeg4 })
}

fn codec_args(codec: VideoCodec, options: &VideoWriterOptions) -> Vec<String> {
    let args: Vec<String> = match codec {
        VideoCodec::H264 | VideoCodec::Auto => vec![
            "-c:v".into(),
            "libx264".into(),
            "-preset".into(),
            "fast".into(),
            "-qp".into(),
            options.h264_qp.to_string(),
            "-pix_fmt".into(),
            "yuv420p".into(),
        ],
        VideoCodec::Mpeg4 => vec![
            "-c:v".into(),
            "mpeg4".into(),
            "-q:v".into(),
            options.mpeg_qscale.to_string(),
            "-pix_fmt".into(),
            "yuv420p".into(),
        ],
        VideoCodec::Mjpeg => vec![
            "-c:v".into(),
            "mjpeg".into(),
            "-q:v".into(),
            options.mpeg_qscale.to_string(),
            "-pix_fmt".into(),
            "yuvj420p".into(),
        ],
    };
    args
}

fn temp_path_for(path: &Path) -> Result<PathBuf, VisionError> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| VisionError::InvalidConfig(format!("{}: not a file path", path.display())))?;
    let extension = path.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_default();
    let counter = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
    let temp_name = format!(".{name}.tmp-{}-{counter}.{extension}", std::process::id());
    Ok(path.with_file_name(temp_name))
}

//! Running the ffmpeg / ffprobe command-line programs.
//!
//! Decisions: no FFI. Videos are decoded and encoded by spawning Debian's `ffmpeg` with a raw
//! RGB24 pipe; their size comes from `ffprobe`. The programs are found on `PATH` unless the
//! environment variables `VGS_FFMPEG` / `VGS_FFPROBE` (or [`FfmpegPaths`]) say otherwise. A
//! missing program is [`VisionError::FfmpegMissing`], whose message says how to install it.
//! stderr of every child is drained on its own thread (so a chatty ffmpeg cannot block on a full
//! pipe) and its tail ends up in [`VisionError::Ffmpeg`].

use crate::VisionError;
use std::ffi::OsStr;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStderr, Command, Stdio};
use std::thread::JoinHandle;

/// Largest accepted video width or height (a damaged header must not make us allocate 100 GB).
pub const MAX_VIDEO_SIDE: u32 = 16_384;

/// How many bytes of a child's stderr are kept for error messages (the tail).
const STDERR_TAIL_BYTES: usize = 4096;

/// Where the ffmpeg and ffprobe programs are.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FfmpegPaths {
    /// The `ffmpeg` program (a name looked up on `PATH`, or a path).
    pub ffmpeg: PathBuf,
    /// The `ffprobe` program (a name looked up on `PATH`, or a path).
    pub ffprobe: PathBuf,
}

impl Default for FfmpegPaths {
    /// `$VGS_FFMPEG` / `$VGS_FFPROBE` if set, else `ffmpeg` / `ffprobe` on `PATH`.
    fn default() -> Self {
        let from_env = |name: &str, fallback: &str| {
            std::env::var_os(name)
                .filter(|value| !value.is_empty())
                .map_or_else(|| PathBuf::from(fallback), PathBuf::from)
        };
        FfmpegPaths { ffmpeg: from_env("VGS_FFMPEG", "ffmpeg"), ffprobe: from_env("VGS_FFPROBE", "ffprobe") }
    }
}

impl FfmpegPaths {
    /// Whether `ffmpeg -version` runs (ffprobe is not checked).
    pub fn ffmpeg_available(&self) -> bool {
        Command::new(&self.ffmpeg)
            .arg("-version")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|status| status.success())
    }

    /// Names of the video encoders this ffmpeg offers (`ffmpeg -encoders`).
    pub fn encoders(&self) -> Result<Vec<String>, VisionError> {
        let output = command(&self.ffmpeg)
            .args(["-hide_banner", "-encoders"])
            .stdin(Stdio::null())
            .output()
            .map_err(|e| spawn_error(&self.ffmpeg, e))?;
        let text = String::from_utf8_lossy(&output.stdout);
        // Lines look like " V....D libx264   libx264 H.264 / AVC ..."; video encoders start with V.
        let names = text
            .lines()
            .filter_map(|line| {
                let mut words = line.split_whitespace();
                let flags = words.next()?;
                let name = words.next()?;
                (flags.len() == 6 && flags.starts_with('V')).then(|| name.to_string())
            })
            .collect();
        Ok(names)
    }
}

/// What ffprobe says about the first video stream of a file.
#[derive(Debug, Clone, PartialEq)]
pub struct VideoInfo {
    /// Width in pixels, as decoded.
    pub width: u32,
    /// Height in pixels, as decoded.
    pub height: u32,
    /// Number of frames, if the container records it.
    pub frame_count: Option<usize>,
    /// Average frame rate, if known.
    pub frames_per_second: Option<f64>,
}

/// Probes a video file with ffprobe.
pub fn probe(path: &Path, programs: &FfmpegPaths) -> Result<VideoInfo, VisionError> {
    let output = command(&programs.ffprobe)
        .args(["-v", "error", "-select_streams", "v:0"])
        .args(["-show_entries", "stream=width,height,nb_frames,avg_frame_rate"])
        .args(["-of", "default=noprint_wrappers=1"])
        .arg(path)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| spawn_error(&programs.ffprobe, e))?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    let fail = |message: String| VisionError::Ffmpeg { path: path.to_path_buf(), frame: None, message };
    if !output.status.success() {
        return Err(fail(format!("ffprobe: {}", last_lines(&stderr))));
    }
    let field = |key: &str| stdout.lines().find_map(|line| line.strip_prefix(key)?.strip_prefix('=')).map(str::trim);
    let (Some(width), Some(height)) =
        (field("width").and_then(|w| w.parse::<u32>().ok()), field("height").and_then(|h| h.parse::<u32>().ok()))
    else {
        return Err(fail(format!(
            "no decodable video stream (ffprobe said: {})",
            last_lines(&format!("{stdout}{stderr}"))
        )));
    };
    if width == 0 || height == 0 || width > MAX_VIDEO_SIDE || height > MAX_VIDEO_SIDE {
        return Err(fail(format!(
            "video stream has size {width}x{height} (supported: 1 to {MAX_VIDEO_SIDE} per side)"
        )));
    }
    let frame_count = field("nb_frames").and_then(|n| n.parse::<usize>().ok());
    let frames_per_second = field("avg_frame_rate").and_then(parse_rate);
    Ok(VideoInfo { width, height, frame_count, frames_per_second })
}

fn parse_rate(text: &str) -> Option<f64> {
    let (numerator, denominator) = text.split_once('/').unwrap_or((text, "1"));
    let rate = numerator.parse::<f64>().ok()? / denominator.parse::<f64>().ok()?;
    (rate.is_finite() && rate > 0.0).then_some(rate)
}

/// A `Command` for a program, with the locale forced to C so messages are stable.
pub(crate) fn command(program: &Path) -> Command {
    let mut command = Command::new(program);
    command.env("LC_ALL", "C");
    command
}

/// Maps a failed spawn to [`VisionError::FfmpegMissing`] or [`VisionError::Io`].
pub(crate) fn spawn_error(program: &Path, error: std::io::Error) -> VisionError {
    if error.kind() == std::io::ErrorKind::NotFound {
        VisionError::FfmpegMissing { program: program.display().to_string() }
    } else {
        VisionError::io(program, error)
    }
}

/// Spawns `program args…` with the given pipes and a stderr drain.
pub(crate) fn spawn<I, S>(
    program: &Path,
    args: I,
    stdin: Stdio,
    stdout: Stdio,
) -> Result<(Child, StderrTail), VisionError>
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let mut child = command(program)
        .args(args)
        .stdin(stdin)
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| spawn_error(program, e))?;
    let tail = StderrTail::drain(child.stderr.take());
    Ok((child, tail))
}

/// The tail of a child's stderr, collected on a helper thread.
pub(crate) struct StderrTail {
    reader: Option<JoinHandle<String>>,
}

impl StderrTail {
    fn drain(stderr: Option<ChildStderr>) -> Self {
        let reader = stderr.map(|mut stderr| {
            std::thread::spawn(move || {
                let mut kept: Vec<u8> = Vec::new();
                let mut buffer = [0u8; 4096];
                while let Ok(read) = stderr.read(&mut buffer) {
                    if read == 0 {
                        break;
                    }
                    kept.extend_from_slice(&buffer[..read]);
                    if kept.len() > 2 * STDERR_TAIL_BYTES {
                        kept.drain(..kept.len() - STDERR_TAIL_BYTES);
                    }
                }
                String::from_utf8_lossy(&kept).into_owned()
            })
        });
        StderrTail { reader }
    }

    /// Waits for the child to close stderr and returns what it wrote (the last few lines).
    pub(crate) fn finish(&mut self) -> String {
        self.reader.take().and_then(|reader| reader.join().ok()).map(|text| last_lines(&text)).unwrap_or_default()
    }
}

/// The last few non-empty lines of a program's output, joined with " | ".
pub(crate) fn last_lines(text: &str) -> String {
    let lines: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    let start = lines.len().saturating_sub(4);
    lines[start..].join(" | ")
}

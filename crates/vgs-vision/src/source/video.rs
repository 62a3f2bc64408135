//! Video files decoded by the ffmpeg CLI through a raw RGB24 pipe.
//!
//! How: `ffprobe` gives the size (and the frame count when the container records it); then
//! `ffmpeg -noautorotate -i FILE -map 0:v:0 -vsync passthrough [-vf scale=W:H] -f rawvideo
//! -pix_fmt rgb24 -` writes exactly `W·H·3` bytes per frame to stdout, read one frame at a time.
//! `-vsync passthrough` keeps every decoded frame once (no duplication to a constant rate), so
//! frame indices are the file's own.
//!
//! Damage detection (decisions):
//! - a stream that ends inside a frame is an error naming that frame;
//! - ffmpeg exiting non-zero is an error naming the frame at which its output stopped, with
//!   ffmpeg's last stderr lines;
//! - ffmpeg runs with `-v error -xerror`, so a decoding error stops it with a non-zero status
//!   instead of being concealed;
//! - fewer frames than the container's frame count is an error (a truncated file whose index
//!   survived);
//! - no frame at all is [`VisionError::NoFrames`].
//!
//! Dropping the source early kills the ffmpeg child (it would otherwise block on a full pipe).

use super::ffmpeg::{probe, spawn, FfmpegPaths, StderrTail, VideoInfo};
use super::RawFrames;
use crate::VisionError;
use image::RgbImage;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdout, Stdio};

/// The frames of one video, decoded lazily by an ffmpeg child process.
pub(crate) struct VideoFrames {
    path: PathBuf,
    info: VideoInfo,
    width: u32,
    height: u32,
    child: Child,
    stdout: Option<ChildStdout>,
    stderr: StderrTail,
    decoded: usize,
    ended: bool,
}

impl VideoFrames {
    /// Probes the file and starts ffmpeg; `resize` makes ffmpeg scale every frame.
    pub(crate) fn open(path: &Path, resize: Option<(u32, u32)>, programs: &FfmpegPaths) -> Result<Self, VisionError> {
        let info = probe(path, programs)?;
        let (width, height) = resize.unwrap_or((info.width, info.height));
        let mut args: Vec<std::ffi::OsString> =
            ["-hide_banner", "-nostdin", "-v", "error", "-xerror", "-noautorotate", "-i"]
                .iter()
                .map(Into::into)
                .collect();
        args.push(path.as_os_str().to_os_string());
        let output_args = ["-map", "0:v:0", "-an", "-sn", "-dn", "-vsync", "passthrough"];
        args.extend(output_args.iter().map(Into::into));
        if resize.is_some() {
            args.push("-vf".into());
            args.push(format!("scale={width}:{height}:flags=bilinear").into());
        }
        let raw_args = ["-f", "rawvideo", "-pix_fmt", "rgb24", "-"];
        args.extend(raw_args.iter().map(Into::into));
        let (mut child, stderr) = spawn(&programs.ffmpeg, &args, Stdio::null(), Stdio::piped())?;
        let stdout = child.stdout.take();
        Ok(VideoFrames {
            path: path.to_path_buf(),
            info,
            width,
            height,
            child,
            stdout,
            stderr,
            decoded: 0,
            ended: false,
        })
    }

    fn frame_bytes(&self) -> usize {
        self.width as usize * self.height as usize * 3
    }

    fn error(&self, message: String) -> VisionError {
        VisionError::Ffmpeg { path: self.path.clone(), frame: Some(self.decoded), message }
    }

    /// Reads one frame's bytes into `buffer`; `Ok(false)` at a clean end of stream.
    fn read_frame_into(&mut self, buffer: &mut [u8]) -> Result<bool, VisionError> {
        let Some(stdout) = self.stdout.as_mut() else {
            return Ok(false);
        };
        let mut filled = 0;
        while filled < buffer.len() {
            match stdout.read(&mut buffer[filled..]) {
                Ok(0) => break,
                Ok(read) => filled += read,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(VisionError::io(&self.path, e)),
            }
        }
        if filled == buffer.len() {
            return Ok(true);
        }
        let status = self.finish_child()?;
        if filled > 0 {
            return Err(self.error(format!(
                "frame data ended after {filled} of {} bytes (truncated stream){}",
                buffer.len(),
                status
            )));
        }
        if !status.is_empty() {
            return Err(self.error(status.trim_start_matches("; ").to_string()));
        }
        Ok(false)
    }

    /// Waits for ffmpeg; returns "" on success, else a "; …" description of the failure.
    fn finish_child(&mut self) -> Result<String, VisionError> {
        self.stdout = None;
        let status = self.child.wait().map_err(|e| VisionError::io(&self.path, e))?;
        let stderr = self.stderr.finish();
        if status.success() {
            return Ok(String::new());
        }
        let said = if stderr.is_empty() { String::from("no message") } else { stderr };
        Ok(format!("; ffmpeg exited with {status}: {said}"))
    }

    fn next_into(&mut self, buffer: &mut [u8]) -> Option<Result<(), VisionError>> {
        if self.ended {
            return None;
        }
        match self.read_frame_into(buffer) {
            Ok(true) => {
                self.decoded += 1;
                Some(Ok(()))
            }
            Ok(false) => {
                self.ended = true;
                self.end_of_stream_check().map(Err)
            }
            Err(error) => {
                self.ended = true;
                Some(Err(error))
            }
        }
    }

    fn end_of_stream_check(&self) -> Option<VisionError> {
        if self.decoded == 0 {
            return Some(VisionError::NoFrames {
                path: self.path.clone(),
                detail: "ffmpeg decoded no video frame".into(),
            });
        }
        match self.info.frame_count {
            Some(expected) if self.decoded < expected => Some(self.error(format!(
                "the video ended after {} of the {expected} frames its container lists \
                 (truncated or damaged file)",
                self.decoded
            ))),
            _ => None,
        }
    }
}

impl RawFrames for VideoFrames {
    fn next_frame(&mut self) -> Option<Result<RgbImage, VisionError>> {
        let mut buffer = vec![0u8; self.frame_bytes()];
        match self.next_into(&mut buffer)? {
            Err(error) => Some(Err(error)),
            Ok(()) => RgbImage::from_raw(self.width, self.height, buffer)
                .map(Ok)
                .or_else(|| Some(Err(self.error("frame buffer has the wrong size".into())))),
        }
    }

    fn skip_frame(&mut self) -> Option<Result<(), VisionError>> {
        let mut buffer = vec![0u8; self.frame_bytes()];
        self.next_into(&mut buffer)
    }

    fn len_hint(&self) -> Option<usize> {
        self.info.frame_count
    }

    fn current_path(&self) -> PathBuf {
        self.path.clone()
    }
}

impl Drop for VideoFrames {
    fn drop(&mut self) {
        self.stdout = None;
        if let Ok(None) = self.child.try_wait() {
            // Only our own child process is killed; errors mean it already exited.
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
    }
}

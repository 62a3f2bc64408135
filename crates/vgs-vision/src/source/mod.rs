//! Frame sources: one iterator type over image directories, animated GIFs and video files.
//!
//! [`open`] picks the reader by path: a directory → [`SourceFormat::Directory`], a `.gif` file →
//! [`SourceFormat::Gif`], anything else → [`SourceFormat::Video`] (decoded by the ffmpeg CLI, so
//! MP4/H.264, AVI/MJPEG, MKV, … whatever the installed ffmpeg reads). All three are read lazily,
//! one frame at a time, behind the same [`FrameSource`] iterator of `Result<Frame, VisionError>`.
//!
//! Decisions:
//! - [`Frame::index`] is the frame's position in the *source*, before the stride: with
//!   `stride = 3` the indices are 0, 3, 6, … so they line up with other per-frame data.
//! - After the first error the iterator is finished (it yields `None`): a corrupt frame ends the
//!   stream instead of silently leaving a gap.
//! - Without a resize every frame must have the size of the first one
//!   ([`VisionError::FrameSizeChanged`] otherwise); with a resize every frame is scaled to it.
//!   Directory and GIF frames are resized with `image`'s triangle (bilinear) filter; video frames
//!   by ffmpeg's bilinear scaler (much faster on large videos).
//! - Directories: see [`directory`] for which files count as frames and how they are sorted.
//! - Videos: see [`video`] for how ffmpeg is driven and how damage is detected; [`VideoWriter`]
//!   encodes frames to MP4 (or any container ffmpeg writes).

pub mod directory;
pub mod ffmpeg;
pub mod gif;
pub mod video;
mod video_writer;

pub use ffmpeg::{FfmpegPaths, VideoInfo};
pub use video_writer::{VideoCodec, VideoWriter, VideoWriterOptions};

use crate::VisionError;
use image::RgbImage;
use std::path::{Path, PathBuf};

/// One decoded frame.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Position of the frame in its source (0-based, counted before the stride).
    pub index: usize,
    /// The pixels, 8-bit RGB.
    pub image: RgbImage,
}

/// How to read a source.
#[derive(Debug, Clone)]
pub struct SourceOptions {
    /// Yield every `stride`-th frame (1 = every frame). Must be ≥ 1.
    pub stride: usize,
    /// Scale every frame to `(width, height)` pixels; `None` keeps the source size.
    pub resize: Option<(u32, u32)>,
    /// Stop after this many yielded frames; `None` reads to the end.
    pub max_frames: Option<usize>,
    /// Where the ffmpeg and ffprobe programs are (only video files need them).
    pub ffmpeg: FfmpegPaths,
}

impl Default for SourceOptions {
    /// Every frame, source size, no limit, ffmpeg from `PATH` (or `VGS_FFMPEG` / `VGS_FFPROBE`).
    fn default() -> Self {
        SourceOptions { stride: 1, resize: None, max_frames: None, ffmpeg: FfmpegPaths::default() }
    }
}

/// Which kind of reader a [`FrameSource`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SourceFormat {
    /// A directory of PNG / JPEG / PNM (PGM, PPM, PBM) images.
    Directory,
    /// An animated (or single-frame) GIF.
    Gif,
    /// A video file decoded by ffmpeg.
    Video,
}

/// A raw frame reader: yields frames in order, can skip one cheaply.
pub(crate) trait RawFrames {
    /// Decodes the next frame; `None` at the end.
    fn next_frame(&mut self) -> Option<Result<RgbImage, VisionError>>;
    /// Moves past the next frame without keeping it; `None` at the end.
    fn skip_frame(&mut self) -> Option<Result<(), VisionError>> {
        self.next_frame().map(|result| result.map(|_| ()))
    }
    /// Number of frames in the source, if known without decoding.
    fn len_hint(&self) -> Option<usize>;
    /// The file that holds the next frame (for errors); the source path for single files.
    fn current_path(&self) -> PathBuf;
}

/// Frames of an image directory, a GIF or a video, one at a time.
///
/// Yields `Ok(Frame)` until the end, or one `Err` and then nothing. It is not `Send` (the GIF
/// decoder of `image` is not): open it on the thread that reads it.
pub struct FrameSource {
    path: PathBuf,
    format: SourceFormat,
    reader: Box<dyn RawFrames>,
    stride: usize,
    resize: Option<(u32, u32)>,
    max_frames: Option<usize>,
    first_size: Option<(u32, u32)>,
    next_index: usize,
    yielded: usize,
    finished: bool,
}

impl std::fmt::Debug for FrameSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FrameSource")
            .field("path", &self.path)
            .field("format", &self.format)
            .field("next_index", &self.next_index)
            .finish_non_exhaustive()
    }
}

/// Opens a frame source, choosing the reader by path (directory / `.gif` / anything else → ffmpeg).
///
/// Fails at once if the path does not exist, a directory holds no image, a GIF header is bad, or
/// ffmpeg is missing or cannot read the video.
pub fn open(path: impl AsRef<Path>, options: &SourceOptions) -> Result<FrameSource, VisionError> {
    let path = path.as_ref();
    validate_options(options)?;
    let metadata = std::fs::metadata(path).map_err(|e| VisionError::io(path, e))?;
    let is_gif = path.extension().and_then(|ext| ext.to_str()).is_some_and(|ext| ext.eq_ignore_ascii_case("gif"));
    let (format, reader): (SourceFormat, Box<dyn RawFrames>) = if metadata.is_dir() {
        let reader = directory::DirectoryFrames::open(path)?;
        (SourceFormat::Directory, Box::new(reader))
    } else if is_gif {
        (SourceFormat::Gif, Box::new(gif::GifFrames::open(path)?))
    } else {
        let reader = video::VideoFrames::open(path, options.resize, &options.ffmpeg)?;
        (SourceFormat::Video, Box::new(reader))
    };
    Ok(FrameSource {
        path: path.to_path_buf(),
        format,
        reader,
        stride: options.stride,
        resize: options.resize,
        max_frames: options.max_frames,
        first_size: None,
        next_index: 0,
        yielded: 0,
        finished: false,
    })
}

fn validate_options(options: &SourceOptions) -> Result<(), VisionError> {
    if options.stride == 0 {
        return Err(VisionError::InvalidConfig("SourceOptions::stride must be at least 1".into()));
    }
    if let Some((width, height)) = options.resize {
        let limit = ffmpeg::MAX_VIDEO_SIDE;
        if width == 0 || height == 0 || width > limit || height > limit {
            return Err(VisionError::InvalidConfig(format!(
                "SourceOptions::resize must be 1 to {limit} per side, got {width}x{height}"
            )));
        }
    }
    Ok(())
}

impl FrameSource {
    /// The path that was opened.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Which reader is in use.
    pub fn format(&self) -> SourceFormat {
        self.format
    }

    /// How many frames this source will yield in total (after stride and `max_frames`), if known
    /// without decoding (directories always; videos when the container says; GIFs never).
    pub fn frame_count_hint(&self) -> Option<usize> {
        let raw = self.reader.len_hint()?;
        let strided = raw.div_ceil(self.stride);
        Some(self.max_frames.map_or(strided, |limit| strided.min(limit)))
    }

    fn fail(&mut self, error: VisionError) -> Option<Result<Frame, VisionError>> {
        self.finished = true;
        Some(Err(error))
    }

    fn check_size(&mut self, index: usize, image: &RgbImage) -> Result<(), VisionError> {
        let size = image.dimensions();
        match self.first_size {
            None => {
                self.first_size = Some(size);
                Ok(())
            }
            Some(first) if first == size => Ok(()),
            Some((width, height)) => Err(VisionError::FrameSizeChanged {
                path: self.reader.current_path(),
                frame: index,
                width,
                height,
                found_width: size.0,
                found_height: size.1,
            }),
        }
    }
}

impl Iterator for FrameSource {
    type Item = Result<Frame, VisionError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.finished || self.max_frames.is_some_and(|limit| self.yielded >= limit) {
            self.finished = true;
            return None;
        }
        // Skip to the next index that is a multiple of the stride.
        while self.next_index % self.stride != 0 {
            match self.reader.skip_frame() {
                None => {
                    self.finished = true;
                    return None;
                }
                Some(Err(error)) => return self.fail(error),
                Some(Ok(())) => self.next_index += 1,
            }
        }
        let index = self.next_index;
        let image = match self.reader.next_frame() {
            None => {
                self.finished = true;
                return None;
            }
            Some(Err(error)) => return self.fail(error),
            Some(Ok(image)) => image,
        };
        self.next_index += 1;
        let image = match self.resize {
            Some((width, height)) if image.dimensions() != (width, height) => {
                image::imageops::resize(&image, width, height, image::imageops::FilterType::Triangle)
            }
            Some(_) => image,
            None => {
                if let Err(error) = self.check_size(index, &image) {
                    return self.fail(error);
                }
                image
            }
        };
        self.yielded += 1;
        Some(Ok(Frame { index, image }))
    }
}

impl std::iter::FusedIterator for FrameSource {}

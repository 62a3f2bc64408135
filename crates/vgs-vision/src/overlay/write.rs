//! PNG and animated GIF files, written atomically (see [`crate::atomic`]).
//!
//! GIF decisions: every frame gets its own 256-colour palette (NeuQuant, `gif` crate, speed 10 —
//! good colours at ≈ 30 ms per 640×480 frame), the animation loops forever, and the delay is in
//! milliseconds rounded to the GIF unit of 10 ms (at least 20 ms, since most viewers slow shorter
//! delays down). Frames must share one size (at most 65 535 × 65 535).

use crate::atomic::AtomicFile;
use crate::VisionError;
use image::codecs::png::PngEncoder;
use image::{ImageEncoder, RgbImage};
use std::path::{Path, PathBuf};

/// NeuQuant speed (1 = best, 30 = fastest).
const GIF_QUANTISER_SPEED: i32 = 10;

/// Writes `image` as a PNG file at `path`, atomically; returns the path.
pub fn write_png(path: impl AsRef<Path>, image: &RgbImage) -> Result<PathBuf, VisionError> {
    let path = path.as_ref();
    let mut file = AtomicFile::create(path)?;
    PngEncoder::new(&mut file)
        .write_image(image.as_raw(), image.width(), image.height(), image::ExtendedColorType::Rgb8)
        .map_err(|source| VisionError::Encode { path: path.to_path_buf(), source })?;
    file.commit()
}

/// One frame reduced to a 256-colour palette, ready for [`GifWriter::add_quantised`].
#[derive(Debug, Clone)]
pub struct GifFrame(gif::Frame<'static>);

impl GifFrame {
    /// Quantises an RGB image (the slow part of GIF writing: ≈ 30 ms at 640×480).
    pub fn quantise(image: &RgbImage) -> Result<Self, VisionError> {
        let (width, height) = image.dimensions();
        let too_large = width > u16::MAX as u32 || height > u16::MAX as u32;
        if width == 0 || height == 0 || too_large {
            return Err(VisionError::InvalidConfig(format!("frame size {width}x{height} is not valid in a GIF")));
        }
        let frame = gif::Frame::from_rgb_speed(width as u16, height as u16, image.as_raw(), GIF_QUANTISER_SPEED);
        Ok(GifFrame(frame))
    }
}

/// Writes an animated GIF frame by frame; the file appears on [`finish`](Self::finish).
pub struct GifWriter {
    path: PathBuf,
    encoder: Option<gif::Encoder<AtomicFile>>,
    size: Option<(u16, u16)>,
    delay_centiseconds: u16,
    frames: usize,
}

impl std::fmt::Debug for GifWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GifWriter").field("path", &self.path).field("frames", &self.frames).finish_non_exhaustive()
    }
}

impl GifWriter {
    /// Starts a GIF at `path` showing each frame for `delay_ms` milliseconds.
    pub fn create(path: impl AsRef<Path>, delay_ms: u32) -> Result<Self, VisionError> {
        let path = path.as_ref().to_path_buf();
        let delay_centiseconds = ((delay_ms + 5) / 10).clamp(2, u16::MAX as u32) as u16;
        Ok(GifWriter { path, encoder: None, size: None, delay_centiseconds, frames: 0 })
    }

    /// Number of frames added so far.
    pub fn frame_count(&self) -> usize {
        self.frames
    }

    /// Appends one frame (the first frame fixes the size).
    pub fn add_frame(&mut self, image: &RgbImage) -> Result<(), VisionError> {
        let frame = GifFrame::quantise(image)?;
        self.add_quantised(frame)
    }

    /// Appends a frame quantised beforehand (possibly on another thread) with
    /// [`GifFrame::quantise`].
    pub fn add_quantised(&mut self, frame: GifFrame) -> Result<(), VisionError> {
        let (width, height) = (frame.0.width, frame.0.height);
        if self.encoder.is_none() {
            let file = AtomicFile::create(&self.path)?;
            let mut encoder = gif::Encoder::new(file, width, height, &[]).map_err(|e| self.gif_error(e))?;
            encoder.set_repeat(gif::Repeat::Infinite).map_err(|e| self.gif_error(e))?;
            self.encoder = Some(encoder);
            self.size = Some((width, height));
        }
        if self.size != Some((width, height)) {
            return Err(self.invalid(format!("frame {} is {width}x{height}, the GIF is {:?}", self.frames, self.size)));
        }
        let mut frame = frame.0;
        frame.delay = self.delay_centiseconds;
        let Some(encoder) = self.encoder.as_mut() else {
            return Err(self.invalid("the GIF encoder is closed".into()));
        };
        let result = encoder.write_frame(&frame);
        result.map_err(|e| self.gif_error(e))?;
        self.frames += 1;
        Ok(())
    }

    /// Writes the trailer and moves the file into place; returns its path.
    pub fn finish(mut self) -> Result<PathBuf, VisionError> {
        let Some(encoder) = self.encoder.take() else {
            return Err(self.invalid("no frame was added".into()));
        };
        let file = encoder.into_inner().map_err(|e| self.gif_error(e))?;
        file.commit()
    }

    fn invalid(&self, message: String) -> VisionError {
        VisionError::InvalidConfig(format!("{}: {message}", self.path.display()))
    }

    fn gif_error(&self, error: gif::EncodingError) -> VisionError {
        let source = match error {
            gif::EncodingError::Io(io) => return VisionError::io(&self.path, io),
            other => {
                image::ImageError::Encoding(image::error::EncodingError::new(image::ImageFormat::Gif.into(), other))
            }
        };
        VisionError::Encode { path: self.path.clone(), source }
    }
}

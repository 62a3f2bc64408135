//! The video path: a rendered demonstration encoded to a video file with `vgs-vision`'s
//! [`VideoWriter`], decoded again with [`vgs_vision::open`], compared frame by frame.
//!
//! Frames are rendered twice (once to encode, once to compare) rather than kept in memory:
//! rendering is deterministic, so both renders are byte-identical, and a 150-frame 640×480
//! demonstration would otherwise hold 138 MB. Needs ffmpeg: without it the writer fails with
//! an error that says how to install it.

use std::path::{Path, PathBuf};

use image::RgbImage;
use vgs_sim::raster::RenderedImage;
use vgs_sim::Scene;
use vgs_vision::source::{VideoCodec, VideoWriterOptions};
use vgs_vision::{open, SourceOptions, VideoWriter};

use crate::coverage::rgb_image;
use crate::EvalError;

/// Peak signal-to-noise ratio of `decoded` against `original`, dB over all RGB bytes
/// (infinite when identical). Errors when the sizes differ.
pub fn psnr(original: &RgbImage, decoded: &RgbImage) -> Result<f64, EvalError> {
    if original.dimensions() != decoded.dimensions() {
        return Err(EvalError::InvalidConfig(format!(
            "PSNR of a {:?} image against a {:?} one",
            original.dimensions(),
            decoded.dimensions()
        )));
    }
    let bytes = original.as_raw().len().max(1) as f64;
    let squared: f64 =
        original.as_raw().iter().zip(decoded.as_raw()).map(|(&a, &b)| (a as f64 - b as f64).powi(2)).sum();
    let mse = squared / bytes;
    Ok(if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0 * 255.0 / mse).log10() })
}

/// What a round trip gave.
#[derive(Debug, Clone, PartialEq)]
pub struct RoundTrip {
    /// The video file.
    pub path: PathBuf,
    /// The encoder ffmpeg used.
    pub codec: VideoCodec,
    /// Frames encoded.
    pub frames_written: usize,
    /// Frames decoded.
    pub frames_read: usize,
    /// PSNR of each decoded frame against its render, dB, in frame order (frames decoded past
    /// the rendered ones have none).
    pub psnr_db: Vec<f64>,
}

impl RoundTrip {
    /// The worst frame's PSNR, `None` when nothing was decoded.
    pub fn min_psnr_db(&self) -> Option<f64> {
        self.psnr_db.iter().copied().reduce(f64::min)
    }
}

/// Renders every frame of `scene`, encodes them to `path` (the extension picks the container),
/// decodes the file and compares each decoded frame with its render.
pub fn round_trip(scene: &Scene, path: &Path, options: &VideoWriterOptions) -> Result<RoundTrip, EvalError> {
    let (width, height) = (scene.spec.width, scene.spec.height);
    let mut writer = VideoWriter::create(path, width, height, options)?;
    let codec = writer.codec();
    let mut image = RenderedImage::empty();
    for frame in 0..scene.spec.frames {
        scene.render_into(frame, &mut image);
        writer.write_frame(&rgb_image(&image, frame)?)?;
    }
    let frames_written = writer.frames_written();
    let path = writer.finish()?;
    let mut psnr_db = Vec::with_capacity(frames_written);
    let mut frames_read = 0;
    for decoded in open(&path, &SourceOptions { ffmpeg: options.ffmpeg.clone(), ..SourceOptions::default() })? {
        let decoded = decoded?;
        frames_read += 1;
        // Frames past the rendered ones are counted, not compared.
        if let Some(frame) = u32::try_from(decoded.index).ok().filter(|&f| f < scene.spec.frames) {
            scene.render_into(frame, &mut image);
            psnr_db.push(psnr(&rgb_image(&image, frame)?, &decoded.image)?);
        }
    }
    Ok(RoundTrip { path, codec, frames_written, frames_read, psnr_db })
}

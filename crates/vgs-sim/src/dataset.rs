//! Writing a scene to a directory:
//!
//! ```text
//! DIR/frames/NNNNNN.png        RGB frames
//! DIR/truth/parts/NNNNNN.png   8-bit role-label maps
//! DIR/truth.json               scene truth        (see [`crate::truth`])
//! DIR/truth.jsonl              one line per frame
//! DIR/preview.gif              a small animated preview
//! ```
//! Every file is written atomically (a temporary file in the same directory, then a rename),
//! so an interrupted run never leaves a half-written file under a final name. Frames render in
//! parallel on all cores; the result is the same as rendering them one by one.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder, RgbImage};
use rayon::prelude::*;

use crate::raster::RenderedImage;
use crate::truth::{frame_truth, scene_truth, FrameTruth};
use crate::world::Scene;
use crate::SimError;

/// Frames of the preview GIF are at most this wide.
const PREVIEW_WIDTH: u32 = 320;
/// The preview holds at most this many frames (frames are skipped evenly beyond).
const PREVIEW_FRAMES: u32 = 75;

/// What [`write_dataset`] wrote.
#[derive(Debug, Clone)]
pub struct DatasetSummary {
    /// Output directory.
    pub dir: PathBuf,
    /// Frames written.
    pub frames: u32,
    /// Per-frame truth, in frame order.
    pub truth: Vec<FrameTruth>,
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> SimError + '_ {
    move |source| SimError::Io { path: path.to_path_buf(), source }
}

/// Writes `bytes` to `path` atomically.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), SimError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut file = fs::File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_data()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(io_err(path))
}

/// PNG bytes of an 8-bit image with `channels` channels (fast compression).
pub fn encode_png(path: &Path, width: u32, height: u32, channels: u8, data: &[u8]) -> Result<Vec<u8>, SimError> {
    let mut out = Vec::new();
    let colour = if channels == 1 { ExtendedColorType::L8 } else { ExtendedColorType::Rgb8 };
    PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Sub)
        .write_image(data, width, height, colour)
        .map_err(|e| SimError::Encode { path: path.to_path_buf(), message: e.to_string() })?;
    Ok(out)
}

/// Refuses a non-empty `dir` unless `force`; with `force`, removes what an earlier run wrote.
pub fn prepare_output(dir: &Path, force: bool) -> Result<(), SimError> {
    if dir.exists() {
        if !dir.is_dir() {
            return Err(SimError::InvalidSpec(format!("{} exists and is not a directory", dir.display())));
        }
        let non_empty = fs::read_dir(dir).map_err(io_err(dir))?.next().is_some();
        if non_empty && !force {
            return Err(SimError::OutputNotEmpty(dir.to_path_buf()));
        }
        for sub in ["frames", "truth"] {
            let p = dir.join(sub);
            if p.is_dir() {
                fs::remove_dir_all(&p).map_err(io_err(&p))?;
            }
        }
    }
    for sub in ["frames", "truth/parts"] {
        let p = dir.join(sub);
        fs::create_dir_all(&p).map_err(io_err(&p))?;
    }
    Ok(())
}

/// Renders every frame of `scene` into `dir` (see the module docs). `progress` is called once
/// per finished frame, from any thread.
pub fn write_dataset(
    scene: &Scene,
    dir: &Path,
    force: bool,
    progress: &(dyn Fn() + Sync),
) -> Result<DatasetSummary, SimError> {
    prepare_output(dir, force)?;
    let frames = scene.spec.frames;
    let step = frames.div_ceil(PREVIEW_FRAMES).max(1);
    let results: Vec<Result<(FrameTruth, Option<RgbImage>), SimError>> = (0..frames)
        .into_par_iter()
        .map_init(RenderedImage::empty, |image, f| {
            scene.render_into(f, image);
            let truth = frame_truth(scene, f, image);
            write_frame(dir, f, image)?;
            let preview = (f % step == 0).then(|| preview_frame(image));
            progress();
            Ok((truth, preview))
        })
        .collect();
    let mut truth = Vec::with_capacity(frames as usize);
    let mut previews = Vec::new();
    for r in results {
        let (t, p) = r?;
        truth.push(t);
        previews.extend(p);
    }

    let scene_json = serde_json::to_vec_pretty(&scene_truth(scene))
        .map_err(|e| SimError::Encode { path: dir.join("truth.json"), message: e.to_string() })?;
    atomic_write(&dir.join("truth.json"), &scene_json)?;
    let mut lines = Vec::new();
    for t in &truth {
        serde_json::to_writer(&mut lines, t)
            .map_err(|e| SimError::Encode { path: dir.join("truth.jsonl"), message: e.to_string() })?;
        lines.push(b'\n');
    }
    atomic_write(&dir.join("truth.jsonl"), &lines)?;
    write_gif(&dir.join("preview.gif"), &previews, 100 * step / 3)?;
    Ok(DatasetSummary { dir: dir.to_path_buf(), frames, truth })
}

fn write_frame(dir: &Path, frame: u32, image: &RenderedImage) -> Result<(), SimError> {
    let name = format!("{frame:06}.png");
    let path = dir.join("frames").join(&name);
    atomic_write(&path, &encode_png(&path, image.width, image.height, 3, &image.rgb)?)?;
    let path = dir.join("truth/parts").join(&name);
    atomic_write(&path, &encode_png(&path, image.width, image.height, 1, &image.label)?)
}

fn preview_frame(image: &RenderedImage) -> RgbImage {
    let full = RgbImage::from_raw(image.width, image.height, image.rgb.clone()).unwrap_or_default();
    if image.width <= PREVIEW_WIDTH {
        return full;
    }
    let h = (image.height as u64 * PREVIEW_WIDTH as u64 / image.width as u64).max(1) as u32;
    image::imageops::resize(&full, PREVIEW_WIDTH, h, image::imageops::FilterType::Triangle)
}

/// Writes `frames` as an animated GIF (looping), `delay_ms` per frame, atomically.
pub fn write_gif(path: &Path, frames: &[RgbImage], delay_ms: u32) -> Result<(), SimError> {
    let mut bytes = Vec::new();
    {
        let mut encoder = image::codecs::gif::GifEncoder::new_with_speed(&mut bytes, 20);
        let encode_err = |e: image::ImageError| SimError::Encode { path: path.to_path_buf(), message: e.to_string() };
        encoder.set_repeat(image::codecs::gif::Repeat::Infinite).map_err(encode_err)?;
        for f in frames {
            let rgba = image::DynamicImage::ImageRgb8(f.clone()).to_rgba8();
            let delay = image::Delay::from_numer_denom_ms(delay_ms.max(20), 1);
            encoder.encode_frame(image::Frame::from_parts(rgba, 0, 0, delay)).map_err(encode_err)?;
        }
    }
    atomic_write(path, &bytes)
}

//! `features`: keypoints and line segments of every frame of an input, written as JSON lines,
//! plus an animated overlay — the library side of `vgs features`.
//!
//! Outputs in `out_dir` (created if missing), both written atomically:
//! - `keypoints.jsonl`, one line per processed frame:
//!   `{"frame": 0, "points": [[u, v, score], ...], "lines": [[u1, v1, u2, v2], ...]}` —
//!   `frame` is the source index (see [`crate::source`]), points strongest first, lines longest
//!   first, coordinates in pixels of the (possibly resized) frame;
//! - `overlay.gif` (unless disabled): every `overlay.stride`-th processed frame with its
//!   keypoints, segments and a label, scaled down to at most `overlay.max_width` pixels wide.
//!
//! Frames are read in batches of `2 × threads` and analysed in parallel with rayon (one detector
//! per worker); results are written in frame order, so the output does not depend on the number
//! of threads.

use crate::atomic::AtomicFile;
use crate::keypoints::{DetectorConfig, Keypoint, KeypointDetector};
use crate::lines::{LineConfig, LineDetector, LineSegment};
use crate::overlay::{self, GifFrame, GifWriter, LabelStyle};
use crate::source::{self, Frame, SourceOptions};
use crate::VisionError;
use rayon::prelude::*;
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};

/// File name of the per-frame JSON lines.
pub const KEYPOINTS_FILE: &str = "keypoints.jsonl";
/// File name of the animated overlay.
pub const OVERLAY_FILE: &str = "overlay.gif";

/// What to compute and draw.
#[derive(Debug, Clone)]
pub struct FeaturesConfig {
    /// How to read the input (stride, resize, frame limit).
    pub source: SourceOptions,
    /// Keypoint detector settings.
    pub detector: DetectorConfig,
    /// Line detector settings; `None` skips lines (`"lines": []`).
    pub lines: Option<LineConfig>,
    /// The overlay GIF; `None` skips it.
    pub overlay: Option<OverlayOptions>,
}

impl Default for FeaturesConfig {
    fn default() -> Self {
        FeaturesConfig {
            source: SourceOptions::default(),
            detector: DetectorConfig::default(),
            lines: Some(LineConfig::default()),
            overlay: Some(OverlayOptions::default()),
        }
    }
}

/// How the overlay GIF is made.
#[derive(Debug, Clone, PartialEq)]
pub struct OverlayOptions {
    /// Put every `stride`-th processed frame into the GIF. Default 1.
    pub stride: usize,
    /// Scale frames wider than this down (keeping the aspect). Default 640.
    pub max_width: u32,
    /// Display time per frame in milliseconds. Default 100.
    pub delay_ms: u32,
    /// Stop adding frames after this many (keeps the file small). Default 300.
    pub max_frames: usize,
}

impl Default for OverlayOptions {
    fn default() -> Self {
        OverlayOptions { stride: 1, max_width: 640, delay_ms: 100, max_frames: 300 }
    }
}

/// Reported after each frame is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FeaturesProgress {
    /// Frames processed so far.
    pub frames_done: usize,
    /// Frames expected in total, if the source knows.
    pub frames_total: Option<usize>,
    /// Source index of the frame just written.
    pub frame_index: usize,
}

/// What [`features`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct FeaturesSummary {
    /// Frames processed.
    pub frames: usize,
    /// Keypoints over all frames.
    pub keypoints: usize,
    /// Line segments over all frames.
    pub lines: usize,
    /// Path of `keypoints.jsonl`.
    pub keypoints_path: PathBuf,
    /// Path of `overlay.gif`, if written.
    pub overlay_path: Option<PathBuf>,
}

/// One line of `keypoints.jsonl`.
#[derive(Debug, Serialize)]
struct FrameRecord {
    frame: usize,
    points: Vec<[f32; 3]>,
    lines: Vec<[f32; 4]>,
}

/// The result of analysing one frame.
struct FrameFeatures {
    index: usize,
    keypoints: Vec<Keypoint>,
    segments: Vec<LineSegment>,
    overlay: Option<GifFrame>,
}

/// Detects keypoints (and lines) on every frame of `input`, writing `keypoints.jsonl` and
/// `overlay.gif` into `out_dir`; `progress` is called after every frame.
pub fn features(
    input: impl AsRef<Path>,
    config: &FeaturesConfig,
    out_dir: impl AsRef<Path>,
    mut progress: impl FnMut(&FeaturesProgress),
) -> Result<FeaturesSummary, VisionError> {
    let (input, out_dir) = (input.as_ref(), out_dir.as_ref());
    let keypoint_detector = KeypointDetector::new(config.detector.clone())?;
    let line_detector = config.lines.clone().map(LineDetector::new).transpose()?;
    if let Some(options) = &config.overlay {
        if options.stride == 0 || options.max_width == 0 {
            return Err(VisionError::InvalidConfig("OverlayOptions::stride and max_width must be at least 1".into()));
        }
    }
    let mut frames = source::open(input, &config.source)?;
    std::fs::create_dir_all(out_dir).map_err(|e| VisionError::io(out_dir, e))?;
    let keypoints_path = out_dir.join(KEYPOINTS_FILE);
    let overlay_path = out_dir.join(OVERLAY_FILE);
    let mut jsonl = AtomicFile::create(&keypoints_path)?;
    let mut gif = match &config.overlay {
        Some(options) => Some(GifWriter::create(&overlay_path, options.delay_ms)?),
        None => None,
    };
    let frames_total = frames.frame_count_hint();
    let batch_size = 2 * rayon::current_num_threads().max(1);
    let mut summary = FeaturesSummary {
        frames: 0,
        keypoints: 0,
        lines: 0,
        keypoints_path: keypoints_path.clone(),
        overlay_path: None,
    };
    loop {
        let batch: Vec<Frame> = frames.by_ref().take(batch_size).collect::<Result<_, _>>()?;
        if batch.is_empty() {
            break;
        }
        let first_number = summary.frames;
        let analysed: Vec<FrameFeatures> = batch
            .par_iter()
            .enumerate()
            .map_init(
                || (keypoint_detector.clone(), line_detector.clone()),
                |(keypoints, lines), (offset, frame)| {
                    let number = first_number + offset;
                    let gif_frame = config
                        .overlay
                        .as_ref()
                        .filter(|options| number % options.stride == 0 && number / options.stride < options.max_frames);
                    analyse(frame, keypoints, lines.as_mut(), gif_frame)
                },
            )
            .collect::<Result<_, _>>()?;
        for frame in analysed {
            write_record(&mut jsonl, &keypoints_path, &frame)?;
            summary.frames += 1;
            summary.keypoints += frame.keypoints.len();
            summary.lines += frame.segments.len();
            if let (Some(writer), Some(image)) = (gif.as_mut(), frame.overlay) {
                writer.add_quantised(image)?;
            }
            progress(&FeaturesProgress { frames_done: summary.frames, frames_total, frame_index: frame.index });
        }
    }
    jsonl.commit()?;
    if let Some(writer) = gif.filter(|writer| writer.frame_count() > 0) {
        summary.overlay_path = Some(writer.finish()?);
    }
    Ok(summary)
}

fn analyse(
    frame: &Frame,
    keypoint_detector: &mut KeypointDetector,
    line_detector: Option<&mut LineDetector>,
    overlay_options: Option<&OverlayOptions>,
) -> Result<FrameFeatures, VisionError> {
    let gray = crate::gray::to_gray(&frame.image);
    let keypoints = keypoint_detector.detect_frame(&frame.image, &gray);
    let segments = line_detector.map_or_else(Vec::new, |detector| detector.detect_gray(&gray));
    let overlay = overlay_options
        .map(|options| {
            let image = draw_overlay(frame, &keypoints, &segments, options);
            GifFrame::quantise(&image)
        })
        .transpose()?;
    Ok(FrameFeatures { index: frame.index, keypoints, segments, overlay })
}

/// The frame with its segments, keypoints and a label, scaled to the overlay width.
fn draw_overlay(
    frame: &Frame,
    keypoints: &[Keypoint],
    segments: &[LineSegment],
    options: &OverlayOptions,
) -> image::RgbImage {
    let mut image = frame.image.clone();
    overlay::draw_segments(&mut image, segments, 2.0, overlay::SEGMENT_COLOUR);
    overlay::draw_keypoints(&mut image, keypoints, 4.0, overlay::KEYPOINT_COLOUR);
    let label = format!("frame {}  {} points  {} lines", frame.index, keypoints.len(), segments.len());
    let (width, height) = image.dimensions();
    let style = LabelStyle { scale: if width >= 480 { 2 } else { 1 }, ..LabelStyle::default() };
    overlay::draw_label(&mut image, (4, 4), &label, &style);
    if width > options.max_width {
        let new_height = ((height as u64 * options.max_width as u64) / width as u64).max(1) as u32;
        image = image::imageops::resize(&image, options.max_width, new_height, image::imageops::FilterType::Triangle);
    }
    image
}

fn write_record(out: &mut AtomicFile, path: &Path, frame: &FrameFeatures) -> Result<(), VisionError> {
    let record = FrameRecord {
        frame: frame.index,
        points: frame.keypoints.iter().map(|k| [k.x, k.y, k.score]).collect(),
        lines: frame.segments.iter().map(|s| [s.x1, s.y1, s.x2, s.y2]).collect(),
    };
    serde_json::to_writer(&mut *out, &record)
        .map_err(|source| VisionError::Json { path: path.to_path_buf(), source })?;
    out.write_all(b"\n").map_err(|e| VisionError::io(path, e))
}

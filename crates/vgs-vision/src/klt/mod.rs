//! Pyramidal Lucas–Kanade point tracking (Bouguet's formulation) for Baseline1: hand-picked
//! points followed through a video; a point that is lost stays lost (the baseline cannot
//! recover).
//!
//! Per point, from the coarsest level to the finest: the window of the previous frame around the
//! point (bilinear samples, central-difference gradients) gives the structure matrix `G`; Gauss–
//! Newton steps `G⁻¹ Σ (I − J)·∇I` move the guess until a step is shorter than
//! [`KltConfig::epsilon`] or [`KltConfig::max_iterations`] is reached; the result, doubled, seeds
//! the next finer level.
//!
//! Decisions:
//! - intensities are luma on a [0, 1] scale, or luma and the two opponent-colour channels
//!   ([`Pyramid::colour`]): then `G`, the Gauss–Newton right-hand side and the residual are
//!   sums over the channels (the residual a mean per window pixel and channel, the eigenvalue
//!   test per window pixel), so points on edges between surfaces of equal brightness and
//!   different hue can be followed; one channel is the grey tracker exactly;
//! - pyramids are built with the 4-tap binomial filter `[1 3 3 1] / 8` centred between the two
//!   pixels that merge, so that a coordinate halves exactly from one level to the next under
//!   the pixel-centre convention (`(i + 0.5)`);
//! - a point is **lost** when its new position leaves the image, when the finest-level `G` is
//!   near singular (smallest eigenvalue per window pixel below [`KltConfig::min_eigenvalue`]:
//!   no texture to track), or when the mean absolute residual of the window exceeds
//!   [`KltConfig::max_residual`] (the appearance changed: occlusion, drift);
//! - samples outside the image repeat its edge;
//! - a window is read whole at its one sub-pixel offset (`plane`, since session 16: the
//!   tracker 2.6× faster on grey and 3.9× on colour, a grey pyramid built ≈ 4× faster), with
//!   the same values to the bit as sample-by-sample reading; a test keeps the earlier tracker
//!   (`reference`) and checks that both give the same tracks to the bit.
//!
//! | file | what it holds |
//! |---|---|
//! | `mod.rs` | [`KltConfig`], [`Pyramid`], [`track_points`], [`KltTracker`] |
//! | `plane.rs` | one channel of one level: bilinear samples, whole windows, halving |
//! | `reference.rs` | (tests only) the sample-by-sample tracker the windows must equal |

mod plane;
mod reference;

use crate::gray::to_gray;
use crate::VisionError;
use image::{GrayImage, RgbImage};
use plane::{exact_offsets, Plane};

/// Parameters of the tracker.
#[derive(Debug, Clone, PartialEq)]
pub struct KltConfig {
    /// Number of pyramid levels (1 = no pyramid). Default 3.
    pub levels: usize,
    /// Half side of the tracking window (7 → 15×15). Default 7.
    pub window_radius: usize,
    /// Gauss–Newton steps per level at most. Default 30.
    pub max_iterations: usize,
    /// Stop iterating when a step is shorter than this (pixels). Default 0.01.
    pub epsilon: f32,
    /// Smallest eigenvalue of `G` per window pixel (intensities on [0, 1]) below which a point is
    /// untrackable. Default 1e-5.
    pub min_eigenvalue: f32,
    /// Largest mean absolute residual (on [0, 1]) of a tracked window. Default 0.08.
    pub max_residual: f32,
}

impl Default for KltConfig {
    fn default() -> Self {
        KltConfig {
            levels: 3,
            window_radius: 7,
            max_iterations: 30,
            epsilon: 0.01,
            min_eigenvalue: 1e-5,
            max_residual: 0.08,
        }
    }
}

impl KltConfig {
    /// Checks that every value is in range.
    pub fn validate(&self) -> Result<(), VisionError> {
        let ok = (1..=8).contains(&self.levels)
            && (1..=32).contains(&self.window_radius)
            && self.max_iterations >= 1
            && self.epsilon > 0.0
            && self.min_eigenvalue >= 0.0
            && self.max_residual > 0.0;
        if ok {
            Ok(())
        } else {
            Err(VisionError::InvalidConfig(format!(
                "KltConfig out of range (levels 1..=8, window_radius 1..=32, iterations ≥ 1, \
                 epsilon > 0, min_eigenvalue ≥ 0, max_residual > 0): {self:?}"
            )))
        }
    }
}

/// Why a point was lost.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LossReason {
    /// The tracked position left the image.
    LeftImage,
    /// Too little texture in the window (near-singular structure matrix).
    Untextured,
    /// The window no longer matches (residual above the limit).
    ResidualTooLarge,
}

/// Whether a point is still followed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackStatus {
    /// Tracked in the latest frame.
    Tracked,
    /// Lost (in this or an earlier frame); the position is the last good one.
    Lost(LossReason),
}

/// One tracked point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackedPoint {
    /// Column coordinate (pixel centres at `i + 0.5`).
    pub x: f32,
    /// Row coordinate.
    pub y: f32,
    /// Whether it is still tracked.
    pub status: TrackStatus,
    /// Mean absolute residual of its window in the latest frame it was tracked (0 at start).
    pub residual: f32,
}

impl TrackedPoint {
    /// Whether the point is still tracked.
    pub fn is_tracked(&self) -> bool {
        self.status == TrackStatus::Tracked
    }
}

/// An image pyramid, finest level first: one plane per channel at every level (the luma, or
/// the luma and the two opponent-colour channels, [`Pyramid::colour`]).
#[derive(Debug, Clone)]
pub struct Pyramid {
    levels: Vec<Vec<Plane>>,
}

impl Pyramid {
    /// Builds `levels` levels (at least 1) from a grey image.
    pub fn new(gray: &GrayImage, levels: usize) -> Self {
        Self::from_channels(&[gray], levels)
    }

    /// Builds `levels` levels of the luma and the two opponent-colour channels of a frame
    /// ([`crate::gray::to_opponent`]). Tracking on it sums the structure matrices and the
    /// residuals of the three channels, so a window whose parts differ only in hue (a shaded
    /// label against wood of the same luma) still has texture to follow.
    pub fn colour(rgb: &RgbImage, levels: usize) -> Self {
        let [red_green, yellow_blue] = crate::gray::to_opponent(rgb);
        Self::from_channels(&[&to_gray(rgb), &red_green, &yellow_blue], levels)
    }

    /// Builds `levels` levels from channels of one size (a channel of another size than the
    /// first is left out; no channel gives an empty 0×0 pyramid that loses every point).
    pub fn from_channels(channels: &[&GrayImage], levels: usize) -> Self {
        let size = channels.first().map(|c| c.dimensions());
        let finest: Vec<Plane> =
            channels.iter().filter(|c| Some(c.dimensions()) == size).map(|c| Plane::from_gray(c)).collect();
        if finest.is_empty() {
            return Pyramid { levels: vec![vec![Plane { width: 0, height: 0, values: Vec::new() }]] };
        }
        let mut planes = vec![finest];
        while planes.len() < levels.max(1) {
            let Some(last) = planes.last() else { break };
            if last[0].width < 2 || last[0].height < 2 {
                break;
            }
            let next = last.iter().map(Plane::half).collect();
            planes.push(next);
        }
        Pyramid { levels: planes }
    }

    /// Number of levels actually built (small images get fewer).
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Number of channels (1 for a grey pyramid, 3 for [`Pyramid::colour`]).
    pub fn channel_count(&self) -> usize {
        self.levels[0].len()
    }

    /// `(width, height)` of the finest level.
    pub fn size(&self) -> (usize, usize) {
        (self.levels[0][0].width, self.levels[0][0].height)
    }
}

/// Tracks each point of `points` from `previous` to `next` (stateless; see [`KltTracker`]).
pub fn track_points(
    previous: &Pyramid,
    next: &Pyramid,
    points: &[(f32, f32)],
    config: &KltConfig,
) -> Vec<TrackedPoint> {
    points.iter().map(|&(x, y)| track_one(previous, next, x, y, config)).collect()
}

fn lost(x: f32, y: f32, reason: LossReason) -> TrackedPoint {
    TrackedPoint { x, y, status: TrackStatus::Lost(reason), residual: f32::INFINITY }
}

/// A Gauss–Newton guess this far from the origin (pixels, at any level) has left the image
/// for good (a near-singular `G` with `min_eigenvalue` 0 can throw it anywhere); sampling
/// there would overflow the integer pixel coordinates.
const FAR_PX: f32 = 1.0e7;

fn track_one(previous: &Pyramid, next: &Pyramid, x: f32, y: f32, config: &KltConfig) -> TrackedPoint {
    let levels = previous.levels.len().min(next.levels.len());
    let channels = previous.channel_count().min(next.channel_count());
    let (width, height) = previous.size();
    let inside = |px: f32, py: f32| px >= 0.0 && py >= 0.0 && px < width as f32 && py < height as f32;
    if !x.is_finite() || !y.is_finite() || !inside(x, y) || channels == 0 {
        return lost(x, y, LossReason::LeftImage);
    }
    let radius = config.window_radius as i64;
    let side = (2 * radius + 1) as usize;
    let window_pixels = (side * side) as f32;
    // Per pixel of the window and per channel: the structure matrix and the residual are
    // sums over the channels; the thresholds stay per window pixel (and, for the residual,
    // per channel), so one channel gives the grey tracker exactly.
    let samples = window_pixels * channels as f32;
    let per_channel = side * side;
    // Window of the previous frame (values, gradients) and of the next, channel after channel,
    // each row-major over (dy, dx) in -radius..=radius: sums run in that order, as before the
    // windows were read whole ([`plane`]).
    let mut values = Vec::with_capacity(per_channel * channels);
    let mut gradients_x = Vec::with_capacity(per_channel * channels);
    let mut gradients_y = Vec::with_capacity(per_channel * channels);
    let mut scratch = Vec::new();
    let mut moved = Vec::with_capacity(per_channel * channels);
    let (mut guess_x, mut guess_y) = (0.0f32, 0.0f32);
    for level in (0..levels).rev() {
        let scale = 0.5f32.powi(level as i32);
        let (ux, uy) = (x * scale, y * scale);
        let (planes_i, planes_j) = (&previous.levels[level][..channels], &next.levels[level][..channels]);
        values.clear();
        gradients_x.clear();
        gradients_y.clear();
        let (mut gxx, mut gxy, mut gyy) = (0.0f32, 0.0f32, 0.0f32);
        for image_i in planes_i {
            previous_window(image_i, ux, uy, radius, &mut scratch, &mut values, &mut gradients_x, &mut gradients_y);
        }
        for (&ix, &iy) in gradients_x.iter().zip(&gradients_y) {
            gxx += ix * ix;
            gxy += ix * iy;
            gyy += iy * iy;
        }
        let determinant = gxx * gyy - gxy * gxy;
        let min_eigenvalue = 0.5 * (gxx + gyy - ((gxx - gyy) * (gxx - gyy) + 4.0 * gxy * gxy).sqrt());
        if min_eigenvalue / window_pixels < config.min_eigenvalue || determinant <= 0.0 {
            if level == 0 {
                return lost(x, y, LossReason::Untextured);
            }
            guess_x *= 2.0;
            guess_y *= 2.0;
            continue;
        }
        let (mut vx, mut vy) = (0.0f32, 0.0f32);
        for _ in 0..config.max_iterations {
            next_windows(planes_j, ux + guess_x + vx, uy + guess_y + vy, radius, &mut moved);
            let (mut bx, mut by) = (0.0f32, 0.0f32);
            for k in 0..values.len() {
                let difference = values[k] - moved[k];
                bx += difference * gradients_x[k];
                by += difference * gradients_y[k];
            }
            let step_x = (gyy * bx - gxy * by) / determinant;
            let step_y = (gxx * by - gxy * bx) / determinant;
            vx += step_x;
            vy += step_y;
            let far = |v: f32| !v.is_finite() || v.abs() > FAR_PX;
            if far(ux + guess_x + vx) || far(uy + guess_y + vy) {
                return lost(x, y, LossReason::LeftImage);
            }
            if step_x.hypot(step_y) < config.epsilon {
                break;
            }
        }
        guess_x += vx;
        guess_y += vy;
        if level > 0 {
            guess_x *= 2.0;
            guess_y *= 2.0;
        }
        if level == 0 {
            let (new_x, new_y) = (x + guess_x, y + guess_y);
            if !inside(new_x, new_y) {
                return lost(x, y, LossReason::LeftImage);
            }
            next_windows(planes_j, new_x, new_y, radius, &mut moved);
            let mut sum = 0.0f32;
            for (value, there) in values.iter().zip(&moved) {
                sum += (value - there).abs();
            }
            let residual = sum / samples;
            if residual > config.max_residual {
                return lost(x, y, LossReason::ResidualTooLarge);
            }
            return TrackedPoint { x: new_x, y: new_y, status: TrackStatus::Tracked, residual };
        }
    }
    lost(x, y, LossReason::Untextured)
}

/// Appends one channel's window around `(ux, uy)`: the values `sample(ux + dx, uy + dy)` and
/// the central-difference gradients `½(sample(sx ± 1, sy))`, `½(sample(sx, sy ± 1))` at
/// `sx = ux + dx`, row-major. Read as one window one pixel wider where the sums are exact
/// (then `sx + 1` is the next column's coordinate), else sample by sample.
#[allow(clippy::too_many_arguments)]
fn previous_window(
    plane: &Plane,
    ux: f32,
    uy: f32,
    radius: i64,
    scratch: &mut Vec<f32>,
    values: &mut Vec<f32>,
    gradients_x: &mut Vec<f32>,
    gradients_y: &mut Vec<f32>,
) {
    if exact_offsets(ux, radius + 1) && exact_offsets(uy, radius + 1) {
        scratch.clear();
        plane.window(ux, uy, radius + 1, scratch);
        let wide = (2 * radius + 3) as usize;
        let side = (2 * radius + 1) as usize;
        for row in 1..=side {
            for column in 1..=side {
                let at = row * wide + column;
                values.push(scratch[at]);
                gradients_x.push(0.5 * (scratch[at + 1] - scratch[at - 1]));
                gradients_y.push(0.5 * (scratch[at + wide] - scratch[at - wide]));
            }
        }
        return;
    }
    for dy in -radius..=radius {
        for dx in -radius..=radius {
            let (sx, sy) = (ux + dx as f32, uy + dy as f32);
            values.push(plane.sample(sx, sy));
            gradients_x.push(0.5 * (plane.sample(sx + 1.0, sy) - plane.sample(sx - 1.0, sy)));
            gradients_y.push(0.5 * (plane.sample(sx, sy + 1.0) - plane.sample(sx, sy - 1.0)));
        }
    }
}

/// Every channel's window `sample(cx + dx, cy + dy)` of the next frame, channel after channel.
fn next_windows(planes: &[Plane], cx: f32, cy: f32, radius: i64, out: &mut Vec<f32>) {
    out.clear();
    for plane in planes {
        plane.window(cx, cy, radius, out);
    }
}

/// Follows a fixed set of points through consecutive frames.
#[derive(Debug, Clone)]
pub struct KltTracker {
    config: KltConfig,
    pyramid: Pyramid,
    points: Vec<TrackedPoint>,
}

impl KltTracker {
    /// Starts tracking `points` (`(x, y)` pixels) in `first_frame`.
    pub fn new(config: KltConfig, first_frame: &RgbImage, points: &[(f32, f32)]) -> Result<Self, VisionError> {
        config.validate()?;
        let pyramid = Pyramid::new(&to_gray(first_frame), config.levels);
        let (width, height) = pyramid.size();
        let points = points
            .iter()
            .map(|&(x, y)| {
                let inside = x >= 0.0 && y >= 0.0 && x < width as f32 && y < height as f32;
                if inside {
                    TrackedPoint { x, y, status: TrackStatus::Tracked, residual: 0.0 }
                } else {
                    lost(x, y, LossReason::LeftImage)
                }
            })
            .collect();
        Ok(KltTracker { config, pyramid, points })
    }

    /// Tracks every still-tracked point into `frame` (which must have the first frame's size)
    /// and returns the updated points; lost points keep their last position.
    pub fn track(&mut self, frame: &RgbImage) -> Result<&[TrackedPoint], VisionError> {
        let (width, height) = self.pyramid.size();
        if frame.dimensions() != (width as u32, height as u32) {
            return Err(VisionError::InvalidConfig(format!(
                "KltTracker: frame is {}x{}, tracking started on {width}x{height}",
                frame.width(),
                frame.height()
            )));
        }
        let next = Pyramid::new(&to_gray(frame), self.config.levels);
        for point in &mut self.points {
            if !point.is_tracked() {
                continue;
            }
            let result = track_one(&self.pyramid, &next, point.x, point.y, &self.config);
            *point = match result.status {
                TrackStatus::Tracked => result,
                TrackStatus::Lost(_) => TrackedPoint { x: point.x, y: point.y, ..result },
            };
        }
        self.pyramid = next;
        Ok(&self.points)
    }

    /// The points after the latest frame.
    pub fn points(&self) -> &[TrackedPoint] {
        &self.points
    }
}

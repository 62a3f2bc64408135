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
//! - samples outside the image repeat its edge.

use crate::gray::to_gray;
use crate::VisionError;
use image::{GrayImage, RgbImage};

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

/// A float grey image, row-major.
#[derive(Debug, Clone)]
struct Plane {
    width: usize,
    height: usize,
    values: Vec<f32>,
}

/// `⌊v⌋` as an integer without a libm call (`NaN` → 0, as `v.floor() as i64` gives).
#[inline]
fn floor_i64(v: f32) -> i64 {
    let t = v as i64;
    if (t as f32) > v {
        t - 1
    } else {
        t
    }
}

impl Plane {
    fn from_gray(gray: &GrayImage) -> Self {
        Plane {
            width: gray.width() as usize,
            height: gray.height() as usize,
            values: gray.as_raw().iter().map(|&v| v as f32 / 255.0).collect(),
        }
    }

    #[inline]
    fn at(&self, x: i64, y: i64) -> f32 {
        let x = x.clamp(0, self.width as i64 - 1) as usize;
        let y = y.clamp(0, self.height as i64 - 1) as usize;
        self.values[y * self.width + x]
    }

    /// Bilinear sample at continuous coordinates (pixel centres at `i + 0.5`).
    ///
    /// Written for speed (profiled: this function was 46 % of a chained-tracking run, and
    /// `f32::floor` — a libm call on the baseline x86-64 target — another 12 %): the floor is a
    /// truncation corrected for negatives (exact for every finite value), and a sample whose
    /// 2 × 2 neighbourhood lies inside the plane reads it without clamping. Same values as the
    /// clamped formula everywhere.
    #[inline]
    fn sample(&self, x: f32, y: f32) -> f32 {
        let (fx, fy) = (x - 0.5, y - 0.5);
        let (x0, y0) = (floor_i64(fx), floor_i64(fy));
        let (ax, ay) = (fx - x0 as f32, fy - y0 as f32);
        let inside = x0 >= 0 && y0 >= 0 && x0 + 1 < self.width as i64 && y0 + 1 < self.height as i64;
        let (v00, v10, v01, v11) = if inside {
            let i = y0 as usize * self.width + x0 as usize;
            let row = &self.values[i..i + self.width + 2];
            (row[0], row[1], row[self.width], row[self.width + 1])
        } else {
            (self.at(x0, y0), self.at(x0 + 1, y0), self.at(x0, y0 + 1), self.at(x0 + 1, y0 + 1))
        };
        let top = v00 * (1.0 - ax) + v10 * ax;
        let bottom = v01 * (1.0 - ax) + v11 * ax;
        top * (1.0 - ay) + bottom * ay
    }

    /// Half resolution with the `[1 3 3 1] / 8` filter in both directions.
    fn half(&self) -> Plane {
        let (width, height) = ((self.width / 2).max(1), (self.height / 2).max(1));
        const TAPS: [f32; 4] = [0.125, 0.375, 0.375, 0.125];
        let mut rows = vec![0.0f32; width * self.height];
        for y in 0..self.height {
            for x in 0..width {
                let base = 2 * x as i64 - 1;
                rows[y * width + x] = (0..4).map(|k| TAPS[k] * self.at(base + k as i64, y as i64)).sum();
            }
        }
        let rows = Plane { width, height: self.height, values: rows };
        let mut values = vec![0.0f32; width * height];
        for y in 0..height {
            let base = 2 * y as i64 - 1;
            for x in 0..width {
                values[y * width + x] = (0..4).map(|k| TAPS[k] * rows.at(x as i64, base + k as i64)).sum();
            }
        }
        Plane { width, height, values }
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

fn track_one(previous: &Pyramid, next: &Pyramid, x: f32, y: f32, config: &KltConfig) -> TrackedPoint {
    let levels = previous.levels.len().min(next.levels.len());
    let channels = previous.channel_count().min(next.channel_count());
    let (width, height) = previous.size();
    let inside = |px: f32, py: f32| px >= 0.0 && py >= 0.0 && px < width as f32 && py < height as f32;
    if !x.is_finite() || !y.is_finite() || !inside(x, y) || channels == 0 {
        return lost(x, y, LossReason::LeftImage);
    }
    let radius = config.window_radius as i64;
    let window_pixels = ((2 * radius + 1) * (2 * radius + 1)) as f32;
    // Per pixel of the window and per channel: the structure matrix and the residual are
    // sums over the channels; the thresholds stay per window pixel (and, for the residual,
    // per channel), so one channel gives the grey tracker exactly.
    let samples = window_pixels * channels as f32;
    let (mut guess_x, mut guess_y) = (0.0f32, 0.0f32);
    for level in (0..levels).rev() {
        let scale = 0.5f32.powi(level as i32);
        let (ux, uy) = (x * scale, y * scale);
        let (planes_i, planes_j) = (&previous.levels[level][..channels], &next.levels[level][..channels]);
        // Window of the previous frame: values and gradients, channel by channel.
        let mut window = Vec::with_capacity(samples as usize);
        let (mut gxx, mut gxy, mut gyy) = (0.0f32, 0.0f32, 0.0f32);
        for (channel, image_i) in planes_i.iter().enumerate() {
            for dy in -radius..=radius {
                for dx in -radius..=radius {
                    let (sx, sy) = (ux + dx as f32, uy + dy as f32);
                    let value = image_i.sample(sx, sy);
                    let ix = 0.5 * (image_i.sample(sx + 1.0, sy) - image_i.sample(sx - 1.0, sy));
                    let iy = 0.5 * (image_i.sample(sx, sy + 1.0) - image_i.sample(sx, sy - 1.0));
                    gxx += ix * ix;
                    gxy += ix * iy;
                    gyy += iy * iy;
                    window.push((channel as u32, dx as f32, dy as f32, value, ix, iy));
                }
            }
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
            let (mut bx, mut by) = (0.0f32, 0.0f32);
            for &(channel, dx, dy, value, ix, iy) in &window {
                let moved = planes_j[channel as usize].sample(ux + guess_x + vx + dx, uy + guess_y + vy + dy);
                let difference = value - moved;
                bx += difference * ix;
                by += difference * iy;
            }
            let step_x = (gyy * bx - gxy * by) / determinant;
            let step_y = (gxx * by - gxy * bx) / determinant;
            vx += step_x;
            vy += step_y;
            if !vx.is_finite() || !vy.is_finite() {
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
            let residual = window
                .iter()
                .map(|&(channel, dx, dy, value, _, _)| {
                    (value - planes_j[channel as usize].sample(new_x + dx, new_y + dy)).abs()
                })
                .sum::<f32>()
                / samples;
            if residual > config.max_residual {
                return lost(x, y, LossReason::ResidualTooLarge);
            }
            return TrackedPoint { x: new_x, y: new_y, status: TrackStatus::Tracked, residual };
        }
    }
    lost(x, y, LossReason::Untextured)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The clamped formula the fast sampler replaces.
    fn reference(plane: &Plane, x: f32, y: f32) -> f32 {
        let (fx, fy) = (x - 0.5, y - 0.5);
        let (x0, y0) = (fx.floor(), fy.floor());
        let (ax, ay) = (fx - x0, fy - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let top = plane.at(x0, y0) * (1.0 - ax) + plane.at(x0 + 1, y0) * ax;
        let bottom = plane.at(x0, y0 + 1) * (1.0 - ax) + plane.at(x0 + 1, y0 + 1) * ax;
        top * (1.0 - ay) + bottom * ay
    }

    #[test]
    fn the_fast_sampler_equals_the_clamped_formula() {
        let gray = GrayImage::from_fn(7, 5, |x, y| image::Luma([((x * 37 + y * 91) % 256) as u8]));
        let plane = Plane::from_gray(&gray);
        for i in -40..=100 {
            for j in -30..=70 {
                let (x, y) = (i as f32 * 0.093 - 0.7, j as f32 * 0.087 - 0.9);
                assert_eq!(plane.sample(x, y), reference(&plane, x, y), "at ({x}, {y})");
            }
        }
        for v in [-2.5f32, -1.0, -0.2, 0.0, 0.3, 1.0, 7.9, f32::NAN] {
            assert_eq!(floor_i64(v), v.floor() as i64, "{v}");
        }
    }
}

//! Straight line segments for the line-to-line kernel: an LSD-style detector (gradient-orientation
//! region growing + rectangle fit), written from the published idea (von Gioi et al. 2010),
//! without its a-contrario validation.
//!
//! Steps on the luma image:
//! 1. Sobel gradient; pixels whose magnitude is below [`LineConfig::min_gradient`] are unusable;
//! 2. seeds in order of decreasing magnitude, quantised to 1024 bins (LSD's pseudo-ordering, a
//!    linear-time counting sort; raster order within a bin → deterministic);
//! 3. from each unused seed, grow an 8-connected region of unused pixels whose gradient direction
//!    is within [`LineConfig::angle_tolerance_deg`] of the region's mean direction (the mean is
//!    updated as pixels join);
//! 4. fit a rectangle: magnitude-weighted centroid and principal axis; the endpoints are the
//!    extreme projections of the region's pixel centres on the axis;
//! 5. keep the rectangle if its density (pixels / (length·width)) reaches
//!    [`LineConfig::min_density`]; otherwise regrow once from the same seed with half the
//!    tolerance (LSD's refinement, which turns arcs into chords) and test again;
//! 6. keep segments at least [`LineConfig::min_length`] long, the longest
//!    [`LineConfig::max_lines`] first (ties by position).
//!
//! Decisions: segments are *oriented* — walking from `(x1, y1)` to `(x2, y2)` the brighter side is
//! on the left as seen on screen (`y` down) — so the two silhouette edges of a bright pen on a dark
//! table come out anti-parallel and one edge is never reported twice. A thin line therefore gives
//! two segments (one per side). The endpoints are the line's two points for the l2l kernel.
//! Measured: endpoints within 0.3 px of, and direction within 0.3° of, an anti-aliased synthetic
//! edge (see `tests/lines.rs`).

use crate::gray::{to_gray, Gradients};
use crate::VisionError;
use image::{GrayImage, RgbImage};
use serde::{Deserialize, Serialize};

/// Parameters of the line detector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LineConfig {
    /// Shortest segment kept, in pixels. Default 8: the silhouette edges of Insertion's pen and
    /// cap break into pieces of 8–20 px (print marks, the tip's cone, the cap's opening), so at
    /// 20 px a frame held a correct pen–cap segment pair on 0–3 % of the frames of five rendered
    /// videos, at 8 px on 30–100 % (vgs-eval's coverage report, session 5; 6 px adds nothing).
    pub min_length: f32,
    /// Keep at most this many segments, longest first. Default 40.
    pub max_lines: usize,
    /// Gradient directions within this many degrees of the region's join it. Default 22.5.
    pub angle_tolerance_deg: f32,
    /// Smallest gradient magnitude of a usable pixel, in grey levels (0–255) per pixel.
    /// Default 6 (LSD's quantisation bound `2 / sin(22.5°)` ≈ 5.2, rounded up).
    pub min_gradient: f32,
    /// Smallest fraction of a fitted rectangle covered by region pixels. Default 0.7.
    pub min_density: f32,
}

impl Default for LineConfig {
    fn default() -> Self {
        LineConfig { min_length: 8.0, max_lines: 40, angle_tolerance_deg: 22.5, min_gradient: 6.0, min_density: 0.7 }
    }
}

impl LineConfig {
    /// Checks that every value is in range.
    pub fn validate(&self) -> Result<(), VisionError> {
        let ok = self.min_length.is_finite()
            && self.min_length >= 0.0
            && self.angle_tolerance_deg > 0.0
            && self.angle_tolerance_deg < 90.0
            && self.min_gradient.is_finite()
            && self.min_gradient >= 0.0
            && (0.0..=1.0).contains(&self.min_density);
        if ok {
            Ok(())
        } else {
            Err(VisionError::InvalidConfig(format!(
                "LineConfig out of range (min_length ≥ 0, angle_tolerance_deg in (0, 90), \
                 min_gradient ≥ 0, min_density in [0, 1]): {self:?}"
            )))
        }
    }
}

/// A straight segment from `(x1, y1)` to `(x2, y2)`, brighter side on the left (see module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LineSegment {
    /// Start column.
    pub x1: f32,
    /// Start row.
    pub y1: f32,
    /// End column.
    pub x2: f32,
    /// End row.
    pub y2: f32,
}

impl LineSegment {
    /// Length in pixels.
    pub fn length(&self) -> f32 {
        (self.x2 - self.x1).hypot(self.y2 - self.y1)
    }

    /// Direction angle in radians, `atan2(y2 − y1, x2 − x1)` ∈ (−π, π].
    pub fn angle(&self) -> f32 {
        (self.y2 - self.y1).atan2(self.x2 - self.x1)
    }

    /// Distance from `(x, y)` to the infinite line through the segment.
    pub fn distance_to_line(&self, x: f32, y: f32) -> f32 {
        let length = self.length();
        if length == 0.0 {
            return (x - self.x1).hypot(y - self.y1);
        }
        ((self.x2 - self.x1) * (self.y1 - y) - (self.x1 - x) * (self.y2 - self.y1)).abs() / length
    }

    /// The endpoints as geometry points.
    pub fn endpoints(&self) -> [vgs_geometry::Point2<f64>; 2] {
        [
            vgs_geometry::Point2::new(self.x1 as f64, self.y1 as f64),
            vgs_geometry::Point2::new(self.x2 as f64, self.y2 as f64),
        ]
    }
}

/// Number of magnitude bins of the seed order (LSD uses 1024).
const MAGNITUDE_BINS: usize = 1024;
/// Magnitudes at or above this (grey levels per pixel) share the top bin; the largest possible
/// Sobel-derived magnitude is ≈ 180.
const MAGNITUDE_CAP: f32 = 256.0;

/// The seed-order bin of a magnitude: 0 (weakest) … `MAGNITUDE_BINS − 1` (strongest).
fn magnitude_bin(magnitude: f32) -> u16 {
    let scaled = magnitude / MAGNITUDE_CAP * MAGNITUDE_BINS as f32;
    (scaled as usize).min(MAGNITUDE_BINS - 1) as u16
}

const UNUSABLE: u8 = 0;
const AVAILABLE: u8 = 1;
const USED: u8 = 2;

/// A line detector that keeps its scratch buffers between frames.
#[derive(Debug, Clone)]
pub struct LineDetector {
    config: LineConfig,
    gradients: Gradients,
    magnitude: Vec<f32>,
    /// Unit gradient vector `(x, y)` of each usable pixel (angles are compared by dot product:
    /// no trigonometry in the growing loop).
    direction: Vec<[f32; 2]>,
    state: Vec<u8>,
    /// Usable pixels in seed order.
    seeds: Vec<u32>,
    /// Counting-sort scratch: pixels per magnitude bin.
    bin_counts: Vec<u32>,
    /// Magnitude bin of each usable pixel (same order as `seeds` before sorting).
    bins: Vec<u16>,
    region: Vec<u32>,
}

impl LineDetector {
    /// A detector with the given configuration (validated).
    pub fn new(config: LineConfig) -> Result<Self, VisionError> {
        config.validate()?;
        Ok(LineDetector {
            config,
            gradients: Gradients::default(),
            magnitude: Vec::new(),
            direction: Vec::new(),
            state: Vec::new(),
            seeds: Vec::new(),
            bin_counts: Vec::new(),
            bins: Vec::new(),
            region: Vec::new(),
        })
    }

    /// The configuration in use.
    pub fn config(&self) -> &LineConfig {
        &self.config
    }

    /// Segments of an RGB frame (via its luma).
    pub fn detect(&mut self, image: &RgbImage) -> Vec<LineSegment> {
        self.detect_gray(&to_gray(image))
    }

    /// Segments of a grey image, longest first.
    pub fn detect_gray(&mut self, gray: &GrayImage) -> Vec<LineSegment> {
        self.prepare(gray);
        let tolerance = self.config.angle_tolerance_deg.to_radians();
        let mut segments = Vec::new();
        // A segment of length L covers at least L·min_density pixels.
        let min_pixels = (self.config.min_length * self.config.min_density).max(2.0) as usize;
        for seed_number in 0..self.seeds.len() {
            let seed = self.seeds[seed_number];
            if self.state[seed as usize] != AVAILABLE {
                continue;
            }
            let mut fit = self.grow_and_fit(seed, tolerance, min_pixels);
            if fit.is_some_and(|f| f.density < self.config.min_density) {
                // Give the pixels back and try once more with a tighter tolerance.
                for &pixel in &self.region {
                    self.state[pixel as usize] = AVAILABLE;
                }
                fit = self.grow_and_fit(seed, 0.5 * tolerance, min_pixels);
            }
            if let Some(fit) = fit {
                let long_enough = fit.segment.length() >= self.config.min_length;
                if fit.density >= self.config.min_density && long_enough {
                    segments.push(fit.segment);
                }
            }
        }
        segments
            .sort_by(|a, b| b.length().total_cmp(&a.length()).then(a.y1.total_cmp(&b.y1)).then(a.x1.total_cmp(&b.x1)));
        segments.truncate(self.config.max_lines);
        segments
    }

    /// Gradients, usable pixels and the seed order.
    fn prepare(&mut self, gray: &GrayImage) {
        self.gradients.compute_into(gray);
        let count = self.gradients.gx.len();
        self.magnitude.clear();
        self.magnitude.resize(count, 0.0);
        self.direction.clear();
        self.direction.resize(count, [0.0; 2]);
        self.state.clear();
        self.state.resize(count, UNUSABLE);
        self.seeds.clear();
        self.bins.clear();
        let threshold = self.config.min_gradient;
        for index in 0..count {
            // Sobel is 8× the per-pixel derivative.
            let gx = self.gradients.gx[index] as f32 / 8.0;
            let gy = self.gradients.gy[index] as f32 / 8.0;
            let magnitude = (gx * gx + gy * gy).sqrt();
            if magnitude >= threshold && magnitude > 0.0 {
                self.magnitude[index] = magnitude;
                self.direction[index] = [gx / magnitude, gy / magnitude];
                self.state[index] = AVAILABLE;
                self.seeds.push(index as u32);
                self.bins.push(magnitude_bin(magnitude));
            }
        }
        self.sort_seeds_by_decreasing_magnitude();
    }

    /// Stable counting sort of the seeds by decreasing magnitude bin (LSD's pseudo-ordering):
    /// linear time, and raster order inside a bin keeps it deterministic.
    fn sort_seeds_by_decreasing_magnitude(&mut self) {
        self.bin_counts.clear();
        self.bin_counts.resize(MAGNITUDE_BINS + 1, 0);
        for &bin in &self.bins {
            self.bin_counts[MAGNITUDE_BINS - 1 - bin as usize + 1] += 1;
        }
        for i in 1..=MAGNITUDE_BINS {
            self.bin_counts[i] += self.bin_counts[i - 1];
        }
        let mut sorted = vec![0u32; self.seeds.len()];
        for (&seed, &bin) in self.seeds.iter().zip(&self.bins) {
            let slot = &mut self.bin_counts[MAGNITUDE_BINS - 1 - bin as usize];
            sorted[*slot as usize] = seed;
            *slot += 1;
        }
        self.seeds = sorted;
    }

    /// Grows a region from `seed` (marking its pixels used) and fits a rectangle to it.
    /// Regions smaller than `min_pixels` are not fitted (they cannot make a long enough segment).
    fn grow_and_fit(&mut self, seed: u32, tolerance: f32, min_pixels: usize) -> Option<RectangleFit> {
        let width = self.gradients.width as i64;
        let height = self.gradients.height as i64;
        self.region.clear();
        self.region.push(seed);
        self.state[seed as usize] = USED;
        // Region direction = the normalised sum of the unit gradients; a pixel joins when the
        // cosine of its angle to it is at least cos(tolerance).
        let min_cosine = tolerance.cos();
        let mut sum = self.direction[seed as usize];
        let mut region_direction = sum;
        let mut cursor = 0;
        while cursor < self.region.len() {
            let pixel = self.region[cursor] as i64;
            cursor += 1;
            let (px, py) = (pixel % width, pixel / width);
            for ny in (py - 1).max(0)..=(py + 1).min(height - 1) {
                for nx in (px - 1).max(0)..=(px + 1).min(width - 1) {
                    let neighbour = (ny * width + nx) as usize;
                    if self.state[neighbour] != AVAILABLE {
                        continue;
                    }
                    let [ux, uy] = self.direction[neighbour];
                    if ux * region_direction[0] + uy * region_direction[1] < min_cosine {
                        continue;
                    }
                    self.state[neighbour] = USED;
                    self.region.push(neighbour as u32);
                    sum = [sum[0] + ux, sum[1] + uy];
                    let length = (sum[0] * sum[0] + sum[1] * sum[1]).sqrt();
                    if length > 0.0 {
                        region_direction = [sum[0] / length, sum[1] / length];
                    }
                }
            }
        }
        if self.region.len() < min_pixels {
            return None;
        }
        self.fit_rectangle(region_direction)
    }

    /// Weighted centroid + principal axis of the current region.
    fn fit_rectangle(&self, region_direction: [f32; 2]) -> Option<RectangleFit> {
        if self.region.len() < 2 {
            return None;
        }
        let width = self.gradients.width as u32;
        let centre_of = |pixel: u32| ((pixel % width) as f64 + 0.5, (pixel / width) as f64 + 0.5);
        let (mut total, mut cx, mut cy) = (0.0f64, 0.0f64, 0.0f64);
        for &pixel in &self.region {
            let weight = self.magnitude[pixel as usize] as f64;
            let (x, y) = centre_of(pixel);
            total += weight;
            cx += weight * x;
            cy += weight * y;
        }
        if total <= 0.0 {
            return None;
        }
        cx /= total;
        cy /= total;
        let (mut sxx, mut syy, mut sxy) = (0.0f64, 0.0f64, 0.0f64);
        for &pixel in &self.region {
            let weight = self.magnitude[pixel as usize] as f64;
            let (x, y) = centre_of(pixel);
            let (dx, dy) = (x - cx, y - cy);
            sxx += weight * dx * dx;
            syy += weight * dy * dy;
            sxy += weight * dx * dy;
        }
        // Principal axis of the 2×2 covariance: angle ½·atan2(2 sxy, sxx − syy).
        let axis = 0.5 * (2.0 * sxy).atan2(sxx - syy);
        let (mut dx, mut dy) = (axis.cos(), axis.sin());
        // Orient so the gradient (towards brighter) points to the screen-left of the direction.
        let (gx, gy) = (region_direction[0] as f64, region_direction[1] as f64);
        if dx * (-gy) + dy * gx < 0.0 {
            dx = -dx;
            dy = -dy;
        }
        let (mut along_min, mut along_max) = (f64::MAX, f64::MIN);
        let (mut across_min, mut across_max) = (f64::MAX, f64::MIN);
        for &pixel in &self.region {
            let (x, y) = centre_of(pixel);
            let along = (x - cx) * dx + (y - cy) * dy;
            let across = -(x - cx) * dy + (y - cy) * dx;
            along_min = along_min.min(along);
            along_max = along_max.max(along);
            across_min = across_min.min(across);
            across_max = across_max.max(across);
        }
        let length = along_max - along_min + 1.0;
        let thickness = across_max - across_min + 1.0;
        let density = (self.region.len() as f64 / (length * thickness)) as f32;
        let segment = LineSegment {
            x1: (cx + along_min * dx) as f32,
            y1: (cy + along_min * dy) as f32,
            x2: (cx + along_max * dx) as f32,
            y2: (cy + along_max * dy) as f32,
        };
        Some(RectangleFit { segment, density })
    }
}

/// A fitted rectangle: its centre line and how well the region fills it.
#[derive(Debug, Clone, Copy)]
struct RectangleFit {
    segment: LineSegment,
    density: f32,
}

/// Segments with a one-off detector.
pub fn detect_lines(image: &RgbImage, config: &LineConfig) -> Result<Vec<LineSegment>, VisionError> {
    Ok(LineDetector::new(config.clone())?.detect(image))
}

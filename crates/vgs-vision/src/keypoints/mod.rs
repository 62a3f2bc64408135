//! Corner keypoints: FAST-9 candidates ranked by the Harris response (as in ORB), radius
//! non-maximum suppression, top-N, optional sub-pixel refinement.
//!
//! Pipeline for one frame (grey = BT.601 luma):
//! 1. FAST-9 segment test with threshold [`DetectorConfig::fast_threshold`], optionally thinned by
//!    a 3×3 suppression on the FAST score ([`fast`]); with [`DetectorConfig::colour`] also on
//!    the two opponent-colour channels, the union of the three;
//! 2. Harris response (7×7 window, Gaussian σ = 1, k = 0.04) at every surviving candidate
//!    ([`harris`]; with `colour`, of the structure tensor summed over the three channels);
//! 3. candidates sorted by response, ties broken by position (row, then column), so the result
//!    is deterministic;
//! 4. greedy radius suppression in that order: a candidate is kept only if no kept keypoint lies
//!    closer than [`DetectorConfig::nms_radius`]; stops at [`DetectorConfig::max_keypoints`].
//!    With sub-pixel refinement the distance test uses the *refined* positions, so the guarantee
//!    "no two keypoints closer than the radius" holds for what is returned;
//! 5. refinement: climb the Harris response to a local maximum (at most 2 pixel steps), then fit
//!    a parabola through the response in x and in y (offsets clamped to ±0.5 px).
//!
//! Why this detector (measured with `cargo bench -p vgs-vision`, 640×480 cluttered frame, one
//! core): FAST+Harris gives corners that are well localised on man-made edges; our vectorised
//! FAST-9 plus sparse Harris, suppression and refinement takes ≈ 1.4 ms from luma (≈ 2 ms with
//! the RGB→luma conversion and 60 patches), while `imageproc`'s `corners_fast9` alone takes
//! ≈ 2.7 ms and its `oriented_fast` (ORB's detector) ≈ 2.7 ms. Coordinates
//! follow the workspace convention: the centre of pixel `(i, j)` is `(i + 0.5, j + 0.5)`.
//! The FAST pixel of every keypoint is at least [`DetectorConfig::border`] pixels from the image
//! edge (refinement may move the keypoint ≤ 2.5 px closer); a frame with little texture simply
//! yields fewer than `max_keypoints` keypoints.

pub mod fast;
pub mod harris;

use crate::gray::{to_gray, to_opponent, Gradients};
use crate::VisionError;
use fast::{detect_fast9, FastCorner};
use harris::HarrisResponse;
use image::{GrayImage, RgbImage};
use serde::{Deserialize, Serialize};

/// A detected corner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Keypoint {
    /// Column coordinate in pixels (pixel centres at `i + 0.5`).
    pub x: f32,
    /// Row coordinate in pixels (pixel centres at `j + 0.5`).
    pub y: f32,
    /// Harris response at the FAST pixel the keypoint came from — the ranking key (larger is a
    /// stronger corner; see [`harris`]). Refinement moves the position, not the score, so the
    /// top-N of a run is exactly the first N of a run with a larger N.
    pub score: f32,
}

impl Keypoint {
    /// The keypoint as a geometry point `(u, v)`.
    pub fn position(&self) -> vgs_geometry::Point2<f64> {
        vgs_geometry::Point2::new(self.x as f64, self.y as f64)
    }

    /// Euclidean distance to another keypoint, in pixels.
    pub fn distance_to(&self, other: &Keypoint) -> f32 {
        (self.x - other.x).hypot(self.y - other.y)
    }
}

/// Parameters of the keypoint detector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DetectorConfig {
    /// FAST intensity threshold (0–255). Default 8: the low-texture Screw scene needs it (at 20
    /// its screwdriver tip fires no corner and the front-end bar falls to 53 %; see
    /// `vgs-eval::coverage`). Raise it on noisy real footage.
    pub fast_threshold: u8,
    /// Thin FAST candidates with a 3×3 suppression on the FAST score before Harris. Default true
    /// (≈ 3× fewer Harris evaluations, same top-N in practice).
    pub fast_nonmax: bool,
    /// Half side of the Harris window (`3` → 7×7, as ORB). Default 3.
    pub harris_half_window: usize,
    /// σ of the Gaussian weighting inside the Harris window, in pixels. Default 1.
    pub harris_sigma: f32,
    /// Harris sensitivity `k`. Default 0.04.
    pub harris_k: f32,
    /// Candidates with a Harris response `≤ min_response` are dropped (edges score negative).
    /// Default 0.
    pub min_response: f32,
    /// No two keypoints closer than this many pixels. Default 8.
    pub nms_radius: f32,
    /// Keep at most this many keypoints, strongest first. Default 60.
    pub max_keypoints: usize,
    /// Minimum distance of a candidate's pixel from the image edge. Default 8 (FAST's circle,
    /// the Harris window and the refinement steps all fit inside).
    pub border: u32,
    /// Sub-pixel refinement by a quadratic fit of the response. Default true.
    pub subpixel: bool,
    /// Detect on colour, not on luma alone ([`KeypointDetector::detect`] on an RGB frame):
    /// FAST runs on the luma and on the two opponent channels ([`crate::gray::to_opponent`]),
    /// the union of their corners is ranked by the Harris response of the structure tensor
    /// summed over the three channels, then suppressed as usual. It finds the corners between
    /// surfaces of equal brightness and different hue, which luma cannot see, at ≈ 2.2–2.6×
    /// the cost (BENCHMARKS.md, session 15). Default false; a model file written before it reads it as false.
    /// [`KeypointDetector::detect_gray`] has no colour to use and detects on the grey image.
    pub colour: bool,
}

impl Default for DetectorConfig {
    fn default() -> Self {
        DetectorConfig {
            fast_threshold: 8,
            fast_nonmax: true,
            harris_half_window: 3,
            harris_sigma: 1.0,
            harris_k: 0.04,
            min_response: 0.0,
            nms_radius: 8.0,
            max_keypoints: 60,
            border: 8,
            subpixel: true,
            colour: false,
        }
    }
}

impl DetectorConfig {
    /// Checks that every value is in range.
    pub fn validate(&self) -> Result<(), VisionError> {
        let fail = |message: &str| Err(VisionError::InvalidConfig(message.to_string()));
        if !(self.nms_radius.is_finite() && self.nms_radius >= 0.0) {
            return fail("DetectorConfig::nms_radius must be finite and ≥ 0");
        }
        if !self.harris_k.is_finite() || !self.min_response.is_finite() {
            return fail("DetectorConfig::harris_k and min_response must be finite");
        }
        if !(self.harris_sigma.is_finite() && self.harris_sigma > 0.0) {
            return fail("DetectorConfig::harris_sigma must be positive");
        }
        if self.harris_half_window == 0 || self.harris_half_window > 15 {
            return fail("DetectorConfig::harris_half_window must be in 1..=15");
        }
        Ok(())
    }
}

/// A candidate after Harris scoring.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    x: u32,
    y: u32,
    response: f32,
}

/// How many pixel steps the refinement may climb the response.
const MAX_CLIMB_STEPS: usize = 2;

/// A keypoint detector that keeps its scratch buffers between frames.
#[derive(Debug, Clone)]
pub struct KeypointDetector {
    config: DetectorConfig,
    /// One gradient image per channel detected on (luma, then the opponent channels).
    gradients: Vec<Gradients>,
    fast_scores: Vec<u16>,
    fast_corners: Vec<FastCorner>,
    /// FAST corners `(row, column)` of every channel, one per pixel.
    corner_pixels: Vec<(u32, u32)>,
    candidates: Vec<Candidate>,
    grid_heads: Vec<u32>,
    grid_next: Vec<u32>,
}

impl KeypointDetector {
    /// A detector with the given configuration (validated).
    pub fn new(config: DetectorConfig) -> Result<Self, VisionError> {
        config.validate()?;
        Ok(KeypointDetector {
            config,
            gradients: Vec::new(),
            fast_scores: Vec::new(),
            fast_corners: Vec::new(),
            corner_pixels: Vec::new(),
            candidates: Vec::new(),
            grid_heads: Vec::new(),
            grid_next: Vec::new(),
        })
    }

    /// The configuration in use.
    pub fn config(&self) -> &DetectorConfig {
        &self.config
    }

    /// Detects keypoints in an RGB frame: via its luma, or on colour with
    /// [`DetectorConfig::colour`].
    pub fn detect(&mut self, image: &RgbImage) -> Vec<Keypoint> {
        self.detect_frame(image, &to_gray(image))
    }

    /// [`KeypointDetector::detect`] for a caller that already has the frame's luma `gray`
    /// ([`crate::gray::to_gray`] of `image`).
    pub fn detect_frame(&mut self, image: &RgbImage, gray: &GrayImage) -> Vec<Keypoint> {
        match self.config.colour {
            true => {
                let [red_green, yellow_blue] = to_opponent(image);
                self.detect_channels(&[gray, &red_green, &yellow_blue])
            }
            false => self.detect_channels(&[gray]),
        }
    }

    /// Detects keypoints in a grey image; strongest first (ties by row, then column).
    pub fn detect_gray(&mut self, gray: &GrayImage) -> Vec<Keypoint> {
        self.detect_channels(&[gray])
    }

    /// FAST corners of every channel, ranked by the Harris response of their summed structure
    /// tensor. The channels are of one frame (its luma, and [`DetectorConfig::colour`]'s
    /// opponent channels), so of one size.
    fn detect_channels(&mut self, channels: &[&GrayImage]) -> Vec<Keypoint> {
        let config = &self.config;
        let Some(first) = channels.first() else { return Vec::new() };
        if config.max_keypoints == 0 {
            return Vec::new();
        }
        let corners = &mut self.corner_pixels;
        corners.clear();
        for channel in channels {
            detect_fast9(
                channel,
                config.fast_threshold,
                config.border,
                config.fast_nonmax,
                &mut self.fast_scores,
                &mut self.fast_corners,
            );
            corners.extend(self.fast_corners.iter().map(|c| (c.y, c.x)));
        }
        if channels.len() > 1 {
            // A pixel that fires in two channels is one candidate.
            corners.sort_unstable();
            corners.dedup();
        }
        self.gradients.resize_with(channels.len(), Gradients::default);
        for (gradients, channel) in self.gradients.iter_mut().zip(channels) {
            gradients.compute_into(channel);
        }
        let harris = HarrisResponse::over_channels(
            &self.gradients,
            config.harris_half_window,
            config.harris_sigma,
            config.harris_k,
        );
        self.candidates.clear();
        self.candidates.extend(self.corner_pixels.iter().filter_map(|&(y, x)| {
            let response = harris.at(x as i64, y as i64)?;
            (response > config.min_response).then_some(Candidate { x, y, response })
        }));
        self.candidates
            .sort_unstable_by(|a, b| b.response.total_cmp(&a.response).then(a.y.cmp(&b.y)).then(a.x.cmp(&b.x)));
        // Acceptance order is candidate order, so the result is already strongest first.
        suppress_within_radius(
            &self.candidates,
            &harris,
            config,
            first.dimensions(),
            &mut self.grid_heads,
            &mut self.grid_next,
        )
    }
}

/// Detects keypoints with a one-off detector (allocates scratch buffers; prefer
/// [`KeypointDetector`] for video).
pub fn detect_keypoints(image: &RgbImage, config: &DetectorConfig) -> Result<Vec<Keypoint>, VisionError> {
    Ok(KeypointDetector::new(config.clone())?.detect(image))
}

/// Sorts by score (descending), then row, then column.
pub fn sort_strongest_first(keypoints: &mut [Keypoint]) {
    keypoints.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.y.total_cmp(&b.y)).then(a.x.total_cmp(&b.x)));
}

/// Greedy suppression over sorted candidates with a uniform grid of accepted keypoints.
fn suppress_within_radius(
    candidates: &[Candidate],
    harris: &HarrisResponse<'_>,
    config: &DetectorConfig,
    (width, height): (u32, u32),
    heads: &mut Vec<u32>,
    next: &mut Vec<u32>,
) -> Vec<Keypoint> {
    const NONE: u32 = u32::MAX;
    let radius = config.nms_radius;
    let cell = radius.max(1.0);
    let columns = (width as f32 / cell).ceil() as usize + 1;
    let rows = (height as f32 / cell).ceil() as usize + 1;
    heads.clear();
    heads.resize(columns * rows, NONE);
    next.clear();
    let mut kept: Vec<Keypoint> = Vec::with_capacity(config.max_keypoints.min(candidates.len()));
    for candidate in candidates {
        let keypoint = if config.subpixel {
            refine(harris, candidate)
        } else {
            Keypoint { x: candidate.x as f32 + 0.5, y: candidate.y as f32 + 0.5, score: candidate.response }
        };
        let cell_x = ((keypoint.x / cell) as usize).min(columns - 1);
        let cell_y = ((keypoint.y / cell) as usize).min(rows - 1);
        let mut too_close = false;
        'search: for ny in cell_y.saturating_sub(1)..=(cell_y + 1).min(rows - 1) {
            for nx in cell_x.saturating_sub(1)..=(cell_x + 1).min(columns - 1) {
                let mut index = heads[ny * columns + nx];
                while index != NONE {
                    if kept[index as usize].distance_to(&keypoint) < radius {
                        too_close = true;
                        break 'search;
                    }
                    index = next[index as usize];
                }
            }
        }
        if too_close {
            continue;
        }
        let slot = cell_y * columns + cell_x;
        next.push(heads[slot]);
        heads[slot] = kept.len() as u32;
        kept.push(keypoint);
        if kept.len() >= config.max_keypoints {
            break;
        }
    }
    kept
}

/// Climbs to a local maximum of the response, then fits parabolas in x and y.
fn refine(harris: &HarrisResponse<'_>, candidate: &Candidate) -> Keypoint {
    let (mut x, mut y) = (candidate.x as i64, candidate.y as i64);
    let mut best = candidate.response;
    for _ in 0..MAX_CLIMB_STEPS {
        let mut step = None;
        for (dx, dy) in NEIGHBOURS_8 {
            if let Some(response) = harris.at(x + dx, y + dy) {
                if response > best {
                    best = response;
                    step = Some((dx, dy));
                }
            }
        }
        match step {
            Some((dx, dy)) => {
                x += dx;
                y += dy;
            }
            None => break,
        }
    }
    let offset = |before: Option<f32>, after: Option<f32>| match (before, after) {
        (Some(a), Some(c)) => parabola_peak(a, best, c),
        _ => 0.0,
    };
    let dx = offset(harris.at(x - 1, y), harris.at(x + 1, y));
    let dy = offset(harris.at(x, y - 1), harris.at(x, y + 1));
    Keypoint { x: x as f32 + 0.5 + dx, y: y as f32 + 0.5 + dy, score: candidate.response }
}

/// Neighbour offsets in raster order (deterministic climbing).
const NEIGHBOURS_8: [(i64, i64); 8] = [(-1, -1), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)];

/// Abscissa of the vertex of the parabola through `(-1, a), (0, b), (1, c)`, clamped to ±0.5;
/// 0 when `b` is not a strict maximum of a concave fit.
fn parabola_peak(a: f32, b: f32, c: f32) -> f32 {
    let curvature = a - 2.0 * b + c;
    if curvature < 0.0 {
        (0.5 * (a - c) / curvature).clamp(-0.5, 0.5)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::parabola_peak;

    #[test]
    fn parabola_peak_finds_the_vertex() {
        // f(t) = -(t - 0.3)²: f(-1) = -1.69, f(0) = -0.09, f(1) = -0.49.
        assert!((parabola_peak(-1.69, -0.09, -0.49) - 0.3).abs() < 1e-5);
        assert_eq!(parabola_peak(1.0, 0.0, 1.0), 0.0);
    }
}

//! A steered BRIEF descriptor (the binary half of ORB): 256 intensity comparisons between pairs of
//! smoothed samples around the keypoint, the pair pattern rotated by the keypoint's
//! intensity-centroid orientation.
//!
//! Decisions:
//! - The pattern is drawn once per [`OrbExtractor`] from a ChaCha8 generator seeded with
//!   [`OrbConfig::seed`]: sample offsets are isotropic Gaussian with σ = (2·radius + 1) / 5
//!   (Calonder et al.'s "G II" pattern), redrawn until they fall in the disc that stays inside
//!   the patch after any rotation. The same seed always gives the same pattern (and descriptors).
//! - Each sample is the mean of a `(2·smoothing + 1)²` box (5×5 by default, via an integral
//!   image), the rotated offset rounded to the nearest pixel; bit `i` is set when sample `p_i` is
//!   darker than `q_i`.
//! - Orientation θ = atan2(m01, m10) over the disc of radius [`OrbConfig::patch_radius`] around
//!   the keypoint's pixel. Near the border the orientation replicates the image edge and sample
//!   boxes are shifted inside the image, so every keypoint gets a descriptor.

use super::{keypoint_pixel as pixel_of, BinaryDescriptor};
use crate::keypoints::Keypoint;
use crate::VisionError;
use image::GrayImage;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Settings of the steered BRIEF descriptor.
#[derive(Debug, Clone, PartialEq)]
pub struct OrbConfig {
    /// Radius of the patch (15 → 31×31, as ORB). Default 15.
    pub patch_radius: u32,
    /// Half side of the smoothing box of each sample (2 → 5×5). Default 2.
    pub smoothing: u32,
    /// Rotate the pattern by the intensity-centroid orientation. Default true.
    pub steered: bool,
    /// Seed of the sampling pattern. Default `0x0B1E_5EED`.
    pub seed: u64,
}

impl Default for OrbConfig {
    fn default() -> Self {
        OrbConfig { patch_radius: 15, smoothing: 2, steered: true, seed: 0x0B1E_5EED }
    }
}

/// Computes steered BRIEF descriptors with one fixed sampling pattern.
#[derive(Debug, Clone)]
pub struct OrbExtractor {
    config: OrbConfig,
    pattern: Vec<[(f32, f32); 2]>,
}

impl OrbExtractor {
    /// Draws the sampling pattern for `config`.
    pub fn new(config: OrbConfig) -> Result<Self, VisionError> {
        if config.patch_radius <= config.smoothing + 1 || config.patch_radius > 64 {
            return Err(VisionError::InvalidConfig(format!(
                "OrbConfig: patch_radius must exceed smoothing + 1 and be ≤ 64, got {config:?}"
            )));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        let sigma = (2 * config.patch_radius + 1) as f32 / 5.0;
        let limit = (config.patch_radius - config.smoothing) as f32 - 0.5;
        let mut sample = || loop {
            let (x, y) = gaussian_pair(&mut rng);
            let (x, y) = (x * sigma, y * sigma);
            if x.hypot(y) <= limit {
                return (x, y);
            }
        };
        let mut pattern = Vec::with_capacity(BinaryDescriptor::BITS);
        while pattern.len() < BinaryDescriptor::BITS {
            let (p, q) = (sample(), sample());
            if p.0.round() != q.0.round() || p.1.round() != q.1.round() {
                pattern.push([p, q]);
            }
        }
        Ok(OrbExtractor { config, pattern })
    }

    /// The configuration in use.
    pub fn config(&self) -> &OrbConfig {
        &self.config
    }

    /// The 256 sample pairs `[(px, py), (qx, qy)]`, unrotated, in pixels.
    pub fn pattern(&self) -> &[[(f32, f32); 2]] {
        &self.pattern
    }

    /// Intensity-centroid orientation (radians) of the patch around `keypoint` (0 for an empty
    /// image).
    pub fn orientation(&self, gray: &GrayImage, keypoint: &Keypoint) -> f32 {
        if gray.width() == 0 || gray.height() == 0 {
            return 0.0;
        }
        let (cx, cy) = pixel_of(keypoint);
        let radius = self.config.patch_radius as i64;
        let (mut m10, mut m01) = (0i64, 0i64);
        for dy in -radius..=radius {
            let half_width = ((radius * radius - dy * dy) as f64).sqrt() as i64;
            for dx in -half_width..=half_width {
                let value = clamped_pixel(gray, cx + dx, cy + dy) as i64;
                m10 += dx * value;
                m01 += dy * value;
            }
        }
        (m01 as f32).atan2(m10 as f32)
    }

    /// Descriptors of `keypoints` in `gray`, in the same order.
    ///
    /// An empty image gives all-zero descriptors.
    pub fn compute(&self, gray: &GrayImage, keypoints: &[Keypoint]) -> Vec<BinaryDescriptor> {
        if gray.width() == 0 || gray.height() == 0 {
            return vec![BinaryDescriptor([0; 32]); keypoints.len()];
        }
        let integral = IntegralImage::of(gray);
        let half = self.config.smoothing as i64;
        keypoints
            .iter()
            .map(|keypoint| {
                let angle = if self.config.steered { self.orientation(gray, keypoint) } else { 0.0 };
                let (sin, cos) = angle.sin_cos();
                let (cx, cy) = pixel_of(keypoint);
                let at = |(x, y): (f32, f32)| {
                    let rx = (cos * x - sin * y).round() as i64;
                    let ry = (sin * x + cos * y).round() as i64;
                    integral.box_sum(cx + rx, cy + ry, half)
                };
                let mut bits = [0u8; 32];
                for (i, [p, q]) in self.pattern.iter().enumerate() {
                    if at(*p) < at(*q) {
                        bits[i / 8] |= 1 << (i % 8);
                    }
                }
                BinaryDescriptor(bits)
            })
            .collect()
    }
}

/// Two independent standard normal samples (Box–Muller).
fn gaussian_pair(rng: &mut ChaCha8Rng) -> (f32, f32) {
    let u1: f32 = rng.random_range(f32::EPSILON..1.0);
    let u2: f32 = rng.random_range(0.0..1.0);
    let radius = (-2.0 * u1.ln()).sqrt();
    let angle = 2.0 * std::f32::consts::PI * u2;
    (radius * angle.cos(), radius * angle.sin())
}

fn clamped_pixel(gray: &GrayImage, x: i64, y: i64) -> u8 {
    let x = x.clamp(0, gray.width() as i64 - 1) as u32;
    let y = y.clamp(0, gray.height() as i64 - 1) as u32;
    gray.get_pixel(x, y).0[0]
}

/// Summed-area table with one row and column of zeros in front.
struct IntegralImage {
    width: usize,
    height: usize,
    sums: Vec<u32>,
}

impl IntegralImage {
    fn of(gray: &GrayImage) -> Self {
        let (width, height) = (gray.width() as usize, gray.height() as usize);
        let stride = width + 1;
        let mut sums = vec![0u32; stride * (height + 1)];
        for y in 0..height {
            let mut row_sum = 0u32;
            for x in 0..width {
                row_sum += gray.as_raw()[y * width + x] as u32;
                sums[(y + 1) * stride + x + 1] = sums[y * stride + x + 1].wrapping_add(row_sum);
            }
        }
        IntegralImage { width, height, sums }
    }

    /// Sum over the box of half side `half` centred at `(x, y)`, the box first shifted to lie
    /// inside the image.
    fn box_sum(&self, x: i64, y: i64, half: i64) -> u32 {
        let side = 2 * half + 1;
        if self.width == 0 || self.height == 0 {
            return 0;
        }
        let clamp_start = |c: i64, size: usize| (c - half).clamp(0, (size as i64 - side).max(0));
        let x0 = clamp_start(x, self.width) as usize;
        let y0 = clamp_start(y, self.height) as usize;
        let x1 = (x0 + side as usize).min(self.width);
        let y1 = (y0 + side as usize).min(self.height);
        let stride = self.width + 1;
        let at = |xx: usize, yy: usize| self.sums[yy * stride + xx];
        // Modular arithmetic: exact as long as one box sums to less than 2³².
        at(x1, y1).wrapping_add(at(x0, y0)).wrapping_sub(at(x0, y1)).wrapping_sub(at(x1, y0))
    }
}

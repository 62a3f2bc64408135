//! A SIFT-like 128-float descriptor at one fixed scale: 4×4 cells × 8 orientation bins of
//! Gaussian-weighted gradient, trilinear binning, L2-normalised, clipped at 0.2, renormalised.
//!
//! Decisions (there is no scale space: keypoints come from the single-scale corner detector):
//! - the cell side is [`SiftConfig::cell_size`] pixels (4 → a 16×16 window), the Gaussian weight
//!   has σ = 2 cells (half the window, as Lowe);
//! - with [`SiftConfig::rotation_invariant`] the grid is rotated to the dominant gradient
//!   orientation: peak of a 36-bin histogram (σ = 1.5 × cell_size / 3 pixels, radius 3σ),
//!   smoothed, with parabolic interpolation — one orientation per keypoint, no duplicates;
//! - gradients are central differences of the luma on a [0, 1] scale, the image edge replicated;
//! - a patch without any gradient gives the all-zero descriptor (not NaN).

use super::{keypoint_pixel as pixel_of, SiftDescriptor};
use crate::keypoints::Keypoint;
use crate::VisionError;
use image::GrayImage;
use std::f32::consts::PI;

/// Settings of the SIFT-like descriptor.
#[derive(Debug, Clone, PartialEq)]
pub struct SiftConfig {
    /// Side of one of the 4×4 cells in pixels. Default 4.
    pub cell_size: f32,
    /// Rotate the grid to the dominant gradient orientation. Default true.
    pub rotation_invariant: bool,
}

impl Default for SiftConfig {
    fn default() -> Self {
        SiftConfig { cell_size: 4.0, rotation_invariant: true }
    }
}

const CELLS: usize = 4;
const BINS: usize = 8;
const ORIENTATION_BINS: usize = 36;
const CLIP: f32 = 0.2;

/// SIFT-like descriptors of `keypoints` in `gray`, in the same order.
pub fn compute_sift(
    gray: &GrayImage,
    keypoints: &[Keypoint],
    config: &SiftConfig,
) -> Result<Vec<SiftDescriptor>, VisionError> {
    if !(config.cell_size.is_finite() && config.cell_size >= 1.0 && config.cell_size <= 32.0) {
        return Err(VisionError::InvalidConfig(format!(
            "SiftConfig::cell_size must be in [1, 32], got {}",
            config.cell_size
        )));
    }
    if gray.width() == 0 || gray.height() == 0 {
        return Ok(vec![SiftDescriptor([0.0; 128]); keypoints.len()]);
    }
    let image = GradientSampler::new(gray);
    Ok(keypoints
        .iter()
        .map(|keypoint| {
            let angle = if config.rotation_invariant {
                image.dominant_orientation(keypoint, config.cell_size / 3.0 * 1.5)
            } else {
                0.0
            };
            describe(&image, keypoint, angle, config.cell_size)
        })
        .collect())
}

/// Central-difference gradients with edge replication.
struct GradientSampler<'a> {
    gray: &'a GrayImage,
}

impl<'a> GradientSampler<'a> {
    fn new(gray: &'a GrayImage) -> Self {
        GradientSampler { gray }
    }

    fn value(&self, x: i64, y: i64) -> f32 {
        let x = x.clamp(0, self.gray.width() as i64 - 1) as u32;
        let y = y.clamp(0, self.gray.height() as i64 - 1) as u32;
        self.gray.get_pixel(x, y).0[0] as f32 / 255.0
    }

    /// `(magnitude, angle)` of the gradient at pixel `(x, y)`.
    fn gradient(&self, x: i64, y: i64) -> (f32, f32) {
        let gx = 0.5 * (self.value(x + 1, y) - self.value(x - 1, y));
        let gy = 0.5 * (self.value(x, y + 1) - self.value(x, y - 1));
        (gx.hypot(gy), gy.atan2(gx))
    }

    fn dominant_orientation(&self, keypoint: &Keypoint, sigma: f32) -> f32 {
        let mut histogram = [0.0f32; ORIENTATION_BINS];
        let radius = (3.0 * sigma).ceil() as i64;
        let (px, py) = pixel_of(keypoint);
        for dy in -radius..=radius {
            for dx in -radius..=radius {
                let (ox, oy) = offset(keypoint, px + dx, py + dy);
                let distance2 = ox * ox + oy * oy;
                if distance2 > (radius * radius) as f32 {
                    continue;
                }
                let (magnitude, angle) = self.gradient(px + dx, py + dy);
                let weight = (-distance2 / (2.0 * sigma * sigma)).exp();
                let bin =
                    (angle.rem_euclid(2.0 * PI) / (2.0 * PI) * ORIENTATION_BINS as f32) as usize % ORIENTATION_BINS;
                histogram[bin] += weight * magnitude;
            }
        }
        let smoothed: Vec<f32> = (0..ORIENTATION_BINS)
            .map(|i| {
                let at = |d: isize| histogram[(i as isize + d).rem_euclid(ORIENTATION_BINS as isize) as usize];
                0.25 * at(-1) + 0.5 * at(0) + 0.25 * at(1)
            })
            .collect();
        let mut peak = 0;
        for (i, &value) in smoothed.iter().enumerate() {
            if value > smoothed[peak] {
                peak = i;
            }
        }
        let before = smoothed[(peak + ORIENTATION_BINS - 1) % ORIENTATION_BINS];
        let after = smoothed[(peak + 1) % ORIENTATION_BINS];
        let curvature = before - 2.0 * smoothed[peak] + after;
        let shift = if curvature < 0.0 { 0.5 * (before - after) / curvature } else { 0.0 };
        (peak as f32 + 0.5 + shift) * 2.0 * PI / ORIENTATION_BINS as f32
    }
}

/// Offset of the centre of pixel `(x, y)` from the keypoint.
fn offset(keypoint: &Keypoint, x: i64, y: i64) -> (f32, f32) {
    let finite = |v: f32| if v.is_finite() { v } else { 0.0 };
    (x as f32 + 0.5 - finite(keypoint.x), y as f32 + 0.5 - finite(keypoint.y))
}

fn describe(image: &GradientSampler<'_>, keypoint: &Keypoint, angle: f32, cell: f32) -> SiftDescriptor {
    let mut histogram = [0.0f32; CELLS * CELLS * BINS];
    let (sin, cos) = angle.sin_cos();
    let half_width = CELLS as f32 / 2.0;
    // Reach of the rotated window, one extra cell for the bilinear spill.
    let radius = (cell * (half_width + 0.5) * std::f32::consts::SQRT_2).ceil() as i64;
    let sigma = half_width; // in cells
    let (px, py) = pixel_of(keypoint);
    for dy in -radius..=radius {
        for dx in -radius..=radius {
            let (ox, oy) = offset(keypoint, px + dx, py + dy);
            // Rotate into the keypoint frame, in cell units.
            let u = (cos * ox + sin * oy) / cell;
            let v = (-sin * ox + cos * oy) / cell;
            let (cu, cv) = (u + half_width - 0.5, v + half_width - 0.5);
            if cu <= -1.0 || cv <= -1.0 || cu >= CELLS as f32 || cv >= CELLS as f32 {
                continue;
            }
            let (magnitude, gradient_angle) = image.gradient(px + dx, py + dy);
            if magnitude == 0.0 {
                continue;
            }
            let weight = (-(u * u + v * v) / (2.0 * sigma * sigma)).exp() * magnitude;
            let relative = (gradient_angle - angle).rem_euclid(2.0 * PI);
            let ob = relative / (2.0 * PI) * BINS as f32;
            accumulate(&mut histogram, cu, cv, ob, weight);
        }
    }
    normalise_and_clip(&mut histogram);
    SiftDescriptor(histogram)
}

/// Trilinear spread of `weight` into the cell (cu, cv) / orientation (ob) bins.
fn accumulate(histogram: &mut [f32; 128], cu: f32, cv: f32, ob: f32, weight: f32) {
    let (u0, v0, o0) = (cu.floor(), cv.floor(), ob.floor());
    let (fu, fv, fo) = (cu - u0, cv - v0, ob - o0);
    for (du, wu) in [(0i64, 1.0 - fu), (1, fu)] {
        let column = u0 as i64 + du;
        if !(0..CELLS as i64).contains(&column) {
            continue;
        }
        for (dv, wv) in [(0i64, 1.0 - fv), (1, fv)] {
            let row = v0 as i64 + dv;
            if !(0..CELLS as i64).contains(&row) {
                continue;
            }
            for (d_o, wo) in [(0i64, 1.0 - fo), (1, fo)] {
                let bin = (o0 as i64 + d_o).rem_euclid(BINS as i64) as usize;
                let index = (row as usize * CELLS + column as usize) * BINS + bin;
                histogram[index] += weight * wu * wv * wo;
            }
        }
    }
}

fn normalise_and_clip(values: &mut [f32; 128]) {
    let norm = values.iter().map(|v| v * v).sum::<f32>().sqrt();
    if norm <= f32::MIN_POSITIVE {
        values.fill(0.0);
        return;
    }
    for value in values.iter_mut() {
        *value = (*value / norm).min(CLIP);
    }
    let norm = values.iter().map(|v| v * v).sum::<f32>().sqrt();
    if norm > f32::MIN_POSITIVE {
        values.iter_mut().for_each(|v| *v /= norm);
    }
}

#[cfg(test)]
mod tests {
    use super::normalise_and_clip;

    #[test]
    fn clipping_caps_dominant_bins_before_renormalising() {
        let mut values = [0.0f32; 128];
        values[0] = 3.0;
        values[1..4].fill(1.0);
        normalise_and_clip(&mut values);
        // [3, 1, 1, 1] / √12 = [0.87, 0.29, 0.29, 0.29] → clipped to 0.2 each → 0.5 each.
        for &v in &values[..4] {
            assert!((v - 0.5).abs() < 1e-6);
        }
        assert!(values[4..].iter().all(|&v| v == 0.0));
    }
}

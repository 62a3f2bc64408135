//! Harris corner response evaluated at single pixels (only where FAST fired).
//!
//! `R = det(M) − k · trace(M)²` with `M` the Gaussian-weighted mean of
//! `[gx², gx·gy; gx·gy, gy²]` over a square window, summed over the channels given (one grey
//! image, or the colour detector's three: Di Zenzo's structure tensor of a multi-channel
//! image), gradients being Sobel scaled to per-pixel
//! derivatives of a [0, 1] intensity ([`SOBEL_TO_UNIT_DERIVATIVE`]), so scores are comparable
//! across images and window sizes: an ideal black/white right-angle corner scores ≈ 5e-3.
//!
//! Why Gaussian and not ORB's uniform 7×7 box: the box response of a right-angle corner peaks
//! ≈ 3 px *inside* the corner (the window must hold both edges whole); a Gaussian with σ = 1 px
//! peaks ≈ 0.7 px inside along the diagonal (1 px away), which the sub-pixel refinement finds. The weights are
//! applied to the gradients as `w[dx]·w[dy]` (separable).

use crate::gray::{Gradients, SOBEL_TO_UNIT_DERIVATIVE};

/// Evaluates Harris responses on one gradient image, or on the summed structure tensor of
/// several of the same size.
#[derive(Debug, Clone)]
pub struct HarrisResponse<'a> {
    channels: &'a [Gradients],
    width: usize,
    height: usize,
    half_window: usize,
    k: f32,
    /// 1-D Gaussian weights `w[|d|]` for offsets `d ∈ [−half_window, half_window]`, summing to 1
    /// over the window (so the 2-D weights `w[dx]·w[dy]` sum to 1 too).
    weights: Vec<f32>,
}

impl<'a> HarrisResponse<'a> {
    /// A response over `(2·half_window + 1)²` windows, Gaussian-weighted with `sigma` pixels,
    /// with sensitivity `k` (typically 0.04).
    pub fn new(gradients: &'a Gradients, half_window: usize, sigma: f32, k: f32) -> Self {
        Self::over_channels(std::slice::from_ref(gradients), half_window, sigma, k)
    }

    /// The same response on the structure tensor summed over `channels`, all of one size (if
    /// their sizes differ, only the first channel is used).
    pub fn over_channels(channels: &'a [Gradients], half_window: usize, sigma: f32, k: f32) -> Self {
        let (width, height) = channels.first().map_or((0, 0), |g| (g.width, g.height));
        let sigma = sigma.max(0.1);
        let raw: Vec<f32> = (0..=half_window).map(|d| (-((d * d) as f32) / (2.0 * sigma * sigma)).exp()).collect();
        let total: f32 = (0..=2 * half_window).map(|i| raw[i.abs_diff(half_window)]).sum();
        let weights = raw.iter().map(|w| w / total).collect();
        let channels = match channels.iter().all(|g| g.width == width && g.height == height) {
            true => channels,
            false => &channels[..1],
        };
        HarrisResponse { channels, width, height, half_window, k, weights }
    }

    /// Whether the window around `(x, y)` lies inside the area with valid gradients.
    #[inline]
    pub fn is_valid(&self, x: i64, y: i64) -> bool {
        let margin = self.half_window as i64 + 1;
        x >= margin && y >= margin && x < self.width as i64 - margin && y < self.height as i64 - margin
    }

    /// The response at pixel `(x, y)`, or `None` if the window leaves the valid area.
    pub fn at(&self, x: i64, y: i64) -> Option<f32> {
        if !self.is_valid(x, y) {
            return None;
        }
        let width = self.width;
        let r = self.half_window;
        let (x, y) = (x as usize, y as usize);
        let (mut mxx, mut myy, mut mxy) = (0.0f32, 0.0f32, 0.0f32);
        for gradients in self.channels {
            for (row_offset, row) in (y - r..=y + r).enumerate() {
                let start = row * width + x - r;
                let gx = &gradients.gx[start..start + 2 * r + 1];
                let gy = &gradients.gy[start..start + 2 * r + 1];
                let (mut row_xx, mut row_yy, mut row_xy) = (0.0f32, 0.0f32, 0.0f32);
                for (column, (&a, &b)) in gx.iter().zip(gy).enumerate() {
                    let w = self.weights[column.abs_diff(r)];
                    let (a, b) = (a as f32, b as f32);
                    row_xx += w * a * a;
                    row_yy += w * b * b;
                    row_xy += w * a * b;
                }
                let w = self.weights[row_offset.abs_diff(r)];
                mxx += w * row_xx;
                myy += w * row_yy;
                mxy += w * row_xy;
            }
        }
        let unit = SOBEL_TO_UNIT_DERIVATIVE * SOBEL_TO_UNIT_DERIVATIVE;
        let (mxx, myy, mxy) = (mxx * unit, myy * unit, mxy * unit);
        let trace = mxx + myy;
        Some(mxx * myy - mxy * mxy - self.k * trace * trace)
    }
}

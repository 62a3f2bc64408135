//! Image patches around keypoints, as one tensor-ready `[N, 3, S, S]` buffer of `f32`.
//!
//! Decisions:
//! - Nearest-pixel crop, no interpolation: the patch of a keypoint at `(x, y)` covers columns
//!   `floor(x) − S/2 … floor(x) − S/2 + S − 1` (likewise rows), so the keypoint's pixel sits at
//!   patch index `(S/2, S/2)` (for odd S the exact centre; for even S the lower-right of the four
//!   central pixels). Sub-pixel offsets are ignored: the patch encoder does not need them.
//! - Values are `(v / 255 − mean[c]) / std[c]` per channel (ImageNet mean/std by default).
//! - Optionally ([`PatchConfig::centre`], off by default) each patch's per-channel mean over its
//!   in-image pixels is subtracted, so the encoder sees colours relative to the patch's own
//!   average (a part on a wooden or a marble table differs less). Measured in session 8,
//!   Insertion p2p (weights seed 0) learned with it generalises worse (`vgs-learn` docs),
//!   hence off. vgs-learn refuses to train centred patches with its colour augmentation or
//!   surface randomisation, which read patch values back as colours.
//! - Optionally ([`PatchConfig::standardise`], off in this crate's default) each channel is
//!   also divided by its standard deviation over the in-image pixels plus
//!   [`STANDARDISE_FLOOR`] (local contrast normalisation). vgs-learn's front end turns it on
//!   by default since session 9 for kernels without a line role: together with its credit-fit
//!   term it raised the new target
//!   poses of Insertion p2p and Rim over four weights seeds; alone it did not, and it did not
//!   help a new table (with labels it even lowered Insertion's background videos, `vgs-learn`
//!   docs). The same refusal applies.
//! - Pixels outside the image are **0 in the output** (after normalisation), i.e. "no signal" to
//!   the encoder, like a convolution's zero padding — not black, which would read as a dark
//!   object along the image border.
//! - Layout: channel-major per patch (`[n][c][row][column]`), patches in keypoint order, one
//!   contiguous `Vec<f32>` owned by [`PatchBatch`]; [`PatchExtractor::extract_into`] reuses it.

use crate::keypoints::Keypoint;
use crate::VisionError;
use image::RgbImage;
use serde::{Deserialize, Serialize};

/// ImageNet per-channel mean (RGB, on a [0, 1] scale).
pub const IMAGENET_MEAN: [f32; 3] = [0.485, 0.456, 0.406];
/// ImageNet per-channel standard deviation (RGB, on a [0, 1] scale).
pub const IMAGENET_STD: [f32; 3] = [0.229, 0.224, 0.225];

/// Patch size and normalisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PatchConfig {
    /// Side `S` of the square patch in pixels. Default 32.
    pub size: usize,
    /// Per-channel mean subtracted from `v / 255`. Default [`IMAGENET_MEAN`].
    pub mean: [f32; 3],
    /// Per-channel standard deviation dividing `v / 255 − mean`. Default [`IMAGENET_STD`].
    pub std: [f32; 3],
    /// Subtract each patch's own per-channel mean (over its pixels inside the image) after the
    /// normalisation ([`PatchConfig::standardise`] does it too). Default false.
    pub centre: bool,
    /// Standardise each patch per channel over its pixels inside the image: subtract the
    /// mean (as [`PatchConfig::centre`]) and divide by the standard deviation plus
    /// [`STANDARDISE_FLOOR`] (local contrast normalisation). Implies centring. Default false.
    pub standardise: bool,
}

/// Added to a patch channel's standard deviation before dividing by it
/// ([`PatchConfig::standardise`]), in normalised units: a flat patch (a bare table) is not
/// blown up to unit contrast.
pub const STANDARDISE_FLOOR: f32 = 0.1;

impl Default for PatchConfig {
    fn default() -> Self {
        PatchConfig { size: 32, mean: IMAGENET_MEAN, std: IMAGENET_STD, centre: false, standardise: false }
    }
}

impl PatchConfig {
    /// Checks that the size is positive and the standard deviations are positive and finite.
    pub fn validate(&self) -> Result<(), VisionError> {
        if self.size == 0 || self.size > 1024 {
            return Err(VisionError::InvalidConfig(format!(
                "PatchConfig::size must be in 1..=1024, got {}",
                self.size
            )));
        }
        let finite = self.mean.iter().chain(&self.std).all(|v| v.is_finite());
        if !finite || self.std.iter().any(|&s| s <= 0.0) {
            return Err(VisionError::InvalidConfig("PatchConfig::mean must be finite and std positive".into()));
        }
        Ok(())
    }
}

/// A batch of patches: `count × 3 × size × size` floats, channel-major.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PatchBatch {
    /// The values, `[n][channel][row][column]`.
    pub data: Vec<f32>,
    /// Number of patches `N`.
    pub count: usize,
    /// Side `S` of each patch.
    pub size: usize,
}

impl PatchBatch {
    /// Number of colour channels (always 3, RGB).
    pub const CHANNELS: usize = 3;

    /// The tensor shape `[N, 3, S, S]`.
    pub fn shape(&self) -> [usize; 4] {
        [self.count, Self::CHANNELS, self.size, self.size]
    }

    /// Floats per patch, `3·S·S`.
    pub fn patch_len(&self) -> usize {
        Self::CHANNELS * self.size * self.size
    }

    /// The values of patch `n` (`None` past the end).
    pub fn patch(&self, n: usize) -> Option<&[f32]> {
        let len = self.patch_len();
        self.data.get(n * len..(n + 1) * len)
    }

    /// The value at `(n, channel, row, column)` (`None` out of range).
    pub fn get(&self, n: usize, channel: usize, row: usize, column: usize) -> Option<f32> {
        if n >= self.count || channel >= Self::CHANNELS || row >= self.size || column >= self.size {
            return None;
        }
        let index = ((n * Self::CHANNELS + channel) * self.size + row) * self.size + column;
        self.data.get(index).copied()
    }
}

/// Cuts normalised patches out of frames.
#[derive(Debug, Clone)]
pub struct PatchExtractor {
    config: PatchConfig,
    /// `lut[c][v] = (v / 255 − mean[c]) / std[c]`.
    lut: [[f32; 256]; 3],
}

impl PatchExtractor {
    /// An extractor for the given configuration (validated).
    pub fn new(config: PatchConfig) -> Result<Self, VisionError> {
        config.validate()?;
        let mut lut = [[0.0f32; 256]; 3];
        for (channel, table) in lut.iter_mut().enumerate() {
            for (value, entry) in table.iter_mut().enumerate() {
                *entry = (value as f32 / 255.0 - config.mean[channel]) / config.std[channel];
            }
        }
        Ok(PatchExtractor { config, lut })
    }

    /// The configuration in use.
    pub fn config(&self) -> &PatchConfig {
        &self.config
    }

    /// Patches for `keypoints` in a new batch.
    pub fn extract(&self, image: &RgbImage, keypoints: &[Keypoint]) -> PatchBatch {
        let mut batch = PatchBatch::default();
        self.extract_into(image, keypoints, &mut batch);
        batch
    }

    /// Patches for `keypoints`, written into `batch` (its buffer is reused).
    pub fn extract_into(&self, image: &RgbImage, keypoints: &[Keypoint], batch: &mut PatchBatch) {
        let size = self.config.size;
        batch.count = keypoints.len();
        batch.size = size;
        batch.data.clear();
        batch.data.resize(keypoints.len() * 3 * size * size, 0.0);
        let (width, height) = (image.width() as i64, image.height() as i64);
        let pixels = image.as_raw();
        let plane = size * size;
        for (keypoint, patch) in keypoints.iter().zip(batch.data.chunks_exact_mut(3 * plane)) {
            let Some((left, top)) = patch_origin(keypoint, size) else {
                continue; // stays all zero, like a patch entirely outside the image
            };
            // Columns of the patch that fall inside the image.
            let first_column = (-left).clamp(0, size as i64) as usize;
            let end_column = (width - left).clamp(0, size as i64) as usize;
            if first_column >= end_column {
                continue;
            }
            for row in 0..size {
                let image_row = top + row as i64;
                if image_row < 0 || image_row >= height {
                    continue;
                }
                let row_start = (image_row * width + left + first_column as i64) as usize * 3;
                let source = &pixels[row_start..row_start + (end_column - first_column) * 3];
                let (red, rest) = patch.split_at_mut(plane);
                let (green, blue) = rest.split_at_mut(plane);
                let offset = row * size;
                let columns = offset + first_column..offset + end_column;
                let destination =
                    red[columns.clone()].iter_mut().zip(&mut green[columns.clone()]).zip(&mut blue[columns]);
                for (((r, g), b), px) in destination.zip(source.chunks_exact(3)) {
                    *r = self.lut[0][px[0] as usize];
                    *g = self.lut[1][px[1] as usize];
                    *b = self.lut[2][px[2] as usize];
                }
            }
            if self.config.centre || self.config.standardise {
                let first_row = (-top).clamp(0, size as i64) as usize;
                let end_row = (height - top).clamp(0, size as i64) as usize;
                let scale = self.config.standardise;
                centre_channels(patch, size, first_row..end_row, first_column..end_column, scale);
            }
        }
    }
}

/// The image column and row of the top-left pixel of the `size × size` patch cropped around
/// `keypoint` (`floor(x) − size/2`, `floor(y) − size/2`; it may lie outside the image), or
/// `None` for a position that is not finite or beyond ±1e7 (such a patch stays all zero).
pub fn patch_origin(keypoint: &Keypoint, size: usize) -> Option<(i64, i64)> {
    let inside_range = |v: f32| v.is_finite() && v.abs() < 1.0e7;
    if !inside_range(keypoint.x) || !inside_range(keypoint.y) {
        return None;
    }
    let half = (size / 2) as i64;
    Some((keypoint.x.floor() as i64 - half, keypoint.y.floor() as i64 - half))
}

/// Subtracts, per channel, the mean over `rows × columns` of one `[3][size][size]` patch from
/// those pixels, and with `scale` divides them by their standard deviation plus
/// [`STANDARDISE_FLOOR`] (the others, outside the image, stay 0).
fn centre_channels(
    patch: &mut [f32],
    size: usize,
    rows: std::ops::Range<usize>,
    columns: std::ops::Range<usize>,
    scale: bool,
) {
    let count = rows.len() * columns.len();
    if count == 0 {
        return;
    }
    for channel in patch.chunks_exact_mut(size * size) {
        let inside = |row: usize| row * size + columns.start..row * size + columns.end;
        let sum: f32 = rows.clone().map(|row| channel[inside(row)].iter().sum::<f32>()).sum();
        let mean = sum / count as f32;
        let factor = if scale {
            // One pass over the squares; values are a few normalised units, so `E[v²] − mean²`
            // loses nothing that matters at f32 (clamped at 0 against rounding).
            let squares: f32 = rows.clone().map(|row| channel[inside(row)].iter().map(|v| v * v).sum::<f32>()).sum();
            let variance = (squares / count as f32 - mean * mean).max(0.0);
            1.0 / (variance.sqrt() + STANDARDISE_FLOOR)
        } else {
            1.0
        };
        for row in rows.clone() {
            channel[inside(row)].iter_mut().for_each(|v| *v = (*v - mean) * factor);
        }
    }
}

/// Patches with a one-off extractor.
pub fn extract_patches(
    image: &RgbImage,
    keypoints: &[Keypoint],
    config: &PatchConfig,
) -> Result<PatchBatch, VisionError> {
    Ok(PatchExtractor::new(config.clone())?.extract(image, keypoints))
}

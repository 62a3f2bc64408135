//! The patch encoder without candle: per chunk of patches, each 3×3 stride-2 convolution is
//! one im2col copy into a reused buffer and one matrix product; bias and ReLU are applied in
//! place; then average pool, projection and layer norm. Same arithmetic as
//! [`crate::encoder::PatchEncoder`], in another summation order.

use std::collections::BTreeMap;

use candle_core::Var;

use super::ops::{matmul, normalise};
use super::read;
use crate::config::ModelConfig;
use crate::error::Result;

/// Patches per chunk: the first layer's columns of 16 patches of 32×32 (≈ 110 k floats) stay
/// in the L2 cache.
const CHUNK: usize = 16;

/// One convolution's weights as a `[9·in, out]` matrix, rows in `(ky, kx, c)` order.
#[derive(Debug, Clone)]
struct Conv {
    input: usize,
    output: usize,
    weight: Vec<f32>,
    bias: Vec<f32>,
}

/// The encoder's weights in plain vectors.
#[derive(Debug, Clone)]
pub(crate) struct Encoder {
    patch_size: usize,
    convs: Vec<Conv>,
    /// `[c_L, h]` (the transposed projection).
    projection: Vec<f32>,
    projection_bias: Vec<f32>,
    norm_weight: Vec<f32>,
    norm_bias: Vec<f32>,
    hidden: usize,
}

impl Encoder {
    /// Reads `encoder.*` from `vars`.
    pub(crate) fn new(vars: &BTreeMap<String, Var>, config: &ModelConfig) -> Result<Self> {
        let mut convs = Vec::with_capacity(config.conv_channels.len());
        let mut input = 3;
        for (i, &output) in config.conv_channels.iter().enumerate() {
            let torch = read(vars, &format!("encoder.conv{i}.weight"), &[output, input, 3, 3])?;
            // [out, in, ky, kx] → [(ky, kx, in), out]
            let mut weight = vec![0.0; 9 * input * output];
            for o in 0..output {
                for c in 0..input {
                    for tap in 0..9 {
                        weight[(tap * input + c) * output + o] = torch[(o * input + c) * 9 + tap];
                    }
                }
            }
            let bias = read(vars, &format!("encoder.conv{i}.bias"), &[output])?;
            convs.push(Conv { input, output, weight, bias });
            input = output;
        }
        let h = config.hidden;
        let torch = read(vars, "encoder.proj.weight", &[h, input])?;
        let projection = transpose(&torch, h, input);
        Ok(Self {
            patch_size: config.patch_size,
            convs,
            projection,
            projection_bias: read(vars, "encoder.proj.bias", &[h])?,
            norm_weight: read(vars, "encoder.norm.weight", &[h])?,
            norm_bias: read(vars, "encoder.norm.bias", &[h])?,
            hidden: h,
        })
    }

    /// `[count][3][S][S]` patches (length already checked) → `[count, h]` embeddings.
    pub(crate) fn forward(&self, patches: &[f32], count: usize) -> Vec<f32> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above), the only requirement of a
            // `target_feature` function; `forward_wide` is `forward_impl` compiled with it.
            return unsafe { self.forward_wide(patches, count) };
        }
        self.forward_impl(patches, count)
    }

    /// [`Encoder::forward`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn forward_wide(&self, patches: &[f32], count: usize) -> Vec<f32> {
        self.forward_impl(patches, count)
    }

    /// The body of [`Encoder::forward`], inlined into each instruction-set variant.
    #[inline(always)]
    fn forward_impl(&self, patches: &[f32], count: usize) -> Vec<f32> {
        let s = self.patch_size;
        let h = self.hidden;
        let last = self.convs.last().map_or(3, |c| c.output);
        let mut out = vec![0.0; count * h];
        let (mut padded, mut columns, mut activations) = (Vec::new(), Vec::new(), Vec::new());
        let mut pooled = vec![0.0; CHUNK * last];
        for start in (0..count).step_by(CHUNK) {
            let p = CHUNK.min(count - start);
            // Channel-first patches → zero-padded channels-last images `[p, s + 2, s + 2, 3]`.
            pad_channel_first(&patches[start * 3 * s * s..(start + p) * 3 * s * s], p, s, &mut padded);
            let mut side = s;
            for (l, conv) in self.convs.iter().enumerate() {
                if l > 0 {
                    pad_channel_last(&activations, p, side, conv.input, &mut padded);
                }
                let o = side.div_ceil(2);
                let rows = p * o * o;
                im2col(&padded, p, side, conv.input, &mut columns);
                activations.resize(rows * conv.output, 0.0);
                let k = 9 * conv.input;
                matmul(
                    rows,
                    k,
                    conv.output,
                    &columns,
                    k,
                    &conv.weight,
                    conv.output,
                    &mut activations,
                    conv.output,
                    false,
                );
                for row in activations.chunks_exact_mut(conv.output) {
                    for (v, &bias) in row.iter_mut().zip(&conv.bias) {
                        *v = (*v + bias).max(0.0);
                    }
                }
                side = o;
            }
            // Average pool (channels-last `[p, side², c]`); `config.validate()` guarantees at
            // least one convolution, so `activations` holds the last layer's output.
            let pixels = side * side;
            let pooled = &mut pooled[..p * last];
            pooled.fill(0.0);
            for (q, patch) in activations.chunks_exact(pixels * last).enumerate() {
                let target = &mut pooled[q * last..(q + 1) * last];
                for pixel in patch.chunks_exact(last) {
                    for (t, &v) in target.iter_mut().zip(pixel) {
                        *t += v;
                    }
                }
            }
            let scale = 1.0 / pixels as f32;
            pooled.iter_mut().for_each(|v| *v *= scale);
            let rows = &mut out[start * h..(start + p) * h];
            for row in rows.chunks_exact_mut(h) {
                row.copy_from_slice(&self.projection_bias);
            }
            matmul(p, last, h, pooled, last, &self.projection, h, rows, h, true);
            for row in rows.chunks_exact_mut(h) {
                normalise(row);
                for ((v, &g), &bias) in row.iter_mut().zip(&self.norm_weight).zip(&self.norm_bias) {
                    *v = *v * g + bias;
                }
            }
        }
        out
    }
}

/// `[p][3][s][s]` → zero-padded channels-last `[p][s + 2][s + 2][3]`.
#[inline(always)]
fn pad_channel_first(input: &[f32], p: usize, s: usize, padded: &mut Vec<f32>) {
    let side = s + 2;
    padded.clear();
    padded.resize(p * side * side * 3, 0.0);
    for (image, target) in input.chunks_exact(3 * s * s).zip(padded.chunks_exact_mut(side * side * 3)) {
        for (c, plane) in image.chunks_exact(s * s).enumerate() {
            for (y, row) in plane.chunks_exact(s).enumerate() {
                let line = &mut target[((y + 1) * side + 1) * 3..][..3 * s];
                for (x, &v) in row.iter().enumerate() {
                    line[3 * x + c] = v;
                }
            }
        }
    }
}

/// Channels-last `[p][s][s][c]` → zero-padded `[p][s + 2][s + 2][c]`.
#[inline(always)]
fn pad_channel_last(input: &[f32], p: usize, s: usize, c: usize, padded: &mut Vec<f32>) {
    let side = s + 2;
    padded.clear();
    padded.resize(p * side * side * c, 0.0);
    for (image, target) in input.chunks_exact(s * s * c).zip(padded.chunks_exact_mut(side * side * c)) {
        for (y, row) in image.chunks_exact(s * c).enumerate() {
            target[((y + 1) * side + 1) * c..][..s * c].copy_from_slice(row);
        }
    }
}

/// im2col for a 3×3, stride-2 convolution of zero-padded channels-last images
/// `[p][side + 2][side + 2][c]`: `columns` becomes `[p·o·o, 9·c]` (`o = ⌈side/2⌉`), row
/// `(patch, oy, ox)`, column `(ky, kx, c)`. Each kernel row is one contiguous copy of `3c`
/// values.
#[inline(always)]
fn im2col(padded: &[f32], p: usize, side: usize, c: usize, columns: &mut Vec<f32>) {
    let (o, wide) = (side.div_ceil(2), side + 2);
    let width = 9 * c;
    columns.resize(p * o * o * width, 0.0);
    let mut rows = columns.chunks_exact_mut(width);
    for image in padded.chunks_exact(wide * wide * c).take(p) {
        for oy in 0..o {
            for ox in 0..o {
                let Some(row) = rows.next() else { return };
                for ky in 0..3 {
                    let from = ((2 * oy + ky) * wide + 2 * ox) * c;
                    row[ky * 3 * c..][..3 * c].copy_from_slice(&image[from..from + 3 * c]);
                }
            }
        }
    }
}

/// `[rows, cols]` → `[cols, rows]`.
pub(crate) fn transpose(m: &[f32], rows: usize, cols: usize) -> Vec<f32> {
    let mut t = vec![0.0; rows * cols];
    for r in 0..rows {
        for c in 0..cols {
            t[c * rows + r] = m[r * cols + c];
        }
    }
    t
}

//! The building blocks, as plain structs with `forward` methods: [`Linear`], [`LayerNorm`],
//! [`Conv3x3`], [`GruCell`] and the leaky ReLU. Layer norm is written with elementary ops so
//! that it back-propagates on every device.

use candle_core::{Tensor, D};

use crate::error::Result;
use crate::params::{Init, ParamStore};

/// Whether a forward pass must be differentiable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mode {
    /// Every op back-propagates (training).
    #[default]
    Train,
    /// No gradient is needed: fused kernels where candle has them (inference).
    Inference,
}

/// Slope of the leaky ReLU used by messages and readout (ALGORITHM.md §3.4).
pub const LEAKY_SLOPE: f64 = 0.2;

/// `max(x, 0.2·x)`: the leaky ReLU with slope 0.2 (valid because the slope is below 1).
pub fn leaky_relu(x: &Tensor) -> Result<Tensor> {
    Ok(x.maximum(&(x * LEAKY_SLOPE)?)?)
}

/// `y = x·Wᵀ + c`; tensors `NAME.weight` `[out, in]`, `NAME.bias` `[out]`.
#[derive(Debug, Clone)]
pub struct Linear {
    weight_t: Tensor,
    bias: Tensor,
}

impl Linear {
    /// Registers `NAME.weight` and `NAME.bias` (uniform `±1/√in`, PyTorch's default).
    pub fn new(store: &mut ParamStore, name: &str, input: usize, output: usize) -> Result<Self> {
        let bound = 1.0 / (input as f32).sqrt();
        let weight = store.add(&format!("{name}.weight"), &[output, input], Init::Uniform(bound))?;
        let bias = store.add(&format!("{name}.bias"), &[output], Init::Uniform(bound))?;
        Ok(Self { weight_t: weight.t()?, bias })
    }

    /// Applies the layer to `[rows, in]`.
    pub fn forward(&self, x: &Tensor) -> Result<Tensor> {
        crate::bias::add_bias(&x.matmul(&self.weight_t)?, &self.bias)
    }
}

/// Layer normalisation over the last dimension, `ε = 1e-5`; tensors `NAME.weight`,
/// `NAME.bias` `[size]` (initialised to 1 and 0).
#[derive(Debug, Clone)]
pub struct LayerNorm {
    weight: Tensor,
    bias: Tensor,
}

impl LayerNorm {
    /// Registers the affine parameters.
    pub fn new(store: &mut ParamStore, name: &str, size: usize) -> Result<Self> {
        let weight = store.add(&format!("{name}.weight"), &[size], Init::Const(1.0))?;
        let bias = store.add(&format!("{name}.bias"), &[size], Init::Const(0.0))?;
        Ok(Self { weight, bias })
    }

    /// Normalises every row of `x` (any rank; the last dimension is normalised). In
    /// [`Mode::Inference`] candle's fused kernel is used (it has no backward pass; same values
    /// to rounding).
    pub fn forward_mode(&self, x: &Tensor, mode: Mode) -> Result<Tensor> {
        match mode {
            Mode::Inference => Ok(candle_nn::ops::layer_norm(&x.contiguous()?, &self.weight, &self.bias, 1e-5)?),
            Mode::Train => self.forward(x),
        }
    }

    /// Normalises every row of `x` with elementary, differentiable ops.
    pub fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let mean = x.mean_keepdim(D::Minus1)?;
        let centred = x.broadcast_sub(&mean)?;
        let variance = centred.sqr()?.mean_keepdim(D::Minus1)?;
        let normed = centred.broadcast_div(&(variance + 1e-5)?.sqrt()?)?;
        match normed.rank() {
            2 => crate::bias::scale_shift(&normed, &self.weight, &self.bias),
            _ => Ok(normed.broadcast_mul(&self.weight)?.broadcast_add(&self.bias)?),
        }
    }
}

/// A 3×3 convolution with stride 2 and padding 1, then ReLU, on **channels-last** images
/// `[B, H, W, C]`; tensors `NAME.weight` `[out, in, 3, 3]` (PyTorch layout), `NAME.bias`
/// `[out]`.
///
/// Computed as one gather (im2col with a precomputed index) and one matrix product: on the
/// CPU this is several times faster than candle's `conv2d`, and far faster backwards (the
/// gather's gradient is a scatter-add, candle's `conv2d` gradient a naive transposed
/// convolution).
#[derive(Debug, Clone)]
pub struct Conv3x3 {
    /// `[out, in, 3, 3]`, sharing storage with the variable. The `[9·in, out]` matrix is
    /// rearranged from it on every forward pass: a rearranged *copy* kept here would not see
    /// later changes of the variable (training steps, loaded weights).
    weight: Tensor,
    bias: Tensor,
    input: usize,
    output: usize,
}

impl Conv3x3 {
    /// Registers the kernel and bias (uniform `±1/√(9·in)`).
    pub fn new(store: &mut ParamStore, name: &str, input: usize, output: usize) -> Result<Self> {
        let bound = 1.0 / ((9 * input) as f32).sqrt();
        let weight = store.add(&format!("{name}.weight"), &[output, input, 3, 3], Init::Uniform(bound))?;
        let bias = store.add(&format!("{name}.bias"), &[output], Init::Uniform(bound))?;
        Ok(Self { weight, bias, input, output })
    }

    /// Output side for an input side (`⌈side / 2⌉`).
    pub fn output_side(side: usize) -> usize {
        side.div_ceil(2)
    }

    /// The im2col index of a `side × side` input: for every output pixel `(oy, ox)` and
    /// kernel tap `(ky, kx)`, the pixel of the zero-padded, flattened input `[(side + 2)², C]`
    /// whose `C` channels the tap reads.
    ///
    /// Pixels, not single values (session 16): candle's `index_select` then copies `C`
    /// values per index instead of one, and its scatter-add backward adds into every
    /// element in the same order as with one index per value, so the gradients are the
    /// same to the bit (the trained Sorting model is the same file).
    pub fn gather_index(&self, side: usize, device: &candle_core::Device) -> Result<Tensor> {
        let (padded, out) = (side + 2, Self::output_side(side));
        let mut index = Vec::with_capacity(out * out * 9);
        for oy in 0..out {
            for ox in 0..out {
                for ky in 0..3 {
                    for kx in 0..3 {
                        index.push(((2 * oy + ky) * padded + 2 * ox + kx) as u32);
                    }
                }
            }
        }
        let len = index.len();
        Ok(Tensor::from_vec(index, len, device)?)
    }

    /// `[B, side, side, in]` → `[B, ⌈side/2⌉, ⌈side/2⌉, out]`, ReLU applied; `index` from
    /// [`Conv3x3::gather_index`] for this side.
    pub fn forward(&self, x: &Tensor, index: &Tensor) -> Result<Tensor> {
        let (b, side, _, c) = x.dims4()?;
        let out = Self::output_side(side);
        let padded = x.pad_with_zeros(1, 1, 1)?.pad_with_zeros(2, 1, 1)?;
        let pixels = padded.reshape((b, (side + 2) * (side + 2), c))?;
        let columns = pixels.index_select(index, 1)?.reshape((b * out * out, 9 * c))?;
        // [out, in, ky, kx] → [ky, kx, in, out] → [9·in, out], rows ordered (ky, kx, c)
        let weight_cols = self.weight.permute((2, 3, 1, 0))?.reshape((9 * self.input, self.output))?;
        let y = crate::bias::add_bias(&columns.matmul(&weight_cols)?, &self.bias)?.relu()?;
        Ok(y.reshape((b, out, out, self.output))?)
    }
}

/// A GRU cell in PyTorch's convention (ALGORITHM.md §3.4); tensors `NAME.weight_ih`
/// `[3h, in]`, `NAME.weight_hh` `[3h, h]`, `NAME.bias_ih`, `NAME.bias_hh` `[3h]`, gate blocks in
/// the order reset, update, new.
#[derive(Debug, Clone)]
pub struct GruCell {
    input: Linear,
    hidden: Linear,
    size: usize,
}

impl GruCell {
    /// Registers the four tensors (uniform `±1/√h`, as PyTorch).
    pub fn new(store: &mut ParamStore, name: &str, input: usize, hidden: usize) -> Result<Self> {
        let bound = 1.0 / (hidden as f32).sqrt();
        let mut linear = |suffix: &str, fan: usize| -> Result<Linear> {
            let weight = store.add(&format!("{name}.weight_{suffix}"), &[3 * hidden, fan], Init::Uniform(bound))?;
            let bias = store.add(&format!("{name}.bias_{suffix}"), &[3 * hidden], Init::Uniform(bound))?;
            Ok(Linear { weight_t: weight.t()?, bias })
        };
        let input_map = linear("ih", input)?;
        let hidden_map = linear("hh", hidden)?;
        Ok(Self { input: input_map, hidden: hidden_map, size: hidden })
    }

    /// `h' = (1 − z)⊙n + z⊙h` for inputs `x` `[rows, in]` and states `h` `[rows, h]`.
    pub fn forward(&self, x: &Tensor, h: &Tensor) -> Result<Tensor> {
        let gi = self.input.forward(x)?;
        let gh = self.hidden.forward(h)?;
        let n = self.size;
        let gates = candle_nn::ops::sigmoid(&(gi.narrow(1, 0, 2 * n)? + gh.narrow(1, 0, 2 * n)?)?)?;
        let (reset, update) = (gates.narrow(1, 0, n)?, gates.narrow(1, n, n)?);
        let new = (gi.narrow(1, 2 * n, n)? + (reset * gh.narrow(1, 2 * n, n)?)?)?.tanh()?;
        // (1 − z)⊙n + z⊙h = n + z⊙(h − n)
        Ok((&new + update.mul(&(h - &new)?)?)?)
    }
}

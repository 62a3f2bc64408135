//! [`PatchEncoder`]: the small CNN shared by all nodes of a kernel (ALGORITHM.md §3.2, sized
//! down): `L` × (conv 3×3, stride 2, padding 1, ReLU) → global average pool →
//! `Linear(c_L → h)` → `LayerNorm(h)`. It runs once per keypoint per frame; candidates then
//! gather the embeddings ([`crate::gnn`]), they never re-run the encoder.

use candle_core::Tensor;

use crate::config::ModelConfig;
use crate::error::{ModelError, Result};
use crate::layers::{Conv3x3, LayerNorm, Linear, Mode};
use crate::params::ParamStore;

/// Patch CNN → node embedding.
#[derive(Debug, Clone)]
pub struct PatchEncoder {
    convs: Vec<Conv3x3>,
    projection: Linear,
    norm: LayerNorm,
    patch_size: usize,
    /// im2col index of each convolution, for its input side.
    indices: Vec<Tensor>,
}

impl PatchEncoder {
    /// Registers `encoder.conv{i}`, `encoder.proj`, `encoder.norm`.
    pub fn new(store: &mut ParamStore, config: &ModelConfig) -> Result<Self> {
        let mut convs = Vec::with_capacity(config.conv_channels.len());
        let mut indices = Vec::with_capacity(config.conv_channels.len());
        let (mut input, mut side) = (3, config.patch_size);
        for (i, &output) in config.conv_channels.iter().enumerate() {
            let conv = Conv3x3::new(store, &format!("encoder.conv{i}"), input, output)?;
            indices.push(conv.gather_index(side, store.device())?);
            convs.push(conv);
            input = output;
            side = Conv3x3::output_side(side);
        }
        let projection = Linear::new(store, "encoder.proj", input, config.hidden)?;
        let norm = LayerNorm::new(store, "encoder.norm", config.hidden)?;
        Ok(Self { convs, projection, norm, patch_size: config.patch_size, indices })
    }

    /// `[N, 3, S, S]` patches → `[N, h]` node embeddings. `Err(InvalidInput)` for another
    /// shape.
    pub fn forward(&self, patches: &Tensor) -> Result<Tensor> {
        self.forward_mode(patches, Mode::Train)
    }

    /// [`PatchEncoder::forward`] in a given [`Mode`].
    pub fn forward_mode(&self, patches: &Tensor, mode: Mode) -> Result<Tensor> {
        let dims = patches.dims();
        let s = self.patch_size;
        if dims.len() != 4 || dims[1] != 3 || dims[2] != s || dims[3] != s {
            return Err(ModelError::InvalidInput(format!("patches must be [N, 3, {s}, {s}], got {dims:?}")));
        }
        // Channels-last for the im2col convolutions.
        let mut x = patches.permute((0, 2, 3, 1))?.contiguous()?;
        for (conv, index) in self.convs.iter().zip(&self.indices) {
            x = conv.forward(&x, index)?;
        }
        let pooled = x.mean((1, 2))?;
        self.norm.forward_mode(&self.projection.forward(&pooled)?, mode)
    }
}

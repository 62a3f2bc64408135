//! [`ModelConfig`]: the sizes of one kernel network, with documented defaults.
//!
//! The paper used `h = 512`, `T = 5` on a GPU (ALGORITHM.md §3.4). The defaults here are sized
//! to train a Sorting kernel on two CPU cores in about two minutes; the measured trade-off is
//! in the crate docs ([`crate`]).

use serde::{Deserialize, Serialize};

use crate::error::{ModelError, Result};

/// Sizes of one kernel network (patch encoder + graph network + heads).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelConfig {
    /// Side `S` of the square RGB patches the encoder takes (`[N, 3, S, S]`). Default 32.
    pub patch_size: usize,
    /// Output channels of the encoder's 3×3 stride-2 convolutions, one entry per layer.
    /// Default `[8, 16, 32]` (32 → 16 → 8 → 4 pixels).
    pub conv_channels: Vec<usize>,
    /// Hidden size `h` of node states (and of the node embedding). Default 32.
    pub hidden: usize,
    /// Message size. Default 32.
    pub message: usize,
    /// Message-passing rounds `T` (weights tied across rounds). Default 2.
    pub rounds: usize,
    /// Size of the latent readout vector `z`. Default 32.
    pub latent: usize,
    /// Hidden size of the score head `b = w2·ReLU(W1·z + c1) + c2`. Default 32.
    pub score_hidden: usize,
    /// Seed of the weight initialisation.
    pub seed: u64,
}

impl Default for ModelConfig {
    fn default() -> Self {
        Self {
            patch_size: 32,
            conv_channels: vec![8, 16, 32],
            hidden: 32,
            message: 32,
            rounds: 2,
            latent: 32,
            score_hidden: 32,
            seed: 0,
        }
    }
}

/// Upper bound on every width, a guard against absurd files.
const MAX_WIDTH: usize = 4096;

impl ModelConfig {
    /// `Err(InvalidConfig)` for zero or absurd sizes.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str| Err(ModelError::InvalidConfig(what.to_string()));
        if self.patch_size < 4 || self.patch_size > 256 {
            return bad("patch_size must be in 4..=256");
        }
        if self.conv_channels.is_empty() || self.conv_channels.len() > 8 {
            return bad("conv_channels must have 1 to 8 entries");
        }
        let widths = [self.hidden, self.message, self.latent, self.score_hidden];
        if widths.iter().chain(&self.conv_channels).any(|&w| w == 0 || w > MAX_WIDTH) {
            return bad("every width (hidden, message, latent, score_hidden, conv_channels) must be in 1..=4096");
        }
        if self.rounds > 32 {
            return bad("rounds must be at most 32");
        }
        Ok(())
    }
}

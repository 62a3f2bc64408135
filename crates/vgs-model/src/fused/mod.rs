//! [`FusedNet`]: a plain-Rust CPU forward pass of a [`KernelNet`] for inference.
//!
//! Why it exists: on this project's CPU candle runs one frame's network (N = 60 keypoints,
//! 1,770 p2p candidates, default sizes) in ≈ 13–21 ms, of which the arithmetic is a small part
//! (≈ 55–75 M multiply-adds, about 1 ms at the matrix-product speed measured in `ops`); the
//! rest is candle's per-op cost on small tensors — a fresh, zeroed output buffer per op
//! (`perf` on the `vgs-learn` timing example: 18 % of all samples in the kernel's page
//! clearing, 16 % in `memcpy`/`memset`), elementwise passes that each sweep a whole tensor,
//! `index_select` / `cat` copies, and scalar `expm1f`/`expf`/`tanhf` (12 %).
//!
//! The fused path reads the weights **once** into plain vectors ([`FusedNet::new`]), then runs
//! the whole network with reused buffers: the encoder as an im2col copy and one matrix product
//! per layer, the graph network on blocks of candidates whose buffers stay in the L2 cache,
//! elementwise work fused into single passes with a vectorisable `exp` (AVX2 variants picked at
//! run time), and the message layer norm split into per-state precomputation (module `graph`:
//! exact algebra, so round 0 of message passing needs per-node work only). Measured: the
//! network of one N = 60 frame in 3.8 ms instead of 17.1 ms (criterion medians, load ≈ 4.5; the
//! crate docs have the table).
//!
//! It is for inference only (no gradients) and computes the same function as
//! [`KernelNet::score_frame`] (tests: equal to 1e-4 on scores and latents for every kernel
//! kind). A [`FusedNet`] is a *snapshot*: build it again after the network's weights change
//! (training steps, [`KernelNet::copy_from`], [`crate::SkillModel::assign`]).

mod encoder;
mod graph;
pub(crate) mod ops;

use std::collections::BTreeMap;

use candle_core::{DType, Var};
use vgs_geometry::KernelKind;

use crate::config::ModelConfig;
use crate::error::{ModelError, Result};
use crate::net::KernelNet;

/// What [`FusedNet`] says about each candidate of a frame (the plain-vector counterpart of
/// [`crate::GnnOutput`]).
#[derive(Debug, Clone, PartialEq)]
pub struct FusedOutput {
    /// Scores `b` `[m]`.
    pub scores: Vec<f32>,
    /// Latent readout vectors `z`, `[m, latent_size]` row-major.
    pub latent: Vec<f32>,
    /// Width of one latent vector.
    pub latent_size: usize,
}

impl FusedOutput {
    /// Latent vector of candidate `c` (`None` past the end).
    pub fn latent_of(&self, c: usize) -> Option<&[f32]> {
        self.latent.get(c * self.latent_size..(c + 1) * self.latent_size)
    }
}

/// A kernel network's weights in plain vectors, with a fused single-threaded CPU forward
/// pass (see the module docs).
#[derive(Debug, Clone)]
pub struct FusedNet {
    kind: KernelKind,
    config: ModelConfig,
    encoder: encoder::Encoder,
    graph: graph::Graph,
}

impl FusedNet {
    /// Copies the current weights of `net` (from any device) and rearranges them.
    pub fn new(net: &KernelNet) -> Result<Self> {
        let config = net.config().clone();
        config.validate()?;
        let vars = net.vars();
        Ok(Self {
            kind: net.kind(),
            encoder: encoder::Encoder::new(vars, &config)?,
            graph: graph::Graph::new(vars, net.kind().spec(), &config)?,
            config,
        })
    }

    /// The kernel kind.
    pub fn kind(&self) -> KernelKind {
        self.kind
    }

    /// The sizes.
    pub fn config(&self) -> &ModelConfig {
        &self.config
    }

    /// `[count][3][S][S]` patches → `[count, h]` node embeddings (row-major).
    /// `Err(InvalidInput)` when `patches` has another length.
    pub fn encode(&self, patches: &[f32], count: usize) -> Result<Vec<f32>> {
        let s = self.config.patch_size;
        if count.checked_mul(3 * s * s) != Some(patches.len()) {
            return Err(ModelError::InvalidInput(format!(
                "{} patch values for {count} patches of {s}×{s}×3",
                patches.len()
            )));
        }
        Ok(self.encoder.forward(patches, count))
    }

    /// Scores and latents of `candidates` (flat, stride = the kernel's node count, indices
    /// into the `count` rows of `embeddings` `[count, h]`). `Err(InvalidInput)` for a ragged
    /// index list, an index out of range or embeddings of the wrong size.
    pub fn score(&self, embeddings: &[f32], count: usize, candidates: &[u32]) -> Result<FusedOutput> {
        let (k, h) = (self.graph.node_count(), self.config.hidden);
        if candidates.len() % k != 0 {
            return Err(ModelError::InvalidInput(format!(
                "{} candidate indices is not a multiple of {k}",
                candidates.len()
            )));
        }
        if count.checked_mul(h) != Some(embeddings.len()) {
            return Err(ModelError::InvalidInput(format!(
                "{} embedding values for {count} nodes of width {h}",
                embeddings.len()
            )));
        }
        if let Some(&bad) = candidates.iter().find(|&&i| i as usize >= count) {
            return Err(ModelError::InvalidInput(format!(
                "candidate index {bad} is out of range for a frame with {count} nodes"
            )));
        }
        let (scores, latent) = self.graph.forward(embeddings, count, candidates);
        Ok(FusedOutput { scores, latent, latent_size: self.config.latent })
    }

    /// [`FusedNet::encode`] then [`FusedNet::score`]: one frame's patches and candidates.
    pub fn score_frame(&self, patches: &[f32], count: usize, candidates: &[u32]) -> Result<FusedOutput> {
        let embeddings = self.encode(patches, count)?;
        self.score(&embeddings, count, candidates)
    }
}

/// Tensor `name` of `vars` as `f32` values, checked against `shape`.
fn read(vars: &BTreeMap<String, Var>, name: &str, shape: &[usize]) -> Result<Vec<f32>> {
    let var = vars.get(name).ok_or_else(|| ModelError::InvalidConfig(format!("network has no tensor {name}")))?;
    if var.dims() != shape {
        return Err(ModelError::InvalidConfig(format!("tensor {name} has shape {:?}, expected {shape:?}", var.dims())));
    }
    Ok(var.as_tensor().to_dtype(DType::F32)?.flatten_all()?.to_vec1::<f32>()?)
}

//! [`KernelNet`]: one kernel's whole network — [`PatchEncoder`] + [`Gnn`] — with its named
//! trainable tensors.

use std::collections::BTreeMap;

use candle_core::{Device, Tensor, Var};
use vgs_geometry::KernelKind;

use crate::config::ModelConfig;
use crate::encoder::PatchEncoder;
use crate::error::{ModelError, Result};
use crate::fused::FusedNet;
use crate::gnn::{CandidateBatch, Gnn, GnnOutput};
use crate::layers::Mode;
use crate::params::ParamStore;

/// The learned kernel of one [`KernelKind`].
#[derive(Debug)]
pub struct KernelNet {
    kind: KernelKind,
    config: ModelConfig,
    store: ParamStore,
    encoder: PatchEncoder,
    gnn: Gnn,
}

impl KernelNet {
    /// A freshly initialised network (weights from `config.seed`).
    pub fn new(kind: KernelKind, config: &ModelConfig, device: &Device) -> Result<Self> {
        config.validate()?;
        let mut store = ParamStore::new(config.seed, device);
        let encoder = PatchEncoder::new(&mut store, config)?;
        let gnn = Gnn::new(&mut store, kind.spec(), config)?;
        Ok(Self { kind, config: config.clone(), store, encoder, gnn })
    }

    /// The kernel kind.
    pub fn kind(&self) -> KernelKind {
        self.kind
    }

    /// The sizes.
    pub fn config(&self) -> &ModelConfig {
        &self.config
    }

    /// The device the weights live on.
    pub fn device(&self) -> &Device {
        self.store.device()
    }

    /// The patch encoder.
    pub fn encoder(&self) -> &PatchEncoder {
        &self.encoder
    }

    /// The graph network.
    pub fn gnn(&self) -> &Gnn {
        &self.gnn
    }

    /// `[N, 3, S, S]` patches → `[N, h]` node embeddings.
    pub fn encode(&self, patches: &Tensor) -> Result<Tensor> {
        self.encoder.forward(patches)
    }

    /// Node embeddings from a flat `[count][3][S][S]` buffer (as `vgs-vision` produces).
    pub fn encode_slice(&self, data: &[f32], count: usize) -> Result<Tensor> {
        let s = self.config.patch_size;
        if data.len() != count * 3 * s * s {
            return Err(ModelError::InvalidInput(format!(
                "{} patch values for {count} patches of {s}×{s}×3",
                data.len()
            )));
        }
        self.encode(&Tensor::from_slice(data, (count, 3, s, s), self.device())?)
    }

    /// Node embeddings and scores of one frame for inference ([`Mode::Inference`]: fused
    /// kernels, not differentiable): `data` is `[count][3][S][S]`.
    pub fn score_frame(&self, data: &[f32], count: usize, batch: &CandidateBatch) -> Result<GnnOutput> {
        let s = self.config.patch_size;
        if data.len() != count * 3 * s * s {
            return Err(ModelError::InvalidInput(format!(
                "{} patch values for {count} patches of {s}×{s}×3",
                data.len()
            )));
        }
        let patches = Tensor::from_slice(data, (count, 3, s, s), self.device())?;
        let embeddings = self.encoder.forward_mode(&patches, Mode::Inference)?;
        self.gnn.forward_mode(&embeddings, batch, Mode::Inference)
    }

    /// A [`FusedNet`] snapshot of the current weights: the fast CPU inference path (rebuild it
    /// after the weights change).
    pub fn fused(&self) -> Result<FusedNet> {
        FusedNet::new(self)
    }

    /// Scores and latents of a batch of candidates over stacked embeddings.
    pub fn score(&self, embeddings: &Tensor, batch: &CandidateBatch) -> Result<GnnOutput> {
        self.gnn.forward(embeddings, batch)
    }

    /// The trainable tensors by name (without a kernel prefix).
    pub fn vars(&self) -> &BTreeMap<String, Var> {
        self.store.vars()
    }

    /// Total number of scalar parameters.
    pub fn parameter_count(&self) -> usize {
        self.store.parameter_count()
    }

    /// Name and shape of every tensor, in name order.
    pub fn tensor_shapes(&self) -> Vec<(String, Vec<usize>)> {
        self.vars().iter().map(|(name, var)| (name.clone(), var.dims().to_vec())).collect()
    }

    /// Overwrites every weight with the value of `other` (same kind and sizes).
    pub fn copy_from(&self, other: &KernelNet) -> Result<()> {
        if other.kind != self.kind || other.tensor_shapes() != self.tensor_shapes() {
            return Err(ModelError::InvalidInput("copy_from needs a network of the same kind and sizes".into()));
        }
        for (name, var) in self.vars() {
            if let Some(source) = other.vars().get(name) {
                var.set(source.as_tensor())?;
            }
        }
        Ok(())
    }
}

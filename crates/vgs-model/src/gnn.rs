//! The graph network of a kernel (ALGORITHM.md §3.4): message passing on every candidate's
//! unit graph, GRU updates, grouped symmetric readout, score head — for all candidates of one
//! or several frames in **one** batched computation.
//!
//! Layout. With `k` nodes per candidate and `m` candidates in a [`CandidateBatch`], node states
//! are one `[k·m, h]` tensor in *node-major* order (row `i·m + c` is node `i` of candidate
//! `c`). Viewed as `[k, m, h]`, the states of node `i` of every candidate are one contiguous
//! block, so the kernel's fixed structure acts on the first axis only:
//! * messages: for the `E` directed edges `i ← j` of the unit graph (each undirected edge of
//!   the [`KernelSpec`] both ways), `index_select` gathers receivers and senders into
//!   `[E, m, h]`, and `m_{i←j} = LeakyReLU0.2(W·LN([h_i; h_j]) + c)` runs on `[E·m, 2h]`;
//! * sum aggregation: a fixed 0/1 incidence matrix `[k, E]` times the messages `[E, m·msg]`
//!   (one plain matrix product);
//! * update: `h ← GRUCell(m_i, h_i)`, `T` rounds with tied weights;
//! * readout: a 0/1 group matrix `[groups, k]` times the states `[k, m·h]` gives the group
//!   sums; [`ReadoutCombine::Concatenate`] concatenates them in group order,
//!   [`ReadoutCombine::SharedSum`] adds `ψ(group sum)` (ψ = Linear + LeakyReLU, shared);
//!   then `z = LeakyReLU0.2(W·LN(·) + c)`;
//! * score: `b = w2·ReLU(W1·z + c1) + c2` — no saturating activation (gap G8).
//!
//! Everything comes from the [`KernelSpec`] (edges, readout groups and combination), so a new
//! kernel in the geometry table needs no change here. Symmetric adjacency + sum aggregation
//! is permutation-equivariant and the grouped readout is invariant, so permuting
//! interchangeable nodes leaves `b` unchanged; a different adjacency changes it.

use std::ops::Range;

use candle_core::{DType, Device, Tensor};
use vgs_geometry::kernel::{KernelSpec, ReadoutCombine};

use crate::config::ModelConfig;
use crate::error::{ModelError, Result};
use crate::layers::{leaky_relu, GruCell, LayerNorm, Linear, Mode};
use crate::params::ParamStore;

/// The candidates of one frame, as handed to [`CandidateBatch::new`].
#[derive(Debug, Clone, Copy)]
pub struct FrameCandidates<'a> {
    /// Flat candidate indices (stride = the kernel's node count), into the frame's nodes.
    pub indices: &'a [u32],
    /// Row of the frame's first node in the stacked node-embedding tensor.
    pub node_offset: usize,
    /// Number of nodes (keypoints) the frame has; every index must be below it.
    pub node_count: usize,
}

/// Candidates of one or several frames, ready for [`Gnn::forward`].
#[derive(Debug, Clone)]
pub struct CandidateBatch {
    gather: Tensor,
    candidates: usize,
    segments: Vec<Range<usize>>,
}

impl CandidateBatch {
    /// Stacks the frames' candidates (frame order kept). `Err(InvalidInput)` when an index
    /// list is not a multiple of `nodes_per_candidate` or an index is out of its frame.
    pub fn new(nodes_per_candidate: usize, frames: &[FrameCandidates<'_>], device: &Device) -> Result<Self> {
        let k = nodes_per_candidate;
        if k == 0 {
            return Err(ModelError::InvalidInput("a kernel needs at least one node".into()));
        }
        let mut segments = Vec::with_capacity(frames.len());
        let mut total = 0;
        for frame in frames {
            if frame.indices.len() % k != 0 {
                return Err(ModelError::InvalidInput(format!(
                    "{} candidate indices is not a multiple of {k}",
                    frame.indices.len()
                )));
            }
            if let Some(&bad) = frame.indices.iter().find(|&&i| i as usize >= frame.node_count) {
                return Err(ModelError::InvalidInput(format!(
                    "candidate index {bad} is out of range for a frame with {} nodes",
                    frame.node_count
                )));
            }
            let m = frame.indices.len() / k;
            segments.push(total..total + m);
            total += m;
        }
        let mut gather = vec![0u32; k * total];
        for (frame, range) in frames.iter().zip(&segments) {
            let offset = u32::try_from(frame.node_offset)
                .map_err(|_| ModelError::InvalidInput("node offset exceeds u32".into()))?;
            for (c, candidate) in frame.indices.chunks_exact(k).enumerate() {
                for (i, &node) in candidate.iter().enumerate() {
                    gather[i * total + range.start + c] = offset + node;
                }
            }
        }
        Ok(Self { gather: Tensor::from_vec(gather, k * total, device)?, candidates: total, segments })
    }

    /// Total number of candidates `m`.
    pub fn len(&self) -> usize {
        self.candidates
    }

    /// Whether there is no candidate.
    pub fn is_empty(&self) -> bool {
        self.candidates == 0
    }

    /// Each frame's candidates as a range of rows of the outputs.
    pub fn segments(&self) -> &[Range<usize>] {
        &self.segments
    }
}

/// What the network says about each candidate of a batch.
#[derive(Debug, Clone)]
pub struct GnnOutput {
    /// Scores `b` `[m]` (relevance logits; `g = softmax(b)` per frame).
    pub scores: Tensor,
    /// Latent readout vectors `z` `[m, latent]`.
    pub latent: Tensor,
}

/// Message passing + GRU + grouped readout + score head for one kernel.
#[derive(Debug, Clone)]
pub struct Gnn {
    nodes: usize,
    hidden: usize,
    rounds: usize,
    receivers: Option<Tensor>,
    senders: Option<Tensor>,
    incidence: Tensor,
    edge_count: usize,
    groups: Tensor,
    group_count: usize,
    combine: ReadoutCombine,
    message_norm: LayerNorm,
    message: Linear,
    message_size: usize,
    gru: GruCell,
    psi: Option<Linear>,
    readout_norm: LayerNorm,
    readout: Linear,
    head_hidden: Linear,
    head_out: Linear,
    latent_size: usize,
}

impl Gnn {
    /// Registers the `gnn.*` and `head.*` tensors for `spec` (names in the crate docs).
    pub fn new(store: &mut ParamStore, spec: &KernelSpec, config: &ModelConfig) -> Result<Self> {
        let k = spec.node_count();
        let device = store.device().clone();
        let (h, msg) = (config.hidden, config.message);
        let mut receivers = Vec::new();
        let mut senders = Vec::new();
        for &[a, b] in spec.edges {
            if a >= k || b >= k {
                return Err(ModelError::InvalidConfig(format!("edge [{a}, {b}] outside {k} nodes")));
            }
            receivers.extend([a as u32, b as u32]);
            senders.extend([b as u32, a as u32]);
        }
        let edge_count = receivers.len();
        let mut incidence = vec![0f32; k * edge_count];
        for (e, &r) in receivers.iter().enumerate() {
            incidence[r as usize * edge_count + e] = 1.0;
        }
        let group_count = spec.readout.groups.len();
        let mut groups = vec![0f32; group_count * k];
        for (g, members) in spec.readout.groups.iter().enumerate() {
            for &node in members.iter() {
                if node >= k {
                    return Err(ModelError::InvalidConfig(format!("readout node {node} outside {k} nodes")));
                }
                groups[g * k + node] = 1.0;
            }
        }
        if group_count == 0 {
            return Err(ModelError::InvalidConfig("a readout needs at least one group".into()));
        }
        let index = |v: Vec<u32>| -> Result<Option<Tensor>> {
            if v.is_empty() {
                return Ok(None);
            }
            let n = v.len();
            Ok(Some(Tensor::from_vec(v, n, &device)?))
        };
        let message_norm = LayerNorm::new(store, "gnn.message.norm", 2 * h)?;
        let message = Linear::new(store, "gnn.message.linear", 2 * h, msg)?;
        let gru = GruCell::new(store, "gnn.gru", msg, h)?;
        let psi = match spec.readout.combine {
            ReadoutCombine::SharedSum => Some(Linear::new(store, "gnn.psi", h, h)?),
            ReadoutCombine::Concatenate => None,
        };
        let readout_in = spec.readout.output_blocks() * h;
        let readout_norm = LayerNorm::new(store, "gnn.readout.norm", readout_in)?;
        let readout = Linear::new(store, "gnn.readout.linear", readout_in, config.latent)?;
        let head_hidden = Linear::new(store, "head.hidden", config.latent, config.score_hidden)?;
        let head_out = Linear::new(store, "head.out", config.score_hidden, 1)?;
        Ok(Self {
            nodes: k,
            hidden: h,
            rounds: config.rounds,
            receivers: index(receivers)?,
            senders: index(senders)?,
            incidence: Tensor::from_vec(incidence, (k, edge_count), &device)?,
            edge_count,
            groups: Tensor::from_vec(groups, (group_count, k), &device)?,
            group_count,
            combine: spec.readout.combine,
            message_norm,
            message,
            message_size: msg,
            gru,
            psi,
            readout_norm,
            readout,
            head_hidden,
            head_out,
            latent_size: config.latent,
        })
    }

    /// Nodes per candidate.
    pub fn node_count(&self) -> usize {
        self.nodes
    }

    /// Scores and latents of every candidate of `batch`, from the stacked node embeddings
    /// `[P, h]` the batch's offsets point into.
    pub fn forward(&self, embeddings: &Tensor, batch: &CandidateBatch) -> Result<GnnOutput> {
        self.forward_mode(embeddings, batch, Mode::Train)
    }

    /// [`Gnn::forward`] in a given [`Mode`].
    pub fn forward_mode(&self, embeddings: &Tensor, batch: &CandidateBatch, mode: Mode) -> Result<GnnOutput> {
        let (k, m, h) = (self.nodes, batch.len(), self.hidden);
        let (rows, width) = embeddings.dims2()?;
        if width != h {
            return Err(ModelError::InvalidInput(format!("node embeddings have width {width}, expected {h}")));
        }
        let device = embeddings.device();
        if m == 0 {
            let latent = Tensor::zeros((0, self.latent_size), DType::F32, device)?;
            return Ok(GnnOutput { scores: Tensor::zeros(0, DType::F32, device)?, latent });
        }
        if rows == 0 {
            return Err(ModelError::InvalidInput("candidates given but no node embeddings".into()));
        }
        let mut state = embeddings.index_select(&batch.gather, 0)?;
        for _ in 0..self.rounds {
            let aggregated = self.messages(&state, m, mode)?;
            state = self.gru.forward(&aggregated, &state)?;
        }
        let sums = self.groups.matmul(&state.reshape((k, m * h))?)?.reshape((self.group_count, m, h))?;
        let pooled = match (&self.psi, self.combine) {
            (Some(psi), ReadoutCombine::SharedSum) => {
                let mapped = leaky_relu(&psi.forward(&sums.reshape((self.group_count * m, h))?)?)?;
                mapped.reshape((self.group_count, m, h))?.sum(0)?
            }
            _ => sums.transpose(0, 1)?.contiguous()?.reshape((m, self.group_count * h))?,
        };
        let latent = leaky_relu(&self.readout.forward(&self.readout_norm.forward_mode(&pooled, mode)?)?)?;
        let scores = self.head_out.forward(&self.head_hidden.forward(&latent)?.relu()?)?.squeeze(1)?;
        Ok(GnnOutput { scores, latent })
    }

    /// Summed incoming messages per node, `[k·m, msg]`.
    fn messages(&self, state: &Tensor, m: usize, mode: Mode) -> Result<Tensor> {
        let (k, h, e, msg) = (self.nodes, self.hidden, self.edge_count, self.message_size);
        let (Some(receivers), Some(senders)) = (&self.receivers, &self.senders) else {
            return Ok(Tensor::zeros((k * m, msg), DType::F32, state.device())?);
        };
        let nodes = state.reshape((k, m, h))?;
        let pair = Tensor::cat(&[nodes.index_select(receivers, 0)?, nodes.index_select(senders, 0)?], 2)?;
        let pair = pair.reshape((e * m, 2 * h))?;
        let messages = leaky_relu(&self.message.forward(&self.message_norm.forward_mode(&pair, mode)?)?)?;
        Ok(self.incidence.matmul(&messages.reshape((e, m * msg))?)?.reshape((k * m, msg))?)
    }
}

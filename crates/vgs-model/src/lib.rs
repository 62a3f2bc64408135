//! # vgs-model — the learned VGS kernel
//!
//! One network per kernel, or an ensemble of several ([`KernelEntry::members`]) ([`KernelNet`]): a small patch CNN turns every keypoint's patch into
//! a node embedding (once per keypoint per frame), candidates gather those embeddings, and a
//! message-passing GRU graph network with a grouped symmetric readout scores every candidate of
//! every frame in one batched computation (ALGORITHM.md §3.2–3.4). A skill's networks and their
//! metadata form a [`SkillModel`], saved as `NAME.safetensors` + `NAME.json`.
//!
//! | module | what it holds |
//! |---|---|
//! | [`config`] | [`ModelConfig`]: sizes with documented defaults |
//! | [`params`] | [`params::ParamStore`]: named [`candle_core::Var`]s initialised from a seeded `ChaCha8Rng` |
//! | [`bias`] | [`bias::add_bias`] (a row bias) and [`bias::scale_shift`] (a layer norm's affine step) whose backward passes sum the gradient's columns in one sweep (the same values as the broadcasts to the bit, faster) |
//! | [`layers`] | `Linear`, `LayerNorm`, im2col `Conv3x3`, PyTorch-convention `GruCell`, leaky ReLU, [`layers::Mode`] (train / inference) |
//! | [`encoder`] | [`encoder::PatchEncoder`]: `[N, 3, S, S]` → `[N, h]` |
//! | [`gnn`] | [`CandidateBatch`] (candidates of several frames, node-major gather) and [`Gnn`] (messages, GRU, readout, score) |
//! | [`net`] | [`KernelNet`] = encoder + graph network of one kernel kind |
//! | [`fused`] | [`FusedNet`]: a snapshot of a [`KernelNet`]'s weights with a plain-Rust CPU forward pass for inference (≈ 4.5× candle at N = 60) |
//! | [`file`](mod@file) | [`SkillModel`], [`ModelMeta`]: model files, atomic save, checked load |
//! | [`error`] | [`ModelError`] |
//!
//! Training uses the differentiable forward passes ([`KernelNet::encode`], [`KernelNet::score`]).
//! Inference on the CPU uses [`FusedNet`] ([`KernelNet::fused`]: the weights read once into
//! plain vectors, the whole network without candle; equal to candle to ≈ 1e-6, tested to 1e-4
//! for every kernel kind); elsewhere [`KernelNet::score_frame`] ([`layers::Mode::Inference`]:
//! candle with its fused layer norm, no backward pass).
//!
//! The code is device-generic (every constructor takes a [`Device`]); the `cuda` feature
//! enables candle's CUDA backend (off by default). Binaries should install `mimalloc` as the
//! global allocator (the per-op allocations of candle dominate on the CPU otherwise).
//!
//! ## Architecture (defaults: `S = 32`, channels `[8, 16, 32]`, `h = msg = latent = 32`, `T = 2`)
//!
//! ```text
//! patch [3,32,32] ─ conv3×3/2 ReLU ─ conv3×3/2 ReLU ─ conv3×3/2 ReLU ─ avg-pool ─ Linear ─ LN ─► h0_i [h]
//! candidate c: h_i ← h0[index_i]                         (gather, never re-encode)
//! T × (tied):  m_i = Σ_{j∈N(i)} LeakyReLU0.2(W·LN([h_i; h_j]) + c)    h_i ← GRUCell(m_i, h_i)
//! readout:     groups of interchangeable nodes summed; Concatenate or Σ_g ψ(·) (l2l)
//!              z = LeakyReLU0.2(W·LN(readout) + c)        b = w2·ReLU(W1·z + c1) + c2
//! ```
//! No coordinates enter the network (gap G3); no saturating activation precedes the softmax
//! (gap G8).
//!
//! ## Tensors of a weights file
//!
//! Every name is prefixed by the kernel entry's name, e.g. `p2p.gnn.gru.weight_ih`; an entry
//! with several ensemble members ([`KernelEntry::members`], format version 2) stores member
//! `r ≥ 1` under `NAME.member{r}.` (`p2p.member1.gnn.gru.weight_ih`), member 0 as before. `c_i` are
//! `conv_channels` (`c_{-1} = 3`), `L` their count, `h` = `hidden`, `msg` = `message`,
//! `B` = the readout's blocks (groups when concatenating — p2p 1, p2l 2, p2c 2 — and 1 for
//! l2l's shared sum). All `f32`.
//!
//! | tensor | shape |
//! |---|---|
//! | `encoder.conv{i}.weight`, `.bias` (i < L) | `[c_i, c_{i−1}, 3, 3]`, `[c_i]` |
//! | `encoder.proj.weight`, `.bias` | `[h, c_{L−1}]`, `[h]` |
//! | `encoder.norm.weight`, `.bias` | `[h]`, `[h]` |
//! | `gnn.message.norm.weight`, `.bias` | `[2h]`, `[2h]` |
//! | `gnn.message.linear.weight`, `.bias` | `[msg, 2h]`, `[msg]` |
//! | `gnn.gru.weight_ih`, `.weight_hh` | `[3h, msg]`, `[3h, h]` (gate blocks r, z, n) |
//! | `gnn.gru.bias_ih`, `.bias_hh` | `[3h]`, `[3h]` |
//! | `gnn.psi.weight`, `.bias` (shared-sum readouts only) | `[h, h]`, `[h]` |
//! | `gnn.readout.norm.weight`, `.bias` | `[B·h]`, `[B·h]` |
//! | `gnn.readout.linear.weight`, `.bias` | `[latent, B·h]`, `[latent]` |
//! | `head.hidden.weight`, `.bias` | `[score_hidden, latent]`, `[score_hidden]` |
//! | `head.out.weight`, `.bias` | `[1, score_hidden]`, `[1]` |
//!
//! With the defaults a p2p network has 17,905 parameters.
//!
//! ## Sizes: the trade-off measured (2 cores shared with other builds, `RAYON_NUM_THREADS=1`, p2p, N = 60, 1,770 candidates; ±30 %)
//!
//! | config | encode 60 patches | graph network forward | forward + backward, one frame |
//! |---|---|---|---|
//! | `h = 32, T = 1` | ≈ 5 ms | ≈ 6 ms | ≈ 35 ms |
//! | `h = 32, T = 2` (default) | ≈ 5 ms | ≈ 10 ms | ≈ 65 ms |
//! | `h = 64, T = 3` | ≈ 8 ms | ≈ 40 ms | ≈ 300 ms |
//!
//! The paper's `h = 512, T = 5` would be ≈ 100× the default's cost per step. Backward passes
//! dominate (candle's per-op overhead, many small ops per GRU round); the default keeps a
//! training step of four frames near 130 ms (`vgs-learn`'s bench). candle's `conv2d` was
//! replaced by an im2col gather + matrix product (its backward is a naive transposed
//! convolution). On Sorting, `T = 1` trained as well as `T = 2` on the demo (both select the
//! true pair only after placement; see `vgs-learn`), so `T = 1` is the cheaper choice when
//! inference speed matters. One thread is faster than two for these small ops on a busy
//! machine (`RAYON_NUM_THREADS=1`: 21 ms vs 23 ms for the network at N = 60). The columns above
//! are candle's; inference no longer runs there on the CPU:
//!
//! ## Inference: candle vs [`FusedNet`] (default sizes, one core, load ≈ 4.5; BENCHMARKS.md)
//!
//! | kernel, frame | candle: encoder + graph network | fused: encoder + graph network |
//! |---|---|---|
//! | p2p, N = 60, 1,770 pairs (criterion median of 3 runs) | 17.1 ms | **3.8 ms** |
//! | p2p, N = 60 (`timing` example, 3 runs) | 4.6–4.9 + 8.6–9.4 ms | 1.0–1.1 + 2.1 ms |
//! | p2p, N = 200, 19,900 pairs (criterion) | 150 ms | **29 ms** |
//! | p2l, 20 keypoints, 3,420 triples (`timing`) | 1.9 + 34.8 ms | 0.4 + 6.0 ms |
//! | l2l, 30 segments, 435 pairs (`timing`) | 4.9 + 5.6 ms | 1.1 + 1.1 ms |
//! | p2c, 10 keypoints, 1,260 sextuples (`timing`) | 1.0 + 24.2 ms | 0.2 + 4.1 ms |
//!
//! The arithmetic is small (≈ 55–75 M multiply-adds at N = 60, p2p); candle's cost was per-op
//! allocation, copies and scalar transcendentals (see [`fused`] for the profile and the
//! tricks). Until the fused path, the encoder's convolutions also had a bug: they multiplied by
//! a copy of their initial kernels taken at construction, so training and loaded weights never
//! reached them (fixed; `tests/gnn.rs::encoder_uses_the_current_conv_weights`).
#![deny(missing_docs)]

pub mod bias;
pub mod config;
pub mod encoder;
pub mod error;
pub mod file;
pub mod fused;
pub mod gnn;
pub mod layers;
pub mod net;
pub mod params;

pub use candle_core::{Device, Tensor};
pub use config::ModelConfig;
pub use error::{ModelError, Result};
pub use file::{
    default_members, member_prefix, KernelEntry, ModelMeta, SkillModel, FORMAT_VERSION, MAX_MEMBERS,
    OLDEST_READABLE_VERSION,
};
pub use fused::{FusedNet, FusedOutput};
pub use gnn::{CandidateBatch, FrameCandidates, Gnn, GnnOutput};
pub use net::KernelNet;

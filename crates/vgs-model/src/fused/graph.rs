//! The graph network without candle, candidates in blocks of [`BLOCK`].
//!
//! Within a block, node states are `[k·b, h]` node-major (row `i·b + c` is node `i` of
//! candidate `c`), as in [`crate::gnn`]. Per round:
//!
//! 1. a *table* row per distinct state `x`: its mean `μ_x`, its squared deviations `M2_x`,
//!    and `[A·(x − μ_x) ; B·(x − μ_x) ; W_hh·x + b_hh]` (one matrix product);
//! 2. per directed edge `i ← j` and candidate, the message pre-activation from the two table
//!    rows in `O(msg)` (see below), leaky ReLU, summed into the receiver;
//! 3. `W_ih · m` (one matrix product) and the GRU gates elementwise.
//!
//! The message trick (exact algebra, not an approximation). With `W = [W_a W_b]` the message
//! linear map, `γ, β` the layer norm's affine parameters and `z = [x; y]`:
//! `W·LN(z) + c = s·(W diag γ)(z − μ) + Wβ + c`, `s = 1/√(var z + ε)`. The mean and the
//! variance of `z` follow from the halves' (`μ = (μ_x + μ_y)/2`,
//! `M2 = M2_x + M2_y + δ²·h/2` with `δ = μ_x − μ_y`, the pairwise-update formula, stable), and
//! `(W diag γ)(z − μ) = A(x − μ_x) + B(y − μ_y) + (δ/2)(A·1 − B·1)` with
//! `A = W_a diag γ_a`, `B = W_b diag γ_b`. So `A x̃`, `B x̃` are computed once per *state*
//! instead of once per *edge*: on round 0 every state is one of the frame's `N` node
//! embeddings, so the round-0 table has `N` rows for the whole frame (60 instead of 3,540 at
//! N = 60, p2p), and `W_hh·h` of round 0 comes from it too. Later rounds need one table row
//! per state (all states differ), which is still cheaper than per edge when a kernel has more
//! edges than nodes (l2l, p2c).

use std::collections::BTreeMap;

use candle_core::Var;
use vgs_geometry::kernel::{KernelSpec, ReadoutCombine};

use super::encoder::transpose;
use super::ops::{leaky, matmul, mean_m2, normalise, sigmoid, tanh, LN_EPS};
use super::read;
use crate::config::ModelConfig;
use crate::error::{ModelError, Result};

/// Candidates per block: the per-block buffers of a p2p block (≈ 260 KB) stay in the L2
/// cache. Measured at N = 60 (p2p, load ≈ 4): blocks of 64, 128, 256 and 512 candidates were
/// indistinguishable within the machine's noise (2.2–2.9 ms for the graph network).
pub(crate) const BLOCK: usize = 128;

/// The graph network's weights, rearranged for the fused forward pass.
#[derive(Debug, Clone)]
pub(crate) struct Graph {
    nodes: usize,
    hidden: usize,
    message: usize,
    rounds: usize,
    latent: usize,
    score_hidden: usize,
    /// Directed edges `(receiver, sender)`, each undirected edge both ways.
    edges: Vec<(usize, usize)>,
    groups: Vec<Vec<usize>>,
    combine: ReadoutCombine,
    /// `[h, 2·msg + 3h]`: columns `Aᵀ | Bᵀ | W_hhᵀ`.
    table_weight: Vec<f32>,
    /// `(A·1 − B·1) / 2` `[msg]`.
    half_gap: Vec<f32>,
    /// `W·β + c` `[msg]`.
    message_bias: Vec<f32>,
    /// `W_hh·1` `[3h]` (to undo the centring of the table's input).
    hh_rowsum: Vec<f32>,
    hh_bias: Vec<f32>,
    /// `W_ihᵀ` `[msg, 3h]`.
    ih_weight: Vec<f32>,
    ih_bias: Vec<f32>,
    /// `ψ`'s `Wᵀ` `[h, h]` and bias (shared-sum readouts).
    psi: Option<(Vec<f32>, Vec<f32>)>,
    /// `(W diag γ)ᵀ` `[B·h, latent]` of the readout and `W·β + c`.
    readout_weight: Vec<f32>,
    readout_bias: Vec<f32>,
    /// `W1ᵀ` `[latent, score_hidden]`, `c1`, `w2` `[score_hidden]`, `c2`.
    head_weight: Vec<f32>,
    head_bias: Vec<f32>,
    out_weight: Vec<f32>,
    out_bias: f32,
}

/// Buffers reused across the blocks of one call.
#[derive(Debug, Default)]
struct Scratch {
    state: Vec<f32>,
    centred: Vec<f32>,
    map: Vec<u32>,
    aggregated: Vec<f32>,
    gates: Vec<f32>,
    sums: Vec<f32>,
    mapped: Vec<f32>,
    pooled: Vec<f32>,
    head: Vec<f32>,
}

/// Table rows (step 1 of the module docs) of a set of states.
#[derive(Debug, Default)]
struct Table {
    rows: Vec<f32>,
    mean: Vec<f32>,
    m2: Vec<f32>,
}

impl Graph {
    /// Reads `gnn.*` and `head.*` from `vars`.
    pub(crate) fn new(vars: &BTreeMap<String, Var>, spec: &KernelSpec, config: &ModelConfig) -> Result<Self> {
        let k = spec.node_count();
        let (h, msg, latent, sh) = (config.hidden, config.message, config.latent, config.score_hidden);
        let mut edges = Vec::with_capacity(2 * spec.edges.len());
        for &[a, b] in spec.edges {
            if a >= k || b >= k {
                return Err(ModelError::InvalidConfig(format!("edge [{a}, {b}] outside {k} nodes")));
            }
            edges.extend([(a, b), (b, a)]);
        }
        let groups: Vec<Vec<usize>> = spec.readout.groups.iter().map(|g| g.to_vec()).collect();
        if groups.is_empty() || groups.iter().flatten().any(|&i| i >= k) {
            return Err(ModelError::InvalidConfig("readout groups must be non-empty and inside the kernel".into()));
        }

        let gamma = read(vars, "gnn.message.norm.weight", &[2 * h])?;
        let beta = read(vars, "gnn.message.norm.bias", &[2 * h])?;
        let w = read(vars, "gnn.message.linear.weight", &[msg, 2 * h])?;
        let c = read(vars, "gnn.message.linear.bias", &[msg])?;
        let w_hh = read(vars, "gnn.gru.weight_hh", &[3 * h, h])?;
        let width = 2 * msg + 3 * h;
        let mut table_weight = vec![0.0; h * width];
        let mut half_gap = vec![0.0; msg];
        let mut message_bias = c;
        for o in 0..msg {
            let row = &w[o * 2 * h..(o + 1) * 2 * h];
            for t in 0..h {
                let (a, b) = (row[t] * gamma[t], row[h + t] * gamma[h + t]);
                table_weight[t * width + o] = a;
                table_weight[t * width + msg + o] = b;
                half_gap[o] += 0.5 * (a - b);
            }
            message_bias[o] += row.iter().zip(&beta).map(|(w, b)| w * b).sum::<f32>();
        }
        let mut hh_rowsum = vec![0.0; 3 * h];
        for j in 0..3 * h {
            let row = &w_hh[j * h..(j + 1) * h];
            for (t, &v) in row.iter().enumerate() {
                table_weight[t * width + 2 * msg + j] = v;
            }
            hh_rowsum[j] = row.iter().sum();
        }
        let ih = read(vars, "gnn.gru.weight_ih", &[3 * h, msg])?;

        let psi = match spec.readout.combine {
            ReadoutCombine::SharedSum => {
                Some((transpose(&read(vars, "gnn.psi.weight", &[h, h])?, h, h), read(vars, "gnn.psi.bias", &[h])?))
            }
            ReadoutCombine::Concatenate => None,
        };
        let width_in = spec.readout.output_blocks() * h;
        let gamma = read(vars, "gnn.readout.norm.weight", &[width_in])?;
        let beta = read(vars, "gnn.readout.norm.bias", &[width_in])?;
        let w = read(vars, "gnn.readout.linear.weight", &[latent, width_in])?;
        let mut readout_bias = read(vars, "gnn.readout.linear.bias", &[latent])?;
        let mut readout_weight = vec![0.0; width_in * latent];
        for o in 0..latent {
            let row = &w[o * width_in..(o + 1) * width_in];
            for t in 0..width_in {
                readout_weight[t * latent + o] = row[t] * gamma[t];
            }
            readout_bias[o] += row.iter().zip(&beta).map(|(w, b)| w * b).sum::<f32>();
        }
        let out_bias = read(vars, "head.out.bias", &[1])?;
        Ok(Self {
            nodes: k,
            hidden: h,
            message: msg,
            rounds: config.rounds,
            latent,
            score_hidden: sh,
            edges,
            groups,
            combine: spec.readout.combine,
            table_weight,
            half_gap,
            message_bias,
            hh_rowsum,
            hh_bias: read(vars, "gnn.gru.bias_hh", &[3 * h])?,
            ih_weight: transpose(&ih, 3 * h, msg),
            ih_bias: read(vars, "gnn.gru.bias_ih", &[3 * h])?,
            psi,
            readout_weight,
            readout_bias,
            head_weight: transpose(&read(vars, "head.hidden.weight", &[sh, latent])?, sh, latent),
            head_bias: read(vars, "head.hidden.bias", &[sh])?,
            out_weight: read(vars, "head.out.weight", &[1, sh])?,
            out_bias: out_bias.first().copied().unwrap_or(0.0),
        })
    }

    /// Nodes per candidate.
    pub(crate) fn node_count(&self) -> usize {
        self.nodes
    }

    /// Scores `[m]` and latents `[m, latent]` for `m = candidates.len() / k` candidates over
    /// `[count, h]` embeddings (sizes and indices already checked by the caller).
    pub(crate) fn forward(&self, embeddings: &[f32], count: usize, candidates: &[u32]) -> (Vec<f32>, Vec<f32>) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above), the only requirement of a
            // `target_feature` function; `forward_wide` is `forward_impl` compiled with it.
            return unsafe { self.forward_wide(embeddings, count, candidates) };
        }
        self.forward_impl(embeddings, count, candidates)
    }

    /// [`Graph::forward`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn forward_wide(&self, embeddings: &[f32], count: usize, candidates: &[u32]) -> (Vec<f32>, Vec<f32>) {
        self.forward_impl(embeddings, count, candidates)
    }

    /// The body of [`Graph::forward`], inlined into each instruction-set variant.
    #[inline(always)]
    fn forward_impl(&self, embeddings: &[f32], count: usize, candidates: &[u32]) -> (Vec<f32>, Vec<f32>) {
        let (k, h) = (self.nodes, self.hidden);
        let m = candidates.len() / k;
        let mut scores = vec![0.0; m];
        let mut latent = vec![0.0; m * self.latent];
        let mut nodes = Table::default();
        if self.rounds > 0 {
            self.table(embeddings, count, &mut Vec::new(), &mut nodes);
        }
        let mut block = Table::default();
        let mut s = Scratch::default();
        let identity: Vec<u32> = (0..(k * BLOCK) as u32).collect();
        for start in (0..m).step_by(BLOCK) {
            let b = BLOCK.min(m - start);
            let rows = k * b;
            // Node-major gather: row i·b + c ← embedding of node i of candidate start + c.
            s.map.resize(rows, 0);
            for (c, candidate) in candidates[start * k..(start + b) * k].chunks_exact(k).enumerate() {
                for (i, &node) in candidate.iter().enumerate() {
                    s.map[i * b + c] = node;
                }
            }
            s.state.resize(rows * h, 0.0);
            for (row, &node) in s.state.chunks_exact_mut(h).zip(&s.map) {
                row.copy_from_slice(&embeddings[node as usize * h..][..h]);
            }
            for round in 0..self.rounds {
                let (table, map) = if round == 0 {
                    (&nodes, &s.map[..])
                } else {
                    self.table(&s.state, rows, &mut s.centred, &mut block);
                    (&block, &identity[..rows])
                };
                self.messages(b, table, map, &mut s.aggregated);
                s.gates.resize(rows * 3 * h, 0.0);
                matmul(
                    rows,
                    self.message,
                    3 * h,
                    &s.aggregated,
                    self.message,
                    &self.ih_weight,
                    3 * h,
                    &mut s.gates,
                    3 * h,
                    false,
                );
                self.gru(table, map, &s.gates, &mut s.state);
            }
            self.readout(
                b,
                &mut s,
                &mut scores[start..start + b],
                &mut latent[start * self.latent..(start + b) * self.latent],
            );
        }
        (scores, latent)
    }

    /// Table rows of `rows` states `[rows, h]` into `out` (`centred` is scratch).
    #[inline(always)]
    fn table(&self, states: &[f32], rows: usize, centred: &mut Vec<f32>, out: &mut Table) {
        let (h, msg) = (self.hidden, self.message);
        let width = 2 * msg + 3 * h;
        centred.clear();
        centred.extend_from_slice(&states[..rows * h]);
        out.mean.resize(rows, 0.0);
        out.m2.resize(rows, 0.0);
        for ((row, mean), m2) in centred.chunks_exact_mut(h).zip(&mut out.mean).zip(&mut out.m2) {
            (*mean, *m2) = mean_m2(row);
            row.iter_mut().for_each(|v| *v -= *mean);
        }
        out.rows.resize(rows * width, 0.0);
        matmul(rows, h, width, centred, h, &self.table_weight, width, &mut out.rows, width, false);
        for (row, &mean) in out.rows.chunks_exact_mut(width).zip(&out.mean) {
            let gh = &mut row[2 * msg..];
            for ((v, &sum), &bias) in gh.iter_mut().zip(&self.hh_rowsum).zip(&self.hh_bias) {
                *v += mean * sum + bias;
            }
        }
    }

    /// Summed incoming messages `[k·b, msg]` of a block; state row `q` has table row `map[q]`.
    #[inline(always)]
    fn messages(&self, b: usize, table: &Table, map: &[u32], aggregated: &mut Vec<f32>) {
        let (h, msg) = (self.hidden, self.message);
        let width = 2 * msg + 3 * h;
        aggregated.clear();
        aggregated.resize(self.nodes * b * msg, 0.0);
        let (half_h, two_h) = (0.5 * h as f32, 2.0 * h as f32);
        let (gap, bias) = (&self.half_gap[..msg], &self.message_bias[..msg]);
        for &(receiver, sender) in &self.edges {
            for c in 0..b {
                let (r, s) = (map[receiver * b + c] as usize, map[sender * b + c] as usize);
                let delta = table.mean[r] - table.mean[s];
                let variance = (table.m2[r] + table.m2[s] + delta * delta * half_h) / two_h;
                let scale = 1.0 / (variance + LN_EPS).sqrt();
                let p = &table.rows[r * width..][..msg];
                let q = &table.rows[s * width + msg..][..msg];
                let out = &mut aggregated[(receiver * b + c) * msg..][..msg];
                for o in 0..msg {
                    out[o] += leaky(scale * (p[o] + q[o] + delta * gap[o]) + bias[o]);
                }
            }
        }
    }

    /// `h ← GRUCell(m, h)` for every state row, from `W_ih·m` in `gates` and `W_hh·h + b_hh`
    /// in the table.
    #[inline(always)]
    fn gru(&self, table: &Table, map: &[u32], gates: &[f32], state: &mut [f32]) {
        let (h, msg) = (self.hidden, self.message);
        let width = 2 * msg + 3 * h;
        let (bir, biz, bin) = (&self.ih_bias[..h], &self.ih_bias[h..2 * h], &self.ih_bias[2 * h..3 * h]);
        for ((s, gi), &t) in state.chunks_exact_mut(h).zip(gates.chunks_exact(3 * h)).zip(map) {
            let gh = &table.rows[t as usize * width + 2 * msg..][..3 * h];
            let (ir, iz, inn) = (&gi[..h], &gi[h..2 * h], &gi[2 * h..3 * h]);
            let (hr, hz, hn) = (&gh[..h], &gh[h..2 * h], &gh[2 * h..3 * h]);
            let s = &mut s[..h];
            for j in 0..h {
                let reset = sigmoid(ir[j] + bir[j] + hr[j]);
                let update = sigmoid(iz[j] + biz[j] + hz[j]);
                let new = tanh(inn[j] + bin[j] + reset * hn[j]);
                s[j] = new + update * (s[j] - new);
            }
        }
    }

    /// Grouped readout, latent and score of the block's `b` candidates.
    #[inline(always)]
    fn readout(&self, b: usize, s: &mut Scratch, scores: &mut [f32], latent: &mut [f32]) {
        let h = self.hidden;
        let width = match self.combine {
            ReadoutCombine::Concatenate => self.groups.len() * h,
            ReadoutCombine::SharedSum => h,
        };
        let state = &s.state;
        let node = |i: usize, c: usize| &state[(i * b + c) * h..][..h];
        s.pooled.clear();
        s.pooled.resize(b * width, 0.0);
        match &self.psi {
            Some((weight, bias)) if self.combine == ReadoutCombine::SharedSum => {
                // Group sums `[G·b, h]` (group-major), ψ = leaky(Linear), summed over groups.
                let g = self.groups.len();
                s.sums.clear();
                s.sums.resize(g * b * h, 0.0);
                for (gi, members) in self.groups.iter().enumerate() {
                    for c in 0..b {
                        let target = &mut s.sums[(gi * b + c) * h..][..h];
                        for &i in members {
                            target.iter_mut().zip(node(i, c)).for_each(|(t, v)| *t += v);
                        }
                    }
                }
                s.mapped.resize(g * b * h, 0.0);
                for row in s.mapped.chunks_exact_mut(h) {
                    row.copy_from_slice(bias);
                }
                matmul(g * b, h, h, &s.sums, h, weight, h, &mut s.mapped, h, true);
                for (q, row) in s.mapped.chunks_exact(h).enumerate() {
                    let target = &mut s.pooled[(q % b) * h..][..h];
                    target.iter_mut().zip(row).for_each(|(t, &v)| *t += leaky(v));
                }
            }
            _ => {
                for c in 0..b {
                    for (gi, members) in self.groups.iter().enumerate() {
                        let target = &mut s.pooled[c * width + gi * h..][..h];
                        for &i in members {
                            target.iter_mut().zip(node(i, c)).for_each(|(t, v)| *t += v);
                        }
                    }
                }
            }
        }
        for row in s.pooled.chunks_exact_mut(width) {
            normalise(row);
        }
        let (l, sh) = (self.latent, self.score_hidden);
        for row in latent.chunks_exact_mut(l) {
            row.copy_from_slice(&self.readout_bias);
        }
        matmul(b, width, l, &s.pooled, width, &self.readout_weight, l, latent, l, true);
        latent.iter_mut().for_each(|v| *v = leaky(*v));
        s.head.resize(b * sh, 0.0);
        for row in s.head.chunks_exact_mut(sh) {
            row.copy_from_slice(&self.head_bias);
        }
        matmul(b, l, sh, latent, l, &self.head_weight, sh, &mut s.head, sh, true);
        for (score, row) in scores.iter_mut().zip(s.head.chunks_exact(sh)) {
            *score = self.out_bias + row.iter().zip(&self.out_weight).map(|(&v, &w)| v.max(0.0) * w).sum::<f32>();
        }
    }
}

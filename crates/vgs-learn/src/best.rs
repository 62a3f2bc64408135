//! Keeping the best weights of a kernel's training run, judged by the objective itself.
//!
//! **Why (measured on rendered Insertion, p2p).** With the default objective the true
//! association *is* the optimum there (oracle: truth 37.8, trained top-1 36.3–38.3), and
//! training reaches it (demo Acc 70–93 %). But Adam keeps moving. On seed 3 the selection was
//! right at iteration 200 (demo Acc 80 %, batch `J` ≈ 0.4). By iteration 400 it had drifted to
//! 0 % (`J` ≈ 0.1). So the trainer keeps the weights with the highest running mean of the batch
//! objective `J` over the last `window` iterations and hands those back at the end of the
//! kernel. No label is involved: it is model selection by the training objective.
//!
//! The window is `min(best_window, iterations / 8)` (at least 1), so short runs select too. The
//! state (the window's `J` values, the best mean, its iteration and weights) travels in the
//! checkpoints, so a resumed run selects exactly as an uninterrupted one.

use std::collections::{BTreeMap, HashMap, VecDeque};

use candle_core::Tensor;
use serde::{Deserialize, Serialize};
use vgs_model::KernelNet;

use crate::error::Result;

/// The serialisable part of [`BestWeights`] (in `checkpoint.json`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct BestState {
    /// The last `window` batch objectives, oldest first.
    pub recent: Vec<f64>,
    /// The best running mean so far.
    pub best_mean: Option<f64>,
    /// Iterations done (1-based count) when it was reached.
    pub best_iteration: usize,
}

/// Tracks the running mean of `J` and a copy of the weights at its best.
#[derive(Debug, Clone)]
pub struct BestWeights {
    window: usize,
    recent: VecDeque<f64>,
    best_mean: Option<f64>,
    best_iteration: usize,
    weights: Option<BTreeMap<String, Tensor>>,
}

/// Prefix of the best weights' tensor names in a checkpoint file.
pub const TENSOR_PREFIX: &str = "best.";

impl BestWeights {
    /// A fresh tracker for a run of `iterations` with the configured `best_window`.
    pub fn new(best_window: usize, iterations: usize) -> Self {
        let window = best_window.min(iterations / 8).max(1);
        Self { window, recent: VecDeque::new(), best_mean: None, best_iteration: 0, weights: None }
    }

    /// The window length in iterations.
    pub fn window(&self) -> usize {
        self.window
    }

    /// Iterations done when the best mean was reached (0: none yet).
    pub fn best_iteration(&self) -> usize {
        self.best_iteration
    }

    /// Records iteration `done`'s batch objective; copies `net`'s weights when the running
    /// mean over a full window is the best so far.
    pub fn observe(&mut self, done: usize, objective: f64, net: &KernelNet) -> Result<()> {
        self.recent.push_back(objective);
        while self.recent.len() > self.window {
            self.recent.pop_front();
        }
        if self.recent.len() < self.window {
            return Ok(());
        }
        let mean = self.recent.iter().sum::<f64>() / self.window as f64;
        if mean.is_finite() && self.best_mean.is_none_or(|best| mean > best) {
            let mut copy = BTreeMap::new();
            for (name, var) in net.vars() {
                copy.insert(name.clone(), var.as_tensor().copy()?);
            }
            self.weights = Some(copy);
            self.best_mean = Some(mean);
            self.best_iteration = done;
        }
        Ok(())
    }

    /// Puts the best weights back into `net` (nothing when no window was ever full).
    pub fn restore(&self, net: &KernelNet) -> Result<()> {
        if let Some(weights) = &self.weights {
            for (name, var) in net.vars() {
                if let Some(t) = weights.get(name) {
                    var.set(t)?;
                }
            }
        }
        Ok(())
    }

    /// The state for a checkpoint, and the tensors (named [`TENSOR_PREFIX`]`NAME`).
    pub fn to_checkpoint(&self) -> (BestState, HashMap<String, Tensor>) {
        let state = BestState {
            recent: self.recent.iter().copied().collect(),
            best_mean: self.best_mean,
            best_iteration: self.best_iteration,
        };
        let tensors =
            self.weights.iter().flatten().map(|(name, t)| (format!("{TENSOR_PREFIX}{name}"), t.clone())).collect();
        (state, tensors)
    }

    /// The tracker as a checkpoint left it (`tensors`: the checkpoint file's tensors).
    pub fn from_checkpoint(
        best_window: usize,
        iterations: usize,
        state: &BestState,
        tensors: &HashMap<String, Tensor>,
    ) -> Self {
        let mut best = Self::new(best_window, iterations);
        best.recent = state.recent.iter().copied().collect();
        best.best_mean = state.best_mean;
        best.best_iteration = state.best_iteration;
        let weights: BTreeMap<String, Tensor> = tensors
            .iter()
            .filter_map(|(name, t)| name.strip_prefix(TENSOR_PREFIX).map(|n| (n.to_string(), t.clone())))
            .collect();
        best.weights = (!weights.is_empty()).then_some(weights);
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objective::tests::small_net;

    fn first_weight(net: &KernelNet) -> Vec<f32> {
        let (_, var) = net.vars().iter().next().unwrap();
        var.as_tensor().flatten_all().unwrap().to_vec1().unwrap()
    }

    /// The running mean over the window picks the weights of its best stretch, survives a
    /// checkpoint round trip, and is put back by `restore`.
    #[test]
    fn the_best_running_mean_is_kept_and_restored() {
        let net = small_net();
        let mut best = BestWeights::new(50, 16); // window = 16 / 8 = 2
        assert_eq!(best.window(), 2);
        let (_, var) = net.vars().iter().next().unwrap();
        let shape = var.dims().to_vec();
        let set =
            |value: f32| var.set(&Tensor::full(value, shape.as_slice(), &candle_core::Device::Cpu).unwrap()).unwrap();
        // J per iteration: the best two-iteration mean is iterations 3–4 (0.5 + 0.9).
        for (done, (j, w)) in
            [(0.1, 1.0), (0.2, 2.0), (0.5, 3.0), (0.9, 4.0), (0.0, 5.0), (0.3, 6.0)].into_iter().enumerate()
        {
            set(w);
            best.observe(done + 1, j, &net).unwrap();
        }
        assert_eq!(best.best_iteration(), 4);
        let (state, tensors) = best.to_checkpoint();
        assert_eq!(state.recent, vec![0.0, 0.3]);
        let again = BestWeights::from_checkpoint(50, 16, &state, &tensors);
        assert_eq!(again.best_iteration(), 4);
        again.restore(&net).unwrap();
        assert!(first_weight(&net).iter().all(|&v| v == 4.0));
        // Nothing kept yet: restore leaves the weights alone.
        set(7.0);
        BestWeights::new(50, 16).restore(&net).unwrap();
        assert!(first_weight(&net).iter().all(|&v| v == 7.0));
    }
}

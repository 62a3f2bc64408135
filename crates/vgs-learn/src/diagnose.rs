//! Ground-truth diagnostics during training (ALGORITHM.md §9): top-1 accuracy on demo frames
//! and the rank of the best correct association among all candidates.
//!
//! Truth is a caller-supplied predicate `truth(frame, kernel, points) → bool` (points in kernel
//! role order, pixels), e.g. the region test of `vgs_sim::truth`.

use serde::{Deserialize, Serialize};
use vgs_geometry::Point2;
use vgs_model::KernelNet;

use crate::data::KernelFrame;
use crate::error::Result;
use crate::infer::{fused_relevance, relevance};

/// Is the association with these points correct on frame `frame` for kernel `kernel`?
pub type TruthFn<'a> = &'a (dyn Fn(usize, usize, &[Point2<f64>]) -> bool + Sync);

/// What the diagnostics measured.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// Frames evaluated.
    pub frames: usize,
    /// Top-1 accuracy, percent.
    pub acc: f64,
    /// Mean (1-based) rank of the best-ranked correct candidate, over frames that have one.
    pub mean_true_rank: f64,
    /// Median of the same ranks.
    pub median_true_rank: f64,
    /// Frames with no correct candidate at all.
    pub frames_without_truth: usize,
    /// `‖E‖` of the top-1 association on the last evaluated frame (pixels).
    pub final_error_px: f64,
}

/// Evaluates every `stride`-th frame of `frames` (whose demo indices are `first + i`).
pub fn diagnose(
    net: &KernelNet,
    kernel: usize,
    frames: &[&KernelFrame],
    truth: TruthFn<'_>,
    stride: usize,
) -> Result<Diagnosis> {
    let (mut correct, mut ranks, mut without, mut evaluated, mut final_error) = (0, Vec::new(), 0, 0, f64::NAN);
    // A CPU network is scored on the fused path (a snapshot of its current weights, the same
    // scores to ≈ 1e-6): the diagnoses that `vgs learn` shows every 25 iterations took ≈ 10 %
    // of Sorting's training time on candle (BENCHMARKS.md, session 14).
    let fused = match net.device().is_cpu() {
        true => Some(net.fused()?),
        false => None,
    };
    for (t, frame) in frames.iter().enumerate().step_by(stride.max(1)) {
        evaluated += 1;
        let g = match &fused {
            Some(fused) => fused_relevance(fused, frame)?,
            None => relevance(net, frame)?,
        };
        if g.is_empty() {
            without += 1;
            continue;
        }
        let order = vgs_geometry::select::top_p_indices(&g, g.len());
        let rank = order.iter().position(|&c| truth(t, kernel, &frame.candidate_points(c)));
        match rank {
            Some(0) => correct += 1,
            None => without += 1,
            _ => {}
        }
        if let Some(r) = rank {
            ranks.push((r + 1) as f64);
        }
        final_error = f64::from(frame.norms[order[0]]);
    }
    ranks.sort_by(f64::total_cmp);
    let mean = if ranks.is_empty() { f64::NAN } else { ranks.iter().sum::<f64>() / ranks.len() as f64 };
    let median = ranks.get(ranks.len() / 2).copied().unwrap_or(f64::NAN);
    Ok(Diagnosis {
        frames: evaluated,
        acc: if evaluated == 0 { f64::NAN } else { 100.0 * correct as f64 / evaluated as f64 },
        mean_true_rank: mean,
        median_true_rank: median,
        frames_without_truth: without,
        final_error_px: final_error,
    })
}

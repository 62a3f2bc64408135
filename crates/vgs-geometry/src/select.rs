//! Select-out on plain slices (ALGORITHM.md §3.5): relevance `g = softmax(b)` over a frame's
//! candidates, the top-`p` alternatives, and the residual sum of weights
//! `RSW = 1 − Σ_{j∈top-p} g_j`.
//!
//! The softmax subtracts the maximum score before exponentiating, so any finite scores work
//! (no overflow at `b = 1000`). A score of `−∞` is allowed and gets relevance 0 (a masked
//! candidate); NaN or `+∞` is an error. Ranking breaks ties by the lower index, so results are
//! deterministic; NaN weights rank last.

use std::cmp::Ordering;

use crate::geometry_error::GeometryError;

/// Numerically stable softmax. Empty in → empty out. Errors: a NaN or `+∞` score, or every
/// score `−∞` (no mass to distribute).
pub fn softmax(scores: &[f64]) -> Result<Vec<f64>, GeometryError> {
    if scores.iter().any(|b| b.is_nan() || *b == f64::INFINITY) {
        return Err(GeometryError::NonFinite { what: "relevance score" });
    }
    if scores.is_empty() {
        return Ok(Vec::new());
    }
    let max = scores.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if max == f64::NEG_INFINITY {
        return Err(GeometryError::NonFinite { what: "relevance scores (all −∞)" });
    }
    let exps: Vec<f64> = scores.iter().map(|b| (b - max).exp()).collect();
    let total: f64 = exps.iter().sum();
    Ok(exps.into_iter().map(|e| e / total).collect())
}

/// Indices of the `p` largest weights, largest first (ties: lower index first; NaN last).
/// `p` larger than the slice returns every index.
pub fn top_p_indices(weights: &[f64], p: usize) -> Vec<usize> {
    let by_rank = |&i: &usize, &j: &usize| -> Ordering {
        let key = |x: f64| if x.is_nan() { f64::NEG_INFINITY } else { x };
        key(weights[j]).total_cmp(&key(weights[i])).then(weights[i].is_nan().cmp(&weights[j].is_nan())).then(i.cmp(&j))
    };
    let mut order: Vec<usize> = (0..weights.len()).collect();
    let p = p.min(order.len());
    if p == 0 {
        return Vec::new();
    }
    if p < order.len() {
        order.select_nth_unstable_by(p - 1, by_rank);
        order.truncate(p);
    }
    order.sort_unstable_by(by_rank);
    order
}

/// The index of the largest weight (`top_p_indices(weights, 1)`), `None` when empty.
pub fn argmax(weights: &[f64]) -> Option<usize> {
    top_p_indices(weights, 1).first().copied()
}

/// Residual sum of weights: `1 − Σ` of the `p` largest relevances (the mass outside the
/// selected alternatives). For a softmax output it lies in `[0, 1]`; `p = 0` gives 1.
pub fn residual_sum_of_weights(relevance: &[f64], p: usize) -> f64 {
    let selected: f64 = top_p_indices(relevance, p).into_iter().map(|i| relevance[i]).sum();
    1.0 - selected
}

#[cfg(test)]
mod tests {
    use approx::assert_abs_diff_eq;
    use proptest::prelude::*;

    use super::*;

    #[test]
    fn appendix_a_3_select_out() {
        let g = softmax(&[2.0, 0.0, 0.0]).unwrap();
        for (got, want) in g.iter().zip([0.7870, 0.1065, 0.1065]) {
            assert_abs_diff_eq!(*got, want, epsilon = 5e-5);
        }
        assert_eq!(top_p_indices(&g, 1), [0]);
        assert_abs_diff_eq!(residual_sum_of_weights(&g, 1), 0.2130, epsilon = 5e-5);
        assert_abs_diff_eq!(residual_sum_of_weights(&g, 3), 0.0, epsilon = 1e-15);
        assert_eq!(residual_sum_of_weights(&g, 0), 1.0);
    }

    #[test]
    fn softmax_is_stable_and_masks() {
        let g = softmax(&[1000.0, 1000.0, f64::NEG_INFINITY]).unwrap();
        assert_eq!(g, [0.5, 0.5, 0.0]);
        assert!(softmax(&[]).unwrap().is_empty());
        assert!(softmax(&[1.0, f64::NAN]).is_err());
        assert!(softmax(&[f64::INFINITY]).is_err());
        assert!(softmax(&[f64::NEG_INFINITY; 2]).is_err());
    }

    #[test]
    fn ranking_is_deterministic() {
        let w = [0.1, 0.4, f64::NAN, 0.4, 0.05];
        assert_eq!(top_p_indices(&w, 3), [1, 3, 0]);
        assert_eq!(top_p_indices(&w, 10), [1, 3, 0, 4, 2]);
        assert_eq!(top_p_indices(&w, 0), Vec::<usize>::new());
        assert_eq!(argmax(&w), Some(1));
        assert_eq!(argmax(&[]), None);
    }

    proptest! {
        #[test]
        fn softmax_sums_to_one_and_top_p_matches_a_sort(
            scores in prop::collection::vec(-50.0..50.0_f64, 1..200),
            p in 0usize..20,
        ) {
            let g = softmax(&scores).unwrap();
            prop_assert!((g.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            let mut sorted = g.clone();
            sorted.sort_by(|a, b| b.total_cmp(a));
            let expected: f64 = sorted.iter().take(p).sum();
            prop_assert!((residual_sum_of_weights(&g, p) - (1.0 - expected)).abs() < 1e-12);
        }
    }
}

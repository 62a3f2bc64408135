//! Evaluation metrics (ALGORITHM.md §5.4).
//!
//! * [`acc`]: `100 · M / N` percent of frames whose top-1 association is correct.
//! * [`con_acc`]: lag-`k` Pearson autocorrelation of the error-norm series `‖e_t‖`
//!   (pandas `Series.autocorr(lag = k)` semantics), the estimator §5.4 recommends: the series
//!   `A = x_1..x_{N−k}` against `B = x_{1+k}..x_N`, each centred on its own mean. Not the
//!   textbook ACF, which is biased towards 0 on short trending series.
//!
//! Undefined cases return NaN ("n/a" in the tables) rather than an error, so a table can be
//! filled without special cases: no frames for `acc`; for `con_acc` `N ≤ k + 2`, either of
//! `A`, `B` constant (variance 0, tested exactly: all values equal), or a non-finite value.

/// Percentage of `true` entries, `100 · M / N`; NaN for an empty slice.
pub fn acc(correct: &[bool]) -> f64 {
    if correct.is_empty() {
        return f64::NAN;
    }
    let hits = correct.iter().filter(|&&c| c).count();
    100.0 * hits as f64 / correct.len() as f64
}

/// Lag-`k` Pearson autocorrelation of `series` (module docs for the NaN cases).
pub fn con_acc(series: &[f64], k: usize) -> f64 {
    let n = series.len();
    if n <= k.saturating_add(2) || series.iter().any(|x| !x.is_finite()) {
        return f64::NAN;
    }
    let (head, tail) = (&series[..n - k], &series[k..]);
    if is_constant(head) || is_constant(tail) {
        return f64::NAN;
    }
    let (mean_head, mean_tail) = (mean(head), mean(tail));
    let (mut cross, mut var_head, mut var_tail) = (0.0, 0.0, 0.0);
    for (a, b) in head.iter().zip(tail) {
        let (da, db) = (a - mean_head, b - mean_tail);
        cross += da * db;
        var_head += da * da;
        var_tail += db * db;
    }
    (cross / (var_head * var_tail).sqrt()).clamp(-1.0, 1.0)
}

fn mean(xs: &[f64]) -> f64 {
    xs.iter().sum::<f64>() / xs.len() as f64
}

fn is_constant(xs: &[f64]) -> bool {
    xs.windows(2).all(|w| w[0] == w[1])
}

#[cfg(test)]
mod tests {
    use approx::assert_abs_diff_eq;

    use super::*;

    #[test]
    fn acc_is_a_percentage() {
        assert_eq!(acc(&[true, false, true, true]), 75.0);
        assert_eq!(acc(&[false; 3]), 0.0);
        assert!(acc(&[]).is_nan());
    }

    #[test]
    fn appendix_a_5_con_acc() {
        let x = [10.0, 9.0, 8.0, 8.0, 6.0, 5.0, 5.0, 3.0, 2.0, 1.0];
        assert_abs_diff_eq!(con_acc(&x, 2), 0.95808, epsilon = 1e-5);
        assert!(con_acc(&[4.2; 10], 2).is_nan());
        assert!(con_acc(&[0.1; 10], 2).is_nan());
    }

    #[test]
    fn con_acc_edge_cases() {
        // N ≤ k + 2: too few pairs.
        assert!(con_acc(&[1.0, 2.0, 3.0, 4.0], 2).is_nan());
        // N = k + 3: three pairs, a straight line correlates perfectly.
        assert_abs_diff_eq!(con_acc(&[1.0, 2.0, 3.0, 4.0, 5.0], 2), 1.0, epsilon = 1e-15);
        assert!(con_acc(&[1.0, 2.0, f64::NAN, 4.0, 5.0, 6.0], 1).is_nan());
        assert!(con_acc(&[], usize::MAX).is_nan());
        // Alternating series at lag 1: perfectly anti-correlated.
        assert_abs_diff_eq!(con_acc(&[1.0, 3.0, 1.0, 3.0, 1.0, 3.0], 1), -1.0, epsilon = 1e-15);
        // Tail constant (B has zero variance) while the head is not.
        assert!(con_acc(&[0.0, 5.0, 5.0, 5.0, 5.0], 1).is_nan());
    }
}

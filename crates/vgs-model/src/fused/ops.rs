//! The dense kernels of the fused path: one safe matrix-product wrapper, a vectorisable `exp`
//! (and the sigmoid, tanh and leaky ReLU built on it), and row statistics for layer norm.
//!
//! Matrix products go to `matrixmultiply::sgemm` (runtime-dispatched AVX-512 / AVX2+FMA
//! kernels, single-threaded). Measured on this project's 2-core Xeon VM, single thread, for
//! the shapes this path uses (`m × k · k × n`): `512×32·32×160` 123 GFLOP/s with
//! `matrixmultiply` vs 76 with `gemm` 0.19 (candle's) vs ≈ 15 for a plain-Rust loop compiled
//! for the default `x86-64` target; `256×32·32×96` 116 vs 79; `64×144·144×32` 60 vs 52. Only
//! for very narrow products (`n = 8`, the first convolution) was `gemm` faster (25 vs 15
//! GFLOP/s), too small a share of the frame to carry a second dependency.

/// `c[m×n] = a[m×k]·b[k×n]` (or `+=` when `accumulate`), all row-major with the given row
/// strides (`lda ≥ k`, `ldb ≥ n`, `ldc ≥ n`).
///
/// The slices must cover the matrices; this is checked (a violated check is a bug of this
/// module, never a consequence of user input: every caller derives the sizes from validated
/// configurations and its own buffers).
#[allow(clippy::too_many_arguments)]
pub(crate) fn matmul(
    m: usize,
    k: usize,
    n: usize,
    a: &[f32],
    lda: usize,
    b: &[f32],
    ldb: usize,
    c: &mut [f32],
    ldc: usize,
    accumulate: bool,
) {
    if m == 0 || n == 0 {
        return;
    }
    assert!(lda >= k && ldb >= n && ldc >= n, "matmul: row strides shorter than rows");
    assert!(c.len() >= (m - 1) * ldc + n, "matmul: output slice too short");
    if k == 0 {
        if !accumulate {
            for row in c.chunks_mut(ldc).take(m) {
                row[..n].fill(0.0);
            }
        }
        return;
    }
    assert!(a.len() >= (m - 1) * lda + k, "matmul: left slice too short");
    assert!(b.len() >= (k - 1) * ldb + n, "matmul: right slice too short");
    let beta = if accumulate { 1.0 } else { 0.0 };
    // SAFETY: the asserts above guarantee that every element sgemm reads (a: rows < m,
    // columns < k; b: rows < k, columns < n) and writes (c: rows < m, columns < n) lies inside
    // its slice; `c` is borrowed mutably, so it aliases neither `a` nor `b`; the strides are
    // positive and `ldc ≥ n`, so no two elements of `c` alias each other.
    unsafe {
        matrixmultiply::sgemm(
            m,
            k,
            n,
            1.0,
            a.as_ptr(),
            lda as isize,
            1,
            b.as_ptr(),
            ldb as isize,
            1,
            beta,
            c.as_mut_ptr(),
            ldc as isize,
            1,
        );
    }
}

/// `e^x` to about 2 ulp for `x ∈ [−87, 88]` (clamped outside), written with plain arithmetic
/// and bit operations only so that loops over it vectorise: Cody–Waite reduction `x = n·ln 2 + r`
/// with `|r| ≤ ln 2 / 2`, a degree-6 Taylor polynomial for `e^r` (truncation ≤ 1.2e-7 relative),
/// and `2^n` assembled in the exponent bits.
#[inline(always)]
pub(crate) fn exp(x: f32) -> f32 {
    const LOG2E: f32 = std::f32::consts::LOG2_E;
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    // 1.5·2²³: adding it rounds to an integer held in the low mantissa bits.
    const ROUND: f32 = 12_582_912.0;
    let x = x.clamp(-87.0, 88.0);
    let shifted = x * LOG2E + ROUND;
    let n = shifted - ROUND;
    let r = (x - n * LN2_HI) - n * LN2_LO;
    let p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0 + r * (1.0 / 720.0))))));
    // bits(shifted) = bits(ROUND) + n for |n| < 2²², so the biased exponent n + 127 is
    // bits(shifted) − bits(ROUND) + 127 (in 1..=254 after the clamp).
    let biased = shifted.to_bits().wrapping_sub(ROUND.to_bits()).wrapping_add(127);
    p * f32::from_bits(biased << 23)
}

/// The logistic function `1 / (1 + e^{−x})`.
#[inline(always)]
pub(crate) fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + exp(-x))
}

/// `tanh x = 1 − 2 / (1 + e^{2x})` (absolute error ≈ 1e-7).
#[inline(always)]
pub(crate) fn tanh(x: f32) -> f32 {
    1.0 - 2.0 / (1.0 + exp(2.0 * x))
}

/// Leaky ReLU with slope [`crate::layers::LEAKY_SLOPE`] (a select, so it vectorises).
#[inline(always)]
pub(crate) fn leaky(x: f32) -> f32 {
    const SLOPE: f32 = crate::layers::LEAKY_SLOPE as f32;
    if x > 0.0 {
        x
    } else {
        SLOPE * x
    }
}

/// Layer-norm epsilon (the same as [`crate::layers::LayerNorm`]).
pub(crate) const LN_EPS: f32 = 1e-5;

/// Mean and sum of squared deviations of `row` (two passes).
#[inline(always)]
pub(crate) fn mean_m2(row: &[f32]) -> (f32, f32) {
    let len = row.len().max(1) as f32;
    let mean = row.iter().sum::<f32>() / len;
    let m2 = row.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>();
    (mean, m2)
}

/// Normalises `row` in place to zero mean and unit (biased) variance, `ε` = [`LN_EPS`]; the
/// affine part is left to the caller (usually folded into the next linear map).
#[inline(always)]
pub(crate) fn normalise(row: &mut [f32]) {
    let (mean, m2) = mean_m2(row);
    let inv = 1.0 / (m2 / row.len().max(1) as f32 + LN_EPS).sqrt();
    for v in row.iter_mut() {
        *v = (*v - mean) * inv;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_is_accurate_over_the_range_used() {
        let mut worst: f64 = 0.0;
        let mut x = -87.0f32;
        while x < 88.0 {
            let exact = (x as f64).exp();
            worst = worst.max(((exp(x) as f64) - exact).abs() / exact);
            x += 0.0137;
        }
        assert!(worst < 5e-7, "relative error {worst}");
        assert_eq!(exp(-1000.0), exp(-87.0));
        assert!(exp(1000.0).is_finite());
    }

    #[test]
    fn sigmoid_and_tanh_match_the_standard_library() {
        for i in -2000..2000 {
            let x = i as f32 * 0.01;
            assert!((sigmoid(x) - 1.0 / (1.0 + (-x).exp())).abs() < 1e-6, "{x}");
            assert!((tanh(x) - x.tanh()).abs() < 1e-6, "{x}");
        }
        assert_eq!(tanh(100.0), 1.0);
        assert_eq!(tanh(-100.0), -1.0);
    }

    #[test]
    fn matmul_matches_a_plain_loop_with_strides() {
        let (m, k, n) = (5, 3, 4);
        let a: Vec<f32> = (0..m * 4).map(|i| i as f32 * 0.5 - 3.0).collect(); // lda 4
        let b: Vec<f32> = (0..k * 6).map(|i| (i % 7) as f32 - 2.0).collect(); // ldb 6
        let mut c = vec![1.0f32; m * 5]; // ldc 5
        matmul(m, k, n, &a, 4, &b, 6, &mut c, 5, true);
        for i in 0..m {
            for j in 0..n {
                let expected: f32 = 1.0 + (0..k).map(|t| a[i * 4 + t] * b[t * 6 + j]).sum::<f32>();
                assert!((c[i * 5 + j] - expected).abs() < 1e-5);
            }
            assert_eq!(c[i * 5 + 4], 1.0, "padding column untouched");
        }
        matmul(m, 0, n, &a, 4, &b, 6, &mut c, 5, false);
        assert!(c.chunks(5).all(|row| row[..4].iter().all(|&v| v == 0.0)));
    }
}

//! InMaxEnt IRL likelihood of one transition (ALGORITHM.md §4.2), in closed form and by
//! Monte Carlo.
//!
//! Alternative rewards `r ~ TN(r*, σ0², [−1, 1])`, `Z = E[exp(r)]`, per-transition
//! log-likelihood `ℓ(r*) = r* − log Z(r*)`. With `a = (−1 − r*)/σ0`, `b = (1 − r*)/σ0`,
//! `D0 = Φ(b) − Φ(a)`, `D1 = Φ(b − σ0) − Φ(a − σ0)`:
//!
//! ```text
//! log Z = r* + σ0²/2 + log D1 − log D0
//! dℓ/dr* = 1 − w = (φ(b−σ0) − φ(a−σ0)) / (σ0·D1) − (φ(b) − φ(a)) / (σ0·D0)
//! ```
//!
//! The gradient of `ℓ` is `(1 − w)·∇r*`, so training back-propagates the surrogate
//! `stopgrad(1 − w)·r*` ([`InMaxEnt::slope`]) and logs `ℓ` ([`InMaxEnt::log_likelihood`]).
//! [`InMaxEnt::monte_carlo`] is the paper's estimator (seeded), used to check the closed form.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// σ0 of P2 (the demonstrator's spread).
pub const DEFAULT_SIGMA0: f64 = 0.55;

/// The likelihood for one σ0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InMaxEnt {
    /// Spread of the alternative rewards (> 0).
    pub sigma0: f64,
}

/// A Monte-Carlo estimate of the likelihood terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct McEstimate {
    /// `log Z`.
    pub log_z: f64,
    /// `ℓ = r* − log Z`.
    pub log_likelihood: f64,
    /// `dℓ/dr*` from the score-function estimate of `∇Z`.
    pub slope: f64,
}

impl Default for InMaxEnt {
    fn default() -> Self {
        Self { sigma0: DEFAULT_SIGMA0 }
    }
}

impl InMaxEnt {
    fn bounds(&self, r_star: f64) -> (f64, f64) {
        ((-1.0 - r_star) / self.sigma0, (1.0 - r_star) / self.sigma0)
    }

    /// `log Z(r*)`, closed form.
    pub fn log_z(&self, r_star: f64) -> f64 {
        let (a, b) = self.bounds(r_star);
        let s = self.sigma0;
        let d0 = normal_cdf_diff(a, b);
        let d1 = normal_cdf_diff(a - s, b - s);
        r_star + s * s / 2.0 + d1.ln() - d0.ln()
    }

    /// `ℓ(r*) = r* − log Z(r*)`, closed form.
    pub fn log_likelihood(&self, r_star: f64) -> f64 {
        r_star - self.log_z(r_star)
    }

    /// `dℓ/dr* = 1 − w`, closed form (positive: ℓ increases with r*).
    pub fn slope(&self, r_star: f64) -> f64 {
        let (a, b) = self.bounds(r_star);
        let s = self.sigma0;
        let d0 = normal_cdf_diff(a, b);
        let d1 = normal_cdf_diff(a - s, b - s);
        (normal_pdf(b - s) - normal_pdf(a - s)) / (s * d1) - (normal_pdf(b) - normal_pdf(a)) / (s * d0)
    }

    /// The paper's estimator with `samples` draws from the truncated normal (rejection
    /// sampling, Box–Muller normals from `seed`).
    pub fn monte_carlo(&self, r_star: f64, samples: usize, seed: u64) -> McEstimate {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (a, b) = self.bounds(r_star);
        let tail = (normal_pdf(b) - normal_pdf(a)) / normal_cdf_diff(a, b);
        let (mut z, mut dz) = (0.0, 0.0);
        let mut drawn = 0;
        while drawn < samples.max(1) {
            let u1: f64 = rng.random_range(f64::MIN_POSITIVE..1.0);
            let u2: f64 = rng.random();
            let normal = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
            let r = r_star + self.sigma0 * normal;
            if !(-1.0..=1.0).contains(&r) {
                continue;
            }
            drawn += 1;
            let x_mu = (r - r_star) / self.sigma0;
            let score = (x_mu + tail) / self.sigma0;
            z += r.exp();
            dz += r.exp() * score;
        }
        let n = drawn as f64;
        let (z, dz) = (z / n, dz / n);
        McEstimate { log_z: z.ln(), log_likelihood: r_star - z.ln(), slope: 1.0 - dz / z }
    }
}

/// Standard normal density φ.
pub fn normal_pdf(x: f64) -> f64 {
    (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt()
}

/// Standard normal distribution function Φ.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// `Φ(b) − Φ(a)` for `a < b`, computed on the tail that keeps precision.
fn normal_cdf_diff(a: f64, b: f64) -> f64 {
    if a > 0.0 {
        normal_cdf(-a) - normal_cdf(-b)
    } else {
        normal_cdf(b) - normal_cdf(a)
    }
}

/// Complementary error function (Chebyshev fit, fractional error < 1.2e-7 everywhere).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98 + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ALGORITHM.md §4.2: r*, ℓ, log Z, dℓ/dr* for σ0 = 0.55.
    const TABLE: [[f64; 4]; 7] = [
        [-1.05, -0.5285, -0.5215, 0.5978],
        [-0.90, -0.4436, -0.4564, 0.5338],
        [-0.50, -0.2646, -0.2354, 0.3673],
        [0.00, -0.1048, 0.1048, 0.3158],
        [0.50, 0.0911, 0.4089, 0.4907],
        [0.90, 0.3218, 0.5782, 0.6571],
        [0.99, 0.3824, 0.6076, 0.6888],
    ];

    #[test]
    fn closed_form_matches_the_table() {
        let m = InMaxEnt::default();
        for [r, l, lz, slope] in TABLE {
            assert!((m.log_likelihood(r) - l).abs() < 1e-4, "ℓ({r}) = {}", m.log_likelihood(r));
            assert!((m.log_z(r) - lz).abs() < 1e-4, "log Z({r}) = {}", m.log_z(r));
            assert!((m.slope(r) - slope).abs() < 1e-4, "slope({r}) = {}", m.slope(r));
        }
    }

    #[test]
    fn monte_carlo_agrees_with_the_closed_form() {
        let m = InMaxEnt::default();
        for (i, [r, l, lz, slope]) in TABLE.into_iter().enumerate() {
            let mc = m.monte_carlo(r, 200_000, 17 + i as u64);
            assert!((mc.log_likelihood - l).abs() < 0.01, "MC ℓ({r}) = {}", mc.log_likelihood);
            assert!((mc.log_z - lz).abs() < 0.01);
            assert!((mc.slope - slope).abs() < 0.01, "MC slope({r}) = {}", mc.slope);
        }
        // Seeded: the same seed gives the same estimate.
        assert_eq!(m.monte_carlo(0.3, 1000, 5), m.monte_carlo(0.3, 1000, 5));
    }

    #[test]
    fn slope_is_the_derivative_of_the_log_likelihood() {
        let m = InMaxEnt { sigma0: 0.3 };
        for r in [-1.08, -0.7, -0.2, 0.1, 0.6, 0.95] {
            let h = 1e-5;
            let numeric = (m.log_likelihood(r + h) - m.log_likelihood(r - h)) / (2.0 * h);
            assert!((numeric - m.slope(r)).abs() < 1e-5, "{r}: {numeric} vs {}", m.slope(r));
        }
    }

    #[test]
    fn normal_functions() {
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-6);
        assert!((normal_cdf(1.959964) - 0.975).abs() < 1e-6);
        assert!((erfc(0.5) - 0.479_500_122).abs() < 1e-6);
    }
}

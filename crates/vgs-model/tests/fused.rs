//! The fused CPU inference path ([`FusedNet`]) computes what the candle path computes.

use candle_core::{Device, Tensor};
use vgs_geometry::KernelKind;
use vgs_model::{CandidateBatch, FrameCandidates, FusedNet, KernelNet, ModelConfig};

/// A small deterministic generator (no candle RNG), uniform in `[−1, 1]`.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    }

    fn below(&mut self, n: usize) -> u32 {
        (((self.next() + 1.0) * 0.5 * n as f32) as u32).min(n as u32 - 1)
    }
}

/// A network whose every tensor — layer-norm scales and offsets included — is random.
fn random_net(kind: KernelKind, config: &ModelConfig, seed: u64) -> KernelNet {
    let net = KernelNet::new(kind, config, &Device::Cpu).unwrap();
    let mut rng = Lcg(seed ^ 0x9E37_79B9_7F4A_7C15);
    for var in net.vars().values() {
        let old: Vec<f32> = var.as_tensor().flatten_all().unwrap().to_vec1().unwrap();
        let new: Vec<f32> = old.iter().map(|v| v * (1.0 + 0.5 * rng.next()) + 0.2 * rng.next()).collect();
        var.set(&Tensor::from_vec(new, var.dims(), &Device::Cpu).unwrap()).unwrap();
    }
    net
}

/// `m` random candidates of `k` nodes out of `n` (repeated nodes allowed when `repeats`).
fn candidates(k: usize, n: usize, m: usize, repeats: bool, rng: &mut Lcg) -> Vec<u32> {
    let mut out = Vec::with_capacity(k * m);
    while out.len() < k * m {
        let c: Vec<u32> = (0..k).map(|_| rng.below(n)).collect();
        let distinct = (0..k).all(|i| (0..i).all(|j| c[i] != c[j]));
        if repeats || distinct {
            out.extend(c);
        }
    }
    out
}

/// Largest absolute difference between the fused and the candle path on one random frame.
fn compare(kind: KernelKind, config: &ModelConfig, seed: u64, n: usize, m: usize, repeats: bool) -> (f32, f32) {
    let net = random_net(kind, config, seed);
    let mut rng = Lcg(seed);
    let s = config.patch_size;
    let patches: Vec<f32> = (0..n * 3 * s * s).map(|_| rng.next()).collect();
    let k = kind.spec().node_count();
    let cand = candidates(k, n, m, repeats, &mut rng);
    let frame = FrameCandidates { indices: &cand, node_offset: 0, node_count: n };
    let batch = CandidateBatch::new(k, &[frame], &Device::Cpu).unwrap();
    let reference = net.score_frame(&patches, n, &batch).unwrap();
    let scores: Vec<f32> = reference.scores.to_vec1().unwrap();
    let latent: Vec<f32> = reference.latent.flatten_all().unwrap().to_vec1().unwrap();
    let fused = FusedNet::new(&net).unwrap().score_frame(&patches, n, &cand).unwrap();
    assert_eq!(fused.scores.len(), m);
    assert_eq!(fused.latent.len(), latent.len());
    assert!(scores.iter().any(|v| (v - scores[0]).abs() > 1e-3), "{kind}: degenerate test, all scores equal");
    let worst = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    (worst(&scores, &fused.scores), worst(&latent, &fused.latent))
}

const KINDS: [(KernelKind, usize); 4] =
    [(KernelKind::P2p, 2), (KernelKind::P2l, 3), (KernelKind::L2l, 4), (KernelKind::P2c, 6)];

#[test]
fn fused_matches_candle_for_2_3_4_and_6_node_kernels() {
    // 300 candidates: two full blocks of 128 and a partial one.
    for (kind, nodes) in KINDS {
        assert_eq!(kind.spec().node_count(), nodes);
        for seed in [1, 2] {
            let (scores, latent) = compare(kind, &ModelConfig::default(), seed, 14, 300, false);
            assert!(scores < 1e-4 && latent < 1e-4, "{kind} seed {seed}: scores {scores:e}, latents {latent:e}");
        }
    }
}

#[test]
fn fused_matches_candle_for_other_sizes_and_round_counts() {
    for rounds in [0, 1, 3] {
        let config = ModelConfig {
            patch_size: 13,
            conv_channels: vec![5, 7],
            hidden: 12,
            message: 9,
            rounds,
            latent: 11,
            score_hidden: 6,
            seed: 4,
        };
        for (kind, _) in KINDS {
            let (scores, latent) = compare(kind, &config, 7 + rounds as u64, 9, 40, true);
            assert!(scores < 1e-4 && latent < 1e-4, "{kind} T = {rounds}: scores {scores:e}, latents {latent:e}");
        }
    }
}

#[test]
fn fused_embeddings_match_the_candle_encoder() {
    let config = ModelConfig::default();
    let net = random_net(KernelKind::P2p, &config, 3);
    let mut rng = Lcg(5);
    let n = 21; // more than one chunk of 16 patches
    let patches: Vec<f32> = (0..n * 3 * 32 * 32).map(|_| rng.next()).collect();
    let reference: Vec<f32> = net.encode_slice(&patches, n).unwrap().flatten_all().unwrap().to_vec1().unwrap();
    let fused = net.fused().unwrap().encode(&patches, n).unwrap();
    assert_eq!(fused.len(), reference.len());
    for (a, b) in fused.iter().zip(&reference) {
        assert!((a - b).abs() < 1e-4, "{a} vs {b}");
    }
}

#[test]
fn fused_is_a_snapshot_of_the_weights() {
    let config = ModelConfig::default();
    let (a, b) = (random_net(KernelKind::P2p, &config, 1), random_net(KernelKind::P2p, &config, 2));
    let mut rng = Lcg(3);
    let patches: Vec<f32> = (0..4 * 3 * 32 * 32).map(|_| rng.next()).collect();
    let cand = [0u32, 1, 2, 3, 1, 3];
    let before = a.fused().unwrap();
    a.copy_from(&b).unwrap();
    let after = a.fused().unwrap();
    let expected = b.fused().unwrap().score_frame(&patches, 4, &cand).unwrap();
    assert_eq!(after.score_frame(&patches, 4, &cand).unwrap(), expected);
    assert_ne!(before.score_frame(&patches, 4, &cand).unwrap(), expected);
}

#[test]
fn fused_bad_inputs_are_errors_not_panics() {
    let net = KernelNet::new(KernelKind::P2l, &ModelConfig::default(), &Device::Cpu).unwrap();
    let fused = net.fused().unwrap();
    let patches = vec![0.5f32; 4 * 3 * 32 * 32];
    assert!(fused.score_frame(&patches[1..], 4, &[0, 1, 2]).is_err(), "short patches");
    assert!(fused.score_frame(&patches, 4, &[0, 1]).is_err(), "ragged candidates");
    assert!(fused.score_frame(&patches, 4, &[0, 1, 4]).is_err(), "index out of range");
    assert!(fused.score(&[0.0; 10], 1, &[0, 0, 0]).is_err(), "embeddings of the wrong width");
    assert!(fused.score_frame(&patches, usize::MAX, &[0, 1, 2]).is_err(), "absurd count");
    assert!(fused.score(&[0.0; 32], usize::MAX, &[0, 0, 0]).is_err(), "absurd count");
    let empty = fused.score_frame(&patches, 4, &[]).unwrap();
    assert!(empty.scores.is_empty() && empty.latent.is_empty());
    assert_eq!(empty.latent_of(0), None);
    let none = fused.score_frame(&[], 0, &[]).unwrap();
    assert!(none.scores.is_empty());
}

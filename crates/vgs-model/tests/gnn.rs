//! Property tests of the graph network (ALGORITHM.md Appendix A.6).

use candle_core::{Device, Tensor};
use proptest::prelude::*;
use vgs_geometry::kernel::{KernelSpec, ReadoutCombine, ReadoutSpec};
use vgs_geometry::KernelKind;
use vgs_model::params::ParamStore;
use vgs_model::{CandidateBatch, FrameCandidates, Gnn, KernelNet, ModelConfig};

fn embeddings(n: usize, h: usize, seed: u64) -> Tensor {
    // A simple deterministic pseudo-random fill (no candle RNG).
    let mut x = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let values: Vec<f32> = (0..n * h)
        .map(|_| {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((x >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        })
        .collect();
    Tensor::from_vec(values, (n, h), &Device::Cpu).unwrap()
}

fn scores(net: &KernelNet, nodes: &Tensor, candidates: &[u32]) -> Vec<f32> {
    let k = net.kind().spec().node_count();
    let n = nodes.dim(0).unwrap();
    let frame = FrameCandidates { indices: candidates, node_offset: 0, node_count: n };
    let batch = CandidateBatch::new(k, &[frame], &Device::Cpu).unwrap();
    net.score(nodes, &batch).unwrap().scores.to_vec1().unwrap()
}

fn net(kind: KernelKind, seed: u64) -> KernelNet {
    KernelNet::new(kind, &ModelConfig { seed, ..ModelConfig::default() }, &Device::Cpu).unwrap()
}

/// Candidate tuples that are the same association as `base` under each kernel's symmetries.
fn permutations(kind: KernelKind, base: &[u32]) -> Vec<Vec<u32>> {
    let b = base;
    match kind {
        KernelKind::P2p => vec![vec![b[1], b[0]]],
        KernelKind::P2l => vec![vec![b[0], b[2], b[1]]],
        KernelKind::L2l => vec![
            vec![b[1], b[0], b[2], b[3]],
            vec![b[0], b[1], b[3], b[2]],
            vec![b[2], b[3], b[0], b[1]],
            vec![b[3], b[2], b[1], b[0]],
        ],
        KernelKind::P2c => vec![vec![b[0], b[3], b[5], b[1], b[4], b[2]], vec![b[0], b[5], b[4], b[3], b[2], b[1]]],
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn interchangeable_nodes_leave_scores_unchanged(seed in 0u64..1000, kind_index in 0usize..4) {
        let kind = KernelKind::all().nth(kind_index).unwrap();
        let k = kind.spec().node_count();
        let nodes = embeddings(8, 32, seed);
        // k ≤ 6 < 8 consecutive indices (mod 8) are distinct.
        let base: Vec<u32> = (0..k as u32).map(|i| (i + seed as u32) % 8).collect();
        let model = net(kind, seed);
        let mut all = base.clone();
        for p in permutations(kind, &base) {
            all.extend(p);
        }
        let b = scores(&model, &nodes, &all);
        for (i, v) in b.iter().enumerate() {
            prop_assert!((v - b[0]).abs() < 1e-5, "{kind}: permutation {i} scored {v} vs {}", b[0]);
        }
    }
}

#[test]
fn every_catalogue_kernel_runs_on_the_same_code() {
    let nodes = embeddings(10, 32, 3);
    for (kind, count) in [(KernelKind::P2p, 2), (KernelKind::P2l, 3), (KernelKind::L2l, 4), (KernelKind::P2c, 6)] {
        assert_eq!(kind.spec().node_count(), count);
        let model = net(kind, 1);
        let candidates: Vec<u32> = (0..3).flat_map(|c| (0..count as u32).map(move |i| (i + c) % 10)).collect();
        let b = scores(&model, &nodes, &candidates);
        assert_eq!(b.len(), 3);
        assert!(b.iter().all(|v| v.is_finite()));
        // Different candidates get different scores.
        assert!((b[0] - b[1]).abs() > 1e-6, "{kind}: {b:?}");
    }
}

/// p2l with edges `p–q1, p–q2` versus `q1–p, q1–q2` (the same readout, so the same weights).
#[test]
fn a_different_adjacency_changes_the_score() {
    const OTHER: KernelSpec = KernelSpec {
        edges: &[[0, 1], [1, 2]],
        readout: ReadoutSpec { groups: &[&[0], &[1, 2]], combine: ReadoutCombine::Concatenate },
        ..*KernelKind::P2l.spec()
    };
    let config = ModelConfig::default();
    let nodes = embeddings(6, 32, 11);
    let run = |spec: &KernelSpec| -> Vec<f32> {
        let mut store = ParamStore::new(5, &Device::Cpu);
        let gnn = Gnn::new(&mut store, spec, &config).unwrap();
        let frame = FrameCandidates { indices: &[0, 1, 2, 3, 4, 5], node_offset: 0, node_count: 6 };
        let batch = CandidateBatch::new(3, &[frame], &Device::Cpu).unwrap();
        gnn.forward(&nodes, &batch).unwrap().scores.to_vec1().unwrap()
    };
    let (star, chain) = (run(KernelKind::P2l.spec()), run(&OTHER));
    for (a, b) in star.iter().zip(&chain) {
        assert!((a - b).abs() > 1e-4, "adjacency made no difference: {a} vs {b}");
    }
}

#[test]
fn batching_frames_matches_running_them_alone() {
    let model = net(KernelKind::P2p, 2);
    let (a, b) = (embeddings(5, 32, 1), embeddings(4, 32, 2));
    let stacked = Tensor::cat(&[&a, &b], 0).unwrap();
    let (ca, cb): (Vec<u32>, Vec<u32>) = (vec![0, 1, 2, 4, 3, 1], vec![0, 3, 1, 2]);
    let frames = [
        FrameCandidates { indices: &ca, node_offset: 0, node_count: 5 },
        FrameCandidates { indices: &cb, node_offset: 5, node_count: 4 },
    ];
    let batch = CandidateBatch::new(2, &frames, &Device::Cpu).unwrap();
    assert_eq!(batch.segments(), &[0..3, 3..5]);
    let together: Vec<f32> = model.score(&stacked, &batch).unwrap().scores.to_vec1().unwrap();
    let alone: Vec<f32> = [scores(&model, &a, &ca), scores(&model, &b, &cb)].concat();
    for (x, y) in together.iter().zip(&alone) {
        assert!((x - y).abs() < 1e-5);
    }
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let frame = FrameCandidates { indices: &[0, 7], node_offset: 0, node_count: 5 };
    assert!(CandidateBatch::new(2, &[frame], &Device::Cpu).is_err());
    let frame = FrameCandidates { indices: &[0, 1, 2], node_offset: 0, node_count: 5 };
    assert!(CandidateBatch::new(2, &[frame], &Device::Cpu).is_err());
    let model = net(KernelKind::P2p, 0);
    assert!(model.encode_slice(&[0.0; 10], 1).is_err());
    let wrong = Tensor::zeros((2, 3, 16, 16), candle_core::DType::F32, &Device::Cpu).unwrap();
    assert!(model.encode(&wrong).is_err());
    // No candidate at all: empty outputs.
    let empty = CandidateBatch::new(2, &[], &Device::Cpu).unwrap();
    let out = model.score(&embeddings(3, 32, 0), &empty).unwrap();
    assert_eq!(out.scores.dims(), &[0]);
    assert_eq!(out.latent.dims(), &[0, 32]);
}

#[test]
fn encoder_maps_patches_to_normalised_embeddings() {
    let model = net(KernelKind::P2p, 4);
    let values: Vec<f32> = (0..2 * 3 * 32 * 32).map(|i| ((i % 97) as f32 / 97.0) - 0.5).collect();
    let e = model.encode_slice(&values, 2).unwrap();
    assert_eq!(e.dims(), &[2, 32]);
    let rows: Vec<Vec<f32>> = e.to_vec2().unwrap();
    for row in rows {
        let mean = row.iter().sum::<f32>() / 32.0;
        assert!(mean.abs() < 1e-4);
    }
}

#[test]
fn initialisation_is_seeded() {
    let (a, b, c) = (net(KernelKind::L2l, 9), net(KernelKind::L2l, 9), net(KernelKind::L2l, 10));
    let nodes = embeddings(6, 32, 0);
    let cand = [0u32, 1, 2, 3];
    assert_eq!(scores(&a, &nodes, &cand), scores(&b, &nodes, &cand));
    assert_ne!(scores(&a, &nodes, &cand), scores(&c, &nodes, &cand));
}

#[test]
fn documented_parameter_count() {
    assert_eq!(net(KernelKind::P2p, 0).parameter_count(), 17_905);
}

#[test]
fn inference_mode_matches_training_mode() {
    let model = net(KernelKind::P2l, 3);
    let values: Vec<f32> = (0..5 * 3 * 32 * 32).map(|i| ((i * 31 % 89) as f32 / 44.0) - 1.0).collect();
    let cand = [0u32, 1, 2, 3, 0, 4, 4, 2, 1];
    let frame = FrameCandidates { indices: &cand, node_offset: 0, node_count: 5 };
    let batch = CandidateBatch::new(3, &[frame], &Device::Cpu).unwrap();
    let train: Vec<f32> =
        model.score(&model.encode_slice(&values, 5).unwrap(), &batch).unwrap().scores.to_vec1().unwrap();
    let fast: Vec<f32> = model.score_frame(&values, 5, &batch).unwrap().scores.to_vec1().unwrap();
    for (a, b) in train.iter().zip(&fast) {
        assert!((a - b).abs() < 1e-4, "{a} vs {b}");
    }
}

/// Regression: the convolutions once multiplied by a rearranged copy of their kernel taken at
/// construction, so training steps and loaded weights never reached the encoder's forward pass.
#[test]
fn encoder_uses_the_current_conv_weights() {
    let model = net(KernelKind::P2p, 0);
    let patches: Vec<f32> = (0..2 * 3 * 32 * 32).map(|i| ((i % 97) as f32 / 97.0) - 0.5).collect();
    let before: Vec<f32> = model.encode_slice(&patches, 2).unwrap().flatten_all().unwrap().to_vec1().unwrap();
    for i in 0..3 {
        let var = &model.vars()[&format!("encoder.conv{i}.weight")];
        var.set(&(var.as_tensor() * -1.5).unwrap()).unwrap();
    }
    let after: Vec<f32> = model.encode_slice(&patches, 2).unwrap().flatten_all().unwrap().to_vec1().unwrap();
    assert!(before.iter().zip(&after).any(|(a, b)| (a - b).abs() > 1e-3), "conv weights changed, embeddings did not");
}

//! Which code runs each kernel in `Inference`, and that both give the same answers.

mod common;

use candle_core::Device;
use vgs_geometry::KernelKind;
use vgs_learn::data::FrontEndConfig;
use vgs_learn::infer::{new_skill_model, Backend, Inference, KernelOutput};
use vgs_learn::skill::{KernelSettings, Skill};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// A 320×240 image of seeded random 8×8 colour blocks: corners and edges everywhere.
fn blocks() -> image::RgbImage {
    common::colour_blocks(320, 240)
}

/// One kernel of every kind (2-, 3-, 4- and 6-node networks), few points each.
fn every_kind() -> Skill {
    let kernel = |kind: KernelKind, max_points: usize| KernelSettings { max_points, ..KernelSettings::for_kind(kind) };
    Skill {
        name: "all".into(),
        kernels: vec![
            kernel(KernelKind::P2p, 24),
            kernel(KernelKind::P2l, 10),
            kernel(KernelKind::L2l, 12),
            kernel(KernelKind::P2c, 8),
        ],
        colour: false,
        patch_size: None,
    }
}

fn same_answers(fused: &[KernelOutput], candle: &[KernelOutput]) {
    assert_eq!(fused.len(), candle.len());
    for (f, c) in fused.iter().zip(candle) {
        assert_eq!((f.valid, &f.name), (c.valid, &c.name));
        assert_eq!(f.top.len(), c.top.len(), "{}", f.name);
        for (a, b) in f.top.iter().zip(&c.top) {
            assert_eq!(a.candidate, b.candidate, "{}", f.name);
            assert!((a.confidence - b.confidence).abs() < 1e-5, "{}: {} vs {}", f.name, a.confidence, b.confidence);
        }
    }
}

#[test]
fn cpu_networks_of_every_kind_run_fused_and_agree_with_candle() {
    let skill = every_kind();
    let front = FrontEndConfig::default();
    let model = new_skill_model(&skill, &front, &Default::default(), serde_json::Value::Null, &Device::Cpu).unwrap();
    let mut inference = Inference::new(model).unwrap();
    assert_eq!(inference.backends(), vec![Backend::Fused; 4]);
    let image = blocks();
    let fused = inference.infer(&image).unwrap();
    for k in &fused {
        assert!(k.valid && k.top.len() == 5, "{}: no candidates, the test would prove nothing", k.name);
    }
    inference.set_fused(false).unwrap();
    assert_eq!(inference.backends(), vec![Backend::Candle; 4]);
    let candle = inference.infer(&image).unwrap();
    same_answers(&fused, &candle);
    // The one-off function takes the fused path too.
    assert_eq!(vgs_learn::infer(inference.model(), &image).unwrap(), fused);
}

#[test]
fn a_fresh_snapshot_follows_changed_weights() {
    let skill = Skill::single("pairs", KernelKind::P2p);
    let front = FrontEndConfig::default();
    let model = new_skill_model(&skill, &front, &Default::default(), serde_json::Value::Null, &Device::Cpu).unwrap();
    let mut inference = Inference::new(model).unwrap();
    let image = blocks();
    let before = inference.infer(&image).unwrap();
    let other = new_skill_model(
        &skill,
        &front,
        &vgs_model::ModelConfig { seed: 77, ..Default::default() },
        serde_json::Value::Null,
        &Device::Cpu,
    )
    .unwrap();
    inference.model().nets[0][0].copy_from(&other.nets[0][0]).unwrap();
    // The snapshot is still the old network until it is refreshed.
    assert_eq!(inference.infer(&image).unwrap(), before);
    inference.set_fused(true).unwrap();
    let after = inference.infer(&image).unwrap();
    assert_ne!(after, before);
    inference.set_fused(false).unwrap();
    same_answers(&after, &inference.infer(&image).unwrap());
}

/// A model whose kernel holds no network (its `nets` are public) is an error, not an invalid
/// frame.
#[test]
fn a_kernel_without_networks_is_an_error() {
    let skill = Skill::single("pairs", KernelKind::P2p);
    let front = FrontEndConfig::default();
    let mut model =
        new_skill_model(&skill, &front, &Default::default(), serde_json::Value::Null, &Device::Cpu).unwrap();
    model.nets[0].clear();
    let err = vgs_learn::infer(&model, &blocks()).unwrap_err();
    assert!(err.to_string().contains("kernel p2p has no network"), "{err}");
}

//! Model files: round trip and every way a file can be wrong.

use candle_core::{Device, Tensor};
use vgs_model::{KernelEntry, ModelConfig, ModelError, ModelMeta, SkillModel, FORMAT_VERSION};

fn meta() -> ModelMeta {
    let entry = |name: &str, kind: &str, seed| KernelEntry {
        name: name.into(),
        kind: kind.into(),
        config: ModelConfig { seed, ..ModelConfig::default() },
        settings: serde_json::json!({"max_points": 60}),
    };
    ModelMeta {
        format_version: FORMAT_VERSION,
        skill: "insertion".into(),
        kernels: vec![entry("p2p", "p2p", 1), entry("l2l", "l2l", 2)],
        front_end: serde_json::json!({"n": 60}),
        training: serde_json::Value::Null,
        metrics: serde_json::json!({"objective": 0.5}),
    }
}

fn saved() -> (tempfile::TempDir, std::path::PathBuf, SkillModel) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m");
    let model = SkillModel::new(meta(), &Device::Cpu).unwrap();
    model.save(&path).unwrap();
    (dir, path, model)
}

#[test]
fn round_trip_keeps_every_weight() {
    let (_dir, path, model) = saved();
    assert!(path.with_extension("json").exists() && path.with_extension("safetensors").exists());
    let loaded = SkillModel::load(path.with_extension("json"), &Device::Cpu).unwrap();
    assert_eq!(loaded.meta, model.meta);
    for (a, b) in model.nets.iter().zip(&loaded.nets) {
        assert_eq!(a.tensor_shapes(), b.tensor_shapes());
        for (name, var) in a.vars() {
            let x: Vec<f32> = var.flatten_all().unwrap().to_vec1().unwrap();
            let y: Vec<f32> = b.vars()[name].flatten_all().unwrap().to_vec1().unwrap();
            assert_eq!(x, y, "{name}");
        }
    }
    assert!(model.named_tensors().contains_key("l2l.gnn.psi.weight"));
    assert!(!model.named_tensors().contains_key("p2p.gnn.psi.weight"));
}

#[test]
fn another_version_is_refused() {
    let (_dir, path, _) = saved();
    let json = path.with_extension("json");
    let text = std::fs::read_to_string(&json).unwrap().replace("\"format_version\": 1", "\"format_version\": 7");
    std::fs::write(&json, text).unwrap();
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(err, ModelError::UnsupportedVersion { found: 7, supported: 1, .. }), "{err}");
}

#[test]
fn truncated_weights_are_refused() {
    let (_dir, path, _) = saved();
    let weights = path.with_extension("safetensors");
    let bytes = std::fs::read(&weights).unwrap();
    std::fs::write(&weights, &bytes[..bytes.len() / 2]).unwrap();
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(err, ModelError::BadWeights { .. }), "{err}");
    std::fs::write(&weights, b"").unwrap();
    assert!(matches!(SkillModel::load(&path, &Device::Cpu).unwrap_err(), ModelError::BadWeights { .. }));
}

fn rewrite(path: &std::path::Path, edit: impl Fn(&mut std::collections::HashMap<String, Tensor>)) {
    let weights = path.with_extension("safetensors");
    let mut tensors = candle_core::safetensors::load(&weights, &Device::Cpu).unwrap();
    edit(&mut tensors);
    candle_core::safetensors::save(&tensors, &weights).unwrap();
}

#[test]
fn missing_misshaped_and_nan_tensors_are_refused() {
    let (_dir, path, _) = saved();
    rewrite(&path, |t| {
        t.remove("l2l.gnn.gru.bias_hh");
    });
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(&err, ModelError::MissingTensor { name, .. } if name == "l2l.gnn.gru.bias_hh"), "{err}");

    let (_dir, path, _) = saved();
    rewrite(&path, |t| {
        t.insert("p2p.head.out.weight".into(), Tensor::zeros((2, 32), candle_core::DType::F32, &Device::Cpu).unwrap());
    });
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(
        matches!(&err, ModelError::ShapeMismatch { found, expected, .. } if found == &[2, 32] && expected == &[1, 32]),
        "{err}"
    );

    let (_dir, path, _) = saved();
    rewrite(&path, |t| {
        t.insert("p2p.head.out.bias".into(), Tensor::new(&[f32::NAN], &Device::Cpu).unwrap());
    });
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(err, ModelError::NonFiniteWeights { .. }), "{err}");
}

#[test]
fn bad_metadata_is_refused() {
    let (_dir, path, _) = saved();
    let json = path.with_extension("json");
    std::fs::write(&json, "{not json").unwrap();
    assert!(matches!(SkillModel::load(&path, &Device::Cpu).unwrap_err(), ModelError::BadMetadata { .. }));
    let text = serde_json::to_string(&ModelMeta { kernels: vec![], ..meta() })
        .unwrap()
        .replace("[]", "[{\"name\":\"x\",\"kind\":\"p9p\",\"config\":{}}]");
    std::fs::write(&json, text).unwrap();
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(err, ModelError::BadMetadata { .. }), "{err}");
    assert!(matches!(
        SkillModel::load(path.with_file_name("absent"), &Device::Cpu).unwrap_err(),
        ModelError::Io { .. }
    ));
}

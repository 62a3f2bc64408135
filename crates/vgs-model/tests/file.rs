//! Model files: round trip and every way a file can be wrong.

use candle_core::{Device, Tensor};
use vgs_model::{KernelEntry, ModelConfig, ModelError, ModelMeta, SkillModel, FORMAT_VERSION};

fn meta() -> ModelMeta {
    let entry = |name: &str, kind: &str, seed| KernelEntry {
        name: name.into(),
        kind: kind.into(),
        config: ModelConfig { seed, ..ModelConfig::default() },
        settings: serde_json::json!({"max_points": 60}),
        members: 1,
    };
    ModelMeta {
        format_version: FORMAT_VERSION,
        skill: "insertion".into(),
        kernels: vec![entry("p2p", "p2p", 1), entry("l2l", "l2l", 2)],
        front_end: serde_json::json!({"n": 60}),
        training: serde_json::Value::Null,
        metrics: serde_json::json!({"objective": 0.5}),
        demo: serde_json::json!({"surface": {"centres": [[0.5, 0.3, 0.2]]}}),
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
    assert_eq!(loaded.nets.iter().map(Vec::len).collect::<Vec<_>>(), [1, 1]);
    for (a, b) in model.nets.iter().flatten().zip(loaded.nets.iter().flatten()) {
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
    let text = std::fs::read_to_string(&json).unwrap();
    assert!(text.contains("\"format_version\": 2"), "{text}");
    std::fs::write(&json, text.replace("\"format_version\": 2", "\"format_version\": 7")).unwrap();
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(err, ModelError::UnsupportedVersion { found: 7, oldest: 1, supported: 2, .. }), "{err}");
    std::fs::write(&json, text.replace("\"format_version\": 2", "\"format_version\": 0")).unwrap();
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(err, ModelError::UnsupportedVersion { found: 0, .. }), "{err}");
}

/// A version-1 file (no `members`, one network per kernel) still loads, as one member each.
#[test]
fn a_version_1_file_reads_as_one_member_per_kernel() {
    let (_dir, path, model) = saved();
    let json = path.with_extension("json");
    let mut value: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    value["format_version"] = 1.into();
    for entry in value["kernels"].as_array_mut().unwrap() {
        entry.as_object_mut().unwrap().remove("members");
    }
    std::fs::write(&json, serde_json::to_string(&value).unwrap()).unwrap();
    let loaded = SkillModel::load(&path, &Device::Cpu).unwrap();
    assert_eq!(loaded.meta.kernels.iter().map(|k| k.members).collect::<Vec<_>>(), [1, 1]);
    let head = |m: &SkillModel| -> Vec<f32> {
        m.nets[0][0].vars()["head.out.weight"].flatten_all().unwrap().to_vec1().unwrap()
    };
    assert_eq!(head(&loaded), head(&model));
}

/// A file without the demo's facts (written before session 17) loads with none, and saving
/// it writes none.
#[test]
fn a_file_without_demo_facts_reads_and_writes_none() {
    let (dir, path, model) = saved();
    let json = path.with_extension("json");
    let mut value: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(value["demo"], model.meta.demo);
    value.as_object_mut().unwrap().remove("demo");
    std::fs::write(&json, serde_json::to_string(&value).unwrap()).unwrap();
    let loaded = SkillModel::load(&path, &Device::Cpu).unwrap();
    assert!(loaded.meta.demo.is_null());
    let again = dir.path().join("again");
    loaded.save(&again).unwrap();
    let text = std::fs::read_to_string(again.with_extension("json")).unwrap();
    assert!(!text.contains("\"demo\""), "{text}");
}

/// An ensemble entry: members start from consecutive seeds, are stored under
/// `NAME.member{r}.`, round-trip, and each must be present.
#[test]
fn ensemble_members_round_trip_under_their_own_names() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("e");
    let mut m = meta();
    m.kernels[0].members = 3;
    let model = SkillModel::new(m, &Device::Cpu).unwrap();
    assert_eq!(model.nets.iter().map(Vec::len).collect::<Vec<_>>(), [3, 1]);
    let names = model.named_tensors();
    assert!(names.contains_key("p2p.head.out.weight") && names.contains_key("p2p.member2.head.out.weight"));
    assert!(!names.contains_key("p2p.member3.head.out.weight") && !names.contains_key("l2l.member1.head.out.weight"));
    let head = |net: &vgs_model::KernelNet| -> Vec<f32> {
        net.vars()["head.out.weight"].flatten_all().unwrap().to_vec1().unwrap()
    };
    assert_ne!(head(&model.nets[0][0]), head(&model.nets[0][1]));
    // Member r starts as a single network of seed + r would.
    let single = SkillModel::new(
        ModelMeta {
            kernels: vec![KernelEntry {
                config: ModelConfig { seed: 2, ..ModelConfig::default() },
                ..meta().kernels[0].clone()
            }],
            ..meta()
        },
        &Device::Cpu,
    )
    .unwrap();
    assert_eq!(head(&model.nets[0][1]), head(&single.nets[0][0]));
    model.save(&path).unwrap();
    let loaded = SkillModel::load(&path, &Device::Cpu).unwrap();
    for (a, b) in model.nets.iter().flatten().zip(loaded.nets.iter().flatten()) {
        assert_eq!(head(a), head(b));
    }
    assert_eq!(loaded.kernel_nets("p2p").map(<[_]>::len), Some(3));
    rewrite(&path, |t| {
        t.remove("p2p.member2.gnn.gru.bias_hh");
    });
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(&err, ModelError::MissingTensor { name, .. } if name == "p2p.member2.gnn.gru.bias_hh"), "{err}");
    let mut none = meta();
    none.kernels[1].members = 0;
    assert!(matches!(SkillModel::new(none, &Device::Cpu).unwrap_err(), ModelError::InvalidConfig(_)));
    // A file asking for more members than the cap is refused before anything is built.
    let json = path.with_extension("json");
    let text = std::fs::read_to_string(&json).unwrap().replace("\"members\": 3", "\"members\": 100000000");
    std::fs::write(&json, text).unwrap();
    let err = SkillModel::load(&path, &Device::Cpu).unwrap_err();
    assert!(matches!(&err, ModelError::BadMetadata { message, .. } if message.contains("1 to 16")), "{err}");
}

/// A model is saved as this build's format version, whatever its metadata says: the file
/// holds this build's tensor layout.
#[test]
fn save_writes_this_builds_version() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("v");
    let mut m = meta();
    m.format_version = 1;
    m.kernels[0].members = 2;
    SkillModel::new(m, &Device::Cpu).unwrap().save(&path).unwrap();
    let loaded = SkillModel::load(&path, &Device::Cpu).unwrap();
    assert_eq!((loaded.meta.format_version, loaded.meta.kernels[0].members), (FORMAT_VERSION, 2));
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

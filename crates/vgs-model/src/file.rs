//! Model files: `NAME.safetensors` (weights) + `NAME.json` ([`ModelMeta`]), written
//! atomically (temporary file, then rename; the JSON last, so a reader that finds the JSON
//! finds matching weights).
//!
//! Tensor `T` of kernel entry `K` is stored as `K.T` (e.g. `p2p.gnn.gru.weight_ih`); an
//! entry with several ensemble members ([`KernelEntry::members`]) stores member 0 that way and
//! member `r ≥ 1` as `K.member{r}.T`. The names and shapes are listed in the crate docs.
//! Loading checks, in this order: the JSON parses and its `format_version` is between
//! [`OLDEST_READABLE_VERSION`] and [`FORMAT_VERSION`]; every kernel's kind and sizes are valid; the
//! weights file is a readable safetensors file; every tensor the sizes imply is present with
//! exactly that shape and finite values. Each failure is its own [`ModelError`] variant.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use candle_core::{DType, Device, Tensor};
use serde::{Deserialize, Serialize};
use vgs_geometry::KernelKind;

use crate::config::ModelConfig;
use crate::error::{ModelError, Result};
use crate::net::KernelNet;

/// Version of the model format this build writes. Version 2 (session 11) added
/// [`KernelEntry::members`]; a version-1 file reads as one member per kernel.
pub const FORMAT_VERSION: u32 = 2;

/// The oldest model format version this build reads.
pub const OLDEST_READABLE_VERSION: u32 = 1;

/// The most ensemble members a kernel entry may have ([`KernelEntry::members`]).
pub const MAX_MEMBERS: usize = 16;

/// The member count of an entry that names none (a version-1 file): 1.
pub fn default_members() -> usize {
    1
}

/// One kernel of a model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KernelEntry {
    /// Name, unique in the file; prefixes the kernel's tensor names.
    pub name: String,
    /// Kernel kind (`p2p`, `p2l`, `l2l`, `p2c`).
    pub kind: String,
    /// Network sizes.
    pub config: ModelConfig,
    /// Front-end and candidate settings of this kernel (owned by the training crate).
    #[serde(default)]
    pub settings: serde_json::Value,
    /// Networks of this kernel: an ensemble combined at inference (the
    /// training crate decides how they differ). Member `r` starts from `config.seed + r`.
    /// Default 1 (and what a version-1 file reads).
    #[serde(default = "default_members")]
    pub members: usize,
}

/// `NAME.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelMeta {
    /// [`FORMAT_VERSION`].
    pub format_version: u32,
    /// Skill name.
    #[serde(default)]
    pub skill: String,
    /// The kernels, in skill order.
    pub kernels: Vec<KernelEntry>,
    /// Detector / patch settings shared by the kernels (owned by the training crate).
    #[serde(default)]
    pub front_end: serde_json::Value,
    /// Training configuration (owned by the training crate).
    #[serde(default)]
    pub training: serde_json::Value,
    /// Training metrics (objective, timings, …).
    #[serde(default)]
    pub metrics: serde_json::Value,
    /// What inference needs to know of the demonstration itself (owned by the training
    /// crate: its surface colours since session 17). Absent (null) in older files, and then
    /// not written.
    #[serde(default, skip_serializing_if = "serde_json::Value::is_null")]
    pub demo: serde_json::Value,
}

/// A skill's networks and their metadata: what a model file holds.
#[derive(Debug)]
pub struct SkillModel {
    /// The metadata (its `kernels` match `nets` one to one).
    pub meta: ModelMeta,
    /// Per kernel entry, its members' networks (member 0 first; one unless the entry is an
    /// ensemble).
    pub nets: Vec<Vec<KernelNet>>,
}

/// `(NAME.json, NAME.safetensors)` for a path given with or without either extension.
pub fn model_paths(path: impl AsRef<Path>) -> (PathBuf, PathBuf) {
    let path = path.as_ref();
    let stem = match path.extension().and_then(|e| e.to_str()) {
        Some("json") | Some("safetensors") => path.with_extension(""),
        _ => path.to_path_buf(),
    };
    let with = |ext: &str| {
        let mut name = stem.as_os_str().to_os_string();
        name.push(ext);
        PathBuf::from(name)
    };
    (with(".json"), with(".safetensors"))
}

impl SkillModel {
    /// Builds networks for `meta.kernels` (fresh weights from each config's seed).
    pub fn new(meta: ModelMeta, device: &Device) -> Result<Self> {
        let mut nets = Vec::with_capacity(meta.kernels.len());
        for (i, entry) in meta.kernels.iter().enumerate() {
            if meta.kernels[..i].iter().any(|e| e.name == entry.name) {
                return Err(ModelError::InvalidConfig(format!("kernel name {:?} used twice", entry.name)));
            }
            if entry.name.is_empty() || entry.name.contains(['.', '/']) {
                return Err(ModelError::InvalidConfig(format!(
                    "kernel name {:?} must be non-empty without '.' or '/'",
                    entry.name
                )));
            }
            let kind: KernelKind = entry.kind.parse().map_err(|e| ModelError::InvalidConfig(format!("{e}")))?;
            if entry.members == 0 || entry.members > MAX_MEMBERS {
                return Err(ModelError::InvalidConfig(format!(
                    "kernel {:?} has {} members (1 to {MAX_MEMBERS})",
                    entry.name, entry.members
                )));
            }
            let members = (0..entry.members)
                .map(|r| {
                    let config = ModelConfig { seed: entry.config.seed.wrapping_add(r as u64), ..entry.config.clone() };
                    KernelNet::new(kind, &config, device)
                })
                .collect::<Result<Vec<_>>>()?;
            nets.push(members);
        }
        Ok(Self { meta, nets })
    }

    /// Every network with the prefix of its tensors' file names (`KERNEL` for member 0,
    /// `KERNEL.member{r}` for the others), in entry and member order.
    pub fn prefixed_nets(&self) -> impl Iterator<Item = (String, &KernelNet)> {
        self.meta.kernels.iter().zip(&self.nets).flat_map(|(entry, members)| {
            members.iter().enumerate().map(move |(r, net)| (member_prefix(&entry.name, r), net))
        })
    }

    /// Every tensor with its file name (`KERNEL.TENSOR`, `KERNEL.member{r}.TENSOR`).
    pub fn named_tensors(&self) -> HashMap<String, Tensor> {
        let mut out = HashMap::new();
        for (prefix, net) in self.prefixed_nets() {
            for (name, var) in net.vars() {
                out.insert(format!("{prefix}.{name}"), var.as_tensor().clone());
            }
        }
        out
    }

    /// Writes `NAME.safetensors` then `NAME.json` (each atomically). `path` may carry either
    /// extension or none.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        let (json_path, weights_path) = model_paths(path);
        if let Some(dir) = json_path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|source| ModelError::Io { path: dir.to_path_buf(), source })?;
        }
        let tmp = temp_path(&weights_path);
        candle_core::safetensors::save(&self.named_tensors(), &tmp)
            .map_err(|e| ModelError::BadWeights { path: tmp.clone(), message: e.to_string() })?;
        std::fs::rename(&tmp, &weights_path).map_err(|source| ModelError::Io { path: weights_path.clone(), source })?;
        // Always this build's version: the file holds this build's tensor layout.
        let meta = ModelMeta { format_version: FORMAT_VERSION, ..self.meta.clone() };
        let json = serde_json::to_vec_pretty(&meta)
            .map_err(|e| ModelError::BadMetadata { path: json_path.clone(), message: e.to_string() })?;
        atomic_write(&json_path, &json)
    }

    /// Reads a model written by [`SkillModel::save`] onto `device`.
    pub fn load(path: impl AsRef<Path>, device: &Device) -> Result<Self> {
        let (json_path, weights_path) = model_paths(path);
        let meta = read_meta(&json_path)?;
        let model = Self::new(meta, device).map_err(|e| match e {
            ModelError::InvalidConfig(message) => ModelError::BadMetadata { path: json_path.clone(), message },
            other => other,
        })?;
        let bytes =
            std::fs::read(&weights_path).map_err(|source| ModelError::Io { path: weights_path.clone(), source })?;
        let tensors = candle_core::safetensors::load_buffer(&bytes, &Device::Cpu)
            .map_err(|e| ModelError::BadWeights { path: weights_path.clone(), message: e.to_string() })?;
        model.assign(&tensors, &weights_path)?;
        Ok(model)
    }

    /// Copies `tensors` (file names) into the networks after checking names, shapes, values.
    pub fn assign(&self, tensors: &HashMap<String, Tensor>, path: &Path) -> Result<()> {
        for (prefix, net) in self.prefixed_nets() {
            for (name, var) in net.vars() {
                let full = format!("{prefix}.{name}");
                let tensor = tensors
                    .get(&full)
                    .ok_or_else(|| ModelError::MissingTensor { path: path.to_path_buf(), name: full.clone() })?;
                if tensor.dims() != var.dims() {
                    return Err(ModelError::ShapeMismatch {
                        path: path.to_path_buf(),
                        name: full,
                        found: tensor.dims().to_vec(),
                        expected: var.dims().to_vec(),
                    });
                }
                let values = tensor.to_dtype(DType::F32)?.flatten_all()?.to_vec1::<f32>()?;
                if values.iter().any(|v| !v.is_finite()) {
                    return Err(ModelError::NonFiniteWeights { path: path.to_path_buf(), name: full });
                }
                var.set(&Tensor::from_vec(values, var.dims(), var.device())?)?;
            }
        }
        Ok(())
    }

    /// The networks (ensemble members) of the kernel entry named `name`.
    pub fn kernel_nets(&self, name: &str) -> Option<&[KernelNet]> {
        self.meta.kernels.iter().position(|e| e.name == name).map(|i| self.nets[i].as_slice())
    }
}

/// The tensor-name prefix of member `member` of kernel entry `kernel`.
pub fn member_prefix(kernel: &str, member: usize) -> String {
    if member == 0 {
        kernel.to_string()
    } else {
        format!("{kernel}.member{member}")
    }
}

/// Parses and version-checks `NAME.json`.
pub fn read_meta(json_path: &Path) -> Result<ModelMeta> {
    let text = std::fs::read(json_path).map_err(|source| ModelError::Io { path: json_path.to_path_buf(), source })?;
    let value: serde_json::Value = serde_json::from_slice(&text)
        .map_err(|e| ModelError::BadMetadata { path: json_path.to_path_buf(), message: e.to_string() })?;
    let found = value.get("format_version").and_then(|v| v.as_u64()).ok_or_else(|| ModelError::BadMetadata {
        path: json_path.to_path_buf(),
        message: "no numeric format_version".into(),
    })?;
    if !(OLDEST_READABLE_VERSION as u64..=FORMAT_VERSION as u64).contains(&found) {
        return Err(ModelError::UnsupportedVersion {
            path: json_path.to_path_buf(),
            found: u32::try_from(found).unwrap_or(u32::MAX),
            oldest: OLDEST_READABLE_VERSION,
            supported: FORMAT_VERSION,
        });
    }
    serde_json::from_value(value)
        .map_err(|e| ModelError::BadMetadata { path: json_path.to_path_buf(), message: e.to_string() })
}

/// `path` + `.tmp`.
fn temp_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_os_string();
    name.push(".tmp");
    PathBuf::from(name)
}

/// Writes `bytes` to `path` through a temporary file and a rename.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = temp_path(path);
    std::fs::write(&tmp, bytes).map_err(|source| ModelError::Io { path: tmp.clone(), source })?;
    std::fs::rename(&tmp, path).map_err(|source| ModelError::Io { path: path.to_path_buf(), source })
}

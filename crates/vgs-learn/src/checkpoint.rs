//! Training checkpoints in a directory, written atomically:
//! `ckpt-U-IIIIII.safetensors` (every network's weights as `model.` + its model-file name,
//! e.g. `model.p2p.TENSOR`, `model.p2p.member1.TENSOR`; the current unit's Adam moments as
//! `adam.m.TENSOR` / `adam.v.TENSOR`, its best weights so far as `best.TENSOR`), then
//! `checkpoint.json` ([`CheckpointState`]: which training unit — one member of one kernel,
//! [`crate::train`](mod@crate::train) — how many of its iterations are done, the frozen β of
//! every unit, Adam's step count, the weights file, the run's configuration and members per
//! kernel). The JSON is renamed into place last, so it always names a complete weights file;
//! the previous weights file is removed after. Mini-batches depend only on `(seed + member,
//! kernel, iteration)`, so nothing else is needed to continue exactly.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use candle_core::{Device, Tensor};
use serde::{Deserialize, Serialize};
use vgs_model::SkillModel;

use crate::adam::Adam;
use crate::best::BestState;
use crate::error::{LearnError, Result};

/// Version of the checkpoint format.
pub const CHECKPOINT_VERSION: u32 = 1;

/// Name of the state file in a checkpoint directory.
pub const STATE_FILE: &str = "checkpoint.json";

/// `checkpoint.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckpointState {
    /// [`CHECKPOINT_VERSION`].
    pub version: u32,
    /// Training unit being trained: one member of one kernel, kernel then member order
    /// ([`crate::train`](mod@crate::train); the kernel index when every kernel has one member, as before
    /// session 11); the unit count when all are done.
    pub kernel: usize,
    /// Iterations of that unit already done.
    pub iteration: usize,
    /// Frozen β per unit (`None` before the unit started).
    pub betas: Vec<Option<f64>>,
    /// Adam's step count for the current unit.
    pub adam_step: u64,
    /// Weights file name, inside the directory.
    pub weights: String,
    /// The training configuration of the run (must match on resume).
    pub config: serde_json::Value,
    /// The current unit's best-weights tracker ([`crate::best`]); its weights are the
    /// `best.TENSOR` entries of the weights file.
    #[serde(default)]
    pub best: BestState,
    /// The front-end settings of the run (JSON; `null` in checkpoints written before
    /// session 9, which then are not checked).
    #[serde(default)]
    pub front_end: serde_json::Value,
    /// Ensemble members per kernel (empty in checkpoints written before session 11: one
    /// each).
    #[serde(default)]
    pub members: Vec<usize>,
}

/// Writes a checkpoint (see the module docs).
pub fn write_checkpoint(
    dir: &Path,
    model: &SkillModel,
    adam: Option<&Adam>,
    extra: HashMap<String, Tensor>,
    state: &CheckpointState,
) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| LearnError::Io { path: dir.to_path_buf(), source })?;
    let mut tensors: HashMap<String, Tensor> =
        model.named_tensors().into_iter().map(|(name, t)| (format!("model.{name}"), t)).collect();
    if let Some(adam) = adam {
        tensors.extend(adam.state());
    }
    tensors.extend(extra);
    let weights = dir.join(&state.weights);
    let tmp = with_suffix(&weights, ".tmp");
    candle_core::safetensors::save(&tensors, &tmp)
        .map_err(|e| LearnError::Checkpoint { path: tmp.clone(), message: e.to_string() })?;
    rename(&tmp, &weights)?;
    let previous = read_state(dir).ok().map(|s| s.weights).filter(|w| w != &state.weights);
    let json = serde_json::to_vec_pretty(state)
        .map_err(|e| LearnError::Checkpoint { path: dir.join(STATE_FILE), message: e.to_string() })?;
    let state_path = dir.join(STATE_FILE);
    let tmp = with_suffix(&state_path, ".tmp");
    std::fs::write(&tmp, json).map_err(|source| LearnError::Io { path: tmp.clone(), source })?;
    rename(&tmp, &state_path)?;
    if let Some(old) = previous {
        // A stale file costs only disk space: ignore a failure to remove it.
        let _ = std::fs::remove_file(dir.join(old));
    }
    Ok(())
}

/// Reads `checkpoint.json` of `dir`.
pub fn read_state(dir: &Path) -> Result<CheckpointState> {
    let path = dir.join(STATE_FILE);
    let bytes = std::fs::read(&path).map_err(|source| LearnError::Io { path: path.clone(), source })?;
    let state: CheckpointState = serde_json::from_slice(&bytes)
        .map_err(|e| LearnError::Checkpoint { path: path.clone(), message: e.to_string() })?;
    if state.version != CHECKPOINT_VERSION {
        return Err(LearnError::Checkpoint {
            path,
            message: format!("version {} (this build reads {CHECKPOINT_VERSION})", state.version),
        });
    }
    Ok(state)
}

/// Reads the latest checkpoint of `dir`: its state and tensors. `Ok(None)` when the directory
/// has no `checkpoint.json`.
pub fn read_checkpoint(dir: &Path) -> Result<Option<(CheckpointState, HashMap<String, Tensor>)>> {
    if !dir.join(STATE_FILE).exists() {
        return Ok(None);
    }
    let state = read_state(dir)?;
    let weights = dir.join(&state.weights);
    let bytes = std::fs::read(&weights).map_err(|source| LearnError::Io { path: weights.clone(), source })?;
    let tensors = candle_core::safetensors::load_buffer(&bytes, &Device::Cpu)
        .map_err(|e| LearnError::Checkpoint { path: weights.clone(), message: e.to_string() })?;
    Ok(Some((state, tensors)))
}

/// The `model.` tensors of a checkpoint, with the prefix removed.
pub fn model_tensors(tensors: &HashMap<String, Tensor>) -> HashMap<String, Tensor> {
    tensors.iter().filter_map(|(k, t)| k.strip_prefix("model.").map(|n| (n.to_string(), t.clone()))).collect()
}

fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let mut name = path.as_os_str().to_os_string();
    name.push(suffix);
    PathBuf::from(name)
}

fn rename(from: &Path, to: &Path) -> Result<()> {
    std::fs::rename(from, to).map_err(|source| LearnError::Io { path: to.to_path_buf(), source })
}

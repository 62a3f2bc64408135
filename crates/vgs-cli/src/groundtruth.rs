//! Ground truth next to a video, when the video is a `vgs sim` output directory: used to show
//! an accuracy figure while learning (the Acc proxy) and after inference (Acc, conAcc).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use vgs_eval::correct::{KernelJudge, RegionMap};
use vgs_geometry::Point2;
use vgs_sim::truth::SceneTruth;

/// A `vgs sim` directory's truth: the scene record and every frame's parts map.
pub struct DatasetTruth {
    /// `truth.json`.
    pub scene: SceneTruth,
    parts: Vec<image::GrayImage>,
}

/// The frames to read for `input`: `input/frames` when `input` is a `vgs sim` output
/// directory (it holds `truth.json` and `frames/`), else `input` itself.
pub fn frames_of(input: &Path) -> PathBuf {
    if input.join("truth.json").is_file() && input.join("frames").is_dir() {
        input.join("frames")
    } else {
        input.to_path_buf()
    }
}

impl DatasetTruth {
    /// Loads the truth of `input` if it is a `vgs sim` output directory.
    pub fn load(input: &Path) -> Result<Option<Self>> {
        let path = input.join("truth.json");
        if !path.is_file() || !input.join("frames").is_dir() {
            return Ok(None);
        }
        let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
        let scene: SceneTruth = serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
        let mut parts = Vec::with_capacity(scene.frames as usize);
        for f in 0..scene.frames {
            let p = input.join("truth/parts").join(format!("{f:06}.png"));
            parts.push(image::open(&p).with_context(|| format!("reading {}", p.display()))?.to_luma8());
        }
        Ok(Some(Self { scene, parts }))
    }

    /// A judge for each of the truth's kernels whose kind is `kind` (in truth order).
    pub fn judge(&self, kind: vgs_geometry::KernelKind) -> Option<KernelJudge> {
        let index = self.scene.kernels.iter().position(|k| k.kind == kind.name())?;
        KernelJudge::from_truth(&self.scene, index).ok()
    }

    /// Whether `points` (kernel node order) are a correct association on frame `frame`.
    pub fn correct(&self, judge: &KernelJudge, frame: usize, points: &[Point2<f64>]) -> bool {
        let Some(parts) = self.parts.get(frame) else { return false };
        RegionMap::new(parts.as_raw(), parts.width(), parts.height(), self.scene.tolerance_px)
            .and_then(|regions| judge.is_correct(&regions, points))
            .unwrap_or(false)
    }
}

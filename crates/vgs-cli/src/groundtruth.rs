//! Ground truth next to a video, when the video is a `vgs sim` output directory: used to show
//! an accuracy figure while learning (the Acc proxy) and after inference (Acc, conAcc).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use vgs_eval::correct::{KernelJudge, RegionMap};
use vgs_geometry::Point2;
use vgs_sim::truth::{FrameTruth, SceneTruth};

/// A `vgs sim` directory's truth: the scene record, every frame's parts map and every frame's
/// line-role segments and conic-role conics (the direction test of line roles; conic-role
/// nodes on the projected conic, `vgs_eval::correct::conic_node_agrees`).
pub struct DatasetTruth {
    /// `truth.json`.
    pub scene: SceneTruth,
    parts: Vec<image::GrayImage>,
    /// Per frame: label → projected segment of each line role and label → projected conic of
    /// each conic role (from `truth.jsonl`).
    shapes: Vec<FrameShapes>,
}

/// One frame's line-role segments and conic-role conics, by label.
type FrameShapes = (Vec<(u8, [Point2<f64>; 2])>, Vec<(u8, vgs_geometry::Conic)>);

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
        // Without `truth.jsonl` (a trimmed copy) line roles get the region test alone.
        let path = input.join("truth.jsonl");
        let text = if path.is_file() {
            std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?
        } else {
            String::new()
        };
        let mut shapes = Vec::with_capacity(scene.frames as usize);
        for (i, line) in text.lines().filter(|l| !l.trim().is_empty()).enumerate() {
            let frame: FrameTruth =
                serde_json::from_str(line).with_context(|| format!("parsing line {} of {}", i + 1, path.display()))?;
            let label_of = |name: &str| scene.roles.get(name).map(|r| r.label);
            let segments = vgs_eval::correct::line_segments(&frame, label_of);
            let conics = vgs_eval::correct::role_conics(&frame, label_of);
            shapes.push((segments, conics));
        }
        Ok(Some(Self { scene, parts, shapes }))
    }

    /// A judge for each of the truth's kernels whose kind is `kind` (in truth order).
    pub fn judge(&self, kind: vgs_geometry::KernelKind) -> Option<KernelJudge> {
        let index = self.scene.kernels.iter().position(|k| k.kind == kind.name())?;
        KernelJudge::from_truth(&self.scene, index).ok()
    }

    /// Whether `points` (kernel node order) are a correct association on frame `frame`: the
    /// region test, line roles within 10° of their projected segment, and conic-role nodes off
    /// their region counted on their projected conic (`vgs_eval::correct::conic_node_agrees`).
    pub fn correct(&self, judge: &KernelJudge, frame: usize, points: &[Point2<f64>]) -> bool {
        let Some(parts) = self.parts.get(frame) else { return false };
        let (segments, conics) = self.shapes.get(frame).map_or((&[][..], &[][..]), |(s, c)| (&s[..], &c[..]));
        RegionMap::new(parts.as_raw(), parts.width(), parts.height(), self.scene.tolerance_px)
            .and_then(|regions| judge.is_correct_with_shapes(&regions, points, segments, conics))
            .unwrap_or(false)
    }
}

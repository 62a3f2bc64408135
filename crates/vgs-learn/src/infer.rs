//! Inference: a trained skill on a new frame → per kernel the top-1 association, its control
//! error, its confidence `g` and the top-5 alternatives (ALGORITHM.md Appendix B).
//!
//! [`Inference`] keeps the detectors and the networks; [`Inference::infer`] runs the front end
//! and every kernel on one image. A kernel whose frame has no usable candidate returns
//! `valid = false` with empty points and error (the caller holds its last error, gap G18).
//!
//! A kernel with several ensemble members ([`KernelSettings::members`]) averages their
//! scores before the softmax: `g = softmax((1/R) Σ_r b_r)`, the normalised geometric mean of
//! the members' relevances (a product of experts: a candidate must be ranked well by all of
//! them); the top-1, the confidence and the top-5 come from it. Measured on Insertion p2p
//! (four members; [`crate::history`], session 11) against the arithmetic mean of the `g_r` and a
//! majority vote: best on the protocol's demo, level with them over other demos, and
//! fragile where one member is confidently wrong (it can veto the truth).
//!
//! A kernel with **masked members** ([`KernelSettings::masked_members`], since session 14)
//! has two halves: the plain members, on the frame's patches, and the masked ones, on its
//! surface-masked patches ([`KernelFrame::masked_patches`]). Each half is combined as above;
//! the **gate** ([`gated_relevance`]) answers with the half whose top `g` is the larger
//! (top-1, confidence and top-5 all from it). Measured on Insertion p2p ([`crate::history`],
//! sessions 13–14) against five other label-free gates over the same per-frame scores —
//! the larger margin `g₁ − g₂`, the larger ratio `g₁ / g₂`, the more members agreeing, each
//! half's pick scored by both halves, and one softmax over all eight members: the larger
//! top `g` keeps the plain half's new target poses and held-out scenes best while taking
//! most of what the masked half learns of new tables; one softmax over all eight does
//! better on new tables (63.5 against 51.5 %) and worse everywhere else.
//!
//! **On a table the demo did not show** (since session 17) the gate is skipped: the front end's
//! surface check ([`crate::mask::surface_is_new`], against the demo's colours the model keeps,
//! [`ModelDemo`]) marks the video's frames ([`KernelFrame::new_surface`]), and the masked half
//! answers every one of them; its plain members are not run. A model file without the demo's
//! colours (written before session 17) gates every frame as before.
//!
//! Networks on the CPU run on the fused plain-Rust path ([`vgs_model::FusedNet`], a weight
//! snapshot taken when the [`Inference`] is built, ≈ 4× faster than candle at N = 60); others
//! run on candle ([`Backend`]).

use std::path::Path;

use candle_core::Device;
use image::RgbImage;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use vgs_geometry::KernelKind;
use vgs_model::{
    CandidateBatch, FrameCandidates, FusedNet, KernelEntry, KernelNet, ModelConfig, ModelMeta, SkillModel,
};

use crate::data::{FrontEnd, FrontEndConfig, KernelFrame};
use crate::error::{LearnError, Result};
use crate::skill::{KernelSettings, Skill};
use crate::surface::SurfaceColours;

/// Alternatives reported per kernel.
pub const TOP_K: usize = 5;

/// One ranked association.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ranked {
    /// Candidate index in the frame.
    pub candidate: usize,
    /// Its points (pixels) in kernel role order.
    pub points: Vec<[f64; 2]>,
    /// Its control error `E` (pixels).
    pub error: Vec<f64>,
    /// Relevance `g` (softmax over the frame's candidates).
    pub confidence: f64,
}

/// One kernel's answer for one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KernelOutput {
    /// Kernel name in the skill.
    pub name: String,
    /// Kernel kind name.
    pub kind: String,
    /// Whether the frame had a usable candidate.
    pub valid: bool,
    /// Top-1 points in kernel role order (empty when invalid).
    pub points: Vec<[f64; 2]>,
    /// Top-1 control error (empty when invalid).
    pub error: Vec<f64>,
    /// Top-1 relevance `g` (0 when invalid).
    pub confidence: f64,
    /// The best [`TOP_K`] associations, best first.
    pub top: Vec<Ranked>,
    /// Which half answered, for a kernel with masked members (`None` otherwise, and when
    /// invalid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub half: Option<Half>,
}

/// The half of a kernel with masked members that the gate chose ([`gated_relevance`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Half {
    /// The plain members, on the frame's patches.
    Plain,
    /// The masked members, on its surface-masked patches.
    Masked,
}

impl Half {
    /// `plain` or `masked`.
    pub fn name(self) -> &'static str {
        match self {
            Half::Plain => "plain",
            Half::Masked => "masked",
        }
    }
}

/// Score `b` of every candidate of `frame`, empty when the frame has no candidate.
pub fn scores(net: &KernelNet, frame: &KernelFrame) -> Result<Vec<f64>> {
    scores_on(net, frame, false)
}

/// [`scores`] from the frame's plain (`masked = false`) or surface-masked patches
/// ([`KernelFrame::patches_for`]).
pub fn scores_on(net: &KernelNet, frame: &KernelFrame, masked: bool) -> Result<Vec<f64>> {
    if frame.is_empty() {
        return Ok(Vec::new());
    }
    let described = FrameCandidates { indices: &frame.candidates, node_offset: 0, node_count: frame.points.len() };
    let batch = CandidateBatch::new(net.kind().spec().node_count(), &[described], net.device())?;
    let patches = frame.patches_for(masked)?;
    let scores: Vec<f32> = net.score_frame(patches, frame.points.len(), &batch)?.scores.to_vec1()?;
    Ok(scores.into_iter().map(f64::from).collect())
}

/// [`scores`] on the fused path.
pub fn fused_scores(net: &FusedNet, frame: &KernelFrame) -> Result<Vec<f64>> {
    fused_scores_on(net, frame, false)
}

/// [`scores_on`] on the fused path.
pub fn fused_scores_on(net: &FusedNet, frame: &KernelFrame, masked: bool) -> Result<Vec<f64>> {
    if frame.is_empty() {
        return Ok(Vec::new());
    }
    let scores = net.score_frame(frame.patches_for(masked)?, frame.points.len(), &frame.candidates)?.scores;
    Ok(scores.into_iter().map(f64::from).collect())
}

/// Relevance `g` of every candidate of `frame` (softmax of the scores), empty when the frame
/// has no candidate.
pub fn relevance(net: &KernelNet, frame: &KernelFrame) -> Result<Vec<f64>> {
    Ok(vgs_geometry::select::softmax(&scores(net, frame)?)?)
}

/// [`relevance`] on the fused path.
pub fn fused_relevance(net: &FusedNet, frame: &KernelFrame) -> Result<Vec<f64>> {
    Ok(vgs_geometry::select::softmax(&fused_scores(net, frame)?)?)
}

/// The members' relevance: the softmax of their mean scores (empty when the frame has no
/// candidate or there is no member). With one member it is that member's [`relevance`].
pub fn combined_relevance(member_scores: impl IntoIterator<Item = Result<Vec<f64>>>) -> Result<Vec<f64>> {
    let mut sum: Vec<f64> = Vec::new();
    let mut count = 0usize;
    for b in member_scores {
        let b = b?;
        if count == 0 {
            sum = b;
        } else if b.len() != sum.len() {
            return Err(LearnError::InvalidConfig(format!(
                "ensemble members scored {} and {} candidates",
                sum.len(),
                b.len()
            )));
        } else {
            sum.iter_mut().zip(&b).for_each(|(s, x)| *s += x);
        }
        count += 1;
    }
    let scale = 1.0 / count.max(1) as f64;
    sum.iter_mut().for_each(|s| *s *= scale);
    Ok(vgs_geometry::select::softmax(&sum)?)
}

/// The gate between a kernel's two halves ([`KernelSettings::masked_members`]): the
/// relevances of whichever half, plain or masked (each [`combined_relevance`]), has the larger
/// top `g`, and which it is; the plain half on a tie, or when either is empty.
pub fn gated_relevance(plain: Vec<f64>, masked: Vec<f64>) -> (Vec<f64>, Half) {
    let top = |g: &[f64]| g.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if masked.len() == plain.len() && top(&masked) > top(&plain) {
        (masked, Half::Masked)
    } else {
        (plain, Half::Plain)
    }
}

/// A kernel's relevances from its networks' scores (`scores[r]` of network `r`, plain
/// members then masked ones): [`combined_relevance`] of the plain members, gated
/// ([`gated_relevance`]) against that of the masked ones when there are any (then also the
/// half that answered). On a video whose surface the demo did not show (`new_surface`,
/// [`KernelFrame::new_surface`]) the masked half answers every frame, and the plain members'
/// scores are ignored.
pub fn kernel_relevance(
    settings: &KernelSettings,
    mut scores: Vec<Result<Vec<f64>>>,
    new_surface: bool,
) -> Result<(Vec<f64>, Option<Half>)> {
    let masked = scores.split_off(settings.members.min(scores.len()));
    match (masked.is_empty(), new_surface) {
        (true, _) => Ok((combined_relevance(scores)?, None)),
        (false, true) => Ok((combined_relevance(masked)?, Some(Half::Masked))),
        (false, false) => {
            let (g, half) = gated_relevance(combined_relevance(scores)?, combined_relevance(masked)?);
            Ok((g, Some(half)))
        }
    }
}

/// Relevance `g` of every candidate of `frame` under a kernel's networks
/// ([`kernel_relevance`]; network `r` reads the patches [`KernelSettings::is_masked_member`]
/// says).
pub fn ensemble_relevance(members: &[KernelNet], settings: &KernelSettings, frame: &KernelFrame) -> Result<Vec<f64>> {
    Ok(gated_members(members, settings, frame)?.0)
}

fn gated_members(
    members: &[KernelNet],
    settings: &KernelSettings,
    frame: &KernelFrame,
) -> Result<(Vec<f64>, Option<Half>)> {
    let scores = members
        .iter()
        .enumerate()
        .map(|(r, net)| member_scores(settings, frame, r, |masked| scores_on(net, frame, masked)));
    kernel_relevance(settings, scores.collect(), frame.new_surface)
}

/// Network `r`'s scores for `frame` by `score` (told whether `r` is a masked member), or none
/// where it cannot answer: the plain members on a video whose surface the demo did not show
/// ([`kernel_relevance`] ignores their scores there, so they are not run).
fn member_scores(
    settings: &KernelSettings,
    frame: &KernelFrame,
    r: usize,
    score: impl FnOnce(bool) -> Result<Vec<f64>>,
) -> Result<Vec<f64>> {
    let masked = settings.is_masked_member(r);
    match frame.new_surface && settings.masked_members > 0 && !masked {
        true => Ok(Vec::new()),
        false => score(masked),
    }
}

/// The answer of one kernel (its members' networks) for a prepared frame.
pub fn kernel_output(members: &[KernelNet], settings: &KernelSettings, frame: &KernelFrame) -> Result<KernelOutput> {
    Ok(ranked_output(gated_members(members, settings, frame)?, settings, frame))
}

/// Top-1 and top-[`TOP_K`] of a frame from its relevances `g` (and the half that answered).
fn ranked_output((g, half): (Vec<f64>, Option<Half>), settings: &KernelSettings, frame: &KernelFrame) -> KernelOutput {
    let top: Vec<Ranked> = vgs_geometry::select::top_p_indices(&g, TOP_K)
        .into_iter()
        .map(|c| Ranked {
            candidate: c,
            points: frame.candidate_points(c).iter().map(|p| [p.x, p.y]).collect(),
            error: frame.errors[c].as_slice().to_vec(),
            confidence: g[c],
        })
        .collect();
    let best = top.first();
    KernelOutput {
        name: settings.name.clone(),
        kind: settings.kind.name().to_string(),
        valid: best.is_some(),
        points: best.map(|b| b.points.clone()).unwrap_or_default(),
        error: best.map(|b| b.error.clone()).unwrap_or_default(),
        confidence: best.map_or(0.0, |b| b.confidence),
        half: half.filter(|_| best.is_some()),
        top,
    }
}

/// A fresh model for `skill`: per kernel its members' networks, member `r` of kernel `i`
/// initialised from `config.seed + i + r`; the skill, front end and `training` stored in
/// the metadata.
pub fn new_skill_model(
    skill: &Skill,
    front: &FrontEndConfig,
    config: &ModelConfig,
    training: serde_json::Value,
    device: &Device,
) -> Result<SkillModel> {
    skill.validate()?;
    let mut kernels = Vec::with_capacity(skill.kernels.len());
    for (i, settings) in skill.kernels.iter().enumerate() {
        let config =
            ModelConfig { seed: config.seed.wrapping_add(i as u64), patch_size: front.patch.size, ..config.clone() };
        let settings_json =
            serde_json::to_value(settings).map_err(|e| LearnError::InvalidConfig(format!("skill settings: {e}")))?;
        kernels.push(KernelEntry {
            name: settings.name.clone(),
            kind: settings.kind.name().into(),
            config,
            settings: settings_json,
            members: settings.networks(),
        });
    }
    let front_json =
        serde_json::to_value(front).map_err(|e| LearnError::InvalidConfig(format!("front-end settings: {e}")))?;
    let meta = ModelMeta {
        format_version: vgs_model::FORMAT_VERSION,
        skill: skill.name.clone(),
        kernels,
        front_end: front_json,
        training,
        metrics: serde_json::Value::Null,
        demo: serde_json::Value::Null,
    };
    let mut model = SkillModel::new(meta, device)?;
    // A masked member starts where its plain twin starts ([`KernelSettings::seed_offset`]).
    for ((settings, entry), nets) in skill.kernels.iter().zip(&model.meta.kernels).zip(&mut model.nets) {
        let kind: KernelKind = entry.kind.parse()?;
        for (r, net) in nets.iter_mut().enumerate().skip(settings.members) {
            let seed = entry.config.seed.wrapping_add(settings.seed_offset(r) as u64);
            *net = KernelNet::new(kind, &ModelConfig { seed, ..entry.config.clone() }, device)?;
        }
    }
    Ok(model)
}

/// The skill and front end a model was trained with.
pub fn skill_of(meta: &ModelMeta) -> Result<(Skill, FrontEndConfig)> {
    let kernels = meta
        .kernels
        .iter()
        .map(|entry| {
            let settings: KernelSettings = serde_json::from_value(entry.settings.clone())
                .map_err(|e| LearnError::InvalidConfig(format!("kernel {}: settings: {e}", entry.name)))?;
            let kind: KernelKind = entry.kind.parse()?;
            if settings.kind != kind || settings.name != entry.name || settings.networks() != entry.members {
                return Err(LearnError::InvalidConfig(format!(
                    "kernel {}: settings disagree with the entry",
                    entry.name
                )));
            }
            Ok(settings)
        })
        .collect::<Result<Vec<_>>>()?;
    let front: FrontEndConfig = serde_json::from_value(meta.front_end.clone())
        .map_err(|e| LearnError::InvalidConfig(format!("front-end settings: {e}")))?;
    let skill =
        Skill { name: meta.skill.clone(), kernels, colour: front.detector.colour, patch_size: Some(front.patch.size) };
    skill.validate()?;
    Ok((skill, front))
}

/// What a model keeps of the demonstration it learned from (`ModelMeta::demo` in the model
/// JSON, written by [`crate::train()`] since session 17): the demo's dominant surface colours
/// ([`crate::Demo::surface`]), for the surface check of kernels with masked members
/// ([`crate::mask::surface_is_new`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelDemo {
    /// The demo's dominant colours (on its first frame).
    pub surface: SurfaceColours,
}

impl ModelDemo {
    /// The facts `meta` holds; `None` for a file written before session 17 (then every
    /// video is gated frame by frame, as before).
    /// An entry that does not parse, or whose colours are not finite values in [0, 1] or
    /// number more than [`crate::surface::SURFACE_CLUSTERS`] (what a fit gives), is an
    /// error.
    pub fn of(meta: &ModelMeta) -> Result<Option<Self>> {
        if meta.demo.is_null() {
            return Ok(None);
        }
        let facts: Self = serde_json::from_value(meta.demo.clone())
            .map_err(|e| LearnError::InvalidConfig(format!("the model's demo facts: {e}")))?;
        let centres = &facts.surface.centres;
        if centres.len() > crate::surface::SURFACE_CLUSTERS
            || centres.iter().flatten().any(|v| !(0.0..=1.0).contains(v))
        {
            return Err(LearnError::InvalidConfig(format!(
                "the model's demo facts: {} surface colours, each channel in [0, 1] expected, at most {}",
                centres.len(),
                crate::surface::SURFACE_CLUSTERS
            )));
        }
        Ok(Some(facts))
    }

    /// These facts as the model JSON stores them.
    pub fn to_json(&self) -> Result<serde_json::Value> {
        serde_json::to_value(self).map_err(|e| LearnError::InvalidConfig(format!("the demo facts: {e}")))
    }
}

/// A front end for `model`'s videos: its skill and settings, and the demo's colours for the
/// surface check ([`FrontEnd::set_demo_surface`]).
pub fn video_front_end(model: &SkillModel) -> Result<FrontEnd> {
    let (skill, front) = skill_of(&model.meta)?;
    let mut out = FrontEnd::new(&front, &skill)?;
    out.set_demo_surface(ModelDemo::of(&model.meta)?.map(|d| d.surface));
    Ok(out)
}

/// Which code runs a kernel's network in [`Inference`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Backend {
    /// The fused plain-Rust CPU path ([`FusedNet`]): networks on the CPU.
    Fused,
    /// candle ([`KernelNet::score_frame`]): networks on another device, or when asked for.
    Candle,
}

/// Per kernel, fused snapshots of its members when they live on the CPU (`None`: candle
/// runs them).
fn fused_nets(model: &SkillModel) -> Result<Vec<Option<Vec<FusedNet>>>> {
    model
        .nets
        .iter()
        .map(|members| {
            if members.iter().all(|net| net.device().is_cpu()) {
                Ok(Some(members.iter().map(KernelNet::fused).collect::<vgs_model::Result<Vec<_>>>()?))
            } else {
                Ok(None)
            }
        })
        .collect()
}

/// A trained skill ready to run on frames.
#[derive(Debug)]
pub struct Inference {
    model: SkillModel,
    front: FrontEnd,
    fused: Vec<Option<Vec<FusedNet>>>,
}

impl Inference {
    /// Detectors and networks for `model`; CPU networks get a fused weight snapshot.
    pub fn new(model: SkillModel) -> Result<Self> {
        Ok(Self { front: video_front_end(&model)?, fused: fused_nets(&model)?, model })
    }

    /// A fresh front end like this one's ([`video_front_end`]), for frames prepared apart
    /// and given to [`Inference::infer_prepared`].
    pub fn video_front_end(&self) -> Result<FrontEnd> {
        video_front_end(&self.model)
    }

    /// The backend of each kernel, in skill order.
    pub fn backends(&self) -> Vec<Backend> {
        self.fused.iter().map(|f| if f.is_some() { Backend::Fused } else { Backend::Candle }).collect()
    }

    /// Runs every kernel on candle (`false`) or back on the fused path where the network is on
    /// the CPU (`true`, the default; takes a fresh weight snapshot). Call it with `true` after
    /// changing the weights through [`Inference::model`].
    pub fn set_fused(&mut self, fused: bool) -> Result<()> {
        self.fused = if fused { fused_nets(&self.model)? } else { vec![None; self.model.nets.len()] };
        Ok(())
    }

    /// Loads `NAME.json` + `NAME.safetensors` onto `device`.
    pub fn load(path: impl AsRef<Path>, device: &Device) -> Result<Self> {
        Self::new(SkillModel::load(path, device)?)
    }

    /// The model.
    pub fn model(&self) -> &SkillModel {
        &self.model
    }

    /// The skill.
    pub fn skill(&self) -> &Skill {
        self.front.skill()
    }

    /// The next frame starts a new video (the front end's surface masking, if on, fits the
    /// new video's colours; [`crate::mask::SurfaceMask`]).
    pub fn new_video(&mut self) {
        self.front.new_video();
    }

    /// The surface check of the current video ([`FrontEnd::surface_is_new`]): `Some(true)`
    /// when its first frame showed a surface the demo did not, so kernels with masked
    /// members answer with their masked halves.
    pub fn surface_is_new(&self) -> Option<bool> {
        self.front.surface_is_new()
    }

    /// The front-end settings frames go through (the model's own).
    pub fn front_end(&self) -> &FrontEndConfig {
        self.front.config()
    }

    /// Every kernel's answer for `image`, in skill order.
    pub fn infer(&mut self, image: &RgbImage) -> Result<Vec<KernelOutput>> {
        let frames = self.front.frame(image)?;
        self.infer_prepared(&frames)
    }

    /// Every kernel's answer for frames already through the front end (`frames[kernel]`).
    pub fn infer_prepared(&self, frames: &[KernelFrame]) -> Result<Vec<KernelOutput>> {
        outputs(&self.model, &self.fused, self.front.skill(), frames)
    }
}

/// One-off inference: builds the detectors for `model` and runs every kernel on `image`
/// (use [`Inference`] for a video, it keeps the detectors).
pub fn infer(model: &SkillModel, image: &RgbImage) -> Result<Vec<KernelOutput>> {
    let mut front = video_front_end(model)?;
    let frames = front.frame(image)?;
    outputs(model, &fused_nets(model)?, front.skill(), &frames)
}

fn outputs(
    model: &SkillModel,
    fused: &[Option<Vec<FusedNet>>],
    skill: &Skill,
    frames: &[KernelFrame],
) -> Result<Vec<KernelOutput>> {
    if let Some((entry, _)) = model.meta.kernels.iter().zip(&model.nets).find(|(_, members)| members.is_empty()) {
        return Err(LearnError::InvalidConfig(format!("kernel {} has no network", entry.name)));
    }
    if frames.len() != skill.kernels.len()
        || model.nets.len() != skill.kernels.len()
        || fused.len() != skill.kernels.len()
    {
        return Err(LearnError::InvalidConfig(format!(
            "{} kernel frames and {} networks for a skill of {} kernels",
            frames.len(),
            model.nets.len(),
            skill.kernels.len()
        )));
    }
    skill
        .kernels
        .iter()
        .zip(model.nets.iter().zip(fused))
        .zip(frames)
        .map(|((settings, (members, fused)), frame)| match fused {
            Some(fused) => {
                // Members score in parallel (the fused path is one thread per network): four
                // members at N = 60 take 18.6 ms one after the other (BENCHMARKS.md, session 11).
                let score = |(r, net): (usize, &FusedNet)| {
                    member_scores(settings, frame, r, |masked| fused_scores_on(net, frame, masked))
                };
                let member_scores: Vec<Result<Vec<f64>>> = if fused.len() > 1 {
                    fused.par_iter().enumerate().map(score).collect()
                } else {
                    fused.iter().enumerate().map(score).collect()
                };
                Ok(ranked_output(kernel_relevance(settings, member_scores, frame.new_surface)?, settings, frame))
            }
            None => kernel_output(members, settings, frame),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The gate takes the half with the larger top g; the plain half on a tie or when the
    /// masked one is missing; with masked members the halves are split at `members`.
    #[test]
    fn the_gate_answers_with_the_more_confident_half() {
        let softmax = |b: &[f64]| vgs_geometry::select::softmax(b).unwrap();
        let (sure, unsure) = (softmax(&[4.0, 0.0, 0.0]), softmax(&[0.0, 1.0, 0.0]));
        assert_eq!(gated_relevance(unsure.clone(), sure.clone()), (sure.clone(), Half::Masked));
        assert_eq!(gated_relevance(sure.clone(), unsure.clone()), (sure, Half::Plain));
        assert_eq!(gated_relevance(unsure.clone(), unsure.clone()), (unsure.clone(), Half::Plain));
        assert_eq!(gated_relevance(unsure.clone(), Vec::new()), (unsure, Half::Plain));
        let mut settings =
            KernelSettings { members: 2, masked_members: 1, ..KernelSettings::for_kind(KernelKind::P2p) };
        // Plain members [0, 1, 0] and [0, 1, 0] (top g 0.58), masked [0, 0, 3] (top g 0.91).
        let scores = || vec![Ok(vec![0.0, 1.0, 0.0]), Ok(vec![0.0, 1.0, 0.0]), Ok(vec![0.0, 0.0, 3.0])];
        let g = kernel_relevance(&settings, scores(), false).unwrap();
        assert_eq!(g, (softmax(&[0.0, 0.0, 3.0]), Some(Half::Masked)));
        // Without masked members all three are averaged: [0, 2/3, 1].
        settings.masked_members = 0;
        settings.members = 3;
        let (g, half) = kernel_relevance(&settings, scores(), false).unwrap();
        assert_eq!(half, None);
        let expected = softmax(&[0.0, 2.0 / 3.0, 1.0]);
        assert!(g.iter().zip(&expected).all(|(a, b)| (a - b).abs() < 1e-12), "{g:?}");
        // A masked member that fails fails the kernel.
        settings.members = 2;
        settings.masked_members = 1;
        let failing = vec![Ok(vec![0.0]), Ok(vec![0.0]), Err(LearnError::InvalidConfig("x".into()))];
        assert!(kernel_relevance(&settings, failing, false).is_err());
    }

    /// A model's demo facts read back as written; a file without them has none; a malformed
    /// entry is an error when the model is loaded for inference.
    #[test]
    fn the_demo_facts_read_back_and_a_bad_entry_is_refused() {
        let skill = Skill::builtin("sorting").unwrap();
        let front = FrontEndConfig::default();
        let mut model =
            new_skill_model(&skill, &front, &ModelConfig::default(), serde_json::Value::Null, &Device::Cpu).unwrap();
        assert_eq!(ModelDemo::of(&model.meta).unwrap(), None);
        let facts = ModelDemo { surface: SurfaceColours { centres: vec![[0.5, 0.3, 0.2]] } };
        model.meta.demo = facts.to_json().unwrap();
        assert_eq!(ModelDemo::of(&model.meta).unwrap(), Some(facts));
        for bad in [
            serde_json::json!({"surface": 5}),
            serde_json::json!({"surface": {"centres": [[0.5, 1.5, 0.2]]}}),
            serde_json::json!({"surface": {"centres": vec![[0.5, 0.3, 0.2]; 7]}}),
        ] {
            model.meta.demo = bad;
            assert!(ModelDemo::of(&model.meta).unwrap_err().to_string().contains("the model's demo facts"));
        }
        let err = Inference::new(model).unwrap_err().to_string();
        assert!(err.contains("the model's demo facts"), "{err}");
    }

    /// On a new surface the masked half answers even where the plain half is the more
    /// confident; without masked members the flag changes nothing.
    #[test]
    fn a_new_surface_hands_the_answer_to_the_masked_half() {
        let mut settings =
            KernelSettings { members: 1, masked_members: 1, ..KernelSettings::for_kind(KernelKind::P2p) };
        let sure = vec![5.0, 0.0, 0.0];
        let unsure = vec![0.0, 0.5, 0.0];
        let scores = || vec![Ok(sure.clone()), Ok(unsure.clone())];
        let (g, half) = kernel_relevance(&settings, scores(), false).unwrap();
        assert_eq!((half, g[0] > 0.9), (Some(Half::Plain), true));
        let (g, half) = kernel_relevance(&settings, scores(), true).unwrap();
        assert_eq!(half, Some(Half::Masked));
        assert_eq!(g, vgs_geometry::select::softmax(&unsure).unwrap());
        // The plain members' scores are not looked at there (they are not run).
        let (g2, _) = kernel_relevance(&settings, vec![Ok(Vec::new()), Ok(unsure.clone())], true).unwrap();
        assert_eq!(g2, g);
        settings.masked_members = 0;
        let (g, half) = kernel_relevance(&settings, vec![Ok(sure.clone())], true).unwrap();
        assert_eq!((half, g), (None, vgs_geometry::select::softmax(&sure).unwrap()));
    }

    #[test]
    fn members_are_combined_by_their_mean_scores() {
        let softmax = |b: &[f64]| vgs_geometry::select::softmax(b).unwrap();
        // One member: its own relevance.
        let one = combined_relevance([Ok(vec![1.0, 2.0, 0.5])]).unwrap();
        assert_eq!(one, softmax(&[1.0, 2.0, 0.5]));
        // Two members that disagree: the softmax of their mean scores, [1, 1, −2].
        let two = combined_relevance([Ok(vec![3.0, -1.0, -2.0]), Ok(vec![-1.0, 3.0, -2.0])]).unwrap();
        let expected = softmax(&[1.0, 1.0, -2.0]);
        assert!(two.iter().zip(&expected).all(|(a, b)| (a - b).abs() < 1e-12), "{two:?}");
        // A candidate one member rules out stays out: mean score far below the others.
        let veto = combined_relevance([Ok(vec![5.0, 4.0]), Ok(vec![-20.0, 4.0])]).unwrap();
        assert!(veto[1] > 0.99, "{veto:?}");
        let arithmetic = (softmax(&[5.0, 4.0])[0] + softmax(&[-20.0, 4.0])[0]) / 2.0;
        assert!(arithmetic > 0.35, "the arithmetic mean would keep it at {arithmetic}");
        // Members that scored different frames, no member, an error: refused or empty.
        assert!(combined_relevance([Ok(vec![1.0]), Ok(vec![1.0, 2.0])]).is_err());
        assert!(combined_relevance(std::iter::empty()).unwrap().is_empty());
        assert!(combined_relevance([Err(LearnError::InvalidConfig("x".into()))]).is_err());
    }
}

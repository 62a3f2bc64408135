//! `vgs learn`: learn a skill's kernels from one demonstration video.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::skill::Skill;
use vgs_learn::train::{train, TrainConfig, TrainOptions};

use crate::groundtruth::{frames_of, DatasetTruth};

#[derive(Args, Debug)]
pub struct LearnArgs {
    /// The demonstration: a video file, a frame directory, or a `vgs sim` output directory
    /// (whose ground truth then gives the Acc proxy shown while learning).
    pub(crate) demo: PathBuf,
    /// A built-in skill (sorting, insertion, folding, screw, edge, rim) or a skill TOML file.
    #[arg(long, default_value = "sorting")]
    pub(crate) skill: String,
    /// Where to write MODEL.safetensors and MODEL.json.
    #[arg(long)]
    pub(crate) out: PathBuf,
    /// Seed of the weights and the mini-batch order.
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// Iterations per kernel (default: the trainer's).
    #[arg(long)]
    pub(crate) iterations: Option<usize>,
    /// Continue from the checkpoint in MODEL.ckpt/ if there is one.
    #[arg(long)]
    pub(crate) resume: bool,
    /// The training signal: `chained` (each candidate's own error over 40-frame chained
    /// tracks, the default) or `tracked` (the one-step tracked reward, the default before).
    #[arg(long, value_enum, default_value_t = Reward::Chained)]
    pub(crate) reward: Reward,
    /// Leave out the credit-fit term (each frame's selection also fitted to its candidates'
    /// own tracked credits, `ObjectiveConfig::credit_fit`, on since session 9 for kernels
    /// without a line role; see the vgs-learn docs).
    #[arg(long)]
    pub(crate) no_credit_fit: bool,
    /// Check still points for cover against the window where they first rested only, as
    /// before session 10 (`ObjectiveConfig::cover_reanchor_px` = 0; by default, once KLT has
    /// moved such a point 0.5 px and its window still matches, that window is checked next).
    /// Also what resumes a checkpoint written before session 10.
    #[arg(long)]
    pub(crate) no_cover_reanchor: bool,
    /// Plain patches instead of patches standardised per channel (`PatchConfig::standardise`,
    /// the default since session 9). Stored in the model, so `vgs infer` does the same.
    #[arg(long)]
    pub(crate) plain_patches: bool,
    /// Surface masking (`SurfaceMask`, off by default): the table's colours, fitted on each
    /// video's first frame, are set to grey before patches are cropped. Stored in the model,
    /// so `vgs infer` does the same. It learned the protocol's new tables and failed on other
    /// scenes (vgs-learn docs, session 12).
    #[arg(long)]
    pub(crate) surface_mask: bool,
    /// Detect keypoints on colour: FAST and Harris on the luma and the two opponent-colour
    /// channels (`DetectorConfig::colour`), so corners between surfaces of one brightness and
    /// different hue are found too. Default: the skill's (`colour` in a skill TOML). Stored
    /// in the model, so `vgs infer` detects the same way.
    #[arg(long)]
    pub(crate) colour: bool,
    /// The trainer's KLT follows points on the luma and the opponent-colour channels
    /// (`FrontEndConfig::colour_tracking`; training only: Sorting's `vgs learn` takes about 93 s
    /// with it against 69 s without).
    #[arg(long)]
    pub(crate) colour_tracking: bool,
    /// Networks trained per kernel, an ensemble whose scores inference averages (member r
    /// is the network `--seed S+r` trains alone; time grows with the count). Default: the
    /// skill's (`members` in a skill TOML; built-ins: 4 for Insertion's p2p, 1 otherwise).
    /// Masked members come on top (`--masked-members`).
    #[arg(long)]
    pub(crate) members: Option<usize>,
    /// Networks trained per kernel on surface-masked patches, gated against the plain
    /// members at inference (masked member j is plain member j on the masked patches; 0:
    /// none). Default: the skill's (`masked_members` in a skill TOML; built-ins: 4 for
    /// Insertion's p2p, 1 for Insertion's l2l, Sorting and Rim, 0 otherwise).
    #[arg(long)]
    pub(crate) masked_members: Option<usize>,
}

/// The training signal `vgs learn --reward` selects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Reward {
    /// Each candidate's own error over 40-frame point tracks (`TrainConfig::default()`).
    Chained,
    /// The one-step tracked reward, the default before session 4 (`TrainConfig::one_step_tracked()`).
    Tracked,
}

pub fn run(args: LearnArgs) -> Result<()> {
    let mut skill = Skill::resolve(&args.skill)?;
    if let Some(members) = args.members {
        skill.kernels.iter_mut().for_each(|k| k.members = members);
    }
    if let Some(masked) = args.masked_members {
        skill.kernels.iter_mut().for_each(|k| k.masked_members = masked);
    }
    skill.validate()?;
    let mut front_config = FrontEndConfig::default();
    front_config.patch.standardise = !args.plain_patches;
    front_config.detector.colour = args.colour || skill.colour;
    if let Some(size) = skill.patch_size {
        front_config.patch.size = size;
    }
    front_config.colour_tracking = args.colour_tracking;
    if args.surface_mask {
        front_config.surface_mask = vgs_learn::mask::SurfaceMask::on();
    }
    let mut front = FrontEnd::new(&front_config, &skill)?;
    let frames = frames_of(&args.demo);
    let truth = DatasetTruth::load(&args.demo)?;
    let bar = crate::progress::bar(truth.as_ref().map_or(0, |t| t.scene.frames as u64), "front end");
    let demo = Demo::from_source(&frames, &Default::default(), &mut front, &mut |n| bar.set_position(n as u64))
        .with_context(|| format!("reading the demo {}", frames.display()))?;
    bar.finish_and_clear();

    let base = match args.reward {
        Reward::Chained => TrainConfig::default(),
        Reward::Tracked => TrainConfig::one_step_tracked(),
    };
    let mut config = TrainConfig { seed: args.seed, checkpoint_every: 50, diagnose_every: 25, ..base };
    config.model.seed = args.seed;
    if args.no_credit_fit {
        config.objective.credit_fit = false;
    }
    if args.no_cover_reanchor {
        config.objective.cover_reanchor_px = 0.0;
    }
    if let Some(n) = args.iterations {
        config.iterations = n;
    }
    let judges: Vec<_> = skill.kernels.iter().map(|k| truth.as_ref().and_then(|t| t.judge(k.kind))).collect();
    let truth_fn =
        |frame: usize, kernel: usize, points: &[vgs_geometry::Point2<f64>]| match (&truth, judges.get(kernel)) {
            (Some(t), Some(Some(judge))) => {
                t.correct(judge, demo.source_indices.get(frame).copied().unwrap_or(frame), points)
            }
            _ => false,
        };
    let total = (config.iterations * skill.units().len()) as u64;
    let bar = crate::progress::bar(total, "learning");
    let mut report = |p: &vgs_learn::train::Progress<'_>| {
        bar.set_position((p.unit * p.iterations + p.iteration) as u64);
        let acc = p.diagnosis.map_or(String::new(), |d| format!(" acc≈{:.0}%", d.acc));
        let member = if p.members > 1 { format!(" {}/{}", p.member + 1, p.members) } else { String::new() };
        bar.set_message(format!("{}{member} J {:.3}{acc}", p.kernel_name, p.log.objective));
        true
    };
    let checkpoints = args.out.with_extension("ckpt");
    let options = TrainOptions {
        dir: Some(&checkpoints),
        resume: args.resume,
        truth: if truth.is_some() { Some(&truth_fn) } else { None },
        progress: Some(&mut report),
        ..TrainOptions::default()
    };
    let outcome = train(&skill, &front_config, &demo, &config, options)?;
    bar.finish_and_clear();
    outcome.model.save(&args.out).with_context(|| format!("writing the model {}", args.out.display()))?;
    for k in &outcome.kernels {
        let acc = k.diagnosis.as_ref().map_or(String::new(), |d| format!(", Acc on the demo {:.1} %", d.acc));
        let best = k.best_iteration.map_or(String::new(), |i| format!(", weights of iteration {i} (best running J)"));
        let name = vgs_model::member_prefix(&k.name, k.member);
        println!("{name}: {} iterations in {:.1} s, β {:.3}{best}{acc}", k.iterations, k.seconds, k.beta);
    }
    println!("wrote {}.safetensors and {}.json", args.out.display(), args.out.display());
    Ok(())
}

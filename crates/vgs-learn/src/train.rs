//! The trainer (ALGORITHM.md §4.5): per kernel of the skill, on the same demo, Adam on the
//! objective of [`crate::objective`] over shuffled mini-batches of transitions, with
//! gradient-norm clipping, atomic periodic checkpoints ([`crate::checkpoint`]) that `resume`
//! continues exactly, snapshots at chosen iterations, and a progress callback. At the end of
//! each kernel the weights with the best running mean of the batch objective are handed back
//! ([`TrainConfig::keep_best`], [`crate::best`]).
//!
//! Determinism: weights start from `model.seed + kernel`; mini-batch `i` of kernel `k` is
//! positions `i·B … i·B + B − 1` of a sequence of epoch permutations of the valid transitions,
//! each permutation drawn from `(seed, k, epoch)`; closure frames come from
//! `(seed, k, i)`. A run resumed from a checkpoint therefore computes exactly what the
//! uninterrupted run computes (same thread count: candle's CPU reductions are not reordered).
//!
//! **A batch's transitions on their own threads** (since session 21): `J` is the mean of one
//! term per transition, so each transition's gradient is taken on its own thread, with its
//! own single-thread pool for the numeric kernels, and the gradients are averaged in the
//! batch's order (the closure term, off by default, keeps the batch one graph). The result
//! does not depend on the machine's thread count. Candle's CPU barrier pool serves one
//! caller at a time, so a caller should run its elementwise ops inline (`CANDLE_NUM_THREADS=1`,
//! which `vgs` sets): `vgs learn` on the Sorting demo then takes 34.6 s against 64.6 s
//! before (one network; the same weights either way with or without the variable).
//!
//! **Ensembles** ([`crate::skill::KernelSettings::members`], since session 11): a kernel with
//! `R` members trains `R` networks one after the other on the same precomputed transitions.
//! Member `r` uses `seed + r` wherever a single network uses `seed` (its weights start from
//! `model.seed + kernel + r`), so member `r` is exactly the network that a run with
//! `--seed S + r` trains alone; β is frozen per member. A training *unit* is one member of one
//! kernel, in kernel then member order; progress, reports and checkpoints count units (one
//! per kernel when no kernel has more than one member, as before). **Masked members**
//! ([`crate::skill::KernelSettings::masked_members`], since session 14) follow a kernel's
//! plain ones: masked member `j` draws from `seed + j`, as plain member `j` does, and trains
//! on the frames' surface-masked patches ([`KernelFrame::masked_view`]) over the same
//! transitions.

use std::collections::HashMap;
use std::path::Path;
use std::time::Instant;

use candle_core::Device;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use vgs_model::{KernelNet, ModelConfig, SkillModel};

use crate::adam::Adam;
use crate::augment::AugmentConfig;
use crate::best::{BestState, BestWeights};
use crate::checkpoint::{model_tensors, read_checkpoint, write_checkpoint, CheckpointState, CHECKPOINT_VERSION};
use crate::data::{Demo, FrontEndConfig, KernelFrame};
use crate::diagnose::{diagnose, Diagnosis, TruthFn};
use crate::error::{LearnError, Result};
use crate::infer::{new_skill_model, ModelDemo};
use crate::objective::{
    frame_stats, frame_stats_with, objective, reward_delta, BatchLog, FrameAugment, ObjectiveConfig, RewardForm,
    TransitionChanges,
};
use crate::skill::Skill;

/// Everything a training run is a function of (besides the demo).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// Network sizes (`seed` seeds the weights).
    pub model: ModelConfig,
    /// The objective.
    pub objective: ObjectiveConfig,
    /// Photometric augmentation of the training patches ([`crate::augment`]).
    pub augment: AugmentConfig,
    /// Iterations per kernel (per member of an ensemble kernel). Default 400.
    pub iterations: usize,
    /// Transitions per mini-batch. Default 2.
    pub batch: usize,
    /// Frames between the two frames of a transition (the smallest gap). Default 40, the
    /// chained reward's horizon ([`crate::chain`]; 2 with the one-step tracked reward). With
    /// [`RewardForm::Chained`] a demo with fewer than `frame_gap + 1` frames uses its whole
    /// length as the one gap.
    pub frame_gap: usize,
    /// Largest gap: transitions `(t, t + g)` for every `g` in `frame_gap..=max_frame_gap`
    /// (a deviation when larger than `frame_gap`: long-range state changes also carry the
    /// demo's "error decreases overall" signal to frames without motion). Default 40 (only
    /// the horizon).
    pub max_frame_gap: usize,
    /// With [`RewardForm::Tracked`], drop transitions in which nothing moves: those whose mean
    /// `|Δφ|` over the followed candidates is below 10 % of the demo's 90th-percentile
    /// transition (a still frame says nothing about which association is being closed, and
    /// its only gradient, RSW's, sharpens whatever is selected). Default true.
    pub skip_still: bool,
    /// Also train on one transition from the demo's first frame (with candidates) to every
    /// later frame beyond `frame_gap`: `(first, t)`. A deviation for the goal state: a demo's
    /// last frames are still, so no horizon-long transition starts there, and the ones ending
    /// there credit whatever moved in the 40 frames before (on Insertion, after the contact,
    /// two points of the withdrawing arm). Credit from the start measures what the whole
    /// demonstration closed (`--example trainer_credit`). Needs [`RewardForm::Chained`]; the
    /// still-transition filter judges these transitions among themselves. Default false (see
    /// [`crate::history`]).
    pub from_start: bool,
    /// Adam learning rate. Default 1e-3 (3e-3 measured unstable with the tracked reward).
    pub learning_rate: f64,
    /// Global gradient-norm clip (≤ 0: none). Default 1.0.
    pub clip_norm: f64,
    /// Hand back, at the end of each kernel, the weights with the highest running mean of the
    /// batch objective ([`crate::best`]; model selection by `J`, no labels). Default true.
    pub keep_best: bool,
    /// Window of that running mean, iterations (capped at `iterations / 8`). Default 50.
    pub best_window: usize,
    /// Seed of the mini-batch order.
    pub seed: u64,
    /// Write a checkpoint every this many iterations (0: never; needs a directory).
    pub checkpoint_every: usize,
    /// Iterations (1-based counts) after which a snapshot model is saved (needs a directory),
    /// per unit, as `snapshot-KERNEL-IIIIII` (`snapshot-KERNEL.member{r}-IIIIII` for members
    /// r ≥ 1). A snapshot is the whole model at that moment: in an ensemble, the members after
    /// the current one are still untrained there, and inference averages them in.
    pub snapshots: Vec<usize>,
    /// Run the ground-truth diagnostics every this many iterations (0: only at the end; needs
    /// a truth predicate).
    pub diagnose_every: usize,
    /// Evaluate every this-many-th demo frame in diagnostics. Default 5.
    pub diagnose_stride: usize,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            model: ModelConfig::default(),
            objective: ObjectiveConfig::default(),
            augment: AugmentConfig::default(),
            iterations: 400,
            batch: 2,
            frame_gap: 40,
            max_frame_gap: 40,
            skip_still: true,
            from_start: false,
            learning_rate: 1e-3,
            clip_norm: 1.0,
            keep_best: true,
            best_window: 50,
            seed: 0,
            checkpoint_every: 0,
            snapshots: Vec::new(),
            diagnose_every: 0,
            diagnose_stride: 5,
        }
    }
}

impl TrainConfig {
    /// The defaults before session 4: the one-step tracked reward ([`RewardForm::Tracked`],
    /// transitions of 2 frames, `Log { floor_px: 10, closed_px: 0 }`, β = 10) and no credit
    /// fit, everything else as [`TrainConfig::default`]. Kept for comparison (`vgs learn --reward tracked`).
    pub fn one_step_tracked() -> Self {
        let mut config = TrainConfig { frame_gap: 2, max_frame_gap: 2, ..TrainConfig::default() };
        config.objective.reward_form = RewardForm::Tracked;
        config.objective.error_scale = crate::objective::ErrorScale::Log { floor_px: 10.0, closed_px: 0.0 };
        config.objective.beta = Some(10.0);
        // The credit fit (session 9) was measured with the chained reward only.
        config.objective.credit_fit = false;
        config
    }

    /// Checks ranges.
    pub fn validate(&self) -> Result<()> {
        self.model.validate()?;
        self.objective.validate()?;
        self.augment.validate()?;
        if self.batch == 0 || self.frame_gap == 0 || !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return Err(LearnError::InvalidConfig("batch ≥ 1, frame_gap ≥ 1 and learning_rate > 0".into()));
        }
        if !self.clip_norm.is_finite() {
            return Err(LearnError::InvalidConfig("clip_norm must be finite".into()));
        }
        if self.from_start && self.objective.reward_form != RewardForm::Chained {
            // One KLT step cannot follow the first frame's points to a frame 100 frames on.
            return Err(LearnError::InvalidConfig("from_start needs the chained reward".into()));
        }
        Ok(())
    }
}

/// What the progress callback sees after each iteration.
#[derive(Debug, Clone)]
pub struct Progress<'a> {
    /// Kernel index in the skill.
    pub kernel: usize,
    /// Kernel name.
    pub kernel_name: &'a str,
    /// Ensemble member of that kernel being trained (0-based).
    pub member: usize,
    /// That kernel's network count (plain members, then masked ones).
    pub members: usize,
    /// Training unit (a member of a kernel, kernel then member order) and the unit count:
    /// the run's progress is `(unit · iterations + iteration) / (units · iterations)`.
    pub unit: usize,
    /// Units in the run.
    pub units: usize,
    /// Iterations of this member done.
    pub iteration: usize,
    /// Iterations per member.
    pub iterations: usize,
    /// Monitoring values of the last batch.
    pub log: BatchLog,
    /// The latest ground-truth diagnosis of this kernel, if truth was supplied.
    pub diagnosis: Option<&'a Diagnosis>,
    /// Seconds since the run (or resume) started.
    pub elapsed_s: f64,
    /// Estimated seconds left for the whole skill.
    pub eta_s: f64,
}

/// Optional parts of a run.
pub struct TrainOptions<'a> {
    /// Directory for checkpoints and snapshots.
    pub dir: Option<&'a Path>,
    /// Continue from the directory's checkpoint if there is one.
    pub resume: bool,
    /// Ground truth for diagnostics.
    pub truth: Option<TruthFn<'a>>,
    /// Called after every iteration; returning `false` stops the run (a checkpoint is not
    /// written for the stop itself).
    pub progress: Option<&'a mut dyn FnMut(&Progress<'_>) -> bool>,
    /// Device of the networks.
    pub device: Device,
}

impl Default for TrainOptions<'_> {
    fn default() -> Self {
        Self { dir: None, resume: false, truth: None, progress: None, device: Device::Cpu }
    }
}

/// Per-unit summary of a run: one kernel's network, or one member of its ensemble.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct KernelReport {
    /// Kernel name.
    pub name: String,
    /// Ensemble member (0 for a kernel with one network).
    #[serde(default)]
    pub member: usize,
    /// The frozen β.
    pub beta: f64,
    /// Valid transitions in the demo.
    pub transitions: usize,
    /// Iterations done.
    pub iterations: usize,
    /// The iteration whose weights were handed back ([`TrainConfig::keep_best`]); `None`
    /// when the last weights were kept.
    #[serde(default)]
    pub best_iteration: Option<usize>,
    /// Mean monitoring values over the last 10 % of iterations (of this session).
    pub final_log: BatchLog,
    /// Last ground-truth diagnosis, if truth was supplied.
    pub diagnosis: Option<Diagnosis>,
    /// Seconds spent on this unit (this session; the kernel's shared precompute counts to its
    /// first member).
    pub seconds: f64,
}

/// What a run produced.
#[derive(Debug)]
pub struct TrainOutcome {
    /// The trained model (metadata: skill, front end, training config, metrics).
    pub model: SkillModel,
    /// Per-unit summaries, kernel then member order (units finished before a resume are
    /// absent).
    pub kernels: Vec<KernelReport>,
    /// Whether the progress callback stopped the run.
    pub stopped: bool,
}

/// Valid transitions `(t, t + g)`, `g` in `gaps`: both frames have candidates.
pub fn transitions(frames: &[&KernelFrame], gaps: std::ops::RangeInclusive<usize>) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for gap in gaps {
        for t in 0..frames.len().saturating_sub(gap) {
            if !frames[t].is_empty() && !frames[t + gap].is_empty() {
                out.push((t, t + gap));
            }
        }
    }
    out
}

/// `(first, t)` for every frame `t` with candidates more than `gap` frames after `first`, the
/// first frame with candidates ([`TrainConfig::from_start`]; the trainer passes the largest
/// gap, so no transition is drawn twice).
pub fn from_start_transitions(frames: &[&KernelFrame], gap: usize) -> Vec<(usize, usize)> {
    let Some(first) = frames.iter().position(|f| !f.is_empty()) else {
        return Vec::new();
    };
    (first + gap + 1..frames.len()).filter(|&t| !frames[t].is_empty()).map(|t| (first, t)).collect()
}

/// β = 1 / median |Δ‖Ec‖| over `pairs` (with their tracked `changes`, if any) with the
/// network as it is (1 if that is 0).
pub fn initial_beta(
    net: &KernelNet,
    frames: &[&KernelFrame],
    pairs: &[(usize, usize)],
    changes: Option<&[TransitionChanges]>,
    config: &ObjectiveConfig,
) -> Result<f64> {
    let mut stats = vec![None; frames.len()];
    let used: Vec<usize> = (0..frames.len()).filter(|&t| !frames[t].is_empty()).collect();
    for chunk in used.chunks(8) {
        let subset: Vec<&KernelFrame> = chunk.iter().map(|&t| frames[t]).collect();
        for (&t, s) in chunk.iter().zip(frame_stats(net, &subset, config)?) {
            stats[t] = Some(s);
        }
    }
    let mut deltas = Vec::with_capacity(pairs.len());
    for (i, &(a, b)) in pairs.iter().enumerate().take(10_000) {
        if let (Some(s0), Some(s1)) = (&stats[a], &stats[b]) {
            let d = f64::from(reward_delta(s0, s1, changes.and_then(|c| c.get(i)))?.to_scalar::<f32>()?).abs();
            if d.is_finite() {
                deltas.push(d);
            }
        }
    }
    deltas.sort_by(f64::total_cmp);
    let median = deltas.get(deltas.len() / 2).copied().unwrap_or(0.0);
    Ok(if median > 1e-9 { 1.0 / median } else { 1.0 })
}

/// Which transitions (indices into the valid list) mini-batch `iteration` uses.
pub fn batch_indices(seed: u64, kernel: usize, iteration: usize, batch: usize, count: usize) -> Vec<usize> {
    let mut out = Vec::with_capacity(batch);
    if count == 0 {
        return out;
    }
    let mut cached: Option<(usize, Vec<usize>)> = None;
    for p in iteration * batch..iteration * batch + batch {
        let epoch = p / count;
        if cached.as_ref().is_none_or(|(e, _)| *e != epoch) {
            let mut order: Vec<usize> = (0..count).collect();
            order.shuffle(&mut ChaCha8Rng::seed_from_u64(mix(seed, kernel as u64, epoch as u64, 1)));
            cached = Some((epoch, order));
        }
        if let Some((_, order)) = &cached {
            out.push(order[p % count]);
        }
    }
    out
}

fn mix(seed: u64, kernel: u64, index: u64, stream: u64) -> u64 {
    let mut x = seed ^ 0x9E37_79B9_7F4A_7C15u64.wrapping_mul(kernel + 1) ^ index.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x ^= stream.wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// Trains every kernel of `skill` on `demo` (prepared with the same skill).
pub fn train(
    skill: &Skill,
    front: &FrontEndConfig,
    demo: &Demo,
    config: &TrainConfig,
    mut options: TrainOptions<'_>,
) -> Result<TrainOutcome> {
    config.validate()?;
    if (front.patch.centre || front.patch.standardise) && (config.augment.enabled || config.augment.surface) {
        // Both read a patch's colours back as `v·std + mean`, which centred patches are not.
        return Err(LearnError::InvalidConfig(
            "centred or standardised patches (patch.centre, patch.standardise) cannot be trained with the colour augmentation or the surface randomisation"
                .into(),
        ));
    }
    if let Some(size) = skill.patch_size.filter(|&s| s != front.patch.size) {
        // The model stores `front`: inference must cut the patches the skill was learned on.
        return Err(LearnError::InvalidConfig(format!(
            "skill {} is learned on {size}-pixel patches but the front end cuts {}-pixel ones",
            skill.name, front.patch.size
        )));
    }
    let config_json = settings_json(config)?;
    let model = new_skill_model(skill, front, &config.model, config_json.clone(), &options.device)?;
    let units = skill.units();
    // Networks per kernel (plain members, then masked ones).
    let members: Vec<usize> = skill.kernels.iter().map(|k| k.networks()).collect();
    let mut state = CheckpointState {
        version: CHECKPOINT_VERSION,
        kernel: 0,
        iteration: 0,
        betas: vec![None; units.len()],
        adam_step: 0,
        weights: String::new(),
        config: config_json,
        best: BestState::default(),
        front_end: settings_json(front)?,
        members: members.clone(),
    };
    let mut restored = None;
    if let (true, Some(dir)) = (options.resume, options.dir) {
        if let Some((saved, tensors)) = read_checkpoint(dir)? {
            let differing = checkpoint_differences(&saved, config, front, &members, units.len())?;
            if !differing.is_empty() {
                return Err(LearnError::Checkpoint {
                    path: dir.join(crate::checkpoint::STATE_FILE),
                    message: format!(
                        "it was written by a run with another configuration, front end or skill: {}",
                        differing.join("; ")
                    ),
                });
            }
            model.assign(&model_tensors(&tensors), &dir.join(&saved.weights))?;
            let front_end = std::mem::take(&mut state.front_end);
            state = CheckpointState { config: state.config.clone(), front_end, members: members.clone(), ..saved };
            restored = Some(tensors);
        }
    }
    let started = Instant::now();
    let total_iterations = (units.len() * config.iterations).max(1);
    let done_before = state.kernel * config.iterations + state.iteration;
    let mut reports = Vec::new();
    let mut stopped = false;
    // The current kernel's precomputed transitions, shared by its members.
    let mut prepared: Option<KernelTransitions> = None;
    // One single-thread pool per transition of a batch (`BatchStep::pools`); none where they
    // cannot be built (the batch then runs as one graph on the caller's pool).
    let pools: Vec<rayon::ThreadPool> =
        (0..config.batch).map_while(|_| rayon::ThreadPoolBuilder::new().num_threads(1).build().ok()).collect();
    for u in state.kernel..units.len() {
        let unit_started = Instant::now();
        let (k, r) = units[u];
        let net = &model.nets[k][r];
        // Member r draws everything a single network draws from `seed` from `seed + r`; a
        // masked member from its plain twin's seed, on the masked patches.
        let settings = &skill.kernels[k];
        let seed = config.seed.wrapping_add(settings.seed_offset(r) as u64);
        let masked_frames: Vec<KernelFrame>;
        let frames = match settings.is_masked_member(r) {
            true => {
                masked_frames =
                    demo.kernel_frames(k).into_iter().map(KernelFrame::masked_view).collect::<Result<_>>()?;
                masked_frames.iter().collect()
            }
            false => demo.kernel_frames(k),
        };
        // The kernel's own objective settings (the closure tolerance of ellipse kernels, its
        // GCR weight).
        let objective_config = config.objective.for_settings(&skill.kernels[k]);
        let current = match prepared.take() {
            Some(p) if p.kernel == k => p,
            _ => kernel_transitions(demo, skill, k, &frames, config, &objective_config)?,
        };
        let KernelTransitions { pairs, changes, .. } = prepared.insert(current);
        let beta = match (state.betas[u], config.objective.beta) {
            (Some(b), _) | (None, Some(b)) => b,
            (None, None) => initial_beta(net, &frames, pairs, changes.as_deref(), &objective_config)?,
        };
        state.betas[u] = Some(beta);
        let mut adam = Adam::new(net.vars(), config.learning_rate)?;
        let first = if u == state.kernel { state.iteration } else { 0 };
        let mut best = BestWeights::new(config.best_window, config.iterations);
        if let (Some(tensors), true) = (restored.take(), first > 0) {
            adam.restore(&tensors, state.adam_step)?;
            best = BestWeights::from_checkpoint(config.best_window, config.iterations, &state.best, &tensors);
        }
        let non_empty: Vec<usize> = (0..frames.len()).filter(|&t| !frames[t].is_empty()).collect();
        let kernel_augment = config.augment.for_kernel(&skill.kernels[k]);
        let mut logs: Vec<BatchLog> = Vec::new();
        let mut diagnosis: Option<Diagnosis> = None;
        for it in first..config.iterations {
            let chosen = batch_indices(seed, k, it, config.batch, pairs.len());
            let closure = closure_frames(config, seed, k, it, &non_empty);
            let step = BatchStep {
                net,
                frames: &frames,
                pairs,
                changes: changes.as_deref(),
                objective: &objective_config,
                augment: kernel_augment.any().then_some(&kernel_augment),
                patch: &front.patch,
                surface: &demo.surface,
                seed,
                kernel: k,
                iteration: it,
                beta,
                pools: &pools,
            };
            let (grads, log) = step.gradients(&chosen, closure)?;
            adam.step(&grads, config.clip_norm)?;
            logs.push(log);
            let done = it + 1;
            if config.keep_best {
                best.observe(done, log.objective, net)?;
            }
            if let Some(dir) = options.dir {
                if config.checkpoint_every > 0 && done % config.checkpoint_every == 0 {
                    state.kernel = u;
                    state.iteration = done;
                    state.adam_step = adam.step_count();
                    state.weights = format!("ckpt-{u}-{done:06}.safetensors");
                    let (best_state, best_tensors) = best.to_checkpoint();
                    state.best = best_state;
                    write_checkpoint(dir, &model, Some(&adam), best_tensors, &state)?;
                }
                if config.snapshots.contains(&done) {
                    let name = vgs_model::member_prefix(&skill.kernels[k].name, r);
                    model.save(dir.join(format!("snapshot-{name}-{done:06}")))?;
                }
            }
            if let Some(truth) = options.truth {
                let due = config.diagnose_every > 0 && done % config.diagnose_every == 0;
                if due || done == config.iterations {
                    diagnosis = Some(diagnose(net, k, &frames, truth, config.diagnose_stride)?);
                }
            }
            if let Some(callback) = options.progress.as_mut() {
                let elapsed = started.elapsed().as_secs_f64();
                let finished = u * config.iterations + done - done_before;
                let left = total_iterations.saturating_sub(u * config.iterations + done);
                let progress = Progress {
                    kernel: k,
                    kernel_name: &skill.kernels[k].name,
                    member: r,
                    members: members[k],
                    unit: u,
                    units: units.len(),
                    iteration: done,
                    iterations: config.iterations,
                    log,
                    diagnosis: diagnosis.as_ref(),
                    elapsed_s: elapsed,
                    eta_s: elapsed / finished.max(1) as f64 * left as f64,
                };
                if !callback(&progress) {
                    stopped = true;
                    break;
                }
            }
        }
        if config.keep_best && !stopped {
            best.restore(net)?;
            if let Some(truth) = options.truth {
                diagnosis = Some(diagnose(net, k, &frames, truth, config.diagnose_stride)?);
            }
        }
        reports.push(KernelReport {
            name: skill.kernels[k].name.clone(),
            member: r,
            best_iteration: (config.keep_best && !stopped).then(|| best.best_iteration()).filter(|&i| i > 0),
            beta,
            transitions: pairs.len(),
            iterations: first + logs.len(),
            final_log: tail_mean(&logs),
            diagnosis,
            seconds: unit_started.elapsed().as_secs_f64(),
        });
        if stopped {
            break;
        }
        if let (Some(dir), true) = (options.dir, config.checkpoint_every > 0) {
            state.kernel = u + 1;
            state.iteration = 0;
            state.adam_step = 0;
            state.weights = format!("ckpt-{}-{:06}.safetensors", u + 1, 0);
            state.best = BestState::default();
            write_checkpoint(dir, &model, None, HashMap::new(), &state)?;
        }
    }
    let mut model = model;
    model.meta.metrics = serde_json::to_value(&reports).unwrap_or(serde_json::Value::Null);
    model.meta.demo = ModelDemo { surface: demo.surface.clone() }.to_json()?;
    Ok(TrainOutcome { model, kernels: reports, stopped })
}

/// One training step's inputs: everything but the batch it is run on.
struct BatchStep<'a> {
    net: &'a KernelNet,
    frames: &'a [&'a KernelFrame],
    pairs: &'a [(usize, usize)],
    changes: Option<&'a [TransitionChanges]>,
    objective: &'a ObjectiveConfig,
    augment: Option<&'a AugmentConfig>,
    patch: &'a vgs_vision::PatchConfig,
    surface: &'a crate::surface::SurfaceColours,
    seed: u64,
    kernel: usize,
    iteration: usize,
    beta: f64,
    /// One single-thread pool per transition of a batch: the rayon-parallel kernels (`gemm`)
    /// of each transition's graph run on its own pool, so the two transitions do not compete
    /// for the global one. Measured (`vgs learn` on the Sorting demo, one run each, the same
    /// weights file every time): these pools with candle's barrier pool inline
    /// (`CANDLE_NUM_THREADS=1`, as `vgs` sets) 34.6 s; without these pools, everything on one
    /// thread per transition (`RAYON_NUM_THREADS=1`) 40.9 s; the shared pools 66.7–70.0 s.
    pools: &'a [rayon::ThreadPool],
}

impl BatchStep<'_> {
    /// The gradient of `−J` over the transitions `chosen` (indices into `pairs`) and the
    /// batch's log. `J` is the mean of one term per transition (with the closure term off),
    /// so each transition's gradient is taken on its own thread — the batch's two run on the
    /// two cores — and the gradients are averaged in the batch's order: the same result on
    /// any machine, and within float rounding of the joint graph. With the closure term the
    /// batch is one graph.
    fn gradients(
        &self,
        chosen: &[usize],
        closure: Option<(usize, usize)>,
    ) -> Result<(candle_core::backprop::GradStore, BatchLog)> {
        if closure.is_some() || chosen.len() < 2 || self.pools.len() < chosen.len() {
            return self.joint(chosen, closure);
        }
        let parts: Vec<Result<(candle_core::backprop::GradStore, BatchLog)>> = std::thread::scope(|scope| {
            let handles: Vec<_> = chosen
                .iter()
                .zip(self.pools)
                .map(|(&i, pool)| scope.spawn(move || pool.install(|| self.joint(&[i], None))))
                .collect();
            handles
                .into_iter()
                .map(|h| {
                    h.join().unwrap_or_else(|_| Err(LearnError::InvalidConfig("a training thread panicked".into())))
                })
                .collect()
        });
        let mut parts = parts.into_iter().collect::<Result<Vec<_>>>()?.into_iter();
        let Some((mut grads, mut log)) = parts.next() else {
            return Err(LearnError::InvalidConfig("objective needs at least one transition".into()));
        };
        let count = chosen.len() as f64;
        let rest: Vec<_> = parts.collect();
        for var in self.net.vars().values() {
            let var = var.as_tensor();
            let mut sum = grads.remove(var);
            for (other, _) in &rest {
                sum = match (sum, other.get(var)) {
                    (Some(a), Some(b)) => Some((a + b)?),
                    (a, b) => a.or_else(|| b.cloned()),
                };
            }
            if let Some(sum) = sum {
                grads.insert(var, (sum / count)?);
            }
        }
        for (_, other) in &rest {
            log.add(other);
        }
        log.scale(1.0 / count);
        Ok((grads, log))
    }

    /// The nodes of frame `t` that rival recolouring may touch: those of no candidate whose
    /// fitted credit (a transition of `chosen` that starts or ends at `t`) lies within
    /// `η·ln 2` of the frame's best, i.e. with at least half the best one's fit target
    /// ([`crate::augment::rival_nodes`]). `None` where no chosen transition fits frame `t`
    /// (a frame the association fit leaves empty, or a kernel without the association fit).
    fn rivals_of(&self, t: usize, chosen: &[usize]) -> Option<Vec<bool>> {
        let changes = self.changes?;
        let credits = chosen.iter().find_map(|&i| {
            let fit = changes[i].fit.as_ref()?;
            let side = match (self.pairs[i].0 == t, self.pairs[i].1 == t) {
                (true, _) => &fit.0,
                (_, true) => &fit.1,
                _ => return None,
            };
            (!side.is_empty()).then_some(side)
        })?;
        let margin = (self.objective.association_temperature * 2f64.ln()) as f32;
        let k = self.net.kind().spec().node_count();
        let frame = self.frames[t];
        Some(crate::augment::rival_nodes(credits, &frame.candidates, k, frame.points.len(), margin))
    }

    /// The gradient of `−J` over `chosen` (and the closure frames) as one graph.
    fn joint(
        &self,
        chosen: &[usize],
        closure: Option<(usize, usize)>,
    ) -> Result<(candle_core::backprop::GradStore, BatchLog)> {
        let (pairs, frames) = (self.pairs, self.frames);
        let mut wanted: Vec<usize> = chosen.iter().flat_map(|&i| [pairs[i].0, pairs[i].1]).collect();
        if let Some((a, b)) = closure {
            // The end-only closure term never reads its start frame: don't run the net on it.
            if !self.objective.closure_end_only {
                wanted.push(a);
            }
            wanted.push(b);
        }
        wanted.sort_unstable();
        wanted.dedup();
        let subset: Vec<&KernelFrame> = wanted.iter().map(|&t| frames[t]).collect();
        let position = |t: usize| wanted.binary_search(&t).unwrap_or(0);
        let augment = self.augment.map(|config| FrameAugment {
            patch: self.patch,
            config,
            seeds: wanted
                .iter()
                .map(|&t| mix(self.seed, self.kernel as u64, (self.iteration * frames.len() + t) as u64, 3))
                .collect(),
            surface: Some(self.surface),
            rivals: match config.rival_recolour > 0.0 {
                true => wanted.iter().map(|&t| self.rivals_of(t, chosen)).collect(),
                false => Vec::new(),
            },
        });
        let stats = frame_stats_with(self.net, &subset, self.objective, augment.as_ref())?;
        let batch_pairs: Vec<(usize, usize)> =
            chosen.iter().map(|&i| (position(pairs[i].0), position(pairs[i].1))).collect();
        let closure_pos = closure.map(|(a, b)| (position(a), position(b)));
        let batch_changes: Option<Vec<&TransitionChanges>> =
            self.changes.map(|all| chosen.iter().map(|&i| &all[i]).collect());
        let (j, log) =
            objective(&stats, &batch_pairs, batch_changes.as_deref(), closure_pos, self.beta, self.objective)?;
        Ok((j.neg()?.backward()?, log))
    }
}

/// A kernel's training transitions and their tracked changes, computed once and shared by
/// its ensemble members.
struct KernelTransitions {
    /// The kernel they belong to.
    kernel: usize,
    /// The transitions `(t, t')` trained on.
    pairs: Vec<(usize, usize)>,
    /// Their tracked per-candidate changes (`None` for the independent reward).
    changes: Option<Vec<TransitionChanges>>,
}

/// The transitions kernel `k` trains on: every gap of the configuration (or the whole demo
/// when it is shorter than the horizon), the transitions from the start if asked, tracked,
/// still ones dropped.
fn kernel_transitions(
    demo: &Demo,
    skill: &Skill,
    k: usize,
    frames: &[&KernelFrame],
    config: &TrainConfig,
    objective_config: &crate::objective::ObjectiveConfig,
) -> Result<KernelTransitions> {
    let mut gaps = config.frame_gap..=config.max_frame_gap.max(config.frame_gap);
    if config.objective.reward_form == RewardForm::Chained && frames.len() <= config.frame_gap {
        // A demo shorter than the horizon: one transition over its whole length.
        let whole = frames.len().saturating_sub(1).max(1);
        gaps = whole..=whole;
    }
    let used_gap = *gaps.start();
    let mut pairs = transitions(frames, gaps.clone());
    let ordinary = pairs.len();
    if config.from_start {
        pairs.extend(from_start_transitions(frames, *gaps.end()));
    }
    let mut changes = match config.objective.reward_form {
        RewardForm::Independent => None,
        form @ (RewardForm::Tracked | RewardForm::Chained) => {
            Some(tracked_changes(demo, skill.kernels[k].kind, frames, &pairs, objective_config, form)?)
        }
    };
    if let (Some(all), true) = (&mut changes, config.skip_still) {
        let keep = moving_transitions_in_groups(all, ordinary);
        pairs = keep.iter().map(|&i| pairs[i]).collect();
        *all = keep.iter().map(|&i| all[i].clone()).collect();
    }
    if pairs.is_empty() {
        return Err(LearnError::BadDemo(format!(
            "kernel {}: no two frames {} apart both have candidates",
            skill.kernels[k].name, used_gap
        )));
    }
    Ok(KernelTransitions { kernel: k, pairs, changes })
}

/// What keeps `saved` from resuming this run (empty: nothing): each setting of the
/// configuration or the recorded front end that differs, named; other members per kernel
/// (or another kernel count); a state that does not fit this run's units and iterations.
/// Compared as settings, not as JSON text: a checkpoint written before a setting existed reads
/// it as that setting's value for such files (its serde default: the behaviour before the
/// setting, e.g. no credit fit). A checkpoint without a whole section (no `objective`) would
/// read that section's current defaults; every checkpoint written so far has them all. One
/// that recorded no front end (before session 9) is not checked there.
fn checkpoint_differences(
    saved: &CheckpointState,
    config: &TrainConfig,
    front: &FrontEndConfig,
    members: &[usize],
    unit_count: usize,
) -> Result<Vec<String>> {
    let mut differing = match serde_json::from_value::<TrainConfig>(saved.config.clone()) {
        Ok(c) if c == *config => vec![],
        Ok(c) => {
            let named = differing_settings("", &settings_json(&c)?, &settings_json(config)?);
            // Settings that differ yet serialise alike would name nothing: say so.
            if named.is_empty() {
                vec!["the configuration".to_string()]
            } else {
                named
            }
        }
        Err(e) => vec![format!("its configuration does not read ({e})")],
    };
    if !saved.front_end.is_null() {
        match serde_json::from_value::<FrontEndConfig>(saved.front_end.clone()) {
            Ok(f) if f == *front => {}
            Ok(f) => differing.extend(differing_settings("front end ", &settings_json(&f)?, &settings_json(front)?)),
            Err(e) => differing.push(format!("its front end does not read ({e})")),
        }
    }
    // Before ensembles a checkpoint recorded no members: one per kernel, a β each.
    let saved_members = if saved.members.is_empty() { vec![1; saved.betas.len()] } else { saved.members.clone() };
    if saved_members.len() != members.len() {
        differing.push(format!("{} kernels, this skill has {}", saved_members.len(), members.len()));
    } else if saved_members != members {
        differing.push(format!("members per kernel (checkpoint {saved_members:?}, this skill {members:?})"));
    } else if saved.betas.len() != unit_count || saved.kernel > unit_count || saved.iteration > config.iterations {
        differing.push(format!(
            "its state (unit {} of {}, iteration {}, {} β) does not fit {unit_count} units of {} iterations",
            saved.kernel,
            saved_members.iter().sum::<usize>(),
            saved.iteration,
            saved.betas.len(),
            config.iterations
        ));
    }
    Ok(differing)
}

/// `value` as JSON (settings written into checkpoints and compared on resume).
fn settings_json(value: &impl serde::Serialize) -> Result<serde_json::Value> {
    serde_json::to_value(value).map_err(|e| LearnError::InvalidConfig(e.to_string()))
}

/// The settings that differ between a checkpoint's (`saved`) and this run's (`asked`) JSON,
/// as `path (checkpoint X, this run Y)`, objects compared key by key (`prefix` names the side).
fn differing_settings(prefix: &str, saved: &serde_json::Value, asked: &serde_json::Value) -> Vec<String> {
    fn walk(path: &str, saved: &serde_json::Value, asked: &serde_json::Value, out: &mut Vec<String>) {
        match (saved, asked) {
            (serde_json::Value::Object(a), serde_json::Value::Object(b)) => {
                let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
                keys.sort();
                keys.dedup();
                let null = serde_json::Value::Null;
                for key in keys {
                    let inner = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
                    walk(&inner, a.get(key).unwrap_or(&null), b.get(key).unwrap_or(&null), out);
                }
            }
            (a, b) if a != b => out.push(format!("{path} (checkpoint {a}, this run {b})")),
            _ => {}
        }
    }
    let mut out = vec![];
    walk("", saved, asked, &mut out);
    out.into_iter().map(|d| format!("{prefix}{d}")).collect()
}

/// Per transition of a `kind` kernel, the tracked per-candidate changes ([`crate::motion`],
/// or [`crate::chain`] for [`RewardForm::Chained`]), with the association fit's targets
/// where `config` asks for them ([`crate::association`]): what the trainer fits, for
/// diagnostics to show (`--example trainer_credit`). `config` is the kernel's own
/// ([`ObjectiveConfig::for_settings`]).
pub fn tracked_changes(
    demo: &Demo,
    kind: vgs_geometry::KernelKind,
    frames: &[&KernelFrame],
    pairs: &[(usize, usize)],
    config: &ObjectiveConfig,
    form: RewardForm,
) -> Result<Vec<TransitionChanges>> {
    if demo.grays.len() != frames.len() {
        return Err(LearnError::BadDemo(format!(
            "the tracked reward needs the demo's grey frames ({} of {} kept)",
            demo.grays.len(),
            frames.len()
        )));
    }
    let klt = vgs_vision::KltConfig::default();
    let mut identities = None;
    let mut carried = None;
    let norms = match form {
        RewardForm::Chained => {
            let (norms, ids) = crate::chain::chained_norms_and_identities(
                kind,
                frames,
                &demo.grays,
                &demo.opponent,
                pairs,
                &klt,
                &config.track_rules(),
            );
            identities = (config.association_fit && config.credit_fit).then_some(ids);
            if config.association_carry && identities.is_some() {
                // The same points followed with the mover rules, for their identities only
                // (one transition over the whole demo: tracks live to its end).
                let whole = [(0, frames.len().saturating_sub(1))];
                let (_, moved) = crate::chain::chained_norms_and_identities(
                    kind,
                    frames,
                    &demo.grays,
                    &demo.opponent,
                    &whole,
                    &klt,
                    &config.track_rules().with_movers(),
                );
                carried = Some(moved);
            }
            norms
        }
        _ => crate::motion::tracked_norms_on(kind, frames, &demo.grays, &demo.opponent, pairs, &klt),
    };
    let mut changes: Vec<TransitionChanges> = pairs
        .iter()
        .zip(&norms)
        .map(|(&(a, b), tracked)| TransitionChanges::new(frames[a], frames[b], tracked, config.error_scale))
        .collect();
    if let Some(ids) = identities {
        // The same transitions the trainer keeps (`TrainConfig::skip_still`) carry the credit.
        let moving = moving_transitions(&changes);
        crate::association::fit_associations(
            &mut changes,
            pairs,
            frames,
            kind,
            &ids,
            carried.as_ref(),
            &moving,
            config.association_share,
        );
    }
    Ok(changes)
}

/// Indices of the transitions with motion (see [`TrainConfig::skip_still`]).
pub fn moving_transitions(changes: &[TransitionChanges]) -> Vec<usize> {
    let motion: Vec<f32> = changes
        .iter()
        .map(|c| {
            let count = c.forward.len() + c.backward.len();
            c.forward.iter().chain(&c.backward).map(|d| d.abs()).sum::<f32>() / count.max(1) as f32
        })
        .collect();
    let mut sorted = motion.clone();
    sorted.sort_by(f32::total_cmp);
    let p90 = sorted.get(sorted.len() * 9 / 10).copied().unwrap_or(0.0);
    (0..motion.len()).filter(|&i| motion[i] >= 0.1 * p90 && motion[i] > 0.0).collect()
}

/// [`moving_transitions`] of `changes[..split]` and of `changes[split..]`, each group judged
/// among itself (indices into `changes`). The still test's threshold is relative: the
/// from-start transitions ([`TrainConfig::from_start`], long, all moving) must not raise the
/// bar for the others.
pub fn moving_transitions_in_groups(changes: &[TransitionChanges], split: usize) -> Vec<usize> {
    let split = split.min(changes.len());
    let mut keep = moving_transitions(&changes[..split]);
    keep.extend(moving_transitions(&changes[split..]).into_iter().map(|i| i + split));
    keep
}

/// The closure term's `(start, end)` frames for an iteration, if the term is on.
fn closure_frames(
    config: &TrainConfig,
    seed: u64,
    kernel: usize,
    iteration: usize,
    non_empty: &[usize],
) -> Option<(usize, usize)> {
    if !config.objective.closure || non_empty.len() < 2 {
        return None;
    }
    let window = config.objective.closure_window.min(non_empty.len() / 2).max(1);
    let mut rng = ChaCha8Rng::seed_from_u64(mix(seed, kernel as u64, iteration as u64, 2));
    let start = non_empty[rng.random_range(0..window)];
    let end = non_empty[non_empty.len() - 1 - rng.random_range(0..window)];
    Some((start, end))
}

fn tail_mean(logs: &[BatchLog]) -> BatchLog {
    let n = (logs.len() / 10).max(1).min(logs.len());
    let tail = &logs[logs.len() - n..];
    let mut out = BatchLog::default();
    if tail.is_empty() {
        return out;
    }
    for l in tail {
        out.log_likelihood += l.log_likelihood;
        out.reward += l.reward;
        out.rsw += l.rsw;
        out.gcr += l.gcr;
        out.consistency += l.consistency;
        out.closure_ratio += l.closure_ratio;
        out.credit_fit += l.credit_fit;
        out.objective += l.objective;
    }
    let c = tail.len() as f64;
    for v in [
        &mut out.log_likelihood,
        &mut out.reward,
        &mut out.rsw,
        &mut out.gcr,
        &mut out.consistency,
        &mut out.closure_ratio,
        &mut out.credit_fit,
        &mut out.objective,
    ] {
        *v /= c;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A batch's transitions taken on their own threads give the joint graph's gradient and
    /// log, to float rounding; without pools (or with the closure term) the batch is one graph.
    #[test]
    fn a_batch_split_over_threads_matches_the_joint_graph() {
        use crate::objective::tests::{frame, small_net};
        let net = small_net();
        let frames_owned = [frame([30.0, 20.0, 5.0]), frame([28.0, 9.0, 4.0]), frame([25.0, 12.0, 2.0])];
        let frames: Vec<&KernelFrame> = frames_owned.iter().collect();
        let pairs = [(0, 1), (1, 2), (0, 2)];
        let changes: Vec<TransitionChanges> = (0..3)
            .map(|i| TransitionChanges {
                forward: vec![-0.1 * i as f32, -0.4, 0.2],
                backward: vec![0.3, -0.2 * i as f32, -0.5],
                links: vec![],
                fit: None,
            })
            .collect();
        let objective = ObjectiveConfig::default();
        let (patch, surface) = (vgs_vision::PatchConfig::default(), crate::surface::SurfaceColours::default());
        let pools: Vec<rayon::ThreadPool> =
            (0..2).map(|_| rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap()).collect();
        let step = |pools| BatchStep {
            net: &net,
            frames: &frames,
            pairs: &pairs,
            changes: Some(&changes),
            objective: &objective,
            augment: None,
            patch: &patch,
            surface: &surface,
            seed: 0,
            kernel: 0,
            iteration: 0,
            beta: 1.0,
            pools,
        };
        let chosen = [0, 2];
        let (split, split_log) = step(&pools).gradients(&chosen, None).unwrap();
        let (joint, joint_log) = step(&[]).gradients(&chosen, None).unwrap();
        let mut compared = 0;
        for var in net.vars().values() {
            let (Some(a), Some(b)) = (split.get(var.as_tensor()), joint.get(var.as_tensor())) else { continue };
            let diff = (a - b).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
            let size = b.abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
            assert!(diff <= 1e-4 * size.max(1e-3), "{diff} against {size}");
            compared += 1;
        }
        assert!(compared > 5, "{compared} gradients compared");
        assert!((split_log.objective - joint_log.objective).abs() < 1e-6, "{split_log:?} {joint_log:?}");
        assert!((split_log.credit_fit - joint_log.credit_fit).abs() < 1e-6);
        // One transition, or the closure term, runs as one graph whatever the pools.
        let (one, _) = step(&pools).gradients(&[1], None).unwrap();
        let (one_joint, _) = step(&[]).gradients(&[1], None).unwrap();
        let var = net.vars().values().next().unwrap().as_tensor();
        assert_eq!(one.get(var).map(|g| g.to_vec1::<f32>().ok()), one_joint.get(var).map(|g| g.to_vec1::<f32>().ok()));
    }

    #[test]
    fn still_transitions_are_dropped() {
        let moving =
            TransitionChanges { forward: vec![-0.2, 0.1], backward: vec![-0.1, 0.0], links: vec![], fit: None };
        let still = TransitionChanges { forward: vec![0.001, 0.0], backward: vec![0.0, 0.0], links: vec![], fit: None };
        let none = TransitionChanges { forward: vec![0.0, 0.0], backward: vec![0.0, 0.0], links: vec![], fit: None };
        let changes = vec![moving.clone(), still, moving.clone(), none, moving];
        assert_eq!(moving_transitions(&changes), vec![0, 2, 4]);
        assert!(moving_transitions(&[]).is_empty());
        // Judged in two groups, the still one at 1 stays out and indices stay global; a
        // group's own bar is its own 90th percentile.
        assert_eq!(moving_transitions_in_groups(&changes, 2), vec![0, 2, 4]);
        assert_eq!(moving_transitions_in_groups(&changes, 5), vec![0, 2, 4]);
        assert_eq!(moving_transitions_in_groups(&changes, 9), vec![0, 2, 4]);
    }

    /// From the first frame with candidates to every later one beyond the gap that has some.
    #[test]
    fn from_start_transitions_skip_empty_frames() {
        let full = KernelFrame { norms: vec![1.0], ..KernelFrame::default() };
        let empty = KernelFrame::default();
        let frames: Vec<KernelFrame> =
            (0..8).map(|t| if t == 0 || t == 5 { empty.clone() } else { full.clone() }).collect();
        let refs: Vec<&KernelFrame> = frames.iter().collect();
        assert_eq!(from_start_transitions(&refs, 2), vec![(1, 4), (1, 6), (1, 7)]);
        assert!(from_start_transitions(&refs, 7).is_empty());
        assert!(from_start_transitions(&[&empty, &empty], 0).is_empty());
    }
}

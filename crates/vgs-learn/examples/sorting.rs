//! The long accuracy run: train a skill on one rendered human demo (150 frames, setting
//! `default`, seed 1) and evaluate top-1 Acc and conAcc on 5 + 5 rendered human videos with
//! settings `background` (seeds 11–15) and `random-target` (seeds 21–25).
//! `cargo run --release -p vgs-learn --example sorting -- [task] [iterations] [closure 0/1]`
//! Environment knobs for ablations: `QUICK` (2 + 2 test videos), `PIXELS` (paper's pixel
//! errors and §4.1 β), `LOGR=f` (log floor), `BETA`, `LR`, `GCR` (α_gcr of every kernel, the built-in Rim's own weight included), `GAMMA`, `NORSW`, `LASTWEIGHTS` (the last weights, not the best by `J`), `CREDITFIT=α` / `ETA=η` / `AETA=η` / `ACARRY=0/1` / `FITLINES` (the credit-fit term's weight, 0 = off; its temperature; the association fit's temperature and its carried extension; line kernels too), `FROMSTART` (transitions from the demo's first frame),
//! `TOPP` (top-p Ec), `AUG` / `NOAUG` (augmentation on / off), `CONS` (α_c of the tracked consistency), `MAXGAP`, `HORIZON` / `CLOSED` (chained reward over H frames, closure tolerance), `STILLTARGET=d` (`ObjectiveConfig::still_target_px`), `ROT` (patch rotation, degrees), `ERASE=p` (context erasing for every kernel, `KernelSettings::context_erase`; the built-in Sorting has 0.5), `SCALE=z` (zoom jitter, `AugmentConfig::scale_jitter`), `RECOLOUR=q` (rival recolouring for every kernel, `KernelSettings::rival_recolour`; the built-in Sorting has 0.5), `PATCH` (patch side), `ROUNDS` (T), `WIDTH` / `CONV` (network widths, `common::model_from_knobs`), `LAMBDA` (λ of RSW), `SEED` (weights and batches), `CENTER` (centred GCR), `TAU` (temperature inside Ec), `ORIENT` (segment patches turned to their segment), `ELLROBUST` (the ellipse detector's occlusion steps), `NMS` (the keypoint detector's suppression radius), `CENTREPATCH` (patches centred on their own mean, not standardised), `LCNPATCH=0/1` (patches standardised per channel, the default since session 9), `TOPDUMP=n` (every n-th test frame's top-1 points, its `g`, and the best correct candidate's rank and `g`), `DEMO=s` (train on the demo of render seed s, default 1), `HELDOUT=1` (human seeds 31, 32 on random-target, background and camera instead of the protocol's videos), `MEMBERS=R` (every kernel an ensemble of R; the built-in Insertion p2p has 4 since session 11, `MEMBERS=1` gives the single networks measured before), `MASKED=m0,m1,…` (masked members per kernel in skill order, `KernelSettings::masked_members`; the built-in Insertion has 4,1 since session 14), `NOSURFACECHECK=1` (test videos gated frame by frame even where the surface is new, `vgs_learn::mask::surface_is_new`), `VIDEOS=setting:s1,s2;…` (these human test videos instead), `SAVE=path` / `LOAD=path` (write the trained model / test a written one instead of training), `KERNEL=i` (the skill's kernel i alone, trained and judged against the scene's kernel i; `MASKED` then names its count first).
#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Instant;

use vgs_learn::data::{Demo, FrontEnd};
use vgs_learn::infer::Inference;
use vgs_learn::skill::Skill;
use vgs_learn::train::{train, TrainConfig, TrainOptions};
use vgs_sim::{Demonstrator, Setting, Task};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Sorting);
    let iterations: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(300);
    let closure = args.get(2).is_some_and(|s| s == "1");
    let mut skill = Skill::builtin(task.name()).unwrap();
    common::feature_sources_from_knobs(&mut skill);
    // KERNEL=i: train and evaluate the skill's kernel i alone (its truth is still the scene's
    // kernel i).
    let kernel_offset: usize = common::env("KERNEL", 0);
    if std::env::var("KERNEL").is_ok() {
        skill.kernels = vec![skill.kernels[kernel_offset].clone()];
    }
    if let Some(r) = std::env::var("MEMBERS").ok().and_then(|s| s.parse().ok()) {
        skill.kernels.iter_mut().for_each(|k| k.members = r);
    }
    // MASKED=m0,m1,…: masked members per kernel, in skill order (a missing entry keeps the
    // skill's).
    if let Ok(counts) = std::env::var("MASKED") {
        for (k, m) in skill.kernels.iter_mut().zip(counts.split(',')) {
            k.masked_members = m.trim().parse().unwrap();
        }
    }
    let mut front_config = common::front_end_from_knobs();
    // The skill's colour detection unless COLOUR says otherwise.
    if std::env::var("COLOUR").is_err() {
        front_config.detector.colour = skill.colour;
    }
    // The skill's patch size unless PATCH says otherwise.
    if let (Some(size), Err(_)) = (skill.patch_size, std::env::var("PATCH")) {
        front_config.patch.size = size;
    }
    let t0 = Instant::now();
    let demo_seed: u64 = std::env::var("DEMO").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let demo_video = common::render(task, Setting::Default, demo_seed, 150, 640, 480);
    for t in [40usize, 80, 120] {
        let _ = demo_video.images[t].save(format!("/tmp/demo{t}.png"));
    }
    println!("rendered demo in {:.1} s", t0.elapsed().as_secs_f64());
    let t0 = Instant::now();
    let mut front = FrontEnd::new(&front_config, &skill).unwrap();
    let demo = Demo::from_images(demo_video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let cands: usize = demo.frames.iter().map(|f| f[0].len()).sum();
    println!(
        "front end in {:.1} s, {:.0} candidates/frame",
        t0.elapsed().as_secs_f64(),
        cands as f64 / demo.len() as f64
    );
    let mut config = TrainConfig { iterations, diagnose_every: 50, ..TrainConfig::default() };
    if let Some(lr) = std::env::var("LR").ok().and_then(|s| s.parse().ok()) {
        config.learning_rate = lr;
    }
    config.objective.closure = closure;
    common::model_from_knobs(&mut config.model);
    if std::env::var("PIXELS").is_ok() {
        config.objective.error_scale = vgs_learn::objective::ErrorScale::Pixels;
        config.objective.beta = None;
    }
    if let Some(f) = std::env::var("LOGR").ok().and_then(|s| s.parse().ok()) {
        config.objective.error_scale = vgs_learn::objective::ErrorScale::Log { floor_px: f, closed_px: 0.0 };
    }
    if let Some(g) = std::env::var("MAXGAP").ok().and_then(|s| s.parse().ok()) {
        config.max_frame_gap = g;
    }
    // ROT=deg: per-patch rotation augmentation.
    if let Some(r) = std::env::var("ROT").ok().and_then(|s| s.parse().ok()) {
        config.augment.rotation_deg = r;
    }
    // HORIZON=H: the chained reward over transitions of H frames (CLOSED px closure tolerance).
    if let Some(h) = std::env::var("HORIZON").ok().and_then(|s| s.parse().ok()) {
        config.objective.reward_form = vgs_learn::objective::RewardForm::Chained;
        config.frame_gap = h;
        config.max_frame_gap = h;
    }
    if let Some(c) = std::env::var("CLOSED").ok().and_then(|s| s.parse::<f64>().ok()) {
        if let vgs_learn::objective::ErrorScale::Log { closed_px, .. } = &mut config.objective.error_scale {
            *closed_px = c;
        }
    }
    // STILLLOST=d: chained candidates with a still point lost within d px get no change.
    if let Some(d) = std::env::var("STILLLOST").ok().and_then(|s| s.parse().ok()) {
        config.objective.still_lost_px = d;
    }
    // STILLTARGET=d: p2l / p2c candidates whose line or conic moves more than d px get no change.
    // ASSOCFIT=0/1: the credit fit on each association's whole-demo credit; ASSOCSHARE=ρ.
    if let Ok(v) = std::env::var("ASSOCFIT") {
        config.objective.association_fit = v == "1";
    }
    if let Some(rho) = std::env::var("ASSOCSHARE").ok().and_then(|s| s.parse().ok()) {
        config.objective.association_share = rho;
    }
    if let Some(d) = std::env::var("STILLTARGET").ok().and_then(|s| s.parse().ok()) {
        config.objective.still_target_px = d;
    }
    // REANCHOR=d: the cover check's window is re-taken once KLT moved a still point d px (0 = off).
    if let Some(d) = std::env::var("REANCHOR").ok().and_then(|s| s.parse().ok()) {
        config.objective.cover_reanchor_px = d;
    }
    if let Some(t) = std::env::var("TAU").ok().and_then(|s| s.parse().ok()) {
        config.objective.ec_temperature = t;
    }
    if std::env::var("CENTER").is_ok() {
        config.objective.gcr_center = true;
    }
    if let Some(seed) = std::env::var("SEED").ok().and_then(|s| s.parse().ok()) {
        config.seed = seed;
        config.model.seed = seed;
    }
    if let Some(l) = std::env::var("LAMBDA").ok().and_then(|s| s.parse().ok()) {
        config.objective.lambda_rsw = l;
    }
    if let Some(b) = std::env::var("BATCH").ok().and_then(|s| s.parse().ok()) {
        config.batch = b;
    }
    if std::env::var("STILL").is_ok() {
        config.skip_still = false;
    }
    if std::env::var("INDEPENDENT").is_ok() {
        config.objective.reward_form = vgs_learn::objective::RewardForm::Independent;
        config.objective.credit_fit = false;
    }
    if std::env::var("NOAUG").is_ok() {
        config.augment.enabled = false;
    }
    if std::env::var("AUG").is_ok() {
        config.augment.enabled = true;
    }
    // HUE=rad: the colour augmentation on, a hue rotation within ±rad only (no saturation,
    // gain, offset or noise: a masked table's grey stays grey).
    if let Some(hue) = std::env::var("HUE").ok().and_then(|s| s.parse().ok()) {
        config.augment = vgs_learn::augment::AugmentConfig {
            enabled: true,
            hue,
            saturation: 0.0,
            gain: 0.0,
            offset: 0.0,
            noise: 0.0,
            ..config.augment
        };
    }
    // ERASE=p: context erasing for every kernel, each training patch losing a rectangle of
    // its surroundings with probability p (0 = off; the built-in Sorting has 0.5).
    if let Some(p) = std::env::var("ERASE").ok().and_then(|s| s.parse().ok()) {
        skill.kernels.iter_mut().for_each(|k| k.context_erase = Some(p));
    }
    // SCALE=z: each training patch zoomed by exp(U(-z, z)).
    if let Some(z) = std::env::var("SCALE").ok().and_then(|s| s.parse().ok()) {
        config.augment.scale_jitter = z;
    }
    // RECOLOUR=q: rival recolouring for every kernel, with probability q (0 = off; the
    // built-in Sorting has 0.5).
    if let Some(q) = std::env::var("RECOLOUR").ok().and_then(|s| s.parse().ok()) {
        skill.kernels.iter_mut().for_each(|k| k.rival_recolour = Some(q));
    }
    // SURF=0 / SURF=1: surface randomisation off / on (vgs_learn::surface).
    if let Some(on) = std::env::var("SURF").ok().and_then(|s| s.parse::<u8>().ok()) {
        config.augment.surface = on == 1;
    }
    if let Some(a) = std::env::var("CONS").ok().and_then(|s| s.parse().ok()) {
        config.objective.consistency = true;
        config.objective.alpha_consistency = a;
    }
    // CREDITFIT=α: the credit-fit term's weight (0: off; ETA=η, its target's temperature;
    // FITLINES=1: line kernels too).
    if let Some(a) = std::env::var("CREDITFIT").ok().and_then(|s| s.parse::<f64>().ok()) {
        config.objective.credit_fit = a > 0.0;
        config.objective.credit_fit_weight = a;
    }
    config.objective.credit_fit_temperature = common::env("ETA", config.objective.credit_fit_temperature);
    // ACARRY=0 / ACARRY=1: the association fit's carried extension off / on.
    if let Ok(v) = std::env::var("ACARRY") {
        config.objective.association_carry = v == "1";
    }
    // AETA=η: the association fit's temperature.
    config.objective.association_temperature = common::env("AETA", config.objective.association_temperature);
    config.objective.credit_fit_lines = std::env::var("FITLINES").is_ok();
    if std::env::var("FROMSTART").is_ok() {
        config.from_start = true;
    }
    // LASTWEIGHTS=1: hand back the last weights, not the best by the running mean of J.
    if std::env::var("LASTWEIGHTS").is_ok() {
        config.keep_best = false;
    }
    if std::env::var("NORSW").is_ok() {
        config.objective.rsw = false;
    }
    if let Some(g) = std::env::var("GAMMA").ok().and_then(|s| s.parse().ok()) {
        config.objective.gamma_closure = g;
    }
    // GCR=a: α_gcr for every kernel, the built-in Rim's own weight included.
    if let Some(a) = std::env::var("GCR").ok().and_then(|s| s.parse().ok()) {
        config.objective.alpha_gcr = a;
        skill.kernels.iter_mut().for_each(|k| k.gcr_weight = None);
    }
    if std::env::var("TOPP").is_ok() {
        config.objective.ec_form = vgs_learn::objective::EcForm::TopP;
    }
    if let Some(b) = std::env::var("BETA").ok().and_then(|s| s.parse().ok()) {
        config.objective.beta = Some(b);
    }
    let truth = |f: usize, k: usize, p: &[vgs_geometry::Point2<f64>]| demo_video.correct(f, k + kernel_offset, p);
    let mut report = |p: &vgs_learn::train::Progress<'_>| {
        if p.iteration % 25 == 0 {
            let d = p
                .diagnosis
                .map(|d| {
                    format!(
                        "acc {:.0}% rank med {:.0} mean {:.1} none {} final {:.1}px",
                        d.acc, d.median_true_rank, d.mean_true_rank, d.frames_without_truth, d.final_error_px
                    )
                })
                .unwrap_or_default();
            println!(
                "[{}] it {} J {:.3} ℓ {:.3} r {:.3} rsw {:.3} gcr {:.3} cons {:.3} clos {:.3} fit {:.3} | {} | {:.0}s eta {:.0}s",
                vgs_model::member_prefix(p.kernel_name, p.member),
                p.iteration,
                p.log.objective,
                p.log.log_likelihood,
                p.log.reward,
                p.log.rsw,
                p.log.gcr,
                p.log.consistency,
                p.log.closure_ratio,
                p.log.credit_fit,
                d,
                p.elapsed_s,
                p.eta_s
            );
        }
        true
    };
    // LOAD=path: test a model saved before (`SAVE=path`) instead of training one.
    let inference = match std::env::var("LOAD") {
        Ok(path) => Inference::load(&path, &candle_core::Device::Cpu).unwrap(),
        Err(_) => {
            let t0 = Instant::now();
            let outcome = train(
                &skill,
                &front_config,
                &demo,
                &config,
                TrainOptions { truth: Some(&truth), progress: Some(&mut report), ..TrainOptions::default() },
            )
            .unwrap();
            println!(
                "trained in {:.1} s; betas {:?}; best iterations {:?}",
                t0.elapsed().as_secs_f64(),
                outcome.kernels.iter().map(|k| k.beta).collect::<Vec<_>>(),
                outcome.kernels.iter().map(|k| k.best_iteration).collect::<Vec<_>>()
            );
            if let Ok(path) = std::env::var("SAVE") {
                outcome.model.save(&path).unwrap();
            }
            Inference::new(outcome.model).unwrap()
        }
    };
    // Per 10-frame bin of the demo: how many top-1 associations are correct.
    let bins: Vec<String> = (0..demo.len())
        .step_by(10)
        .map(|start| {
            let hits = (start..(start + 10).min(demo.len()))
                .filter(|&t| {
                    let out = inference.infer_prepared(&demo.frames[t]).unwrap();
                    let pts: Vec<vgs_geometry::Point2<f64>> =
                        out[0].points.iter().map(|p| vgs_geometry::Point2::new(p[0], p[1])).collect();
                    out[0].valid && demo_video.correct(t, kernel_offset, &pts)
                })
                .count();
            hits.to_string()
        })
        .collect();
    println!("demo hits per 10 frames: {}", bins.join(" "));
    // Per kernel, the mass outside the top-10 on the demo's own frames (where RSW acts in
    // training): the kernel's answer (members combined) and each network alone.
    let outside_top10 = |mut g: Vec<f64>| {
        g.sort_by(|a, b| b.total_cmp(a));
        1.0 - g.iter().take(10).sum::<f64>()
    };
    for (k, settings) in inference.skill().kernels.iter().enumerate() {
        let nets = &inference.model().nets[k];
        // Each network scores each demo frame once; the kernel's answer is combined from
        // those scores as inference combines them (`infer::kernel_relevance`).
        let scored: Vec<(&vgs_learn::KernelFrame, Vec<Vec<f64>>)> = demo
            .frames
            .iter()
            .map(|f| &f[k])
            .filter(|f| !f.is_empty())
            .map(|f| {
                let scores = nets
                    .iter()
                    .enumerate()
                    .map(|(r, net)| vgs_learn::infer::scores_on(net, f, settings.is_masked_member(r)).unwrap());
                (f, scores.collect())
            })
            .collect();
        let mean = |v: Vec<f64>| v.iter().sum::<f64>() / v.len().max(1) as f64;
        let kernel = mean(
            scored
                .iter()
                .map(|(f, scores)| {
                    let all = scores.iter().cloned().map(Ok).collect();
                    outside_top10(vgs_learn::infer::kernel_relevance(settings, all, f.new_surface).unwrap().0)
                })
                .collect(),
        );
        let per_net: Vec<String> = (0..nets.len())
            .map(|r| {
                // One network's relevance is the softmax of its own scores.
                let m = mean(
                    scored
                        .iter()
                        .map(|(_, scores)| outside_top10(vgs_geometry::select::softmax(&scores[r]).unwrap()))
                        .collect(),
                );
                format!("{:.2}", 100.0 * m)
            })
            .collect();
        println!(
            "demo residual mass outside top-10, kernel {}: {:.2}% (networks alone: {} %)",
            settings.name,
            100.0 * kernel,
            per_net.join(", ")
        );
    }
    let top1: Vec<String> = (0..demo.len())
        .step_by(10)
        .map(|t| {
            let out = inference.infer_prepared(&demo.frames[t]).unwrap();
            let e = out[0].error.iter().map(|x| x * x).sum::<f64>().sqrt();
            let f = &demo.frames[t][0];
            let truth = (0..f.len())
                .filter(|&c| demo_video.correct(t, kernel_offset, &f.candidate_points(c)))
                .map(|c| f.norms[c])
                .fold(f32::INFINITY, f32::min);
            let p = &out[0].points;
            format!("{e:.0}/{truth:.0}@({:.0},{:.0})-({:.0},{:.0})", p[0][0], p[0][1], p[1][0], p[1][1])
        })
        .collect();
    println!("demo top-1 ‖E‖ / best true ‖E‖ every 10 frames: {}", top1.join(" "));
    // Oracle check: the tracked reward Σ tanh(−βΔ) over the moving transitions for (a) the true
    // associations (mean change of the followed correct candidates), (b) the trained top-1.
    {
        let frames = demo.kernel_frames(0);
        let kernel_objective = config.objective.for_settings(&skill.kernels[0]);
        let pairs: Vec<(usize, usize)> = (0..frames.len() - 2).map(|t| (t, t + 2)).collect();
        let tracked = vgs_learn::motion::tracked_norms(
            skill.kernels[0].kind,
            &frames,
            &demo.grays,
            &pairs,
            &vgs_vision::KltConfig::default(),
        );
        let changes: Vec<vgs_learn::objective::TransitionChanges> = pairs
            .iter()
            .zip(&tracked)
            .map(|(&(a, b), t)| {
                vgs_learn::objective::TransitionChanges::new(frames[a], frames[b], t, kernel_objective.error_scale)
            })
            .collect();
        let moving = vgs_learn::train::moving_transitions(&changes);
        let beta = config.objective.beta.unwrap_or(10.0) as f32;
        let (mut r_true, mut r_top, mut n_true) = (0.0f32, 0.0f32, 0);
        for &i in &moving {
            let (a, _) = pairs[i];
            let f = frames[a];
            let correct: Vec<usize> = (0..f.len())
                .filter(|&c| {
                    tracked[i].forward[c].is_finite() && demo_video.correct(a, kernel_offset, &f.candidate_points(c))
                })
                .collect();
            if !correct.is_empty() {
                let d = correct.iter().map(|&c| changes[i].forward[c]).sum::<f32>() / correct.len() as f32;
                r_true += (-beta * d).tanh();
                n_true += 1;
            }
            let g = vgs_learn::infer::ensemble_relevance(&inference.model().nets[0], &inference.skill().kernels[0], f)
                .unwrap();
            let top = (0..g.len()).max_by(|&x, &y| g[x].total_cmp(&g[y])).unwrap_or(0);
            r_top += (-beta * changes[i].forward[top]).tanh();
        }
        println!(
            "oracle: {} moving transitions; Σ r (hard selection): true associations {r_true:.2} (followed on {n_true}), trained top-1 {r_top:.2}",
            moving.len()
        );
    }
    if std::env::var("NOTEST").is_ok() {
        return;
    }
    let quick = std::env::var("QUICK").is_ok();
    let mut runs: Vec<(Demonstrator, Setting, Vec<u64>)> = vec![
        (Demonstrator::Human, Setting::Background, vec![11, 12, 13, 14, 15]),
        (Demonstrator::Human, Setting::RandomTarget, vec![21, 22, 23, 24, 25]),
    ];
    // HELDOUT=1: instead, the held-out human scenes (`common::heldout_videos`).
    if std::env::var("HELDOUT").is_ok() {
        runs = common::heldout_videos()
            .into_iter()
            .map(|(setting, seeds)| (Demonstrator::Human, setting, seeds))
            .collect();
    }
    if std::env::var("ROBOT").is_ok() {
        for (setting, seed) in [(Setting::RandomTarget, 31u64), (Setting::Camera, 41), (Setting::Occlusion, 51)] {
            runs.push((Demonstrator::Robot, setting, vec![seed, seed + 1]));
        }
    }
    // VIDEOS=setting:s1,s2;setting:s3 (human videos): instead of the protocol's.
    if let Ok(list) = std::env::var("VIDEOS") {
        runs = list
            .split(';')
            .map(|group| {
                let (setting, seeds) = group.split_once(':').unwrap();
                (Demonstrator::Human, setting.parse().unwrap(), seeds.split(',').map(|x| x.parse().unwrap()).collect())
            })
            .collect();
    }
    let mut summary: Vec<(String, f64, f64, f64)> = Vec::new();
    for (who, setting, seeds) in runs {
        let seeds = if quick { seeds[..2].to_vec() } else { seeds };
        let dump_every: usize = common::env("TOPDUMP", 0);
        let (mut accs, mut cons, mut rsws) = (Vec::new(), Vec::new(), Vec::new());
        for seed in seeds {
            let video = common::render_by(task, who, setting, seed, 150, 640, 480);
            // The model's own front end for a video, with the demo's colours for the surface
            // check (`NOSURFACECHECK=1`: without them, every frame gated as before session 17).
            let mut test_front = inference.video_front_end().unwrap();
            if std::env::var("NOSURFACECHECK").is_ok() {
                test_front.set_demo_surface(None);
            }
            for k in 0..skill.kernels.len() {
                let mut correct = Vec::new();
                let mut norms = Vec::new();
                let mut residual = Vec::new();
                let mut hits = [0usize; 4];
                let mut strict = 0usize;
                let mut covered = 0usize;
                for (f, image) in video.images.iter().enumerate() {
                    let prepared = test_front.frame(image).unwrap();
                    let out = inference.infer_prepared(&prepared).unwrap();
                    let o = &out[k];
                    let pts: Vec<vgs_geometry::Point2<f64>> =
                        o.points.iter().map(|p| vgs_geometry::Point2::new(p[0], p[1])).collect();
                    correct.push(o.valid && video.correct(f, k + kernel_offset, &pts));
                    strict += usize::from(o.valid && video.correct_strict(f, k + kernel_offset, &pts));
                    let kf = &prepared[k];
                    covered += usize::from(
                        (0..kf.len()).any(|c| video.correct(f, k + kernel_offset, &kf.candidate_points(c))),
                    );
                    let roles = video.roles_hit(f, k + kernel_offset, &pts);
                    let code = usize::from(o.valid && roles.first() == Some(&true))
                        + 2 * usize::from(o.valid && roles.get(1) == Some(&true));
                    hits[code] += 1;
                    norms.push(o.error.iter().map(|e| e * e).sum::<f64>().sqrt());
                    // The kernel's relevances of this frame, for the dump and the residual mass.
                    let g = match kf.is_empty() {
                        true => Vec::new(),
                        false => {
                            let settings = &inference.skill().kernels[k];
                            vgs_learn::infer::ensemble_relevance(&inference.model().nets[k], settings, kf).unwrap()
                        }
                    };
                    // TOPDUMP=n: every n-th test frame's top-1 (its first two nodes: for p2c and
                    // p2l the point and one line / conic node; l2l all four), its error, the
                    // roles touched, its g, and the rank and g of the best correct candidate.
                    if dump_every > 0 && f % dump_every == 0 {
                        let e = norms.last().copied().unwrap_or(f64::NAN);
                        let shown = if skill.kernels[k].kind == vgs_geometry::KernelKind::L2l { 4 } else { 2 };
                        let nodes: Vec<String> =
                            o.points.iter().take(shown).map(|p| format!("({:.0}, {:.0})", p[0], p[1])).collect();
                        let ok = correct.last().copied().unwrap_or(false);
                        let best_true = (0..kf.len())
                            .filter(|&c| video.correct(f, k + kernel_offset, &kf.candidate_points(c)))
                            .max_by(|&a, &b| g[a].total_cmp(&g[b]));
                        let truth = best_true.map_or("none".to_string(), |c| {
                            let rank = g.iter().filter(|&&x| x > g[c]).count() + 1;
                            format!("rank {rank} g {:.3}", g[c])
                        });
                        println!(
                            "    frame {f}: top-1 {} |e| {e:.1} roles {roles:?} correct {ok} g {:.3}; best correct: {truth}",
                            nodes.join(" "),
                            o.confidence
                        );
                    }
                    if !kf.is_empty() {
                        residual.push(outside_top10(g));
                    }
                }
                let acc = vgs_geometry::metrics::acc(&correct);
                let con = vgs_geometry::metrics::con_acc(&norms, 2);
                let rsw = residual.iter().sum::<f64>() / residual.len().max(1) as f64;
                println!(
                    "{who:?} {setting} seed {seed} kernel {}: acc {acc:.1}% conAcc {con:.3} residual mass outside top-10 {:.2}%",
                    skill.kernels[k].name,
                    100.0 * rsw
                );
                println!(
                    "    top-1 touches: both roles {} (correct {}, of them the kernel's own roles {}), only role 0 {}, only role 1 {}, neither {}; frames with a correct candidate {covered}",
                    hits[3],
                    correct.iter().filter(|&&c| c).count(),
                    strict,
                    hits[1],
                    hits[2],
                    hits[0]
                );
                accs.push(acc);
                cons.push(con);
                rsws.push(rsw);
            }
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        summary.push((format!("{who:?} {setting}"), mean(&accs), mean(&cons), mean(&rsws)));
    }
    for (name, acc, con, rsw) in summary {
        println!("SUMMARY {name}: mean acc {acc:.1}% mean conAcc {con:.3} mean residual {:.2}%", 100.0 * rsw);
    }
}

//! The long accuracy run: train a skill on one rendered human demo (150 frames, setting
//! `default`, seed 1) and evaluate top-1 Acc and conAcc on 5 + 5 rendered human videos with
//! settings `background` (seeds 11–15) and `random-target` (seeds 21–25).
//! `cargo run --release -p vgs-learn --example sorting -- [task] [iterations] [closure 0/1]`
//! Environment knobs for ablations: `QUICK` (2 + 2 test videos), `PIXELS` (paper's pixel
//! errors and §4.1 β), `LOGR=f` (log floor), `BETA`, `LR`, `GCR` (α_gcr), `GAMMA`, `NORSW`,
//! `TOPP` (top-p Ec), `MAXGAP`, `PATCH` (patch side), `ROUNDS` (T), `LAMBDA` (λ of RSW), `SEED` (weights and batches), `CENTER` (centred GCR), `TAU` (temperature inside Ec).
#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Instant;

use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::infer::Inference;
use vgs_learn::skill::Skill;
use vgs_learn::train::{train, TrainConfig, TrainOptions};
use vgs_sim::{Setting, Task};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Sorting);
    let iterations: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(300);
    let closure = args.get(2).is_some_and(|s| s == "1");
    let skill = Skill::builtin(task.name()).unwrap();
    let mut front_config = FrontEndConfig::default();
    if let Some(size) = std::env::var("PATCH").ok().and_then(|s| s.parse().ok()) {
        front_config.patch.size = size;
    }
    let t0 = Instant::now();
    let demo_video = common::render(task, Setting::Default, 1, 150, 640, 480);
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
    if let Some(t) = std::env::var("ROUNDS").ok().and_then(|s| s.parse().ok()) {
        config.model.rounds = t;
    }
    if std::env::var("PIXELS").is_ok() {
        config.objective.error_scale = vgs_learn::objective::ErrorScale::Pixels;
        config.objective.beta = None;
    }
    if let Some(f) = std::env::var("LOGR").ok().and_then(|s| s.parse().ok()) {
        config.objective.error_scale = vgs_learn::objective::ErrorScale::Log { floor_px: f };
    }
    if let Some(g) = std::env::var("MAXGAP").ok().and_then(|s| s.parse().ok()) {
        config.max_frame_gap = g;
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
    if std::env::var("STILL").is_ok() {
        config.skip_still = false;
    }
    if std::env::var("INDEPENDENT").is_ok() {
        config.objective.reward_form = vgs_learn::objective::RewardForm::Independent;
    }
    if std::env::var("NOAUG").is_ok() {
        config.augment.enabled = false;
    }
    if std::env::var("NORSW").is_ok() {
        config.objective.rsw = false;
    }
    if let Some(g) = std::env::var("GAMMA").ok().and_then(|s| s.parse().ok()) {
        config.objective.gamma_closure = g;
    }
    if let Some(a) = std::env::var("GCR").ok().and_then(|s| s.parse().ok()) {
        config.objective.alpha_gcr = a;
    }
    if std::env::var("TOPP").is_ok() {
        config.objective.ec_form = vgs_learn::objective::EcForm::TopP;
    }
    if let Some(b) = std::env::var("BETA").ok().and_then(|s| s.parse().ok()) {
        config.objective.beta = Some(b);
    }
    let truth = |f: usize, k: usize, p: &[vgs_geometry::Point2<f64>]| demo_video.correct(f, k, p);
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
                "[{}] it {} J {:.3} ℓ {:.3} r {:.3} rsw {:.3} gcr {:.3} clos {:.3} | {} | {:.0}s eta {:.0}s",
                p.kernel_name,
                p.iteration,
                p.log.objective,
                p.log.log_likelihood,
                p.log.reward,
                p.log.rsw,
                p.log.gcr,
                p.log.closure_ratio,
                d,
                p.elapsed_s,
                p.eta_s
            );
        }
        true
    };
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
        "trained in {:.1} s; betas {:?}",
        t0.elapsed().as_secs_f64(),
        outcome.kernels.iter().map(|k| k.beta).collect::<Vec<_>>()
    );
    let mut inference = Inference::new(outcome.model).unwrap();
    // Per 10-frame bin of the demo: how many top-1 associations are correct.
    let bins: Vec<String> = (0..demo.len())
        .step_by(10)
        .map(|start| {
            let hits = (start..(start + 10).min(demo.len()))
                .filter(|&t| {
                    let out = inference.infer_prepared(&demo.frames[t]).unwrap();
                    let pts: Vec<vgs_geometry::Point2<f64>> =
                        out[0].points.iter().map(|p| vgs_geometry::Point2::new(p[0], p[1])).collect();
                    out[0].valid && demo_video.correct(t, 0, &pts)
                })
                .count();
            hits.to_string()
        })
        .collect();
    println!("demo hits per 10 frames: {}", bins.join(" "));
    let top1: Vec<String> = (0..demo.len())
        .step_by(10)
        .map(|t| {
            let out = inference.infer_prepared(&demo.frames[t]).unwrap();
            let e = out[0].error.iter().map(|x| x * x).sum::<f64>().sqrt();
            let f = &demo.frames[t][0];
            let truth = (0..f.len())
                .filter(|&c| demo_video.correct(t, 0, &f.candidate_points(c)))
                .map(|c| f.norms[c])
                .fold(f32::INFINITY, f32::min);
            let p = &out[0].points;
            format!("{e:.0}/{truth:.0}@({:.0},{:.0})-({:.0},{:.0})", p[0][0], p[0][1], p[1][0], p[1][1])
        })
        .collect();
    println!("demo top-1 ‖E‖ / best true ‖E‖ every 10 frames: {}", top1.join(" "));
    for (setting, seeds) in
        [(Setting::Background, [11u64, 12, 13, 14, 15]), (Setting::RandomTarget, [21, 22, 23, 24, 25])]
            .map(|(s, v)| (s, if std::env::var("QUICK").is_ok() { v[..2].to_vec() } else { v.to_vec() }))
    {
        for seed in seeds {
            let video = common::render(task, setting, seed, 150, 640, 480);
            for k in 0..skill.kernels.len() {
                let mut correct = Vec::new();
                let mut norms = Vec::new();
                for (f, image) in video.images.iter().enumerate() {
                    let out = inference.infer(image).unwrap();
                    let o = &out[k];
                    let pts: Vec<vgs_geometry::Point2<f64>> =
                        o.points.iter().map(|p| vgs_geometry::Point2::new(p[0], p[1])).collect();
                    correct.push(o.valid && video.correct(f, k, &pts));
                    norms.push(o.error.iter().map(|e| e * e).sum::<f64>().sqrt());
                }
                println!(
                    "{setting} seed {seed} kernel {}: acc {:.1}% conAcc {:.3}",
                    skill.kernels[k].name,
                    vgs_geometry::metrics::acc(&correct),
                    vgs_geometry::metrics::con_acc(&norms, 2)
                );
            }
        }
    }
}

//! Diagnostic: does the tracked reward single out the true association *per frame*?
//!
//! Every candidate of a demo frame gets a **credit**: the mean of `−tanh(β·Δ_j)` over the
//! moving transitions (gaps 2, 4, …, `MAXGAP`) that start or end on that frame, `Δ_j` its own
//! tracked change (`vgs_learn::motion`). The example prints the rank of the best correct
//! candidate by credit (quartiles over frames), with `DUMP=1` the four best-credited candidates
//! of every 8th frame, and then fits the network to `softmax(credit/ETA)` by cross-entropy for
//! `ITERS` iterations and reports demo and test Acc — the upper bound of what any optimiser of
//! a per-frame, tracked reward could reach from this signal.
//! `MIXED=1` counts a candidate's change only when its points mix moving (followed more than
//! `MOVING` px, default 1) and still ones — the demonstrator carries one part to a still target.
//! `cargo run --release -p vgs-learn --example credit` (knobs `BETA` 3, `LOGR` 3, `MAXGAP` 2,
//! `ETA` 0.1, `ITERS` 200, `LR` 3e-3).
#[path = "../tests/common/mod.rs"]
mod common;
use candle_core::{Tensor, D};
use vgs_learn::adam::Adam;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig, KernelFrame};
use vgs_learn::infer::{new_skill_model, Inference};
use vgs_learn::objective::{frame_stats_with, ErrorScale, ObjectiveConfig, TransitionChanges};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
use common::env;
fn main() {
    let task = Task::Sorting;
    let skill = Skill::builtin(task.name()).unwrap();
    let fc = FrontEndConfig::default();
    let video = common::render(task, Setting::Default, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let model =
        new_skill_model(&skill, &fc, &Default::default(), serde_json::Value::Null, &candle_core::Device::Cpu).unwrap();
    let net = &model.nets[0][0];
    let frames = demo.kernel_frames(0);
    let beta: f32 = env("BETA", 3.0);
    let floor: f64 = env("LOGR", 3.0);
    let eta: f32 = env("ETA", 0.1);
    let maxgap: usize = env("MAXGAP", 2);
    let iters: usize = env("ITERS", 200);
    let scale = ErrorScale::Log { floor_px: floor, closed_px: 0.0 };
    let n = frames.len();
    let mut sum: Vec<Vec<f32>> = frames.iter().map(|f| vec![0.0; f.len()]).collect();
    let mut cnt: Vec<f32> = vec![0.0; n];
    for gap in (2..=maxgap).step_by(2) {
        let pairs: Vec<(usize, usize)> = (0..n - gap).map(|t| (t, t + gap)).collect();
        let tracked =
            vgs_learn::motion::tracked_norms(skill.kernels[0].kind, &frames, &demo.grays, &pairs, &Default::default());
        let changes: Vec<TransitionChanges> = pairs
            .iter()
            .zip(&tracked)
            .map(|(&(a, b), t)| TransitionChanges::new(frames[a], frames[b], t, scale))
            .collect();
        let moving = vgs_learn::train::moving_transitions(&changes);
        // MIXED=1: count a candidate's change only when its points mix moving and still ones
        // (the demonstrator carries one part to a still target).
        let mixed = std::env::var("MIXED").is_ok();
        let klt = vgs_vision::KltConfig::default();
        let pyr: Vec<vgs_vision::klt::Pyramid> = if mixed {
            demo.grays.iter().map(|g| vgs_vision::klt::Pyramid::new(g, klt.levels)).collect()
        } else {
            vec![]
        };
        let moving_px: f64 = env("MOVING", 1.0);
        for &i in &moving {
            let (a, b) = pairs[i];
            let mut keep_a = vec![true; frames[a].len()];
            let mut keep_b = vec![true; frames[b].len()];
            if mixed {
                for (from, to, keep) in [(a, b, &mut keep_a), (b, a, &mut keep_b)] {
                    let moved =
                        vgs_learn::motion::follow(&frames[from].points, &frames[to].points, &pyr[from], &pyr[to], &klt);
                    let state: Vec<Option<bool>> = moved
                        .iter()
                        .zip(&frames[from].points)
                        .map(|(m, p)| m.map(|m| nalgebra::distance(&m, p) > moving_px))
                        .collect();
                    for (c, k) in keep.iter_mut().enumerate() {
                        let idx = frames[from].candidate(c).unwrap();
                        let s: Vec<Option<bool>> = idx.iter().map(|&j| state[j as usize]).collect();
                        let any_moving = s.contains(&Some(true));
                        let any_still = s.contains(&Some(false));
                        *k = any_moving && any_still;
                    }
                }
            }
            let (changes_a, changes_b) = (&changes[i].forward, &changes[i].backward);
            let forward: Vec<f32> = changes_a.iter().zip(&keep_a).map(|(d, k)| if *k { *d } else { 0.0 }).collect();
            let backward: Vec<f32> = changes_b.iter().zip(&keep_b).map(|(d, k)| if *k { *d } else { 0.0 }).collect();
            let changes_i = vgs_learn::objective::TransitionChanges { forward, backward, links: vec![], fit: None };
            for (j, d) in changes_i.forward.iter().enumerate() {
                sum[a][j] += -(beta * d).tanh();
            }
            for (j, d) in changes_i.backward.iter().enumerate() {
                sum[b][j] += -(beta * d).tanh();
            }
            cnt[a] += 1.0;
            cnt[b] += 1.0;
        }
    }
    let used: Vec<usize> = (0..n).filter(|&t| cnt[t] > 0.0 && !frames[t].is_empty()).collect();
    let credit: Vec<Vec<f32>> = (0..n).map(|t| sum[t].iter().map(|s| s / cnt[t].max(1.0)).collect()).collect();
    // Where does the truth rank by credit?
    let mut ranks = Vec::new();
    for &t in &used {
        let f = frames[t];
        let best_true = (0..f.len())
            .filter(|&c| video.correct(t, 0, &f.candidate_points(c)))
            .map(|c| credit[t][c])
            .fold(f32::NEG_INFINITY, f32::max);
        if best_true.is_finite() {
            ranks.push(credit[t].iter().filter(|&&c| c > best_true).count() + 1);
        }
    }
    ranks.sort();
    println!(
        "frames used {}; credit rank of truth: quartiles {} {} {}",
        used.len(),
        ranks[ranks.len() / 4],
        ranks[ranks.len() / 2],
        ranks[3 * ranks.len() / 4]
    );
    if std::env::var("DUMP").is_ok() {
        for &t in used.iter().step_by(8) {
            let f = frames[t];
            let mut order: Vec<usize> = (0..f.len()).collect();
            order.sort_by(|&a, &b| credit[t][b].total_cmp(&credit[t][a]));
            let line: Vec<String> = order[..4]
                .iter()
                .map(|&c| {
                    let p = f.candidate_points(c);
                    format!(
                        "({:.0},{:.0})-({:.0},{:.0}) E{:.0} c{:.2}{}",
                        p[0].x,
                        p[0].y,
                        p[1].x,
                        p[1].y,
                        f.norms[c],
                        credit[t][c],
                        if video.correct(t, 0, &p) { "*" } else { "" }
                    )
                })
                .collect();
            let tb = (0..f.len())
                .filter(|&c| video.correct(t, 0, &f.candidate_points(c)))
                .max_by(|&a, &b| credit[t][a].total_cmp(&credit[t][b]));
            let tl = tb
                .map(|c| {
                    let p = f.candidate_points(c);
                    format!(
                        "truth ({:.0},{:.0})-({:.0},{:.0}) E{:.0} c{:.2}",
                        p[0].x, p[0].y, p[1].x, p[1].y, f.norms[c], credit[t][c]
                    )
                })
                .unwrap_or_default();
            println!("t{t}: {} | {tl}", line.join(" "));
        }
    }
    let targets: Vec<Vec<f32>> = credit.iter().map(|c| c.iter().map(|x| x / eta).collect()).collect();
    let mut adam = Adam::new(net.vars(), env("LR", 3e-3)).unwrap();
    let cfg = ObjectiveConfig { ec_temperature: 1.0, ..Default::default() };
    for it in 0..iters {
        let ts: Vec<usize> = (0..4).map(|j| used[(it * 37 + j * 41) % used.len()]).collect();
        let subset: Vec<&KernelFrame> = ts.iter().map(|&t| frames[t]).collect();
        let stats = frame_stats_with(net, &subset, &cfg, None).unwrap();
        let mut loss = Vec::new();
        for (s, &t) in stats.iter().zip(&ts) {
            let q = Tensor::from_slice(&targets[t], targets[t].len(), &candle_core::Device::Cpu).unwrap();
            let q = candle_nn::ops::softmax(&q, D::Minus1).unwrap();
            let logg = candle_nn::ops::log_softmax(&s.scores, D::Minus1).unwrap();
            loss.push((q * logg).unwrap().sum_all().unwrap().neg().unwrap());
        }
        let l = Tensor::stack(&loss, 0).unwrap().mean_all().unwrap();
        let v: f32 = l.to_scalar().unwrap();
        let g = l.backward().unwrap();
        adam.step(&g, 1.0).unwrap();
        if it % 50 == 0 {
            let d = vgs_learn::diagnose::diagnose(net, 0, &frames, &|f, k, p| video.correct(f, k, p), 5).unwrap();
            println!(
                "it {it} loss {v:.3} demo acc {:.0}% rank med {} mean {:.1}",
                d.acc, d.median_true_rank, d.mean_true_rank
            );
        }
    }
    let d = vgs_learn::diagnose::diagnose(net, 0, &frames, &|f, k, p| video.correct(f, k, p), 1).unwrap();
    println!("final demo acc {:.0}% rank med {} mean {:.1}", d.acc, d.median_true_rank, d.mean_true_rank);
    let mut inference = Inference::new(model).unwrap();
    for (setting, seed) in [(Setting::Background, 11u64), (Setting::RandomTarget, 21)] {
        let v = common::render(task, setting, seed, 150, 640, 480);
        let mut correct = Vec::new();
        for (f, image) in v.images.iter().enumerate() {
            let out = inference.infer(image).unwrap();
            let pts: Vec<vgs_geometry::Point2<f64>> =
                out[0].points.iter().map(|p| vgs_geometry::Point2::new(p[0], p[1])).collect();
            correct.push(out[0].valid && v.correct(f, 0, &pts));
        }
        println!("{setting} {seed}: acc {:.1}%", vgs_geometry::metrics::acc(&correct));
    }
}

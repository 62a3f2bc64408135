//! Ensemble check: trains kernel 0 of a task's built-in skill as an ensemble of `R` members
//! (`KernelSettings::members`; member `r` is what `--seed S + r` trains alone; the defaults
//! otherwise, on the rendered demo of seed 1), then on the test videos prints each member's
//! top-1 Acc and the ensemble's under three ways of combining the members:
//! - `mean g`: the mean of the members' relevances (what `vgs_learn::infer` did first);
//! - `geo`: the softmax of their mean scores, `vgs_learn::infer::combined_relevance`, what
//!   inference does (the normalised geometric mean of their relevances, a product of
//!   experts);
//! - `vote`: the candidate most members put first (ties to the highest mean `g`);
//!
//! and `geo` over the first `1, 2, …, R` members (the ensembles of fewer members).
//!
//! `cargo run --release -p vgs-learn --example ensemble -- [task] [members, default 4] [seed, default 0] [kernel, default 0] [iterations, default the trainer's]`
//! (the kernel is trained alone, as the skill's only kernel: its draws are those of kernel 0);
//! `QUICK=1`: background 11–12 and random-target 21–22 only; `GCR=α` (α_gcr), `NORSW` (RSW
//! off) for the regulariser ablations; `DEMO=s` trains on the demo of render seed `s`
//! (default 1, the protocol's); the front-end knobs of `common::front_end_from_knobs`
//! (`SURFMASK=d`, …); `MIXMASK=1`: the same members trained again on surface-masked
//! patches join every combination (members `R..2R`), each scored on its own patches, and
//! `gated` is the top-1 of whichever half (each combined by `geo`) has the larger top `g`;
//! `HELDOUT=1`: the human videos of scene seeds 31 and 32 on random-target, background and
//! camera instead of the protocol's.
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd};
use vgs_learn::infer::{combined_relevance, gated_relevance, scores};
use vgs_learn::skill::Skill;
use vgs_learn::train::{train, TrainConfig, TrainOptions};
use vgs_sim::{Setting, Task};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn argmax(g: &[f64]) -> usize {
    vgs_geometry::select::top_p_indices(g, 1).first().copied().unwrap_or(0)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Insertion);
    let members: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(4);
    let seed: u64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0);
    let kernel: usize = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(0);
    let iterations: Option<usize> = args.get(4).map(|s| s.parse().unwrap());
    let mut skill = Skill::builtin(task.name()).unwrap();
    // One kernel only: its weights and batches are drawn from (seed + r, kernel 0), as for the
    // first kernel of the full skill.
    skill.kernels = vec![skill.kernels[kernel].clone()];
    skill.kernels[0].members = members;
    let front_config = common::front_end_from_knobs();
    let demo_seed: u64 = std::env::var("DEMO").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let demo_video = common::render(task, Setting::Default, demo_seed, 150, 640, 480);
    let mut front = FrontEnd::new(&front_config, &skill).unwrap();
    let demo = Demo::from_images(demo_video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let mut config = TrainConfig { seed, ..TrainConfig::default() };
    if let Some(n) = iterations {
        config.iterations = n;
    }
    if let Some(a) = std::env::var("GCR").ok().and_then(|s| s.parse().ok()) {
        config.objective.alpha_gcr = a;
    }
    if std::env::var("NORSW").is_ok() {
        config.objective.rsw = false;
    }
    config.model.seed = seed;
    let started = std::time::Instant::now();
    let outcome = train(&skill, &front_config, &demo, &config, TrainOptions::default()).unwrap();
    println!("{members} members trained in {:.0} s", started.elapsed().as_secs_f64());
    // MIXMASK=1: also train the same members on surface-masked patches (the detectors on the
    // frame as it is, so both front ends give the same candidates) and add them to every
    // combination, each scored on its own front end's patches.
    let masked_config =
        vgs_learn::FrontEndConfig { surface_mask: vgs_learn::mask::SurfaceMask::on(), ..front_config.clone() };
    let masked_nets = match std::env::var("MIXMASK").is_ok_and(|v| v == "1") {
        true => {
            let mut masked_front = FrontEnd::new(&masked_config, &skill).unwrap();
            let masked_demo = Demo::from_images(demo_video.images.clone(), &mut masked_front, &mut |_| {}).unwrap();
            let mut masked = train(&skill, &masked_config, &masked_demo, &config, TrainOptions::default()).unwrap();
            println!("{members} masked members trained ({:.0} s in all)", started.elapsed().as_secs_f64());
            masked.model.nets.swap_remove(0)
        }
        false => Vec::new(),
    };
    let nets = &outcome.model.nets[0];
    let quick = std::env::var("QUICK").is_ok();
    let protocol =
        vec![(Setting::Background, vec![11u64, 12, 13, 14, 15]), (Setting::RandomTarget, vec![21, 22, 23, 24, 25])];
    // HELDOUT=1: the held-out human scenes (`common::heldout_videos`) instead of the protocol's.
    let runs = match std::env::var("HELDOUT").is_ok_and(|v| v == "1") {
        true => common::heldout_videos(),
        false => protocol,
    };
    // DUMP=path (with MIXMASK): one line per test frame with the two halves' gate features.
    let mut dump = std::env::var("DUMP").ok().map(|p| std::fs::File::create(p).unwrap());
    for (setting, videos) in runs {
        let mut means = [0.0f64; 4];
        let mut prefix_means = vec![0.0f64; nets.len() + masked_nets.len()];
        let used = &videos[..if quick { 2 } else { videos.len() }];
        for &video_seed in used {
            let video = common::render(task, setting, video_seed, 150, 640, 480);
            let mut test_front = FrontEnd::new(&front_config, &skill).unwrap();
            let mut masked_front = FrontEnd::new(&masked_config, &skill).unwrap();
            // Correct frames per member, then mean g, geo, vote.
            let total = nets.len() + masked_nets.len();
            let mut hits = vec![0usize; total + 4];
            // Correct frames of `geo` over the first 1, 2, …, R members.
            let mut prefix_hits = vec![0usize; total];
            for (f, image) in video.images.iter().enumerate() {
                let prepared = test_front.frame(image).unwrap();
                let frame = &prepared[0];
                if frame.is_empty() {
                    continue;
                }
                let mut bs: Vec<Vec<f64>> = nets.iter().map(|net| scores(net, frame).unwrap()).collect();
                if !masked_nets.is_empty() {
                    let masked = masked_front.frame(image).unwrap();
                    assert_eq!(masked[0].len(), frame.len(), "both front ends detect alike");
                    bs.extend(masked_nets.iter().map(|net| scores(net, &masked[0]).unwrap()));
                }
                let gs: Vec<Vec<f64>> = bs.iter().map(|b| vgs_geometry::select::softmax(b).unwrap()).collect();
                let mean: Vec<f64> =
                    (0..frame.len()).map(|c| gs.iter().map(|g| g[c]).sum::<f64>() / gs.len() as f64).collect();
                // `geo` over the first 1, 2, …, R members; over all R it is `geo` itself.
                let partials: Vec<Vec<f64>> = (1..=bs.len())
                    .map(|count| combined_relevance(bs[..count].iter().cloned().map(Ok)).unwrap())
                    .collect();
                for (partial, slot) in partials.iter().zip(prefix_hits.iter_mut()) {
                    *slot += usize::from(video.correct(f, kernel, &frame.candidate_points(argmax(partial))));
                }
                let geo = &partials[partials.len() - 1];
                let mut votes = vec![0.0f64; frame.len()];
                for g in &gs {
                    votes[argmax(g)] += 1.0;
                }
                let vote: Vec<f64> = votes.iter().zip(&mean).map(|(v, m)| v + m).collect();
                // With MIXMASK: `gated`, the top-1 of whichever half (unmasked or masked
                // members, each combined by `geo`) is the more confident, the gate inference
                // applies (`vgs_learn::infer::gated_relevance`). The unmasked half's `geo` is the
                // prefix of its R members.
                let halves = (!masked_nets.is_empty()).then(|| {
                    let masked = combined_relevance(bs[nets.len()..].iter().cloned().map(Ok)).unwrap();
                    (&partials[nets.len() - 1], masked)
                });
                let gated = match &halves {
                    None => argmax(geo),
                    Some((plain, masked)) => argmax(&gated_relevance(plain.to_vec(), masked.clone()).0),
                };
                if let (Some(out), Some((plain, masked))) = (dump.as_mut(), &halves) {
                    use std::io::Write;
                    let (pp, mp) = (argmax(plain), argmax(masked));
                    let second = |g: &[f64], top: usize| {
                        g.iter().enumerate().filter(|(c, _)| *c != top).map(|(_, v)| *v).fold(0.0f64, f64::max)
                    };
                    let agree = |range: std::ops::Range<usize>, pick: usize| {
                        gs[range].iter().filter(|g| argmax(g) == pick).count()
                    };
                    let ok = |c: usize| u8::from(video.correct(f, kernel, &frame.candidate_points(c)));
                    writeln!(
                        out,
                        "{setting} {video_seed} {f} {:.5} {:.5} {:.5} {:.5} {:.5} {:.5} {} {} {} {} {} {} {}",
                        plain[pp],
                        second(plain, pp),
                        plain[mp],
                        masked[mp],
                        second(masked, mp),
                        masked[pp],
                        agree(0..nets.len(), pp),
                        agree(nets.len()..bs.len(), mp),
                        ok(pp),
                        ok(mp),
                        ok(argmax(geo)),
                        u8::from(pp == mp),
                        frame.len()
                    )
                    .unwrap();
                }
                let picks = gs.iter().map(|g| argmax(g)).chain([argmax(&mean), argmax(geo), argmax(&vote), gated]);
                for (slot, c) in hits.iter_mut().zip(picks) {
                    *slot += usize::from(video.correct(f, kernel, &frame.candidate_points(c)));
                }
            }
            let percent: Vec<f64> = hits.iter().map(|&h| 100.0 * h as f64 / video.images.len() as f64).collect();
            let prefix: Vec<f64> = prefix_hits.iter().map(|&h| 100.0 * h as f64 / video.images.len() as f64).collect();
            let shown = |v: &[f64]| v.iter().map(|p| format!("{p:.1}")).collect::<Vec<_>>().join(" / ");
            println!(
                "{setting} {video_seed}: members {} %, mean g {:.1} %, geo {:.1} %, vote {:.1} %, gated {:.1} %",
                shown(&percent[..total]),
                percent[total],
                percent[total + 1],
                percent[total + 2],
                percent[total + 3]
            );
            println!("    geo over the first 1..{total} members: {} %", shown(&prefix));
            let videos_used = used.len() as f64;
            for (m, p) in prefix_means.iter_mut().zip(&prefix).chain(means.iter_mut().zip(&percent[total..])) {
                *m += p / videos_used;
            }
        }
        println!(
            "{setting} mean: mean g {:.1} %, geo {:.1} %, vote {:.1} %, gated {:.1} %",
            means[0], means[1], means[2], means[3]
        );
        let shown: Vec<String> = prefix_means.iter().map(|p| format!("{p:.1}")).collect();
        println!("{setting} mean of geo over the first 1..{} members: {} %", prefix_means.len(), shown.join(" / "));
    }
}

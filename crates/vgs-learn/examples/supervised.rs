//! Sanity check: can the network represent and generalise the true association when told it?
//! `cargo run --release -p vgs-learn --example supervised -- [task]` (`NOAUG=1`: no
//! augmentation; `LCN=1`: every patch standardised per channel; `GRAY=1`: luminance only; `PATCH=S`: patch side; `ROT=deg`: per-patch rotation in ±deg; `SURF=1`: surface randomisation; `SEED`: weights; `WIDTH`, `CONV`, `ROUNDS`: network sizes; kernel 0 of the task's skill).
#[path = "../tests/common/mod.rs"]
mod common;
use candle_core::{Tensor, D};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use vgs_learn::adam::Adam;
use vgs_learn::data::{Demo, FrontEnd, KernelFrame};
use vgs_learn::infer::{new_skill_model, Inference};
use vgs_learn::objective::{frame_stats_with, FrameAugment, ObjectiveConfig};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
fn main() {
    let task: Task = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(Task::Sorting);
    let skill = Skill::builtin(task.name()).unwrap();
    // The front-end knobs of `common::front_end_from_knobs` (`SURFMASK=d`, `NMS`, …).
    let mut fc = common::front_end_from_knobs();
    // Plain patches: this example's own knobs (`LCN`, `GRAY`, …) transform them.
    fc.patch.standardise = false;
    // PATCH=S: patches of S × S pixels instead of the default.
    if let Some(size) = std::env::var("PATCH").ok().and_then(|s| s.parse().ok()) {
        fc.patch.size = size;
    }
    let video = common::render(task, Setting::Default, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    let mut demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    // LCN=1: standardise every patch per channel (its own mean and standard deviation), in
    // training and at test time, to see whether local contrast carries over to a new table.
    let lcn = std::env::var("LCN").is_ok();
    let side = fc.patch.size * fc.patch.size;
    // GRAY=1: every patch turned to luminance (in all three channels), to see whether shape
    // without colour carries over to a new table.
    let gray = std::env::var("GRAY").is_ok();
    // GRAD=1: luminance gradients (x, y, magnitude) divided by the patch's mean magnitude:
    // invariant to colour, brightness and contrast.
    let grad = std::env::var("GRAD").is_ok();
    let size = fc.patch.size;
    // MASK=sigma: every patch weighted by a centred Gaussian window of sigma pixels (the
    // surround fades to the normalised mean), to see whether less context carries over.
    let mask_sigma: f32 = std::env::var("MASK").ok().and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let transform = |patches: &mut Vec<f32>| {
        if mask_sigma > 0.0 {
            gaussian_window(patches, size, mask_sigma);
        }
        if gray {
            luminance(patches, side);
        }
        if grad {
            gradients(patches, size);
        }
        if lcn {
            standardise(patches, side);
        }
    };
    for f in demo.frames.iter_mut() {
        for k in f.iter_mut() {
            transform(&mut k.patches);
        }
    }
    // SEED=n: the weights' seed.
    let mut model_config = vgs_model::ModelConfig::default();
    common::model_from_knobs(&mut model_config);
    if let Some(seed) = std::env::var("SEED").ok().and_then(|s| s.parse().ok()) {
        model_config.seed = seed;
    }
    let model =
        new_skill_model(&skill, &fc, &model_config, serde_json::Value::Null, &candle_core::Device::Cpu).unwrap();
    let net = &model.nets[0][0];
    let frames = demo.kernel_frames(0);
    let masks: Vec<Vec<f32>> = frames
        .iter()
        .enumerate()
        .map(|(t, f)| {
            (0..f.len()).map(|c| if video.correct(t, 0, &f.candidate_points(c)) { 0.0 } else { -1e9 }).collect()
        })
        .collect();
    let mut adam = Adam::new(net.vars(), 3e-3).unwrap();
    let rot: f32 = std::env::var("ROT").ok().and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let cfg = ObjectiveConfig::default();
    for it in 0..200 {
        let ts: Vec<usize> =
            (0..4).map(|j| (it * 37 + j * 41) % frames.len()).filter(|&t| masks[t].contains(&0.0)).collect();
        if ts.is_empty() {
            continue;
        }
        // ROT=deg: every training patch turned about its centre by its own angle in ±deg.
        let rotated: Vec<KernelFrame> = ts
            .iter()
            .map(|&t| {
                let mut f = frames[t].clone();
                if rot > 0.0 {
                    let mut rng = ChaCha8Rng::seed_from_u64((it * 1000 + t) as u64);
                    for patch in f.patches.chunks_exact_mut(3 * side) {
                        vgs_learn::augment::rotate_patch(
                            patch,
                            fc.patch.size,
                            rng.random_range(-rot..rot).to_radians(),
                        );
                    }
                }
                f
            })
            .collect();
        let subset: Vec<&KernelFrame> = rotated.iter().collect();
        // `NOAUG=1`: without the photometric augmentation of vgs_learn::augment.
        let full = vgs_learn::augment::AugmentConfig { enabled: std::env::var("NOAUG").is_err(), ..Default::default() };
        let mut augment_config = if std::env::var("MILD").is_ok() {
            vgs_learn::augment::AugmentConfig { hue: 0.35, saturation: 0.2, gain: 0.2, ..full }
        } else {
            full
        };
        augment_config.rotation_deg = 0.0;
        // SURF=1: the demo's surface colours re-textured (vgs_learn::surface).
        augment_config.surface = std::env::var("SURF").is_ok();
        let augment = FrameAugment {
            patch: &fc.patch,
            config: &augment_config,
            seeds: ts.iter().map(|&t| (it * 1000 + t) as u64).collect(),
            surface: Some(&demo.surface),
            rivals: Vec::new(),
        };
        let stats = frame_stats_with(net, &subset, &cfg, Some(&augment)).unwrap();
        let mut loss = Vec::new();
        for (s, &t) in stats.iter().zip(&ts) {
            let mask = Tensor::from_slice(&masks[t], masks[t].len(), &candle_core::Device::Cpu).unwrap();
            let all = s.scores.log_sum_exp(D::Minus1).unwrap();
            let good = (&s.scores + mask).unwrap().log_sum_exp(D::Minus1).unwrap();
            loss.push((all - good).unwrap());
        }
        let l = Tensor::stack(&loss, 0).unwrap().mean_all().unwrap();
        let v: f32 = l.to_scalar().unwrap();
        let g = l.backward().unwrap();
        adam.step(&g, 1.0).unwrap();
        if it % 25 == 0 {
            println!("it {it} loss {v:.3}");
        }
    }
    let inference = Inference::new(model).unwrap();
    for (setting, seeds) in
        [(Setting::Default, vec![1u64]), (Setting::Background, vec![11, 12]), (Setting::RandomTarget, vec![21, 22])]
    {
        for seed in seeds {
            let v = common::render(task, setting, seed, 150, 640, 480);
            let mut correct = Vec::new();
            let mut covered = 0;
            // Wrong top-1s by the roles they touch: neither, role 0 only, role 1 only.
            let mut hits = [0usize; 4];
            let mut test_front = FrontEnd::new(&fc, &skill).unwrap();
            for (f, image) in v.images.iter().enumerate() {
                let mut prepared = test_front.frame(image).unwrap();
                for k in prepared.iter_mut() {
                    transform(&mut k.patches);
                }
                let k0 = &prepared[0];
                if (0..k0.len()).any(|c| v.correct(f, 0, &k0.candidate_points(c))) {
                    covered += 1;
                }
                let out = inference.infer_prepared(&prepared).unwrap();
                let pts: Vec<vgs_geometry::Point2<f64>> =
                    out[0].points.iter().map(|p| vgs_geometry::Point2::new(p[0], p[1])).collect();
                let right = out[0].valid && v.correct(f, 0, &pts);
                if !right {
                    let roles = v.roles_hit(f, 0, &pts);
                    hits[usize::from(roles.first() == Some(&true)) + 2 * usize::from(roles.get(1) == Some(&true))] += 1;
                }
                correct.push(right);
            }
            println!(
                "{setting} {seed}: acc {:.1}% (frames with a correct candidate: {covered} of {}; wrong top-1 touching neither / role 0 / role 1 / both roles: {:?})",
                vgs_geometry::metrics::acc(&correct),
                v.images.len(),
                hits
            );
        }
    }
}

/// Each channel plane multiplied by `exp(-r² / 2σ²)`, `r` the distance to the patch centre.
fn gaussian_window(patches: &mut [f32], size: usize, sigma: f32) {
    let c = (size as f32 - 1.0) / 2.0;
    let w: Vec<f32> = (0..size * size)
        .map(|i| {
            let (y, x) = ((i / size) as f32 - c, (i % size) as f32 - c);
            (-(x * x + y * y) / (2.0 * sigma * sigma)).exp()
        })
        .collect();
    for plane in patches.chunks_exact_mut(size * size) {
        plane.iter_mut().zip(&w).for_each(|(v, w)| *v *= w);
    }
}

/// Each `side`-long channel plane: zero mean, unit standard deviation (plus a floor).
fn standardise(patches: &mut [f32], side: usize) {
    for plane in patches.chunks_exact_mut(side) {
        let mean = plane.iter().sum::<f32>() / side as f32;
        let var = plane.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / side as f32;
        let scale = 1.0 / (var.sqrt() + 0.1);
        plane.iter_mut().for_each(|v| *v = (*v - mean) * scale);
    }
}

/// Each patch's three channel planes replaced by its luminance (Rec. 601 weights).
fn luminance(patches: &mut [f32], side: usize) {
    for patch in patches.chunks_exact_mut(3 * side) {
        for i in 0..side {
            let y = 0.299 * patch[i] + 0.587 * patch[side + i] + 0.114 * patch[2 * side + i];
            patch[i] = y;
            patch[side + i] = y;
            patch[2 * side + i] = y;
        }
    }
}

/// Each patch replaced by its luminance gradient `(gx, gy, |g|)`, divided by the patch's mean
/// gradient magnitude (plus a floor).
fn gradients(patches: &mut [f32], size: usize) {
    let side = size * size;
    for patch in patches.chunks_exact_mut(3 * side) {
        let y: Vec<f32> =
            (0..side).map(|i| 0.299 * patch[i] + 0.587 * patch[side + i] + 0.114 * patch[2 * side + i]).collect();
        let at = |r: usize, c: usize| y[r.min(size - 1) * size + c.min(size - 1)];
        let mut g = vec![(0.0f32, 0.0f32); side];
        for r in 0..size {
            for c in 0..size {
                let gx = at(r, c + 1) - at(r, c.saturating_sub(1));
                let gy = at(r + 1, c) - at(r.saturating_sub(1), c);
                g[r * size + c] = (gx, gy);
            }
        }
        let mean = g.iter().map(|(x, y)| x.hypot(*y)).sum::<f32>() / side as f32;
        let scale = 1.0 / (mean + 0.05);
        for (i, (gx, gy)) in g.into_iter().enumerate() {
            patch[i] = gx * scale;
            patch[side + i] = gy * scale;
            patch[2 * side + i] = gx.hypot(gy) * scale;
        }
    }
}

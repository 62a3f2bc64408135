//! Trainer, checkpoints, resume, snapshots, inference and model files on a small rendered demo.

mod common;

use std::sync::OnceLock;

use candle_core::Device;
use image::RgbImage;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::infer::{infer, Half, Inference};
use vgs_learn::skill::Skill;
use vgs_learn::train::{train, TrainConfig, TrainOptions};
use vgs_model::ModelConfig;
use vgs_sim::{Setting, Task};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// The built-in Sorting skill (its association fit included) with one network, 16 keypoints
/// and the front end's patches: the tests below count its units and members themselves.
fn skill() -> Skill {
    let mut skill = Skill::builtin("sorting").unwrap();
    skill.kernels[0].max_points = 16;
    skill.kernels[0].masked_members = 0;
    skill.patch_size = None;
    skill
}

fn demo() -> &'static (common::Rendered, Demo) {
    static DEMO: OnceLock<(common::Rendered, Demo)> = OnceLock::new();
    DEMO.get_or_init(|| {
        let video = common::render(Task::Sorting, Setting::Default, 3, 12, 320, 240);
        let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill()).unwrap();
        let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
        (video, demo)
    })
}

fn config() -> TrainConfig {
    TrainConfig {
        model: ModelConfig {
            hidden: 8,
            message: 8,
            latent: 8,
            score_hidden: 8,
            conv_channels: vec![4, 8],
            ..ModelConfig::default()
        },
        iterations: 6,
        checkpoint_every: 2,
        snapshots: vec![3, 6],
        seed: 5,
        ..TrainConfig::default()
    }
}

/// Named tensors as `(name, values)`, sorted by name.
fn sorted_values(tensors: impl IntoIterator<Item = (String, candle_core::Tensor)>) -> Vec<(String, Vec<f32>)> {
    let mut out: Vec<(String, Vec<f32>)> =
        tensors.into_iter().map(|(n, t)| (n, t.flatten_all().unwrap().to_vec1().unwrap())).collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// Every weight of a model, by file name.
fn weights(model: &vgs_model::SkillModel) -> Vec<(String, Vec<f32>)> {
    sorted_values(model.named_tensors())
}

#[test]
fn resume_gives_the_same_model_as_an_uninterrupted_run() {
    let (_, demo) = demo();
    let front = FrontEndConfig::default();
    let full_dir = tempfile::tempdir().unwrap();
    let full =
        train(&skill(), &front, demo, &config(), TrainOptions { dir: Some(full_dir.path()), ..Default::default() })
            .unwrap();
    assert!(!full.stopped);
    assert_eq!(full.kernels[0].iterations, 6);
    assert!(full_dir.path().join("snapshot-p2p-000003.json").exists());
    assert!(full_dir.path().join("snapshot-p2p-000006.safetensors").exists());

    // Stop after 3 iterations (the last checkpoint is at 2), then resume.
    let dir = tempfile::tempdir().unwrap();
    let mut stop = |p: &vgs_learn::train::Progress<'_>| p.iteration < 3;
    let first = train(
        &skill(),
        &front,
        demo,
        &config(),
        TrainOptions { dir: Some(dir.path()), progress: Some(&mut stop), ..Default::default() },
    )
    .unwrap();
    assert!(first.stopped);
    let state = vgs_learn::checkpoint::read_state(dir.path()).unwrap();
    assert_eq!((state.kernel, state.iteration), (0, 2));
    // The best-weights tracker (window 1 on a 6-iteration run) travels in the checkpoint.
    assert_eq!(state.best.recent.len(), 1);
    assert!((1..=2).contains(&state.best.best_iteration));
    let mut seen = Vec::new();
    let mut record = |p: &vgs_learn::train::Progress<'_>| {
        seen.push(p.iteration);
        true
    };
    let resumed = train(
        &skill(),
        &front,
        demo,
        &config(),
        TrainOptions { dir: Some(dir.path()), resume: true, progress: Some(&mut record), ..Default::default() },
    )
    .unwrap();
    assert_eq!(seen, [3, 4, 5, 6]);
    assert_eq!(weights(&resumed.model), weights(&full.model));
    assert_eq!(resumed.kernels[0].best_iteration, full.kernels[0].best_iteration);
    assert!(full.kernels[0].best_iteration.is_some());
    // Training changed the weights.
    let fresh =
        vgs_learn::infer::new_skill_model(&skill(), &front, &config().model, serde_json::Value::Null, &Device::Cpu)
            .unwrap();
    assert_ne!(weights(&fresh), weights(&full.model));

    // A checkpoint of another configuration is refused.
    let other = TrainConfig { learning_rate: 0.5, ..config() };
    let err = train(
        &skill(),
        &front,
        demo,
        &other,
        TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() },
    )
    .unwrap_err();
    assert!(err.to_string().contains("another configuration"), "{err}");
    assert!(err.to_string().contains("learning_rate (checkpoint 0.001, this run 0.5)"), "{err}");
    // So is one of another front end (patches standardised in one, not in the other).
    let mut standardised = front.clone();
    standardised.patch.standardise = !front.patch.standardise;
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let err = train(&skill(), &standardised, demo, &config(), options).unwrap_err();
    assert!(err.to_string().contains("front end patch.standardise (checkpoint"), "{err}");
    // A checkpoint written before a setting existed (no `from_start`, credit fit or cover
    // re-anchoring in its configuration, no front end) reads each as it was then: the
    // default for `from_start` (off), off for the other two. So a run with today's defaults
    // is refused, naming the two settings, and one that turns both off resumes.
    let path = dir.path().join(vgs_learn::checkpoint::STATE_FILE);
    let mut json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    json["config"].as_object_mut().unwrap().remove("from_start").unwrap();
    let objective = json["config"]["objective"].as_object_mut().unwrap();
    objective.remove("credit_fit").unwrap();
    objective.remove("cover_reanchor_px").unwrap();
    json.as_object_mut().unwrap().remove("front_end").unwrap();
    json.as_object_mut().unwrap().remove("members").unwrap();
    std::fs::write(&path, serde_json::to_string(&json).unwrap()).unwrap();
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let err = train(&skill(), &front, demo, &config(), options).unwrap_err().to_string();
    assert!(err.contains("objective.credit_fit (checkpoint false, this run true)"), "{err}");
    assert!(err.contains("objective.cover_reanchor_px (checkpoint 0.0, this run 0.5)"), "{err}");
    // Those two and nothing else (not `from_start`, not the missing front end).
    let named = err.split("skill: ").nth(1).unwrap_or_default();
    assert_eq!(named.split("; ").count(), 2, "{err}");
    let mut then = config();
    then.objective.credit_fit = false;
    then.objective.cover_reanchor_px = 0.0;
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let old = train(&skill(), &front, demo, &then, options).unwrap();
    assert_eq!(weights(&old.model), weights(&full.model));
}

/// The weights of one network, by tensor name.
fn net_weights(net: &vgs_model::KernelNet) -> Vec<(String, Vec<f32>)> {
    sorted_values(net.vars().iter().map(|(n, v)| (n.clone(), v.as_tensor().clone())))
}

/// An ensemble kernel trains its members one after the other: member `r` is the network a
/// single run with `seed + r` trains; a run stopped inside member 1 resumes to the same
/// ensemble; a checkpoint of another member count is refused; inference averages the
/// members' relevances, and the model file keeps them.
#[test]
fn ensemble_members_are_the_single_runs_of_consecutive_seeds() {
    let (video, demo) = demo();
    let front = FrontEndConfig::default();
    let mut ensemble = skill();
    ensemble.kernels[0].members = 2;
    let config = TrainConfig { snapshots: vec![], iterations: 4, ..config() };
    let full = train(&ensemble, &front, demo, &config, TrainOptions::default()).unwrap();
    assert_eq!(full.kernels.iter().map(|k| (k.name.as_str(), k.member)).collect::<Vec<_>>(), [("p2p", 0), ("p2p", 1)]);
    assert_eq!(full.model.nets[0].len(), 2);
    for r in 0..2u64 {
        let alone = train(&skill(), &front, demo, &seeded(&config, r), TrainOptions::default()).unwrap();
        assert_eq!(net_weights(&alone.model.nets[0][0]), net_weights(&full.model.nets[0][r as usize]), "member {r}");
    }
    assert_ne!(net_weights(&full.model.nets[0][0]), net_weights(&full.model.nets[0][1]));

    // Stop inside member 1 (its last checkpoint at iteration 2), then resume.
    let dir = tempfile::tempdir().unwrap();
    let mut stop = |p: &vgs_learn::train::Progress<'_>| {
        assert_eq!((p.units, p.members), (2, 2));
        !(p.member == 1 && p.iteration == 3)
    };
    let options = TrainOptions { dir: Some(dir.path()), progress: Some(&mut stop), ..Default::default() };
    assert!(train(&ensemble, &front, demo, &config, options).unwrap().stopped);
    let state = vgs_learn::checkpoint::read_state(dir.path()).unwrap();
    assert_eq!((state.kernel, state.iteration, state.members.clone()), (1, 2, vec![2]));
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let resumed = train(&ensemble, &front, demo, &config, options).unwrap();
    assert_eq!(weights(&resumed.model), weights(&full.model));
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let err = train(&skill(), &front, demo, &config, options).unwrap_err().to_string();
    assert!(err.contains("members per kernel (checkpoint [2], this skill [1])"), "{err}");

    // Inference: the softmax of the members' mean scores, on the fused path and on candle,
    // also after a round trip through the files.
    let frame = &demo.frames[5][0];
    let b: Vec<Vec<f64>> = full.model.nets[0].iter().map(|net| vgs_learn::infer::scores(net, frame).unwrap()).collect();
    let mean_b: Vec<f64> = (0..frame.len()).map(|c| (b[0][c] + b[1][c]) / 2.0).collect();
    let mean = vgs_geometry::select::softmax(&mean_b).unwrap();
    let best = (0..mean.len()).max_by(|&a, &b| mean[a].total_cmp(&mean[b])).unwrap();
    let path = dir.path().join("ensemble");
    full.model.save(&path).unwrap();
    let mut loaded = Inference::load(&path, &Device::Cpu).unwrap();
    assert_eq!(loaded.model().meta.kernels[0].members, 2);
    for fused in [true, false] {
        loaded.set_fused(fused).unwrap();
        let out = &loaded.infer_prepared(&demo.frames[5]).unwrap()[0];
        assert_eq!(out.top[0].candidate, best, "fused {fused}");
        assert!((out.confidence - mean[best]).abs() < 1e-5, "fused {fused}: {} vs {}", out.confidence, mean[best]);
    }
    let direct = infer(&full.model, &video.images[5]).unwrap();
    assert_eq!(loaded.infer(&video.images[5]).unwrap()[0].top[0].candidate, direct[0].top[0].candidate);
}

/// Masked members: masked member `j` is what a `--surface-mask` run with seed `S + j`
/// trains (the same seeds, on patches masked by the same rule), the plain members are what
/// they are without masked ones, a checkpoint of another masked count is refused, and
/// inference answers with whichever half is the more confident, on both paths and after a
/// round trip through the files.
#[test]
fn masked_members_are_surface_masked_runs_gated_against_the_plain_ones() {
    let (video, _) = demo();
    let front = FrontEndConfig::default();
    let mut gated = skill();
    gated.kernels[0].masked_members = 2;
    let demo = &demo_for(&front, &gated);
    let frame = &demo.frames[5][0];
    assert_eq!(frame.masked_patches.len(), frame.patches.len());
    assert_ne!(frame.masked_patches, frame.patches, "the table's colours are masked");
    let config = TrainConfig { snapshots: vec![], iterations: 3, ..config() };
    let full = train(&gated, &front, demo, &config, TrainOptions::default()).unwrap();
    assert_eq!(full.model.nets[0].len(), 3);
    assert_eq!(full.model.meta.kernels[0].members, 3);
    assert_eq!(full.kernels.iter().map(|k| k.member).collect::<Vec<_>>(), [0, 1, 2]);
    // The plain member is the single run's network.
    let plain_demo = demo_for(&front, &skill());
    let alone = train(&skill(), &front, &plain_demo, &config, TrainOptions::default()).unwrap();
    assert_eq!(net_weights(&alone.model.nets[0][0]), net_weights(&full.model.nets[0][0]));
    // Masked member j is the run on masked patches with seed S + j.
    let masked_front = FrontEndConfig { surface_mask: vgs_learn::mask::SurfaceMask::on(), ..front.clone() };
    let masked_demo = demo_for(&masked_front, &skill());
    assert_eq!(masked_demo.frames[5][0].patches, frame.masked_patches, "the same masking rule");
    for j in 0..2u64 {
        let run = train(&skill(), &masked_front, &masked_demo, &seeded(&config, j), TrainOptions::default()).unwrap();
        let member = 1 + j as usize;
        assert_eq!(net_weights(&run.model.nets[0][0]), net_weights(&full.model.nets[0][member]), "masked {j}");
    }
    // A checkpoint of another network count is refused.
    let dir = tempfile::tempdir().unwrap();
    let options = TrainOptions { dir: Some(dir.path()), ..Default::default() };
    train(&gated, &front, demo, &TrainConfig { iterations: 2, ..config.clone() }, options).unwrap();
    let mut fewer = gated.clone();
    fewer.kernels[0].masked_members = 1;
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let err = train(&fewer, &front, demo, &config, options).unwrap_err().to_string();
    assert!(err.contains("members per kernel (checkpoint [3], this skill [2])"), "{err}");

    // Inference: each half's softmax of mean scores, the more confident half's answer.
    let b: Vec<Vec<f64>> = full.model.nets[0]
        .iter()
        .enumerate()
        .map(|(r, net)| vgs_learn::infer::scores_on(net, frame, r > 0).unwrap())
        .collect();
    let plain = vgs_geometry::select::softmax(&b[0]).unwrap();
    let mean_b: Vec<f64> = (0..frame.len()).map(|c| (b[1][c] + b[2][c]) / 2.0).collect();
    let masked = vgs_geometry::select::softmax(&mean_b).unwrap();
    let top = |g: &[f64]| (0..g.len()).max_by(|&x, &y| g[x].total_cmp(&g[y])).unwrap();
    let masked_answers = masked[top(&masked)] > plain[top(&plain)];
    let (chosen, half) = if masked_answers { (&masked, Half::Masked) } else { (&plain, Half::Plain) };
    let best = top(chosen);
    let path = dir.path().join("gated");
    full.model.save(&path).unwrap();
    let mut loaded = Inference::load(&path, &Device::Cpu).unwrap();
    assert_eq!(loaded.skill().kernels[0].masked_members, 2);
    for fused in [true, false] {
        loaded.set_fused(fused).unwrap();
        let out = &loaded.infer_prepared(&demo.frames[5]).unwrap()[0];
        assert_eq!((out.top[0].candidate, out.half), (best, Some(half)), "fused {fused}");
        assert!((out.confidence - chosen[best]).abs() < 1e-5, "fused {fused}: {} vs {}", out.confidence, chosen[best]);
    }
    // A frame prepared without masked patches is an error, not a silent plain answer.
    let unmasked = &plain_demo.frames[5];
    assert!(loaded.infer_prepared(unmasked).is_err());
    loaded.new_video();
    let direct = infer(&full.model, &video.images[0]).unwrap();
    assert_eq!(loaded.infer(&video.images[0]).unwrap()[0].top[0].candidate, direct[0].top[0].candidate);

    // The model keeps the demo's surface colours. The demo's own video shows its surface;
    // the same frame with the table's colours inverted shows a new one, and there the masked
    // half answers whatever the plain one says.
    let facts = vgs_learn::infer::ModelDemo::of(&loaded.model().meta).unwrap().unwrap();
    assert_eq!(facts.surface, demo.surface);
    assert!(!facts.surface.centres.is_empty());
    let mut fe = loaded.video_front_end().unwrap();
    assert!(!fe.frame(&video.images[0]).unwrap()[0].new_surface);
    assert_eq!(fe.surface_is_new(), Some(false));
    let mut inverted = video.images[0].clone();
    for pixel in inverted.pixels_mut() {
        if facts.surface.matching(pixel.0.map(|v| v as f32 / 255.0), 0.12).is_some() {
            pixel.0 = pixel.0.map(|v| 255 - v);
        }
    }
    fe.new_video();
    let new_table = fe.frame(&inverted).unwrap();
    assert_eq!(fe.surface_is_new(), Some(true));
    let frame = &new_table[0];
    assert!(frame.new_surface && !frame.is_empty());
    let b: Vec<Vec<f64>> =
        (1..3).map(|r| vgs_learn::infer::scores_on(&full.model.nets[0][r], frame, true).unwrap()).collect();
    let masked =
        vgs_geometry::select::softmax(&(0..frame.len()).map(|c| (b[0][c] + b[1][c]) / 2.0).collect::<Vec<_>>())
            .unwrap();
    let plain = vgs_learn::infer::relevance(&full.model.nets[0][0], frame).unwrap();
    assert!(plain[top(&plain)] > masked[top(&masked)], "the gate alone would answer with the plain half");
    for fused in [true, false] {
        loaded.set_fused(fused).unwrap();
        let out = &loaded.infer_prepared(&new_table).unwrap()[0];
        assert_eq!((out.top[0].candidate, out.half), (top(&masked), Some(Half::Masked)), "fused {fused}");
        assert!((out.confidence - masked[top(&masked)]).abs() < 1e-5, "fused {fused}");
    }
    // Without the demo's colours the check does not run, and the frame is gated.
    fe.set_demo_surface(None);
    fe.new_video();
    assert!(!fe.frame(&inverted).unwrap()[0].new_surface);
    assert_eq!(fe.surface_is_new(), None);
}

/// `config` for the run whose weights and mini-batches are drawn from `seed + offset`.
fn seeded(config: &TrainConfig, offset: u64) -> TrainConfig {
    let mut single = config.clone();
    single.seed += offset;
    single.model.seed += offset;
    single
}

/// The small demo's video through a front end of `front` for `skill`.
fn demo_for(front: &FrontEndConfig, skill: &Skill) -> Demo {
    let (video, _) = demo();
    let mut fe = FrontEnd::new(front, skill).unwrap();
    Demo::from_images(video.images.clone(), &mut fe, &mut |_| {}).unwrap()
}

/// An ensemble kernel followed by a single one: the second kernel trains on its own
/// transitions, exactly as without the ensemble before it, and a run stopped between units
/// (its last checkpoint at the start of kernel 1) resumes to the same model.
#[test]
fn a_kernel_after_an_ensemble_trains_as_it_would_alone() {
    let front = FrontEndConfig::default();
    let two = |members: usize| {
        let mut skill = skill();
        let mut second = skill.kernels[0].clone();
        second.name = "second".into();
        second.max_points = 12;
        skill.kernels[0].members = members;
        skill.kernels.push(second);
        skill
    };
    let demo = &demo_for(&front, &two(1));
    let config = TrainConfig { snapshots: vec![], iterations: 2, ..config() };
    let ensemble = train(&two(2), &front, demo, &config, TrainOptions::default()).unwrap();
    let single = train(&two(1), &front, demo, &config, TrainOptions::default()).unwrap();
    assert_eq!(ensemble.model.nets.iter().map(Vec::len).collect::<Vec<_>>(), [2, 1]);
    assert_eq!(net_weights(&ensemble.model.nets[1][0]), net_weights(&single.model.nets[1][0]));
    assert_eq!(net_weights(&ensemble.model.nets[0][0]), net_weights(&single.model.nets[0][0]));
    // Its own transitions: the second kernel's candidates differ (12 keypoints, not 16).
    assert_eq!(ensemble.kernels[2].transitions, single.kernels[1].transitions);
    assert_eq!(ensemble.kernels.iter().map(|k| k.name.as_str()).collect::<Vec<_>>(), ["p2p", "p2p", "second"]);

    let dir = tempfile::tempdir().unwrap();
    let mut stop = |p: &vgs_learn::train::Progress<'_>| !(p.unit == 2 && p.iteration == 1);
    let options = TrainOptions { dir: Some(dir.path()), progress: Some(&mut stop), ..Default::default() };
    assert!(train(&two(2), &front, demo, &config, options).unwrap().stopped);
    let state = vgs_learn::checkpoint::read_state(dir.path()).unwrap();
    assert_eq!((state.kernel, state.iteration, state.betas.len()), (2, 0, 3));
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let resumed = train(&two(2), &front, demo, &config, options).unwrap();
    assert_eq!(weights(&resumed.model), weights(&ensemble.model));
    // A checkpoint whose state does not fit the run is refused, not followed.
    let path = dir.path().join(vgs_learn::checkpoint::STATE_FILE);
    let mut json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    json["betas"].as_array_mut().unwrap().pop();
    std::fs::write(&path, serde_json::to_string(&json).unwrap()).unwrap();
    let options = TrainOptions { dir: Some(dir.path()), resume: true, ..Default::default() };
    let err = train(&two(2), &front, demo, &config, options).unwrap_err().to_string();
    assert!(err.contains("does not fit 3 units"), "{err}");
}

/// `from_start` adds one transition from the first frame to every frame beyond the largest
/// gap; it needs the chained reward.
#[test]
fn transitions_from_the_first_frame_are_added() {
    let (_, demo) = demo();
    let front = FrontEndConfig::default();
    let short = TrainConfig {
        frame_gap: 3,
        max_frame_gap: 4,
        iterations: 2,
        checkpoint_every: 0,
        snapshots: vec![],
        ..config()
    };
    let count = |config: &TrainConfig| {
        train(&skill(), &front, demo, config, TrainOptions::default()).unwrap().kernels[0].transitions
    };
    let without = count(&TrainConfig { skip_still: false, ..short.clone() });
    let with = count(&TrainConfig { skip_still: false, from_start: true, ..short.clone() });
    // Gaps 3 and 4 over 12 frames: 9 + 8 transitions; from the first frame to frames 5..=11: 7.
    assert_eq!((without, with), (17, 24));
    let mut tracked = TrainConfig { from_start: true, ..short };
    tracked.objective.reward_form = vgs_learn::objective::RewardForm::Tracked;
    assert!(train(&skill(), &front, demo, &tracked, TrainOptions::default()).is_err());
}

/// A model trained on standardised patches infers on standardised patches after loading.
#[test]
fn a_loaded_model_keeps_its_patch_standardisation() {
    let (video, _) = demo();
    let front = FrontEndConfig::default();
    assert!(front.patch.standardise, "the default since session 9");
    let demo = demo_for(&front, &skill());
    let config = TrainConfig { iterations: 2, checkpoint_every: 0, snapshots: vec![], ..config() };
    let out = train(&skill(), &front, &demo, &config, TrainOptions::default()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("standardised");
    out.model.save(&path).unwrap();
    let mut loaded = vgs_learn::infer::Inference::load(&path, &Device::Cpu).unwrap();
    assert!(loaded.front_end().patch.standardise);
    // Its answer on a frame is the one for the demo's standardised patches, not the plain ones
    // (the video's first frame seen first, as by the demo's front end: a masking front end
    // would fit its colours there).
    loaded.infer(&video.images[0]).unwrap();
    let image = &video.images[6];
    let answer = loaded.infer(image).unwrap();
    let standardised = loaded.infer_prepared(&demo.frames[6]).unwrap();
    assert_eq!(answer[0].confidence, standardised[0].confidence);
    let mut plain_config = FrontEndConfig::default();
    plain_config.patch.standardise = false;
    let plain = FrontEnd::new(&plain_config, &skill()).unwrap().frame(image).unwrap();
    assert_ne!(loaded.infer_prepared(&plain).unwrap()[0].confidence, answer[0].confidence);
}

#[test]
fn progress_reports_diagnostics_and_eta() {
    let (video, demo) = demo();
    let truth = |f: usize, k: usize, p: &[vgs_geometry::Point2<f64>]| video.correct(f, k, p);
    let mut last = None;
    let mut record = |p: &vgs_learn::train::Progress<'_>| {
        assert!(p.log.objective.is_finite() && p.eta_s >= 0.0);
        last = p.diagnosis.cloned();
        true
    };
    let config = TrainConfig { iterations: 2, checkpoint_every: 0, snapshots: vec![], diagnose_stride: 3, ..config() };
    let out = train(
        &skill(),
        &FrontEndConfig::default(),
        demo,
        &config,
        TrainOptions { truth: Some(&truth), progress: Some(&mut record), ..Default::default() },
    )
    .unwrap();
    let d = last.unwrap();
    assert_eq!(d.frames, 4);
    assert!((0.0..=100.0).contains(&d.acc));
    assert!(out.kernels[0].beta > 0.0);
    assert!(out.model.meta.metrics.is_array());
}

#[test]
fn inference_outputs_and_model_files() {
    let (video, demo) = demo();
    let config = TrainConfig { iterations: 1, checkpoint_every: 0, snapshots: vec![], ..config() };
    let out = train(&skill(), &FrontEndConfig::default(), demo, &config, TrainOptions::default()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    out.model.save(dir.path().join("sorting")).unwrap();
    let direct = infer(&out.model, &video.images[5]).unwrap();
    let mut inference = Inference::load(dir.path().join("sorting.json"), &Device::Cpu).unwrap();
    let loaded = inference.infer(&video.images[5]).unwrap();
    assert_eq!(direct, loaded);
    let o = &loaded[0];
    assert!(o.valid);
    assert_eq!((o.points.len(), o.error.len(), o.top.len()), (2, 2, 5));
    assert!(o.top.windows(2).all(|w| w[0].confidence >= w[1].confidence));
    assert_eq!(o.confidence, o.top[0].confidence);
    let e = [o.points[0][0] - o.points[1][0], o.points[0][1] - o.points[1][1]];
    assert!((e[0] - o.error[0]).abs() < 1e-9 && (e[1] - o.error[1]).abs() < 1e-9);
    // A frame without texture has no keypoint: invalid, not a crash.
    let blank = inference.infer(&RgbImage::new(320, 240)).unwrap();
    assert!(!blank[0].valid && blank[0].points.is_empty() && blank[0].top.is_empty());
    let tiny = inference.infer(&RgbImage::new(1, 1)).unwrap();
    assert!(!tiny[0].valid);
}

#[test]
fn demo_from_a_frame_directory() {
    let (video, _) = demo();
    let dir = tempfile::tempdir().unwrap();
    for (i, image) in video.images.iter().take(4).enumerate() {
        image.save(dir.path().join(format!("{i:06}.png"))).unwrap();
    }
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill()).unwrap();
    let demo = Demo::from_source(dir.path(), &Default::default(), &mut front, &mut |_| {}).unwrap();
    assert_eq!(demo.len(), 4);
    let f = &demo.frames[0][0];
    assert!(f.len() > 10 && f.points.len() <= 16);
    assert_eq!(f.patches.len(), f.points.len() * 3 * 32 * 32);
    assert_eq!(f.candidates.len(), 2 * f.len());
    assert!(Demo::from_source(dir.path().join("missing"), &Default::default(), &mut front, &mut |_| {}).is_err());
}

#[test]
fn a_demo_without_candidates_is_an_error() {
    let blank = vec![RgbImage::new(64, 48); 4];
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill()).unwrap();
    let demo = Demo::from_images(blank, &mut front, &mut |_| {}).unwrap();
    let err = train(&skill(), &FrontEndConfig::default(), &demo, &config(), TrainOptions::default()).unwrap_err();
    assert!(matches!(err, vgs_learn::error::LearnError::BadDemo(_)), "{err}");
}

/// The colour augmentation and the surface randomisation read patches back as colours, which
/// centred or standardised patches are not: training refuses the combination.
#[test]
fn centred_patches_refuse_colour_augmentation() {
    let (_, demo) = demo();
    for standardise in [false, true] {
        let mut front = FrontEndConfig::default();
        front.patch.centre = !standardise;
        front.patch.standardise = standardise;
        for surface in [false, true] {
            let mut config = config();
            config.augment.enabled = !surface;
            config.augment.surface = surface;
            let err = train(&skill(), &front, demo, &config, TrainOptions::default()).unwrap_err();
            assert!(matches!(err, vgs_learn::error::LearnError::InvalidConfig(_)), "{err}");
        }
    }
}

/// A skill learned on its own patch side refuses a front end that cuts another (the model
/// stores the front end, so inference would cut the wrong patches).
#[test]
fn a_skill_refuses_a_front_end_with_another_patch_size() {
    let (_, demo) = demo();
    let skill = Skill { patch_size: Some(48), ..skill() };
    let err = train(&skill, &FrontEndConfig::default(), demo, &config(), TrainOptions::default()).unwrap_err();
    assert!(err.to_string().contains("48-pixel patches"), "{err}");
}

//! `cargo bench -p vgs-learn`: a training step and inference per 640×480 frame at N = 60 and
//! N = 200 (p2p, default model), on a rendered Sorting demo; inference on the fused path (the
//! default) and on candle (`_candle`), and the parts of a frame: front end, network alone;
//! inference with an ensemble of four members at N = 60 (`_4_members`), and with four plain
//! plus four masked members, gated (`_4_plus_4_masked_members`, the built-in Insertion p2p).
#[path = "../tests/common/mod.rs"]
mod common;

use candle_core::Device;
use criterion::{criterion_group, criterion_main, Criterion};
use rand::SeedableRng;
use vgs_learn::adam::Adam;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig, KernelFrame};
use vgs_learn::infer::{new_skill_model, Inference};
use vgs_learn::objective::{frame_stats, objective};
use vgs_learn::skill::Skill;
use vgs_learn::surface::{randomise_surface, SurfaceColours, SurfaceTexture, SURFACE_SHARE};
use vgs_learn::train::TrainConfig;
use vgs_model::{CandidateBatch, FrameCandidates};
use vgs_sim::{Setting, Task};

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn skill(n: usize) -> Skill {
    let mut skill =
        Skill::builtin("sorting").unwrap_or_else(|| Skill::single("sorting", vgs_geometry::KernelKind::P2p));
    skill.kernels[0].max_points = n;
    skill
}

/// A 640×480 image of random 8×8 colour blocks (seeded): corners everywhere.
fn blocks() -> image::RgbImage {
    common::colour_blocks(640, 480)
}

fn benches(c: &mut Criterion) {
    let textured = blocks();
    let video = common::render(Task::Sorting, Setting::Default, 1, 80, 640, 480);
    let front = FrontEndConfig::default();
    let config = TrainConfig::default();
    // Surface randomisation (training only, off by default): the fit once per demo, the
    // replacement per training frame.
    let colours = SurfaceColours::fit(&video.images[0], SURFACE_SHARE);
    c.bench_function("surface_fit_640x480", |b| b.iter(|| SurfaceColours::fit(&video.images[0], SURFACE_SHARE)));
    {
        let mut fe = FrontEnd::new(&front, &skill(60)).unwrap();
        let frame = fe.frame(&video.images[40]).unwrap().remove(0);
        let texture = SurfaceTexture::draw(&mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
        let count = frame.points.len();
        c.bench_function(&format!("surface_randomise_frame_{count}_patches"), |b| {
            b.iter(|| {
                let mut patches = frame.patches.clone();
                randomise_surface(&mut patches, &frame.points, &front.patch, &colours, 0.12, &texture)
            })
        });
    }
    for n in [60usize, 200] {
        let skill = skill(n);
        let mut fe = FrontEnd::new(&front, &skill).unwrap();
        // Training frames: the rendered demo at N = 60, the textured image at N = 200.
        let images: Vec<image::RgbImage> =
            if n == 60 { video.images.iter().skip(40).take(8).cloned().collect() } else { vec![textured.clone(); 8] };
        let demo = Demo::from_images(images, &mut fe, &mut |_| {}).unwrap();
        let model = new_skill_model(&skill, &front, &config.model, serde_json::Value::Null, &Device::Cpu).unwrap();
        let frames: Vec<&KernelFrame> = demo.kernel_frames(0);
        let candidates = frames[0].len();
        let net = &model.nets[0][0];
        let mut adam = Adam::new(net.vars(), 1e-3).unwrap();
        c.bench_function(&format!("train_step_2_transitions_n{n}_{candidates}_candidates"), |b| {
            b.iter(|| {
                let subset = [frames[0], frames[2], frames[4], frames[6]];
                let stats = frame_stats(net, &subset, &config.objective).unwrap();
                let (j, _) = objective(&stats, &[(0, 1), (2, 3)], None, None, 2.0, &config.objective).unwrap();
                adam.step(&j.neg().unwrap().backward().unwrap(), 1.0).unwrap();
            })
        });
        let fused = net.fused().unwrap();
        let prepared = fe.frame(&textured).unwrap().remove(0);
        let (count, pairs) = (prepared.points.len(), prepared.len());
        c.bench_function(&format!("front_end_640x480_n{n}_{count}_points"), |b| {
            b.iter(|| fe.frame(&textured).unwrap())
        });
        c.bench_function(&format!("network_fused_n{n}_{pairs}_candidates"), |b| {
            b.iter(|| fused.score_frame(&prepared.patches, count, &prepared.candidates).unwrap())
        });
        let described = FrameCandidates { indices: &prepared.candidates, node_offset: 0, node_count: count };
        let batch = CandidateBatch::new(2, &[described], &Device::Cpu).unwrap();
        c.bench_function(&format!("network_candle_n{n}_{pairs}_candidates"), |b| {
            b.iter(|| net.score_frame(&prepared.patches, count, &batch).unwrap().scores.to_vec1::<f32>().unwrap())
        });
        let mut inference = Inference::new(model).unwrap();
        for (suffix, on) in [("", true), ("_candle", false)] {
            inference.set_fused(on).unwrap();
            if n == 60 {
                c.bench_function(&format!("infer_rendered_frame_640x480_n60{suffix}"), |b| {
                    b.iter(|| inference.infer(&video.images[60]).unwrap())
                });
            }
            c.bench_function(&format!("infer_textured_frame_640x480_n{n}_{count}_points{suffix}"), |b| {
                b.iter(|| inference.infer(&textured).unwrap())
            });
        }
        if n == 60 {
            // The same frame on the built-in Sorting's 48-pixel patches (`Skill::patch_size`).
            let mut wide = front.clone();
            wide.patch.size = vgs_learn::skill::SORTING_PATCH_SIZE;
            let model = new_skill_model(&skill, &wide, &config.model, serde_json::Value::Null, &Device::Cpu).unwrap();
            let mut wide_inference = Inference::new(model).unwrap();
            c.bench_function(&format!("infer_textured_frame_640x480_n60_{count}_points_patch48"), |b| {
                b.iter(|| wide_inference.infer(&textured).unwrap())
            });
            // The same frame with surface masking (`vgs_learn::mask`, off by default).
            let masking = FrontEndConfig { surface_mask: vgs_learn::mask::SurfaceMask::on(), ..front.clone() };
            let model =
                new_skill_model(&skill, &masking, &config.model, serde_json::Value::Null, &Device::Cpu).unwrap();
            let mut masked = Inference::new(model).unwrap();
            c.bench_function("infer_rendered_frame_640x480_n60_masked", |b| {
                b.iter(|| masked.infer(&video.images[60]).unwrap())
            });
            // An ensemble of four members (fused path): four networks on one front end.
            let mut ensemble = skill.clone();
            ensemble.kernels[0].members = 4;
            let model =
                new_skill_model(&ensemble, &front, &config.model, serde_json::Value::Null, &Device::Cpu).unwrap();
            let mut inference = Inference::new(model).unwrap();
            c.bench_function(&format!("infer_textured_frame_640x480_n60_{count}_points_4_members"), |b| {
                b.iter(|| inference.infer(&textured).unwrap())
            });
            // Four plain and four masked members, gated (the built-in Insertion p2p's since
            // session 14): eight networks, patches cropped twice.
            ensemble.kernels[0].masked_members = 4;
            let model =
                new_skill_model(&ensemble, &front, &config.model, serde_json::Value::Null, &Device::Cpu).unwrap();
            let mut inference = Inference::new(model).unwrap();
            c.bench_function(
                &format!("infer_textured_frame_640x480_n60_{count}_points_4_plus_4_masked_members"),
                |b| b.iter(|| inference.infer(&textured).unwrap()),
            );
            // The same on a table the demo did not show (the surface check, since session 17):
            // the demo's colours a green the frame lacks, so the masked half alone answers and
            // the detectors see the masked frame.
            let mut model =
                new_skill_model(&ensemble, &front, &config.model, serde_json::Value::Null, &Device::Cpu).unwrap();
            let green = vgs_learn::surface::SurfaceColours { centres: vec![[0.0, 1.0, 0.0]] };
            model.meta.demo = vgs_learn::infer::ModelDemo { surface: green }.to_json().unwrap();
            let mut inference = Inference::new(model).unwrap();
            inference.infer(&textured).unwrap();
            assert_eq!(inference.surface_is_new(), Some(true));
            c.bench_function(
                &format!("infer_textured_frame_640x480_n60_{count}_points_4_plus_4_masked_members_new_table"),
                |b| b.iter(|| inference.infer(&textured).unwrap()),
            );
        }
    }
}

criterion_group! {
    name = learn;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(4));
    targets = benches
}
criterion_main!(learn);

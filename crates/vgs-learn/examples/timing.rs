//! Where inference time goes on a textured 640×480 frame (front end, patch encoder, graph
//! network), for the candle path (training mode and inference mode) and the fused CPU path,
//! interleaved so that machine load affects all alike. Medians over the repetitions.
//!
//! `cargo run --release -p vgs-learn --example timing -- [N] [KIND] [REPS]` (defaults 60, p2p, 30).
#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Instant;

use vgs_geometry::KernelKind;
use vgs_learn::data::{FrontEnd, FrontEndConfig};
use vgs_learn::infer::new_skill_model;
use vgs_learn::skill::Skill;
use vgs_model::layers::Mode;
use vgs_model::{CandidateBatch, FrameCandidates, Tensor};
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    1e3 * v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(60);
    let kind: KernelKind = args.next().and_then(|s| s.parse().ok()).unwrap_or(KernelKind::P2p);
    let reps: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(30);
    let image = common::colour_blocks(640, 480);
    let mut skill = Skill::single("timing", kind);
    skill.kernels[0].max_points = n;
    let fc = FrontEndConfig::default();
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    let model =
        new_skill_model(&skill, &fc, &Default::default(), serde_json::Value::Null, &candle_core::Device::Cpu).unwrap();
    let net = &model.nets[0][0];
    let k = kind.spec().node_count();
    let fused = net.fused().unwrap();
    let mut t: [Vec<f64>; 8] = Default::default();
    let mut candidates = 0;
    let mut points = 0;
    for _ in 0..reps {
        let mut lap = Instant::now();
        let mut take = |slot: &mut Vec<f64>| {
            let now = Instant::now();
            slot.push((now - lap).as_secs_f64());
            lap = now;
        };
        let frame = front.frame(&image).unwrap().remove(0);
        take(&mut t[0]);
        (candidates, points) = (frame.len(), frame.points.len());
        let d = FrameCandidates { indices: &frame.candidates, node_offset: 0, node_count: points };
        let batch = CandidateBatch::new(k, &[d], &candle_core::Device::Cpu).unwrap();
        let e = net.encode_slice(&frame.patches, points).unwrap();
        let _: Vec<f32> = net.score(&e, &batch).unwrap().scores.to_vec1().unwrap();
        take(&mut t[1]);
        let s = fc.patch.size;
        let patches = Tensor::from_slice(&frame.patches, (points, 3, s, s), &candle_core::Device::Cpu).unwrap();
        let e = net.encoder().forward_mode(&patches, Mode::Inference).unwrap();
        take(&mut t[2]);
        let _: Vec<f32> = net.gnn().forward_mode(&e, &batch, Mode::Inference).unwrap().scores.to_vec1().unwrap();
        take(&mut t[3]);
        let rebuilt = net.fused().unwrap();
        take(&mut t[4]);
        let e = rebuilt.encode(&frame.patches, points).unwrap();
        take(&mut t[5]);
        let _ = fused.score(&e, points, &frame.candidates).unwrap();
        take(&mut t[6]);
        let _ = fused.score_frame(&frame.patches, points, &frame.candidates).unwrap();
        take(&mut t[7]);
    }
    let [front_end, train, enc, gnn, build, fenc, fgnn, ftotal] = t.map(median);
    println!("{kind}, N = {n}: {points} points, {candidates} candidates; medians of {reps} (ms)");
    println!("  front end                        {front_end:7.2}");
    println!("  candle, training mode            {train:7.2}");
    println!("  candle, inference mode: encoder  {enc:7.2}  graph network {gnn:7.2}  total {:7.2}", enc + gnn);
    println!("  fused: weight snapshot           {build:7.3}");
    println!("  fused: encoder                   {fenc:7.2}  graph network {fgnn:7.2}  total {ftotal:7.2}");
}

//! Where inference time goes at N = 60 on a textured 640×480 frame (front end, encoder, graph
//! network), both forward modes, interleaved so that machine load affects both alike.
use std::time::Instant;
use vgs_learn::data::{FrontEnd, FrontEndConfig};
use vgs_learn::infer::new_skill_model;
use vgs_learn::skill::Skill;
use vgs_model::{CandidateBatch, FrameCandidates};
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(60);
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    let colours: Vec<[u8; 3]> = (0..80 * 60)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            [(x & 255) as u8, (x >> 8) as u8, (x >> 16) as u8]
        })
        .collect();
    let image = image::RgbImage::from_fn(640, 480, |u, v| image::Rgb(colours[((v / 8) * 80 + u / 8) as usize]));
    let mut skill = Skill::builtin("sorting").unwrap();
    skill.kernels[0].max_points = n;
    let fc = FrontEndConfig::default();
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    let model =
        new_skill_model(&skill, &fc, &Default::default(), serde_json::Value::Null, &candle_core::Device::Cpu).unwrap();
    let net = &model.nets[0];
    let (mut t_front, mut t_train, mut t_fast) = (0.0, 0.0, 0.0);
    let reps = 30;
    for _ in 0..reps {
        let t0 = Instant::now();
        let frame = front.frame(&image).unwrap().remove(0);
        let t1 = Instant::now();
        let d = FrameCandidates { indices: &frame.candidates, node_offset: 0, node_count: frame.points.len() };
        let batch = CandidateBatch::new(2, &[d], &candle_core::Device::Cpu).unwrap();
        let e = net.encode_slice(&frame.patches, frame.points.len()).unwrap();
        let _: Vec<f32> = net.score(&e, &batch).unwrap().scores.to_vec1().unwrap();
        let t2 = Instant::now();
        let _: Vec<f32> =
            net.score_frame(&frame.patches, frame.points.len(), &batch).unwrap().scores.to_vec1().unwrap();
        let t3 = Instant::now();
        t_front += (t1 - t0).as_secs_f64();
        t_train += (t2 - t1).as_secs_f64();
        t_fast += (t3 - t2).as_secs_f64();
    }
    let ms = |t: f64| 1e3 * t / reps as f64;
    println!(
        "N={n}: front end {:.2} ms, network (train mode) {:.2} ms, network (inference mode) {:.2} ms",
        ms(t_front),
        ms(t_train),
        ms(t_fast)
    );
}

//! Times the stages of the keypoint detector on a cluttered 640×480 frame (development aid).
use std::time::Instant;
use vgs_vision::gray::{to_gray, Gradients};
use vgs_vision::keypoints::fast::detect_fast9;
use vgs_vision::keypoints::harris::HarrisResponse;

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let frame = common::cluttered_frame(640, 480, 2024);
    let gray = to_gray(&frame);
    let (mut scores, mut corners) = (Vec::new(), Vec::new());
    let mut gradients = Gradients::default();
    let runs = 200;
    let time = |label: &str, f: &mut dyn FnMut()| {
        let start = Instant::now();
        for _ in 0..runs {
            f();
        }
        println!("{label:>24}: {:8.1} µs", start.elapsed().as_secs_f64() * 1e6 / runs as f64);
    };
    time("luma", &mut || {
        std::hint::black_box(to_gray(&frame));
    });
    time("fast9 (no nms)", &mut || detect_fast9(&gray, 20, 8, false, &mut scores, &mut corners));
    let raw = corners.len();
    time("fast9 + 3x3 nms", &mut || detect_fast9(&gray, 20, 8, true, &mut scores, &mut corners));
    println!("candidates: {raw} raw, {} after 3x3", corners.len());
    time("sobel", &mut || gradients.compute_into(&gray));
    let harris = HarrisResponse::new(&gradients, 3, 1.0, 0.04);
    time("harris at candidates", &mut || {
        let total: f32 = corners.iter().filter_map(|c| harris.at(c.x as i64, c.y as i64)).sum();
        std::hint::black_box(total);
    });
    let mut lines = vgs_vision::LineDetector::new(Default::default()).unwrap();
    time("lines", &mut || {
        std::hint::black_box(lines.detect_gray(&gray));
    });
}

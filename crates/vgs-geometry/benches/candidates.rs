//! Candidate enumeration speed: all C(200, 2) = 19,900 p2p pairs, the p2l triples of 60
//! points and the 60 × 30 p2l keypoint–segment pairs, streamed in chunks.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Point2;
use vgs_geometry::candidates::{enumerate_point_candidates, enumerate_point_line_candidates, CandidateConfig};
use vgs_geometry::KernelKind;

/// `n` points on a jittered grid (no two closer than the duplicate filter's 5 px).
fn points(n: usize) -> Vec<Point2<f64>> {
    (0..n).map(|i| Point2::new(20.0 + 23.0 * (i % 25) as f64 + (i % 7) as f64, 15.0 + 29.0 * (i / 25) as f64)).collect()
}

fn enumerate(c: &mut Criterion) {
    let config = CandidateConfig { max_candidates: 2_000_000, ..CandidateConfig::default() };
    for (kind, n) in [(KernelKind::P2p, 200), (KernelKind::P2p, 60), (KernelKind::P2l, 60)] {
        let pts = points(n);
        c.bench_function(&format!("enumerate_{kind}_n{n}"), |b| {
            b.iter(|| {
                let mut count = 0;
                for chunk in enumerate_point_candidates(kind, black_box(&pts), &config).unwrap() {
                    count += chunk.len();
                }
                count
            })
        });
    }
    let keypoints = points(60);
    let segments: Vec<[Point2<f64>; 2]> = (0..30)
        .map(|i| [Point2::new(3.0 + 21.0 * i as f64, 7.0), Point2::new(13.0 + 21.0 * i as f64, 470.0)])
        .collect();
    c.bench_function("enumerate_p2l_keypoints60_segments30", |b| {
        b.iter(|| {
            let mut count = 0;
            for chunk in enumerate_point_line_candidates(black_box(&keypoints), &segments, &config).unwrap() {
                count += chunk.len();
            }
            count
        })
    });
}

criterion_group!(benches, enumerate);
criterion_main!(benches);

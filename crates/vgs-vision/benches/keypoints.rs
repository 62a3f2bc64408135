//! Per-frame costs on a 640×480 cluttered frame, one core.
//!
//! Budget (DESIGN/issue): keypoints + patches ≤ 5 ms per frame at N = 60.
//! `imageproc/*` rows are the alternatives measured before choosing our own FAST + Harris.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::Duration;
use vgs_vision::descriptors::{compute_sift, OrbConfig, OrbExtractor, SiftConfig};
use vgs_vision::gray::to_gray;
use vgs_vision::klt::{track_points, KltConfig, Pyramid};
use vgs_vision::{
    DetectorConfig, EllipseConfig, EllipseDetector, KeypointDetector, LineConfig, LineDetector, PatchConfig,
    PatchExtractor,
};

#[path = "../tests/common/mod.rs"]
mod common;

fn keypoints_and_patches(c: &mut Criterion) {
    let frame = common::cluttered_frame(640, 480, 2024);
    let extractor = PatchExtractor::new(PatchConfig::default()).unwrap();
    let mut group = c.benchmark_group("keypoints+patches 640x480");
    for n in [60usize, 200] {
        let config = DetectorConfig { max_keypoints: n, ..DetectorConfig::default() };
        let mut detector = KeypointDetector::new(config).unwrap();
        let mut batch = Default::default();
        group.bench_with_input(BenchmarkId::new("N", n), &n, |b, _| {
            b.iter(|| {
                let keypoints = detector.detect(black_box(&frame));
                extractor.extract_into(&frame, &keypoints, &mut batch);
                black_box(batch.data.len())
            })
        });
    }
    group.finish();

    let gray = to_gray(&frame);
    let mut group = c.benchmark_group("parts 640x480");
    group.bench_function("luma", |b| b.iter(|| to_gray(black_box(&frame))));
    let mut detector = KeypointDetector::new(DetectorConfig::default()).unwrap();
    group.bench_function("detect N=60 (from luma)", |b| b.iter(|| detector.detect_gray(black_box(&gray))));
    let mut colour = KeypointDetector::new(DetectorConfig { colour: true, ..DetectorConfig::default() }).unwrap();
    group.bench_function("detect N=60 on colour (luma + opponent channels, from RGB)", |b| {
        b.iter(|| colour.detect(black_box(&frame)))
    });
    let keypoints = detector.detect_gray(&gray);
    let mut batch = Default::default();
    group.bench_function("patches N=60", |b| {
        b.iter(|| extractor.extract_into(black_box(&frame), &keypoints, &mut batch))
    });
    let centred = PatchExtractor::new(PatchConfig { centre: true, ..PatchConfig::default() }).unwrap();
    group.bench_function("patches N=60, centred", |b| {
        b.iter(|| centred.extract_into(black_box(&frame), &keypoints, &mut batch))
    });
    let standardised = PatchExtractor::new(PatchConfig { standardise: true, ..PatchConfig::default() }).unwrap();
    group.bench_function("patches N=60, standardised", |b| {
        b.iter(|| standardised.extract_into(black_box(&frame), &keypoints, &mut batch))
    });
    group.bench_function("imageproc/corners_fast9 t=20", |b| {
        b.iter(|| imageproc::corners::corners_fast9(black_box(&gray), 20))
    });
    group.bench_function("imageproc/oriented_fast N=60", |b| {
        b.iter(|| imageproc::corners::oriented_fast(black_box(&gray), Some(20), 60, 8, Some(0)))
    });
    group.finish();
}

fn baselines_and_lines(c: &mut Criterion) {
    let frame = common::cluttered_frame(640, 480, 2024);
    let gray = to_gray(&frame);
    let keypoints = KeypointDetector::new(DetectorConfig::default()).unwrap().detect_gray(&gray);
    let mut group = c.benchmark_group("other 640x480");
    let mut lines = LineDetector::new(LineConfig::default()).unwrap();
    group.bench_function("lines L=40", |b| b.iter(|| lines.detect_gray(black_box(&gray))));
    let mut long = LineDetector::new(LineConfig { min_length: 20.0, ..LineConfig::default() }).unwrap();
    group.bench_function("lines L=40, min 20 px (before session 5)", |b| b.iter(|| long.detect_gray(black_box(&gray))));
    let mut ellipses = EllipseDetector::new(EllipseConfig::default()).unwrap();
    group.bench_function("ellipses E=8", |b| b.iter(|| ellipses.detect_gray(black_box(&gray))));
    let orb = OrbExtractor::new(OrbConfig::default()).unwrap();
    group.bench_function("steered BRIEF N=60", |b| b.iter(|| orb.compute(black_box(&gray), &keypoints)));
    group.bench_function("SIFT-like N=60", |b| {
        b.iter(|| compute_sift(black_box(&gray), &keypoints, &SiftConfig::default()))
    });
    let texture = common::SmoothTexture::new(1);
    let next = to_gray(&texture.render(640, 480, (3.3, -2.1)));
    let first = to_gray(&texture.render(640, 480, (0.0, 0.0)));
    let points: Vec<(f32, f32)> = (0..20).map(|i| (40.0 + 28.0 * i as f32, 240.0)).collect();
    let config = KltConfig::default();
    group.bench_function("KLT 20 points (incl. pyramids)", |b| {
        b.iter(|| {
            let (a, b2) = (Pyramid::new(&first, 3), Pyramid::new(&next, 3));
            track_points(&a, &b2, black_box(&points), &config)
        })
    });
    let (first_rgb, next_rgb) = (texture.render(640, 480, (0.0, 0.0)), texture.render(640, 480, (3.3, -2.1)));
    group.bench_function("KLT 20 points on colour (incl. pyramids from RGB)", |b| {
        b.iter(|| {
            let (a, b2) = (Pyramid::colour(&first_rgb, 3), Pyramid::colour(&next_rgb, 3));
            track_points(&a, &b2, black_box(&points), &config)
        })
    });
    let (a, b2) = (Pyramid::new(&first, 3), Pyramid::new(&next, 3));
    group.bench_function("KLT 20 points (pyramids built)", |b| {
        b.iter(|| track_points(&a, &b2, black_box(&points), &config))
    });
    let (a, b2) = (Pyramid::colour(&first_rgb, 3), Pyramid::colour(&next_rgb, 3));
    group.bench_function("KLT 20 points on colour (pyramids built)", |b| {
        b.iter(|| track_points(&a, &b2, black_box(&points), &config))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(40)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = keypoints_and_patches, baselines_and_lines
}
criterion_main!(benches);

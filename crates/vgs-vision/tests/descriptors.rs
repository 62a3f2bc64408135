mod common;

use image::{GrayImage, RgbImage};
use vgs_vision::descriptors::{compute_sift, OrbConfig, OrbExtractor, SiftConfig};
use vgs_vision::gray::to_gray;
use vgs_vision::Keypoint;

fn keypoint(x: f32, y: f32) -> Keypoint {
    Keypoint { x, y, score: 1.0 }
}

/// `image` moved by whole pixels (dx, dy): new(x, y) = old(x − dx, y − dy).
fn shifted(image: &GrayImage, dx: i64, dy: i64) -> GrayImage {
    GrayImage::from_fn(image.width(), image.height(), |x, y| {
        let (sx, sy) = (x as i64 - dx, y as i64 - dy);
        let sx = sx.clamp(0, image.width() as i64 - 1) as u32;
        let sy = sy.clamp(0, image.height() as i64 - 1) as u32;
        *image.get_pixel(sx, sy)
    })
}

fn scene(seed: u64) -> GrayImage {
    to_gray(&common::cluttered_frame(320, 240, seed))
}

#[test]
fn brief_of_a_shifted_patch_is_identical_and_differs_for_other_content() {
    let gray = scene(21);
    let moved = shifted(&gray, 7, -4);
    let extractor = OrbExtractor::new(OrbConfig::default()).unwrap();
    let points = [keypoint(100.5, 100.5), keypoint(200.3, 120.8), keypoint(160.0, 90.0)];
    let moved_points: Vec<Keypoint> = points.iter().map(|k| keypoint(k.x + 7.0, k.y - 4.0)).collect();
    let original = extractor.compute(&gray, &points);
    let after = extractor.compute(&moved, &moved_points);
    for (a, b) in original.iter().zip(&after) {
        assert_eq!(a.hamming(b), 0);
    }
    // Different content: another scene, and another place in the same scene.
    let other = extractor.compute(&scene(99), &points);
    for (a, b) in original.iter().zip(&other) {
        assert!(a.hamming(b) > 60, "hamming {} between unrelated patches", a.hamming(b));
    }
    let elsewhere = original[0].hamming(&original[1]);
    assert!(elsewhere > 60, "{elsewhere}");
}

#[test]
fn brief_pattern_is_seeded_and_steering_follows_rotation() {
    let a = OrbExtractor::new(OrbConfig::default()).unwrap();
    let b = OrbExtractor::new(OrbConfig::default()).unwrap();
    let c = OrbExtractor::new(OrbConfig { seed: 1, ..OrbConfig::default() }).unwrap();
    assert_eq!(a.pattern(), b.pattern());
    assert_ne!(a.pattern(), c.pattern());
    assert_eq!(a.pattern().len(), 256);
    let limit = 15.0 - 2.0;
    assert!(a.pattern().iter().flatten().all(|&(x, y)| x.hypot(y) <= limit));
    // Rotating the image by 90° rotates the orientation by 90° and keeps the descriptor close.
    let gray = scene(5);
    let rotated = GrayImage::from_fn(gray.height(), gray.width(), |x, y| *gray.get_pixel(y, gray.height() - 1 - x));
    let k = keypoint(150.5, 110.5);
    // Pixel (px, py) moves to (H − 1 − py, px).
    let k_rotated = keypoint(gray.height() as f32 - 110.5, 150.5);
    let angle = a.orientation(&gray, &k);
    let angle_rotated = a.orientation(&rotated, &k_rotated);
    let turn = (angle_rotated - angle).rem_euclid(2.0 * std::f32::consts::PI).to_degrees();
    assert!((turn - 90.0).abs() < 1.0, "turned by {turn}°");
    let d = a.compute(&gray, &[k])[0].hamming(&a.compute(&rotated, &[k_rotated])[0]);
    assert!(d < 40, "steered hamming after 90° rotation: {d}");
    let unsteered = OrbExtractor::new(OrbConfig { steered: false, ..OrbConfig::default() }).unwrap();
    let d_unsteered = unsteered.compute(&gray, &[k])[0].hamming(&unsteered.compute(&rotated, &[k_rotated])[0]);
    assert!(d_unsteered > d, "unsteered {d_unsteered} vs steered {d}");
}

#[test]
fn descriptors_near_the_border_do_not_panic() {
    let gray = scene(3);
    let extractor = OrbExtractor::new(OrbConfig::default()).unwrap();
    let points = [keypoint(0.0, 0.0), keypoint(319.9, 239.9), keypoint(-50.0, 1e9), keypoint(f32::NAN, 1.0)];
    assert_eq!(extractor.compute(&gray, &points).len(), 4);
    let sift = compute_sift(&gray, &points, &SiftConfig::default()).unwrap();
    assert_eq!(sift.len(), 4);
    let empty = GrayImage::new(0, 0);
    assert_eq!(extractor.compute(&empty, &points)[0].0, [0; 32]);
    assert_eq!(compute_sift(&empty, &points, &SiftConfig::default()).unwrap().len(), 4);
    let tiny = GrayImage::new(1, 1);
    assert_eq!(extractor.compute(&tiny, &points[..1]).len(), 1);
    assert_eq!(compute_sift(&tiny, &points[..1], &SiftConfig::default()).unwrap()[0].0, [0.0; 128]);
}

#[test]
fn sift_is_unit_length_clipped_shift_invariant_and_discriminative() {
    let gray = scene(8);
    let moved = shifted(&gray, -5, 9);
    let points = [keypoint(100.5, 100.5), keypoint(200.3, 120.8)];
    let moved_points: Vec<Keypoint> = points.iter().map(|k| keypoint(k.x - 5.0, k.y + 9.0)).collect();
    let config = SiftConfig::default();
    let original = compute_sift(&gray, &points, &config).unwrap();
    let after = compute_sift(&moved, &moved_points, &config).unwrap();
    for (a, b) in original.iter().zip(&after) {
        let norm: f32 = a.0.iter().map(|v| v * v).sum::<f32>().sqrt();
        assert!((norm - 1.0).abs() < 1e-4);
        assert!(a.0.iter().all(|&v| v >= 0.0));
        assert!(a.l2(b) < 1e-4, "shifted patch: {}", a.l2(b));
    }
    let other = compute_sift(&scene(77), &points, &config).unwrap();
    for (a, b) in original.iter().zip(&other) {
        assert!(a.l2(b) > 0.5, "unrelated patches too close: {}", a.l2(b));
    }
    // Rotation invariance: 90° rotation keeps the descriptor close.
    let rotated = GrayImage::from_fn(gray.height(), gray.width(), |x, y| *gray.get_pixel(y, gray.height() - 1 - x));
    let k = keypoint(150.5, 110.5);
    let k_rotated = keypoint(gray.height() as f32 - 110.5, 150.5);
    let a = compute_sift(&gray, &[k], &config).unwrap()[0];
    let b = compute_sift(&rotated, &[k_rotated], &config).unwrap()[0];
    assert!(a.l2(&b) < 0.35, "rotated: {}", a.l2(&b));
}

#[test]
fn distances_are_hamming_and_euclidean() {
    use vgs_vision::descriptors::{hamming_distance, l2_distance, BinaryDescriptor, SiftDescriptor};
    let zero = BinaryDescriptor([0; 32]);
    let mut some = [0u8; 32];
    some[0] = 0b1011;
    some[31] = 0x80;
    let some = BinaryDescriptor(some);
    assert_eq!(hamming_distance(&zero, &some), 4);
    assert!(some.bit(0) && !some.bit(2) && some.bit(255) && !some.bit(256));
    assert_eq!(some.to_signs()[0], 1.0);
    assert_eq!(some.to_signs()[2], -1.0);
    let mut a = [0.0; 128];
    a[0] = 1.0;
    let mut b = [0.0; 128];
    b[1] = 1.0;
    assert!((l2_distance(&SiftDescriptor(a), &SiftDescriptor(b)) - 2f32.sqrt()).abs() < 1e-6);
    let _ = RgbImage::new(1, 1);
}

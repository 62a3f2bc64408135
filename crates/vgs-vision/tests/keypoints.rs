mod common;

use image::{Rgb, RgbImage};
use vgs_vision::keypoints::{sort_strongest_first, DetectorConfig, KeypointDetector};
use vgs_vision::Keypoint;

fn white_rectangle() -> (RgbImage, [(f32, f32); 4]) {
    // Pixels x ∈ [100, 300), y ∈ [80, 220): corners at pixel edges in continuous coordinates.
    let image = RgbImage::from_fn(400, 300, |x, y| {
        let inside = (100..300).contains(&x) && (80..220).contains(&y);
        if inside {
            Rgb([255, 255, 255])
        } else {
            Rgb([0, 0, 0])
        }
    });
    (image, [(100.0, 80.0), (300.0, 80.0), (100.0, 220.0), (300.0, 220.0)])
}

#[test]
fn finds_the_four_corners_of_a_white_rectangle_within_1_5_px() {
    let (image, corners) = white_rectangle();
    for subpixel in [true, false] {
        let config = DetectorConfig { subpixel, ..DetectorConfig::default() };
        let keypoints = KeypointDetector::new(config).unwrap().detect(&image);
        assert_eq!(keypoints.len(), 4, "subpixel {subpixel}: {keypoints:?}");
        for (cx, cy) in corners {
            let nearest = keypoints.iter().map(|k| (k.x - cx).hypot(k.y - cy)).fold(f32::INFINITY, f32::min);
            assert!(nearest <= 1.5, "corner ({cx}, {cy}): nearest keypoint {nearest} px");
        }
    }
}

/// A label-grey square on wood of the same luma (Sorting's block face against the table: luma
/// 107 against 108), so only its hue differs. Corners at pixel edges, as `white_rectangle`.
fn same_luma_square() -> (RgbImage, [(f32, f32); 4]) {
    let image = RgbImage::from_fn(160, 120, |x, y| match (40..110).contains(&x) && (30..90).contains(&y) {
        true => Rgb([112, 104, 108]),
        false => Rgb([142, 100, 60]),
    });
    (image, [(40.0, 30.0), (110.0, 30.0), (40.0, 90.0), (110.0, 90.0)])
}

#[test]
fn the_colour_detector_finds_corners_that_luma_cannot_see() {
    let (image, corners) = same_luma_square();
    let luma = KeypointDetector::new(DetectorConfig::default()).unwrap().detect(&image);
    assert!(luma.is_empty(), "luma detector fired: {luma:?}");
    let config = DetectorConfig { colour: true, ..DetectorConfig::default() };
    let mut detector = KeypointDetector::new(config).unwrap();
    let colour = detector.detect(&image);
    assert_eq!(colour.len(), 4, "{colour:?}");
    for (cx, cy) in corners {
        let nearest = colour.iter().map(|k| (k.x - cx).hypot(k.y - cy)).fold(f32::INFINITY, f32::min);
        assert!(nearest <= 1.5, "corner ({cx}, {cy}): nearest keypoint {nearest} px");
    }
    // A grey image has no colour: detect_gray is the luma detector whatever the setting.
    let gray = vgs_vision::gray::to_gray(&image);
    assert!(detector.detect_gray(&gray).is_empty());
}

#[test]
fn the_colour_detector_keeps_luma_corners_and_is_deterministic() {
    let (image, corners) = white_rectangle();
    let config = DetectorConfig { colour: true, ..DetectorConfig::default() };
    let keypoints = KeypointDetector::new(config.clone()).unwrap().detect(&image);
    assert_eq!(keypoints.len(), 4, "{keypoints:?}");
    for (cx, cy) in corners {
        let nearest = keypoints.iter().map(|k| (k.x - cx).hypot(k.y - cy)).fold(f32::INFINITY, f32::min);
        assert!(nearest <= 1.5, "corner ({cx}, {cy}): nearest keypoint {nearest} px");
    }
    let cluttered = common::cluttered_frame(640, 480, 11);
    let mut detector = KeypointDetector::new(config).unwrap();
    let first = detector.detect(&cluttered);
    assert_eq!(first.len(), 60);
    assert!(first.windows(2).all(|w| w[0].score >= w[1].score));
    assert_eq!(first, detector.detect(&cluttered));
}

#[test]
fn nms_leaves_no_two_keypoints_closer_than_the_radius() {
    let image = common::cluttered_frame(640, 480, 7);
    for radius in [4.0f32, 8.0, 15.0] {
        let config = DetectorConfig { nms_radius: radius, max_keypoints: 200, ..DetectorConfig::default() };
        let keypoints = KeypointDetector::new(config).unwrap().detect(&image);
        assert!(keypoints.len() >= 100, "radius {radius}: only {}", keypoints.len());
        for (i, a) in keypoints.iter().enumerate() {
            for b in &keypoints[i + 1..] {
                assert!(a.distance_to(b) >= radius, "{a:?} and {b:?} closer than {radius}");
            }
        }
    }
}

#[test]
fn keeps_the_top_n_strongest_first_and_is_deterministic() {
    let image = common::cluttered_frame(640, 480, 11);
    let mut detector = KeypointDetector::new(DetectorConfig::default()).unwrap();
    let first = detector.detect(&image);
    assert_eq!(first.len(), 60);
    assert!(first.windows(2).all(|w| w[0].score >= w[1].score));
    // Same input → identical output, with a fresh detector and with the reused one.
    let again = detector.detect(&image);
    let fresh = KeypointDetector::new(DetectorConfig::default()).unwrap().detect(&image);
    assert_eq!(first, again);
    assert_eq!(first, fresh);
    // Top-N is a prefix: the first 60 of a top-200 run are exactly the top 60.
    let config = DetectorConfig { max_keypoints: 200, ..DetectorConfig::default() };
    let many = KeypointDetector::new(config).unwrap().detect(&image);
    assert_eq!(many.len(), 200);
    assert_eq!(&many[..60], &first[..]);
}

#[test]
fn ties_are_broken_by_position() {
    let mut keypoints = vec![
        Keypoint { x: 5.0, y: 2.0, score: 1.0 },
        Keypoint { x: 1.0, y: 2.0, score: 1.0 },
        Keypoint { x: 9.0, y: 1.0, score: 1.0 },
        Keypoint { x: 0.0, y: 0.0, score: 2.0 },
    ];
    sort_strongest_first(&mut keypoints);
    let order: Vec<(f32, f32)> = keypoints.iter().map(|k| (k.x, k.y)).collect();
    assert_eq!(order, vec![(0.0, 0.0), (9.0, 1.0), (1.0, 2.0), (5.0, 2.0)]);
}

#[test]
fn keypoints_keep_the_border_and_flat_images_give_none() {
    let image = common::cluttered_frame(320, 240, 3);
    let config = DetectorConfig { max_keypoints: 500, nms_radius: 2.0, ..DetectorConfig::default() };
    let keypoints = KeypointDetector::new(config).unwrap().detect(&image);
    assert!(!keypoints.is_empty());
    for k in &keypoints {
        assert!(k.x >= 8.0 - 2.5 && k.y >= 8.0 - 2.5 && k.x <= 320.0 - 8.0 + 2.5 && k.y <= 240.0 - 8.0 + 2.5, "{k:?}");
    }
    let flat = RgbImage::from_pixel(320, 240, Rgb([90, 90, 90]));
    assert!(KeypointDetector::new(DetectorConfig::default()).unwrap().detect(&flat).is_empty());
    let tiny = RgbImage::from_pixel(5, 5, Rgb([9, 9, 9]));
    assert!(KeypointDetector::new(DetectorConfig::default()).unwrap().detect(&tiny).is_empty());
}

#[test]
fn invalid_configuration_is_an_error() {
    let config = DetectorConfig { nms_radius: f32::NAN, ..DetectorConfig::default() };
    assert!(KeypointDetector::new(config).is_err());
}

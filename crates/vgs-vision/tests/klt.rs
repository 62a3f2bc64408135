mod common;

use common::SmoothTexture;
use image::{Rgb, RgbImage};
use vgs_vision::gray::to_gray;
use vgs_vision::klt::{track_points, KltConfig, KltTracker, LossReason, Pyramid, TrackStatus};

fn grid_points() -> Vec<(f32, f32)> {
    let mut points = Vec::new();
    for i in 0..5 {
        for j in 0..4 {
            points.push((60.0 + 50.0 * i as f32 + 0.3, 50.0 + 45.0 * j as f32 + 0.6));
        }
    }
    points
}

#[test]
fn tracks_a_translated_texture_by_3_3_and_minus_2_1_within_0_1_px() {
    let texture = SmoothTexture::new(42);
    let first = texture.render(320, 240, (0.0, 0.0));
    let second = texture.render(320, 240, (3.3, -2.1));
    let points = grid_points();
    let mut tracker = KltTracker::new(KltConfig::default(), &first, &points).unwrap();
    let tracked = tracker.track(&second).unwrap();
    for (start, result) in points.iter().zip(tracked) {
        assert_eq!(result.status, TrackStatus::Tracked, "{start:?}");
        let error = (result.x - start.0 - 3.3).hypot(result.y - start.1 + 2.1);
        assert!(error < 0.1, "{start:?} → ({}, {}): error {error}", result.x, result.y);
        assert!(result.residual < 0.02);
    }
}

#[test]
fn large_motion_needs_the_pyramid() {
    let texture = SmoothTexture::new(43);
    let first = to_gray(&texture.render(320, 240, (0.0, 0.0)));
    let second = to_gray(&texture.render(320, 240, (9.0, 6.5)));
    let points = grid_points();
    let config = KltConfig::default();
    let (a, b) = (Pyramid::new(&first, 3), Pyramid::new(&second, 3));
    let tracked = track_points(&a, &b, &points, &config);
    let good = points
        .iter()
        .zip(&tracked)
        .filter(|(p, t)| t.is_tracked() && (t.x - p.0 - 9.0).hypot(t.y - p.1 - 6.5) < 0.1)
        .count();
    assert!(good >= points.len() - 1, "only {good} of {} tracked", points.len());
}

#[test]
fn points_are_lost_when_they_leave_the_image_or_lack_texture() {
    // A textured band on the left, flat grey on the right.
    let texture = SmoothTexture::new(44);
    let make = |dx: f32| {
        let textured = texture.render(320, 240, (dx, 0.0));
        RgbImage::from_fn(320, 240, |x, y| if x < 200 { *textured.get_pixel(x, y) } else { Rgb([128; 3]) })
    };
    let first = make(0.0);
    let points = [(100.0, 100.0), (260.0, 120.0), (-5.0, 10.0)];
    let mut tracker = KltTracker::new(KltConfig::default(), &first, &points).unwrap();
    let tracked = tracker.track(&make(1.5)).unwrap().to_vec();
    assert!(tracked[0].is_tracked());
    assert_eq!(tracked[1].status, TrackStatus::Lost(LossReason::Untextured));
    assert_eq!(tracked[2].status, TrackStatus::Lost(LossReason::LeftImage));
    // The texture slides out of the image to the left: the point follows it and is lost.
    let texture_left = SmoothTexture::new(45);
    let first = texture_left.render(160, 120, (0.0, 0.0));
    let mut tracker = KltTracker::new(KltConfig::default(), &first, &[(6.0, 60.0)]).unwrap();
    let mut reason = None;
    for step in 1..=10 {
        let frame = texture_left.render(160, 120, (-2.0 * step as f32, 0.0));
        let point = tracker.track(&frame).unwrap()[0];
        if let TrackStatus::Lost(why) = point.status {
            reason = Some(why);
            break;
        }
    }
    assert_eq!(reason, Some(LossReason::LeftImage));
    // Once lost, a point stays lost even if the content comes back.
    let point = tracker.track(&first).unwrap()[0];
    assert!(!point.is_tracked());
}

#[test]
fn appearance_change_is_a_loss_and_wrong_frame_size_an_error() {
    let texture = SmoothTexture::new(46);
    let first = texture.render(160, 120, (0.0, 0.0));
    let mut replaced = SmoothTexture::new(999).render(160, 120, (0.0, 0.0));
    // Same structure everywhere but a different texture in the middle.
    for y in 40..80 {
        for x in 60..100 {
            let p = replaced.get_pixel(x, y).0;
            replaced.put_pixel(x, y, Rgb([255 - p[0], 255 - p[1], 255 - p[2]]));
        }
    }
    let mut tracker = KltTracker::new(KltConfig::default(), &first, &[(80.0, 60.0)]).unwrap();
    let point = tracker.track(&replaced).unwrap()[0];
    assert!(!point.is_tracked(), "{point:?}");
    assert!(tracker.track(&RgbImage::new(10, 10)).is_err());
    // Degenerate frames do not panic: every point is simply outside.
    let mut empty = KltTracker::new(KltConfig::default(), &RgbImage::new(0, 0), &[(0.0, 0.0)]).unwrap();
    assert!(!empty.track(&RgbImage::new(0, 0)).unwrap()[0].is_tracked());
    assert!(KltTracker::new(KltConfig { levels: 0, ..KltConfig::default() }, &first, &[]).is_err());
}

/// A smooth texture whose colours vary only along a direction of constant luma (BT.601:
/// 77·1 − 150·0.3 − 29·1.1 ≈ 0), shifted by `offset`.
fn same_luma_texture(texture: &SmoothTexture, offset: (f32, f32)) -> RgbImage {
    RgbImage::from_fn(320, 240, |x, y| {
        let signal = texture.at(x as f32 + 0.5 - offset.0, y as f32 + 0.5 - offset.1)[0] / 255.0 - 0.5;
        let channel = |direction: f32| (128.0 + 250.0 * signal * direction).round().clamp(0.0, 255.0) as u8;
        Rgb([channel(1.0), channel(-0.3), channel(-1.1)])
    })
}

#[test]
fn colour_pyramids_follow_texture_that_luma_cannot_see() {
    let texture = SmoothTexture::new(44);
    let (first, second) = (same_luma_texture(&texture, (0.0, 0.0)), same_luma_texture(&texture, (2.4, 1.3)));
    let points = grid_points();
    let config = KltConfig::default();
    let grey = track_points(&Pyramid::new(&to_gray(&first), 3), &Pyramid::new(&to_gray(&second), 3), &points, &config);
    assert!(grey.iter().all(|t| t.status == TrackStatus::Lost(LossReason::Untextured)), "{grey:?}");
    let (a, b) = (Pyramid::colour(&first, 3), Pyramid::colour(&second, 3));
    assert_eq!((a.channel_count(), a.level_count()), (3, 3));
    for (start, result) in points.iter().zip(track_points(&a, &b, &points, &config)) {
        assert!(result.is_tracked(), "{start:?}: {result:?}");
        let error = (result.x - start.0 - 2.4).hypot(result.y - start.1 - 1.3);
        assert!(error < 0.1, "{start:?} → ({}, {}): error {error}", result.x, result.y);
    }
    // One channel is the grey pyramid exactly.
    let gray = to_gray(&texture.render(320, 240, (0.0, 0.0)));
    let moved = to_gray(&texture.render(320, 240, (1.5, -0.5)));
    let one =
        track_points(&Pyramid::from_channels(&[&gray], 3), &Pyramid::from_channels(&[&moved], 3), &points, &config);
    assert_eq!(one, track_points(&Pyramid::new(&gray, 3), &Pyramid::new(&moved, 3), &points, &config));
}

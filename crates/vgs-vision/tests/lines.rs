mod common;

use common::{fill_polygon_antialiased, rotated_rectangle};
use image::{Rgb, RgbImage};
use vgs_vision::lines::{LineConfig, LineDetector, LineSegment};

/// Smallest angle between two undirected lines, degrees.
fn line_angle_difference(a: f32, b: f32) -> f32 {
    let d = (a - b).rem_euclid(std::f32::consts::PI);
    d.min(std::f32::consts::PI - d).to_degrees()
}

/// The detected segment lying on the true edge `a → b`: both endpoints within `tolerance` of the
/// line and the direction within 1°.
fn segment_on_edge(segments: &[LineSegment], a: (f32, f32), b: (f32, f32)) -> Option<&LineSegment> {
    let truth = LineSegment { x1: a.0, y1: a.1, x2: b.0, y2: b.1 };
    segments.iter().find(|s| {
        truth.distance_to_line(s.x1, s.y1) <= 1.0
            && truth.distance_to_line(s.x2, s.y2) <= 1.0
            && line_angle_difference(s.angle(), truth.angle()) <= 1.0
            && s.length() >= 0.5 * truth.length()
    })
}

#[test]
fn recovers_an_antialiased_straight_edge_within_1_px_and_1_degree() {
    for (angle_deg, seed_offset) in [(17.0f32, 0.3f32), (-61.0, 0.7), (0.0, 0.25), (90.0, 0.5)] {
        let mut image = RgbImage::from_pixel(640, 480, Rgb([30, 30, 30]));
        let polygon =
            rotated_rectangle((320.0 + seed_offset, 240.0 - seed_offset), 260.0, 140.0, angle_deg.to_radians());
        fill_polygon_antialiased(&mut image, &polygon, [220, 210, 200], 8);
        let segments = LineDetector::new(LineConfig::default()).unwrap().detect(&image);
        for i in 0..4 {
            let (a, b) = (polygon[i], polygon[(i + 1) % 4]);
            let found = segment_on_edge(&segments, a, b);
            let found = found.unwrap_or_else(|| panic!("{angle_deg}°: edge {i} {a:?}→{b:?} not in {segments:?}"));
            let truth = LineSegment { x1: a.0, y1: a.1, x2: b.0, y2: b.1 };
            // Tighter than the 1 px / 1° bound in practice.
            assert!(truth.distance_to_line(found.x1, found.y1) < 0.3, "{found:?}");
            assert!(line_angle_difference(found.angle(), truth.angle()) < 0.3);
            // The segment covers the edge to within ~2 px at each end.
            assert!(found.length() > truth.length() - 6.0, "{found:?} vs {truth:?}");
            assert!(found.length() < truth.length() + 3.0, "{found:?} vs {truth:?}");
        }
        assert_eq!(segments.len(), 4, "{angle_deg}°: {segments:?}");
    }
}

#[test]
fn finds_both_silhouette_edges_of_a_pen() {
    // A bright 24 px wide pen at −30° on a textured dark table, plus a round cap.
    let mut image = common::SmoothTexture::new(5).render(640, 480, (0.0, 0.0));
    for pixel in image.pixels_mut() {
        pixel.0 = pixel.0.map(|v| v / 3);
    }
    let angle = (-30.0f32).to_radians();
    let pen = rotated_rectangle((330.0, 250.0), 380.0, 24.0, angle);
    fill_polygon_antialiased(&mut image, &pen, [235, 235, 240], 4);
    let segments = LineDetector::new(LineConfig::default()).unwrap().detect(&image);
    let top = segment_on_edge(&segments, pen[0], pen[1]).expect("upper silhouette edge");
    let bottom = segment_on_edge(&segments, pen[2], pen[3]).expect("lower silhouette edge");
    assert!(top.length() > 340.0 && bottom.length() > 340.0, "{top:?} {bottom:?}");
    // The two longest segments are the silhouette, anti-parallel (bright side on the left).
    assert!(segments[0] == *top || segments[0] == *bottom);
    assert!(segments[1] == *top || segments[1] == *bottom);
    let between = (top.angle() - bottom.angle()).abs().to_degrees();
    assert!((between - 180.0).abs() < 1.0, "{between}");
}

#[test]
fn segments_are_oriented_with_the_bright_side_on_the_left() {
    // Bright lower half: walking right to left keeps it on the screen-left.
    let image = RgbImage::from_fn(200, 100, |_, y| if y >= 50 { Rgb([200; 3]) } else { Rgb([20; 3]) });
    let segments = LineDetector::new(LineConfig::default()).unwrap().detect(&image);
    assert_eq!(segments.len(), 1, "{segments:?}");
    let s = segments[0];
    assert!(s.x1 > s.x2, "{s:?}");
    assert!((s.y1 - 50.0).abs() < 0.1 && (s.y2 - 50.0).abs() < 0.1, "{s:?}");
}

#[test]
fn respects_min_length_and_top_l() {
    let mut image = RgbImage::from_pixel(640, 480, Rgb([10, 10, 10]));
    for i in 0..12 {
        let x = 30.0 + 50.0 * i as f32;
        let length = 20.0 + 30.0 * i as f32;
        let bar = [(x, 20.0), (x + 8.0, 20.0), (x + 8.0, 20.0 + length), (x, 20.0 + length)];
        fill_polygon_antialiased(&mut image, &bar, [250, 250, 250], 2);
    }
    let config = LineConfig { min_length: 100.0, max_lines: 5, ..LineConfig::default() };
    let segments = LineDetector::new(config).unwrap().detect(&image);
    assert_eq!(segments.len(), 5);
    assert!(segments.iter().all(|s| s.length() >= 100.0));
    assert!(segments.windows(2).all(|w| w[0].length() >= w[1].length()));
    let all = LineDetector::new(LineConfig { min_length: 0.0, max_lines: 1000, ..LineConfig::default() })
        .unwrap()
        .detect(&image);
    assert!(all.len() > segments.len());
    let flat = RgbImage::from_pixel(64, 48, Rgb([50, 50, 50]));
    assert!(LineDetector::new(LineConfig::default()).unwrap().detect(&flat).is_empty());
}

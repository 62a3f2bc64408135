//! The ellipse detector on synthetic anti-aliased images: a dark disc found to a fraction of a
//! pixel, a half-hidden one still found, straight edges and noise give none, bad settings are
//! errors.
use image::{Rgb, RgbImage};
use vgs_geometry::{Ellipse, Point2};
use vgs_vision::{detect_ellipses, EllipseConfig};

/// `ellipse` filled with `inside` on `outside`, 4×4 supersampled; pixels with `hidden(x, y)`
/// are painted `outside` (an occluder of the table's colour).
fn draw(ellipse: &Ellipse, inside: [u8; 3], outside: [u8; 3], hidden: impl Fn(f64, f64) -> bool) -> RgbImage {
    let (major, minor) = ellipse.axes();
    let (a, b) = ellipse.semi_axes;
    RgbImage::from_fn(320, 240, |x, y| {
        let mut hits = 0;
        for sy in 0..4 {
            for sx in 0..4 {
                let p = Point2::new(x as f64 + (sx as f64 + 0.5) / 4.0, y as f64 + (sy as f64 + 0.5) / 4.0);
                let d = p - ellipse.centre;
                let (u, v) = (d.dot(&major) / a, d.dot(&minor) / b);
                if u * u + v * v <= 1.0 && !hidden(p.x, p.y) {
                    hits += 1;
                }
            }
        }
        let w = hits as f32 / 16.0;
        Rgb(std::array::from_fn(|c| (inside[c] as f32 * w + outside[c] as f32 * (1.0 - w)).round() as u8))
    })
}

fn disc() -> Ellipse {
    Ellipse { centre: Point2::new(150.3, 118.7), semi_axes: (40.0, 22.0), angle: 0.3 }
}

#[test]
fn a_dark_disc_is_found_to_a_fraction_of_a_pixel() {
    let truth = disc();
    let image = draw(&truth, [30, 30, 35], [200, 170, 120], |_, _| false);
    let found = detect_ellipses(&image, &EllipseConfig::default()).unwrap();
    assert_eq!(found.len(), 1, "{found:?}");
    let e = found[0].ellipse;
    assert!((e.centre - truth.centre).norm() < 0.3, "{e:?}");
    assert!((e.semi_axes.0 - 40.0).abs() < 0.7 && (e.semi_axes.1 - 22.0).abs() < 0.7, "{e:?}");
    assert!((e.angle - 0.3).abs() < 0.02, "{e:?}");
    assert!(found[0].coverage > 0.95, "{:?}", found[0]);
    // The five conic points lie on the true ellipse.
    for p in found[0].conic_points() {
        let d = p - truth.centre;
        let (major, minor) = truth.axes();
        let r = (d.dot(&major) / 40.0).powi(2) + (d.dot(&minor) / 22.0).powi(2);
        assert!((r - 1.0).abs() < 0.05, "{p:?} {r}");
    }
}

/// A bar across the disc (the stylus over a rim) cuts its contour in two; the larger arc
/// still gives the ellipse when the coverage bar allows the gap, and not when it does not.
#[test]
fn a_crossed_disc_is_still_found() {
    let truth = disc();
    let bar = |x: f64, _y: f64| (x - 130.0).abs() < 6.0;
    let image = draw(&truth, [30, 30, 35], [200, 170, 120], bar);
    let found = detect_ellipses(&image, &EllipseConfig::default()).unwrap();
    let near = found.iter().find(|d| (d.ellipse.centre - truth.centre).norm() < 1.0);
    let near = near.unwrap_or_else(|| panic!("no ellipse near the disc: {found:?}"));
    assert!((near.ellipse.semi_axes.0 - 40.0).abs() < 1.0, "{near:?}");
    assert!(near.coverage > 0.7 && near.coverage < 0.95, "{near:?}");
    let strict = EllipseConfig { min_coverage: 0.97, ..EllipseConfig::default() };
    let none = detect_ellipses(&image, &strict).unwrap();
    assert!(none.iter().all(|d| (d.ellipse.centre - truth.centre).norm() > 1.0), "{none:?}");
}

#[test]
fn straight_edges_and_flat_images_give_no_ellipse() {
    let squares =
        RgbImage::from_fn(
            320,
            240,
            |x, y| {
                if (x / 40 + y / 40) % 2 == 0 {
                    Rgb([220, 220, 220])
                } else {
                    Rgb([40, 40, 40])
                }
            },
        );
    assert!(detect_ellipses(&squares, &EllipseConfig::default()).unwrap().is_empty());
    let flat = RgbImage::from_pixel(64, 48, Rgb([90, 90, 90]));
    assert!(detect_ellipses(&flat, &EllipseConfig::default()).unwrap().is_empty());
    let tiny = RgbImage::new(2, 2);
    assert!(detect_ellipses(&tiny, &EllipseConfig::default()).unwrap().is_empty());
}

#[test]
fn bad_settings_are_errors() {
    for bad in [
        EllipseConfig { min_points: 4, ..EllipseConfig::default() },
        EllipseConfig { max_semi_axis: 2.0, ..EllipseConfig::default() },
        EllipseConfig { min_coverage: 1.5, ..EllipseConfig::default() },
        EllipseConfig { inlier_px: f32::NAN, ..EllipseConfig::default() },
        EllipseConfig { iterations: 0, ..EllipseConfig::default() },
        EllipseConfig { max_ellipses: 0, ..EllipseConfig::default() },
    ] {
        assert!(detect_ellipses(&RgbImage::new(8, 8), &bad).is_err(), "{bad:?}");
    }
}

/// The same image and seed give the same ellipses.
#[test]
fn detection_is_deterministic() {
    let image = draw(&disc(), [30, 30, 35], [200, 170, 120], |x, _| (x - 130.0).abs() < 6.0);
    let config = EllipseConfig::default();
    assert_eq!(detect_ellipses(&image, &config).unwrap(), detect_ellipses(&image, &config).unwrap());
    // A cap below the minimum (settings saved before the cap existed may say so) means no
    // extension, not an error.
    let uncapped = EllipseConfig { iterations: 800, ..EllipseConfig::occlusion_robust() };
    assert!(!detect_ellipses(&image, &uncapped).unwrap().is_empty());
}

/// A rendered-marker look-alike: a white disc in a dark band on a brown table, and a red
/// cross-hair whose arms touch the band, so the disc's edge, the arms and the red ring link
/// into one long contour on which the disc's edge is a minority. Both edges of the band are
/// found to about a pixel, with edges along the whole perimeter, by the occlusion-robust
/// settings (on the Rim demo, 150 RANSAC samples missed the inner edge of such a contour on
/// about one frame in ten; the defaults find it here 2.3 px off centre, with coverage 0.75;
/// the arms' ends bias the inner edge by ≈ 1 px).
#[test]
fn a_rim_whose_cross_hair_touches_it_is_found() {
    let (cx, cy, a, b, angle) = (160.4, 120.2, 42.0, 26.0, 0.08f64);
    let (s, c) = angle.sin_cos();
    let colour = |x: f64, y: f64| -> [f32; 3] {
        let (dx, dy) = (x - cx, y - cy);
        let (u, v) = ((dx * c + dy * s) / a, (-dx * s + dy * c) / b);
        let r = (u * u + v * v).sqrt();
        if r > 1.0 {
            [150.0, 105.0, 60.0]
        } else if r > 0.84 {
            [25.0, 25.0, 30.0]
        } else if (u.abs() < 0.03 || v.abs() < 0.05) || (r > 0.5 && r < 0.56) {
            [200.0, 30.0, 30.0] // cross-hair arms and ring
        } else {
            [240.0, 240.0, 235.0]
        }
    };
    let image = RgbImage::from_fn(320, 240, |x, y| {
        let mut sum = [0.0f32; 3];
        for sy in 0..4 {
            for sx in 0..4 {
                let rgb = colour(x as f64 + (sx as f64 + 0.5) / 4.0, y as f64 + (sy as f64 + 0.5) / 4.0);
                (0..3).for_each(|k| sum[k] += rgb[k] / 16.0);
            }
        }
        Rgb(sum.map(|v| v.round() as u8))
    });
    let found = detect_ellipses(&image, &EllipseConfig::occlusion_robust()).unwrap();
    for scale in [1.0, 0.84] {
        let near = found.iter().find(|d| {
            (d.ellipse.centre - Point2::new(cx, cy)).norm() < 1.0
                && (d.ellipse.semi_axes.0 - scale * a).abs() < 1.2
                && (d.ellipse.semi_axes.1 - scale * b).abs() < 1.2
                && (d.ellipse.angle - angle).abs() < 0.03
                && d.coverage > 0.95
        });
        assert!(near.is_some(), "no ellipse at {scale} × the rim: {found:#?}");
    }
    // The defaults (the session-6 detector) do not: the inner edge comes out off centre.
    let plain = detect_ellipses(&image, &EllipseConfig::default()).unwrap();
    let inner = plain.iter().find(|d| (d.ellipse.semi_axes.1 - 0.84 * b).abs() < 1.2 && d.coverage > 0.95);
    assert!(inner.is_none_or(|d| (d.ellipse.centre - Point2::new(cx, cy)).norm() > 1.0), "{plain:#?}");
}

use approx::assert_relative_eq;
use nalgebra::{Point2, Vector3};

use super::*;

fn p(u: f64, v: f64) -> Point2<f64> {
    Point2::new(u, v)
}

/// Five points on the circle of radius `r` centred at `centre`, at uneven angles.
fn circle_points(centre: Point2<f64>, r: f64) -> [Point2<f64>; 5] {
    [0.1_f64, 1.3, 2.2, 3.9, 5.1].map(|a| p(centre.x + r * a.cos(), centre.y + r * a.sin()))
}

/// A point on the ellipse with semi-axes `(ra, rb)`, rotated by `tilt`, at parameter `t`.
fn ellipse_point(centre: Point2<f64>, ra: f64, rb: f64, tilt: f64, t: f64) -> Point2<f64> {
    let (x, y) = (ra * t.cos(), rb * t.sin());
    p(centre.x + x * tilt.cos() - y * tilt.sin(), centre.y + x * tilt.sin() + y * tilt.cos())
}

#[test]
fn homogeneous_round_trip_and_infinity() {
    assert_eq!(to_homogeneous(&p(3.0, -2.0)), Vector3::new(3.0, -2.0, 1.0));
    assert_eq!(from_homogeneous(&Vector3::new(2.0, 4.0, 2.0)).unwrap(), p(1.0, 2.0));
    assert_eq!(from_homogeneous(&Vector3::new(1.0, 1.0, 0.0)), Err(GeometryError::PointAtInfinity));
    assert!(matches!(from_homogeneous(&Vector3::new(f64::NAN, 1.0, 1.0)), Err(GeometryError::NonFinite { .. })));
}

#[test]
fn join_and_unit_normal_form_of_appendix_a_line() {
    // Appendix A item 2: the line through (0,0),(10,0) is l̂ = (0, ±1, 0); |E| of (3,4) = 4.
    let raw = join(&to_homogeneous(&p(0.0, 0.0)), &to_homogeneous(&p(10.0, 0.0)));
    assert_eq!(raw, Vector3::new(0.0, 10.0, 0.0));
    let line = Line::through(&p(0.0, 0.0), &p(10.0, 0.0)).unwrap();
    assert_eq!(line.coefficients(), Vector3::new(0.0, 1.0, 0.0));
    assert_eq!(line.signed_distance(&p(3.0, 4.0)), 4.0);
    assert_eq!(line.signed_distance(&p(3.0, -4.0)), -4.0);
    assert_eq!(line.reversed().signed_distance(&p(3.0, 4.0)), -4.0);
    let from_join = Line::from_coefficients(raw).unwrap();
    assert_eq!(from_join, line);
}

#[test]
fn through_matches_the_normalised_cross_product() {
    let (q1, q2) = (p(412.5, 37.25), p(97.0, 455.5));
    let line = Line::through(&q1, &q2).unwrap();
    let reference = join(&to_homogeneous(&q1), &to_homogeneous(&q2));
    let reference = reference / reference.xy().norm();
    assert_relative_eq!(line.coefficients(), reference, epsilon = 1e-12);
    assert_relative_eq!(line.normal().norm(), 1.0, epsilon = 1e-15);
    assert!(line.signed_distance(&q1).abs() < 1e-12);
    assert!(line.signed_distance(&q2).abs() < 1e-12);
}

#[test]
fn positive_side_is_right_of_the_arrow_on_screen() {
    // Arrow pointing down the image (+v): on screen its right-hand side is −u.
    let line = Line::through(&p(0.0, 0.0), &p(0.0, 10.0)).unwrap();
    assert_eq!(line.normal(), nalgebra::Vector2::new(-1.0, 0.0));
    assert_eq!(line.signed_distance(&p(-5.0, 5.0)), 5.0);
}

#[test]
fn degenerate_lines_are_errors() {
    assert!(matches!(Line::through(&p(5.0, 5.0), &p(5.0, 5.0)), Err(GeometryError::DegenerateLine { .. })));
    assert_eq!(Line::from_coefficients(Vector3::new(0.0, 0.0, 1.0)), Err(GeometryError::LineAtInfinity));
    assert_eq!(
        Line::from_coefficients(Vector3::new(0.0, 2.0, -4.0)).unwrap().coefficients(),
        Vector3::new(0.0, 1.0, -2.0)
    );
}

#[test]
fn meet_of_two_lines() {
    let vertical = Line::through(&p(3.0, 0.0), &p(3.0, 10.0)).unwrap();
    let horizontal = Line::through(&p(-1.0, 4.0), &p(8.0, 4.0)).unwrap();
    let crossing = vertical.meet(&horizontal).unwrap();
    assert_relative_eq!(crossing, p(3.0, 4.0), epsilon = 1e-12);
    let parallel = Line::through(&p(0.0, 1.0), &p(10.0, 1.0)).unwrap();
    assert_eq!(horizontal.meet(&parallel), Err(GeometryError::ParallelLines));
}

#[test]
fn circle_fit_at_pixel_scale_recovers_the_coefficients() {
    // (u−320)² + (v−240)² − 50² = u² + v² − 640u − 480v + 157500.
    let conic = Conic::fit_five_points(&circle_points(p(320.0, 240.0), 50.0)).unwrap();
    let k = conic.coefficients();
    assert!(k[0] > 0.0, "sign rule: positive quadratic trace");
    let ratios = [k[1] / k[0], k[2] / k[0], k[3] / k[0], k[4] / k[0], k[5] / k[0]];
    let expected = [0.0, 1.0, -640.0, -480.0, 157_500.0];
    for (got, want) in ratios.iter().zip(expected) {
        assert!((got - want).abs() < 1e-6 * want.abs().max(1.0), "{got} vs {want}");
    }
    assert_relative_eq!(conic.matrix().norm(), 1.0, epsilon = 1e-12);
}

#[test]
fn sampson_distance_on_a_circle() {
    let r = 50.0;
    let centre = p(320.0, 240.0);
    let conic = Conic::fit_five_points(&circle_points(centre, r)).unwrap();
    // On the curve: zero.
    let on = p(centre.x, centre.y + r);
    assert!(conic.sampson_distance(&on).unwrap().abs() < 1e-9);
    // At distance d outside: exactly d(2r + d) / (2(r + d)) for a circle, ≈ d to first order.
    for d in [0.5, 2.0, 10.0] {
        let out = p(centre.x + (r + d) * 0.6, centre.y - (r + d) * 0.8);
        let s = conic.sampson_distance(&out).unwrap();
        assert_relative_eq!(s, d * (2.0 * r + d) / (2.0 * (r + d)), epsilon = 1e-9);
        assert!((s - d).abs() <= d * d / (2.0 * r) + 1e-9);
    }
    // Inside: negative.
    let inside = p(centre.x + 48.0, centre.y);
    assert_relative_eq!(conic.sampson_distance(&inside).unwrap(), -2.0 * 98.0 / 96.0, epsilon = 1e-9);
    // At the centre the gradient vanishes.
    assert_eq!(conic.sampson_distance(&centre), Err(GeometryError::SampsonUndefined));
}

#[test]
fn is_near_is_the_sampson_band_on_both_sides() {
    let (centre, r) = (p(320.0, 240.0), 50.0);
    let conic = Conic::fit_five_points(&circle_points(centre, r)).unwrap();
    // Sampson −2·98/96 ≈ −2.04 px two pixels inside, 2·102/104 ≈ +1.96 px two outside.
    assert!(conic.is_near(&p(centre.x + 48.0, centre.y), 2.1));
    assert!(!conic.is_near(&p(centre.x + 48.0, centre.y), 2.0));
    assert!(conic.is_near(&p(centre.x + 52.0, centre.y), 2.0));
    assert!(!conic.is_near(&p(centre.x + 60.0, centre.y), 5.0));
    // Undefined at the centre and for a non-finite point: not near.
    assert!(!conic.is_near(&centre, 1e9));
    assert!(!conic.is_near(&p(f64::NAN, 0.0), 1e9));
}

#[test]
fn rotated_ellipse_fit_is_stable_at_pixel_scale() {
    let (centre, ra, rb, tilt) = (p(421.0, 307.0), 210.0, 35.0, 0.4);
    let inputs = [0.2, 1.1, 2.5, 3.3, 4.4].map(|t| ellipse_point(centre, ra, rb, tilt, t));
    let conic = Conic::fit_five_points(&inputs).unwrap();
    for q in &inputs {
        assert!(conic.sampson_distance(q).unwrap().abs() < 1e-9);
    }
    for t in [0.0, 0.7, 1.9, 2.9, 5.9] {
        let q = ellipse_point(centre, ra, rb, tilt, t);
        assert!(conic.sampson_distance(&q).unwrap().abs() < 1e-7, "t = {t}");
    }
    // Outside along the major axis by 3 px: Sampson ≈ 3 (first order).
    let outside = ellipse_point(centre, ra + 3.0, rb, tilt, 0.0);
    assert!((conic.sampson_distance(&outside).unwrap() - 3.0).abs() < 0.05);
}

#[test]
fn hyperbola_fit_reproduces_its_points() {
    // (u − 100)(v − 50) = 400.
    let inputs = [5.0, 10.0, 20.0, -8.0, -40.0].map(|x: f64| p(100.0 + x, 50.0 + 400.0 / x));
    let conic = Conic::fit_five_points(&inputs).unwrap();
    let k = conic.coefficients();
    assert!(k[0].abs() < 1e-12 && k[2].abs() < 1e-12);
    assert!(conic.sampson_distance(&p(100.0 + 16.0, 75.0)).unwrap().abs() < 1e-9);
}

#[test]
fn degenerate_fits_are_errors_not_conics() {
    let c = p(300.0, 200.0);
    assert_eq!(Conic::fit_five_points(&[c; 5]), Err(GeometryError::CoincidentConicPoints));
    let mut repeated = circle_points(c, 40.0);
    repeated[4] = repeated[1];
    assert!(matches!(Conic::fit_five_points(&repeated), Err(GeometryError::ConicFitRankDeficient { .. })));
    let four_collinear = [p(0.0, 0.0), p(100.0, 50.0), p(200.0, 100.0), p(300.0, 150.0), p(50.0, 300.0)];
    assert!(matches!(Conic::fit_five_points(&four_collinear), Err(GeometryError::ConicFitRankDeficient { .. })));
    let five_collinear = [0.0, 1.0, 2.0, 3.0, 4.0].map(|t| p(10.0 + 100.0 * t, 20.0 + 30.0 * t));
    assert!(matches!(Conic::fit_five_points(&five_collinear), Err(GeometryError::ConicFitRankDeficient { .. })));
    let three_collinear = [p(0.0, 0.0), p(320.0, 0.0), p(640.0, 0.0), p(100.0, 300.0), p(500.0, 420.0)];
    assert!(matches!(Conic::fit_five_points(&three_collinear), Err(GeometryError::DegenerateConic { .. })));
    let mut with_nan = circle_points(c, 40.0);
    with_nan[2].x = f64::NAN;
    assert!(matches!(Conic::fit_five_points(&with_nan), Err(GeometryError::NonFinite { .. })));
}

#[test]
fn conic_sign_and_scale_are_canonical() {
    let k = [1.0, 0.0, 1.0, -640.0, -480.0, 157_500.0];
    let positive = Conic::from_coefficients(k).unwrap();
    let negative = Conic::from_coefficients(k.map(|c| -3.0 * c)).unwrap();
    assert_relative_eq!(positive.matrix(), negative.matrix(), epsilon = 1e-15);
    assert!(matches!(Conic::from_coefficients([0.0; 6]), Err(GeometryError::DegenerateConic { .. })));
    assert_relative_eq!(
        positive.algebraic_residual(&p(370.0, 240.0)) / positive.coefficients()[0],
        0.0,
        epsilon = 1e-6
    );
}

mod properties {
    use proptest::prelude::*;

    use super::*;

    proptest! {
        #[test]
        fn conic_fit_reproduces_its_five_points(
            cu in 50.0..590.0_f64, cv in 50.0..430.0_f64,
            ra in 10.0..300.0_f64, ratio in 0.1..1.0_f64, tilt in 0.0..3.2_f64,
            start in 0.0..6.3_f64,
        ) {
            // Five parameters spread over the ellipse (at least 0.9 rad apart).
            let ts = [0.0, 1.2, 2.5, 3.7, 5.0].map(|s| start + s);
            let inputs = ts.map(|t| ellipse_point(p(cu, cv), ra, ra * ratio, tilt, t));
            let conic = Conic::fit_five_points(&inputs).unwrap();
            for q in &inputs {
                // Algebraic residual ~0 (scale-free form: the Sampson distance, in pixels).
                prop_assert!(conic.sampson_distance(q).unwrap().abs() < 1e-7);
            }
        }

        #[test]
        fn swapping_line_points_flips_only_the_sign(
            a in prop::array::uniform2(0.0..640.0_f64),
            b in prop::array::uniform2(0.0..640.0_f64),
            x in prop::array::uniform2(0.0..640.0_f64),
        ) {
            let (a, b, x) = (Point2::from(a), Point2::from(b), Point2::from(x));
            prop_assume!((a - b).norm() > 1.0);
            let forward = Line::through(&a, &b).unwrap().signed_distance(&x);
            let backward = Line::through(&b, &a).unwrap().signed_distance(&x);
            prop_assert!((forward + backward).abs() < 1e-9);
            // Magnitude = |cross(b − a, x − a)| / |b − a|.
            let (d, r) = (b - a, x - a);
            let reference = (d.x * r.y - d.y * r.x).abs() / d.norm();
            prop_assert!((forward.abs() - reference).abs() < 1e-9);
        }
    }
}

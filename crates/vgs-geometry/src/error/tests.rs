use approx::assert_relative_eq;
use nalgebra::{Point2, Vector2};
use proptest::prelude::*;

use super::*;

fn p(u: f64, v: f64) -> Point2<f64> {
    Point2::new(u, v)
}

fn circle(centre: Point2<f64>, r: f64) -> [Point2<f64>; 5] {
    [0.3_f64, 1.4, 2.8, 4.0, 5.3].map(|a| p(centre.x + r * a.cos(), centre.y + r * a.sin()))
}

#[test]
fn appendix_a_1_p2p() {
    let e = p2p_error(&p(120.0, 80.0), &p(100.0, 95.0));
    assert_eq!(e, Vector2::new(20.0, -15.0));
    let e = kernel_error(KernelKind::P2p, &[p(120.0, 80.0), p(100.0, 95.0)]).unwrap();
    assert_eq!(e.as_slice(), [20.0, -15.0]);
    assert_eq!(e.norm(), 25.0);
    assert_eq!(e.dim(), 2);
}

#[test]
fn appendix_a_2_p2l() {
    let e = p2l_error(&p(3.0, 4.0), &p(0.0, 0.0), &p(10.0, 0.0)).unwrap();
    assert_eq!(e.abs(), 4.0);
    let e = kernel_error(KernelKind::P2l, &[p(3.0, 4.0), p(0.0, 0.0), p(10.0, 0.0)]).unwrap();
    assert_eq!(e.as_slice(), [4.0]);
    // Swapping the line points flips the sign only.
    let swapped = kernel_error(KernelKind::P2l, &[p(3.0, 4.0), p(10.0, 0.0), p(0.0, 0.0)]);
    assert_eq!(swapped.unwrap().as_slice(), [-4.0]);
    // Scale-free in the spacing of q1, q2.
    assert_eq!(p2l_error(&p(3.0, 4.0), &p(0.0, 0.0), &p(500.0, 0.0)).unwrap(), 4.0);
}

#[test]
fn l2l_distances_of_line_a_to_line_b() {
    let e = l2l_error(&p(2.0, 5.0), &p(8.0, -1.0), &p(0.0, 0.0), &p(10.0, 0.0)).unwrap();
    assert_eq!(e, Vector2::new(5.0, -1.0));
    let collinear =
        kernel_error(KernelKind::L2l, &[p(20.0, 10.0), p(30.0, 15.0), p(100.0, 50.0), p(200.0, 100.0)]).unwrap();
    assert!(collinear.norm() < 1e-12);
    // Parallel, 3 px apart: both distances 3 (sign from B's orientation).
    let parallel = l2l_error(&p(0.0, 3.0), &p(50.0, 3.0), &p(0.0, 0.0), &p(9.0, 0.0)).unwrap();
    assert_eq!(parallel, Vector2::new(3.0, 3.0));
    assert!(matches!(
        l2l_error(&p(0.0, 3.0), &p(0.0, 3.0), &p(0.0, 0.0), &p(9.0, 0.0)),
        Err(GeometryError::DegenerateLine { .. })
    ));
    assert!(matches!(
        l2l_error(&p(0.0, 3.0), &p(5.0, 3.0), &p(1.0, 1.0), &p(1.0, 1.0)),
        Err(GeometryError::DegenerateLine { .. })
    ));
}

#[test]
fn p2c_on_a_circle() {
    let (centre, r) = (p(300.0, 200.0), 80.0);
    let c = circle(centre, r);
    let on = p(centre.x - r, centre.y);
    assert!(p2c_error(&on, &c).unwrap().abs() < 1e-9);
    for d in [1.0, 4.0] {
        let out = p(centre.x, centre.y + r + d);
        let e = p2c_error(&out, &c).unwrap();
        assert!((e - d).abs() < d * d / (2.0 * r) + 1e-9, "d = {d}: {e}");
        let nodes = [out, c[0], c[1], c[2], c[3], c[4]];
        let via_table = kernel_error(KernelKind::P2c, &nodes).unwrap();
        assert_relative_eq!(via_table.as_slice()[0], e, epsilon = 1e-12);
    }
    assert_eq!(p2c_error(&centre, &c), Err(GeometryError::SampsonUndefined));
}

#[test]
fn p2c_does_not_depend_on_the_order_of_the_conic_points() {
    let c = circle(p(250.0, 260.0), 60.0);
    let point = p(330.0, 250.0);
    let reference = p2c_error(&point, &c).unwrap();
    for perm in crate::kernel::tests::symmetry_group(KernelKind::P2c.spec()) {
        let mut nodes = [point; 6];
        for i in 1..6 {
            nodes[perm[i]] = c[i - 1];
        }
        let e = kernel_error(KernelKind::P2c, &nodes).unwrap();
        assert_relative_eq!(e.as_slice()[0], reference, epsilon = 1e-9);
    }
}

#[test]
fn wrong_node_counts_are_errors() {
    assert_eq!(
        kernel_error(KernelKind::L2l, &[p(0.0, 0.0); 3]),
        Err(GeometryError::WrongNodeCount { kernel: "l2l", expected: 4, got: 3 })
    );
    assert!(kernel_error(KernelKind::P2c, &[]).is_err());
}

#[test]
fn error_dimension_matches_the_table() {
    let c = circle(p(300.0, 200.0), 50.0);
    let samples: [(KernelKind, Vec<Point2<f64>>); 4] = [
        (KernelKind::P2p, vec![p(1.0, 2.0), p(3.0, 5.0)]),
        (KernelKind::P2l, vec![p(1.0, 2.0), p(3.0, 5.0), p(9.0, 1.0)]),
        (KernelKind::L2l, vec![p(1.0, 2.0), p(3.0, 5.0), p(9.0, 1.0), p(4.0, 4.0)]),
        (KernelKind::P2c, vec![p(310.0, 190.0), c[0], c[1], c[2], c[3], c[4]]),
    ];
    for (kind, points) in samples {
        assert_eq!(kernel_error(kind, &points).unwrap().dim(), kind.spec().error_dim);
    }
}

#[test]
fn error_vec_bounds() {
    assert!(ErrorVec::from_components(&[0.0; 5]).is_err());
    let e = ErrorVec::from_components(&[3.0, 4.0, 12.0]).unwrap();
    assert_eq!((e.dim(), e.norm()), (3, 13.0));
    assert_eq!(ErrorVec::scalar(-2.0).as_slice(), [-2.0]);
}

proptest! {
    #[test]
    fn p2p_error_is_antisymmetric(
        a in prop::array::uniform2(-1000.0..1000.0_f64),
        b in prop::array::uniform2(-1000.0..1000.0_f64),
    ) {
        let (a, b) = (Point2::from(a), Point2::from(b));
        prop_assert_eq!(p2p_error(&a, &b), -p2p_error(&b, &a));
    }

    #[test]
    fn l2l_error_is_zero_for_collinear_segments(
        origin in prop::array::uniform2(0.0..640.0_f64),
        angle in 0.0..std::f64::consts::PI,
        t in prop::array::uniform4(-300.0..300.0_f64),
    ) {
        prop_assume!((t[0] - t[1]).abs() > 1.0 && (t[2] - t[3]).abs() > 1.0);
        let along = |s: f64| p(origin[0] + s * angle.cos(), origin[1] + s * angle.sin());
        let e = l2l_error(&along(t[0]), &along(t[1]), &along(t[2]), &along(t[3])).unwrap();
        prop_assert!(e.norm() < 1e-9, "{:?}", e);
    }

    #[test]
    fn l2l_error_is_the_offset_of_a_parallel_line(
        origin in prop::array::uniform2(0.0..640.0_f64),
        angle in 0.0..std::f64::consts::PI,
        offset in -50.0..50.0_f64,
    ) {
        let (dir, normal) = (Vector2::new(angle.cos(), angle.sin()), Vector2::new(-angle.sin(), angle.cos()));
        let o = Point2::from(origin);
        let (b1, b2) = (o, o + 40.0 * dir);
        let (a1, a2) = (o + offset * normal - 30.0 * dir, o + offset * normal + 70.0 * dir);
        let e = l2l_error(&a1, &a2, &b1, &b2).unwrap();
        prop_assert!((e.x - offset).abs() < 1e-9 && (e.y - offset).abs() < 1e-9, "{:?}", e);
    }
}

//! The correctness predicate on hand-made label maps and on rendered scenes.

use nalgebra::Point2;
use vgs_eval::{EvalError, KernelJudge, RegionMap, SceneJudge};
use vgs_geometry::KernelKind;
use vgs_sim::truth::{frame_truth, scene_truth};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

const W: u32 = 40;
const H: u32 = 20;

/// A 40×20 map: label 1 on pixels x 2..=4, y 2..=4; label 2 on x 30..=32, y 12..=14.
fn two_squares() -> Vec<u8> {
    let mut map = vec![0u8; (W * H) as usize];
    for y in 0..H {
        for x in 0..W {
            let i = (y * W + x) as usize;
            if (2..=4).contains(&x) && (2..=4).contains(&y) {
                map[i] = 1;
            } else if (30..=32).contains(&x) && (12..=14).contains(&y) {
                map[i] = 2;
            }
        }
    }
    map
}

fn p(x: f64, y: f64) -> Point2<f64> {
    Point2::new(x, y)
}

/// A point in region 1, one in region 2, one in neither.
const IN_1: (f64, f64) = (3.5, 3.5);
const IN_2: (f64, f64) = (31.5, 13.5);
const NOWHERE: (f64, f64) = (20.0, 10.0);

#[test]
fn region_test_is_distance_to_the_labelled_pixels() {
    let map = two_squares();
    let regions = RegionMap::new(&map, W, H, 3.0).unwrap();
    // Region 1 covers x ∈ [2, 5): 3 px to its right is still in, a little further is not.
    assert!(regions.in_region(p(8.0, 3.5), 1));
    assert!(!regions.in_region(p(8.05, 3.5), 1));
    // Diagonally from the corner (5, 5): 2.1 · √2 ≈ 2.97 is in, 2.2 · √2 ≈ 3.11 is not.
    assert!(regions.in_region(p(7.1, 7.1), 1));
    assert!(!regions.in_region(p(7.2, 7.2), 1));
    assert!(regions.labels_near(p(NOWHERE.0, NOWHERE.1)).is_empty());
    assert!(!regions.in_region(p(3.5, 3.5), 0), "label 0 is no region");
    // Outside the image, and not finite.
    assert!(regions.in_region(p(-0.5, 3.0), 1));
    assert!(regions.labels_near(p(-100.0, 1e12)).is_empty());
    assert!(regions.labels_near(p(f64::NAN, 3.0)).is_empty());
    // Tolerance 0: the pixel containing the point.
    let exact = RegionMap::new(&map, W, H, 0.0).unwrap();
    assert!(exact.in_region(p(2.0, 4.99), 1) && !exact.in_region(p(5.01, 3.0), 1));
}

#[test]
fn p2p_accepts_either_order_and_nothing_else() {
    let map = two_squares();
    let regions = RegionMap::new(&map, W, H, 3.0).unwrap();
    let judge = KernelJudge::new(KernelKind::P2p, &[1, 2]).unwrap();
    let (a, b, none) = (p(IN_1.0, IN_1.1), p(IN_2.0, IN_2.1), p(NOWHERE.0, NOWHERE.1));
    assert!(judge.is_correct(&regions, &[a, b]).unwrap());
    assert!(judge.is_correct(&regions, &[b, a]).unwrap());
    assert!(!judge.is_correct(&regions, &[a, p(4.0, 2.5)]).unwrap(), "both points on role 1");
    assert!(!judge.is_correct(&regions, &[a, none]).unwrap());
    // Candidates as indices into a point list, label sets computed once.
    let sets = regions.label_sets(&[a, none, b]);
    assert!(judge.candidate_is_correct(&sets, &[0, 2]).unwrap());
    assert!(!judge.candidate_is_correct(&sets, &[0, 1]).unwrap());
    assert!(matches!(judge.candidate_is_correct(&sets, &[0, 3]), Err(EvalError::IndexOutOfRange { index: 3, .. })));
    assert!(matches!(judge.is_correct(&regions, &[a]), Err(EvalError::WrongPointCount { expected: 2, got: 1, .. })));
}

/// Alternatives (equally correct role tuples) are accepted, in either order, but their roles
/// do not mix with the kernel's own.
#[test]
fn alternatives_are_correct_and_do_not_mix() {
    // Labels 1, 2 as in `two_squares`, plus 3 at x 10..=12 and 4 at x 20..=22 (y 2..=4).
    let mut map = two_squares();
    for y in 2..=4u32 {
        for x in 10..=12u32 {
            map[(y * W + x) as usize] = 3;
            map[(y * W + x + 10) as usize] = 4;
        }
    }
    let regions = RegionMap::new(&map, W, H, 1.0).unwrap();
    let mut judge = KernelJudge::new(KernelKind::P2p, &[1, 2]).unwrap();
    let (one, two, three, four) = (p(IN_1.0, IN_1.1), p(IN_2.0, IN_2.1), p(11.5, 3.5), p(21.5, 3.5));
    assert!(!judge.is_correct(&regions, &[three, four]).unwrap(), "no alternative yet");
    judge.add_alternative(&[3, 4]).unwrap();
    assert_eq!(judge.alternative_labels(), &[vec![3, 4]]);
    assert!(judge.relevant_labels().contains(3) && judge.relevant_labels().contains(4));
    assert!(judge.is_correct(&regions, &[one, two]).unwrap());
    assert!(judge.is_correct(&regions, &[three, four]).unwrap());
    assert!(judge.is_correct(&regions, &[four, three]).unwrap());
    assert!(!judge.is_correct(&regions, &[one, four]).unwrap(), "a corner with another corner's landing");
    assert!(!judge.is_correct(&regions, &[three, two]).unwrap());
    assert!(matches!(judge.add_alternative(&[3]), Err(EvalError::RoleCount { expected: 2, .. })));
    assert!(matches!(judge.add_alternative(&[3, 0]), Err(EvalError::ZeroLabel(_))));
}

/// A line role also needs the line's direction: two points inside the band but across it are
/// not the line.
#[test]
fn line_roles_need_the_direction_too() {
    // Label 2 is a 30 × 3 band (x 5..35, y 10..13): the line role; label 1 a point role.
    let mut map = vec![0u8; (W * H) as usize];
    for y in 10..13u32 {
        for x in 5..35u32 {
            map[(y * W + x) as usize] = 2;
        }
    }
    map[(2 * W + 2) as usize] = 1;
    let regions = RegionMap::new(&map, W, H, 3.0).unwrap();
    let judge = KernelJudge::new(KernelKind::P2l, &[1, 2]).unwrap();
    let segment = [p(5.0, 11.5), p(35.0, 11.5)];
    let segments = [(2u8, segment)];
    let tip = p(2.5, 2.5);
    let along = [tip, p(8.0, 11.0), p(30.0, 12.0)];
    let across = [tip, p(20.0, 10.0), p(21.0, 13.0)];
    assert!(judge.is_correct(&regions, &across).unwrap(), "the region test alone accepts it");
    assert!(!judge.is_correct_with_lines(&regions, &across, &segments).unwrap());
    assert!(judge.is_correct_with_lines(&regions, &along, &segments).unwrap());
    assert!(judge.is_correct_with_lines(&regions, &across, &[]).unwrap(), "no segment: region test");
    let deg = vgs_eval::correct::line_angle_deg(along[1..].try_into().unwrap(), segment);
    assert!((deg - (1.0f64 / 22.0).atan().to_degrees()).abs() < 1e-9, "{deg}");
}

#[test]
fn p2l_l2l_and_p2c_follow_their_roles() {
    let map = two_squares();
    let regions = RegionMap::new(&map, W, H, 3.0).unwrap();
    let (a, a2, b, b2) = (p(3.0, 3.0), p(4.5, 4.5), p(31.0, 13.0), p(32.5, 14.5));
    let p2l = KernelJudge::new(KernelKind::P2l, &[1, 2]).unwrap();
    assert!(p2l.is_correct(&regions, &[a, b, b2]).unwrap());
    assert!(p2l.is_correct(&regions, &[a, b2, b]).unwrap());
    assert!(!p2l.is_correct(&regions, &[b, a, a2]).unwrap(), "point and line roles do not swap");
    let l2l = KernelJudge::new(KernelKind::L2l, &[1, 2]).unwrap();
    assert!(l2l.is_correct(&regions, &[a, a2, b, b2]).unwrap());
    assert!(l2l.is_correct(&regions, &[b2, b, a2, a]).unwrap(), "lines swap, points inside a line swap");
    assert!(!l2l.is_correct(&regions, &[a, b, a2, b2]).unwrap(), "each line on one role");
    let p2c = KernelJudge::new(KernelKind::P2c, &[1, 2]).unwrap();
    let rim = [p(30.2, 12.2), p(32.8, 12.2), p(32.8, 14.8), p(30.2, 14.8), p(31.5, 13.5)];
    let mut points = vec![a];
    points.extend(rim);
    assert!(p2c.is_correct(&regions, &points).unwrap());
    points[3] = a2;
    assert!(!p2c.is_correct(&regions, &points).unwrap());
}

#[test]
fn bad_inputs_are_typed_errors() {
    let map = two_squares();
    assert!(matches!(RegionMap::new(&map, W, H + 1, 3.0), Err(EvalError::LabelMapSize { .. })));
    assert!(matches!(RegionMap::new(&map, W, H, -1.0), Err(EvalError::InvalidTolerance(_))));
    assert!(matches!(RegionMap::new(&map, W, H, f64::NAN), Err(EvalError::InvalidTolerance(_))));
    assert!(matches!(KernelJudge::new(KernelKind::P2p, &[1]), Err(EvalError::RoleCount { expected: 2, .. })));
    assert!(matches!(KernelJudge::new(KernelKind::P2p, &[1, 0]), Err(EvalError::ZeroLabel(_))));
    let scene = build_scene(
        &SceneSpec {
            frames: 4,
            width: 64,
            height: 48,
            ..SceneSpec::new(Task::Edge, Demonstrator::Human, Setting::Default, 1)
        },
        &SceneOptions::default(),
    )
    .unwrap();
    let mut truth = scene_truth(&scene);
    truth.kernels[0].roles[1] = "ruler.nothing".into();
    assert!(matches!(SceneJudge::from_truth(&truth), Err(EvalError::UnknownRole(name)) if name == "ruler.nothing"));
    truth.kernels[0].kind = "p3p".into();
    assert!(matches!(SceneJudge::from_truth(&truth), Err(EvalError::UnknownKernel { index: 0, .. })));
}

/// The true role points of every kernel test correct (in every allowed order); two points on
/// the carried object do not.
#[test]
fn true_role_points_are_correct_on_every_task() {
    for &task in Task::ALL {
        let spec = SceneSpec { frames: 40, ..SceneSpec::new(task, Demonstrator::Human, Setting::Default, 3) };
        let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
        let scene_facts = scene_truth(&scene);
        let judge = SceneJudge::from_truth(&scene_facts).unwrap();
        let mut checked = 0;
        for frame in [0, 15, 39] {
            let image = scene.render(frame);
            let truth = frame_truth(&scene, frame, &image);
            let regions = judge.regions(&image).unwrap();
            for kernel in judge.kernels() {
                let views: Vec<_> = kernel.role_names().iter().map(|n| &truth.roles[n]).collect();
                if !views.iter().all(|v| v.visible) {
                    continue;
                }
                let mut points: Vec<Point2<f64>> =
                    views.iter().flat_map(|v| v.points.iter().map(|q| p(q[0], q[1]))).collect();
                assert!(kernel.is_correct(&regions, &points).unwrap(), "{task} frame {frame}: {:?}", kernel.kind());
                let segments = vgs_eval::correct::line_segments(&truth, |n| scene_facts.roles.get(n).map(|r| r.label));
                assert!(
                    kernel.is_correct_with_lines(&regions, &points, &segments).unwrap(),
                    "{task} frame {frame}: lines"
                );
                if kernel.kind() == KernelKind::P2p || kernel.kind() == KernelKind::L2l {
                    let half = points.len() / 2;
                    points.rotate_left(half);
                    assert!(kernel.is_correct(&regions, &points).unwrap(), "{task} frame {frame}: swapped");
                }
                checked += 1;
            }
        }
        assert!(checked >= 2, "{task}: only {checked} visible kernel frames checked");
        // Frame 0: the carried object is far from the target. Its role point and another of its
        // pixels, away from the other role's region, are not a correct p2p association.
        let kernel = &judge.kernels()[0];
        if kernel.kind() != KernelKind::P2p {
            continue;
        }
        let image = scene.render(0);
        let truth = frame_truth(&scene, 0, &image);
        let regions = judge.regions(&image).unwrap();
        let carried = &scene_facts.roles[&kernel.role_names()[0]];
        let id = scene_facts.object_ids[&carried.object];
        let own = truth.roles[&kernel.role_names()[0]].points[0];
        let other_label = kernel.role_labels()[1];
        let on_object = (0..image.object_id.len())
            .filter(|&i| image.object_id[i] == id)
            .map(|i| p((i % image.width as usize) as f64 + 0.5, (i / image.width as usize) as f64 + 0.5))
            .filter(|&q| (q - p(own[0], own[1])).norm() > 6.0 && !regions.in_region(q, other_label))
            .nth(10)
            .unwrap_or_else(|| panic!("{task}: no second pixel on {}", carried.object));
        assert!(!kernel.is_correct(&regions, &[p(own[0], own[1]), on_object]).unwrap(), "{task}: both on the object");
    }
}

/// A conic role's node hidden under an occluder (a stylus resting on the rim) counts when it
/// lies on the role's projected conic; a node off the rim and off the conic never does.
#[test]
fn hidden_conic_nodes_on_the_projected_conic_count() {
    // Label 2: an elliptic band (normalised radius 0.9..1.0 of a 40 × 25 ellipse at (60, 40)),
    // hidden for x < 36; label 1: the tip, a pixel at (10, 5).
    let (w, h) = (120u32, 80u32);
    let (cx, cy, a, b) = (60.0, 40.0, 40.0, 25.0);
    let radius = |x: f64, y: f64| (((x - cx) / a).powi(2) + ((y - cy) / b).powi(2)).sqrt();
    let mut map = vec![0u8; (w * h) as usize];
    for y in 0..h {
        for x in 36..w {
            if (0.9..=1.0).contains(&radius(x as f64 + 0.5, y as f64 + 0.5)) {
                map[(y * w + x) as usize] = 2;
            }
        }
    }
    map[(5 * w + 10) as usize] = 1;
    let regions = RegionMap::new(&map, w, h, 3.0).unwrap();
    let on = |r: f64, k: usize| {
        let t = std::f64::consts::TAU * k as f64 / 5.0;
        p(cx + r * a * t.cos(), cy + r * b * t.sin())
    };
    let five: [Point2<f64>; 5] = std::array::from_fn(|k| on(1.0, k));
    let conic = vgs_geometry::Conic::fit_five_points(&five).unwrap();
    let conics = [(2u8, conic)];
    let judge = KernelJudge::new(KernelKind::P2c, &[1, 2]).unwrap();
    let tip = p(10.5, 5.5);
    // Nodes on the band's middle: the two at 144° and 216° fall in the hidden part (x ≈ 29).
    let rim: Vec<Point2<f64>> = std::iter::once(tip).chain((0..5).map(|k| on(0.95, k))).collect();
    assert!(!judge.is_correct(&regions, &rim).unwrap(), "the region test alone rejects it");
    assert!(!judge.is_correct_with_lines(&regions, &rim, &[]).unwrap());
    assert!(judge.is_correct_with_shapes(&regions, &rim, &[], &conics).unwrap());
    // A smaller ellipse inside the rim: off the band and 7.5 px or more off the conic.
    let inner: Vec<Point2<f64>> = std::iter::once(tip).chain((0..5).map(|k| on(0.7, k))).collect();
    assert!(!judge.is_correct_with_shapes(&regions, &inner, &[], &conics).unwrap());
    // The conic never stands in for the point role: the tip elsewhere is wrong.
    let far_tip: Vec<Point2<f64>> = std::iter::once(p(100.0, 75.0)).chain((0..5).map(|k| on(0.95, k))).collect();
    assert!(!judge.is_correct_with_shapes(&regions, &far_tip, &[], &conics).unwrap());
    assert!(vgs_eval::correct::conic_node_agrees(&conic, &on(0.95, 2), 3.0));
    assert!(!vgs_eval::correct::conic_node_agrees(&conic, &on(0.7, 2), 3.0));
}

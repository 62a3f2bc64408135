//! Keypoint repeatability under the camera and illumination settings, per task, against the
//! levels measured when this test was written (crate docs' table) minus a margin.

use nalgebra::Point2;
use vgs_eval::{map_point, repeatability, RepeatabilityConfig};
use vgs_sim::truth::frame_truth;
use vgs_sim::{build_scene, Demonstrator, Scene, SceneOptions, SceneSpec, Setting, Task};

const FRAMES: u32 = 96;
const SEED: u64 = 1;
const MARGIN: f64 = 0.1;

fn scene(task: Task, setting: Setting) -> Scene {
    let spec = SceneSpec { frames: FRAMES, ..SceneSpec::new(task, Demonstrator::Human, setting, SEED) };
    build_scene(&spec, &SceneOptions::default()).unwrap()
}

/// Measured repeatability (camera, illumination) per task, seed 1, 96 frames, every 6th
/// (the crate docs' table). Screw and Edge under the spotlight are near 0: it clips their role
/// regions to white.
const MEASURED: [(Task, f64, f64); 6] = [
    (Task::Sorting, 0.81, 0.90),
    (Task::Insertion, 0.67, 0.44),
    (Task::Folding, 0.76, 0.45),
    (Task::Screw, 0.63, 0.06),
    (Task::Edge, 0.44, 0.08),
    (Task::Rim, 0.87, 0.61),
];

#[test]
fn repeatability_stays_near_the_measured_levels() {
    let config = RepeatabilityConfig::default();
    let mut failures = Vec::new();
    for (task, camera, illumination) in MEASURED {
        let reference = scene(task, Setting::Default);
        for (setting, measured) in [(Setting::Camera, camera), (Setting::Illumination, illumination)] {
            let r = repeatability(&reference, &scene(task, setting), &config).unwrap();
            let fraction = r.fraction().unwrap_or(0.0);
            eprintln!(
                "{task:<10} {:<12} {:>4}/{:<4} = {fraction:.3} ({} in regions)",
                setting.name(),
                r.repeated,
                r.visible,
                r.in_regions
            );
            // The margin also covers the sampling noise of small counts (two binomial σ).
            let sigma = (measured * (1.0 - measured) / r.visible.max(1) as f64).sqrt();
            if r.visible < 20 || fraction < measured - MARGIN.max(2.0 * sigma) {
                failures
                    .push(format!("{task} {setting}: {fraction:.3} over {} keypoints, measured {measured}", r.visible));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn a_scene_repeats_itself_and_mismatched_scenes_are_refused() {
    let reference = scene(Task::Sorting, Setting::Default);
    let same = repeatability(&reference, &reference, &RepeatabilityConfig::default()).unwrap();
    assert!(same.visible > 20);
    assert_eq!(same.repeated, same.visible, "identical renders re-detect every keypoint");
    let other_seed = build_scene(
        &SceneSpec { frames: FRAMES, ..SceneSpec::new(Task::Sorting, Demonstrator::Human, Setting::Camera, SEED + 1) },
        &SceneOptions::default(),
    )
    .unwrap();
    assert!(repeatability(&reference, &other_seed, &RepeatabilityConfig::default()).is_err());
    let bad = RepeatabilityConfig { radius_px: f64::NAN, ..RepeatabilityConfig::default() };
    assert!(repeatability(&reference, &scene(Task::Sorting, Setting::Camera), &bad).is_err());
}

/// The geometric mapping sends each visible role point of the default render onto the same
/// role point of the moved camera's render (and leaves it in place under new lights).
#[test]
fn role_points_map_onto_themselves_across_settings() {
    for task in [Task::Sorting, Task::Insertion, Task::Folding] {
        let reference = scene(task, Setting::Default);
        for setting in [Setting::Camera, Setting::Illumination] {
            let other = scene(task, setting);
            let mut checked = 0;
            for frame in (0..FRAMES).step_by(8) {
                let (a, b) = (reference.render(frame), other.render(frame));
                let (ta, tb) = (frame_truth(&reference, frame, &a), frame_truth(&other, frame, &b));
                for (name, role) in &ta.roles {
                    let there = &tb.roles[name];
                    for (i, q) in role.points.iter().enumerate() {
                        if !(role.points_visible[i] && there.points_visible[i]) {
                            continue;
                        }
                        let Some(mapped) = map_point(&reference, &other, frame, &a, Point2::new(q[0], q[1])) else {
                            continue;
                        };
                        let truth = Point2::new(there.points[i][0], there.points[i][1]);
                        let error = (mapped.pixel - truth).norm();
                        // Role points sit on object corners, often on a silhouette, where the
                        // anchoring pixel's surface point lies up to a pixel diagonal away; the
                        // moved camera scales that (Sorting's fourth block corner: 1.61 px).
                        let limit = if setting == Setting::Illumination { 1e-9 } else { 2.0 };
                        // The anchor may be a nearer surface on a silhouette; skip those.
                        if mapped.object as usize
                            == reference.roles.iter().find(|r| &r.name == name).unwrap().object + 1
                        {
                            assert!(error <= limit, "{task} {setting} frame {frame} {name}[{i}]: {error:.2} px");
                            checked += 1;
                        }
                    }
                }
            }
            assert!(checked >= 5, "{task} {setting}: only {checked} role points checked");
        }
    }
}

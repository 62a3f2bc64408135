//! The front-end bar: on every task scene at N = 60 some candidate of each kernel is correct
//! on ≥ 95 % of the frames where its role points are visible.

use vgs_eval::{scene_coverage, ConicSource, CoverageConfig};
use vgs_sim::{build_scene, Demonstrator, SceneOptions, SceneSpec, Setting, Task};

const FRAMES: u32 = 75;
const SEED: u64 = 1;
const BAR: f64 = 0.95;

#[test]
fn every_kernel_of_every_task_is_covered_on_95_percent_of_visible_frames() {
    let config = CoverageConfig::default();
    assert_eq!(config.detector.max_keypoints, 60);
    let mut failures = Vec::new();
    for &task in Task::ALL {
        let spec = SceneSpec { frames: FRAMES, ..SceneSpec::new(task, Demonstrator::Human, Setting::Default, SEED) };
        let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
        let coverage = scene_coverage(&scene, &config).unwrap();
        assert_eq!(coverage.frames, FRAMES);
        assert_eq!(coverage.kernels.len(), scene.kernels.len());
        for k in &coverage.kernels {
            let fraction = k.fraction().unwrap_or(0.0);
            eprintln!("{task:<10} {} {:>3}/{:<3} = {:.3}", k.kind, k.covered_frames, k.visible_frames, fraction);
            // Enough frames are counted for the fraction to mean something.
            if k.visible_frames < FRAMES / 2 || fraction < BAR {
                failures.push(format!(
                    "{task} {}: {fraction:.3} of {} frames, missed {:?}",
                    k.kind, k.visible_frames, k.missed_frames
                ));
            }
        }
    }
    assert!(failures.is_empty(), "below the bar: {failures:#?}");
}

/// p2c from detected ellipses: the learner's Rim candidates (40 keypoints, each onto each
/// detected ellipse) hold the stylus tip onto the rim on most frames where the roles are
/// visible, where five of the learner's 10 keypoints never do (the cap is on).
#[test]
fn rim_ellipses_give_the_learner_a_correct_candidate() {
    let spec = SceneSpec { frames: 30, ..SceneSpec::new(Task::Rim, Demonstrator::Human, Setting::Default, SEED) };
    let scene = build_scene(&spec, &SceneOptions::default()).unwrap();
    let learner = |conic_source, keypoints| {
        let mut config = CoverageConfig { conic_source, candidates: Default::default(), ..CoverageConfig::default() };
        config.detector.max_keypoints = keypoints;
        let coverage = scene_coverage(&scene, &config).unwrap();
        let k = &coverage.kernels[0];
        eprintln!("rim p2c {conic_source:?}, {keypoints} keypoints: {}/{}", k.covered_frames, k.visible_frames);
        (k.fraction().unwrap_or(0.0), k.visible_frames)
    };
    let (ellipses, visible) = learner(ConicSource::Ellipses, 40);
    assert!(visible >= 15, "{visible}");
    assert!(ellipses >= 0.8, "{ellipses}");
    let (points, _) = learner(ConicSource::Points, 10);
    assert!(points < 0.2, "{points}");
}

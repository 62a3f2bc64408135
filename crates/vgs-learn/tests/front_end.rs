//! The front end's p2l candidates from keypoints onto detected segments
//! (`source = "keypoints+segments"`).
mod common;

use vgs_geometry::{kernel_error, KernelKind};
use vgs_learn::data::{FrontEnd, FrontEndConfig};
use vgs_learn::{PointSource, Skill};
use vgs_sim::{Setting, Task};

#[test]
fn p2l_pairs_keypoints_with_segments_and_holds_the_truth_at_the_goal() {
    let mut skill = Skill::builtin("edge").unwrap();
    skill.kernels[0].source = PointSource::KeypointsSegments;
    skill.kernels[0].max_points = 60;
    let video = common::render(Task::Edge, Setting::Default, 1, 20, 640, 480);
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill).unwrap();
    let last = video.images.len() - 1;
    let frame = front.frame(&video.images[last]).unwrap().remove(0);
    let n = frame.points.len();
    assert!(n > 60, "keypoints and segment endpoints: {n}");
    // Keypoints come first, then the endpoints of ≤ 30 segments, two each.
    let first_end = frame.candidates.chunks_exact(3).map(|c| c[1] as usize).min().unwrap();
    assert!((n - first_end) % 2 == 0 && (n - first_end) / 2 <= 30, "{first_end} of {n}");
    for (c, idx) in frame.candidates.chunks_exact(3).enumerate() {
        assert!((idx[0] as usize) < first_end && idx[2] == idx[1] + 1 && (idx[1] as usize - first_end) % 2 == 0);
        let points = frame.candidate_points(c);
        let e = kernel_error(KernelKind::P2l, &points).unwrap();
        assert!((e.norm() as f32 - frame.norms[c]).abs() < 1e-3);
    }
    assert!(frame.len() <= first_end * (n - first_end) / 2);
    let correct = (0..frame.len()).filter(|&c| video.correct(last, 0, &frame.candidate_points(c))).count();
    assert!(correct > 0, "no keypoint onto the ruler's edge segment at the goal");
}

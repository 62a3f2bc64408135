//! Diagnostic: per 10th demo frame, the number of candidates, how many are correct by the
//! region test, the smallest correct error and the mean error; saves three frames to /tmp.
//! `cargo run --release -p vgs-learn --example demo_truth -- [task] [setting]`; knobs `SEED` (the
//! video's scene seed, default 1), `STEP` (frames between lines), `LIST=n` (each line's first n
//! correct candidates), `POINTS=1` (keypoint dump),
//! and the front-end knobs of `common::front_end_from_knobs` (`PATCH`, `NMS`, `CENTREPATCH`,
//! `LCNPATCH`, `ELLROBUST`).
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Sorting);
    let setting: Setting = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(Setting::Default);
    let skill = Skill::builtin(task.name()).unwrap();
    let video = common::render(task, setting, common::env("SEED", 1), 150, 640, 480);
    let mut front = FrontEnd::new(&common::front_end_from_knobs(), &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    for k in 0..skill.kernels.len() {
        for (t, f) in demo.kernel_frames(k).iter().enumerate().step_by(common::env("STEP", 10)) {
            let correct: Vec<f32> =
                (0..f.len()).filter(|&c| video.correct(t, k, &f.candidate_points(c))).map(|c| f.norms[c]).collect();
            let mean: f32 = f.norms.iter().sum::<f32>() / f.len().max(1) as f32;
            // Candidates whose points touch each role's region (of the roles or an alternative).
            let mut touching = [0usize; 2];
            // For p2l / p2c: node 0 is the point role, nodes 1.. the line or conic role.
            let (mut point_ok, mut rest_ok) = (0, 0);
            let labels = &video.kernels[k].1[0];
            for c in 0..f.len() {
                let pts = f.candidate_points(c);
                point_ok += usize::from(video.near_label(t, &pts[0], labels[0]));
                rest_ok += usize::from(pts[1..].iter().all(|p| video.near_label(t, p, labels[labels.len() - 1])));
                let hit = video.roles_hit(t, k, &pts);
                for (r, slot) in touching.iter_mut().enumerate() {
                    *slot += usize::from(hit.get(r) == Some(&true));
                }
            }
            // LIST=n: the first n correct candidates' points and errors.
            for c in (0..f.len()).filter(|&c| video.correct(t, k, &f.candidate_points(c))).take(common::env("LIST", 0))
            {
                let pts: Vec<String> =
                    f.candidate_points(c).iter().map(|p| format!("({:.0},{:.0})", p.x, p.y)).collect();
                println!("  correct {c}: {} |E| {:.1}", pts.join(" "), f.norms[c]);
            }
            let mn = correct.iter().cloned().fold(f32::INFINITY, f32::min);
            println!(
                "k{k} t{t}: pts {} cands {} correct {} min|E| {:.1} mean all {:.1} touching role 0 / 1: {:?}; node 0 in role 0 {point_ok}, nodes 1.. in the last role {rest_ok}",
                f.points.len(),
                f.len(),
                correct.len(),
                mn,
                mean,
                touching
            );
        }
    }
    // POINTS=1: kernel 0's keypoint nodes of every frame, one JSON line each (for offline checks).
    if std::env::var("POINTS").is_ok() {
        for (t, f) in demo.kernel_frames(0).iter().enumerate() {
            let pts: Vec<[f64; 2]> = f.points[..f.fitted_from()].iter().map(|p| [p.x, p.y]).collect();
            println!("POINTS {t} {}", serde_json::to_string(&pts).unwrap_or_default());
        }
    }
    video.images[75].save("/tmp/frame75.png").unwrap();
    video.images[0].save("/tmp/frame0.png").unwrap();
    video.images[149].save("/tmp/frame149.png").unwrap();
}

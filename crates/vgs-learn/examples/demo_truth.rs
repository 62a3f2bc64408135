//! Diagnostic: per 10th demo frame, the number of candidates, how many are correct by the
//! region test, the smallest correct error and the mean error; saves three frames to /tmp.
//! `cargo run --release -p vgs-learn --example demo_truth -- [task] [setting]`
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Sorting);
    let setting: Setting = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(Setting::Default);
    let skill = Skill::builtin(task.name()).unwrap();
    let video = common::render(task, setting, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    for k in 0..skill.kernels.len() {
        for (t, f) in demo.kernel_frames(k).iter().enumerate().step_by(10) {
            let correct: Vec<f32> =
                (0..f.len()).filter(|&c| video.correct(t, k, &f.candidate_points(c))).map(|c| f.norms[c]).collect();
            let mean: f32 = f.norms.iter().sum::<f32>() / f.len().max(1) as f32;
            let mn = correct.iter().cloned().fold(f32::INFINITY, f32::min);
            println!(
                "k{k} t{t}: pts {} cands {} correct {} min|E| {:.1} mean all {:.1}",
                f.points.len(),
                f.len(),
                correct.len(),
                mn,
                mean
            );
        }
    }
    video.images[75].save("/tmp/frame75.png").unwrap();
    video.images[0].save("/tmp/frame0.png").unwrap();
    video.images[149].save("/tmp/frame149.png").unwrap();
}

//! Diagnostic for the tracked reward (`vgs_learn::motion`): per transition of the rendered
//! demo, how many correct candidates (region test) exist, how many were followed by KLT, their
//! mean change `Δφ` next to the mean over all followed candidates, and the demo total of `Δφ`
//! of the best-shrinking correct candidate.
//! `cargo run --release -p vgs-learn --example tracked_truth -- [task] [gap]` (`CHAINED=1`: the
//! chained tracks of `vgs_learn::chain`, for long gaps).
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::motion::tracked_norms;
use vgs_learn::objective::{ErrorScale, TransitionChanges};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Sorting);
    let gap: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(2);
    let skill = Skill::builtin(task.name()).unwrap();
    let video = common::render(task, Setting::Default, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let frames = demo.kernel_frames(0);
    let pairs: Vec<(usize, usize)> = (0..frames.len() - gap).map(|t| (t, t + gap)).collect();
    let t0 = std::time::Instant::now();
    let mut klt = vgs_vision::KltConfig::default();
    if let Some(w) = std::env::var("WIN").ok().and_then(|s| s.parse().ok()) {
        klt.window_radius = w;
    }
    if let Some(r) = std::env::var("RES").ok().and_then(|s| s.parse().ok()) {
        klt.max_residual = r;
    }
    // CHAINED=1: the chained tracks of `vgs_learn::chain` instead of direct KLT.
    let tracked = if std::env::var("CHAINED").is_ok() {
        vgs_learn::chain::chained_norms(
            skill.kernels[0].kind,
            &frames,
            &demo.grays,
            &pairs,
            &klt,
            &vgs_learn::objective::ObjectiveConfig::default().for_settings(&skill.kernels[0]).track_rules(),
        )
    } else {
        tracked_norms(skill.kernels[0].kind, &frames, &demo.grays, &pairs, &klt)
    };
    println!("tracked {} transitions in {:.1} s", pairs.len(), t0.elapsed().as_secs_f64());
    let scale = match std::env::var("FLOOR").ok().and_then(|s| s.parse().ok()) {
        Some(f) if f < 0.0 => ErrorScale::Pixels,
        Some(f) => ErrorScale::Log { floor_px: f, closed_px: 0.0 },
        None => ErrorScale::Log { floor_px: 10.0, closed_px: 0.0 },
    };
    let mut ranks = Vec::new();
    let (mut sum_true, mut sum_all) = (0.0, 0.0);
    for (i, &(a, b)) in pairs.iter().enumerate() {
        let ch = TransitionChanges::new(frames[a], frames[b], &tracked[i], scale);
        let f = frames[a];
        let correct: Vec<usize> = (0..f.len()).filter(|&c| video.correct(a, 0, &f.candidate_points(c))).collect();
        let followed_true: Vec<f32> =
            correct.iter().filter(|&&c| tracked[i].forward[c].is_finite()).map(|&c| ch.forward[c]).collect();
        let followed_all: Vec<f32> =
            (0..f.len()).filter(|&c| tracked[i].forward[c].is_finite()).map(|c| ch.forward[c]).collect();
        let mean = |v: &[f32]| if v.is_empty() { f32::NAN } else { v.iter().sum::<f32>() / v.len() as f32 };
        let best_true = followed_true.iter().cloned().fold(f32::INFINITY, f32::min);
        let min_all = followed_all.iter().cloned().fold(f32::INFINITY, f32::min);
        // Rank of the best true change among all followed changes (1 = most shrinking).
        let rank = followed_all.iter().filter(|&&d| d < best_true).count() + 1;
        if best_true.is_finite() {
            sum_true += f64::from(best_true);
            if best_true < -1e-3 {
                ranks.push(rank as f64 / followed_all.len() as f64);
            }
        }
        sum_all += f64::from(mean(&followed_all));
        if (76..=120).contains(&a) && a % 2 == 0 {
            println!(
                "t{a:3}: cands {:4} followed {:4} | correct {:2} followed {:2} | Δ true best {:+.3} mean {:+.3} | all mean {:+.4} min {:+.3} | rank {rank}",
                f.len(),
                followed_all.len(),
                correct.len(),
                followed_true.len(),
                best_true,
                mean(&followed_true),
                mean(&followed_all),
                min_all
            );
        }
    }
    ranks.sort_by(f64::total_cmp);
    println!(
        "moving transitions {}: rank fraction of the best true change, quartiles {:.3} {:.3} {:.3}",
        ranks.len(),
        ranks.get(ranks.len() / 4).unwrap_or(&f64::NAN),
        ranks.get(ranks.len() / 2).unwrap_or(&f64::NAN),
        ranks.get(3 * ranks.len() / 4).unwrap_or(&f64::NAN)
    );
    println!("demo totals: best true Δ {sum_true:.2}, mean of all {sum_all:.2}");
}

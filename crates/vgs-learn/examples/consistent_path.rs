//! Oracle for a *consistent* selection: with candidates linked across transitions by KLT (each
//! point followed into the next frame and matched to a detection there), the best hard selection
//! path over the demo maximises `Σ_t −tanh(β·Δ_{s_t})` minus `ALPHA` per switch of association
//! (Viterbi). Prints the share of the path's frames that are correct by the region test, the
//! path's total against the best path restricted to correct candidates.
//! Without a switch penalty this is the per-frame optimum; with a large one, the best single
//! association followed through the demo. A switch is forced where tracking loses the
//! association, so the correct-only path pays for every tracking loss of the truth; `SHOW=1`
//! prints the path every 10 frames.
//! `cargo run --release -p vgs-learn --example consistent_path` (knobs `BETA` 0.1, `LOGR` −1
//! (< 0: pixels), `ALPHA` 0.5, `GAP` 2, `FB` 1 px and `DET` 1.5 px (the forward–backward and
//! detection tolerances of `vgs_learn::motion::follow`)); links are
//! `vgs_learn::motion::candidate_links`.
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::objective::{ErrorScale, TransitionChanges};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};
use vgs_vision::klt::Pyramid;

use common::env;

fn main() {
    let task = Task::Sorting;
    let skill = Skill::builtin(task.name()).unwrap();
    let video = common::render(task, Setting::Default, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&FrontEndConfig::default(), &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let frames = demo.kernel_frames(0);
    let (beta, floor, alpha): (f32, f64, f32) = (env("BETA", 0.1), env("LOGR", -1.0), env("ALPHA", 0.5));
    let gap: usize = env("GAP", 2);
    let scale = if floor < 0.0 { ErrorScale::Pixels } else { ErrorScale::Log { floor_px: floor, closed_px: 0.0 } };
    let klt = vgs_vision::KltConfig::default();
    let pyr: Vec<Pyramid> = demo.grays.iter().map(|g| Pyramid::new(g, klt.levels)).collect();
    let n = frames.len();
    // Per frame t (with t + gap < n): reward per candidate and the candidate map into t + gap.
    let mut reward: Vec<Vec<f32>> = frames.iter().map(|f| vec![0.0; f.len()]).collect();
    let mut link: Vec<Vec<Option<usize>>> = frames.iter().map(|f| vec![None; f.len()]).collect();
    for t in 0..n - gap {
        let (a, b) = (frames[t], frames[t + gap]);
        let moved = follow_with(&a.points, &b.points, &pyr[t], &pyr[t + gap], &klt, env("FB", 1.0), env("DET", 1.5));
        if std::env::var("WHY").is_ok() {
            // Why correct candidates of t are not linked: per point, lost by KLT or the distance
            // to the nearest detection of t + gap.
            let mut notes = Vec::new();
            for c in 0..a.len() {
                if !video.correct(t, 0, &a.candidate_points(c)) {
                    continue;
                }
                let p = a.candidate(c).unwrap();
                let why: Vec<String> = p
                    .iter()
                    .map(|&i| match moved[i as usize] {
                        None => "lost".to_string(),
                        Some(m) => {
                            let d = b.points.iter().map(|q| nalgebra::distance(&m, q)).fold(f64::INFINITY, f64::min);
                            format!("{d:.1}")
                        }
                    })
                    .collect();
                notes.push(why.join("/"));
            }
            println!("t{t}: {}", notes.join(" "));
        }
        let norms = vgs_learn::motion::moved_norms(skill.kernels[0].kind, a, &moved);
        let tracked =
            vgs_learn::motion::TrackedNorms { forward: norms, backward: vec![f32::NAN; b.len()], links: vec![] };
        let ch = TransitionChanges::new(a, b, &tracked, scale);
        for (r, d) in reward[t].iter_mut().zip(&ch.forward) {
            *r = -(beta * d).tanh();
        }
        for (j, k) in vgs_learn::motion::candidate_links(skill.kernels[0].kind, a, b, &moved) {
            link[t][j as usize] = Some(k as usize);
        }
    }
    let correct: Vec<Vec<bool>> = (0..n)
        .map(|t| (0..frames[t].len()).map(|c| video.correct(t, 0, &frames[t].candidate_points(c))).collect())
        .collect();
    for only_true in [false, true] {
        let (mut hits, mut total, mut frames_on, mut switches, mut linked) = (0, 0.0f32, 0, 0, 0);
        for start in 0..gap {
            let chain: Vec<usize> = (start..n).step_by(gap).collect();
            let allowed = |t: usize, c: usize| !only_true || correct[t][c];
            let neg = f32::NEG_INFINITY;
            let mut value: Vec<Vec<f32>> = Vec::new();
            let mut back: Vec<Vec<Option<usize>>> = Vec::new();
            for (i, &t) in chain.iter().enumerate() {
                let m = frames[t].len();
                let mut v = vec![neg; m];
                let mut bk = vec![None; m];
                if i == 0 {
                    for c in 0..m {
                        if allowed(t, c) {
                            v[c] = reward[t][c];
                        }
                    }
                } else {
                    let prev_t = chain[i - 1];
                    let pv = &value[i - 1];
                    let (best_prev, best_v) =
                        pv.iter()
                            .enumerate()
                            .fold((None, neg), |acc, (j, &x)| if x > acc.1 { (Some(j), x) } else { acc });
                    let mut carried = vec![(neg, None); m];
                    for j in 0..pv.len() {
                        if let Some(k) = link[prev_t][j] {
                            if pv[j] > carried[k].0 {
                                carried[k] = (pv[j], Some(j));
                            }
                        }
                    }
                    for c in 0..m {
                        if !allowed(t, c) {
                            continue;
                        }
                        let (stay, from) = carried[c];
                        let (base, from) =
                            if stay >= best_v - alpha { (stay, from) } else { (best_v - alpha, best_prev) };
                        if base > neg {
                            v[c] = base + reward[t][c];
                            bk[c] = from;
                        }
                    }
                }
                value.push(v);
                back.push(bk);
            }
            let last = value.len() - 1;
            let mut cur = value[last].iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).map(|(c, _)| c);
            total += cur.map(|c| value[last][c]).unwrap_or(f32::NAN);
            for i in (0..chain.len()).rev() {
                let Some(c) = cur else { break };
                let t = chain[i];
                frames_on += 1;
                if start == 0 && t % 10 == 0 && std::env::var("SHOW").is_ok() {
                    let q = frames[t].candidate_points(c);
                    println!(
                        "  t{t}: ({:.0},{:.0})-({:.0},{:.0}) E{:.0} r{:.2}{}",
                        q[0].x,
                        q[0].y,
                        q[1].x,
                        q[1].y,
                        frames[t].norms[c],
                        reward[t][c],
                        if correct[t][c] { " *" } else { "" }
                    );
                }
                if correct[t][c] {
                    hits += 1;
                }
                let prev = back[i][c];
                if i > 0 {
                    match prev {
                        Some(j) if link[chain[i - 1]][j] == Some(c) => linked += 1,
                        _ => switches += 1,
                    }
                }
                cur = prev;
            }
        }
        println!(
            "{}: total {total:.2}, frames {frames_on}, correct {hits} ({:.0} %), switches {switches}, linked steps {linked}",
            if only_true { "best path on correct candidates" } else { "best path" },
            100.0 * hits as f64 / frames_on.max(1) as f64
        );
    }
}

/// `vgs_learn::motion::follow` with its two tolerances as parameters.
fn follow_with(
    points: &[vgs_geometry::Point2<f64>],
    detected: &[vgs_geometry::Point2<f64>],
    from: &Pyramid,
    to: &Pyramid,
    config: &vgs_vision::KltConfig,
    fb: f32,
    det: f64,
) -> Vec<Option<vgs_geometry::Point2<f64>>> {
    let start: Vec<(f32, f32)> = points.iter().map(|p| (p.x as f32, p.y as f32)).collect();
    let there = vgs_vision::klt::track_points(from, to, &start, config);
    let moved: Vec<(f32, f32)> = there.iter().map(|t| (t.x, t.y)).collect();
    let back = vgs_vision::klt::track_points(to, from, &moved, config);
    start
        .iter()
        .zip(there.iter().zip(&back))
        .map(|(&(x, y), (ahead, behind))| {
            let round_trip = (behind.x - x).hypot(behind.y - y);
            let estimate = vgs_geometry::Point2::new(f64::from(ahead.x), f64::from(ahead.y));
            if ahead.is_tracked() && behind.is_tracked() && round_trip <= fb {
                return Some(estimate);
            }
            let own = vgs_geometry::Point2::new(f64::from(x), f64::from(y));
            [estimate, own].into_iter().find_map(|guess| {
                detected
                    .iter()
                    .map(|p| (nalgebra::distance(p, &guess), p))
                    .filter(|(d, _)| *d <= det)
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .map(|(_, p)| *p)
            })
        })
        .collect()
}

//! Diagnostic: does a *longer* tracked horizon single out the true association per frame?
//!
//! Every keypoint of frame `t` is followed frame by frame (`vgs_learn::motion::follow`, the
//! trainer's forward–backward check and detection rescue) for up to `H` frames. A candidate's
//! credit is `φ(‖E_t‖) − φ(‖E_s‖)`, `s` the last frame its points all survive (`φ = ln(e +
//! LOGR)`), zero when it survives no step. Prints, for each `H`, the rank of the best correct
//! candidate by credit (quartiles over the demo's frames with one) and how often the truth
//! survives the full horizon. `cargo run --release -p vgs-learn --example horizon -- [task]`
//! (knobs `HS` "1,5,15,40", `LOGR` 3, `LAST` 0: frames before the end kept out of the credit).
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_geometry::{kernel_error, Point2};
use vgs_learn::chain::{ncc, window};
use vgs_learn::data::{Demo, FrontEnd, FrontEndConfig};
use vgs_learn::skill::Skill;
use vgs_sim::{Setting, Task};
use vgs_vision::klt::Pyramid;
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
use common::env;
fn main() {
    let task: Task = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(Task::Sorting);
    let mut skill = Skill::builtin(task.name()).unwrap();
    common::feature_sources_from_knobs(&mut skill);
    let kind = skill.kernels[0].kind;
    let k = kind.spec().node_count();
    let fc = FrontEndConfig::default();
    let video = common::render(task, Setting::Default, 1, 150, 640, 480);
    let mut front = FrontEnd::new(&fc, &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let frames = demo.kernel_frames(0);
    let klt = vgs_vision::KltConfig::default();
    let pyramids: Vec<Pyramid> = demo.grays.iter().map(|g| Pyramid::new(g, klt.levels)).collect();
    let floor: f64 = env("LOGR", 3.0);
    let hs: Vec<usize> = env("HS", "1,5,15,40".to_string()).split(',').filter_map(|s| s.parse().ok()).collect();
    let n = frames.len();
    // HINGE=h: errors below h px count as closed (φ(e) = ln(max(e, h) + LOGR)).
    let hinge: f64 = env("HINGE", 0.0);
    let phi = |e: f64| (e.max(hinge) + floor).ln();
    let ncc_min: f64 = env("NCC", -2.0);
    let full = std::env::var("FULL").is_ok();
    let (ncc_all, cover_zero) = (std::env::var("NCCALL").is_ok(), std::env::var("COVERZERO").is_ok());
    let (static_lost_px, cover_back): (f64, usize) = (env("STATICLOST", -1.0), env("COVERBACK", 0));
    for &h in &hs {
        let mut ranks = Vec::new();
        let mut survived = 0;
        for t in 0..n.saturating_sub(1) {
            let f = frames[t];
            if f.is_empty() {
                continue;
            }
            // Per point, its position at each later step while it is followed.
            let mut tracks: Vec<Vec<Point2<f64>>> = f.points.iter().map(|p| vec![*p]).collect();
            let mut current: Vec<Option<Point2<f64>>> = f.points.iter().map(|p| Some(*p)).collect();
            let mut ended_covered = vec![false; f.points.len()];
            for s in t + 1..(t + 1 + h).min(n) {
                let alive: Vec<usize> = (0..current.len()).filter(|&i| current[i].is_some()).collect();
                if alive.is_empty() {
                    break;
                }
                let pts: Vec<Point2<f64>> = alive.iter().filter_map(|&i| current[i]).collect();
                let moved = vgs_learn::motion::follow(&pts, &frames[s].points, &pyramids[s - 1], &pyramids[s], &klt);
                for (&i, m) in alive.iter().zip(moved) {
                    // NCC=x: a point that was still on its first step is covered once its
                    // window no longer matches its first frame's (NCC below x): the track ends.
                    let covered = m.is_some_and(|p| {
                        let still = tracks[i].len() >= 2 && nalgebra::distance(&tracks[i][1], &tracks[i][0]) < 0.5;
                        let checked = still || ncc_all;
                        checked
                            && ncc_min > -1.0
                            && ncc(&window(&demo.grays[t], &tracks[i][0]), &window(&demo.grays[s], &p)) < ncc_min
                    });
                    ended_covered[i] |= covered;
                    current[i] = if covered { None } else { m };
                    if let Some(p) = current[i] {
                        tracks[i].push(p);
                    }
                }
            }
            let credit: Vec<f64> = f
                .candidates
                .chunks_exact(k)
                .map(|idx| {
                    let steps = idx.iter().map(|&i| tracks[i as usize].len()).min().unwrap_or(1) - 1;
                    // FULL=1: only candidates whose points all survive the whole horizon count.
                    if steps == 0 || full && steps < h.min(n - 1 - t) {
                        return 0.0;
                    }
                    // COVERZERO: a candidate one of whose points got covered earns nothing;
                    // COVERBACK=k: it is measured k frames before the cover instead.
                    // STATICLOST=d: so is one with a point that ended (lost or covered) before the
                    // horizon while within d px of where it started: a still point is lost only
                    // when something covers it.
                    let static_lost = |i: usize| {
                        let tr = &tracks[i];
                        static_lost_px >= 0.0
                            && tr.len() - 1 < h.min(n - 1 - t)
                            && nalgebra::distance(&tr[tr.len() - 1], &tr[0]) <= static_lost_px
                    };
                    let covered = idx.iter().any(|&i| ended_covered[i as usize] || static_lost(i as usize));
                    if covered && cover_zero {
                        return 0.0;
                    }
                    let steps = if covered { steps.saturating_sub(cover_back) } else { steps };
                    if steps == 0 {
                        return 0.0;
                    }
                    let at = |s: usize| -> Option<f64> {
                        let p: Vec<Point2<f64>> = idx.iter().map(|&i| tracks[i as usize][s]).collect();
                        kernel_error(kind, &p).ok().map(|e| e.norm())
                    };
                    match (at(0), at(steps)) {
                        (Some(a), Some(b)) => phi(a) - phi(b),
                        _ => 0.0,
                    }
                })
                .collect();
            let truth: Vec<usize> = (0..f.len()).filter(|&c| video.correct(t, 0, &f.candidate_points(c))).collect();
            let Some(&best) = truth.iter().max_by(|&&a, &&b| credit[a].total_cmp(&credit[b])) else { continue };
            let steps = f.candidate(best).unwrap().iter().map(|&i| tracks[i as usize].len()).min().unwrap_or(1) - 1;
            if steps >= h.min(n - 1 - t) {
                survived += 1;
            }
            ranks.push(credit.iter().filter(|&&c| c > credit[best]).count() + 1);
            if std::env::var("DUMP").is_ok() && t % 16 == 0 {
                let mut order: Vec<usize> = (0..f.len()).collect();
                order.sort_by(|&a, &b| credit[b].total_cmp(&credit[a]));
                let show = |c: usize| {
                    let idx = f.candidate(c).unwrap();
                    let steps = idx.iter().map(|&i| tracks[i as usize].len()).min().unwrap_or(1) - 1;
                    let pts: Vec<String> = idx
                        .iter()
                        .map(|&i| {
                            let (a, b) = (tracks[i as usize][0], tracks[i as usize][steps]);
                            format!("({:.0},{:.0})→({:.0},{:.0})", a.x, a.y, b.x, b.y)
                        })
                        .collect();
                    format!("{} s{steps} c{:.2}{}", pts.join("-"), credit[c], if truth.contains(&c) { "*" } else { "" })
                };
                let top: Vec<String> = order[..6].iter().map(|&c| show(c)).collect();
                println!("t{t}: {}\n   truth {}", top.join(" | "), show(best));
            }
        }
        ranks.sort();
        let q = |x: usize| ranks.get(x * ranks.len() / 4).copied().unwrap_or(0);
        println!(
            "H {h}: truth rank quartiles {} {} {} (frames {}), truth survives the horizon on {survived}",
            q(1),
            q(2),
            q(3),
            ranks.len(),
        );
    }
}

//! Diagnostic: the trainer's own chained credit, per demo frame and side of a transition.
//!
//! Builds the transitions, the chained changes and the still-transition filter as
//! `vgs_learn::train` does (default [`TrainConfig`]; kernel 0), then for every 10th frame
//! prints, for the moving transitions that start there (forward credit) and that end there
//! (backward credit), the rank of the best correct candidate by credit `−Δ_j` (with its points
//! and credit) and the best-credited candidate's points. Every track follows colour where the
//! front end's `COLOURTRACK=1` asks for it, as in training. Shows which frames the objective
//! can teach and what it teaches there.
//! `cargo run --release -p vgs-learn --example trainer_credit -- [task]` (knobs `STEP`, default
//! 10; `FROMSTART=1`: also a transition from the first frame to every frame beyond the gap,
//! and the second-frame lines show those; the front-end knobs of
//! `common::front_end_from_knobs`; `PROBE=t`: instead, for up to four correct candidates of
//! frame `t`, their backward chained `‖E‖` over gaps 1, 5, …, 45 and the frame where each of
//! their points' backward tracks ends — which point's track stops a goal frame's credit;
//! `FOLLOW=1`: also, for frames 0, 30 and 60, where the forward tracks of the truth's and the
//! top's points end when followed to the demo's end (past the trainer's horizon);
//! `IDS=1`: instead, the forward-pass identities of frame 0's best-credited correct
//! candidate's points, and on frames 90, 100, …, which detections carry them and the
//! identities of the points of that frame's correct candidates (does the association reach the
//! goal frames?);
//! `REANCHOR=d`: `ObjectiveConfig::cover_reanchor_px`, which kernels with a line role
//! ignore, as in training; `DEMO=s`: the demo of render seed `s`, default 1).
#[path = "../tests/common/mod.rs"]
mod common;
use vgs_learn::data::{Demo, FrontEnd};
use vgs_learn::objective::TransitionChanges;
use vgs_learn::skill::Skill;
use vgs_learn::train::{moving_transitions_in_groups, transitions, TrainConfig};
use vgs_sim::{Setting, Task};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task: Task = args.first().map(|s| s.parse().unwrap()).unwrap_or(Task::Insertion);
    let skill = Skill::builtin(task.name()).unwrap();
    let demo_seed: u64 = std::env::var("DEMO").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let video = common::render(task, Setting::Default, demo_seed, 150, 640, 480);
    let mut front = FrontEnd::new(&common::front_end_from_knobs(), &skill).unwrap();
    let demo = Demo::from_images(video.images.clone(), &mut front, &mut |_| {}).unwrap();
    let mut config = TrainConfig::default();
    if let Some(d) = std::env::var("REANCHOR").ok().and_then(|s| s.parse().ok()) {
        config.objective.cover_reanchor_px = d;
    }
    let k = 0;
    let frames = demo.kernel_frames(k);
    let objective = config.objective.for_settings(&skill.kernels[k]);
    if let Some(t) = std::env::var("PROBE").ok().and_then(|s| s.parse::<usize>().ok()) {
        probe(t.clamp(45, frames.len().saturating_sub(1).max(45)), &frames, &demo, &video, &skill, &objective);
        return;
    }
    // IDS=1: the forward-pass identities of frame 0's best-credited correct candidate's
    // points, and on frames 90, 100, …: the detections carrying them and the detected points
    // of that frame's correct candidates, with their identities.
    if std::env::var("IDS").is_ok_and(|v| v == "1") {
        identity_report(skill.kernels[k].kind, &frames, &demo, &video, &objective, config.max_frame_gap);
        return;
    }
    let mut pairs = transitions(&frames, config.frame_gap..=config.max_frame_gap);
    // FROMSTART=1: also every frame's transition from the demo's first frame.
    let from_start = std::env::var("FROMSTART").is_ok_and(|v| v == "1");
    let ordinary = pairs.len();
    if from_start {
        pairs.extend(vgs_learn::train::from_start_transitions(&frames, config.max_frame_gap));
    }
    // As the trainer (on colour where the front end tracks on colour), with the association
    // fit where the kernel has it (ASSOCFIT=0: each candidate's own credit); the credit shown
    // is then the association's, 0 on frames it does not fit.
    let mut objective = objective;
    if std::env::var("ASSOCFIT").is_ok_and(|v| v == "0") {
        objective.association_fit = false;
    }
    // ACARRY=0: without the association fit's carried extension.
    if std::env::var("ACARRY").is_ok_and(|v| v == "0") {
        objective.association_carry = false;
    }
    let mut changes = vgs_learn::train::tracked_changes(
        &demo,
        skill.kernels[k].kind,
        &frames,
        &pairs,
        &objective,
        vgs_learn::objective::RewardForm::Chained,
    )
    .unwrap();
    // As the trainer: the from-start transitions' still test among themselves, on the
    // candidates' own changes.
    let moving = moving_transitions_in_groups(&changes, ordinary);
    for c in &mut changes {
        if let Some((f, b)) = c.fit.take() {
            c.forward = if f.is_empty() { vec![0.0; c.forward.len()] } else { f };
            c.backward = if b.is_empty() { vec![0.0; c.backward.len()] } else { b };
        }
    }
    println!("{} transitions, {} moving", pairs.len(), moving.len());
    // Rank (1-based) of the best correct candidate by credit −d, and the top candidate.
    let describe = |t: usize, credit: &[f32]| -> String {
        let f = frames[t];
        let order = by_credit(credit);
        let rank = order.iter().position(|&c| video.correct(t, k, &f.candidate_points(c)));
        let top = order[0];
        let p = f.candidate_points(top);
        let truth = rank.map(|r| order[r]);
        let truth = truth.map_or("-".into(), |c| {
            let q = f.candidate_points(c);
            format!("({:.0},{:.0})-({:.0},{:.0}) {:.2}", q[0].x, q[0].y, q[1].x, q[1].y, -credit[c])
        });
        format!(
            "truth rank {} {truth} | top ({:.0},{:.0})-({:.0},{:.0}) credit {:.2} |E| {:.1}",
            rank.map(|r| (r + 1).to_string()).unwrap_or("-".into()),
            p[0].x,
            p[0].y,
            p[1].x,
            p[1].y,
            -credit[top],
            f.norms[top]
        )
    };
    // FOLLOW=1: where the forward tracks of the truth's and the top's points end (frames 0,
    // 30, 60), and the path of frame 0's best correct candidate every 5 frames.
    if std::env::var("FOLLOW").is_ok_and(|v| v == "1") {
        follow_report(&frames, &demo, &video, &pairs, &changes, &moving, &objective);
    }
    let step = common::env("STEP", 10);
    for t in (0..frames.len()).step_by(step) {
        let ahead = moving.iter().find(|&&i| pairs[i].0 == t);
        // With FROMSTART the second-frame line shows the transition from the first frame.
        let wanted = |i: usize| if from_start && t > config.frame_gap { i >= ordinary } else { i < ordinary };
        let behind = moving.iter().find(|&&i| pairs[i].1 == t && wanted(i));
        let a = ahead.map(|&i| describe(t, &changes[i].forward)).unwrap_or("not trained".into());
        let b = behind.map(|&i| describe(t, &changes[i].backward)).unwrap_or("not trained".into());
        println!("t{t:3} first frame: {a}\n     second frame: {b}");
    }
}

/// Candidate indices, best credit (most negative change) first.
fn by_credit(credit: &[f32]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..credit.len()).collect();
    order.sort_by(|&x, &y| credit[x].total_cmp(&credit[y]));
    order
}

/// The first `n` demo frames' pyramids as the trainer's KLT sees them (on colour where the
/// demo kept its opponent channels).
fn tracking_pyramids(demo: &Demo, n: usize, levels: usize) -> Vec<vgs_vision::klt::Pyramid> {
    (0..n).map(|t| vgs_learn::motion::tracking_pyramid(&demo.grays[t], demo.opponent.get(t), levels)).collect()
}

/// `FOLLOW=1`: for frames 0, 30 and 60, the three best correct and the three best-credited
/// candidates of the forward transition starting there, with where each point's forward
/// track ends (frame, position); for frame 0's best correct candidate, its points' paths.
fn follow_report(
    frames: &[&vgs_learn::data::KernelFrame],
    demo: &Demo,
    video: &common::Rendered,
    pairs: &[(usize, usize)],
    changes: &[TransitionChanges],
    moving: &[usize],
    objective: &vgs_learn::objective::ObjectiveConfig,
) {
    let (k, n) = (0, frames.len());
    let klt = vgs_vision::KltConfig::default();
    let pyramids = tracking_pyramids(demo, n, klt.levels);
    let ahead: Vec<usize> = (0..n).collect();
    let fwd =
        vgs_learn::chain::Tracks::build(frames, &demo.grays, &pyramids, &ahead, n, &klt, &objective.track_rules());
    for t in [0usize, 30, 60] {
        let Some(&i) = moving.iter().find(|&&i| pairs[i].0 == t) else { continue };
        let (credit, f) = (&changes[i].forward, frames[t]);
        let order = by_credit(credit);
        let correct = order.iter().copied().filter(|&c| video.correct(t, k, &f.candidate_points(c)));
        let listed: Vec<(&str, usize)> =
            correct.take(3).map(|c| ("truth", c)).chain(order.iter().take(3).map(|&c| ("top", c))).collect();
        for &(label, c) in &listed {
            let ends: Vec<String> = f
                .candidate(c)
                .unwrap_or(&[])
                .iter()
                .map(|&p| {
                    let q = f.points[p as usize];
                    let end = fwd.reach(t, p as usize, n - 1);
                    let end = end.map_or("-".into(), |(s, e)| format!("{s} ({:.0},{:.0})", e.x, e.y));
                    format!("({:.0},{:.0}) -> {end}", q.x, q.y)
                })
                .collect();
            println!("t{t} {label} credit {:.2}: {}", -credit[c], ends.join(" ; "));
        }
        let first_truth = listed.iter().find(|(label, _)| *label == "truth");
        if let (0, Some(&(_, c))) = (t, first_truth) {
            for &p in f.candidate(c).unwrap_or(&[]) {
                let path: Vec<String> = (0..n)
                    .step_by(5)
                    .filter_map(|s| fwd.reach(0, p as usize, s).filter(|r| r.0 == s))
                    .map(|(s, q)| format!("{s}:({:.0},{:.0})", q.x, q.y))
                    .collect();
                println!("   path {}", path.join(" "));
            }
        }
    }
}

/// `PROBE=t`: how far back the backward tracks of frame `t`'s correct candidates reach.
fn probe(
    t: usize,
    frames: &[&vgs_learn::data::KernelFrame],
    demo: &Demo,
    video: &common::Rendered,
    skill: &Skill,
    objective: &vgs_learn::objective::ObjectiveConfig,
) {
    let (k, n) = (0, frames.len());
    if t >= n {
        return;
    }
    let klt = vgs_vision::KltConfig::default();
    let gaps: Vec<(usize, usize)> = (1..=45).step_by(4).map(|g| (t - g, t)).collect();
    let rules = objective.track_rules();
    let norms = vgs_learn::chain::chained_norms_on(
        skill.kernels[k].kind,
        frames,
        &demo.grays,
        &demo.opponent,
        &gaps,
        &klt,
        &rules,
    );
    let pyramids = tracking_pyramids(demo, n, klt.levels);
    let behind: Vec<usize> = (0..n).rev().collect();
    let back = vgs_learn::chain::Tracks::build(frames, &demo.grays, &pyramids, &behind, 45, &klt, &rules);
    let f = frames[t];
    let correct = (0..f.len()).filter(|&c| video.correct(t, k, &f.candidate_points(c)));
    for c in correct.take(4) {
        let row: Vec<String> = norms.iter().map(|x| format!("{:.1}", x.backward[c])).collect();
        println!("candidate {c}, |E| {:.1}: backward |E| over gaps 1, 5, …, 45: {}", f.norms[c], row.join(" "));
        for &i in f.candidate(c).unwrap_or(&[]) {
            let p = f.points[i as usize];
            let end = back.reach(n - 1 - t, i as usize, n - 1 - (t - 45));
            let end = end.map_or("-".into(), |(s, q)| format!("{}, at ({:.0}, {:.0})", n - 1 - s, q.x, q.y));
            println!("  point ({:.0}, {:.0}): followed back to frame {end}", p.x, p.y);
        }
    }
}

/// `IDS=1` (see `main`).
fn identity_report(
    kind: vgs_geometry::KernelKind,
    frames: &[&vgs_learn::data::KernelFrame],
    demo: &Demo,
    video: &common::Rendered,
    objective: &vgs_learn::objective::ObjectiveConfig,
    gap: usize,
) {
    // One transition of the trainer's longest gap: the tracks' horizon is the trainer's, and
    // only frame 0's forward norms are read.
    let pairs = [(0, gap)];
    let klt = vgs_vision::KltConfig::default();
    let (norms, ids) = vgs_learn::chain::chained_norms_and_identities(
        kind,
        frames,
        &demo.grays,
        &demo.opponent,
        &pairs,
        &klt,
        &objective.track_rules(),
    );
    let f0 = frames[0];
    let Some(best) = (0..f0.len())
        .filter(|&c| video.correct(0, 0, &f0.candidate_points(c)) && norms[0].forward[c].is_finite())
        .min_by(|&a, &b| (norms[0].forward[a] - f0.norms[a]).total_cmp(&(norms[0].forward[b] - f0.norms[b])))
    else {
        println!("no followed correct candidate on frame 0");
        return;
    };
    let k = kind.spec().node_count();
    let truth_ids: Vec<u64> = f0.candidates[best * k..best * k + k].iter().map(|&i| ids[0][0][i as usize]).collect();
    let p = f0.candidate_points(best);
    println!("frame 0 truth ({:.0},{:.0})-({:.0},{:.0}) identities {truth_ids:?}", p[0].x, p[0].y, p[1].x, p[1].y);
    for t in (90..frames.len()).step_by(10) {
        let f = frames[t];
        let carrying: Vec<String> = (0..f.points.len())
            .filter(|&i| truth_ids.contains(&ids[0][t][i]))
            .map(|i| format!("({:.0},{:.0}) id {}", f.points[i].x, f.points[i].y, ids[0][t][i]))
            .collect();
        let mut in_truth: Vec<usize> = (0..f.len())
            .filter(|&c| video.correct(t, 0, &f.candidate_points(c)))
            .flat_map(|c| f.candidates[c * k..c * k + k].iter().map(|&i| i as usize).collect::<Vec<_>>())
            .collect();
        in_truth.sort_unstable();
        in_truth.dedup();
        let near: Vec<String> = in_truth
            .iter()
            .map(|&i| format!("({:.0},{:.0}) id {}", f.points[i].x, f.points[i].y, ids[0][t][i]))
            .collect();
        println!("t{t}: carrying {} | correct candidates' points {}", carrying.join(", "), near.join(", "));
    }
}

//! Chained point tracks: each candidate's own error over a *long* transition, its points
//! followed frame by frame (the trainer's [`crate::objective::RewardForm::Chained`]).
//!
//! **Why (measured on rendered Sorting and Insertion, `--example horizon`).** A one-step tracked
//! change ranks the true pair 72–83rd of ≈ 1,100 candidates per frame: over two frames,
//! associations on the turning arm shrink as fast as the truth. Over a long horizon only
//! associations the demonstrator actually *closes* keep shrinking. Following every point to
//! the end of the demo (credit `φ(E_t) − φ(E_s)`, `s` the last frame its points survive) puts
//! the truth at rank 5 / 6 / 15 (quartiles, Sorting), but its top-ranked rivals were *covered*
//! points: a tray point the block slides over is dragged along by KLT onto the block's corner
//! and "closes" to 0 px. Two rules fix what a tracker must not do:
//! * **Covered points end their track.** A track whose point was still on its first step is a
//!   piece of the static scene; once its 11 × 11 window no longer matches the first frame's
//!   (normalised cross-correlation below [`COVERED_NCC`]) something has moved over it, and the
//!   track ends there instead of following the intruder. Moving points are not checked: the
//!   background behind a carried part changes by design.
//! * **A resting point that KLT moves is re-anchored** (session 10,
//!   [`TrackRules::cover_reanchor_px`], 0.5 px). A point that was still on its first step may belong to
//!   a part that rests and then moves on, or that settles slowly against a static edge: a
//!   stylus tip arriving on the rim, a pen tip entering the cap, the same points followed
//!   backwards from the demo's goal. Its window then drifts off the first one by ≈ 0.3 px a
//!   frame, and the first-window check ended such tracks within 4–5 frames (Rim, frames
//!   100–117: the tip's correlation fell 0.90 → 0.77 while it moved 1.5 px). So once KLT has
//!   moved a point more than that distance from where its window was taken, and its window
//!   there still matches, the window is taken again there: a slow drift is followed in
//!   half-pixel steps, each checked. Every step is still checked against the last window
//!   taken, so a part that slides over a static point and starts to drag it ends the track
//!   at the first step whose window no longer matches where the point rested, and a point
//!   KLT leaves in place is compared with where it rested. Measured in training (the crate
//!   docs, session 10, with a first build that took the window again *before* the check, so
//!   that a step that moved the point was never checked; found in review).
//! * Errors below a closure tolerance count as closed ([`crate::objective::ErrorScale::Log`]'s
//!   `closed_px`): detected corners of two parts in contact stay ≈ 10 px apart, and a pair that
//!   merges onto one detection must not out-score them.
//!
//! * Optionally ([`crate::objective::ObjectiveConfig::still_lost_px`], off): a point that stops
//!   being followed (lost or covered) while still within that many pixels of where it was at
//!   the transition's start gives its candidates no change at all, instead of measuring them
//!   at the moment something covers the point (when the coverer's own corner is right there).
//!   Measured (session 5, Sorting, H 80, 3 px, QUICK, seed 1): demo 0 %, test 0 / 0 / 0 /
//!   0.7 % — the selection moves to another covered slot corner, dragged 3.2 px. At 6 px
//!   (no rotation) H 80 gave background 6.7 / 2.0 %, random-target 0 / 0 %, and H 40 gave
//!   random-target 21 34.7 % (on alternative corners), the others ≤ 0.7 %; with the
//!   session-5 rotation default it is 0 % on every video for seeds 1 and 2 (demo 0 %
//!   throughout): not a gain that holds.
//!
//! With both (horizon 80, closed 12 px, floor 1 px) the truth ranks 2 / 4 / 34 on Sorting and
//! 1 / 1 / 20 on Insertion p2p (horizon 40). Trained with horizon 40 (the default), Insertion
//! p2p generalises to new target poses better on each of three seeds ([`crate::history`]).
//!
//! **Nodes of fitted features are snapped to detections.** The points of a detected ellipse
//! (`source = keypoints+ellipses`; [`crate::skill::PointSource::fitted_nodes`]) sit on
//! edges, where KLT slides along the curve (the aperture problem) and a tool passing over
//! drags them: measured on Rim (`--example horizon`), KLT moved rim points 5–11 px towards the
//! stylus, which let a stylus point above the tip "close" onto the dragged rim. Such a node
//! moves onto the next frame's nearest node of a fitted feature within [`DETECTED_FOLLOW_PX`]
//! of where it was (a still feature), else within that of where KLT puts it (a moving one);
//! if there is none (the feature was covered, not detected, or re-fitted elsewhere) its track
//! ends. Keypoints never join these tracks, nor these nodes keypoint tracks (nor rescue them).
//! Each node snaps on its own, so the five points of one ellipse could land on two
//! concentric ellipses whose points at the same parameter are within 3 px (not seen on Rim,
//! whose rim edges are ≈ 6 px apart), and a near-circle's points, placed by its ill-defined
//! major axis, may turn along the curve and end their tracks.
//!
//! **Points have identities** ([`chained_norms_and_identities`], for [`crate::association`]):
//! the track a detection lies on, except that a detection starting a new track where a still
//! point rested is that point again — a slot corner the landing block covered and uncovered,
//! an L mark's corner whose track the block dragged off.
//!
//! **The mover rules** ([`TrackRules::with_movers`]; off in the trainer's credit, on for the
//! association fit's carried extension, [`crate::association::fit_associations`]). A
//! carried part's edge points are lost as the background under their windows changes: on
//! Sorting the block's points as it lands on the slot's dark edge (the cover check ends
//! them, since they rested before the grasp; freed of it, KLT's forward–backward check
//! does three frames later). With the rules:
//! * *free movers*: a point that rested and has since moved more than
//!   [`TrackRules::free_mover_px`] from where it rested loses its cover window;
//! * *carry*: a moving keypoint (its last step ≥ [`STILL_PX`]) that KLT loses takes the
//!   median step of the ≥ [`CARRY_NEIGHBOURS`] moving keypoints KLT followed within
//!   [`TrackRules::carry_radius_px`] (the rest of the part: the block's print, the hand);
//! * *deviation*: a moving keypoint whose step strays more than
//!   [`TrackRules::deviation_px`] from that median takes the median (it was sliding along
//!   an edge);
//! * *carried identities*: a new detection within [`TrackRules::carried_identity_px`] of a
//!   live moving track that no detection joined takes its identity (the detector's corner
//!   shifts by a few pixels when the background behind the part changes).
//!
//! On Sorting's demo the stripe's foot is then followed to the last frame and the goal
//! frames' detection beside it carries its identity.
//!
//! **Tracks are shared.** Following every frame's detections separately over `H` frames costs
//! `n·H` KLT steps. Instead one forward and one backward pass each keep a set of live tracks:
//! every frame, the live tracks are followed one step ([`crate::motion::follow`]: the
//! forward–backward check and the detection rescue), and each detection either joins the live
//! track within [`JOIN_RADIUS_PX`] or starts a new one. A candidate's points at a later frame
//! are its tracks' positions there, shifted by the detection's offset from its track.

use image::GrayImage;
use vgs_geometry::{kernel_error, KernelKind, Point2};
use vgs_vision::klt::Pyramid;
use vgs_vision::KltConfig;

use crate::data::KernelFrame;
use crate::motion::{follow, TrackedNorms};

/// Smallest normalised cross-correlation, against its first frame's window, for a point that
/// was still to count as the same (uncovered) point.
pub const COVERED_NCC: f64 = 0.8;

/// A point that moves less than this (pixels) on its first step is still (checked for cover).
pub const STILL_PX: f64 = 0.5;

/// A detection within this distance (pixels) of a live track joins it.
pub const JOIN_RADIUS_PX: f64 = 1.5;

/// A fitted feature's node continues onto the next frame's node of a fitted feature within
/// this distance (pixels) of where it was, else of where KLT puts it; else its track ends.
pub const DETECTED_FOLLOW_PX: f64 = 3.0;

/// The detected node of a fitted feature nearest to `predicted`, within
/// [`DETECTED_FOLLOW_PX`].
fn snap(predicted: &Point2<f64>, detected: &[Point2<f64>]) -> Option<Point2<f64>> {
    detected
        .iter()
        .map(|d| (nalgebra::distance(predicted, d), *d))
        .filter(|(distance, _)| *distance <= DETECTED_FOLLOW_PX)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, d)| d)
}

/// Half side of the window compared by the cover check (11 × 11).
const WINDOW_HALF: i64 = 5;

/// One point followed through consecutive frames of one pass.
#[derive(Debug, Clone)]
struct Track {
    /// The pass's frame index of `positions[0]`.
    first: usize,
    positions: Vec<Point2<f64>>,
    /// The window the cover check compares with (only for points that were still on their
    /// first step): the first frame's, taken again where the point is whenever KLT has moved
    /// it more than [`TrackRules::cover_reanchor_px`] from where it was taken and the check
    /// there passed.
    template: Option<CoverWindow>,
    alive: bool,
    /// Whether it stopped because the point was lost or covered (not for the horizon).
    ended: bool,
    /// The last pass frame a detection joined it (it is followed at most `horizon` further).
    last_member: usize,
    /// A node of a fitted feature (a point on a detected ellipse): snapped to the next frame's
    /// detections (module docs).
    fitted: bool,
    /// Which point of the scene it follows ([`point_identities`]): its own index, or the
    /// identity of a still track whose resting place it started at (within
    /// [`JOIN_RADIUS_PX`]) — that point seen again after something covered it or dragged
    /// its track off.
    identity: usize,
}

/// A still track's cover-check window ([`window`]) and where it was taken.
#[derive(Debug, Clone)]
struct CoverWindow {
    pixels: Vec<f64>,
    at: Point2<f64>,
}

impl CoverWindow {
    fn take(gray: &GrayImage, at: Point2<f64>) -> Self {
        Self { pixels: window(gray, &at), at }
    }
}

/// One pass of shared tracks (frame order of the pass).
#[derive(Debug, Clone, Default)]
pub struct Tracks {
    tracks: Vec<Track>,
    /// Per frame of the pass, per detected point: `(track, offset of the detection from it)`.
    members: Vec<Vec<(usize, [f64; 2])>>,
}

impl Tracks {
    /// Follows the detections of `frames` in the order given by `order` (indices into
    /// `frames`, consecutive in time), sharing tracks between frames. A track is followed at
    /// most `horizon` frames past the last detection that joined it (nothing reads it later).
    /// `rules`: the cover re-anchoring and the mover rules ([`TrackRules`]).
    pub fn build(
        frames: &[&KernelFrame],
        grays: &[GrayImage],
        pyramids: &[Pyramid],
        order: &[usize],
        horizon: usize,
        config: &KltConfig,
        rules: &TrackRules,
    ) -> Tracks {
        let mut out = Tracks::default();
        for (step, &t) in order.iter().enumerate() {
            for track in out.tracks.iter_mut().filter(|tr| tr.alive && tr.last_member + horizon < step) {
                track.alive = false;
            }
            if step > 0 {
                out.advance(order[step - 1], t, frames[t], grays, pyramids, config, rules);
            }
            let fitted_from = frames[t].fitted_from();
            let members = frames[t]
                .points
                .iter()
                .enumerate()
                .map(|(index, p)| {
                    let fitted = index >= fitted_from;
                    // A live track has a position at every step since its first (`advance`
                    // extends it or ends it), so its last position is this frame's.
                    let joined = out
                        .tracks
                        .iter()
                        .enumerate()
                        .filter(|(_, tr)| tr.alive && tr.fitted == fitted)
                        .map(|(i, tr)| (nalgebra::distance(&tr.positions[tr.positions.len() - 1], p), i))
                        .filter(|(d, _)| *d <= JOIN_RADIUS_PX)
                        .min_by(|a, b| a.0.total_cmp(&b.0));
                    match joined {
                        Some((_, i)) => {
                            out.tracks[i].last_member = step;
                            let at = out.tracks[i].positions[out.tracks[i].positions.len() - 1];
                            (i, [p.x - at.x, p.y - at.y])
                        }
                        None => {
                            let here = out.tracks.len();
                            // Where a still point rested (covered or dragged off since),
                            // a new detection is that point seen again (`Track::identity`).
                            let identity = out
                                .tracks
                                .iter()
                                .filter(|tr| tr.fitted == fitted && tr.template.is_some())
                                .map(|tr| (nalgebra::distance(&tr.positions[0], p), tr.identity))
                                .filter(|(d, _)| *d <= JOIN_RADIUS_PX)
                                .min_by(|a, b| a.0.total_cmp(&b.0))
                                .map(|(_, id)| id);
                            // With the mover rules: near a moving track no detection
                            // confirms (carried, or followed where the detector no longer
                            // fires), a new detection is that point, seen again where
                            // another background shifts the detector's corner.
                            let carried = || {
                                out.tracks
                                    .iter()
                                    .filter(|tr| {
                                        tr.alive
                                            && !tr.fitted
                                            && !fitted
                                            && tr.template.is_none()
                                            && tr.first < step
                                            && tr.last_member < step
                                    })
                                    .map(|tr| {
                                        (nalgebra::distance(&tr.positions[tr.positions.len() - 1], p), tr.identity)
                                    })
                                    .filter(|(d, _)| *d <= rules.carried_identity_px)
                                    .min_by(|a, b| a.0.total_cmp(&b.0))
                                    .map(|(_, id)| id)
                            };
                            let identity = identity
                                .or_else(|| if rules.carried_identity_px > 0.0 { carried() } else { None })
                                .unwrap_or(here);
                            out.tracks.push(Track {
                                first: step,
                                positions: vec![*p],
                                template: None,
                                alive: true,
                                ended: false,
                                last_member: step,
                                fitted,
                                identity,
                            });
                            (out.tracks.len() - 1, [0.0, 0.0])
                        }
                    }
                })
                .collect();
            out.members.push(members);
        }
        out
    }

    /// Follows every live track from frame `from` into frame `to` (a step of the pass).
    #[allow(clippy::too_many_arguments)]
    fn advance(
        &mut self,
        from: usize,
        to: usize,
        frame: &KernelFrame,
        grays: &[GrayImage],
        pyramids: &[Pyramid],
        config: &KltConfig,
        rules: &TrackRules,
    ) {
        let fitted_from = frame.fitted_from();
        let fitted_nodes = &frame.points[fitted_from..];
        let live: Vec<usize> = (0..self.tracks.len()).filter(|&i| self.tracks[i].alive).collect();
        let points: Vec<Point2<f64>> =
            live.iter().map(|&i| self.tracks[i].positions[self.tracks[i].positions.len() - 1]).collect();
        // Only keypoints rescue a lost track: a fitted node is not the same kind of point.
        let moved = follow(&points, &frame.points[..fitted_from], &pyramids[from], &pyramids[to], config);
        // Per live track: where KLT (and the cover check) put it this step.
        let mut stepped: Vec<Option<Point2<f64>>> = Vec::with_capacity(live.len());
        for (&i, m) in live.iter().zip(moved) {
            let track = &mut self.tracks[i];
            if track.fitted {
                // The next frame's fitted nodes decide: near where the node was (a still
                // feature), else near where KLT puts it (a moving one; module docs).
                let at = track.positions[track.positions.len() - 1];
                stepped.push(snap(&at, fitted_nodes).or_else(|| m.and_then(|p| snap(&p, fitted_nodes))));
                continue;
            }
            let Some(p) = m else {
                stepped.push(None);
                continue;
            };
            if track.positions.len() == 1 && nalgebra::distance(&p, &track.positions[0]) < STILL_PX {
                track.template = Some(CoverWindow::take(&grays[from], track.positions[0]));
            }
            if rules.free_mover_px > 0.0 && track.template.is_some() {
                let last = track.positions[track.positions.len() - 1];
                if nalgebra::distance(&last, &track.positions[0]) > rules.free_mover_px {
                    // It rested, then left: a carried part, whose window's background
                    // changes by design (module docs, the mover rules).
                    track.template = None;
                }
            }
            if let Some(template) = &track.template {
                if ncc(&template.pixels, &window(&grays[to], &p)) < COVERED_NCC {
                    stepped.push(None);
                    continue;
                }
                if rules.cover_reanchor_px > 0.0 && nalgebra::distance(&p, &template.at) > rules.cover_reanchor_px {
                    // KLT moved it and its window still matches: it is settling or starting
                    // to move, not covered where it rested. Its window here is what later
                    // steps must match (module docs).
                    track.template = Some(CoverWindow::take(&grays[to], p));
                }
            }
            stepped.push(Some(p));
        }
        if rules.carry_radius_px > 0.0 {
            self.carry_movers(&live, &mut stepped, rules);
        }
        for (&i, p) in live.iter().zip(stepped) {
            let track = &mut self.tracks[i];
            match p {
                Some(p) => track.positions.push(p),
                None => {
                    track.alive = false;
                    track.ended = true;
                }
            }
        }
    }

    /// The mover rules ([`TrackRules::carry_radius_px`], [`TrackRules::deviation_px`]):
    /// a moving keypoint (its last step at least [`STILL_PX`]) that KLT lost, or whose step
    /// strays more than `deviation_px` from its moving neighbours', takes the median step of
    /// the ≥ [`CARRY_NEIGHBOURS`] moving keypoints within `carry_radius_px` that KLT
    /// followed. A point covered where it rested is not a mover (its track still ends).
    fn carry_movers(&self, live: &[usize], stepped: &mut [Option<Point2<f64>>], rules: &TrackRules) {
        let last = |i: usize| self.tracks[i].positions[self.tracks[i].positions.len() - 1];
        let mover = |i: usize| {
            let tr = &self.tracks[i];
            let n = tr.positions.len();
            !tr.fitted && n >= 2 && nalgebra::distance(&tr.positions[n - 1], &tr.positions[n - 2]) >= STILL_PX
        };
        let followed: Vec<(usize, Point2<f64>, [f64; 2])> = live
            .iter()
            .zip(stepped.iter())
            .filter(|(&i, _)| mover(i))
            .filter_map(|(&i, p)| p.map(|p| (i, last(i), [p.x - last(i).x, p.y - last(i).y])))
            .collect();
        let before: Vec<Option<Point2<f64>>> = stepped.to_vec();
        for (slot, (&i, own)) in stepped.iter_mut().zip(live.iter().zip(before)) {
            if !mover(i) {
                continue;
            }
            let at = last(i);
            let (mut xs, mut ys): (Vec<f64>, Vec<f64>) = followed
                .iter()
                .filter(|(j, q, _)| *j != i && nalgebra::distance(q, &at) <= rules.carry_radius_px)
                .map(|(_, _, d)| (d[0], d[1]))
                .unzip();
            if xs.len() < CARRY_NEIGHBOURS {
                continue;
            }
            let median = |v: &mut Vec<f64>| {
                v.sort_by(f64::total_cmp);
                let m = v.len() / 2;
                if v.len() % 2 == 1 {
                    v[m]
                } else {
                    0.5 * (v[m - 1] + v[m])
                }
            };
            let carried = Point2::new(at.x + median(&mut xs), at.y + median(&mut ys));
            *slot = match own {
                None => Some(carried),
                Some(p) if rules.deviation_px > 0.0 && nalgebra::distance(&p, &carried) > rules.deviation_px => {
                    Some(carried)
                }
                Some(p) => Some(p),
            };
        }
    }

    /// Where detected point `point` of pass frame `step` is at pass frame `later`, if its track
    /// reaches it; else the last frame its track reaches and the position there.
    pub fn reach(&self, step: usize, point: usize, later: usize) -> Option<(usize, Point2<f64>)> {
        let &(track, offset) = self.members.get(step)?.get(point)?;
        let track = &self.tracks[track];
        let last = (track.first + track.positions.len() - 1).min(later);
        let at = track.positions[last - track.first];
        Some((last, Point2::new(at.x + offset[0], at.y + offset[1])))
    }

    /// Whether detected point `point` of pass frame `step` stops being followed before `later`
    /// (lost or covered) within `still_px` of where it was at `step`: a still point is lost
    /// only when something covers it.
    fn covered_still(&self, step: usize, point: usize, later: usize, still_px: f64) -> bool {
        let Some(&(track, _)) = self.members.get(step).and_then(|m| m.get(point)) else { return false };
        let track = &self.tracks[track];
        let last = track.first + track.positions.len() - 1;
        track.ended
            && last < later
            && step >= track.first
            && nalgebra::distance(&track.positions[last - track.first], &track.positions[step - track.first])
                <= still_px
    }

    /// Per candidate of pass frame `step` (`frame`), `‖E‖` at the last pass frame up to
    /// `later` that all its points reach (`NaN` when that is `step` itself, and — with
    /// `still_lost_px > 0` — when one of its points is [`Tracks::covered_still`]).
    fn norms(&self, kind: KernelKind, frame: &KernelFrame, step: usize, later: usize, rules: &TrackRules) -> Vec<f32> {
        let still_lost_px = rules.still_lost_px;
        let targets = if rules.still_target_px > 0.0 { target_nodes(kind) } else { &[] };
        let k = kind.spec().node_count();
        // The last frame each point reaches: once per point, not once per candidate it is in.
        let reached: Vec<Option<usize>> = (0..frame.points.len())
            .map(|i| {
                let covered = still_lost_px > 0.0 && self.covered_still(step, i, later, still_lost_px);
                if covered {
                    None
                } else {
                    self.reach(step, i, later).map(|r| r.0)
                }
            })
            .collect();
        frame
            .candidates
            .chunks_exact(k)
            .map(|candidate| {
                let Some(reach) =
                    candidate.iter().map(|&i| reached.get(i as usize).copied().flatten()).collect::<Option<Vec<_>>>()
                else {
                    return f32::NAN;
                };
                let last = reach.into_iter().min().unwrap_or(step);
                if last <= step {
                    return f32::NAN;
                }
                let points: Option<Vec<Point2<f64>>> =
                    candidate.iter().map(|&i| self.reach(step, i as usize, last).map(|r| r.1)).collect();
                let Some(points) = points else { return f32::NAN };
                let target_moved = targets.iter().any(|&node| {
                    let start = frame.points.get(candidate[node] as usize);
                    start.is_some_and(|s| nalgebra::distance(s, &points[node]) > rules.still_target_px)
                });
                if target_moved {
                    return f32::NAN;
                }
                kernel_error(kind, &points).map(|e| e.norm() as f32).unwrap_or(f32::NAN)
            })
            .collect()
    }
}

/// The rules a chained track follows where KLT alone would mislead it (module docs); built
/// from the objective's settings by [`crate::objective::ObjectiveConfig::track_rules`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackRules {
    /// [`crate::objective::ObjectiveConfig::still_lost_px`] (0 = off).
    pub still_lost_px: f64,
    /// [`crate::objective::ObjectiveConfig::cover_reanchor_px`] (0 = off: the cover check
    /// always compares with the first frame's window).
    pub cover_reanchor_px: f64,
    /// [`crate::objective::ObjectiveConfig::still_target_px`] (0 = off): for p2l and p2c, a
    /// candidate whose target points (the line's, the conic's: [`target_nodes`]) move more
    /// than this over the transition gets no change.
    pub still_target_px: f64,
    /// The mover rules ([`TrackRules::with_movers`]; 0 = off): a point that rested
    /// and has since moved more than this from where it rested loses its cover window.
    pub free_mover_px: f64,
    /// The mover rules (0 = off): a moving point KLT
    /// loses takes the median step of the moving points followed within this radius.
    pub carry_radius_px: f64,
    /// The mover rules (0 = off; with the carry only): a
    /// moving point whose step strays more than this from that median takes the median.
    pub deviation_px: f64,
    /// The mover rules (0 = off): a new detection
    /// this close to a live moving track that no detection joined takes its identity.
    pub carried_identity_px: f64,
}

/// Fewest followed moving neighbours whose median step carries a mover (module docs).
pub const CARRY_NEIGHBOURS: usize = 3;

impl TrackRules {
    /// These rules with the mover rules on (module docs; [`crate::association`]'s carried
    /// extension): a point that rested loses its cover window 20 px from where it rested, a
    /// lost mover takes the median step of the movers followed within 30 px, a mover
    /// straying 1.5 px from it takes it, and a new detection within 4 px of a live moving
    /// track no detection joined takes its identity (session 20's rules and session 22's
    /// identities, [`crate::history`]).
    pub fn with_movers(&self) -> Self {
        Self { free_mover_px: 20.0, carry_radius_px: 30.0, deviation_px: 1.5, carried_identity_px: 4.0, ..*self }
    }
}

/// The nodes of a kernel's target role when it brings a point onto another primitive: the
/// line of p2l, the conic of p2c (the second role, after the point); none for symmetric
/// kernels (p2p, l2l), whose roles are interchangeable.
pub fn target_nodes(kind: KernelKind) -> &'static [usize] {
    use vgs_geometry::kernel::Primitive;
    match kind.spec().roles {
        [point, target] if point.primitive == Primitive::Point && target.primitive != Primitive::Point => target.nodes,
        _ => &[],
    }
}

/// The chained norms of every transition `(a, b)`, `a < b`: `forward` per candidate of `a`
/// at the last frame up to `b` its points all reach, `backward` per candidate of `b` going
/// back towards `a`. No links (the consistency term uses [`crate::motion::tracked_norms`]).
pub fn chained_norms(
    kind: KernelKind,
    frames: &[&KernelFrame],
    grays: &[GrayImage],
    transitions: &[(usize, usize)],
    config: &KltConfig,
    rules: &TrackRules,
) -> Vec<TrackedNorms> {
    chained_norms_on(kind, frames, grays, &[], transitions, config, rules)
}

/// [`chained_norms`], KLT following the points on colour where `opponent[t]` holds frame
/// `t`'s opponent-colour channels ([`crate::motion::tracking_pyramid`]); the cover check
/// compares grey windows either way.
pub fn chained_norms_on(
    kind: KernelKind,
    frames: &[&KernelFrame],
    grays: &[GrayImage],
    opponent: &[[GrayImage; 2]],
    transitions: &[(usize, usize)],
    config: &KltConfig,
    rules: &TrackRules,
) -> Vec<TrackedNorms> {
    chained_norms_and_identities(kind, frames, grays, opponent, transitions, config, rules).0
}

/// [`chained_norms_on`], and per frame the identity of every detected point on the forward
/// pass's tracks and on the backward pass's (`[pass][frame][point]`; module docs,
/// [`crate::association`]).
pub fn chained_norms_and_identities(
    kind: KernelKind,
    frames: &[&KernelFrame],
    grays: &[GrayImage],
    opponent: &[[GrayImage; 2]],
    transitions: &[(usize, usize)],
    config: &KltConfig,
    rules: &TrackRules,
) -> (Vec<TrackedNorms>, [Vec<Vec<u64>>; 2]) {
    let n = frames.len().min(grays.len());
    let pyramids: Vec<Pyramid> =
        (0..n).map(|t| crate::motion::tracking_pyramid(&grays[t], opponent.get(t), config.levels)).collect();
    let ahead: Vec<usize> = (0..n).collect();
    let behind: Vec<usize> = (0..n).rev().collect();
    let horizon = transitions.iter().map(|&(a, b)| b.saturating_sub(a)).max().unwrap_or(0);
    let forward = Tracks::build(frames, grays, &pyramids, &ahead, horizon, config, rules);
    let backward = Tracks::build(frames, grays, &pyramids, &behind, horizon, config, rules);
    let identities = [point_identities(&forward, &frames[..n], false), point_identities(&backward, &frames[..n], true)];
    let norms = transitions
        .iter()
        .map(|&(a, b)| {
            if a >= n || b >= n || a >= b {
                return TrackedNorms {
                    forward: vec![f32::NAN; frames.get(a).map_or(0, |f| f.len())],
                    backward: vec![f32::NAN; frames.get(b).map_or(0, |f| f.len())],
                    links: vec![],
                };
            }
            TrackedNorms {
                forward: forward.norms(kind, frames[a], a, b, rules),
                backward: backward.norms(kind, frames[b], n - 1 - b, n - 1 - a, rules),
                links: vec![],
            }
        })
        .collect();
    (norms, identities)
}

/// Per frame, per detected point: which point of the scene it is — the identity of the
/// pass's track it lies on (the same identity on two frames = the same point, followed or
/// seen again where it rested).
fn point_identities(tracks: &Tracks, frames: &[&KernelFrame], reversed: bool) -> Vec<Vec<u64>> {
    let n = frames.len();
    (0..n)
        .map(|t| {
            let members = tracks.members.get(if reversed { n - 1 - t } else { t });
            (0..frames[t].points.len())
                .map(|i| members.and_then(|m| m.get(i)).map_or(u64::MAX, |&(tr, _)| tracks.tracks[tr].identity as u64))
                .collect()
        })
        .collect()
}

/// The 11 × 11 grey window around `p` (borders clamped), as the cover check compares it.
pub fn window(gray: &GrayImage, p: &Point2<f64>) -> Vec<f64> {
    let (cx, cy) = (p.x.round() as i64, p.y.round() as i64);
    let (w, h) = (i64::from(gray.width()), i64::from(gray.height()));
    let mut v = Vec::with_capacity(((2 * WINDOW_HALF + 1) * (2 * WINDOW_HALF + 1)) as usize);
    for dy in -WINDOW_HALF..=WINDOW_HALF {
        for dx in -WINDOW_HALF..=WINDOW_HALF {
            let x = (cx + dx).clamp(0, w - 1) as u32;
            let y = (cy + dy).clamp(0, h - 1) as u32;
            v.push(f64::from(gray.get_pixel(x, y)[0]));
        }
    }
    v
}

/// Normalised cross-correlation of two equal-length windows (1 for two flat windows).
pub fn ncc(a: &[f64], b: &[f64]) -> f64 {
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let (ma, mb) = (mean(a), mean(b));
    let (mut num, mut da, mut db) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        num += (x - ma) * (y - mb);
        da += (x - ma) * (x - ma);
        db += (y - mb) * (y - mb);
    }
    if da < 1e-9 && db < 1e-9 {
        return 1.0;
    }
    num / ((da * db).sqrt() + 1e-9)
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Luma;

    /// The objective's default rules.
    fn rules() -> TrackRules {
        crate::objective::ObjectiveConfig::default().track_rules()
    }

    /// Their re-anchoring distance.
    fn reanchor() -> f64 {
        rules().cover_reanchor_px
    }

    /// Frame `t` (160 × 130): a 20 × 20 bright square moving 6 px a frame (rows 20–40, from
    /// x 10); a static grey patch (x 60–66, y 100–106) with a static bar just above it that
    /// brightens by 20 a frame from frame 2 on (rows 95–98); a far static grey patch
    /// (x 120–126, y 60–66); dark ground.
    fn scene(t: u32) -> GrayImage {
        let x0 = 10 + 6 * t;
        GrayImage::from_fn(160, 130, |x, y| {
            let square = (x0..x0 + 20).contains(&x) && (20..40).contains(&y);
            let bar = t >= 4 && (50..80).contains(&x) && (92..98).contains(&y);
            let patch =
                (60..66).contains(&x) && (100..106).contains(&y) || (120..126).contains(&x) && (60..66).contains(&y);
            Luma([if square || bar {
                220
            } else if patch {
                120
            } else {
                30
            }])
        })
    }

    fn frame(points: Vec<Point2<f64>>) -> KernelFrame {
        let n = points.len() as u32;
        let candidates: Vec<u32> = (0..n).flat_map(|i| (i + 1..n).flat_map(move |j| [i, j])).collect();
        let count = candidates.len() / 2;
        KernelFrame { points, candidates, norms: vec![0.0; count], ..KernelFrame::default() }
    }

    /// The moving corner is followed along the whole chain and the far static corner stays;
    /// the static corner whose window changes ends its track at the last frame it matched.
    #[test]
    fn chains_follow_movers_and_end_covered_points() {
        let grays: Vec<GrayImage> = (0..8).map(scene).collect();
        let first = frame(vec![Point2::new(10.0, 20.0), Point2::new(120.0, 60.0), Point2::new(60.0, 100.0)]);
        let empty = frame(vec![]);
        let frames: Vec<&KernelFrame> = std::iter::once(&first).chain(std::iter::repeat_n(&empty, 7)).collect();
        let norms = chained_norms(KernelKind::P2p, &frames, &grays, &[(0, 4), (0, 7)], &KltConfig::default(), &rules());
        // Candidate 0 = (moving corner, far corner): at frame 4 the corner is at (34, 20) …
        let expect = (86f32 * 86.0 + 40.0 * 40.0).sqrt();
        assert!((norms[0].forward[0] - expect).abs() < 0.7, "{:?} vs {expect}", norms[0].forward);
        // … and at frame 7 at (52, 20).
        let expect = (68f32 * 68.0 + 40.0 * 40.0).sqrt();
        assert!((norms[1].forward[0] - expect).abs() < 0.7, "{:?} vs {expect}", norms[1].forward);
        // The covered track ends at the last frame its window still matched the first, in place.
        let pyramids: Vec<Pyramid> = grays.iter().map(|g| Pyramid::new(g, 3)).collect();
        let order: Vec<usize> = (0..8).collect();
        let tracks = Tracks::build(&frames, &grays, &pyramids, &order, 7, &KltConfig::default(), &rules());
        let (last, at) = tracks.reach(0, 2, 7).unwrap();
        assert!((2..7).contains(&last), "the covered track reached frame {last}");
        assert!(nalgebra::distance(&at, &Point2::new(60.0, 100.0)) < 0.5, "covered point moved to {at:?}");
        // Candidate 1 = (moving corner, covered corner) is measured there.
        let corner = 10.0 + 6.0 * last as f32;
        let expect = ((60.0 - corner).powi(2) + 80f32 * 80.0).sqrt();
        assert!((norms[1].forward[1] - expect).abs() < 0.7, "{:?} vs {expect}", norms[1].forward);
        assert_eq!(tracks.reach(0, 1, 7).map(|r| r.0), Some(7));
        // Frame 7 has no detections, so the backward pass has no candidates to follow.
        assert!(norms[1].backward.is_empty());
        // With `still_lost_px`, the covered still point gives its candidates no change at all;
        // the followed ones keep theirs.
        let strict = chained_norms(
            KernelKind::P2p,
            &frames,
            &grays,
            &[(0, 7)],
            &KltConfig::default(),
            &TrackRules { still_lost_px: 3.0, ..rules() },
        );
        assert!(strict[0].forward[1].is_nan() && strict[0].forward[2].is_nan(), "{:?}", strict[0].forward);
        assert_eq!(strict[0].forward[0], norms[1].forward[0]);
        assert!(tracks.covered_still(0, 2, 7, 3.0));
        assert!(!tracks.covered_still(0, 1, 7, 3.0) && !tracks.covered_still(0, 0, 7, 3.0), "followed to the end");
    }

    /// A detection where a covered still point rested is that point seen again: the same
    /// identity, though on a new track; a detection elsewhere is a new point.
    #[test]
    fn a_still_point_seen_again_where_it_rested_keeps_its_identity() {
        let grays: Vec<GrayImage> = (0..8).map(scene).collect();
        let first = frame(vec![Point2::new(10.0, 20.0), Point2::new(120.0, 60.0), Point2::new(60.0, 100.0)]);
        let last = frame(vec![Point2::new(60.5, 100.5), Point2::new(90.0, 10.0)]);
        let empty = frame(vec![]);
        let frames: Vec<&KernelFrame> =
            std::iter::once(&first).chain(std::iter::repeat_n(&empty, 6)).chain(std::iter::once(&last)).collect();
        let (_, [forward, _]) = chained_norms_and_identities(
            KernelKind::P2p,
            &frames,
            &grays,
            &[],
            &[(0, 7)],
            &KltConfig::default(),
            &rules(),
        );
        // The covered corner's track ended before frame 7 (`chains_follow_movers_…`).
        assert_eq!(forward[7][0], forward[0][2], "{forward:?}");
        assert!(!forward[0].contains(&forward[7][1]), "{forward:?}");
        assert_eq!(forward[0].len(), 3);
        assert!(forward[1].is_empty());
    }

    /// With `still_target_px`, a p2l candidate whose line runs through the moving corner gets
    /// no change; one whose line rests keeps its change, as without the rule.
    #[test]
    fn a_moving_target_gives_no_change_with_still_target_px() {
        let grays: Vec<GrayImage> = (0..8).map(scene).collect();
        let points = vec![Point2::new(10.0, 20.0), Point2::new(120.0, 60.0), Point2::new(60.0, 100.0)];
        // Candidate 0: the moving corner onto the line of the two resting ones; candidate 1:
        // a resting corner onto the line through the moving one (the converse).
        let first =
            KernelFrame { points, candidates: vec![0, 1, 2, 1, 0, 2], norms: vec![0.0; 2], ..KernelFrame::default() };
        let empty = KernelFrame::default();
        let frames: Vec<&KernelFrame> = std::iter::once(&first).chain(std::iter::repeat_n(&empty, 7)).collect();
        let run = |still_target_px: f64| {
            let rules = TrackRules { still_target_px, ..rules() };
            chained_norms(KernelKind::P2l, &frames, &grays, &[(0, 4)], &KltConfig::default(), &rules)
        };
        let (plain, strict) = (run(0.0), run(3.0));
        assert!(
            plain[0].forward.iter().all(|v| v.is_finite()),
            "both measured without the rule: {:?}",
            plain[0].forward
        );
        assert_eq!(strict[0].forward[0], plain[0].forward[0], "a resting line keeps its change");
        assert!(strict[0].forward[1].is_nan(), "a moving line gets none: {:?}", strict[0].forward);
        assert_eq!(target_nodes(KernelKind::P2l), &[1, 2]);
        assert_eq!(target_nodes(KernelKind::P2c), &[1, 2, 3, 4, 5]);
        assert!(target_nodes(KernelKind::P2p).is_empty() && target_nodes(KernelKind::L2l).is_empty());
    }

    /// A detection within the join radius of a live track shares it (with its offset); a
    /// farther one starts its own.
    #[test]
    fn detections_join_live_tracks() {
        let grays: Vec<GrayImage> = (0..3).map(scene).collect();
        let a = frame(vec![Point2::new(10.0, 20.0), Point2::new(120.0, 60.0)]);
        let b = frame(vec![Point2::new(16.5, 20.0), Point2::new(120.0, 64.0)]);
        let c = frame(vec![]);
        let frames = [&a, &b, &c];
        let pyramids: Vec<Pyramid> = grays.iter().map(|g| Pyramid::new(g, 3)).collect();
        let tracks = Tracks::build(&frames, &grays, &pyramids, &[0, 1, 2], 2, &KltConfig::default(), &rules());
        assert_eq!(tracks.members[1][0].0, tracks.members[0][0].0, "joined the moving corner's track");
        assert!((tracks.members[1][0].1[0] - 0.5).abs() < 0.3);
        assert_ne!(tracks.members[1][1].0, tracks.members[0][1].0, "4 px away: a new track");
        // With a horizon of 0 no track is followed past its own frame: nothing to join.
        let unfollowed = Tracks::build(&frames, &grays, &pyramids, &[0, 1, 2], 0, &KltConfig::default(), &rules());
        assert_ne!(unfollowed.members[1][0].0, unfollowed.members[0][0].0);
        assert_eq!(unfollowed.reach(0, 0, 2).map(|r| r.0), Some(0));
        // The joined detection is followed on with its offset: frame 2's corner is at 22.
        let (last, at) = tracks.reach(1, 0, 2).unwrap();
        assert_eq!(last, 2);
        assert!((at.x - 22.5).abs() < 0.5, "{at:?}");
    }

    /// Nodes of fitted features land on the next frame's detections (near where they were,
    /// else near where KLT puts them): on the moving square a node follows a detection 0.7 px
    /// off KLT's prediction, and ends where the only detection is farther; a node on a static patch whose
    /// detection moved 5 px (a dragged or re-fitted edge point) ends too. Keypoints never join
    /// these tracks.
    #[test]
    fn fitted_nodes_are_snapped_to_detections() {
        let grays: Vec<GrayImage> = (0..4).map(scene).collect();
        let fitted =
            |points: Vec<Point2<f64>>, from: usize| KernelFrame { detected_nodes_from: Some(from), ..frame(points) };
        // Point 0 a keypoint, point 1 a fitted node, both on the moving corner; point 2 a
        // fitted node on the far static patch.
        let a = fitted(vec![Point2::new(10.0, 20.0), Point2::new(10.0, 20.0), Point2::new(120.0, 60.0)], 1);
        let b = fitted(vec![Point2::new(16.0, 20.0), Point2::new(16.5, 20.5), Point2::new(125.0, 60.0)], 1);
        let c = fitted(vec![Point2::new(22.0, 20.0), Point2::new(40.0, 40.0)], 1);
        let d = fitted(vec![], 0);
        let frames = [&a, &b, &c, &d];
        let pyramids: Vec<Pyramid> = grays.iter().map(|g| Pyramid::new(g, 3)).collect();
        let tracks = Tracks::build(&frames, &grays, &pyramids, &[0, 1, 2, 3], 3, &KltConfig::default(), &rules());
        // The keypoint rides the square to frame 3 (x 28).
        let (last, at) = tracks.reach(0, 0, 3).unwrap();
        assert_eq!(last, 3);
        assert!((at.x - 28.0).abs() < 0.7, "{at:?}");
        // The fitted node lands on (16.5, 20.5) in frame 1 and ends there: frame 2's only
        // fitted node is far from where KLT puts it.
        let (last, at) = tracks.reach(0, 1, 3).unwrap();
        assert_eq!(last, 1);
        assert!(nalgebra::distance(&at, &Point2::new(16.5, 20.5)) < 1e-9, "{at:?}");
        // The static node's detection jumped 5 px: its track ends at frame 0.
        assert_eq!(tracks.reach(0, 2, 3).map(|r| r.0), Some(0));
        // Frame 1's keypoint joined the keypoint's track, its fitted node the fitted track.
        assert_eq!(tracks.members[1][0].0, tracks.members[0][0].0);
        assert_eq!(tracks.members[1][1].0, tracks.members[0][1].0);
        assert_ne!(tracks.members[0][0].0, tracks.members[0][1].0, "same place, separate tracks");
    }

    /// The cover rule itself: a still track whose window no longer matches its first frame's
    /// template ends, even though KLT follows it; with its own template it goes on.
    #[test]
    fn a_still_track_whose_window_changed_ends() {
        let grays: Vec<GrayImage> = (0..2).map(scene).collect();
        let pyramids: Vec<Pyramid> = grays.iter().map(|g| Pyramid::new(g, 3)).collect();
        let far = Point2::new(120.0, 60.0);
        let next = frame(vec![]);
        for (template, alive) in [(window(&grays[0], &far), true), (window(&grays[0], &Point2::new(30.0, 40.0)), false)]
        {
            let mut tracks = resting(far, template);
            tracks.advance(0, 1, &next, &grays, &pyramids, &KltConfig::default(), &rules());
            assert_eq!(tracks.tracks[0].alive, alive);
            assert_eq!(tracks.tracks[0].positions.len(), if alive { 3 } else { 2 });
        }
        // A point still on its first step gets its template then.
        let mut tracks = one_track(vec![far], None);
        tracks.advance(0, 1, &next, &grays, &pyramids, &KltConfig::default(), &rules());
        let template = tracks.tracks[0].template.as_ref();
        assert_eq!(template.map(|w| w.pixels.as_slice()), Some(window(&grays[0], &far).as_slice()));
        assert_eq!(template.map(|w| w.at), Some(far));
    }

    /// One live keypoint track from frame 0 through `positions`, with `template`.
    fn one_track(positions: Vec<Point2<f64>>, template: Option<CoverWindow>) -> Tracks {
        Tracks {
            tracks: vec![Track {
                first: 0,
                positions,
                template,
                alive: true,
                ended: false,
                last_member: 0,
                fitted: false,
                identity: 0,
            }],
            members: vec![],
        }
    }

    /// The mover rules: of five moving tracks 10 px apart, stepping (3, 0), KLT loses one
    /// and sends one 5 px astray; both take their neighbours' median step. A lost still
    /// track, and a lost mover with too few neighbours in reach, still end; without the
    /// rules the lost mover ends too.
    #[test]
    fn the_mover_rules_carry_lost_and_straying_movers_with_their_neighbours() {
        let mover = |x: f64, y: f64| Track {
            first: 0,
            positions: vec![Point2::new(x - 3.0, y), Point2::new(x, y)],
            template: None,
            alive: true,
            ended: false,
            last_member: 0,
            fitted: false,
            identity: 0,
        };
        let mut tracks = Tracks::default();
        for i in 0..5 {
            tracks.tracks.push(mover(10.0 * f64::from(i), 0.0));
        }
        // A still track among them, and a lone mover far away.
        tracks.tracks.push(Track { positions: vec![Point2::new(15.0, 5.0); 2], ..mover(0.0, 0.0) });
        tracks.tracks.push(mover(200.0, 0.0));
        let live: Vec<usize> = (0..7).collect();
        let step = |i: usize, dx: f64| Some(Point2::new(10.0 * i as f64 + dx, 0.0));
        let klt = vec![step(0, 3.0), step(1, 3.2), None, step(3, 8.0), step(4, 2.9), None, None];
        let on = TrackRules { carry_radius_px: 30.0, deviation_px: 1.5, ..rules() };
        let mut stepped = klt.clone();
        tracks.carry_movers(&live, &mut stepped, &on);
        let at = |p: Option<Point2<f64>>| p.map(|p| (p.x, p.y));
        // Track 2's neighbours stepped 3, 3.2, 8 and 2.9: the median is 3.1.
        assert_eq!(at(stepped[2]), Some((23.1, 0.0)), "{stepped:?}");
        // Track 3's neighbours 3, 3.2, 2.9: it strayed 5 px and takes 3.
        assert_eq!(at(stepped[3]), Some((33.0, 0.0)), "{stepped:?}");
        assert_eq!(stepped[0], klt[0]);
        assert_eq!(stepped[1], klt[1]);
        assert_eq!(stepped[5], None, "a still track is not carried");
        assert_eq!(stepped[6], None, "no neighbours in reach");
        // Without the deviation rule the stray keeps KLT's step; without the rules nothing is
        // carried.
        let mut stepped = klt.clone();
        tracks.carry_movers(&live, &mut stepped, &TrackRules { deviation_px: 0.0, ..on });
        assert_eq!(stepped[3], klt[3]);
        assert!(stepped[2].is_some());
        assert_eq!(rules().carry_radius_px, 0.0, "the rules are off by default");
    }

    /// With [`TrackRules::carried_identity_px`] a detection that appears 2.5 px from the
    /// moving square's corner track (too far to join it, which no detection confirms there)
    /// is that corner: its identity; without it, a new point.
    #[test]
    fn a_detection_near_an_unconfirmed_mover_takes_its_identity() {
        let grays: Vec<GrayImage> = (0..3).map(scene).collect();
        let first = frame(vec![Point2::new(10.0, 20.0), Point2::new(120.0, 60.0)]);
        // The corner is at (22, 20) on frame 2.
        let last = frame(vec![Point2::new(24.5, 20.0), Point2::new(120.0, 60.0)]);
        let empty = frame(vec![]);
        let frames: Vec<&KernelFrame> = vec![&first, &empty, &last];
        let identities = |rules: &TrackRules| {
            let (_, [forward, _]) = chained_norms_and_identities(
                KernelKind::P2p,
                &frames,
                &grays,
                &[],
                &[(0, 2)],
                &KltConfig::default(),
                rules,
            );
            forward
        };
        let inherited = identities(&TrackRules { carried_identity_px: 4.0, ..rules() });
        assert_eq!(inherited[2][0], inherited[0][0], "{inherited:?}");
        assert_eq!(inherited[2][1], inherited[0][1], "{inherited:?}");
        let plain = identities(&rules());
        assert!(!plain[0].contains(&plain[2][0]), "{plain:?}");
        // Not within 2 px: a new point either way.
        let far = identities(&TrackRules { carried_identity_px: 2.0, ..rules() });
        assert!(!far[0].contains(&far[2][0]), "{far:?}");
    }

    /// A templated track (it rested on its first step) at `start`, its template `template`.
    fn resting(start: Point2<f64>, template: Vec<f64>) -> Tracks {
        one_track(vec![start, start], Some(CoverWindow { pixels: template, at: start }))
    }

    /// Re-anchoring: the moving square's corner, resting until frame 1 (its template is its
    /// window there), which KLT moves 6 px into frame 2. Its window there matches, so it goes
    /// on; with re-anchoring that window becomes its template, without it the first one
    /// stays. A track whose window no longer matches its template ends either way, whether
    /// KLT moves it (a stale template on the corner) or leaves it in place.
    #[test]
    fn a_track_that_klt_moves_is_checked_and_then_re_anchored() {
        let grays: Vec<GrayImage> = (0..3).map(scene).collect();
        let pyramids: Vec<Pyramid> = grays.iter().map(|g| Pyramid::new(g, 3)).collect();
        let next = frame(vec![]);
        let corner = Point2::new(16.0, 20.0);
        let rested = window(&grays[1], &corner);
        for reanchor_px in [0.0, reanchor()] {
            let mut tracks = resting(corner, rested.clone());
            tracks.advance(
                1,
                2,
                &next,
                &grays,
                &pyramids,
                &KltConfig::default(),
                &TrackRules { cover_reanchor_px: reanchor_px, ..rules() },
            );
            let track = &tracks.tracks[0];
            assert!(track.alive, "re-anchoring {reanchor_px}");
            let at = track.positions[2];
            assert!(nalgebra::distance(&at, &Point2::new(22.0, 20.0)) < 0.7, "{at:?}");
            let (anchor, template) =
                if reanchor_px > 0.0 { (at, window(&grays[2], &at)) } else { (corner, rested.clone()) };
            let taken = track.template.as_ref();
            assert_eq!(taken.map(|w| w.at), Some(anchor));
            assert_eq!(taken.map(|w| w.pixels.as_slice()), Some(template.as_slice()));
        }
        let stale = window(&grays[0], &Point2::new(30.0, 40.0));
        for start in [corner, Point2::new(120.0, 60.0)] {
            let mut tracks = resting(start, stale.clone());
            tracks.advance(1, 2, &next, &grays, &pyramids, &KltConfig::default(), &rules());
            assert!(!tracks.tracks[0].alive, "from {start:?}");
        }
    }

    /// A moved step is still a cover check: the same corner, KLT following the square into
    /// frame 2 (its pyramids are the plain scene's), but in the frame the cover check reads a
    /// bright bar lies across the top of its window, as an arriving part would: the window no
    /// longer matches the one where it rested, and the track ends there, re-anchored or not.
    #[test]
    fn a_moved_track_whose_window_changes_ends() {
        let plain: Vec<GrayImage> = (0..3).map(scene).collect();
        let pyramids: Vec<Pyramid> = plain.iter().map(|g| Pyramid::new(g, 3)).collect();
        let mut grays = plain.clone();
        for x in 10..40 {
            for y in 14..19 {
                grays[2].put_pixel(x, y, Luma([220]));
            }
        }
        let corner = Point2::new(16.0, 20.0);
        let followed = crate::motion::follow(&[corner], &[], &pyramids[1], &pyramids[2], &KltConfig::default());
        let moved = followed[0].map(|p| nalgebra::distance(&p, &corner));
        assert!(moved.is_some_and(|d| d > reanchor()), "KLT must move it for this test: {moved:?}");
        let rested = window(&plain[1], &corner);
        for (frames, alive) in [(&plain, true), (&grays, false)] {
            for reanchor_px in [0.0, reanchor()] {
                let mut tracks = resting(corner, rested.clone());
                tracks.advance(
                    1,
                    2,
                    &frame(vec![]),
                    frames,
                    &pyramids,
                    &KltConfig::default(),
                    &TrackRules { cover_reanchor_px: reanchor_px, ..rules() },
                );
                assert_eq!(tracks.tracks[0].alive, alive);
                assert_eq!(tracks.tracks[0].positions.len(), if alive { 3 } else { 2 });
            }
        }
    }

    #[test]
    fn ncc_is_one_for_equal_windows_and_low_for_different_ones() {
        let a: Vec<f64> = (0..121).map(|i| f64::from(i % 11)).collect();
        let flat = vec![50.0; 121];
        assert!((ncc(&a, &a) - 1.0).abs() < 1e-9);
        assert!(ncc(&a, &flat).abs() < 1e-6);
        assert!((ncc(&flat, &flat) - 1.0).abs() < 1e-9);
        let reversed: Vec<f64> = a.iter().map(|v| 10.0 - v).collect();
        assert!((ncc(&a, &reversed) + 1.0).abs() < 1e-9);
    }
}

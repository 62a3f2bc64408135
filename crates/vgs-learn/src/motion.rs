//! Tracked error changes: how each candidate's own error changes across a transition.
//!
//! **Why (a deviation, ALGORITHM.md §9, measured on rendered Sorting).** The paper's reward
//! compares `‖Ec‖` of two frames whose selections are made independently. Summed over a demo,
//! `Σ_t −(‖Ec_{t+1}‖ − ‖Ec_t‖)` telescopes to `‖Ec_first‖ − ‖Ec_last‖` whenever the reward is
//! in its linear range, so the network is paid for choosing a *large*-error association on the
//! first frames and a *small*-error one on the last — whatever it selects in between. Trained
//! that way the scorer learned the end configuration (the block sitting on the mark) and picked
//! a rigid 28 px pair during the carry ([`crate::history`]). Here the change is measured *through the
//! same association*: the points of every candidate of frame `t` are followed into frame
//! `t + g` by pyramidal Lucas–Kanade (`vgs_vision::klt`), and the candidate's error at the
//! followed points is compared with its error at `t`. Switching associations between frames then
//! earns nothing; only selecting associations that shrink does. Tracking is used for training
//! only — inference detects every frame independently, as the paper does.
//!
//! Both directions are used, so both frames of a transition get gradient: forward (`t`'s
//! candidates followed into `t + g`: `φ(E(t+g)) − φ(E(t))`) and backward (`t + g`'s candidates
//! followed back into `t`: `φ(E(t+g)) − φ(E(t))` again, i.e. the same sign convention). A point
//! counts as followed when the forward–backward check returns it within
//! [`FB_TOLERANCE_PX`] of where it started; a candidate with any point not followed gets no
//! change (`NaN` here, 0 in the reward: it neither helps nor hurts).

use image::GrayImage;
use vgs_geometry::{kernel_error, KernelKind, Point2};
use vgs_vision::klt::{track_points, Pyramid};
use vgs_vision::KltConfig;

use crate::data::KernelFrame;

/// Largest forward–backward distance (pixels) for a point to count as followed.
pub const FB_TOLERANCE_PX: f32 = 1.0;

/// Per candidate of frame `t` its error norm (pixels) at the followed points in frame `t + g`
/// (`forward`), and per candidate of frame `t + g` its norm at the points followed back into
/// `t` (`backward`). `NaN` marks a candidate with a point that was not followed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TrackedNorms {
    /// Per candidate of the first frame: `‖E‖` at the second frame.
    pub forward: Vec<f32>,
    /// Per candidate of the second frame: `‖E‖` at the first frame.
    pub backward: Vec<f32>,
    /// `(j, k)`: candidate `j` of the first frame *is* candidate `k` of the second — every
    /// point of `j`, followed, lies within [`LINK_RADIUS_PX`] of a point of `k` (same point
    /// set; role order is not compared). Used by the tracked-consistency term.
    pub links: Vec<(u32, u32)>,
}

/// How close (pixels) a followed point must be to a detection of the other frame for
/// [`TrackedNorms::links`].
pub const LINK_RADIUS_PX: f64 = 2.0;

/// Where each point of `points` is in `to` (`None`: not followed), with the forward–backward
/// check. `detected` are the points detected in `to`: a point that KLT loses still counts as
/// followed when a detected point lies within [`DETECTION_MATCH_PX`] of KLT's estimate or of the
/// point's own position (a static point whose window a passing object disturbs — exactly the
/// target corner while the block closes onto it); it is then placed at that detection.
pub fn follow(
    points: &[Point2<f64>],
    detected: &[Point2<f64>],
    from: &Pyramid,
    to: &Pyramid,
    config: &KltConfig,
) -> Vec<Option<Point2<f64>>> {
    let start: Vec<(f32, f32)> = points.iter().map(|p| (p.x as f32, p.y as f32)).collect();
    let there = track_points(from, to, &start, config);
    let moved: Vec<(f32, f32)> = there.iter().map(|t| (t.x, t.y)).collect();
    let back = track_points(to, from, &moved, config);
    start
        .iter()
        .zip(there.iter().zip(&back))
        .map(|(&(x, y), (ahead, behind))| {
            let round_trip = (behind.x - x).hypot(behind.y - y);
            let estimate = Point2::new(f64::from(ahead.x), f64::from(ahead.y));
            if ahead.is_tracked() && behind.is_tracked() && round_trip <= FB_TOLERANCE_PX {
                return Some(estimate);
            }
            let own = Point2::new(f64::from(x), f64::from(y));
            [estimate, own].into_iter().find_map(|guess| nearest_within(detected, &guess, DETECTION_MATCH_PX))
        })
        .collect()
}

/// How close (pixels) a detection must be to confirm a point KLT lost.
pub const DETECTION_MATCH_PX: f64 = 1.5;

fn nearest_within(points: &[Point2<f64>], target: &Point2<f64>, radius: f64) -> Option<Point2<f64>> {
    nearest_index_within(points, target, radius).map(|i| points[i])
}

/// Index of the point of `points` nearest to `target`, if it is within `radius`.
fn nearest_index_within(points: &[Point2<f64>], target: &Point2<f64>, radius: f64) -> Option<usize> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| (nalgebra::distance(p, target), i))
        .filter(|(d, _)| *d <= radius)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, i)| i)
}

/// `‖E‖` of every candidate of `frame` at the moved points (`NaN` where a point is missing or
/// the error is undefined there).
pub fn moved_norms(kind: KernelKind, frame: &KernelFrame, moved: &[Option<Point2<f64>>]) -> Vec<f32> {
    let k = kind.spec().node_count();
    let mut scratch = Vec::with_capacity(k);
    frame
        .candidates
        .chunks_exact(k)
        .map(|candidate| {
            scratch.clear();
            for &i in candidate {
                match moved.get(i as usize).copied().flatten() {
                    Some(p) => scratch.push(p),
                    None => return f32::NAN,
                }
            }
            kernel_error(kind, &scratch).map(|e| e.norm() as f32).unwrap_or(f32::NAN)
        })
        .collect()
}

/// The tracked norms of every transition `(a, b)` of one kernel (`frames[t]`, `grays[t]` the
/// grey frames). Pyramids are built once per frame used, transitions in order of `a`.
pub fn tracked_norms(
    kind: KernelKind,
    frames: &[&KernelFrame],
    grays: &[GrayImage],
    transitions: &[(usize, usize)],
    config: &KltConfig,
) -> Vec<TrackedNorms> {
    tracked_norms_on(kind, frames, grays, &[], transitions, config)
}

/// The KLT pyramid of one frame: of its luma, or of its luma and its opponent-colour channels
/// when `opponent` holds them (the demo of a colour front end, [`crate::Demo::opponent`]).
pub fn tracking_pyramid(gray: &GrayImage, opponent: Option<&[GrayImage; 2]>, levels: usize) -> Pyramid {
    match opponent {
        Some([red_green, yellow_blue]) => Pyramid::from_channels(&[gray, red_green, yellow_blue], levels),
        None => Pyramid::new(gray, levels),
    }
}

/// [`tracked_norms`], following the points on colour where `opponent[t]` holds frame `t`'s
/// opponent-colour channels.
pub fn tracked_norms_on(
    kind: KernelKind,
    frames: &[&KernelFrame],
    grays: &[GrayImage],
    opponent: &[[GrayImage; 2]],
    transitions: &[(usize, usize)],
    config: &KltConfig,
) -> Vec<TrackedNorms> {
    let lost = |a: usize, b: usize| TrackedNorms {
        forward: vec![f32::NAN; frames[a].len()],
        backward: vec![f32::NAN; frames[b].len()],
        links: vec![],
    };
    let mut pyramids: Vec<Option<Pyramid>> = vec![None; grays.len()];
    let mut dropped = 0;
    let mut out: Vec<Option<TrackedNorms>> = vec![None; transitions.len()];
    // Visit transitions by first frame so only a window of pyramids is alive at a time.
    let mut order: Vec<usize> = (0..transitions.len()).collect();
    order.sort_by_key(|&i| transitions[i]);
    for &i in &order {
        let (a, b) = transitions[i];
        let (Some(ga), Some(gb)) = (grays.get(a), grays.get(b)) else { continue };
        // Drop pyramids no later transition needs (all later ones start at ≥ a).
        for p in &mut pyramids[dropped..a.max(dropped)] {
            *p = None;
        }
        dropped = dropped.max(a);
        for (t, g) in [(a, ga), (b, gb)] {
            if pyramids[t].is_none() {
                pyramids[t] = Some(tracking_pyramid(g, opponent.get(t), config.levels));
            }
        }
        let (Some(pa), Some(pb)) = (&pyramids[a], &pyramids[b]) else { continue };
        let ahead = follow(&frames[a].points, &frames[b].points, pa, pb, config);
        let forward = moved_norms(kind, frames[a], &ahead);
        let backward = moved_norms(kind, frames[b], &follow(&frames[b].points, &frames[a].points, pb, pa, config));
        let links = candidate_links(kind, frames[a], frames[b], &ahead);
        out[i] = Some(TrackedNorms { forward, backward, links });
    }
    out.into_iter().zip(transitions).map(|(r, &(a, b))| r.unwrap_or_else(|| lost(a, b))).collect()
}

/// The candidates of `first` that reappear in `second` (see [`TrackedNorms::links`]), from
/// `first`'s points followed into `second` (`moved`).
pub fn candidate_links(
    kind: KernelKind,
    first: &KernelFrame,
    second: &KernelFrame,
    moved: &[Option<Point2<f64>>],
) -> Vec<(u32, u32)> {
    let k = kind.spec().node_count();
    let key = |indices: &[u32]| {
        let mut sorted = indices.to_vec();
        sorted.sort_unstable();
        sorted
    };
    let by_points: std::collections::HashMap<Vec<u32>, u32> =
        second.candidates.chunks_exact(k).enumerate().map(|(c, idx)| (key(idx), c as u32)).collect();
    let matched: Vec<Option<u32>> = moved
        .iter()
        .map(|m| m.and_then(|p| nearest_index_within(&second.points, &p, LINK_RADIUS_PX)).map(|i| i as u32))
        .collect();
    first
        .candidates
        .chunks_exact(k)
        .enumerate()
        .filter_map(|(c, idx)| {
            let there: Option<Vec<u32>> = idx.iter().map(|&i| matched.get(i as usize).copied().flatten()).collect();
            by_points.get(&key(&there?)).map(|&other| (c as u32, other))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Luma;

    /// A bright square on a dark background at `(x0, y0)`.
    fn square(x0: u32, y0: u32) -> GrayImage {
        GrayImage::from_fn(120, 100, |x, y| {
            let inside = (x0..x0 + 20).contains(&x) && (y0..y0 + 20).contains(&y);
            Luma([if inside { 220 } else { 30 }])
        })
    }

    fn frame(points: Vec<Point2<f64>>) -> KernelFrame {
        let n = points.len() as u32;
        let mut candidates = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                candidates.extend([i, j]);
            }
        }
        let count = candidates.len() / 2;
        KernelFrame { points, candidates, norms: vec![0.0; count], ..KernelFrame::default() }
    }

    /// A corner that moves 4 px right is followed there; the pair of that corner with a fixed
    /// corner of a static square grows by 4 px, a pair on the moving square stays rigid.
    #[test]
    fn followed_pairs_change_by_the_motion() {
        let (g0, g1) = (square(30, 40), square(34, 40));
        let fixed = GrayImage::from_fn(120, 100, |x, y| {
            let moving = g0.get_pixel(x, y)[0];
            let still = (80..100).contains(&x) && (10..30).contains(&y);
            Luma([if still { 220 } else { moving }])
        });
        let fixed1 = GrayImage::from_fn(120, 100, |x, y| {
            let moving = g1.get_pixel(x, y)[0];
            let still = (80..100).contains(&x) && (10..30).contains(&y);
            Luma([if still { 220 } else { moving }])
        });
        // Corners: moving square's top-left (30,40) and bottom-right (50,60); still square's (80,10).
        let f = frame(vec![Point2::new(30.0, 40.0), Point2::new(50.0, 60.0), Point2::new(80.0, 10.0)]);
        let config = KltConfig::default();
        let norms = tracked_norms(KernelKind::P2p, &[&f, &f], &[fixed, fixed1], &[(0, 1)], &config);
        let forward = &norms[0].forward;
        // (0,1) rigid on the moving square: 20√2.
        assert!((forward[0] - 800f32.sqrt()).abs() < 0.5, "{forward:?}");
        // (0,2): from (30,40)-(80,10) to (34,40)-(80,10).
        let expect = (46f32 * 46.0 + 30.0 * 30.0).sqrt();
        assert!((forward[1] - expect).abs() < 0.5, "{forward:?} vs {expect}");
        // A point on a flat area cannot be followed.
        let flat = frame(vec![Point2::new(10.0, 90.0), Point2::new(30.0, 40.0)]);
        let (p0, p1) = (Pyramid::new(&square(30, 40), 3), Pyramid::new(&square(34, 40), 3));
        let moved = follow(&flat.points, &[], &p0, &p1, &config);
        assert!(moved[0].is_none());
        // … unless a detection in the next frame confirms it in place.
        let confirmed = follow(&flat.points, &[Point2::new(10.5, 90.0)], &p0, &p1, &config);
        assert_eq!(confirmed[0], Some(Point2::new(10.5, 90.0)));
        assert!(moved_norms(KernelKind::P2p, &flat, &moved)[0].is_nan());
    }

    /// A candidate links to the candidate of the other frame made of the detections its
    /// followed points land on (within the link radius), whatever their order there; a
    /// candidate with a point that lands on no detection has no link.
    #[test]
    fn candidates_link_to_the_same_points_in_the_next_frame() {
        let first = frame(vec![Point2::new(10.0, 10.0), Point2::new(50.0, 10.0), Point2::new(90.0, 10.0)]);
        // The same three points, listed in another order, 3 px lower.
        let second = frame(vec![Point2::new(90.0, 13.0), Point2::new(10.0, 13.0), Point2::new(50.0, 13.0)]);
        let moved = vec![
            Some(Point2::new(10.5, 13.0)),
            Some(Point2::new(50.0, 12.0)),
            Some(Point2::new(90.0, 20.0)), // 7 px from any detection
        ];
        let links = candidate_links(KernelKind::P2p, &first, &second, &moved);
        // first (0,1) = x 10, 50 → second points 1, 2 = its candidate 2 (candidates 0: x 90, 10; 1: 90, 50).
        assert_eq!(links, vec![(0, 2)]);
        let all = vec![Some(Point2::new(10.0, 13.0)), Some(Point2::new(50.0, 13.0)), Some(Point2::new(91.0, 13.0))];
        assert_eq!(candidate_links(KernelKind::P2p, &first, &second, &all), vec![(0, 2), (1, 0), (2, 1)]);
    }
}

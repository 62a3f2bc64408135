//! Association credit: the credit fit's target summed over each association's whole demo
//! ([`crate::objective::ObjectiveConfig::association_fit`], a deviation; the built-in Sorting
//! kernel's default since session 21).
//!
//! **Why.** The credit fit ([`crate::objective::credit_cross_entropy`]) pulls each frame's
//! scores towards that frame's best-credited candidates, credited over one chained
//! transition. Frame by frame the winners differ: on Sorting's first frames, pairs of
//! T-junctions where the arm crosses the table's far edge; on its approach, the truth; at its
//! goal, a hand point onto a tray corner ([`crate::history`], sessions 13–20). The network
//! learns the mixture and selects none of them on new videos (Sorting 0.7–2 %). But the
//! demonstrator closes *one* association over the whole demo.
//!
//! **What.** Every detected point has an identity: the chained track it lies on
//! ([`crate::chain::chained_norms_and_identities`], per pass, forward and backward), where a
//! detection at the spot a still point rested (covered or dragged off since) is that point
//! seen again. An *association* is a candidate's set of point identities; the same set on two
//! frames is the same association. Its credit is the sum of the chained changes of all its
//! candidates over all moving transitions, forward and backward, divided by the number of
//! sides summed (two per transition), so it is on the scale of one transition's change. A
//! candidate's fitted credit is the larger of its association's on the two passes.
//!
//! **Frames that teach nothing.** On a frame where no candidate's association earns at least
//! [`crate::objective::ObjectiveConfig::association_share`] of the demo's best association's
//! credit, the fit is left out (an empty side of [`crate::objective::TransitionChanges::fit`]):
//! there the demo's best association is not on the frame — on Sorting its tracks end as the
//! block lands — and the next best is a rival that lives long (the hand onto a tray corner).
//! The reward term still acts on those frames.
//!
//! **The carried extension** ([`crate::objective::ObjectiveConfig::association_carry`],
//! [`fit_associations`]' `carried`). Those empty frames are exactly where the demonstrator's
//! association is closed: on Sorting the block lands and the tracks of its edge points end
//! (the cover check, then KLT, lose them as the slot's dark edge passes under them), so the
//! goal frames' detections are new points. There the points are followed again with the
//! *mover rules* ([`crate::chain::TrackRules::with_movers`]: a lost moving point takes its
//! moving neighbours' median step, and a new detection near a moving track that no
//! detection confirms is that point), only to name them: a frame the fit left empty gives
//! the demo's best association's credit to the candidates whose carried identities are the
//! best association's, and nothing to the others. The credits and the fitted frames stay
//! as they were: the mover rules' own identities everywhere (the rivals' too) trained worse
//! ([`crate::history`], session 22).
//!
//! **Measured** (Sorting, `QUICK=1 --example sorting -- sorting 400`, background 11, 12 /
//! random-target 21, 22; weights seeds 0–3): the demo's top-1 is the truth on every frame up
//! to the landing (frames 0–95, every seed; before, on none), and with the share the goal
//! frames too on seeds 0, 2 and 3. Acc over the four seeds 17.3 / 48.3 % (before 0.7–2 %);
//! with the built-in skill's masked member as well, the full protocol gives 39.6 / 59.6 %
//! (seed 0). On Insertion's p2p it cost new target poses 31 points and on Rim the whole demo,
//! so only the built-in Sorting asks for it ([`crate::skill::SORTING_ASSOCIATION_FIT`]).
//! Numbers in [`crate::history`], session 21.

use std::collections::HashMap;

use vgs_geometry::KernelKind;

use crate::data::KernelFrame;
use crate::objective::TransitionChanges;

/// Sets every transition's [`TransitionChanges::fit`] from its candidates' associations'
/// credits (module docs). `identities[pass][t][i]`: the identity of frame `t`'s point `i` on
/// the forward (0) and backward (1) pass; `carried`: the same with
/// [`crate::chain::TrackRules::with_movers`], for the carried extension
/// ([`crate::objective::ObjectiveConfig::association_carry`]; `None`: without it); `moving`:
/// the transitions the credit sums over; `share`:
/// [`crate::objective::ObjectiveConfig::association_share`].
#[allow(clippy::too_many_arguments)]
pub fn fit_associations(
    changes: &mut [TransitionChanges],
    pairs: &[(usize, usize)],
    frames: &[&KernelFrame],
    kind: KernelKind,
    identities: &[Vec<Vec<u64>>; 2],
    carried: Option<&[Vec<Vec<u64>>; 2]>,
    moving: &[usize],
    share: f64,
) {
    let k = kind.spec().node_count();
    let keys = association_keys(identities, frames, k);
    let totals = association_totals(&keys, changes, pairs, moving);
    // Changes are negative for closing: the best association has the smallest total.
    let best = totals.iter().flat_map(|t| t.values().copied()).fold(0.0f64, f64::min);
    let credit_on = |t: usize, len: usize| -> Vec<f32> {
        let credit: Vec<f32> = (0..len)
            .map(|j| {
                let on = |pass: usize| {
                    keys[pass].get(t).and_then(|f| f.get(j)).and_then(|key| totals[pass].get(key.as_slice()))
                };
                on(0).into_iter().chain(on(1)).copied().fold(0.0f64, f64::min) as f32
            })
            .collect();
        let best_here = credit.iter().copied().fold(0.0f32, f32::min);
        if best < 0.0 && f64::from(best_here) <= share * best {
            credit
        } else {
            vec![]
        }
    };
    for (c, &(a, b)) in changes.iter_mut().zip(pairs) {
        c.fit = Some((credit_on(a, c.forward.len()), credit_on(b, c.backward.len())));
    }
    if let Some(carried) = carried {
        carry_best_association(changes, pairs, frames, k, &keys, &totals, carried);
    }
}

/// Per pass, frame and candidate: the sorted identities of its points (its association).
fn association_keys(identities: &[Vec<Vec<u64>>; 2], frames: &[&KernelFrame], k: usize) -> Vec<Vec<Vec<Vec<u64>>>> {
    identities
        .iter()
        .map(|pass| {
            frames
                .iter()
                .enumerate()
                .map(|(t, frame)| {
                    frame
                        .candidates
                        .chunks_exact(k)
                        .map(|candidate| {
                            let mut key: Vec<u64> = candidate
                                .iter()
                                .map(|&i| pass.get(t).and_then(|ids| ids.get(i as usize)).copied().unwrap_or(u64::MAX))
                                .collect();
                            key.sort_unstable();
                            key
                        })
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// Per pass, each association's credit: its candidates' changes summed over the moving
/// transitions' two sides, divided by the number of sides (module docs).
fn association_totals<'a>(
    keys: &'a [Vec<Vec<Vec<u64>>>],
    changes: &[TransitionChanges],
    pairs: &[(usize, usize)],
    moving: &[usize],
) -> Vec<HashMap<&'a [u64], f64>> {
    let sides = (2 * moving.len()).max(1) as f64;
    keys.iter()
        .map(|pass| {
            let mut total: HashMap<&[u64], f64> = HashMap::new();
            for &i in moving {
                let (Some(&(a, b)), Some(c)) = (pairs.get(i), changes.get(i)) else { continue };
                for (side, t) in [(&c.forward, a), (&c.backward, b)] {
                    for (key, &d) in pass.get(t).into_iter().flatten().zip(side) {
                        *total.entry(key.as_slice()).or_insert(0.0) += f64::from(d) / sides;
                    }
                }
            }
            total
        })
        .collect()
}

/// The carried extension ([`crate::objective::ObjectiveConfig::association_carry`]): on
/// every side the fit left empty, the candidates whose *carried* association (`carried`: the
/// identities of a pass with [`crate::chain::TrackRules::with_movers`]) is the demo's best
/// association's get its credit, the others 0; a side without such a candidate stays empty.
/// The best association (by the tracked identities' `keys` and `totals`, the pass and key
/// with the smallest total) is found in the carried identities by its candidates: the
/// carried key most of them have.
fn carry_best_association(
    changes: &mut [TransitionChanges],
    pairs: &[(usize, usize)],
    frames: &[&KernelFrame],
    k: usize,
    keys: &[Vec<Vec<Vec<u64>>>],
    totals: &[HashMap<&[u64], f64>],
    carried: &[Vec<Vec<u64>>; 2],
) {
    let Some((pass, best_key, best)) = totals
        .iter()
        .enumerate()
        .flat_map(|(p, t)| t.iter().map(move |(key, &v)| (p, *key, v)))
        .filter(|(_, key, v)| *v < 0.0 && !key.contains(&u64::MAX))
        .min_by(|a, b| a.2.total_cmp(&b.2).then_with(|| a.1.cmp(b.1)))
    else {
        return;
    };
    let carried_keys = association_keys(carried, frames, k);
    // The carried key most of the best association's candidates have.
    let mut votes: HashMap<&[u64], usize> = HashMap::new();
    for (plain, moved) in keys[pass].iter().zip(&carried_keys[pass]) {
        for (key, carried_key) in plain.iter().zip(moved) {
            if key.as_slice() == best_key {
                *votes.entry(carried_key.as_slice()).or_insert(0) += 1;
            }
        }
    }
    let Some(target) = votes.into_iter().max_by(|a, b| a.1.cmp(&b.1).then_with(|| b.0.cmp(a.0))).map(|(key, _)| key)
    else {
        return;
    };
    let side = |t: usize, len: usize| -> Vec<f32> {
        let Some(frame_keys) = carried_keys[pass].get(t) else { return vec![] };
        if frame_keys.len() != len || !frame_keys.iter().any(|key| key.as_slice() == target) {
            return vec![];
        }
        frame_keys.iter().map(|key| if key.as_slice() == target { best as f32 } else { 0.0 }).collect()
    };
    for (c, &(a, b)) in changes.iter_mut().zip(pairs) {
        let (len_a, len_b) = (c.forward.len(), c.backward.len());
        if let Some((first, second)) = c.fit.as_mut() {
            if first.is_empty() {
                *first = side(a, len_a);
            }
            if second.is_empty() {
                *second = side(b, len_b);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vgs_geometry::Point2;

    /// A p2p frame of three points, candidates (0, 1), (0, 2), (1, 2).
    fn frame() -> KernelFrame {
        KernelFrame {
            points: (0..3).map(|i| Point2::new(10.0 * f64::from(i), 0.0)).collect(),
            candidates: vec![0, 1, 0, 2, 1, 2],
            norms: vec![10.0, 20.0, 10.0],
            ..KernelFrame::default()
        }
    }

    #[test]
    fn an_association_is_credited_with_its_whole_demo_and_weak_frames_teach_nothing() {
        // Three frames of three points (candidates (0,1), (0,2), (1,2)); transitions (0,1)
        // and (1,2). Points 0 and 1 keep their identities 7 and 8 throughout; point 2 is a
        // new point (identity 20 + t) on every frame.
        let frames = [frame(), frame(), frame()];
        let refs: Vec<&KernelFrame> = frames.iter().collect();
        let ids: Vec<Vec<u64>> = (0..3).map(|t| vec![7, 8, 20 + t as u64]).collect();
        let identities = [ids.clone(), ids];
        let pairs = [(0, 1), (1, 2)];
        // Candidate (0,1) closes a little on every side; (0,2) closes much, once.
        let mut changes = vec![
            TransitionChanges {
                forward: vec![-0.2, -1.0, 0.0],
                backward: vec![-0.2, 0.0, 0.0],
                links: vec![],
                fit: None,
            },
            TransitionChanges {
                forward: vec![-0.2, 0.0, 0.0],
                backward: vec![-0.2, 0.0, 0.0],
                links: vec![],
                fit: None,
            },
        ];
        fit_associations(&mut changes, &pairs, &refs, KernelKind::P2p, &identities, None, &[0, 1], 0.9);
        let (forward, backward) = changes[0].fit.clone().unwrap();
        // (7, 8): four sides of −0.2 over four sides; (7, 20): −1.0 over four.
        assert!((forward[0] + 0.2).abs() < 1e-6 && (forward[1] + 0.25).abs() < 1e-6, "{forward:?}");
        assert_eq!(forward[2], 0.0);
        // Frame 1's best is (7, 8) at −0.2, below 0.9 of the demo's best (−0.25): no fit.
        assert!(backward.is_empty(), "{backward:?}");
        // With a lower share every frame is fitted.
        fit_associations(&mut changes, &pairs, &refs, KernelKind::P2p, &identities, None, &[0, 1], 0.5);
        let (_, backward) = changes[0].fit.clone().unwrap();
        assert!((backward[0] + 0.2).abs() < 1e-6, "{backward:?}");
    }

    /// A frame the fit leaves empty, where the best association's block point has a new
    /// identity (its track ended), is taught by the carried identities: the candidate that
    /// carries the best association there takes its credit, the others 0. A frame where no
    /// candidate carries it stays empty, and fitted frames keep their fit.
    #[test]
    fn the_best_association_is_carried_onto_the_frames_the_fit_leaves_empty() {
        let frames = [frame(), frame(), frame(), frame()];
        let refs: Vec<&KernelFrame> = frames.iter().collect();
        // Point 1 is the best association's second point on frames 0 and 1, lost after.
        let plain: Vec<Vec<u64>> = vec![vec![7, 8, 20], vec![7, 8, 21], vec![7, 30, 31], vec![7, 40, 41]];
        // Carried, it keeps one identity on frame 2; on frame 3 nothing carries it.
        let carried: Vec<Vec<u64>> =
            vec![vec![100, 101, 200], vec![100, 101, 201], vec![100, 101, 202], vec![100, 300, 301]];
        let pairs = [(0, 1), (1, 2), (2, 3)];
        let change = |forward: [f32; 3], backward: [f32; 3]| TransitionChanges {
            forward: forward.to_vec(),
            backward: backward.to_vec(),
            links: vec![],
            fit: None,
        };
        let mut changes = vec![
            change([-0.2, 0.0, 0.0], [-0.2, 0.0, 0.0]),
            change([-0.2, 0.0, 0.0], [0.0; 3]),
            change([0.0; 3], [0.0; 3]),
        ];
        let ids = [plain.clone(), plain];
        let moving = [0, 1, 2];
        fit_associations(&mut changes, &pairs, &refs, KernelKind::P2p, &ids, None, &moving, 0.9);
        assert!(changes[1].fit.as_ref().unwrap().1.is_empty(), "frame 2 is below the share");
        let before = changes[0].fit.clone();
        let carried = [carried.clone(), carried];
        fit_associations(&mut changes, &pairs, &refs, KernelKind::P2p, &ids, Some(&carried), &moving, 0.9);
        // (7, 8): three sides of −0.2 over six sides.
        let (_, frame2) = changes[1].fit.clone().unwrap();
        assert_eq!(frame2.len(), 3);
        assert!((frame2[0] + 0.1).abs() < 1e-6 && frame2[1] == 0.0 && frame2[2] == 0.0, "{frame2:?}");
        let (frame2_ahead, frame3) = changes[2].fit.clone().unwrap();
        assert_eq!(frame2_ahead, frame2);
        assert!(frame3.is_empty(), "nothing carries the association on frame 3: {frame3:?}");
        assert_eq!(changes[0].fit, before, "fitted frames keep their fit");
    }

    #[test]
    fn a_demo_without_closing_credit_fits_nothing() {
        let frames = [frame(), frame()];
        let refs: Vec<&KernelFrame> = frames.iter().collect();
        let ids: Vec<Vec<u64>> = (0..2).map(|_| vec![1, 2, 3]).collect();
        let mut changes =
            vec![TransitionChanges { forward: vec![0.3, 0.0, 0.1], backward: vec![0.0; 3], links: vec![], fit: None }];
        fit_associations(&mut changes, &[(0, 1)], &refs, KernelKind::P2p, &[ids.clone(), ids], None, &[0], 0.9);
        let (forward, backward) = changes[0].fit.clone().unwrap();
        assert!(forward.is_empty() && backward.is_empty());
    }
}

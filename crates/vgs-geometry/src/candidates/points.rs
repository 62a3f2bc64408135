//! Generic enumeration from points, driven by a kernel's roles and symmetries.
//!
//! The enumerator is an odometer over the `node_count` slots of a tuple. Slot `q` takes the
//! smallest admissible value at or above its lower bound: the previous slot + 1 inside a role
//! with interchangeable nodes (ascending), the first slot of the previous role of its class + 1
//! at the start of an interchangeable role (roles ordered by first index), 0 otherwise; a value
//! already used in the tuple, or closing a line role that spans less than the minimum length,
//! is skipped. When no value fits, it backtracks. Each canonical tuple is thus reached once, in
//! lexicographic order.

use std::iter::FusedIterator;

use nalgebra::Point2;

use super::{points_within_cap, spec_candidate_count, to_index, CandidateChunk, CandidateConfig};
use crate::geometry_error::{ensure_finite_points, GeometryError};
use crate::kernel::{KernelKind, KernelSpec, Primitive};

/// Streams the candidates of `kind` over `points` (see [`crate::candidates`] for the tuple
/// layout, filter and cap). Errors: invalid config, non-finite points, more than `u32` points.
pub fn enumerate_point_candidates<'a>(
    kind: KernelKind,
    points: &'a [Point2<f64>],
    config: &CandidateConfig,
) -> Result<PointCandidates<'a>, GeometryError> {
    config.validate()?;
    ensure_finite_points(points, "candidate point")?;
    let spec = kind.spec();
    let max_used = points_within_cap(points.len(), config.max_candidates, |n| spec_candidate_count(spec, n));
    let kept = drop_duplicates(points, config.min_point_separation_px, max_used)?;
    let used = points_within_cap(kept.len(), config.max_candidates, |n| spec_candidate_count(spec, n));
    let slots = slot_rules(spec);
    let finished = slots.is_empty();
    Ok(PointCandidates {
        spec,
        points,
        kept,
        used,
        chunk_size: config.chunk_size,
        min_line_length: config.min_line_length_px,
        values: vec![0; slots.len()],
        slots,
        depth: 0,
        start: 0,
        finished,
    })
}

/// Greedy duplicate removal in rank order; stops once `enough` points are kept.
fn drop_duplicates(points: &[Point2<f64>], min_separation: f64, enough: usize) -> Result<Vec<u32>, GeometryError> {
    let mut kept: Vec<u32> = Vec::with_capacity(enough);
    for (i, p) in points.iter().enumerate() {
        if kept.len() >= enough {
            break;
        }
        let isolated = kept.iter().all(|&j| (points[j as usize] - p).norm() >= min_separation);
        if isolated {
            kept.push(to_index(i, points.len())?);
        }
    }
    Ok(kept)
}

/// What constrains one slot of the tuple.
#[derive(Debug, Clone, Copy)]
struct SlotRule {
    /// Slot holding the lower bound (`value > values[slot]`), if any.
    above_slot: Option<usize>,
    /// First slot of this slot's role.
    role_start: usize,
    /// Set on the last slot of a line role: check the role's span there.
    closes_line: bool,
}

fn slot_rules(spec: &KernelSpec) -> Vec<SlotRule> {
    let mut rules = Vec::with_capacity(spec.node_count());
    let mut role_first_slot = Vec::with_capacity(spec.roles.len());
    for (r, role) in spec.roles.iter().enumerate() {
        let role_start = rules.len();
        role_first_slot.push(role_start);
        let previous_in_class = spec
            .interchangeable_roles
            .iter()
            .find_map(|class| {
                let at = class.iter().position(|&x| x == r)?;
                at.checked_sub(1).map(|prev| class[prev])
            })
            .and_then(|prev_role| role_first_slot.get(prev_role).copied());
        for k in 0..role.nodes.len() {
            let above_slot = match (k, role.nodes_interchangeable) {
                (0, _) => previous_in_class,
                (_, true) => Some(role_start + k - 1),
                (_, false) => None,
            };
            rules.push(SlotRule {
                above_slot,
                role_start,
                closes_line: role.primitive == Primitive::Line && k + 1 == role.nodes.len(),
            });
        }
    }
    rules
}

/// Iterator of [`CandidateChunk`]s over points; see [`enumerate_point_candidates`].
#[derive(Debug, Clone)]
pub struct PointCandidates<'a> {
    spec: &'static KernelSpec,
    points: &'a [Point2<f64>],
    kept: Vec<u32>,
    used: usize,
    chunk_size: usize,
    min_line_length: f64,
    slots: Vec<SlotRule>,
    /// Current tuple, as positions into `kept`.
    values: Vec<usize>,
    depth: usize,
    start: usize,
    finished: bool,
}

impl PointCandidates<'_> {
    /// The kernel being enumerated.
    pub fn kind(&self) -> KernelKind {
        self.spec.kind
    }

    /// Indices per candidate.
    pub fn node_count(&self) -> usize {
        self.spec.node_count()
    }

    /// Indices of the points that survived the duplicate filter (up to the cap), ascending.
    pub fn kept_points(&self) -> &[u32] {
        &self.kept
    }

    /// Indices of the points candidates are drawn from (the first kept ones, within the cap).
    pub fn used_points(&self) -> &[u32] {
        &self.kept[..self.used]
    }

    /// Unfiltered count over the used points: an upper bound on what the stream yields
    /// (exact when no line is shorter than the minimum).
    pub fn upper_bound(&self) -> u64 {
        spec_candidate_count(self.spec, self.used)
    }

    fn point(&self, position: usize) -> Point2<f64> {
        self.points[self.kept[position] as usize]
    }

    fn lower_bound(&self, slot: usize) -> usize {
        self.slots[slot].above_slot.map_or(0, |above| self.values[above] + 1)
    }

    fn admissible(&self, slot: usize, value: usize) -> bool {
        if self.values[..slot].contains(&value) {
            return false;
        }
        let rule = self.slots[slot];
        if rule.closes_line {
            let candidate = self.point(value);
            let span = (rule.role_start..slot)
                .flat_map(|a| (a..=slot).map(move |b| (a, b)))
                .map(|(a, b)| {
                    let pa = self.point(self.values[a]);
                    let pb = if b == slot { candidate } else { self.point(self.values[b]) };
                    (pa - pb).norm()
                })
                .fold(0.0, f64::max);
            return span >= self.min_line_length;
        }
        true
    }

    /// Moves to the next complete tuple; false when exhausted.
    fn advance(&mut self) -> bool {
        if self.finished {
            return false;
        }
        let k = self.slots.len();
        if self.depth == k {
            self.depth -= 1;
            self.start = self.values[self.depth] + 1;
        }
        loop {
            let found = (self.start..self.used).find(|&v| self.admissible(self.depth, v));
            match found {
                Some(v) => {
                    self.values[self.depth] = v;
                    self.depth += 1;
                    if self.depth == k {
                        return true;
                    }
                    self.start = self.lower_bound(self.depth);
                }
                None if self.depth == 0 => {
                    self.finished = true;
                    return false;
                }
                None => {
                    self.depth -= 1;
                    self.start = self.values[self.depth] + 1;
                }
            }
        }
    }
}

impl Iterator for PointCandidates<'_> {
    type Item = CandidateChunk;

    fn next(&mut self) -> Option<CandidateChunk> {
        let k = self.slots.len();
        let mut indices = Vec::with_capacity(self.chunk_size.saturating_mul(k).min(1 << 20));
        while indices.len() < self.chunk_size.saturating_mul(k) && self.advance() {
            indices.extend(self.values.iter().map(|&position| self.kept[position]));
        }
        (!indices.is_empty()).then_some(CandidateChunk { node_count: k, indices })
    }
}

impl FusedIterator for PointCandidates<'_> {}

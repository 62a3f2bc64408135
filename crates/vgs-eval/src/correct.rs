//! The correctness predicate of ALGORITHM.md §5.4, decided by the world's ground truth.
//!
//! A candidate association — image points in the kernel's node order (p2p `[a, b]`, p2l
//! `[p, q1, q2]`, l2l `[a1, a2, b1, b2]`, p2c `[p, c1..c5]`, see `vgs_geometry::kernel`) — is
//! **correct** when every point falls in the region of the role its node belongs to, within
//! the scene's `tolerance_px`, for at least one of the role orders the kernel's symmetries
//! allow: roles listed together in the kernel spec's `interchangeable_roles` may be matched in
//! any order (p2p: either point on either role; l2l: either line on either role). Points
//! inside a role are all tested against that role's one region, so their order never matters.
//!
//! **Region test.** The parts map gives every pixel the label of the role region it shows (0 =
//! none). A point `p` is in the region of label `L` within tolerance `r` when the distance
//! from `p` to the nearest pixel carrying `L` — the pixel as the unit square
//! `[i, i+1) × [j, j+1)`, so `r = 0` means "the pixel containing `p`" — is at most `r`.
//! Non-finite points are in no region.
//!
//! **Cost.** A [`RegionMap`] only borrows a frame's label map; [`RegionMap::labels_near`]
//! scans at most `(2r + 2)²` pixels around one point (64 at the worlds' `r = 3`) and returns every
//! label found as a [`LabelSet`]. Candidates of the enumeration are indices into one point
//! list, so the labels of each point are computed once per frame ([`RegionMap::label_sets`])
//! and a candidate then costs a few bit tests per allowed role order
//! ([`KernelJudge::candidate_is_correct`]): millions of candidates per second.
//!
//! **Line roles also need the line's direction** ([`KernelJudge::is_correct_with_lines`],
//! ALGORITHM.md §5.4: "within 10°"): a line role's band around a ruler edge or a pen's axis
//! also holds short segments *across* it (tick marks, print, a silhouette's end), whose two
//! points lie in the band while their line points anywhere. So where the frame's truth gives
//! each line role's projected segment, a candidate's line for that role must be within
//! [`LINE_ANGLE_DEG`] of it as well. [`KernelJudge::is_correct`] is the region test alone.
//!
//! **Conic roles may be hidden in part** ([`KernelJudge::is_correct_with_shapes`], session 7):
//! a detected ellipse puts its five nodes all round the rim, and where the stylus rests on the
//! rim (the task's goal) it hides the rim's band under one of them, so the region test alone
//! rejected the true association on every goal frame. Where the frame's truth gives a conic
//! role's projected conic, any node of that role also counts when it lies within twice the
//! tolerance of the conic ([`conic_node_agrees`]), hidden or not: looser than the region
//! outside the rim (6 px against 3 px on the worlds), tighter inside (the band of the rendered
//! Rim reaches ≈ 8 px in with the tolerance). The point role is never judged this way, and
//! the candidate-level tests ([`KernelJudge::candidate_is_correct`],
//! [`KernelJudge::could_be_correct`], used by `coverage`) stay region-only.
//!
//! Role names map to labels through the scene truth ([`SceneJudge::from_truth`]): a kernel's
//! `roles` (in the kernel's role order) → `roles[name].label`. A kernel's `alternatives` (role
//! tuples that state the same task equally well, e.g. Sorting's other block corners with the
//! slot corners they land on) are correct too: each adds its own allowed label orders.

use nalgebra::Point2;
use vgs_geometry::{KernelKind, KernelSpec};
use vgs_sim::raster::RenderedImage;
use vgs_sim::truth::{FrameTruth, SceneTruth};

use crate::EvalError;

/// Largest angle between a candidate's line and its line role's projected segment, degrees
/// (ALGORITHM.md §5.4).
pub const LINE_ANGLE_DEG: f64 = 10.0;

/// The angle between the lines through `a` and through `b`, degrees in `[0, 90]` (`NaN` for a
/// degenerate one).
pub fn line_angle_deg(a: [Point2<f64>; 2], b: [Point2<f64>; 2]) -> f64 {
    let (u, v) = (a[1] - a[0], b[1] - b[0]);
    let norms = u.norm() * v.norm();
    if norms.is_nan() || norms <= 1e-12 {
        return f64::NAN;
    }
    (u.dot(&v).abs() / norms).min(1.0).acos().to_degrees()
}

/// The direction test of a line role: the line through `line` is within [`LINE_ANGLE_DEG`] of
/// the role's projected `segment` (never for a degenerate one).
pub fn lines_agree(line: [Point2<f64>; 2], segment: [Point2<f64>; 2]) -> bool {
    line_angle_deg(line, segment) <= LINE_ANGLE_DEG
}

/// Whether a node of a conic role lies on the role's projected `conic`: within
/// `2 · tolerance_px` of it (Sampson distance), whether or not the role's region shows there.
///
/// A rim's region is the visible part of its band; where a stylus rests on the rim it hides
/// the band under one of the five points a detected ellipse places on it, and the region test
/// alone then rejected the true association on every frame of the goal state. Twice the
/// tolerance: the band (≈ 5 px wide on the rendered Rim, inside the projected rim) plus the
/// region's tolerance spans about that much about the curve (it is one-sided; this test is
/// symmetric, so it is looser outside the rim).
pub fn conic_node_agrees(conic: &vgs_geometry::Conic, node: &Point2<f64>, tolerance_px: f64) -> bool {
    conic.is_near(node, 2.0 * tolerance_px)
}

/// Each line role's label and projected segment (its first and last point) on one frame of
/// the truth; `label_of` maps a role name to its label (roles it does not know are left out).
pub fn line_segments(frame: &FrameTruth, label_of: impl Fn(&str) -> Option<u8>) -> Vec<(u8, [Point2<f64>; 2])> {
    frame
        .roles
        .iter()
        .filter(|(_, role)| role.kind == "line" && role.points.len() >= 2)
        .filter_map(|(name, role)| {
            let (a, b) = (role.points[0], role.points[role.points.len() - 1]);
            Some((label_of(name)?, [Point2::new(a[0], a[1]), Point2::new(b[0], b[1])]))
        })
        .collect()
}

/// Each conic role's label and projected conic (through its five points) on one frame of the
/// truth; `label_of` maps a role name to its label (roles it does not know, and five points
/// that fit no conic, are left out).
pub fn role_conics(frame: &FrameTruth, label_of: impl Fn(&str) -> Option<u8>) -> Vec<(u8, vgs_geometry::Conic)> {
    frame
        .roles
        .iter()
        .filter(|(_, role)| role.kind == "conic" && role.points.len() >= 5)
        .filter_map(|(name, role)| {
            let five: [Point2<f64>; 5] = std::array::from_fn(|i| Point2::new(role.points[i][0], role.points[i][1]));
            Some((label_of(name)?, vgs_geometry::Conic::fit_five_points(&five).ok()?))
        })
        .collect()
}

/// A set of parts-map labels (any of `0..=255`; the region test never reports 0).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct LabelSet([u64; 4]);

impl LabelSet {
    /// The empty set.
    pub const EMPTY: LabelSet = LabelSet([0; 4]);

    /// Adds `label`.
    pub fn insert(&mut self, label: u8) {
        self.0[(label >> 6) as usize] |= 1 << (label & 63);
    }

    /// Whether `label` is in the set.
    pub fn contains(&self, label: u8) -> bool {
        self.0[(label >> 6) as usize] & (1 << (label & 63)) != 0
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.0 == [0; 4]
    }

    /// Whether the two sets share a label.
    pub fn intersects(&self, other: &LabelSet) -> bool {
        self.0.iter().zip(&other.0).any(|(a, b)| a & b != 0)
    }

    /// The labels, ascending.
    pub fn iter(&self) -> impl Iterator<Item = u8> + '_ {
        (0..=255u8).filter(move |&l| self.contains(l))
    }
}

impl FromIterator<u8> for LabelSet {
    fn from_iter<T: IntoIterator<Item = u8>>(iter: T) -> Self {
        let mut set = LabelSet::EMPTY;
        iter.into_iter().for_each(|l| set.insert(l));
        set
    }
}

/// One frame's parts map with the region tolerance: answers "which role regions is this point
/// in" (see the module docs for the exact test).
#[derive(Debug, Clone, Copy)]
pub struct RegionMap<'a> {
    width: u32,
    height: u32,
    labels: &'a [u8],
    tolerance: f64,
}

impl<'a> RegionMap<'a> {
    /// A region map over a row-major `width × height` label map.
    pub fn new(labels: &'a [u8], width: u32, height: u32, tolerance_px: f64) -> Result<Self, EvalError> {
        let expected = width as usize * height as usize;
        if labels.len() != expected {
            return Err(EvalError::LabelMapSize { width, height, expected, got: labels.len() });
        }
        if !(tolerance_px.is_finite() && tolerance_px >= 0.0) {
            return Err(EvalError::InvalidTolerance(tolerance_px));
        }
        Ok(Self { width, height, labels, tolerance: tolerance_px })
    }

    /// The region map of a render's label buffer.
    pub fn from_render(image: &'a RenderedImage, tolerance_px: f64) -> Result<Self, EvalError> {
        Self::new(&image.label, image.width, image.height, tolerance_px)
    }

    /// The tolerance, pixels.
    pub fn tolerance_px(&self) -> f64 {
        self.tolerance
    }

    /// Every non-zero label whose region lies within the tolerance of `p`.
    pub fn labels_near(&self, p: Point2<f64>) -> LabelSet {
        let mut set = LabelSet::EMPTY;
        let (u, v, r) = (p.x, p.y, self.tolerance);
        if !(u.is_finite() && v.is_finite()) || self.labels.is_empty() {
            return set;
        }
        // Pixels i whose square [i, i + 1] can come within r of c (one spare on the low side).
        let span = |c: f64, size: u32| {
            let lo = (c - r - 1.0).floor().max(0.0);
            let hi = (c + r).floor().min(size as f64 - 1.0);
            (lo as i64, hi as i64)
        };
        let ((x0, x1), (y0, y1)) = (span(u, self.width), span(v, self.height));
        let r2 = r * r + 1e-12;
        for j in y0..=y1 {
            let dy = axis_gap(v, j as f64);
            if dy * dy > r2 {
                continue;
            }
            let row = j as usize * self.width as usize;
            for i in x0..=x1 {
                let dx = axis_gap(u, i as f64);
                let label = self.labels[row + i as usize];
                if label != 0 && dx * dx + dy * dy <= r2 {
                    set.insert(label);
                }
            }
        }
        set
    }

    /// Whether `p` is in the region of `label` within the tolerance.
    pub fn in_region(&self, p: Point2<f64>, label: u8) -> bool {
        label != 0 && self.labels_near(p).contains(label)
    }

    /// [`RegionMap::labels_near`] of every point: compute once per frame, then judge any number
    /// of candidates over these points with [`KernelJudge::candidate_is_correct`].
    pub fn label_sets(&self, points: &[Point2<f64>]) -> Vec<LabelSet> {
        points.iter().map(|&p| self.labels_near(p)).collect()
    }
}

/// Distance from coordinate `c` to the interval `[k, k + 1]`.
fn axis_gap(c: f64, k: f64) -> f64 {
    (k - c).max(c - (k + 1.0)).max(0.0)
}

/// One kernel of a task with the labels of its roles: decides whether a candidate of that
/// kernel is correct.
#[derive(Debug, Clone, PartialEq)]
pub struct KernelJudge {
    kind: KernelKind,
    role_names: Vec<String>,
    role_labels: Vec<u8>,
    /// Labels of each alternative role tuple (role order).
    alternative_labels: Vec<Vec<u8>>,
    /// For each allowed role order of the roles and of every alternative, the label every node
    /// must carry (deduplicated).
    node_labels: Vec<Vec<u8>>,
    /// Per node, whether it belongs to a conic role (fixed by the kind).
    conic_nodes: Vec<bool>,
}

impl KernelJudge {
    /// A judge for `kind` whose roles (in the kernel's role order) have labels `role_labels`.
    pub fn new(kind: KernelKind, role_labels: &[u8]) -> Result<Self, EvalError> {
        let names: Vec<String> = role_labels.iter().map(|l| format!("label {l}")).collect();
        Self::named(kind, names, role_labels)
    }

    /// A judge for kernel `index` of a scene's truth.
    pub fn from_truth(truth: &SceneTruth, index: usize) -> Result<Self, EvalError> {
        let kernel = truth
            .kernels
            .get(index)
            .ok_or_else(|| EvalError::InvalidConfig(format!("the truth has no kernel {index}")))?;
        let kind: KernelKind = kernel.kind.parse().map_err(|source| EvalError::UnknownKernel { index, source })?;
        let labels_of = |names: &[String]| -> Result<Vec<u8>, EvalError> {
            let labels = names
                .iter()
                .map(|name| truth.roles.get(name).map(|r| r.label).ok_or_else(|| EvalError::UnknownRole(name.clone())))
                .collect::<Result<Vec<u8>, _>>()?;
            if let Some(position) = labels.iter().position(|&l| l == 0) {
                return Err(EvalError::ZeroLabel(names[position].clone()));
            }
            Ok(labels)
        };
        let labels = labels_of(&kernel.roles)?;
        let mut judge = Self::named(kind, kernel.roles.clone(), &labels)?;
        for names in &kernel.alternatives {
            judge.add_alternative(&labels_of(names)?)?;
        }
        Ok(judge)
    }

    fn named(kind: KernelKind, role_names: Vec<String>, role_labels: &[u8]) -> Result<Self, EvalError> {
        let spec = kind.spec();
        let mut conic_nodes = vec![false; spec.node_count()];
        for role in spec.roles.iter().filter(|r| r.primitive == vgs_geometry::kernel::Primitive::Conic) {
            role.nodes.iter().for_each(|&n| conic_nodes[n] = true);
        }
        let mut judge = Self {
            kind,
            role_names,
            role_labels: Vec::new(),
            alternative_labels: Vec::new(),
            node_labels: Vec::new(),
            conic_nodes,
        };
        judge.node_labels = judge.orders_of(role_labels)?;
        judge.role_labels = role_labels.to_vec();
        Ok(judge)
    }

    /// Also accepts the role tuple with labels `role_labels` (the kernel's role order): a
    /// selection matching it, in any order the kernel's symmetries allow, is correct.
    pub fn add_alternative(&mut self, role_labels: &[u8]) -> Result<(), EvalError> {
        for labels in self.orders_of(role_labels)? {
            if !self.node_labels.contains(&labels) {
                self.node_labels.push(labels);
            }
        }
        self.alternative_labels.push(role_labels.to_vec());
        Ok(())
    }

    /// The node labels of every role order the symmetries allow for one role tuple.
    fn orders_of(&self, role_labels: &[u8]) -> Result<Vec<Vec<u8>>, EvalError> {
        let spec = self.kind.spec();
        if role_labels.len() != spec.roles.len() {
            return Err(EvalError::RoleCount { kernel: spec.name, expected: spec.roles.len(), got: role_labels.len() });
        }
        if let Some(position) = role_labels.iter().position(|&l| l == 0) {
            let name = self.role_names.get(position).cloned().unwrap_or_else(|| format!("role {position}"));
            return Err(EvalError::ZeroLabel(name));
        }
        let mut node_labels: Vec<Vec<u8>> = Vec::new();
        for order in role_orders(spec) {
            let mut labels = vec![0u8; spec.node_count()];
            for (role, &source) in spec.roles.iter().zip(&order) {
                for &node in role.nodes {
                    labels[node] = role_labels[source];
                }
            }
            if !node_labels.contains(&labels) {
                node_labels.push(labels);
            }
        }
        Ok(node_labels)
    }

    /// The kernel kind.
    pub fn kind(&self) -> KernelKind {
        self.kind
    }

    /// Role names in the kernel's role order (`"label L"` when built from labels alone).
    pub fn role_names(&self) -> &[String] {
        &self.role_names
    }

    /// Role labels in the kernel's role order.
    pub fn role_labels(&self) -> &[u8] {
        &self.role_labels
    }

    /// Labels of each alternative role tuple (role order); empty for most tasks.
    pub fn alternative_labels(&self) -> &[Vec<u8>] {
        &self.alternative_labels
    }

    /// The labels of all roles and alternatives: a point near none of them takes part in no
    /// correct candidate.
    pub fn relevant_labels(&self) -> LabelSet {
        self.role_labels.iter().chain(self.alternative_labels.iter().flatten()).copied().collect()
    }

    /// For each role order the kernel's symmetries allow (of the roles and of every
    /// alternative), the label each node must carry.
    pub fn allowed_node_labels(&self) -> &[Vec<u8>] {
        &self.node_labels
    }

    /// Whether nodes whose points carry `sets` (node order) form a correct association.
    pub fn sets_are_correct(&self, sets: &[LabelSet]) -> Result<bool, EvalError> {
        self.check_count(sets.len())?;
        Ok(self.node_labels.iter().any(|labels| labels.iter().zip(sets).all(|(&l, s)| s.contains(l))))
    }

    /// A necessary condition for some candidate over points carrying `sets` to be correct:
    /// for some allowed role order, every label has at least as many points carrying it as
    /// nodes requiring it (cheap; lets callers skip enumerations that cannot succeed).
    pub fn could_be_correct(&self, sets: &[LabelSet]) -> bool {
        self.node_labels.iter().any(|labels| {
            labels.iter().all(|&l| {
                let needed = labels.iter().filter(|&&m| m == l).count();
                sets.iter().filter(|s| s.contains(l)).count() >= needed
            })
        }) && sets.iter().filter(|s| s.intersects(&self.relevant_labels())).count() >= self.kind.spec().node_count()
    }

    /// Whether `points` (node order) form a correct association on `regions`.
    pub fn is_correct(&self, regions: &RegionMap<'_>, points: &[Point2<f64>]) -> Result<bool, EvalError> {
        self.check_count(points.len())?;
        self.sets_are_correct(&regions.label_sets(points))
    }

    /// [`KernelJudge::is_correct`] with the direction test of the line roles: `segments` holds
    /// this frame's projected segment of each line role by label ([`line_segments`]; a line
    /// role without one gets no direction test). For each allowed role order, every point must
    /// be in its role's region and every line role's line within [`LINE_ANGLE_DEG`] of its
    /// segment.
    pub fn is_correct_with_lines(
        &self,
        regions: &RegionMap<'_>,
        points: &[Point2<f64>],
        segments: &[(u8, [Point2<f64>; 2])],
    ) -> Result<bool, EvalError> {
        self.is_correct_with_shapes(regions, points, segments, &[])
    }

    /// [`KernelJudge::is_correct_with_lines`] where a conic role's node may also miss the
    /// role's region if it lies on the role's projected conic ([`conic_node_agrees`]):
    /// `conics` holds this frame's conic of each conic role by label ([`role_conics`]).
    pub fn is_correct_with_shapes(
        &self,
        regions: &RegionMap<'_>,
        points: &[Point2<f64>],
        segments: &[(u8, [Point2<f64>; 2])],
        conics: &[(u8, vgs_geometry::Conic)],
    ) -> Result<bool, EvalError> {
        self.check_count(points.len())?;
        let sets = regions.label_sets(points);
        let spec = self.kind.spec();
        let node_agrees = |n: usize, label: u8| {
            sets[n].contains(label)
                || (self.conic_nodes[n]
                    && conics
                        .iter()
                        .any(|(l, conic)| *l == label && conic_node_agrees(conic, &points[n], regions.tolerance_px())))
        };
        Ok(self.node_labels.iter().any(|labels| {
            labels.iter().enumerate().all(|(n, &l)| node_agrees(n, l))
                && spec.roles.iter().filter(|r| r.primitive == vgs_geometry::kernel::Primitive::Line).all(|role| {
                    let label = labels[role.nodes[0]];
                    let line = [points[role.nodes[0]], points[role.nodes[role.nodes.len() - 1]]];
                    segments.iter().find(|(l, _)| *l == label).is_none_or(|(_, segment)| lines_agree(line, *segment))
                })
        }))
    }

    /// Whether `candidate` — indices into the points whose label sets are `point_sets` — is a
    /// correct association.
    pub fn candidate_is_correct(&self, point_sets: &[LabelSet], candidate: &[u32]) -> Result<bool, EvalError> {
        self.check_count(candidate.len())?;
        if let Some(&index) = candidate.iter().find(|&&i| i as usize >= point_sets.len()) {
            return Err(EvalError::IndexOutOfRange { index, count: point_sets.len() });
        }
        Ok(self
            .node_labels
            .iter()
            .any(|labels| labels.iter().zip(candidate).all(|(&l, &i)| point_sets[i as usize].contains(l))))
    }

    fn check_count(&self, got: usize) -> Result<(), EvalError> {
        let spec = self.kind.spec();
        if got == spec.node_count() {
            Ok(())
        } else {
            Err(EvalError::WrongPointCount { kernel: spec.name, expected: spec.node_count(), got })
        }
    }
}

/// Every assignment of source roles to the spec's roles allowed by `interchangeable_roles`:
/// `order[r]` is the role whose label spec role `r` takes.
fn role_orders(spec: &KernelSpec) -> Vec<Vec<usize>> {
    let mut orders = vec![(0..spec.roles.len()).collect::<Vec<usize>>()];
    for class in spec.interchangeable_roles {
        let mut next = Vec::new();
        for order in &orders {
            for permuted in permutations(class) {
                let mut o = order.clone();
                for (&slot, &source) in class.iter().zip(&permuted) {
                    o[slot] = order[source];
                }
                next.push(o);
            }
        }
        orders = next;
    }
    orders
}

/// All orderings of `items`.
fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
    if items.len() <= 1 {
        return vec![items.to_vec()];
    }
    let mut out = Vec::new();
    for (i, &first) in items.iter().enumerate() {
        let rest: Vec<usize> = items.iter().enumerate().filter(|&(j, _)| j != i).map(|(_, &x)| x).collect();
        for mut tail in permutations(&rest) {
            tail.insert(0, first);
            out.push(tail);
        }
    }
    out
}

/// The judges of every kernel of a scene, built once per scene from its truth.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneJudge {
    tolerance_px: f64,
    kernels: Vec<KernelJudge>,
}

impl SceneJudge {
    /// Judges for all kernels of `truth`, with its tolerance.
    pub fn from_truth(truth: &SceneTruth) -> Result<Self, EvalError> {
        let kernels = (0..truth.kernels.len()).map(|i| KernelJudge::from_truth(truth, i)).collect::<Result<_, _>>()?;
        if !(truth.tolerance_px.is_finite() && truth.tolerance_px >= 0.0) {
            return Err(EvalError::InvalidTolerance(truth.tolerance_px));
        }
        Ok(Self { tolerance_px: truth.tolerance_px, kernels })
    }

    /// The truth's region tolerance, pixels.
    pub fn tolerance_px(&self) -> f64 {
        self.tolerance_px
    }

    /// The kernels, in the truth's order.
    pub fn kernels(&self) -> &[KernelJudge] {
        &self.kernels
    }

    /// The region map of one frame's render, with the scene's tolerance.
    pub fn regions<'a>(&self, image: &'a RenderedImage) -> Result<RegionMap<'a>, EvalError> {
        RegionMap::from_render(image, self.tolerance_px)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn role_orders_follow_the_kernel_symmetries() {
        assert_eq!(role_orders(KernelKind::P2p.spec()).len(), 2);
        assert_eq!(role_orders(KernelKind::L2l.spec()).len(), 2);
        assert_eq!(role_orders(KernelKind::P2l.spec()), vec![vec![0, 1]]);
        assert_eq!(role_orders(KernelKind::P2c.spec()), vec![vec![0, 1]]);
        assert_eq!(permutations(&[0, 1, 2]).len(), 6);
    }

    #[test]
    fn label_sets_hold_any_label() {
        let set: LabelSet = [1u8, 64, 200, 255].into_iter().collect();
        assert_eq!(set.iter().collect::<Vec<_>>(), vec![1, 64, 200, 255]);
        assert!(!set.contains(2) && !set.is_empty() && LabelSet::EMPTY.is_empty());
        assert!(set.intersects(&[255u8].into_iter().collect()));
    }
}

//! Candidate enumeration (ALGORITHM.md §3.3): every association of detected points to a
//! kernel's nodes, each exactly once modulo the kernel's symmetries, streamed in chunks.
//!
//! **Tuple layout.** A candidate is `node_count` point indices (`u32`, into the caller's point
//! slice) in the kernel's node order ([`crate::kernel`]). Chunks are flat: candidate `c` of a
//! [`CandidateChunk`] is `indices[c * node_count .. (c + 1) * node_count]`. Each tuple is in
//! canonical form ([`KernelSpec::canonical_form`]): ascending inside a role whose nodes are
//! interchangeable, interchangeable roles ordered by their smallest index. Candidates come in
//! lexicographic order of that form. So p2p `[a, b]` has `a < b`; p2l `[p, q1, q2]` has
//! `q1 < q2`; l2l `[a1, a2, b1, b2]` has `a1 < a2`, `b1 < b2`, `a1 < b1`; p2c `[p, c1..c5]` has
//! `c1 < … < c5`.
//!
//! **Counts** (unfiltered, [`candidate_count`]): `∏_roles C(remaining, size)` divided by
//! `k!` for each class of `k` interchangeable roles — p2p `C(N,2)`, p2l `N·C(N−1,2)`, l2l from
//! points `C(N,2)·C(N−2,2)/2`, p2c `N·C(N−1,5)`; l2l from segments `C(L,2)`; p2l from
//! keypoints onto segments `N·L` ([`enumerate_point_line_candidates`]); p2c from keypoints onto
//! detected ellipses `N·E` ([`enumerate_point_conic_candidates`]).
//!
//! **Degenerate-candidate filter.** Points are taken to be in detector rank order (strongest
//! first). A point closer than `min_point_separation_px` to an earlier kept point is a
//! duplicate detection and is dropped before enumeration (greedy, in the given order), so no
//! candidate contains two coincident points. A line role whose points span less than
//! `min_line_length_px` is skipped during enumeration; so is a segment shorter than that.
//! Conic roles are not fitted here (that would cost an SVD per candidate):
//! [`crate::error::kernel_error`] reports a degenerate conic, and callers skip it.
//!
//! **Cap.** Counts explode (p2c with 60 points: 3·10⁸), so `max_candidates` bounds the
//! *unfiltered* count: enumeration uses the first `n` kept points, `n` the largest with
//! `candidate_count(kind, n) ≤ max_candidates` (segments likewise with `C(n,2)`). Dropping the
//! weakest points, rather than stopping part-way through the lexicographic order, keeps every
//! association among the strongest points and never biases towards point 0. The default,
//! 120,000, keeps p2p and p2l at N = 60 (1,770 and 102,660) whole, l2l from points at 32
//! points, p2c at 18.
//!
//! **Streaming.** [`PointCandidates`] and [`SegmentPairs`] are iterators of chunks of at most
//! `chunk_size` candidates; memory is `O(chunk_size · node_count + N)` whatever the count.

mod point_conics;
mod point_lines;
mod points;
mod segments;

pub use point_conics::{enumerate_point_conic_candidates, CONIC_POINTS};
pub use point_lines::{enumerate_point_line_candidates, PointLines};
pub use points::{enumerate_point_candidates, PointCandidates};
pub use segments::{enumerate_segment_pairs, segment_endpoints, SegmentPairs};

use crate::geometry_error::GeometryError;
use crate::kernel::{KernelKind, KernelSpec};

/// Limits and filters of candidate enumeration.
#[derive(Debug, Clone, PartialEq)]
pub struct CandidateConfig {
    /// Upper bound on the unfiltered candidate count per frame (see the module docs).
    pub max_candidates: u64,
    /// Candidates per chunk (≥ 1).
    pub chunk_size: usize,
    /// Points closer than this to an earlier kept point are duplicates, pixels (≥ 0).
    pub min_point_separation_px: f64,
    /// Lines (and segments) shorter than this are skipped, pixels (≥ 0).
    pub min_line_length_px: f64,
}

impl Default for CandidateConfig {
    fn default() -> Self {
        Self { max_candidates: 120_000, chunk_size: 4096, min_point_separation_px: 5.0, min_line_length_px: 8.0 }
    }
}

impl CandidateConfig {
    /// `Err(InvalidConfig)` for a zero chunk size or a negative / non-finite threshold.
    pub fn validate(&self) -> Result<(), GeometryError> {
        if self.chunk_size == 0 {
            return Err(GeometryError::InvalidConfig { what: "chunk_size must be at least 1" });
        }
        let valid = |x: f64| x.is_finite() && x >= 0.0;
        if !valid(self.min_point_separation_px) {
            return Err(GeometryError::InvalidConfig { what: "min_point_separation_px must be finite and ≥ 0" });
        }
        if !valid(self.min_line_length_px) {
            return Err(GeometryError::InvalidConfig { what: "min_line_length_px must be finite and ≥ 0" });
        }
        Ok(())
    }
}

/// A bounded batch of candidates, flat (see the module docs for the layout).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CandidateChunk {
    node_count: usize,
    indices: Vec<u32>,
}

impl CandidateChunk {
    /// Nodes per candidate (the stride of [`CandidateChunk::indices`]).
    pub fn node_count(&self) -> usize {
        self.node_count
    }

    /// Number of candidates in the chunk.
    pub fn len(&self) -> usize {
        self.indices.len() / self.node_count.max(1)
    }

    /// Whether the chunk holds no candidate.
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }

    /// All indices, candidate after candidate.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// The candidates, one slice of `node_count` indices each.
    pub fn iter(&self) -> std::slice::ChunksExact<'_, u32> {
        self.indices.chunks_exact(self.node_count.max(1))
    }

    /// The flat index vector.
    pub fn into_indices(self) -> Vec<u32> {
        self.indices
    }
}

impl<'a> IntoIterator for &'a CandidateChunk {
    type Item = &'a [u32];
    type IntoIter = std::slice::ChunksExact<'a, u32>;

    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// Exact number of candidates of `kind` over `n_points` points before filtering
/// (saturates at `u64::MAX`).
pub fn candidate_count(kind: KernelKind, n_points: usize) -> u64 {
    spec_candidate_count(kind.spec(), n_points)
}

/// Exact number of l2l candidates from `n_segments` segments before filtering: `C(L, 2)`.
pub fn segment_pair_count(n_segments: usize) -> u64 {
    saturate(binomial(n_segments as u128, 2))
}

/// [`candidate_count`] for any table entry.
pub fn spec_candidate_count(spec: &KernelSpec, n_points: usize) -> u64 {
    let mut remaining = n_points as u128;
    let mut total: u128 = 1;
    for role in spec.roles {
        let size = role.nodes.len() as u128;
        if remaining < size {
            return 0;
        }
        let ways =
            if role.nodes_interchangeable { binomial(remaining, size) } else { falling_factorial(remaining, size) };
        total = total.saturating_mul(ways);
        remaining -= size;
    }
    for class in spec.interchangeable_roles {
        total /= falling_factorial(class.len() as u128, class.len() as u128).max(1);
    }
    saturate(total)
}

/// The largest `n ≤ available` whose count `count(n)` stays within `max_candidates`.
fn points_within_cap(available: usize, max_candidates: u64, count: impl Fn(usize) -> u64) -> usize {
    let mut n = 0;
    while n < available && count(n + 1) <= max_candidates {
        n += 1;
    }
    n
}

fn saturate(x: u128) -> u64 {
    u64::try_from(x).unwrap_or(u64::MAX)
}

/// `C(n, k)`, exact while it fits, saturating otherwise.
fn binomial(n: u128, k: u128) -> u128 {
    if k > n {
        return 0;
    }
    let k = k.min(n - k);
    let mut result: u128 = 1;
    for i in 0..k {
        // result · (n − i) is divisible by (i + 1) after the multiplication.
        result = match result.checked_mul(n - i) {
            Some(product) => product / (i + 1),
            None => return u128::MAX,
        };
    }
    result
}

/// `n · (n − 1) ⋯ (n − k + 1)`, saturating.
fn falling_factorial(n: u128, k: u128) -> u128 {
    (0..k.min(n + 1)).fold(1u128, |acc, i| acc.saturating_mul(n.saturating_sub(i)))
}

/// Index of a point as a candidate entry; `Err(TooManyPoints)` beyond `u32`.
fn to_index(i: usize, count: usize) -> Result<u32, GeometryError> {
    u32::try_from(i).map_err(|_| GeometryError::TooManyPoints { count })
}

#[cfg(test)]
mod tests;

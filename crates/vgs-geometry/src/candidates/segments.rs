//! l2l candidates from detected line segments (§3.3: `C(L, 2)` unordered segment pairs).
//!
//! Candidates use the same l2l node order as point-based ones, over the flattened endpoint
//! list of [`segment_endpoints`]: segment `s` has endpoints `2s` and `2s + 1`, and the pair
//! `(i, j)`, `i < j`, is the tuple `[2i, 2i+1, 2j, 2j+1]`. Segments shorter than
//! `min_line_length_px` are dropped first; the cap then keeps the first `n` remaining segments
//! (detector order) with `C(n, 2) ≤ max_candidates`. Segments sharing an endpoint (corners)
//! are kept: they are distinct lines, unlike two detections of one point.

use std::iter::FusedIterator;

use nalgebra::Point2;

use super::{points_within_cap, segment_pair_count, to_index, CandidateChunk, CandidateConfig};
use crate::geometry_error::{ensure_finite_points, GeometryError};

/// Endpoints of `segments`, flattened: segment `s` → points `2s`, `2s + 1`.
pub fn segment_endpoints(segments: &[[Point2<f64>; 2]]) -> Vec<Point2<f64>> {
    segments.iter().flat_map(|s| s.iter().copied()).collect()
}

/// Streams the l2l candidates of `segments` (layout in the module docs). Errors: invalid
/// config, non-finite endpoints, more endpoints than `u32` indices.
pub fn enumerate_segment_pairs(
    segments: &[[Point2<f64>; 2]],
    config: &CandidateConfig,
) -> Result<SegmentPairs, GeometryError> {
    config.validate()?;
    let endpoint_count = segments.len().saturating_mul(2);
    let mut kept = Vec::new();
    for (s, [a, b]) in segments.iter().enumerate() {
        ensure_finite_points(&[*a, *b], "segment endpoint")?;
        if (b - a).norm() >= config.min_line_length_px {
            to_index(2 * s + 1, endpoint_count)?;
            kept.push(to_index(s, segments.len())?);
        }
    }
    let used = points_within_cap(kept.len(), config.max_candidates, segment_pair_count);
    kept.truncate(used);
    Ok(SegmentPairs { kept, chunk_size: config.chunk_size, first: 0, second: 1 })
}

/// Iterator of l2l [`CandidateChunk`]s over segment pairs; see [`enumerate_segment_pairs`].
#[derive(Debug, Clone)]
pub struct SegmentPairs {
    kept: Vec<u32>,
    chunk_size: usize,
    first: usize,
    second: usize,
}

impl SegmentPairs {
    /// Indices of the segments pairs are drawn from (long enough, within the cap).
    pub fn used_segments(&self) -> &[u32] {
        &self.kept
    }

    /// Number of pairs the stream yields in all: `C(used, 2)`.
    pub fn total(&self) -> u64 {
        segment_pair_count(self.kept.len())
    }
}

impl Iterator for SegmentPairs {
    type Item = CandidateChunk;

    fn next(&mut self) -> Option<CandidateChunk> {
        let mut indices = Vec::with_capacity(self.chunk_size.saturating_mul(4).min(1 << 20));
        while indices.len() < self.chunk_size.saturating_mul(4) {
            if self.second >= self.kept.len() {
                self.first += 1;
                self.second = self.first + 1;
                if self.second >= self.kept.len() {
                    break;
                }
            }
            let (i, j) = (self.kept[self.first], self.kept[self.second]);
            indices.extend([2 * i, 2 * i + 1, 2 * j, 2 * j + 1]);
            self.second += 1;
        }
        (!indices.is_empty()).then_some(CandidateChunk { node_count: 4, indices })
    }
}

impl FusedIterator for SegmentPairs {}

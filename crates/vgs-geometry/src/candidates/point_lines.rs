//! p2l candidates from detected keypoints and line segments: every keypoint onto every segment's
//! line (`N·L` candidates), the way P2 pairs point features with line features.
//!
//! **Layout.** The caller's point list is the `N` keypoints followed by the segments' endpoints
//! ([`super::segment_endpoints`]): segment `s` has points `N + 2s` and `N + 2s + 1`, and
//! candidate `(p, s)` is the p2l tuple `[p, N + 2s, N + 2s + 1]` (canonical: `q1 < q2`), in
//! order of `p`, then `s`.
//!
//! **Filters.** Segments shorter than `min_line_length_px` are dropped; a keypoint closer than
//! `min_point_separation_px` to either endpoint of a segment is the same detection (a corner
//! ending an edge) and is not paired with that segment — its error would be zero whatever the
//! scene does. **Cap:** with `N` keypoints, the first `⌊max_candidates / N⌋` kept segments
//! (detector order, longest first) are used; if that is none, the first `max_candidates`
//! keypoints with one segment.

use std::iter::FusedIterator;

use nalgebra::Point2;

use super::{to_index, CandidateChunk, CandidateConfig};
use crate::geometry_error::{ensure_finite_points, GeometryError};

/// Streams the p2l candidates of `keypoints` onto `segments` (layout in the module docs).
/// Errors: invalid config, non-finite points, more points than `u32` indices.
pub fn enumerate_point_line_candidates(
    keypoints: &[Point2<f64>],
    segments: &[[Point2<f64>; 2]],
    config: &CandidateConfig,
) -> Result<PointLines, GeometryError> {
    config.validate()?;
    ensure_finite_points(keypoints, "keypoint")?;
    let total = keypoints.len().saturating_add(segments.len().saturating_mul(2));
    // Each long-enough segment with the index of its first endpoint in the caller's list.
    let mut kept = Vec::new();
    for (s, [a, b]) in segments.iter().enumerate() {
        ensure_finite_points(&[*a, *b], "segment endpoint")?;
        if (b - a).norm() >= config.min_line_length_px {
            to_index(keypoints.len() + 2 * s + 1, total)?;
            kept.push((to_index(keypoints.len() + 2 * s, total)?, [*a, *b]));
        }
    }
    let cap = usize::try_from(config.max_candidates).unwrap_or(usize::MAX);
    let mut points = keypoints.len();
    let mut lines = kept.len();
    if points.saturating_mul(lines) > cap {
        lines = (cap / points.max(1)).max(1).min(lines);
        points = points.min(cap / lines.max(1));
    }
    kept.truncate(lines);
    Ok(PointLines {
        keypoints: keypoints[..points].to_vec(),
        segments: kept,
        separation: config.min_point_separation_px,
        chunk_size: config.chunk_size,
        point: 0,
        line: 0,
    })
}

/// Iterator of p2l [`CandidateChunk`]s; see [`enumerate_point_line_candidates`].
#[derive(Debug, Clone)]
pub struct PointLines {
    keypoints: Vec<Point2<f64>>,
    /// Each used segment: the index of its first endpoint in the caller's point list, its ends.
    segments: Vec<(u32, [Point2<f64>; 2])>,
    separation: f64,
    chunk_size: usize,
    point: usize,
    line: usize,
}

impl PointLines {
    /// Keypoints paired (the first ones, within the cap).
    pub fn used_keypoints(&self) -> usize {
        self.keypoints.len()
    }

    /// Segments paired (the first long-enough ones, within the cap).
    pub fn used_segments(&self) -> usize {
        self.segments.len()
    }
}

impl Iterator for PointLines {
    type Item = CandidateChunk;

    fn next(&mut self) -> Option<CandidateChunk> {
        let limit = self.chunk_size.saturating_mul(3);
        let mut indices = Vec::with_capacity(limit.min(1 << 20));
        while indices.len() < limit && self.point < self.keypoints.len() {
            if self.line >= self.segments.len() {
                self.point += 1;
                self.line = 0;
                continue;
            }
            let p = self.keypoints[self.point];
            let (q, [a, b]) = self.segments[self.line];
            let coincident = (p - a).norm() < self.separation || (p - b).norm() < self.separation;
            if !coincident {
                // `point < keypoints.len() ≤ u32::MAX` was checked with the endpoint indices.
                indices.extend([self.point as u32, q, q + 1]);
            }
            self.line += 1;
        }
        (!indices.is_empty()).then_some(CandidateChunk { node_count: 3, indices })
    }
}

impl FusedIterator for PointLines {}

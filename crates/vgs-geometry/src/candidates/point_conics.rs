//! p2c candidates from detected keypoints and ellipses: every keypoint onto every ellipse
//! (`N·E` candidates), each ellipse given by five points on it.
//!
//! **Layout.** The caller's point list is the `N` keypoints followed by five points per
//! ellipse: ellipse `e` has points `N + 5e … N + 5e + 4`, and candidate `(p, e)` is the p2c
//! tuple `[p, N + 5e, …, N + 5e + 4]` (canonical: the conic nodes ascending), in order of `p`,
//! then `e`.
//!
//! **No coincidence filter.** Unlike a segment's endpoint, a point on an ellipse is not a
//! detection the keypoint could duplicate: a keypoint on the ellipse is the goal state of the
//! kernel (a tip on a rim), so it is kept. **Cap:** with `N` keypoints, the first
//! `⌊max_candidates / N⌋` ellipses (detector order) are used; if that is none, the first
//! `max_candidates` keypoints with one ellipse.

use super::{to_index, CandidateChunk, CandidateConfig};
use crate::geometry_error::GeometryError;

/// Points per ellipse in the caller's list (a conic role's node count).
pub const CONIC_POINTS: usize = 5;

/// The p2c candidates of `keypoint_count` keypoints onto `ellipse_count` ellipses (layout in
/// the module docs), as chunks of at most `chunk_size` candidates. Errors: invalid config,
/// more points than `u32` indices.
pub fn enumerate_point_conic_candidates(
    keypoint_count: usize,
    ellipse_count: usize,
    config: &CandidateConfig,
) -> Result<Vec<CandidateChunk>, GeometryError> {
    config.validate()?;
    let total = keypoint_count.saturating_add(ellipse_count.saturating_mul(CONIC_POINTS));
    if total > 0 {
        to_index(total - 1, total)?;
    }
    let cap = usize::try_from(config.max_candidates).unwrap_or(usize::MAX);
    let (mut points, mut ellipses) = (keypoint_count, ellipse_count);
    if points.saturating_mul(ellipses) > cap {
        ellipses = (cap / points.max(1)).max(1).min(ellipses);
        points = points.min(cap / ellipses.max(1));
    }
    let node_count = 1 + CONIC_POINTS;
    let mut chunks = Vec::new();
    let mut indices = Vec::new();
    for p in 0..points {
        for e in 0..ellipses {
            let first = (keypoint_count + CONIC_POINTS * e) as u32;
            indices.push(p as u32);
            indices.extend((0..CONIC_POINTS as u32).map(|k| first + k));
            if indices.len() >= config.chunk_size * node_count {
                chunks.push(CandidateChunk { node_count, indices: std::mem::take(&mut indices) });
            }
        }
    }
    if !indices.is_empty() {
        chunks.push(CandidateChunk { node_count, indices });
    }
    Ok(chunks)
}

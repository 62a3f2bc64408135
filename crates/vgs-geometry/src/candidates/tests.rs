use std::collections::{BTreeSet, HashSet};

use nalgebra::Point2;
use proptest::prelude::*;

use super::*;

/// `n` points on a 20-px grid, 12 per row: every pair is ≥ 20 px apart.
fn grid(n: usize) -> Vec<Point2<f64>> {
    (0..n).map(|i| Point2::new(20.0 * (i % 12) as f64, 20.0 * (i / 12) as f64)).collect()
}

fn collect(kind: KernelKind, points: &[Point2<f64>], config: &CandidateConfig) -> Vec<Vec<u32>> {
    enumerate_point_candidates(kind, points, config)
        .unwrap()
        .flat_map(|chunk| chunk.iter().map(<[u32]>::to_vec).collect::<Vec<_>>())
        .collect()
}

/// The association a tuple stands for, written without the crate's canonical form.
fn association(kind: KernelKind, t: &[u32]) -> String {
    let set = |s: &[u32]| s.iter().copied().collect::<BTreeSet<u32>>();
    match kind {
        KernelKind::P2p => format!("{:?}", set(t)),
        KernelKind::P2l => format!("{} {:?}", t[0], set(&t[1..])),
        KernelKind::L2l => format!("{:?}", BTreeSet::from([set(&t[..2]), set(&t[2..])])),
        KernelKind::P2c => format!("{} {:?}", t[0], set(&t[1..])),
    }
}

/// Every ordered tuple of distinct indices below `n`, with `k` entries.
fn ordered_tuples(n: u32, k: usize) -> Vec<Vec<u32>> {
    let mut out = vec![vec![]];
    for _ in 0..k {
        out = out
            .into_iter()
            .flat_map(|t: Vec<u32>| {
                (0..n)
                    .filter(|v| !t.contains(v))
                    .map(|v| {
                        let mut next = t.clone();
                        next.push(v);
                        next
                    })
                    .collect::<Vec<_>>()
            })
            .collect();
    }
    out
}

#[test]
fn counts_match_the_section_3_3_formulas() {
    assert_eq!(candidate_count(KernelKind::P2p, 60), 1770);
    assert_eq!(candidate_count(KernelKind::P2l, 20), 3420);
    assert_eq!(candidate_count(KernelKind::P2l, 60), 102_660);
    assert_eq!(candidate_count(KernelKind::L2l, 20), 14_535);
    assert_eq!(segment_pair_count(40), 780);
    assert_eq!(candidate_count(KernelKind::P2c, 60), 60 * 5_006_386);
    assert_eq!(candidate_count(KernelKind::P2c, 5), 0);
    assert_eq!(candidate_count(KernelKind::P2p, 1), 0);
    assert_eq!(candidate_count(KernelKind::P2p, usize::MAX), u64::MAX);
}

#[test]
fn enumeration_is_complete_and_unique_modulo_symmetry() {
    for (kind, n) in [(KernelKind::P2p, 9), (KernelKind::P2l, 7), (KernelKind::L2l, 8), (KernelKind::P2c, 8)] {
        let points = grid(n);
        let got = collect(kind, &points, &CandidateConfig::default());
        assert_eq!(got.len() as u64, candidate_count(kind, n), "{kind}");
        let unique: HashSet<String> = got.iter().map(|t| association(kind, t)).collect();
        assert_eq!(unique.len(), got.len(), "{kind}: duplicate association");
        let all: HashSet<String> =
            ordered_tuples(n as u32, kind.spec().node_count()).iter().map(|t| association(kind, t)).collect();
        assert_eq!(unique, all, "{kind}: missing associations");
        for t in &got {
            assert_eq!(&kind.spec().canonical_form(t).unwrap(), t, "{kind}: layout");
        }
        let mut sorted = got.clone();
        sorted.sort();
        assert_eq!(sorted, got, "{kind}: lexicographic order");
    }
}

#[test]
fn streamed_counts_equal_the_formula_at_planning_sizes() {
    let config = CandidateConfig::default();
    for (kind, n) in [(KernelKind::P2p, 60), (KernelKind::P2l, 20), (KernelKind::L2l, 20)] {
        let points = grid(n);
        let stream = enumerate_point_candidates(kind, &points, &config).unwrap();
        assert_eq!(stream.upper_bound(), candidate_count(kind, n));
        let total: usize = stream.map(|c| c.len()).sum();
        assert_eq!(total as u64, candidate_count(kind, n), "{kind}");
    }
}

#[test]
fn chunks_are_bounded() {
    let config = CandidateConfig { chunk_size: 100, ..CandidateConfig::default() };
    let chunks: Vec<CandidateChunk> =
        enumerate_point_candidates(KernelKind::P2l, &grid(20), &config).unwrap().collect();
    assert_eq!(chunks.len(), 35); // 3420 = 34 · 100 + 20
    assert!(chunks[..34].iter().all(|c| c.len() == 100 && c.indices().len() == 300));
    assert_eq!(chunks[34].len(), 20);
    assert!(chunks.iter().all(|c| c.node_count() == 3 && !c.is_empty()));
}

#[test]
fn the_cap_drops_the_weakest_points() {
    let config = CandidateConfig::default();
    let points = grid(60);
    let stream = enumerate_point_candidates(KernelKind::P2c, &points, &config).unwrap();
    // 18 · C(17, 5) = 111,384 ≤ 120,000 < 19 · C(18, 5) = 162,792.
    assert_eq!(stream.used_points().len(), 18);
    assert_eq!(stream.upper_bound(), 111_384);
    let small = CandidateConfig { max_candidates: 50, ..config };
    let got = collect(KernelKind::P2p, &grid(60), &small);
    assert_eq!(got.len(), 45); // C(10, 2) ≤ 50 < C(11, 2)
    assert!(got.iter().flatten().all(|&i| i < 10));
    let none = CandidateConfig { max_candidates: 0, ..CandidateConfig::default() };
    assert!(collect(KernelKind::P2p, &grid(10), &none).is_empty());
}

#[test]
fn duplicates_and_short_lines_are_filtered() {
    let mut points = grid(10);
    points.insert(3, Point2::new(21.0, 3.0)); // 3.2 px from point 1 (20, 0): a duplicate
    let stream = enumerate_point_candidates(KernelKind::P2p, &points, &CandidateConfig::default()).unwrap();
    assert!(!stream.kept_points().contains(&3));
    let got: Vec<Vec<u32>> = stream.flat_map(|c| c.iter().map(<[u32]>::to_vec).collect::<Vec<_>>()).collect();
    assert_eq!(got.len(), 45);
    assert!(got.iter().flatten().all(|&i| i != 3));

    // Point 10 is 6 px from point 0: kept as a point (≥ 5 px), too short as a line (< 8 px).
    let mut points = grid(10);
    points.push(Point2::new(0.0, 6.0));
    let got = collect(KernelKind::P2l, &points, &CandidateConfig::default());
    // 11 · C(10, 2) lines minus the line {0, 10} for each of the other 9 points.
    assert_eq!(got.len(), 11 * 45 - 9);
    assert!(got.iter().all(|t| !(t[1] == 0 && t[2] == 10)));
    let l2l = collect(KernelKind::L2l, &points, &CandidateConfig::default());
    // {0, 10} can't be a line: C(11,2)·C(9,2)/2 minus the C(9,2) pairings that use it.
    assert_eq!(l2l.len(), 55 * 36 / 2 - 36);
}

#[test]
fn bad_inputs_are_errors() {
    let bad = CandidateConfig { chunk_size: 0, ..CandidateConfig::default() };
    assert!(matches!(
        enumerate_point_candidates(KernelKind::P2p, &grid(4), &bad),
        Err(GeometryError::InvalidConfig { .. })
    ));
    let bad = CandidateConfig { min_line_length_px: f64::NAN, ..CandidateConfig::default() };
    assert!(bad.validate().is_err());
    let mut points = grid(4);
    points[2].y = f64::INFINITY;
    assert!(matches!(
        enumerate_point_candidates(KernelKind::P2p, &points, &CandidateConfig::default()),
        Err(GeometryError::NonFinite { .. })
    ));
    assert!(collect(KernelKind::P2c, &grid(5), &CandidateConfig::default()).is_empty());
}

#[test]
fn segment_pairs() {
    let segments: Vec<[Point2<f64>; 2]> = (0..40)
        .map(|s| {
            let y = 10.0 * s as f64;
            [Point2::new(0.0, y), Point2::new(50.0, y + 3.0)]
        })
        .collect();
    let config = CandidateConfig::default();
    let stream = enumerate_segment_pairs(&segments, &config).unwrap();
    assert_eq!(stream.total(), 780);
    let chunks: Vec<CandidateChunk> = stream.collect();
    let tuples: Vec<&[u32]> = chunks.iter().flat_map(|c| c.iter()).collect();
    assert_eq!(tuples.len(), 780);
    assert_eq!(tuples[0], [0, 1, 2, 3]);
    assert_eq!(tuples[779], [76, 77, 78, 79]);
    let unique: HashSet<&[u32]> = tuples.iter().copied().collect();
    assert_eq!(unique.len(), 780);
    let endpoints = segment_endpoints(&segments);
    assert_eq!((endpoints.len(), endpoints[5]), (80, Point2::new(50.0, 23.0)));

    let mut with_short = segments.clone();
    with_short[7][1] = Point2::new(5.0, 72.0); // 5.4 px long
    let stream = enumerate_segment_pairs(&with_short, &config).unwrap();
    assert_eq!(stream.total(), 741);
    assert!(!stream.used_segments().contains(&7));
    let capped = CandidateConfig { max_candidates: 100, chunk_size: 7, ..config };
    let stream = enumerate_segment_pairs(&segments, &capped).unwrap();
    assert_eq!(stream.used_segments().len(), 14); // C(14,2) = 91 ≤ 100 < C(15,2)
    assert!(stream.map(|c| c.len()).all(|n| n <= 7));
}

proptest! {
    #[test]
    fn enumerated_count_equals_formula(n in 0usize..14, kind_index in 0usize..3) {
        let kind = [KernelKind::P2p, KernelKind::P2l, KernelKind::L2l][kind_index];
        let config = CandidateConfig { chunk_size: 17, ..CandidateConfig::default() };
        let total: usize = enumerate_point_candidates(kind, &grid(n), &config)
            .unwrap()
            .map(|c| c.len())
            .sum();
        prop_assert_eq!(total as u64, candidate_count(kind, n));
    }
}

#[test]
fn keypoints_pair_with_every_segment_but_not_their_own_ends() {
    let keypoints = [Point2::new(0.0, 0.0), Point2::new(50.0, 50.0), Point2::new(100.0, 0.0)];
    // Segment 0 starts at keypoint 1; segment 1 is too short; segment 2 is far from all.
    let segments = [
        [Point2::new(50.0, 51.0), Point2::new(90.0, 51.0)],
        [Point2::new(0.0, 90.0), Point2::new(3.0, 90.0)],
        [Point2::new(0.0, 120.0), Point2::new(60.0, 120.0)],
    ];
    let all: Vec<Vec<u32>> = enumerate_point_line_candidates(&keypoints, &segments, &CandidateConfig::default())
        .unwrap()
        .flat_map(|chunk| chunk.iter().map(<[u32]>::to_vec).collect::<Vec<_>>())
        .collect();
    // Points 0..3 are keypoints; segment s has endpoints 3 + 2s, 4 + 2s.
    assert_eq!(all, vec![vec![0, 3, 4], vec![0, 7, 8], vec![1, 7, 8], vec![2, 3, 4], vec![2, 7, 8]]);
    // The cap keeps ⌊cap / N⌋ segments for all keypoints.
    let capped = CandidateConfig { max_candidates: 3, chunk_size: 1, ..CandidateConfig::default() };
    let stream = enumerate_point_line_candidates(&keypoints, &segments, &capped).unwrap();
    assert_eq!((stream.used_keypoints(), stream.used_segments()), (3, 1));
    assert!(stream.clone().all(|chunk| chunk.len() == 1));
    assert_eq!(stream.count(), 2, "keypoint 1 ends segment 0");
    let bad = [Point2::new(f64::NAN, 0.0)];
    assert!(enumerate_point_line_candidates(&bad, &segments, &CandidateConfig::default()).is_err());
}

#[test]
fn keypoints_pair_with_every_ellipse_in_canonical_form() {
    use super::enumerate_point_conic_candidates;
    let all = |n, e, config: &CandidateConfig| -> Vec<Vec<u32>> {
        enumerate_point_conic_candidates(n, e, config)
            .unwrap()
            .iter()
            .flat_map(|chunk| chunk.iter().map(<[u32]>::to_vec).collect::<Vec<_>>())
            .collect()
    };
    // Points 0, 1 are keypoints; ellipse e has points 2 + 5e … 6 + 5e.
    let two_by_two = all(2, 2, &CandidateConfig::default());
    assert_eq!(
        two_by_two,
        vec![vec![0, 2, 3, 4, 5, 6], vec![0, 7, 8, 9, 10, 11], vec![1, 2, 3, 4, 5, 6], vec![1, 7, 8, 9, 10, 11]]
    );
    for candidate in &two_by_two {
        assert_eq!(KernelKind::P2c.spec().canonical_form(candidate).unwrap(), *candidate);
    }
    // The cap keeps ⌊cap / N⌋ ellipses for all keypoints; chunks hold at most chunk_size.
    let capped = CandidateConfig { max_candidates: 5, chunk_size: 2, ..CandidateConfig::default() };
    let chunks = enumerate_point_conic_candidates(3, 4, &capped).unwrap();
    assert!(chunks.iter().all(|c| c.len() <= 2));
    assert_eq!(all(3, 4, &capped).len(), 3, "one ellipse for each of three keypoints");
    assert!(all(0, 3, &CandidateConfig::default()).is_empty());
    assert!(all(4, 0, &CandidateConfig::default()).is_empty());
    assert!(enumerate_point_conic_candidates(1, 1, &CandidateConfig { chunk_size: 0, ..capped }).is_err());
}

use std::collections::{BTreeSet, HashSet, VecDeque};

use super::*;

/// Every node permutation in the kernel's symmetry group (closure of the generators).
pub(crate) fn symmetry_group(spec: &KernelSpec) -> Vec<Vec<usize>> {
    let n = spec.node_count();
    let identity: Vec<usize> = (0..n).collect();
    let mut generators = Vec::new();
    for role in spec.roles.iter().filter(|r| r.nodes_interchangeable) {
        for pair in role.nodes.windows(2) {
            let mut g = identity.clone();
            g.swap(pair[0], pair[1]);
            generators.push(g);
        }
    }
    for class in spec.interchangeable_roles {
        for pair in class.windows(2) {
            let (r, s) = (&spec.roles[pair[0]], &spec.roles[pair[1]]);
            let mut g = identity.clone();
            for (&i, &j) in r.nodes.iter().zip(s.nodes) {
                g.swap(i, j);
            }
            generators.push(g);
        }
    }
    let mut seen: HashSet<Vec<usize>> = HashSet::from([identity.clone()]);
    let mut queue = VecDeque::from([identity]);
    while let Some(perm) = queue.pop_front() {
        for g in &generators {
            let next: Vec<usize> = perm.iter().map(|&i| g[i]).collect();
            if seen.insert(next.clone()) {
                queue.push_back(next);
            }
        }
    }
    seen.into_iter().collect()
}

fn as_set(nodes: &[usize], perm: &[usize]) -> BTreeSet<usize> {
    nodes.iter().map(|&i| perm[i]).collect()
}

#[test]
fn adjacency_matches_the_section_2_2_table() {
    assert_eq!(KernelKind::P2p.spec().adjacency_matrix(), [[0, 1], [1, 0]]);
    assert_eq!(KernelKind::P2l.spec().adjacency_matrix(), [[0, 1, 1], [1, 0, 0], [1, 0, 0]]);
    assert_eq!(KernelKind::L2l.spec().adjacency_matrix(), [[0, 0, 1, 1], [0, 0, 1, 1], [1, 1, 0, 0], [1, 1, 0, 0]]);
    let star = KernelKind::P2c.spec().adjacency_matrix();
    for (i, row) in star.iter().enumerate() {
        for (j, &a) in row.iter().enumerate() {
            assert_eq!(a, u8::from((i == 0) != (j == 0)), "p2c A[{i}][{j}]");
        }
    }
    assert_eq!(KernelKind::P2c.spec().neighbours(0), [1, 2, 3, 4, 5]);
    assert_eq!(KernelKind::L2l.spec().neighbours(3), [0, 1]);
}

#[test]
fn node_counts_roles_and_error_dimensions() {
    let table: Vec<(usize, Vec<&str>, usize)> =
        KERNEL_SPECS.iter().map(|s| (s.node_count(), s.roles.iter().map(|r| r.name).collect(), s.error_dim)).collect();
    assert_eq!(
        table,
        [
            (2, vec!["a", "b"], 2),
            (3, vec!["point", "line"], 1),
            (4, vec!["line_a", "line_b"], 2),
            (6, vec!["point", "conic"], 1),
        ]
    );
    assert_eq!(KernelKind::P2p.spec().interchangeable_roles, [&[0usize, 1][..]]);
    assert_eq!(KernelKind::L2l.spec().interchangeable_roles, [&[0usize, 1][..]]);
    assert!(KernelKind::P2l.spec().interchangeable_roles.is_empty());
    assert_eq!(KernelKind::P2l.spec().role_of_node(2), Some(1));
    assert_eq!(KernelKind::P2l.spec().role_of_node(3), None);
}

#[test]
fn symmetry_group_sizes() {
    let sizes: Vec<usize> = KERNEL_SPECS.iter().map(|s| symmetry_group(s).len()).collect();
    // p2p: swap; p2l: q1↔q2; l2l: 2·2·2; p2c: 5!.
    assert_eq!(sizes, [2, 2, 8, 120]);
}

#[test]
fn every_table_entry_is_consistent() {
    for spec in KERNEL_SPECS {
        let n = spec.node_count();
        assert_eq!(spec.kind.spec().name, spec.name);
        // Roles partition 0..n into consecutive ascending runs, in order.
        let flat: Vec<usize> = spec.roles.iter().flat_map(|r| r.nodes.iter().copied()).collect();
        assert_eq!(flat, (0..n).collect::<Vec<_>>(), "{}: roles", spec.name);
        for class in spec.interchangeable_roles {
            let first = &spec.roles[class[0]];
            for &r in class.iter() {
                assert_eq!(spec.roles[r].nodes.len(), first.nodes.len(), "{}", spec.name);
                assert_eq!(spec.roles[r].primitive, first.primitive, "{}", spec.name);
            }
        }
        // Edges: in range, i < j, no duplicates.
        let edges: HashSet<[usize; 2]> = spec.edges.iter().copied().collect();
        assert_eq!(edges.len(), spec.edges.len(), "{}: duplicate edge", spec.name);
        assert!(spec.edges.iter().all(|&[i, j]| i < j && j < n), "{}", spec.name);
        // Readout groups partition the nodes.
        let mut grouped: Vec<usize> = spec.readout.groups.concat();
        grouped.sort_unstable();
        assert_eq!(grouped, (0..n).collect::<Vec<_>>(), "{}: readout", spec.name);
        assert!(spec.error_dim >= 1 && spec.error_dim <= crate::error::ErrorVec::MAX_DIM);
        // Adjacency and readout are invariant under every symmetry.
        let a = spec.adjacency_matrix();
        for perm in symmetry_group(spec) {
            for i in 0..n {
                for j in 0..n {
                    assert_eq!(a[perm[i]][perm[j]], a[i][j], "{}: adjacency", spec.name);
                }
            }
            let groups: Vec<BTreeSet<usize>> =
                spec.readout.groups.iter().map(|g| g.iter().copied().collect()).collect();
            let mapped: Vec<BTreeSet<usize>> = spec.readout.groups.iter().map(|g| as_set(g, &perm)).collect();
            match spec.readout.combine {
                ReadoutCombine::Concatenate => assert_eq!(mapped, groups, "{}", spec.name),
                ReadoutCombine::SharedSum => {
                    let set: BTreeSet<_> = mapped.into_iter().collect();
                    assert_eq!(set, groups.into_iter().collect(), "{}", spec.name);
                }
            }
        }
    }
}

#[test]
fn readout_grouping_per_kernel() {
    let blocks: Vec<usize> = KERNEL_SPECS.iter().map(|s| s.readout.output_blocks()).collect();
    assert_eq!(blocks, [1, 2, 1, 2]);
    assert_eq!(KernelKind::L2l.spec().readout.combine, ReadoutCombine::SharedSum);
    assert_eq!(KernelKind::P2p.spec().readout.groups, [&[0usize, 1][..]]);
}

#[test]
fn names_parse_and_display() {
    for kind in KernelKind::all() {
        assert_eq!(kind.to_string().parse::<KernelKind>().unwrap(), kind);
    }
    assert_eq!(KernelKind::all().count(), 4);
    assert_eq!(" L2L ".parse::<KernelKind>().unwrap(), KernelKind::L2l);
    assert_eq!(KernelKind::P2c.to_string(), "p2c");
    assert_eq!("coplanar".parse::<KernelKind>(), Err(GeometryError::UnknownKernel("coplanar".into())));
}

#[test]
fn canonical_form_removes_the_symmetries() {
    let l2l = KernelKind::L2l.spec();
    assert_eq!(l2l.canonical_form(&[9, 7, 3, 5]).unwrap(), [3, 5, 7, 9]);
    assert_eq!(l2l.canonical_form(&[2, 8, 6, 4]).unwrap(), [2, 8, 4, 6]);
    let p2l = KernelKind::P2l.spec();
    assert_eq!(p2l.canonical_form(&[5, 3, 1]).unwrap(), [5, 1, 3]);
    let p2p = KernelKind::P2p.spec();
    assert_eq!(p2p.canonical_form(&[4, 1]).unwrap(), [1, 4]);
    assert!(matches!(p2p.canonical_form(&[1, 2, 3]), Err(GeometryError::WrongNodeCount { expected: 2, got: 3, .. })));
    // Every symmetric image of a tuple has the same canonical form.
    for spec in KERNEL_SPECS {
        let tuple: Vec<u32> = (0..spec.node_count() as u32).map(|i| 10 + 3 * i).collect();
        let reference = spec.canonical_form(&tuple).unwrap();
        for perm in symmetry_group(spec) {
            let mut moved = vec![0; tuple.len()];
            for (i, &j) in perm.iter().enumerate() {
                moved[j] = tuple[i];
            }
            assert_eq!(spec.canonical_form(&moved).unwrap(), reference, "{}", spec.name);
        }
    }
}

#[test]
fn has_role_names_each_kind_s_primitives() {
    use KernelKind::*;
    let has = |kind: KernelKind, p: Primitive| kind.spec().has_role(p);
    assert!(has(P2p, Primitive::Point) && !has(P2p, Primitive::Line) && !has(P2p, Primitive::Conic));
    assert!(has(P2l, Primitive::Point) && has(P2l, Primitive::Line));
    assert!(has(L2l, Primitive::Line) && !has(L2l, Primitive::Point));
    assert!(has(P2c, Primitive::Conic) && !has(P2c, Primitive::Line));
}

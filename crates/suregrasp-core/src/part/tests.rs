//! Unit tests of `part` (in their own file to keep `part.rs` short).

use super::*;

#[test]
fn renumbers_longest_edge_first_and_counter_clockwise() {
    // Clockwise input; the longest edge is between input vertices 2 and 1.
    let pts = [[0.0, 0.0], [3.0, 2.5], [10.0, 0.0]];
    let (p, w) = Part::new("t", &pts, Some([2.6, 1.0]), 0.25).unwrap();
    assert!(w.is_empty());
    assert_eq!(p.input_indices(), &[0, 2, 1]);
    assert_eq!(p.edge_length(0), 10.0);
    assert!(p.xi(1) < 360.0 && p.xi(1) > p.xi(2));
}

#[test]
fn drops_repeated_collinear_and_inner_vertices_with_warnings() {
    let pts = [
        [0.0, 0.0],
        [1.0, 0.0],
        [2.0, 0.0],
        [2.0, 0.0],
        [2.0, 2.0],
        [1.0, 0.5],
        [0.0, 2.0],
    ];
    let (p, w) = Part::new("sq", &pts, Some([1.0, 1.0]), 0.1).unwrap();
    assert_eq!(p.len(), 4);
    assert!(w.contains(&PartWarning::NotConvex { dropped: vec![5] }));
    assert!(w.contains(&PartWarning::Redundant {
        dropped: vec![1, 3]
    }));
}

#[test]
fn regular_polygon_e1_starts_at_the_lowest_input_index_despite_rounding() {
    for start in 0..8 {
        let pts: Vec<[f64; 2]> = (0..8)
            .map(|i| {
                let a = (22.5 + 45.0 * ((i + start) % 8) as f64).to_radians();
                [10.0 * a.cos(), 10.0 * a.sin()]
            })
            .collect();
        let (p, _) = Part::new("oct", &pts, Some([0.0, 0.0]), 1.0).unwrap();
        assert_eq!(p.input_index(0), 0);
    }
}

#[test]
fn limits_and_blame() {
    let e = Part::new("x", &[[0.0, 0.0], [1e101, 0.0], [0.0, 1.0]], None, 0.1).unwrap_err();
    assert!(
        matches!(e, PartError::CoordinateTooLarge { index: 1, .. }),
        "{e}"
    );
    let e = Part::new("x", &[[0.0, 0.0], [1e-101, 0.0], [0.0, 1e-101]], None, 0.1).unwrap_err();
    assert!(matches!(e, PartError::TooSmall { .. }), "{e}");
    let thin = [[0.0, 0.0], [1.0, 0.0], [0.5, 1e-10]];
    let e = Part::new("x", &thin, None, 0.1).unwrap_err();
    assert!(matches!(e, PartError::DefaultCofOnBoundary { .. }), "{e}");
    assert_eq!(e.field(), "vertices");
    let (_, w) = Part::new(
        "x",
        &[[1e12, 0.0], [1e12 + 1.0, 0.0], [1e12, 1.0]],
        None,
        0.1,
    )
    .unwrap();
    assert!(
        w.iter().any(|w| matches!(w, PartWarning::Imprecise { .. })),
        "{w:?}"
    );
    let (_, w) = Part::new("x", &[[1e3, 0.0], [1e3 + 1.0, 0.0], [1e3, 1.0]], None, 0.1).unwrap();
    assert!(w.is_empty(), "{w:?}");
}

#[test]
fn rejects_bad_parts_with_field() {
    let tri = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let e = Part::new("x", &tri, Some([2.0, 2.0]), 0.1).unwrap_err();
    assert_eq!(e.field(), "cof");
    let e = Part::new("x", &tri, Some([0.5, 0.0]), 0.1).unwrap_err();
    assert!(matches!(e, PartError::CofOnBoundary { .. }));
    let e = Part::new("x", &tri, None, -1.0).unwrap_err();
    assert_eq!(e.field(), "mu");
    let e = Part::new("x", &[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], None, 0.1).unwrap_err();
    assert_eq!(e, PartError::ZeroArea);
    let e = Part::new("x", &[[0.0, 0.0], [1.0, 1.0], [0.0, 0.0]], None, 0.1).unwrap_err();
    assert_eq!(e, PartError::TooFewPoints { distinct: 2 });
    let e = Part::new("x", &[[0.0, f64::NAN], [1.0, 1.0], [0.0, 0.0]], None, 0.1).unwrap_err();
    assert!(matches!(e, PartError::NonFiniteVertex { index: 0, .. }));
}

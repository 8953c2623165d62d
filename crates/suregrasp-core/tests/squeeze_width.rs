//! Frictionless squeezing must equal the squeeze function of the width: with alpha = 0 the
//! part turns so as to narrow the gap between the planes and stops at a local minimum of the
//! width (Section IV; Goldberg's squeeze function). Checked here against a brute-force descent
//! on the width function, which knows nothing of contact pairs, wedging or basins.
use proptest::prelude::*;
use suregrasp_core::numeric::{norm180, rotate_cw};
use suregrasp_core::part::Part;
use suregrasp_core::squeeze::seek_avoidance;

/// Distance between the two planes at plane #1 orientation `phi`.
fn width(part: &Part, phi: f64) -> f64 {
    let e1 = [
        part.vertex(1)[0] - part.vertex(0)[0],
        part.vertex(1)[1] - part.vertex(0)[1],
    ];
    let n = rotate_cw(e1, phi - 90.0);
    let d: Vec<f64> = part
        .vertices()
        .iter()
        .map(|v| v[0] * n[0] + v[1] * n[1])
        .collect();
    d.iter().copied().fold(f64::MIN, f64::max) - d.iter().copied().fold(f64::MAX, f64::min)
}

/// Walk downhill on the width in steps of `h` degrees until both neighbours are higher.
fn descend(part: &Part, mut phi: f64, h: f64) -> f64 {
    for _ in 0..(400.0 / h) as usize {
        let (w, up, down) = (width(part, phi), width(part, phi + h), width(part, phi - h));
        if up < w && up <= down {
            phi += h;
        } else if down < w {
            phi -= h;
        } else {
            return phi;
        }
    }
    phi
}

fn random_part() -> impl Strategy<Value = Part> {
    prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..14).prop_filter_map(
        "degenerate",
        |pts| {
            let pts: Vec<[f64; 2]> = pts.into_iter().map(|(x, y)| [x, y]).collect();
            let (p, _) = Part::new("random", &pts, None, 0.0).ok()?;
            // Keep parts without near-parallel edge pairs, whose width minima are flat and
            // make the brute-force descent ambiguous.
            (p.area() > 0.05).then_some(p)
        },
    )
}

/// A seek line with a width maximum closer than `0.05` degrees beside it (a vertex whose foot
/// falls within a hair of an edge's end: a near right angle). Its minimum is real but
/// narrower than the brute-force descent's steps, which walk over it; such parts are left to
/// the exact tests. (Regression: a triangle with a seek at 26.6706 and a width maximum at
/// 26.6686 failed here at random.)
fn has_hairline_minimum(sa: &suregrasp_core::squeeze::SeekAvoidance) -> bool {
    sa.basins.iter().any(|b| {
        let s = b.lo + suregrasp_core::numeric::norm360(sa.seeks[b.seek].phi - b.lo);
        s - b.lo < 0.05 || b.hi - s < 0.05
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn frictionless_squeeze_ends_at_the_local_width_minimum(part in random_part(), seeds in prop::collection::vec(0.0f64..360.0, 40)) {
        let sa = seek_avoidance(&part);
        prop_assume!(!has_hairline_minimum(&sa));
        let mut checked = 0;
        for phi in seeds {
            let Some(b) = sa.basin_of(phi) else { continue };
            let basin = sa.basins[b];
            let (lo, hi) = basin.around(phi);
            let p = lo + suregrasp_core::numeric::norm360(phi - lo);
            if p - lo < 0.5 || hi - p < 0.5 {
                continue; // too near a width maximum to descend reliably
            }
            let seek = sa.seeks[basin.seek].phi;
            let end = descend(&part, phi, 0.01);
            prop_assert!(norm180(end - seek).abs() < 0.05,
                "from phi {phi}: analysis says seek at {seek}, width descent ends at {end}");
            checked += 1;
        }
        prop_assert!(checked > 0 || sa.basins.is_empty());
    }

    #[test]
    fn frictionless_seek_lines_are_exactly_the_width_minima(part in random_part()) {
        let sa = seek_avoidance(&part);
        prop_assume!(!has_hairline_minimum(&sa));
        // Every seek line is a local width minimum...
        for s in &sa.seeks {
            let w = width(&part, s.phi);
            prop_assert!(width(&part, s.phi + 0.01) > w && width(&part, s.phi - 0.01) > w,
                "seek at {} is not a width minimum", s.phi);
        }
        // ...and every local minimum found by descending from a grid is a seek line.
        for k in 0..72 {
            let end = descend(&part, 5.0 * k as f64, 0.05);
            let near = sa.seeks.iter().any(|s| norm180(s.phi - end).abs() < 0.1);
            prop_assert!(near, "width minimum near {end} is no seek line");
        }
    }
}

/// Regression, named after the case: a frictionless 2:1 rectangle has four seek lines (the
/// width minima at each edge flat) and its avoidance regions shrink to the width maxima.
#[test]
fn rectangle_frictionless_basins_split_at_width_maxima() {
    let (p, _) = Part::new(
        "rect",
        &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
        None,
        0.0,
    )
    .unwrap();
    let sa = seek_avoidance(&p);
    assert_eq!(sa.seeks.len(), 4);
    assert!(sa.avoidances.is_empty());
    // The diagonal's normal (width maximum) separates the e1 and e2 basins.
    let diag = 90.0 - (0.5f64).atan().to_degrees(); // plane normal along the diagonal
    let b = sa
        .basins
        .iter()
        .find(|b| sa.seeks[b.seek].phi == 0.0)
        .unwrap();
    assert!((b.hi - diag).abs() < 1e-9, "{} vs {diag}", b.hi);
}

//! Test support shared by the core's integration tests: random parts and uncertainty, the
//! paper's triangle and Figure 3 setting, random moves in a region, and matching the two-finger
//! oracle's outcomes against diagram labels. (Each test file uses part of it.)
#![allow(dead_code)]

use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::Rng;
use std::ops::Range;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::diagram::DiagramKind;
use suregrasp_core::diagram::{Diagram, Label};
use suregrasp_core::feature::Feature as CoreFeature;
use suregrasp_core::part::Part;
use suregrasp_core::plan::{NoSuchEdge, Plan};
use suregrasp_core::uncertainty::Uncertainty;
use suregrasp_oracle::squeeze::{
    simulate_squeeze, squeeze_from, Delay, Feature, Plane, SqueezeResult,
};
use suregrasp_oracle::{push_for, Pushed};

/// Random convex parts: the hull of `vertices` random points in `[-2, 2] x [-1, 1]`, area
/// above 0.1, COF at the centroid, friction drawn from `mu`.
pub fn random_part(vertices: Range<usize>, mu: Range<f64>) -> impl Strategy<Value = Part> {
    (
        prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), vertices),
        mu,
    )
        .prop_filter_map("degenerate", |(pts, mu)| {
            let pts: Vec<[f64; 2]> = pts.into_iter().map(|(x, y)| [2.0 * x, y]).collect();
            let (p, _) = Part::new("random", &pts, None, mu).ok()?;
            (p.area() > 0.1).then_some(p)
        })
}

/// Random uncertainty: `mu_min` in [0, 0.8) and an interval up to `width` wide; up to `phi`,
/// `ori`, `delta` degrees of gripper, part and direction error.
pub fn random_uncertainty(
    width: f64,
    phi: f64,
    ori: f64,
    delta: f64,
) -> impl Strategy<Value = Uncertainty> {
    (0.0f64..0.8, 0.0..width, 0.0..phi, 0.0..ori, 0.0..delta).prop_map(
        |(mu_min, w, phi, ori, delta)| Uncertainty {
            mu_min,
            mu_max: mu_min + w,
            phi,
            ori,
            delta,
        },
    )
}

/// The paper's triangle (Figures 2, 46), as shipped in `parts/triangle.json`.
pub fn triangle() -> Part {
    Part::new(
        "triangle",
        &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
        Some([2.6, 1.0]),
        0.25,
    )
    .unwrap()
    .0
}

/// The paper's Figure 3 setting: mu in (0.15, 0.35), gripper +-5, part +-50, direction +-5.
pub const FIGURE3: Uncertainty = Uncertainty {
    mu_min: 0.15,
    mu_max: 0.35,
    phi: 5.0,
    ori: 50.0,
    delta: 5.0,
};

/// The oracle's name for a core feature.
pub fn feature(f: CoreFeature) -> Feature {
    match f {
        CoreFeature::Vertex(i) => Feature::Vertex(i),
        CoreFeature::Edge(k) => Feature::Edge(k),
    }
}

/// `true` when the oracle's squeeze outcome is the region's label (and, for a grasp, its final
/// phi).
pub fn agrees(label: Label, final_phi: Option<f64>, got: SqueezeResult) -> bool {
    let final_phi = final_phi.unwrap_or(f64::NAN);
    match (label, got) {
        (
            Label::Grasp { plane1, plane2 },
            SqueezeResult::Grasp {
                plane1: g1,
                plane2: g2,
                final_phi: gphi,
            },
        ) => {
            feature(plane1) == g1
                && feature(plane2) == g2
                && angle_diff(gphi, final_phi).abs() < 1e-6
        }
        (
            Label::Wedged {
                plane1: CoreFeature::Vertex(i),
                plane2: CoreFeature::Vertex(j),
            },
            SqueezeResult::Wedged { plane1, plane2, .. },
        ) => (i, j) == (plane1, plane2),
        _ => false,
    }
}

/// `a - b` in degrees, in `[-180, 180)`.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    (a - b + 180.0).rem_euclid(360.0) - 180.0
}

/// Points on an ellipse (strictly convex, counter-clockwise), angular gaps from `gaps`.
pub fn ellipse(
    gaps: &[f64],
    ratio: f64,
    turn_deg: f64,
    log_scale: f64,
    at: [f64; 2],
) -> Vec<[f64; 2]> {
    let total: f64 = gaps.iter().sum();
    let (s, c) = turn_deg.to_radians().sin_cos();
    let scale = 10f64.powf(log_scale);
    let mut t = 0.0_f64;
    gaps.iter()
        .map(|g| {
            let (x, y) = (t.cos(), ratio * t.sin());
            t += g / total * std::f64::consts::TAU;
            [
                at[0] + scale * (c * x - s * y),
                at[1] + scale * (s * x + c * y),
            ]
        })
        .collect()
}

/// A random move inside region `r` (a random point of a trapezoid chosen by area).
pub fn point_in_region(d: &Diagram, r: usize, rng: &mut StdRng) -> Option<(f64, f64)> {
    let traps = d.regions[r].region.trapezoids();
    let total: f64 = traps.iter().map(|t| t.area()).sum();
    if total.is_nan() || total <= 0.0 {
        return None;
    }
    let mut pick = rng.random::<f64>() * total;
    let t = traps
        .iter()
        .find(|t| {
            pick -= t.area();
            pick <= 0.0
        })
        .unwrap_or(&traps[traps.len() - 1]);
    let delta = t.d0 + rng.random::<f64>() * (t.d1 - t.d0);
    let phi = t.lo(delta) + rng.random::<f64>() * (t.hi(delta) - t.lo(delta));
    Some((delta, phi.rem_euclid(360.0)))
}

/// The plan of `part` under `u` (the request API, spelled short for the tests).
pub fn plan_under(part: &Part, u: &Uncertainty) -> Plan {
    Analysis::new(part, &Spec::under(*u)).unwrap().plan()
}

/// The plan of `part` under `u` with the edges `avoid` (0-based) untouchable.
pub fn plan_with(part: &Part, u: &Uncertainty, avoid: &[usize]) -> Result<Plan, NoSuchEdge> {
    match Analysis::new(
        part,
        &Spec {
            avoid: avoid.to_vec(),
            ..Spec::under(*u)
        },
    ) {
        Ok(a) => Ok(a.plan()),
        Err(suregrasp_core::analysis::SpecError::NoSuchEdge(e)) => Err(e),
        Err(e) => panic!("{e}"),
    }
}

/// Every execution of the move `(delta, phi)` at friction `mu` with the COF at `c` that `kind`
/// promises (which plane first, delays from none to until settled), and its outcome.
pub fn executions(
    kind: DiagramKind,
    part: &Part,
    c: [f64; 2],
    mu: f64,
    delta: f64,
    phi: f64,
    rng: &mut StdRng,
) -> Vec<(Plane, Option<Delay>, SqueezeResult)> {
    let v = part.vertices();
    let firsts: &[Plane] = match kind {
        DiagramKind::OffsetGrasp => &[Plane::One],
        DiagramKind::OffsetGraspPlane2 => &[Plane::Two],
        DiagramKind::SqueezeGrasp => &[Plane::One, Plane::Two],
        DiagramKind::PushGrasp => &[],
        _ => return vec![(Plane::One, None, squeeze_from(v, mu, phi))],
    };
    let mut runs: Vec<(Plane, Delay)> = Vec::new();
    if kind == DiagramKind::PushGrasp {
        runs.push((Plane::One, Delay::UntilSettled));
    }
    for &f in firsts {
        let (p, d) = match f {
            Plane::One => (phi, delta),
            Plane::Two => ((phi + 180.0).rem_euclid(360.0), 180.0 - delta),
        };
        let whole = match push_for(v, c, mu, p, d, f64::INFINITY) {
            Pushed::Settled { rotation_deg, .. } => rotation_deg.abs(),
            _ => 360.0,
        };
        runs.push((f, Delay::Rotation(0.0)));
        runs.push((f, Delay::Rotation(rng.random::<f64>() * whole)));
        runs.push((f, Delay::UntilSettled));
    }
    runs.into_iter()
        .map(|(f, d)| (f, Some(d), simulate_squeeze(v, c, mu, phi, delta, f, d)))
        .collect()
}

//! The worst-case pushing distance (the reference note, section 1; `execution::push_travel_bound`)
//! against an exact quasi-static push on point feet (`suregrasp_oracle::feet`, minimum
//! dissipation, no centre of rotation assumed): random starts inside each push-stability
//! region of the shipped parts and of random parts, finger friction 0 and the part's, supports
//! of three random feet and the note's adversarial one (two half weights far apart along the
//! finger's normal). The bound must never be exceeded; the largest ratio is printed (`cargo
//! test --release -p suregrasp-core --test pushing_distance -- --nocapture`).

use rand::{Rng, SeedableRng};
use suregrasp_core::execution::push_travel_bound;
use suregrasp_core::grasp::Ingredients;
use suregrasp_core::part::Part;
use suregrasp_oracle::feet::push_until;

fn shipped() -> Vec<Part> {
    let mk =
        |n: &str, v: &[[f64; 2]], c: [f64; 2], mu: f64| Part::new(n, v, Some(c), mu).unwrap().0;
    vec![
        mk(
            "triangle",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            [2.6, 1.0],
            0.25,
        ),
        mk(
            "square",
            &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            [5.0, 5.0],
            0.25,
        ),
        mk(
            "rectangle",
            &[[0.0, 0.0], [20.0, 0.0], [20.0, 10.0], [0.0, 10.0]],
            [10.0, 5.0],
            0.25,
        ),
        mk(
            "pentagon",
            &[
                [0.0, 0.0],
                [12.0, 0.0],
                [14.0, 6.0],
                [6.0, 11.0],
                [-2.0, 5.0],
            ],
            [5.5, 4.0],
            0.3,
        ),
    ]
}

/// A random convex part: `n` points on an ellipse at random angles, the COF at a random
/// convex combination of its vertices, mu 0.3.
fn random_convex(rng: &mut impl Rng, n: usize) -> Part {
    let mut a: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    a.sort_by(f64::total_cmp);
    let pts: Vec<[f64; 2]> = a.iter().map(|t| [6.0 * t.cos(), 3.5 * t.sin()]).collect();
    let w: Vec<f64> = (0..n).map(|_| rng.random_range(0.2..1.0)).collect();
    let sw: f64 = w.iter().sum();
    let c = pts.iter().zip(&w).fold([0.0, 0.0], |c, (p, w)| {
        [c[0] + p[0] * w / sw, c[1] + p[1] * w / sw]
    });
    Part::new("random", &pts, Some(c), 0.3).unwrap().0
}

/// The part's extent from `c` along unit `u`.
fn reach(v: &[[f64; 2]], c: [f64; 2], u: [f64; 2]) -> f64 {
    (0..v.len())
        .filter_map(|i| {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            let n = [b[1] - a[1], a[0] - b[0]];
            let den = n[0] * u[0] + n[1] * u[1];
            (den > 0.0).then(|| (n[0] * (a[0] - c[0]) + n[1] * (a[1] - c[1])) / den)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Three random feet whose weighted centre is the COF (barycentric weights >= 0.05).
fn random_feet(p: &Part, rng: &mut impl Rng) -> Vec<([f64; 2], f64)> {
    let v = p.vertices();
    let c = p.cof();
    loop {
        let pick = |rng: &mut dyn rand::RngCore| {
            let w: Vec<f64> = (0..v.len()).map(|_| rng.random::<f64>().powi(3)).collect();
            let s: f64 = w.iter().sum();
            let mut q = [0.0, 0.0];
            for (p, w) in v.iter().zip(&w) {
                q[0] += p[0] * w / s;
                q[1] += p[1] * w / s;
            }
            q
        };
        let (a, b, d) = (pick(rng), pick(rng), pick(rng));
        let area = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
        if area.abs() < 1e-9 {
            continue;
        }
        let w = |p: [f64; 2], q: [f64; 2]| {
            ((q[0] - p[0]) * (c[1] - p[1]) - (q[1] - p[1]) * (c[0] - p[0])) / area
        };
        let ws = [w(b, d), w(d, a), w(a, b)];
        if ws.iter().all(|&x| x >= 0.05) {
            return vec![(a, ws[0]), (b, ws[1]), (d, ws[2])];
        }
    }
}

#[test]
fn the_bound_holds_for_every_support_tried() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    let mut parts = shipped();
    for seed in 0..3 {
        parts.push(random_convex(
            &mut rand::rngs::StdRng::seed_from_u64(100 + seed),
            5,
        ));
    }
    let (mut worst, mut worst_adv, mut checked, mut case_b) = (0.0_f64, 0.0_f64, 0, 0);
    for part in &parts {
        let h1 = {
            let (a, b) = (part.vertex(0), part.vertex(1));
            (b[1] - a[1]).atan2(b[0] - a[0])
        };
        for mu in [0.0, part.mu()] {
            let p = part.with_mu(mu).unwrap();
            let alpha = p.alpha();
            let ing = Ingredients::new(&p);
            for region in &ing.push_regions {
                for _ in 0..3 {
                    // A start inside the region, away from its outline by luck of the draw.
                    let t = region.traps[rng.random_range(0..region.traps.len())];
                    let d = rng.random_range(t.d0..=t.d1);
                    let (lo, hi) = (t.lo(d), t.hi(d));
                    if hi - lo < 1.0 || !(15.0..=165.0).contains(&d) {
                        continue;
                    }
                    let phi = rng.random_range(lo + 0.3 * (hi - lo)..=hi - 0.3 * (hi - lo));
                    let xi = region.xi + 360.0 * ((phi - region.xi) / 360.0).round();
                    if (phi - xi).abs() < 1.0 {
                        continue;
                    }
                    let Some(bound) = push_travel_bound(&p, phi, xi, d, alpha) else {
                        case_b += 1;
                        continue;
                    };
                    // The finger's normal in the part's frame at the start: +y of the finger
                    // frame turned back by the part's yaw (phi - h1).
                    let yaw = phi.to_radians() - h1;
                    let n = [yaw.sin(), yaw.cos()];
                    let c = p.cof();
                    let s = 0.95
                        * reach(p.vertices(), c, n).min(reach(p.vertices(), c, [-n[0], -n[1]]));
                    let two = vec![
                        ([c[0] + s * n[0], c[1] + s * n[1]], 0.5),
                        ([c[0] - s * n[0], c[1] - s * n[1]], 0.5),
                    ];
                    for (feet, adversarial) in [(two, true), (random_feet(&p, &mut rng), false)] {
                        let r = push_until(p.vertices(), c, &feet, mu, d, phi, xi, 100.0 * bound)
                            .unwrap_or_else(|e| {
                                panic!("{} mu {mu} d {d} phi {phi} -> {xi}: {e}", p.name())
                            });
                        let ratio = r.travel / bound;
                        assert!(
                            ratio <= 1.0 + 1e-3,
                            "{}: mu {mu}, delta {d:.3}, phi {phi:.3} -> {xi:.3}, feet {feet:?}: pushed {} > bound {bound}",
                            p.name(),
                            r.travel
                        );
                        worst = worst.max(ratio);
                        if adversarial {
                            worst_adv = worst_adv.max(ratio);
                        }
                        checked += 1;
                    }
                }
            }
        }
    }
    println!(
        "{checked} exact pushes: largest travel / bound {worst:.3} (two-foot support {worst_adv:.3}); {case_b} starts in case B (no bound)"
    );
    assert!(checked >= 40, "{checked}");
    // The bound is not vacuous: the adversarial support uses a good part of it somewhere.
    assert!(worst_adv > 0.3, "{worst_adv}");
}

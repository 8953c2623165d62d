//! Every rule of the reference note that the motions use, checked at its definition: sampled
//! poses and errors inside the bounds against the geometry each rule promises.

use super::*;
use crate::analysis::Spec;
use crate::fixtures::triangle;
use crate::part::Part;
use crate::setup::{polygons_meet, Body, Closing, Gripper, Obstacle, Placement, XyUncertainty};
use crate::uncertainty::Uncertainty;

fn setup(xy: XyUncertainty, closing: Closing) -> Setup {
    Setup {
        gripper: Gripper {
            max_opening: 60.0,
            finger_length: 80.0,
            finger_thickness: 1.0,
            closing,
            positioning_error: 0.3,
        },
        placement: Placement {
            x: 30.0,
            y: -10.0,
            theta: 25.0,
            xy,
        },
        obstacles: vec![],
        body: Body {
            unit_m: 0.01,
            height: 2.0,
            mass_kg: 0.05,
        },
    }
}

fn parts() -> Vec<Part> {
    vec![
        triangle(),
        Part::new(
            "square",
            &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            None,
            0.25,
        )
        .unwrap()
        .0,
        Part::new(
            "pentagon",
            &[
                [0.0, 0.0],
                [12.0, 0.0],
                [14.0, 6.0],
                [6.0, 11.0],
                [-2.0, 5.0],
            ],
            Some([5.5, 4.0]),
            0.3,
        )
        .unwrap()
        .0,
    ]
}

const U: Uncertainty = Uncertainty {
    mu_min: 0.2,
    mu_max: 0.3,
    phi: 2.0,
    ori: 6.0,
    delta: 3.0,
};

/// A deterministic pseudo-random sequence in [0, 1) (no dev-dependency needed here).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self, x: f64) -> f64 {
        (2.0 * self.next() - 1.0) * x
    }
}

/// The part at a pose of its uncertainty set (table frame): turned by `dth` (degrees) about its
/// COF and moved by `d`, relative to the placement.
fn posed(part: &Part, pl: &Placement, dth: f64, d: [f64; 2]) -> Vec<[f64; 2]> {
    let c = pl.to_table(part.cof());
    let (s, co) = dth.to_radians().sin_cos();
    part.vertices()
        .iter()
        .map(|&v| {
            let q = pl.to_table(v);
            let r = [q[0] - c[0], q[1] - c[1]];
            [
                c[0] + d[0] + co * r[0] - s * r[1],
                c[1] + d[1] + s * r[0] + co * r[1],
            ]
        })
        .collect()
}

/// A point of the xy set plus the gripper's error (a disk of `m`), table frame.
fn offset(xy: &XyUncertainty, m: f64, rng: &mut Lcg) -> [f64; 2] {
    let inner = match *xy {
        XyUncertainty::Disk { radius } => {
            let (r, a) = (
                radius * rng.next().sqrt(),
                rng.next() * std::f64::consts::TAU,
            );
            [r * a.cos(), r * a.sin()]
        }
        XyUncertainty::Box { half, angle } => {
            let (x, y) = (rng.sym(half[0]), rng.sym(half[1]));
            let (s, c) = angle.to_radians().sin_cos();
            [c * x - s * y, s * x + c * y]
        }
    };
    let (r, a) = (m * rng.next().sqrt(), rng.next() * std::f64::consts::TAU);
    [inner[0] + r * a.cos(), inner[1] + r * a.sin()]
}

fn finger_rect(w: &Waypoint, length: f64, thickness: f64, finger: u8) -> Vec<[f64; 2]> {
    let (s, c) = w.heading_deg.to_radians().sin_cos();
    let (t, n) = ([c, s], [-s, c]);
    let (a, b) = if finger == 1 {
        (-0.5 * w.opening - thickness, -0.5 * w.opening)
    } else {
        (0.5 * w.opening, 0.5 * w.opening + thickness)
    };
    let at = |u: f64, v: f64| {
        [
            w.centre[0] + u * t[0] + v * n[0],
            w.centre[1] + u * t[1] + v * n[1],
        ]
    };
    let h = 0.5 * length;
    vec![at(-h, a), at(h, a), at(h, b), at(-h, b)]
}

/// No orientation, direction or friction uncertainty: every orientation interval is a point.
const U0: Uncertainty = Uncertainty {
    mu_min: 0.25,
    mu_max: 0.25,
    phi: 0.0,
    ori: 0.0,
    delta: 0.0,
};

/// Every test part's plan with motions, under `U` and under `U0`.
fn plans(xy: XyUncertainty) -> Vec<(Part, Setup, ExecutablePlan, Uncertainty)> {
    parts()
        .into_iter()
        .flat_map(|p| [(p.clone(), U), (p, U0)])
        .map(|(p, u)| {
            let s = setup(xy, Closing::Both { speed_ratio: 1.0 });
            let a = Analysis::new(&p, &Spec::under(u)).unwrap();
            let ep = a.executable_plan(&s).unwrap();
            (a.part().clone(), s, ep, u)
        })
        .collect()
}

#[test]
fn the_start_opening_clears_every_pose_of_the_set() {
    // The note, section 2 (a): sample poses (orientation, position, gripper error) and
    // intersect the part with both fingers at the start.
    let mut rng = Lcg(3);
    for xy in [
        XyUncertainty::Disk { radius: 1.0 },
        XyUncertainty::Box {
            half: [1.5, 0.5],
            angle: 40.0,
        },
    ] {
        for (p, s, ep, u) in plans(xy) {
            let g = &s.gripper;
            for r in ep.ranked.iter().filter(|r| !r.motion.waypoints.is_empty()) {
                let w = &r.motion.waypoints[0];
                let f1 = finger_rect(w, g.finger_length, g.finger_thickness, 1);
                let f2 = finger_rect(w, g.finger_length, g.finger_thickness, 2);
                let mut closest = f64::INFINITY;
                for _ in 0..300 {
                    let dth = rng.sym(u.phi_total());
                    let d = offset(&xy, g.positioning_error, &mut rng);
                    let part = posed(&p, &s.placement, dth, d);
                    assert!(
                        !polygons_meet(&part, &f1) && !polygons_meet(&part, &f2),
                        "{} {} {}: a pose touches a finger at the start",
                        p.name(),
                        r.kind,
                        r.candidate.label
                    );
                    // Every sampled place of the part is inside the start set drawn.
                    for _ in 0..50 {
                        let dth = rng.sym(u.ori);
                        let part = posed(&p, &s.placement, dth, offset(&xy, 0.0, &mut rng));
                        let set = &r.motion.part_set;
                        for q in &part {
                            assert!(
                                (0..set.len()).all(|i| {
                                    let (a, b) = (set[i], set[(i + 1) % set.len()]);
                                    (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])
                                        >= -1e-9
                                }),
                                "{} {}: a place outside the start set",
                                p.name(),
                                r.kind
                            );
                        }
                    }
                    // How close the worst sample came.
                    let (sh, ch) = w.heading_deg.to_radians().sin_cos();
                    for q in &part {
                        let y = -(q[0] - w.centre[0]) * sh + (q[1] - w.centre[1]) * ch;
                        closest = closest.min(0.5 * w.opening - y.abs());
                    }
                }
                // Tight: the worst sample comes within a fraction of the set's half-width
                // (the rule clears the worst pose exactly, by nothing more than the rounding).
                let half = match xy {
                    XyUncertainty::Disk { radius } => radius,
                    XyUncertainty::Box { half, .. } => half[0].max(half[1]),
                };
                assert!(
                    (0.0..0.5 * (half + g.positioning_error)).contains(&closest),
                    "{} {}: closest {closest}",
                    p.name(),
                    r.kind
                );
            }
        }
    }
}

#[test]
fn the_offset_decides_which_finger_touches_first() {
    // The note, section 2 (b), with the motion direction's error: each finger's normal speed
    // is sin of its own direction; the one whose gap closes first touches first.
    let mut rng = Lcg(5);
    let xy = XyUncertainty::Disk { radius: 1.0 };
    for (p, s, ep, u) in plans(xy) {
        for r in &ep.ranked {
            let first = match r.kind {
                "offset-grasp" => 1,
                "offset-grasp-plane2" => 2,
                _ => continue,
            };
            let Some(w) = r.motion.waypoints.first() else {
                continue;
            };
            let (sh, ch) = w.heading_deg.to_radians().sin_cos();
            for _ in 0..500 {
                let part = posed(
                    &p,
                    &s.placement,
                    rng.sym(u.phi_total()),
                    offset(&xy, s.gripper.positioning_error, &mut rng),
                );
                let ys: Vec<f64> = part
                    .iter()
                    .map(|q| -(q[0] - w.centre[0]) * sh + (q[1] - w.centre[1]) * ch)
                    .collect();
                let g1 = ys.iter().copied().fold(f64::INFINITY, f64::min) + 0.5 * w.opening;
                let g2 = 0.5 * w.opening - ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                let d = r.candidate.mv.delta;
                let s1 = (d + rng.sym(u.delta)).to_radians().sin();
                let s2 = (d + rng.sym(u.delta)).to_radians().sin();
                let (t1, t2) = (g1 / s1, g2 / s2);
                assert!(
                    if first == 1 { t1 < t2 } else { t2 < t1 },
                    "{} {}: finger {first} must touch first ({t1} vs {t2})",
                    p.name(),
                    r.kind
                );
            }
        }
    }
}

#[test]
fn push_grasp_keeps_finger_2_off_and_travels_past_the_worst_push() {
    // The note, section 2 (d): during the push the opening exceeds every width the part
    // passes through; the travel covers the largest gap and the worst-case push.
    let (mut widths, mut travels) = (0, 0);
    for (p, _, ep, u) in plans(XyUncertainty::Disk { radius: 1.0 }) {
        let s = Support::new(&p);
        for r in ep.ranked.iter().filter(|r| r.kind == "push-grasp") {
            let m = &r.motion;
            let Some(push) = m.pushes.first() else {
                continue;
            };
            // The start's orientations in the push's branch (the push is unwrapped there).
            let phi = near(r.candidate.mv.phi, push.to_phi);
            let (lo, hi) = (
                push.from_phi.min(push.to_phi).min(phi - u.phi_total()),
                push.from_phi.max(push.to_phi).max(phi + u.phi_total()),
            );
            assert!(hi - lo < 180.0, "{}: one branch", p.name());
            for i in 0..=400 {
                let th = lo + (hi - lo) * i as f64 / 400.0;
                assert!(s.width(th) < m.start_opening, "{} at {th}", p.name());
            }
            widths += 1;
            if let (Some(tr), Some(settle)) = (m.travel, push.until_settled) {
                assert!(tr > settle);
                travels += 1;
                // The pushed waypoint is the start moved by the travel along the direction.
                let (a, b) = (&m.waypoints[0], &m.waypoints[1]);
                let moved = (b.centre[0] - a.centre[0]).hypot(b.centre[1] - a.centre[1]);
                assert!((moved - tr).abs() < 1e-9 * tr.max(1.0));
                let dir = (b.centre[1] - a.centre[1]).atan2(b.centre[0] - a.centre[0]);
                assert!(crate::numeric::norm180(dir.to_degrees() - m.direction_deg).abs() < 1e-9);
            }
        }
    }
    assert!(widths > 0 && travels > 0, "{widths} {travels}");
}

#[test]
fn the_swept_areas_hold_the_fingers_all_along_the_motion() {
    let inside = |poly: &[[f64; 2]], q: [f64; 2]| {
        (0..poly.len()).all(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) >= -1e-9
        })
    };
    for (_, s, ep, _) in plans(XyUncertainty::Disk { radius: 1.0 }) {
        let g = &s.gripper;
        for r in &ep.ranked {
            let m = &r.motion;
            for (k, seg) in m.waypoints.windows(2).enumerate() {
                for i in 0..=20 {
                    let f = i as f64 / 20.0;
                    let w = Waypoint {
                        centre: [
                            seg[0].centre[0] + f * (seg[1].centre[0] - seg[0].centre[0]),
                            seg[0].centre[1] + f * (seg[1].centre[1] - seg[0].centre[1]),
                        ],
                        opening: seg[0].opening + f * (seg[1].opening - seg[0].opening),
                        ..seg[0].clone()
                    };
                    for fi in [1, 2] {
                        for q in finger_rect(&w, g.finger_length, g.finger_thickness, fi) {
                            assert!(inside(&m.swept[k], q), "{} segment {k}: {q:?}", r.kind);
                        }
                    }
                }
            }
            // And every place of the part at the start.
            for q in &m.part_set {
                assert!(m.swept.iter().any(|a| inside(a, *q)) || m.swept.is_empty());
            }
        }
    }
}

#[test]
fn an_obstacle_on_the_swept_area_rejects_and_one_far_away_changes_nothing() {
    let p = triangle();
    let a = Analysis::new(&p, &Spec::under(U)).unwrap();
    let base = setup(
        XyUncertainty::Disk { radius: 0.5 },
        Closing::Fixed { finger: 2 },
    );
    let ep = a.executable_plan(&base).unwrap();
    let far = Setup {
        obstacles: vec![Obstacle {
            name: "far".into(),
            vertices: vec![[500.0, 500.0], [510.0, 500.0], [505.0, 510.0]],
        }],
        ..base.clone()
    };
    let ep_far = a.executable_plan(&far).unwrap();
    for (x, y) in ep.ranked.iter().zip(&ep_far.ranked) {
        assert_eq!(x, y, "an obstacle far from every motion changes nothing");
    }
    // A small obstacle in the middle of each motion's swept area (where the part and fingers
    // pass) makes that motion not executable.
    for r in ep.ranked.iter().filter(|r| !r.motion.swept.is_empty()) {
        let area = &r.motion.swept[0];
        let c = area
            .iter()
            .fold([0.0, 0.0], |c, q| [c[0] + q[0], c[1] + q[1]]);
        let c = [c[0] / area.len() as f64, c[1] / area.len() as f64];
        let near = Setup {
            obstacles: vec![Obstacle {
                name: "pin".into(),
                vertices: vec![[c[0], c[1]], [c[0] + 0.1, c[1]], [c[0], c[1] + 0.1]],
            }],
            ..base.clone()
        };
        let m = a.motion(&near, DiagramKind::from_name(r.kind).unwrap(), &r.candidate);
        assert!(!m.executable());
        assert!(m
            .rejections
            .iter()
            .any(|x| matches!(x, Rejection::Obstacle { name, .. } if name == "pin")));
    }
    // The wrist follows the closing share: finger #2 fixed to the body, so the wrist is at
    // finger #2's face.
    for r in &ep.ranked {
        for w in &r.motion.waypoints {
            let (sh, ch) = w.heading_deg.to_radians().sin_cos();
            let f2 = [
                w.centre[0] - sh * 0.5 * w.opening,
                w.centre[1] + ch * 0.5 * w.opening,
            ];
            assert!((w.wrist[0] - f2[0]).hypot(w.wrist[1] - f2[1]) < 1e-9);
        }
    }
}

#[test]
fn the_pushing_distance_reproduces_the_reference_notes_square_rows() {
    // The note's table, section 1 ("8 cm parts": the part's diameter, as the physics harness
    // scales, so the square's side is 80 / sqrt 2 mm): bounds 150.1, 56.2, 159.8 and 53.6 mm.
    let side = 80.0 / 2f64.sqrt();
    let sq = Part::new(
        "sq",
        &[[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]],
        None,
        0.25,
    )
    .unwrap()
    .0;
    let alpha = sq.alpha();
    for (from, delta, alpha, note) in [
        (30.0, 90.0, alpha, 150.1),
        (30.0, 90.0, 0.0, 56.2),
        (30.0, 70.0, alpha, 159.8),
        (20.0, 110.0, alpha, 53.6),
    ] {
        let s = push_travel_bound(&sq, from, 0.0, delta, alpha).unwrap();
        assert!(
            (s - note).abs() < 0.06,
            "{from} {delta} {alpha}: {s} vs {note}"
        );
    }
    // The closed form of the frictionless case at delta = 90 (the note's S_max), by hand.
    let p = side / 2f64.sqrt();
    let (psi0, psi1) = (15f64.to_radians(), 45f64.to_radians());
    let s_max = p * (psi0.cos() - psi1.cos())
        + (p * p / p) * ((psi1 / 2.0).tan() / (psi0 / 2.0).tan()).ln();
    assert!((push_travel_bound(&sq, 30.0, 0.0, 90.0, 0.0).unwrap() - s_max).abs() < 1e-9);
    // A start in the friction cone's reach of the COF has no bound (case B).
    assert!(push_travel_bound(&sq, 50.0, 90.0, 90.0, alpha).is_none());
}

#[test]
fn the_minkowski_sum_is_the_hull_of_all_pairwise_sums() {
    let mut rng = Lcg(17);
    for _ in 0..50 {
        let poly = |rng: &mut Lcg, k: usize| hull((0..k).map(|_| [rng.sym(5.0), rng.sym(3.0)]));
        let (a, b) = (poly(&mut rng, 9), poly(&mut rng, 6));
        let sum = minkowski(&a, &b);
        let brute = hull(
            a.iter()
                .flat_map(|p| b.iter().map(move |q| [p[0] + q[0], p[1] + q[1]])),
        );
        // Same convex polygon: every brute vertex is on or inside the sum, and every vertex of
        // the sum is a pairwise sum inside the brute hull.
        let inside = |poly: &[[f64; 2]], q: [f64; 2]| {
            (0..poly.len()).all(|i| {
                let (u, v) = (poly[i], poly[(i + 1) % poly.len()]);
                (v[0] - u[0]) * (q[1] - u[1]) - (v[1] - u[1]) * (q[0] - u[0]) >= -1e-9
            })
        };
        assert!(brute.iter().all(|&q| inside(&sum, q)));
        assert!(sum.iter().all(|&q| inside(&brute, q)));
    }
    // A box plus a box with parallel edges: the collinear merge keeps four corners' worth.
    let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let s = minkowski(&sq, &sq);
    assert_eq!(s, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
}

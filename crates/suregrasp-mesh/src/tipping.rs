//! When a finger's push tips the part over instead of sliding it.
//!
//! # The condition and its derivation
//!
//! The part (weight `W`) rests on its footprint `F`, a convex polygon on the table; put the
//! origin at the centre of mass's projection `o` (inside `F`). A finger pushes with a horizontal
//! force `P u` (`u` a unit vector: the direction of the force on the part, which lies within the
//! finger's friction cone, `+- atan(mu_finger)` about its inward normal) at height `h` above the
//! table. Quasi-statically the horizontal forces balance: the table's friction totals `-P u`,
//! and since its magnitude is at most `mu_table N` with `N = W` (no other vertical force; see
//! the assumptions), `P <= mu_table W`, with equality when the part slides without turning.
//!
//! The part tips about a support line `L` of `F` (outward unit normal `m`, at distance `s_m`
//! from `o`) when the moments about `L` of the applied forces exceed gravity's. About a
//! horizontal axis in the table plane:
//!
//! * the friction forces lie in the table plane, so they have no moment about it;
//! * the normal forces act on `F`, on the inside of `L`: they can only resist, and at the onset
//!   of tipping they all move onto `L`, where they have no moment;
//! * the push and the friction form a couple of moment `P h (z x u)`, whose component about the
//!   axis of tipping towards `m` (`z x m`) is `P h (u . m)`;
//! * gravity's moment about `L` is `W s_m`, restoring.
//!
//! So the part tips about `L` when `P h (u . m) > W s_m`. The weakest line for a force along
//! `u` is where the ray from `o` along `u` leaves `F`: for every `m` with `u . m > 0`,
//! `s_m >= rho(u) (u . m)`, `rho(u)` being the distance from `o` along `u` to `F`'s boundary
//! (the boundary point `rho u` is in `F`), with equality for the edge the ray crosses. With the
//! largest force, `P = mu_table W`:
//!
//! > **A push with force direction `u` at height `h` tips the part iff `mu_table h > rho(u)`**,
//! > about the footprint edge the ray from the centre of mass's projection along `u` crosses.
//!
//! The centre of mass's height does not enter (it would with acceleration). A move is **safe for
//! every table friction up to `mu_max`** when `mu_max h < rho(u)` for every force direction the
//! move can produce: [`safe`] takes a range of directions (the finger normals the move's
//! orientation uncertainty allows, widened by the friction cone: [`force_directions`]) and checks
//! the minimum of `rho` over it, found exactly: on each edge, `rho = d_e / cos(theta -
//! theta_e)` is smallest at the edge's normal direction `theta_e`, so the minimum over a range
//! is at the range's ends or at an edge's foot point inside it (never at a corner).
//!
//! # Assumptions (all on the safe side but the first)
//!
//! * Quasi-static: no acceleration, rigid part and table, one table friction coefficient.
//! * `P <= mu_table W` is the translating part's force; a turning part needs less.
//! * The finger's own friction is left out. At the onset of tipping about the far edge the
//!   pushed side rises along the finger, so the finger's friction pulls it down: it resists
//!   tipping. A finger band `lo..hi`: take `h = hi`, the highest the resultant can act.
//! * The same couple shifts the centre of pressure, and so the effective centre of friction,
//!   by `P h / W <= mu_table h` along `u` ([`cof_shift`]); the planar analysis ignores this.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::tipping::{max_safe_height, safe, tips};
//! // A 4 cm x 2 cm footprint, centre of mass over its middle.
//! let f = [[-0.02, -0.01], [0.02, -0.01], [0.02, 0.01], [-0.02, 0.01]];
//! // Pushing along +y (90 degrees) on a table of friction 0.5: tips above 2 cm.
//! assert!(tips(&f, [0.0, 0.0], 0.021, 0.5, 90.0));
//! assert!(!tips(&f, [0.0, 0.0], 0.019, 0.5, 90.0));
//! // Along x the reach is 2 cm: safe up to 4 cm.
//! assert!(safe(&f, [0.0, 0.0], 0.039, 0.5, (-10.0, 10.0)));
//! assert!(!safe(&f, [0.0, 0.0], 0.041, 0.5, (-10.0, 10.0)));
//! assert!((max_safe_height(&f, [0.0, 0.0], 0.5, (-10.0, 10.0)) - 0.04).abs() < 1e-12);
//! ```

use crate::geom2::edge_distance;

/// Distance from `o` along the direction `theta_deg` (degrees, counter-clockwise from +x) to
/// the boundary of the convex counter-clockwise polygon `footprint` (`o` inside). `0` when `o`
/// is not strictly inside.
pub fn reach(footprint: &[[f64; 2]], o: [f64; 2], theta_deg: f64) -> f64 {
    let (s, c) = theta_deg.to_radians().sin_cos();
    let n = footprint.len();
    let mut best = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (footprint[i], footprint[(i + 1) % n]);
        // Outward normal of edge a->b and the distance of its line from o.
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let l = (ex * ex + ey * ey).sqrt();
        if l == 0.0 {
            continue;
        }
        let (mx, my) = (ey / l, -ex / l);
        let d = -edge_distance(a, b, o);
        let cu = mx * c + my * s;
        if d <= 0.0 {
            return 0.0;
        }
        if cu > 0.0 {
            best = best.min(d / cu);
        }
    }
    if best.is_finite() {
        best
    } else {
        0.0
    }
}

/// The table friction at which a push with force direction `theta_deg` at height `h` starts to
/// tip the part: `rho / h` (infinite for `h <= 0`).
pub fn tipping_friction(footprint: &[[f64; 2]], o: [f64; 2], h: f64, theta_deg: f64) -> f64 {
    if h <= 0.0 {
        return f64::INFINITY;
    }
    reach(footprint, o, theta_deg) / h
}

/// Whether a push with force direction `theta_deg` at height `h` on a table of friction
/// `mu_table` tips the part: `mu_table h > rho(theta)`.
pub fn tips(footprint: &[[f64; 2]], o: [f64; 2], h: f64, mu_table: f64, theta_deg: f64) -> bool {
    mu_table * h > reach(footprint, o, theta_deg)
}

/// The smallest reach over the force directions `range = (lo, hi)` degrees (`lo <= hi`; a
/// range of 360 degrees or more is the whole circle).
pub fn min_reach(footprint: &[[f64; 2]], o: [f64; 2], range: (f64, f64)) -> f64 {
    let (lo, hi) = range;
    let width = hi - lo;
    // Also refuses NaN.
    if width.is_nan() || width < 0.0 {
        return 0.0;
    }
    let mut best = reach(footprint, o, lo).min(reach(footprint, o, hi));
    let n = footprint.len();
    for i in 0..n {
        let (a, b) = (footprint[i], footprint[(i + 1) % n]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let theta_e = (-ex).atan2(ey).to_degrees(); // direction of the outward normal (ey, -ex)
        let inside = width >= 360.0 || (theta_e - lo).rem_euclid(360.0) <= width;
        if inside {
            best = best.min(reach(footprint, o, theta_e));
        }
    }
    best
}

/// Whether no force direction in `range` (degrees) at height `h` can tip the part on any table
/// of friction up to `mu_max`: `mu_max h < min rho`.
pub fn safe(footprint: &[[f64; 2]], o: [f64; 2], h: f64, mu_max: f64, range: (f64, f64)) -> bool {
    mu_max * h < min_reach(footprint, o, range)
}

/// The highest push that is safe over `range` for every table friction up to `mu_max`:
/// `min rho / mu_max` (infinite when `mu_max` is 0).
pub fn max_safe_height(footprint: &[[f64; 2]], o: [f64; 2], mu_max: f64, range: (f64, f64)) -> f64 {
    let r = min_reach(footprint, o, range);
    if mu_max <= 0.0 {
        f64::INFINITY
    } else {
        r / mu_max
    }
}

/// The directions of the force a finger can apply: its inward normal (degrees) plus and minus
/// the friction angle `atan(mu_finger)`.
pub fn force_directions(normal_deg: f64, mu_finger: f64) -> (f64, f64) {
    let a = mu_finger.max(0.0).atan().to_degrees();
    (normal_deg - a, normal_deg + a)
}

/// The largest shift of the centre of pressure (and the effective centre of friction) a push at
/// height `h` causes on a table of friction `mu_table`: `mu_table h`, along the push.
pub fn cof_shift(h: f64, mu_table: f64) -> f64 {
    mu_table * h
}

#[cfg(test)]
mod tests {
    use super::*;

    const RECT: [[f64; 2]; 4] = [[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]];

    #[test]
    fn reach_of_a_rectangle() {
        assert!((reach(&RECT, [0.0, 0.0], 0.0) - 2.0).abs() < 1e-12);
        assert!((reach(&RECT, [0.0, 0.0], 90.0) - 1.0).abs() < 1e-12);
        // Towards the corner (2, 1).
        let d = 1f64.atan2(2.0).to_degrees();
        assert!((reach(&RECT, [0.0, 0.0], d) - 5f64.sqrt()).abs() < 1e-12);
        assert_eq!(reach(&RECT, [5.0, 0.0], 0.0), 0.0);
    }

    #[test]
    fn the_minimum_over_a_range_is_at_an_edge_foot_inside_it() {
        // From 60 to 120 degrees the shortest ray is straight up, at 90.
        assert!((min_reach(&RECT, [0.0, 0.0], (60.0, 120.0)) - 1.0).abs() < 1e-12);
        // From -20 to 20 it is straight along +x.
        assert!((min_reach(&RECT, [0.0, 0.0], (-20.0, 20.0)) - 2.0).abs() < 1e-12);
        // From 10 to 20: at the end nearer the foot, 10 (the rays still hit the right side).
        let at10 = 2.0 / 10f64.to_radians().cos();
        assert!((min_reach(&RECT, [0.0, 0.0], (10.0, 20.0)) - at10).abs() < 1e-12);
        // Off-centre: the nearer short side.
        assert!((min_reach(&RECT, [1.5, 0.0], (0.0, 360.0)) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn safety_and_the_friction_cone() {
        assert!(safe(&RECT, [0.0, 0.0], 3.9, 0.5, (-5.0, 5.0)));
        assert!(!safe(&RECT, [0.0, 0.0], 4.1, 0.5, (-5.0, 5.0)));
        assert_eq!(force_directions(90.0, 1.0), (45.0, 135.0));
        assert!((tipping_friction(&RECT, [0.0, 0.0], 4.0, 0.0) - 0.5).abs() < 1e-12);
        assert_eq!(cof_shift(0.02, 0.5), 0.01);
    }
}

//! # Two planes: squeezing
//!
//! (Over 600 lines: like the push oracle, one self-contained simulator of the two-finger rules
//! with its tests.)
//!
//! A slow, definition-level simulator of a convex part grasped between two parallel planes,
//! written only to check `suregrasp-core`'s squeezing analysis (wedging, seek lines, avoidance
//! regions, basins, and the offset-grasp, squeeze-grasp and push-grasp diagrams).
//!
//! ## The two planes
//!
//! Plane #1 is the pushing plane of the crate docs: orientation `phi`, direction `d` (edge 0
//! turned clockwise by `phi`), the part on its left, moving in the direction `d` turned
//! counter-clockwise by `delta`. Plane #2 is the parallel plane on the other side of the part:
//! orientation `phi + 180`, direction `-d`, the part again on its left, moving in the
//! direction `delta2 = 180 - delta` in its own frame (the same motion along the planes, the
//! opposite motion across them: the gripper closes).
//!
//! ## What it does
//!
//! [`simulate_squeeze`] runs one squeeze move:
//!
//! 1. the plane that touches first pushes alone (the push oracle, [`crate::push_for`]; plane
//!    #2's push is plane #1's push at `(phi + 180, 180 - delta)`) for a *delay*: any amount of
//!    turning, from none to "until it settles" (or, for a part that rolls forever, until the
//!    push oracle gives up);
//! 2. the other plane arrives, and from the orientation reached [`squeeze_from`] closes the
//!    two planes. In a world frame with plane #1 the line under the part (direction `+x`,
//!    inward normal `+y`) and plane #2 the line over it (direction `-x`, inward normal `-y`),
//!    at every step it
//!    * finds both contacts geometrically: on plane #1 the lowest vertex, or the edge lying
//!      flat along `+x` (its world direction within [`crate::FLUSH_TOL_DEG`]); on plane #2 the
//!      highest vertex, or the edge lying flat along `-x`;
//!    * decides **wedging** from the segments themselves: of all lines joining a point of
//!      contact 1 to a point of contact 2 it takes the one nearest the common normal (the
//!      joining lines between two parallel segments turn monotonically between the four
//!      lines through their end points, so that is the line through the nearest end points,
//!      or a line exactly along the normal when the contacts overlap across the gap), and
//!      the part is wedged iff that line lies strictly inside both friction cones: its angle
//!      to plane #1's normal, and the reverse line's angle to plane #2's normal, both below
//!      `alpha = atan(mu)`. Wedged with an edge flat on either plane is a stable **grasp**;
//!      wedged on two vertices is a **V-V wedge** (a failure);
//!    * otherwise the closing planes force the part to turn the way that makes the distance
//!      between them (the part's extent along the normal, which does not depend on the centre
//!      of rotation) smaller. It measures how that width changes under a small turn each way,
//!      to first order, from the contact points themselves: a point `r` turned by a small
//!      angle `e` rises by `e r_x`, plane #1 stays on the lowest of its contact points after
//!      the turn, plane #2 on the highest of its own (one-sided at an edge: each sense lifts
//!      a different end). It turns by [`crate::STEP_DEG`] the way the width decreases, or
//!      exactly onto the next edge becoming flat on either plane when that is nearer (then
//!      snapped exactly flush). (A finite probe turn would be fooled near a kink: when a
//!      width maximum lies within the probe of an edge-flat orientation, the probe passes
//!      over it and sees the width fall on the far side.)
//!    * if the width rises both ways and an edge lies flat, the part sits at a strict local
//!      minimum of the width: the closing planes hold it with no friction needed (this is how
//!      a frictionless squeeze grasps, Goldberg's squeeze function), so it is a grasp too.
//!      With friction such a contact is always wedged first (its contacts overlap across the
//!      gap), so this only decides frictionless parts. If the width rises neither way to
//!      first order (the top of a width maximum with no friction, or an edge's end exactly
//!      over the other contact), the outcome is a tie: [`SqueezeResult::Ambiguous`].
//!
//! ## Why it is independent of the analysis
//!
//! The core builds contact pairs from push bands, closed-form wedging angles `lambda`,
//! `rho`, V-V orientations `phi_s`, avoidance intervals clamped to `phi_s +- alpha`, flow
//! labels per stretch, and basins by walking those stretches. None of that appears here: the
//! contacts are the extreme vertices of the posed part, wedging is the angle of an actual
//! joining vector, the flow is the sign of the contact points' rate of separation, and the
//! outcome is where the turning actually stops. Nothing here uses the COF except the push oracle.
//!
//! ## Conventions
//!
//! As in the crate docs; features are 0-based: [`Feature::Vertex`]`(i)` is `vertices[i]`,
//! [`Feature::Edge`]`(k)` runs from vertex `k` to vertex `k + 1`. Every phi reported is plane
//! #1's, in `[0, 360)`.
//!
//! # Example
//!
//! ```
//! use suregrasp_oracle::squeeze::{simulate_squeeze, Delay, Feature, Plane, SqueezeResult};
//! let rect = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
//! // Plane #2 touches first, pushes a little, then both squeeze: the long edges are grasped.
//! let r = simulate_squeeze(&rect, [2.0, 0.5], 0.25, 10.0, 70.0, Plane::Two, Delay::Rotation(3.0));
//! let SqueezeResult::Grasp { plane1, plane2, final_phi } = r else { panic!("{r:?}") };
//! assert_eq!((plane1, plane2), (Feature::Edge(0), Feature::Edge(2)));
//! assert!(final_phi.abs() < 1e-9 || (final_phi - 360.0).abs() < 1e-9);
//! ```

use crate::{
    check_polygon, cross, heading, norm, norm360, push_for, rot, sub, FLUSH_TOL_DEG, STEP_DEG,
};

/// Total squeeze rotation (degrees) that only a bug can reach: the width decreases
/// monotonically, so the part reaches a width minimum within less than a full turn.
pub const SQUEEZE_LIMIT_DEG: f64 = 400.0;
/// Rates of width change below this fraction of the width (per radian) are ties (rounding).
pub const WIDTH_TIE_REL: f64 = 1e-13;

/// A feature of the part touching a plane.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Feature {
    /// Vertex `i`.
    Vertex(usize),
    /// Edge `k`, from vertex `k` to vertex `k + 1`, flat on the plane.
    Edge(usize),
}

/// Which plane touches the part first.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Plane {
    /// Plane #1, at `(phi, delta)`.
    One,
    /// Plane #2, at `(phi + 180, 180 - delta)` in its own frame.
    Two,
}

/// How long the first plane pushes alone before the other one arrives.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Delay {
    /// Until the part has turned by this many degrees (or settled before that).
    Rotation(f64),
    /// Until the part settles (or rolls beyond [`crate::ROLL_LIMIT_DEG`]).
    UntilSettled,
}

/// The outcome of a squeeze.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum SqueezeResult {
    /// A stable grasp: wedged with an edge flat on a plane (or, frictionless, held at a
    /// local width minimum with an edge flat).
    Grasp {
        /// The feature on plane #1.
        plane1: Feature,
        /// The feature on plane #2.
        plane2: Feature,
        /// Plane #1's orientation at the end, degrees in `[0, 360)`.
        final_phi: f64,
    },
    /// Wedged on two vertices, no edge flat: not a stable grasp.
    Wedged {
        /// The vertex on plane #1.
        plane1: usize,
        /// The vertex on plane #2.
        plane2: usize,
        /// Plane #1's orientation, degrees in `[0, 360)`.
        phi: f64,
    },
    /// A tie (in the push, or in the squeeze: see the module docs).
    Ambiguous,
}

/// Simulate a squeeze move: plane `first` touches the part at plane #1 orientation `phi_deg`
/// with plane #1 motion direction `delta_deg` and pushes for `delay`; then the other plane
/// arrives and both close ([`squeeze_from`]).
///
/// # Panics
///
/// As [`crate::simulate_push`], and if a rotation delay is negative.
pub fn simulate_squeeze(
    vertices: &[[f64; 2]],
    cof: [f64; 2],
    mu: f64,
    phi_deg: f64,
    delta_deg: f64,
    first: Plane,
    delay: Delay,
) -> SqueezeResult {
    let limit = match delay {
        Delay::Rotation(r) => r,
        Delay::UntilSettled => f64::INFINITY,
    };
    let reached = match first {
        Plane::One => push_for(vertices, cof, mu, phi_deg, delta_deg, limit).phi(),
        // Plane #2 pushing is a plane #1 push seen from the other side; its orientation is
        // plane #1's plus 180.
        Plane::Two => push_for(
            vertices,
            cof,
            mu,
            norm360(phi_deg + 180.0),
            180.0 - delta_deg,
            limit,
        )
        .phi()
        .map(|phi2| phi2 - 180.0),
    };
    match reached {
        Some(phi) => squeeze_from(vertices, mu, phi),
        None => SqueezeResult::Ambiguous,
    }
}

/// The part posed in the world at orientation `theta` (degrees, counter-clockwise), with the
/// origin at its vertex centroid; the planes are the horizontal lines through its lowest and
/// highest points.
struct Pose<'a> {
    edge_heading: &'a [f64],
    theta: f64,
    world: Vec<[f64; 2]>,
}

/// What touches one plane: the feature and its world points (one vertex or an edge's ends).
#[derive(Clone, Debug)]
struct Contact {
    feature: Feature,
    points: Vec<[f64; 2]>,
}

impl Pose<'_> {
    fn new<'a>(local: &[[f64; 2]], edge_heading: &'a [f64], theta: f64) -> Pose<'a> {
        Pose {
            edge_heading,
            theta,
            world: local.iter().map(|&p| rot(p, theta)).collect(),
        }
    }
    /// Extent along the normal `+y`: the distance between the planes.
    fn width(&self) -> f64 {
        let ys = self.world.iter().map(|p| p[1]);
        ys.clone().fold(f64::NEG_INFINITY, f64::max) - ys.fold(f64::INFINITY, f64::min)
    }
    /// `true` when edge `k` lies along the world direction `dir_deg` (0 for plane #1's `+x`,
    /// 180 for plane #2's `-x`).
    fn flat(&self, k: usize, dir_deg: f64) -> bool {
        let w = (self.theta + self.edge_heading[k] - dir_deg + 180.0).rem_euclid(360.0) - 180.0;
        w.abs() <= FLUSH_TOL_DEG
    }
    /// The contact on plane #1 (`Plane::One`, the support in `-y`) or plane #2 (in `+y`).
    fn contact(&self, plane: Plane) -> Contact {
        let n = self.world.len();
        let (dir, sign) = match plane {
            Plane::One => (0.0, 1.0),
            Plane::Two => (180.0, -1.0),
        };
        // An edge along the plane's direction has the part on its left, i.e. on the plane's
        // inner side: by convexity it is the support edge.
        if let Some(k) = (0..n).find(|&k| self.flat(k, dir)) {
            return Contact {
                feature: Feature::Edge(k),
                points: vec![self.world[k], self.world[(k + 1) % n]],
            };
        }
        let mut best = 0;
        for (i, p) in self.world.iter().enumerate() {
            if sign * p[1] < sign * self.world[best][1] {
                best = i;
            }
        }
        Contact {
            feature: Feature::Vertex(best),
            points: vec![self.world[best]],
        }
    }
}

/// Angle (degrees, in `[0, 180]`) between vectors `a` and `b`.
fn angle_between(a: [f64; 2], b: [f64; 2]) -> f64 {
    cross(a, b)
        .abs()
        .atan2(a[0] * b[0] + a[1] * b[1])
        .to_degrees()
}

/// The line joining a point of `c1` (on plane #1) to a point of `c2` (on plane #2) nearest
/// the common normal, as its two end points.
fn nearest_joining_line(c1: &Contact, c2: &Contact) -> ([f64; 2], [f64; 2]) {
    let n1 = [0.0, 1.0];
    // Signed angle from plane #1's normal to each end-point line.
    let signed = |p: [f64; 2], q: [f64; 2]| {
        let j = sub(q, p);
        cross(n1, j).atan2(n1[0] * j[0] + n1[1] * j[1])
    };
    let mut lines: Vec<([f64; 2], [f64; 2], f64)> = Vec::new();
    for &p in &c1.points {
        for &q in &c2.points {
            lines.push((p, q, signed(p, q)));
        }
    }
    let lo = lines.iter().map(|l| l.2).fold(f64::INFINITY, f64::min);
    let hi = lines.iter().map(|l| l.2).fold(f64::NEG_INFINITY, f64::max);
    if lo <= 0.0 && hi >= 0.0 {
        // The contacts overlap across the gap: some joining line is exactly normal. Take it
        // at an x in both contacts' spans.
        let span = |c: &Contact| {
            let xs = c.points.iter().map(|p| p[0]);
            (
                xs.clone().fold(f64::INFINITY, f64::min),
                xs.fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let ((a0, a1), (b0, b1)) = (span(c1), span(c2));
        let x = 0.5 * (a0.max(b0) + a1.min(b1));
        let y = |c: &Contact| c.points.iter().map(|p| p[1]).sum::<f64>() / c.points.len() as f64;
        return ([x, y(c1)], [x, y(c2)]);
    }
    let best = lines
        .iter()
        .min_by(|a, b| a.2.abs().total_cmp(&b.2.abs()))
        .expect("each contact has a point");
    (best.0, best.1)
}

/// Wedging: the joining line nearest the normal lies strictly inside both friction cones.
fn wedged(c1: &Contact, c2: &Contact, alpha: f64) -> bool {
    let (p, q) = nearest_joining_line(c1, c2);
    let j = sub(q, p);
    let (n1, n2) = ([0.0, 1.0], [0.0, -1.0]);
    norm(j) > 0.0 && angle_between(j, n1) < alpha && angle_between(sub(p, q), n2) < alpha
}

/// The outcome when the part is held with contacts `c1`, `c2` at plane #1 orientation `phi`.
fn held(c1: &Contact, c2: &Contact, phi: f64) -> SqueezeResult {
    match (c1.feature, c2.feature) {
        (Feature::Vertex(i), Feature::Vertex(j)) => SqueezeResult::Wedged {
            plane1: i,
            plane2: j,
            phi,
        },
        (plane1, plane2) => SqueezeResult::Grasp {
            plane1,
            plane2,
            final_phi: phi,
        },
    }
}

/// How fast the distance between the planes changes (per radian) when the part turns by a
/// small angle in sense `s` (`+1` counter-clockwise, `-1` clockwise) about the world origin
/// (any centre gives the same: the width does not depend on it). A point `r` of the part moves
/// with velocity `s (-r_y, r_x)`, so its height changes at `s r_x`; plane #1 stays on the
/// lowest of its contact points after the turn (the one whose height falls fastest), plane #2
/// on the highest of its own. One-sided: at an edge contact the two senses lift different
/// ends.
fn width_rate(c1: &Contact, c2: &Contact, s: f64) -> f64 {
    let rise = |p: &[f64; 2]| s * p[0];
    let top = c2.points.iter().map(rise).fold(f64::NEG_INFINITY, f64::max);
    let bottom = c1.points.iter().map(rise).fold(f64::INFINITY, f64::min);
    top - bottom
}

/// The nearest turn (degrees, `> 0`) in sense `s` (`+1` counter-clockwise) that brings an
/// edge flat on either plane (world direction `0` or `180`), with the edge; edges already flat
/// are skipped.
fn next_flat(edge_heading: &[f64], theta: f64, s: f64) -> (usize, f64) {
    let mut best = (usize::MAX, f64::INFINITY);
    for (k, &h) in edge_heading.iter().enumerate() {
        let t = (-s * (theta + h)).rem_euclid(180.0);
        if t > FLUSH_TOL_DEG && t < best.1 {
            best = (k, t);
        }
    }
    best
}

/// Squeeze the part between both planes, starting with plane #1 at orientation `phi_deg`
/// and both planes touching (no push). Friction `mu >= 0`; the COF plays no part.
///
/// # Panics
///
/// If the polygon has fewer than 3 vertices or is not convex and counter-clockwise, or if `mu`
/// is negative.
///
/// # Example
///
/// ```
/// use suregrasp_oracle::squeeze::{squeeze_from, Feature, SqueezeResult};
/// let tri = [[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]];
/// // The paper's triangle, plane #1 10 degrees off e1: it turns down onto e1, V3 on plane #2.
/// let SqueezeResult::Grasp { plane1, plane2, final_phi } = squeeze_from(&tri, 0.25, 10.0) else {
///     panic!()
/// };
/// assert_eq!((plane1, plane2), (Feature::Edge(0), Feature::Vertex(2)));
/// assert!(final_phi.abs() < 1e-9 || (final_phi - 360.0).abs() < 1e-9);
/// ```
pub fn squeeze_from(vertices: &[[f64; 2]], mu: f64, phi_deg: f64) -> SqueezeResult {
    check_polygon(vertices);
    assert!(mu >= 0.0 && mu.is_finite(), "mu must be finite and >= 0");
    let n = vertices.len();
    let alpha = mu.atan().to_degrees();
    let centre = [
        vertices.iter().map(|p| p[0]).sum::<f64>() / n as f64,
        vertices.iter().map(|p| p[1]).sum::<f64>() / n as f64,
    ];
    let local: Vec<[f64; 2]> = vertices.iter().map(|&v| sub(v, centre)).collect();
    let edge_heading: Vec<f64> = (0..n)
        .map(|k| heading(sub(local[(k + 1) % n], local[k])))
        .collect();
    // As in the push oracle: the part's orientation turns the plane's direction (e1 turned
    // clockwise by phi) onto the world's +x.
    let mut theta = phi_deg - edge_heading[0];
    let phi_of = |theta: f64| norm360(theta + edge_heading[0]);
    let mut travelled = 0.0_f64;
    loop {
        assert!(
            travelled <= SQUEEZE_LIMIT_DEG,
            "the squeeze turned past every width minimum"
        );
        let pose = Pose::new(&local, &edge_heading, theta);
        let (c1, c2) = (pose.contact(Plane::One), pose.contact(Plane::Two));
        if wedged(&c1, &c2, alpha) {
            return held(&c1, &c2, phi_of(theta));
        }
        // Which way the closing planes turn the part: the rate at which the width changes
        // under a small turn each way, from the contact points' velocities.
        let w0 = pose.width();
        let (ccw, cw) = (width_rate(&c1, &c2, 1.0), width_rate(&c1, &c2, -1.0));
        let tol = WIDTH_TIE_REL * w0;
        let s = match (ccw < -tol, cw < -tol) {
            (true, false) => 1.0,
            (false, true) => -1.0,
            (false, false)
                if ccw > tol
                    && cw > tol
                    && (matches!(c1.feature, Feature::Edge(_))
                        || matches!(c2.feature, Feature::Edge(_))) =>
            {
                // A strict local width minimum with an edge flat: held without friction.
                return held(&c1, &c2, phi_of(theta));
            }
            // Rising neither way at first order (the top of a width maximum, or an edge's end
            // exactly over the other contact): a tie.
            _ => return SqueezeResult::Ambiguous,
        };
        let up = next_flat(&edge_heading, theta, 1.0);
        let down = next_flat(&edge_heading, theta, -1.0);
        // Turn: by the step, or exactly until the next edge lies flat.
        let (k, to_flat) = if s > 0.0 { up } else { down };
        if to_flat <= STEP_DEG + FLUSH_TOL_DEG {
            let turned = theta + s * to_flat;
            let flat = ((turned + edge_heading[k]) / 180.0).round() * 180.0;
            theta = flat - edge_heading[k];
            travelled += to_flat;
        } else {
            theta += s * STEP_DEG;
            travelled += STEP_DEG;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RECT: [[f64; 2]; 4] = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
    const TRI: [[f64; 2]; 3] = [[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]];

    fn angle_diff(a: f64, b: f64) -> f64 {
        (a - b + 180.0).rem_euclid(360.0) - 180.0
    }

    fn grasp(r: SqueezeResult) -> (Feature, Feature, f64) {
        match r {
            SqueezeResult::Grasp {
                plane1,
                plane2,
                final_phi,
            } => (plane1, plane2, final_phi),
            other => panic!("expected a grasp, got {other:?}"),
        }
    }

    /// A 4x1 rectangle squeezed near flat grasps its edges: the long ones near phi = 0 (edge 0
    /// on plane #1, edge 2 on plane #2), the short ones near phi = 90 (edge 3 is flat on plane
    /// #1 at phi = 90, edge 1 on plane #2), with or without friction. (Near the short edges
    /// the diagonals are only 14.04 degrees away, so there mu = 0.25, alpha = 14.04, would
    /// wedge on a diagonal from 4 degrees off: see the next test.)
    #[test]
    fn rectangle_squeezed_near_flat_grasps_its_edges() {
        use Feature::Edge;
        for mu in [0.0, 0.1, 0.25] {
            for off in [-4.0, -1.0, -0.01, 0.0, 0.01, 1.0, 4.0] {
                let (f1, f2, phi) = grasp(squeeze_from(&RECT, mu, off));
                assert_eq!((f1, f2), (Edge(0), Edge(2)), "mu {mu} off {off}");
                assert!(angle_diff(phi, 0.0).abs() < 1e-9, "{phi}");
                if mu < 0.2 {
                    let (f1, f2, phi) = grasp(squeeze_from(&RECT, mu, 90.0 + off));
                    assert_eq!((f1, f2), (Edge(3), Edge(1)), "mu {mu} off {off}");
                    assert!(angle_diff(phi, 90.0).abs() < 1e-9, "{phi}");
                }
                // Plane #1's view from the other side: the same grasp, features swapped.
                let (f1, f2, phi) = grasp(squeeze_from(&RECT, mu, 180.0 + off));
                assert_eq!((f1, f2), (Edge(2), Edge(0)), "mu {mu} off {off}");
                assert!(angle_diff(phi, 180.0).abs() < 1e-9, "{phi}");
            }
        }
    }

    /// Without friction a rectangle turns away from its diagonals (the width maxima) down to
    /// the nearest pair of flat edges; with friction wider than the diagonal's tilt it wedges
    /// on the diagonal's ends.
    #[test]
    fn rectangle_squeezed_across_a_diagonal() {
        // The diagonal from vertex 0 to vertex 2 has heading atan(1/4) = 14.04 degrees; it is
        // normal to the planes (plane direction at heading -75.96, phi = 75.96) there.
        let phi_s = 90.0 - 0.25f64.atan().to_degrees();
        let (f1, f2, phi) = grasp(squeeze_from(&RECT, 0.0, phi_s + 2.0));
        assert_eq!((f1, f2), (Feature::Edge(3), Feature::Edge(1)));
        assert!(angle_diff(phi, 90.0).abs() < 1e-9);
        let (f1, f2, phi) = grasp(squeeze_from(&RECT, 0.0, phi_s - 2.0));
        assert_eq!((f1, f2), (Feature::Edge(0), Feature::Edge(2)));
        assert!(angle_diff(phi, 0.0).abs() < 1e-9);
        // mu = 0.1: alpha = 5.71 degrees.
        for off in [-5.0, -2.0, 0.0, 2.0, 5.0] {
            match squeeze_from(&RECT, 0.1, phi_s + off) {
                SqueezeResult::Wedged {
                    plane1,
                    plane2,
                    phi,
                } => {
                    assert_eq!((plane1, plane2), (0, 2));
                    assert!(angle_diff(phi, phi_s + off).abs() < 1e-9, "did not move");
                }
                other => panic!("off {off}: {other:?}"),
            }
        }
        assert!(matches!(
            squeeze_from(&RECT, 0.1, phi_s + 6.0),
            SqueezeResult::Grasp { .. }
        ));
    }

    /// A V-V pair squeezed exactly normal to its line wedges when mu > 0; without friction it
    /// sits on a width maximum, a tie.
    #[test]
    fn vertex_pair_squeezed_normal_to_its_line_wedges() {
        // A rhombus: vertices 0 = (0, -1) and 2 = (0, 1) are the ends of the short diagonal.
        // With the planes horizontal in the part's frame (phi = heading of edge 0, 26.57), the
        // diagonal is along the normal.
        let rhombus = [[0.0, -1.0], [2.0, 0.0], [0.0, 1.0], [-2.0, 0.0]];
        let phi = 0.5f64.atan().to_degrees();
        for mu in [1e-3, 0.1, 1.0] {
            assert_eq!(
                squeeze_from(&rhombus, mu, phi),
                SqueezeResult::Wedged {
                    plane1: 0,
                    plane2: 2,
                    phi
                },
                "mu {mu}"
            );
        }
        assert_eq!(squeeze_from(&rhombus, 0.0, phi), SqueezeResult::Ambiguous);
        // Just outside the cone it turns away from the maximum, onto a pair of parallel edges.
        let (f1, f2, _) = grasp(squeeze_from(&rhombus, 0.1, phi + 6.0));
        assert!(matches!((f1, f2), (Feature::Edge(_), Feature::Edge(_))));
    }

    /// The paper's triangle: e1 against V3 from near e1, with and without friction (without,
    /// V3's foot inside e1 makes e1 a width minimum); and the same grasp seen from plane #2.
    #[test]
    fn triangle_grasps_e1_against_v3() {
        for mu in [0.0, 0.25] {
            for phi in [-10.0, -2.0, 0.0, 3.0, 10.0] {
                let (f1, f2, fphi) = grasp(squeeze_from(&TRI, mu, phi));
                assert_eq!((f1, f2), (Feature::Edge(0), Feature::Vertex(2)));
                assert!(angle_diff(fphi, 0.0).abs() < 1e-9);
                let (f1, f2, fphi) = grasp(squeeze_from(&TRI, mu, phi + 180.0));
                assert_eq!((f1, f2), (Feature::Vertex(2), Feature::Edge(0)));
                assert!(angle_diff(fphi, 180.0).abs() < 1e-9);
            }
        }
    }

    /// Found by the near-outline test: a frictionless nonagon whose width maximum (at
    /// 274.2706) lies only 0.0107 degrees above the edge-flat line of e3 (274.2600, V8 on plane
    /// #2). A first version probed the width with finite turns; from 4e-4 below the maximum
    /// its probe up passed over it and saw the width fall on the far side too.
    #[test]
    fn frictionless_start_just_below_a_width_maximum_turns_down() {
        let v = [
            [-0.9062585397107652, -22.447059630919387],
            [-2.3570092117310453, -22.857038386094374],
            [-3.1610027695579364, -24.05856546440592],
            [-2.923762405354033, -25.222538570761486],
            [-2.106601046028926, -25.506603063999332],
            [-1.0376687786625447, -25.070238427532853],
            [-0.5457454111500437, -24.54919832351629],
            [-0.17163559665425243, -23.449853572428946],
            [-0.48107773060103276, -22.67708516067366],
        ];
        for phi in [274.265, 274.2702, 274.27061] {
            let (f1, f2, fphi) = grasp(squeeze_from(&v, 0.0, phi));
            assert_eq!(
                (f1, f2),
                (Feature::Edge(2), Feature::Vertex(7)),
                "from {phi}"
            );
            assert!(angle_diff(fphi, 274.25996927463643).abs() < 1e-6);
        }
        for phi in [274.27065, 274.2712, 274.3] {
            let (f1, f2, _) = grasp(squeeze_from(&v, 0.0, phi));
            assert_eq!(
                (f1, f2),
                (Feature::Edge(1), Feature::Vertex(6)),
                "from {phi}"
            );
        }
    }

    /// Found by the soak: a frictionless nonagon whose V6 lies only just inside e1's span
    /// (the width maximum next to the grasp e1-V6 is 0.0007 degrees below e1's edge-flat line
    /// at 0). Squeezing down onto e1 must stop there; a finite probe turn of 0.01 degrees at
    /// the edge passed over the maximum and let the part turn on to e6 against V2.
    #[test]
    fn frictionless_grasp_next_to_a_width_maximum_holds() {
        let v = [
            [-22.383370517207336, 18.944759826733446],
            [-22.385890733386557, 18.954377241490604],
            [-22.391495942930042, 18.962320983330034],
            [-22.395872734840406, 18.96364677220312],
            [-22.39773434546378, 18.960032158280956],
            [-22.396390926422452, 18.95162556087246],
            [-22.393826981770854, 18.946065275069902],
            [-22.389628482506787, 18.94085356296938],
            [-22.38534482780871, 18.93952122052834],
        ];
        for phi in [68.04735877413795, 0.01, 0.0] {
            let (f1, f2, fphi) = grasp(squeeze_from(&v, 0.0, phi));
            assert_eq!(
                (f1, f2),
                (Feature::Edge(0), Feature::Vertex(5)),
                "from {phi}"
            );
            assert!(angle_diff(fphi, 0.0).abs() < 1e-9);
        }
        // Just below the maximum the part turns the other way.
        let (f1, f2, _) = grasp(squeeze_from(&v, 0.0, -0.0012));
        assert_eq!((f1, f2), (Feature::Vertex(1), Feature::Edge(5)));
    }

    /// The push phase: either plane first, any delay, on the rectangle near its long edges.
    #[test]
    fn either_plane_first_with_any_delay() {
        let cof = [2.0, 0.5];
        for first in [Plane::One, Plane::Two] {
            for delay in [
                Delay::Rotation(0.0),
                Delay::Rotation(2.5),
                Delay::Rotation(100.0),
                Delay::UntilSettled,
            ] {
                for (phi, delta) in [(8.0, 90.0), (-8.0, 60.0), (5.0, 120.0)] {
                    let r = simulate_squeeze(&RECT, cof, 0.25, phi, delta, first, delay);
                    let (f1, f2, fphi) = grasp(r);
                    assert_eq!((f1, f2), (Feature::Edge(0), Feature::Edge(2)), "{first:?}");
                    assert!(angle_diff(fphi, 0.0).abs() < 1e-9);
                }
            }
        }
    }

    /// Plane #2 pushes first: a hand check that the push really is plane #2's. Rectangle
    /// (xi = 360, 270, 180, 90 for edges 0-3), COF (1, 0.25), mu = 0, plane #1 at phi = 100.
    /// Plane #1 alone: orientation 100 is 10 degrees past edge 3's 90, contact vertex 3 =
    /// (0, 1), plane direction at heading -100 in the part frame, normal at -10; the COF seen
    /// from the contact has heading -36.87, right of the normal: clockwise, phi falls to 90,
    /// edge 3 flat (stable: the COF's foot is inside it), squeezed against edge 1. Plane #2
    /// alone: orientation 280, 10 degrees past edge 1's 270, contact vertex 1 = (4, 0), normal
    /// at heading 90 - 280 = -190 = 170; the COF seen from (4, 0) has heading 175.24, left of
    /// the normal: counter-clockwise, plane #2's phi grows to 360, edge 0 flat on plane #2
    /// and edge 2 on plane #1 at phi = 180.
    #[test]
    fn plane_two_pushes_from_its_own_side() {
        let cof = [1.0, 0.25];
        let r = simulate_squeeze(
            &RECT,
            cof,
            0.0,
            100.0,
            90.0,
            Plane::Two,
            Delay::UntilSettled,
        );
        let (f1, f2, fphi) = grasp(r);
        assert_eq!((f1, f2), (Feature::Edge(2), Feature::Edge(0)));
        assert!(angle_diff(fphi, 180.0).abs() < 1e-9, "{fphi}");
        let r = simulate_squeeze(
            &RECT,
            cof,
            0.0,
            100.0,
            90.0,
            Plane::One,
            Delay::UntilSettled,
        );
        let (f1, f2, fphi) = grasp(r);
        assert_eq!((f1, f2), (Feature::Edge(3), Feature::Edge(1)));
        assert!(angle_diff(fphi, 90.0).abs() < 1e-9, "{fphi}");
        // Without the push both squeeze from 100 onto the short edges.
        let (f1, _, _) = grasp(squeeze_from(&RECT, 0.0, 100.0));
        assert_eq!(f1, Feature::Edge(3));
    }
}

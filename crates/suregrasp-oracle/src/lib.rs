//! # suregrasp-oracle
//!
//! (Over 600 lines: the oracle is kept as one self-contained simulator with its tests, so that
//! its independence from the analysis is easy to audit.)
//!
//! A slow, definition-level simulator of one convex part pushed by one infinite planar finger,
//! written only to check `suregrasp-core`'s exact push-stability diagram; and, in [`squeeze`],
//! of the part squeezed between two parallel planes after either has pushed it for a while,
//! to check the squeezing analysis (seek lines, avoidance regions, basins and the combined
//! grasp diagrams).
//!
//! ## What it does
//!
//! [`simulate_push`] keeps the pushing plane fixed in a *world* frame (the line `y = 0`, with
//! direction `d = +x` and inward normal `n = +y`) and holds the part as a rigid body: a position
//! and an orientation. At every step it
//!
//! 1. places the part on the plane and finds the contact geometrically: the lowest vertex (the
//!    support point in `-n`), and whether an edge through it lies flat on the plane;
//! 2. draws Mason's three rays from the contact as actual world vectors: the push direction
//!    `R_p` (`d` turned counter-clockwise by `delta`) and the two edges of the friction cone
//!    (`n` turned by `+alpha` and `-alpha`, `alpha = atan(mu)`);
//! 3. lets every ray vote with a cross product: a ray with the centre of friction (COF) on its
//!    right (`cross(ray, cof - P) < 0`) passes to the left of the COF and votes clockwise,
//!    otherwise counter-clockwise; the majority is the sense in which the part turns about the
//!    contact (paper Section II, Figure 5);
//! 4. on an edge flat on the plane, applies the rule at both ends: the edge is stable when the
//!    turn voted at each end would drive the other end into the plane; otherwise the part turns
//!    about the end whose voted turn lifts the other end;
//! 5. turns the part about the contact point by a small step (`STEP_DEG`), or by exactly the
//!    angle that brings the next vertex down onto the plane when that is smaller (the part is
//!    then snapped to lie exactly flush on that edge), re-establishes contact and repeats,
//!    until an edge is stable or the part has turned more than `ROLL_LIMIT_DEG` in total.
//!
//! ## Why it is independent of the analysis
//!
//! The core derives, per vertex band, a plane orientation `phi_c` at which the plane's normal
//! points at the COF, three straight *decision lines* in the `(delta, phi)` plane, a clamped
//! median `T_V(delta)`, the deltas at which bands gain or lose a downward / upward flow, and a
//! sweep over those events. None of that appears here: there are no decision lines, no
//! `phi_c`, no clamps, no bands, no event sweep, no angle branches. Each decision is a cross
//! product of world vectors taken at the part's current pose, and the outcome is whatever the
//! motion reaches. The only shared ingredients are the *definitions* (the paper's `phi` and
//! `delta`, Mason's voting rule and the edge-stability rule), and this crate does not depend on
//! `suregrasp-core` at all: inputs and outputs are plain numbers.
//!
//! The step size does not affect the outcome except at ties: while a vertex touches, each vote
//! can only change where a ray passes exactly through the COF, and the motion always turns away
//! from such an orientation (rotating clockwise moves the COF further to the right of every
//! ray voting clockwise), so the result is the same for any step; snapping makes the arrival at
//! each edge exact.
//!
//! ## Conventions
//!
//! * `vertices`: a convex polygon, counter-clockwise, no repeated or collinear vertices. Edge
//!   `k` runs from vertex `k` to vertex `k + 1`; vertex 0 to vertex 1 is the reference edge
//!   `e1` (the analysis uses the longest edge; the oracle works with any first edge).
//! * `phi` (degrees) is measured clockwise from the vector of edge 0 to the plane's direction
//!   `d`, in the part's frame; the part lies to the left of `d`. At `phi = xi_k` the plane lies
//!   flat against edge `k`.
//! * `delta` (degrees, in `(0, 180)`): the push direction is `d` turned counter-clockwise by
//!   `delta`.
//! * A clockwise turn of the part in the world is a decrease of `phi` in the part's frame.
//!
//! # Example
//!
//! ```
//! use suregrasp_oracle::{simulate_push, PushResult};
//! let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
//! // Pushed straight with the plane 10 degrees off edge 0: the square settles back onto edge 0.
//! match simulate_push(&square, [0.5, 0.5], 0.25, 10.0, 90.0) {
//!     PushResult::Settled { edge, final_phi, rotation_deg, .. } => {
//!         assert_eq!(edge, 0);
//!         assert!(final_phi.abs() < 1e-9 || (final_phi - 360.0).abs() < 1e-9);
//!         assert!((rotation_deg + 10.0).abs() < 1e-9); // turned 10 degrees clockwise
//!     }
//!     other => panic!("{other:?}"),
//! }
//! ```

pub mod feet;
pub mod squeeze;

/// Rotation step, degrees.
pub const STEP_DEG: f64 = 0.05;
/// Total rotation (degrees) after which the part is declared to roll forever. Every edge is
/// reached within less than 360 degrees of monotone rotation, so a part that has turned this
/// far has passed every edge without settling.
pub const ROLL_LIMIT_DEG: f64 = 400.0;
/// An edge within this angle (degrees) of the plane counts as flat on it.
pub const FLUSH_TOL_DEG: f64 = 1e-9;
/// A ray whose direction is within this sine of the direction to the COF points at it: a tie.
pub const TIE_SIN: f64 = 1e-12;

/// The outcome of one push.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum PushResult {
    /// The part ended with an edge flat and stable on the plane.
    Settled {
        /// 0-based edge index in the given vertex order (edge `k` runs from vertex `k` to
        /// `k + 1`).
        edge: usize,
        /// The plane orientation phi at the end, degrees in `[0, 360)`: the edge's `xi`.
        final_phi: f64,
        /// Signed rotation of the part in the world, degrees, counter-clockwise positive; equal
        /// to the (unwrapped) change of phi.
        rotation_deg: f64,
        /// Simulation steps taken.
        steps: usize,
    },
    /// No edge ever became stable: the part turned by more than [`ROLL_LIMIT_DEG`].
    Rolls {
        /// Signed rotation when the simulation stopped (counter-clockwise positive).
        rotation_deg: f64,
    },
    /// A tie: a ray points exactly at the COF (within [`TIE_SIN`]) and the other two rays
    /// disagree, so the vote is undecided; or an edge on the plane would turn about either end
    /// (a divergent edge).
    Ambiguous,
}

/// Sense of a turn.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Sense {
    Clockwise,
    CounterClockwise,
}

impl Sense {
    /// +1 for counter-clockwise, -1 for clockwise (the sign of the angle in the world).
    fn sign(self) -> f64 {
        match self {
            Sense::Clockwise => -1.0,
            Sense::CounterClockwise => 1.0,
        }
    }
}

pub(crate) fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

pub(crate) fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

pub(crate) fn norm(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}

/// `v` turned counter-clockwise by `deg` degrees.
pub(crate) fn rot(v: [f64; 2], deg: f64) -> [f64; 2] {
    let (s, c) = deg.to_radians().sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// Counter-clockwise angle of `v` from +x, degrees.
pub(crate) fn heading(v: [f64; 2]) -> f64 {
    v[1].atan2(v[0]).to_degrees()
}

pub(crate) fn norm360(a: f64) -> f64 {
    let r = a.rem_euclid(360.0);
    if r >= 360.0 {
        0.0
    } else {
        r + 0.0
    }
}

/// The part as a rigid body in the world: `world(p) = pos + R(theta) p`, with the world
/// positions of its vertices and COF kept up to date.
struct Body {
    local: Vec<[f64; 2]>,
    local_cof: [f64; 2],
    /// Orientation, degrees, counter-clockwise.
    theta: f64,
    pos: [f64; 2],
    world: Vec<[f64; 2]>,
    cof: [f64; 2],
}

impl Body {
    fn new(local: Vec<[f64; 2]>, local_cof: [f64; 2], theta: f64) -> Body {
        let n = local.len();
        let mut b = Body {
            local,
            local_cof,
            theta,
            pos: [0.0, 0.0],
            world: vec![[0.0, 0.0]; n],
            cof: [0.0, 0.0],
        };
        b.place();
        b
    }
    /// Recompute the world positions from the pose.
    fn place(&mut self) {
        let (s, c) = self.theta.to_radians().sin_cos();
        let at = |p: [f64; 2]| {
            [
                self.pos[0] + c * p[0] - s * p[1],
                self.pos[1] + s * p[0] + c * p[1],
            ]
        };
        let world: Vec<[f64; 2]> = self.local.iter().map(|&p| at(p)).collect();
        self.cof = at(self.local_cof);
        self.world = world;
    }
    fn vertex(&self, i: usize) -> [f64; 2] {
        self.world[i % self.world.len()]
    }
    /// Turn the body about the world point `pivot` by `deg` (counter-clockwise positive).
    fn turn_about(&mut self, pivot: [f64; 2], deg: f64) {
        let r = rot(sub(self.pos, pivot), deg);
        self.pos = [pivot[0] + r[0], pivot[1] + r[1]];
        self.theta += deg;
        self.place();
    }
    /// Translate vertically so that the lowest vertex touches the plane `y = 0`.
    fn touch_plane(&mut self) {
        let low = self
            .world
            .iter()
            .map(|p| p[1])
            .fold(f64::INFINITY, f64::min);
        self.pos[1] -= low;
        self.place();
    }
    /// The vertex lowest in the world (support in `-n`), ties to the lower index.
    fn lowest(&self) -> usize {
        let mut best = 0;
        for (i, p) in self.world.iter().enumerate() {
            if p[1] < self.world[best][1] {
                best = i;
            }
        }
        best
    }
}

/// The vote of one ray from contact `p`: `None` on a tie (the ray points at the COF).
fn vote(ray: [f64; 2], p: [f64; 2], cof: [f64; 2]) -> Option<Sense> {
    let to_cof = sub(cof, p);
    let c = cross(ray, to_cof);
    if c.abs() <= TIE_SIN * norm(ray) * norm(to_cof) {
        None
    } else if c < 0.0 {
        Some(Sense::Clockwise)
    } else {
        Some(Sense::CounterClockwise)
    }
}

/// Mason's rule at contact point `p`: the majority of the three rays' votes. A ray pointing
/// exactly at the COF casts no vote; when the other two agree they still decide, otherwise the
/// sense is undetermined (`None`).
fn mason(rays: &[[f64; 2]; 3], p: [f64; 2], cof: [f64; 2]) -> Option<Sense> {
    let (mut cw, mut ccw) = (0, 0);
    for r in rays {
        match vote(*r, p, cof) {
            Some(Sense::Clockwise) => cw += 1,
            Some(Sense::CounterClockwise) => ccw += 1,
            None => {}
        }
    }
    if cw >= 2 {
        Some(Sense::Clockwise)
    } else if ccw >= 2 {
        Some(Sense::CounterClockwise)
    } else {
        None
    }
}

/// Simulate pushing the part (`vertices` counter-clockwise and convex, COF `cof` strictly
/// inside, finger friction `mu >= 0`) with the plane at orientation `phi_deg` and push direction
/// `delta_deg` in `(0, 180)`. See the crate docs for the conventions.
///
/// # Panics
///
/// If the polygon has fewer than 3 vertices or is not convex and counter-clockwise, if the COF
/// is not strictly inside, if `mu` is negative, or if `delta_deg` is outside `(0, 180)`.
pub fn simulate_push(
    vertices: &[[f64; 2]],
    cof: [f64; 2],
    mu: f64,
    phi_deg: f64,
    delta_deg: f64,
) -> PushResult {
    match run_push(vertices, cof, mu, phi_deg, delta_deg, f64::INFINITY) {
        Pushed::Settled {
            edge,
            final_phi,
            rotation_deg,
            steps,
        } => PushResult::Settled {
            edge,
            final_phi,
            rotation_deg,
            steps,
        },
        Pushed::Rolls { rotation_deg, .. } => PushResult::Rolls { rotation_deg },
        Pushed::Ambiguous => PushResult::Ambiguous,
        Pushed::Turning { .. } => unreachable!("an unlimited push is never cut short"),
    }
}

/// Where a push limited to some amount of rotation stopped (see [`push_for`]).
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Pushed {
    /// The part settled on a stable edge before turning by the limit (as
    /// [`PushResult::Settled`]).
    Settled {
        /// 0-based edge index (edge `k` runs from vertex `k` to `k + 1`).
        edge: usize,
        /// The plane orientation phi at the end, degrees in `[0, 360)`.
        final_phi: f64,
        /// Signed rotation, degrees, counter-clockwise positive.
        rotation_deg: f64,
        /// Simulation steps taken.
        steps: usize,
    },
    /// The part was still turning when it had turned by the limit.
    Turning {
        /// The plane orientation phi reached, degrees in `[0, 360)`.
        phi: f64,
        /// Signed rotation so far (its magnitude is the limit).
        rotation_deg: f64,
    },
    /// The part turned by more than [`ROLL_LIMIT_DEG`] without settling (as
    /// [`PushResult::Rolls`]), before reaching the limit.
    Rolls {
        /// The plane orientation phi where the simulation stopped, degrees in `[0, 360)`.
        phi: f64,
        /// Signed rotation when the simulation stopped.
        rotation_deg: f64,
    },
    /// A tie (as [`PushResult::Ambiguous`]).
    Ambiguous,
}

impl Pushed {
    /// The plane orientation phi where the push stopped (`None` on a tie).
    pub fn phi(&self) -> Option<f64> {
        match *self {
            Pushed::Settled { final_phi, .. } => Some(final_phi),
            Pushed::Turning { phi, .. } | Pushed::Rolls { phi, .. } => Some(phi),
            Pushed::Ambiguous => None,
        }
    }
    /// `true` when the part settled on a stable edge.
    pub fn is_settled(&self) -> bool {
        matches!(self, Pushed::Settled { .. })
    }
}

/// Push as [`simulate_push`] does, but stop once the part has turned by `max_rotation_deg` in
/// total (`f64::INFINITY`: until it settles or rolls). The last step is cut to end exactly at
/// the limit; a limit of 0 returns the start (settled if the part starts flat on a stable
/// edge). Used to model a second plane arriving after an unknown amount of pushing.
///
/// # Panics
///
/// As [`simulate_push`], and if `max_rotation_deg` is negative or NaN.
///
/// # Example
///
/// ```
/// use suregrasp_oracle::{push_for, Pushed};
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// // From 10 degrees off edge 0, pushed straight: after 4 degrees of turning, at phi = 6.
/// let Pushed::Turning { phi, .. } = push_for(&square, [0.5, 0.5], 0.25, 10.0, 90.0, 4.0) else {
///     panic!()
/// };
/// assert!((phi - 6.0).abs() < 1e-9);
/// assert!(push_for(&square, [0.5, 0.5], 0.25, 10.0, 90.0, 11.0).is_settled());
/// ```
pub fn push_for(
    vertices: &[[f64; 2]],
    cof: [f64; 2],
    mu: f64,
    phi_deg: f64,
    delta_deg: f64,
    max_rotation_deg: f64,
) -> Pushed {
    assert!(max_rotation_deg >= 0.0, "the rotation limit must be >= 0");
    run_push(vertices, cof, mu, phi_deg, delta_deg, max_rotation_deg)
}

/// Panics unless `vertices` is a convex counter-clockwise polygon of at least 3 vertices with
/// no collinear vertices.
pub(crate) fn check_polygon(vertices: &[[f64; 2]]) {
    let n = vertices.len();
    assert!(n >= 3, "a polygon needs at least 3 vertices");
    for i in 0..n {
        let (a, b, c) = (vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
        assert!(
            cross(sub(b, a), sub(c, b)) > 0.0,
            "vertices must be convex and counter-clockwise (turn at vertex {})",
            (i + 1) % n
        );
    }
}

/// The push loop, stopped after `limit` degrees of total rotation.
fn run_push(
    vertices: &[[f64; 2]],
    cof: [f64; 2],
    mu: f64,
    phi_deg: f64,
    delta_deg: f64,
    limit: f64,
) -> Pushed {
    let n = vertices.len();
    check_polygon(vertices);
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        assert!(
            cross(sub(b, a), sub(cof, a)) > 0.0,
            "the COF must be strictly inside"
        );
    }
    assert!(mu >= 0.0 && mu.is_finite(), "mu must be finite and >= 0");
    assert!(
        delta_deg > 0.0 && delta_deg < 180.0,
        "delta must lie in (0, 180)"
    );
    let alpha = mu.atan().to_degrees();

    // World: the plane is y = 0 with direction d = +x; the part lies above it (left of d).
    let d = [1.0, 0.0];
    let nrm = rot(d, 90.0);
    let rays = [rot(d, delta_deg), rot(nrm, alpha), rot(nrm, -alpha)];

    // The part's own frame, with its origin at the COF (the physics does not care; rounding
    // does: a small part far from the input's origin keeps its precision).
    let local: Vec<[f64; 2]> = vertices.iter().map(|&v| sub(v, cof)).collect();
    let edge_heading = |k: usize| heading(sub(local[(k + 1) % n], local[k]));
    // The plane's direction in the part's frame is e1's direction turned clockwise by phi; the
    // part's orientation theta must turn that onto the world's d.
    let e1 = sub(local[1], local[0]);
    let mut body = Body::new(local.clone(), [0.0, 0.0], phi_deg - heading(e1));
    body.touch_plane();
    // phi of the current pose: clockwise from e1 to the plane's direction, in the part frame.
    let phi_of = |theta: f64| norm360(theta + heading(e1));

    let mut rotated = 0.0_f64; // signed, counter-clockwise positive
    let mut travelled = 0.0_f64; // total |rotation|
    let mut steps = 0usize;
    // Every step turns by STEP_DEG or reaches the next edge: a bound that only a bug can hit.
    let max_steps = 2 * (ROLL_LIMIT_DEG / STEP_DEG) as usize + 10 * n + 100;
    loop {
        assert!(steps <= max_steps, "the simulation made no progress");
        if travelled > ROLL_LIMIT_DEG {
            return Pushed::Rolls {
                phi: phi_of(body.theta),
                rotation_deg: rotated,
            };
        }
        steps += 1;
        // 1. Contact: the lowest vertex, and an edge through it lying flat on the plane.
        let low = body.lowest();
        // An edge is flat when its direction in the world (the part's orientation plus the
        // edge's direction in the part) is the plane's direction d = +x.
        let flat = |k: usize| {
            let w = (body.theta + edge_heading(k) + 180.0).rem_euclid(360.0) - 180.0;
            w.abs() <= FLUSH_TOL_DEG
        };
        let edge = if flat(low) {
            Some(low)
        } else if flat((low + n - 1) % n) {
            Some((low + n - 1) % n)
        } else {
            None
        };
        let c = body.cof;
        // 2-4. Votes, and the pivot and sense of the turn.
        let (pivot, sense) = match edge {
            None => {
                let p = body.vertex(low);
                match mason(&rays, p, c) {
                    Some(s) => (low, s),
                    None => return Pushed::Ambiguous,
                }
            }
            Some(k) => {
                // End a is on the left (clockwise end of the edge, vertex k), b on the right.
                let (a, b) = (body.vertex(k), body.vertex(k + 1));
                let (Some(sa), Some(sb)) = (mason(&rays, a, c), mason(&rays, b, c)) else {
                    return Pushed::Ambiguous;
                };
                // Turning clockwise about a drives b (to its right) down into the plane;
                // turning counter-clockwise about b drives a (to its left) down.
                let a_blocked = sa == Sense::Clockwise;
                let b_blocked = sb == Sense::CounterClockwise;
                match (a_blocked, b_blocked) {
                    (true, true) => {
                        return Pushed::Settled {
                            edge: k,
                            final_phi: phi_of(body.theta),
                            rotation_deg: rotated,
                            steps,
                        }
                    }
                    (false, true) => (k, sa),
                    (true, false) => ((k + 1) % n, sb),
                    (false, false) => return Pushed::Ambiguous,
                }
            }
        };
        // The second plane arrives: the part has turned as far as it may.
        let remaining = limit - travelled;
        if remaining <= 0.0 {
            return Pushed::Turning {
                phi: phi_of(body.theta),
                rotation_deg: rotated,
            };
        }
        let step = STEP_DEG.min(remaining);
        // 5. Turn about the pivot: by the step, or exactly onto the next vertex.
        let s = sense.sign();
        let p = body.vertex(pivot);
        let mut hit: Option<(usize, f64)> = None;
        for i in (0..n).filter(|&i| i != pivot) {
            let r = sub(body.vertex(i), p);
            // The angle through which the turn brings this vertex down onto the plane: its
            // elevation seen from the pivot, measured from the side that goes down (the right
            // for a clockwise turn). The nearest one is the next to touch.
            let ahead = -s * r[0];
            let angle = r[1].max(0.0).atan2(ahead).to_degrees();
            if hit.is_none_or(|(_, a)| angle < a) {
                hit = Some((i, angle));
            }
        }
        let (next, to_hit) = hit.expect("a polygon has more than one vertex");
        if to_hit <= step + FLUSH_TOL_DEG {
            // Snap: the edge between the pivot and `next` lies exactly flat on the plane, its
            // vector along the plane's direction d = +x.
            body.turn_about(p, s * to_hit);
            let (from, to) = match sense {
                Sense::Clockwise => (pivot, next),
                Sense::CounterClockwise => (next, pivot),
            };
            debug_assert_eq!((from + 1) % n, to);
            let flush = -edge_heading(from);
            body.theta = flush + 360.0 * ((body.theta - flush) / 360.0).round();
            body.place();
            rotated += s * to_hit;
            travelled += to_hit;
        } else {
            body.turn_about(p, s * step);
            rotated += s * step;
            travelled += step;
        }
        body.touch_plane();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];

    fn settled(r: PushResult) -> (usize, f64, f64) {
        match r {
            PushResult::Settled {
                edge,
                final_phi,
                rotation_deg,
                ..
            } => (edge, final_phi, rotation_deg),
            other => panic!("expected to settle, got {other:?}"),
        }
    }

    /// The square's edge-angles: xi_k = 360 - 90 k (edge 0 at 0).
    fn square_xi(k: usize) -> f64 {
        norm360(-90.0 * k as f64)
    }

    #[test]
    fn square_pushed_straight_settles_on_the_nearest_edge() {
        for mu in [0.0, 0.25, 1.0] {
            for k in 0..4 {
                for off in [-44.0, -20.0, -0.5, 0.5, 20.0, 44.0] {
                    let phi = square_xi(k) + off;
                    let (edge, final_phi, rot) =
                        settled(simulate_push(&SQUARE, [0.5, 0.5], mu, phi, 90.0));
                    assert_eq!(edge, k, "mu {mu} phi {phi}");
                    let err = (final_phi - square_xi(k) + 180.0).rem_euclid(360.0) - 180.0;
                    assert!(err.abs() < 1e-9, "final phi {final_phi}");
                    assert!((rot + off).abs() < 1e-9, "rotation {rot} for offset {off}");
                }
            }
        }
    }

    #[test]
    fn starting_flat_on_a_stable_edge_does_not_move() {
        let r = simulate_push(&SQUARE, [0.5, 0.5], 0.3, 0.0, 90.0);
        assert_eq!(
            r,
            PushResult::Settled {
                edge: 0,
                final_phi: 0.0,
                rotation_deg: 0.0,
                steps: 1
            }
        );
    }

    /// Hand check, clockwise. A 4x1 rectangle (edge 0 along the bottom, xi = 0, 270, 180, 90),
    /// COF at its centre (2, 0.5), frictionless finger, pushed straight (delta = 90), plane at
    /// phi = 30. In the part frame d has heading -30 and n heading 60; the support in -n is
    /// vertex 0 at the origin. The COF seen from there has heading atan(0.5 / 2) = 14.04, to the
    /// right of n (which with mu = 0 casts all three votes): clockwise, phi falls to 0, edge 0
    /// lies flat. There the normal has heading 90; from vertex 0 the COF (heading 14.04) is to
    /// its right (clockwise, pressing vertex 1 down), from vertex 1 the COF (heading 165.96) is
    /// to its left (counter-clockwise, pressing vertex 0 down): stable, after -30 degrees.
    #[test]
    fn hand_checked_vertex_push_turns_clockwise() {
        let rect = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
        let (edge, final_phi, rot) = settled(simulate_push(&rect, [2.0, 0.5], 0.0, 30.0, 90.0));
        assert_eq!(edge, 0);
        assert!(final_phi.abs() < 1e-9 || (final_phi - 360.0).abs() < 1e-9);
        assert!((rot + 30.0).abs() < 1e-9, "{rot}");
    }

    /// Hand check, counter-clockwise through an unstable edge. Same rectangle, mu = 0.3
    /// (alpha = 16.70), delta = 60, phi = 70: contact vertex 0, n heading 20, cone rays at
    /// headings 36.70 and 3.30, push ray at 60 - 70 = -10; the COF (heading 14.04) is right of
    /// the first (clockwise) and left of the other two (counter-clockwise): phi grows to 90,
    /// the short edge 3 (vertex 3 = (0, 1) to vertex 0). There n has heading 0, the rays -30,
    /// +-16.70; from vertex 3 the COF has heading -14.04: left of -30 and -16.70, right of
    /// 16.70, so vertex 3 votes counter-clockwise and the part turns about it, lifting vertex
    /// 0. Next flat is edge 2 (vertex 2 = (4, 1) to vertex 3) at phi = 180: n heading -90, rays
    /// -120, -73.30, -106.70; from vertex 2 the COF has heading -165.96 (right of all three:
    /// clockwise, blocked), from vertex 3 heading -14.04 (left of all three: counter-clockwise,
    /// blocked). Stable on edge 2 after +110 degrees.
    #[test]
    fn hand_checked_push_turns_counter_clockwise_through_a_short_edge() {
        let rect = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
        let (edge, final_phi, rot) = settled(simulate_push(&rect, [2.0, 0.5], 0.3, 70.0, 60.0));
        assert_eq!(edge, 2);
        assert!((final_phi - 180.0).abs() < 1e-9);
        assert!((rot - 110.0).abs() < 1e-9, "{rot}");
        // The mirror image of that push (delta -> 180 - delta, phi -> 360 - phi): the same
        // long edge, reached clockwise through the other short edge.
        let (edge, final_phi, rot) = settled(simulate_push(&rect, [2.0, 0.5], 0.3, 290.0, 120.0));
        assert_eq!(edge, 2);
        assert!((final_phi - 180.0).abs() < 1e-9);
        assert!((rot + 110.0).abs() < 1e-9, "{rot}");
    }

    /// A push cut short: the counter-clockwise hand check above (phi 70 -> 180 through edge 3
    /// at 90) stopped after 50 degrees is at phi 120, past the unstable short edge; with no
    /// limit it is the unlimited push; and a limit of 0 is the start.
    #[test]
    fn push_for_stops_after_the_given_rotation() {
        let rect = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
        match push_for(&rect, [2.0, 0.5], 0.3, 70.0, 60.0, 50.0) {
            Pushed::Turning { phi, rotation_deg } => {
                assert!((phi - 120.0).abs() < 1e-9, "{phi}");
                assert!((rotation_deg - 50.0).abs() < 1e-9, "{rotation_deg}");
            }
            other => panic!("{other:?}"),
        }
        let r = push_for(&rect, [2.0, 0.5], 0.3, 70.0, 60.0, 20.0);
        assert!((r.phi().unwrap() - 90.0).abs() < 1e-9, "{r:?}");
        let r = push_for(&rect, [2.0, 0.5], 0.3, 70.0, 60.0, f64::INFINITY);
        assert!(
            r.is_settled() && (r.phi().unwrap() - 180.0).abs() < 1e-9,
            "{r:?}"
        );
        let r = push_for(&rect, [2.0, 0.5], 0.3, 70.0, 60.0, 0.0);
        assert_eq!(
            r,
            Pushed::Turning {
                phi: 70.0,
                rotation_deg: 0.0
            }
        );
        // A part that rolls forever reports where it was when the oracle gave up.
        let oct = regular(8);
        match push_for(&oct, [0.0, 0.0], 1.0, 5.0, 10.0, f64::INFINITY) {
            Pushed::Rolls { phi, rotation_deg } => {
                assert!(rotation_deg > ROLL_LIMIT_DEG);
                assert!((0.0..360.0).contains(&phi));
            }
            other => panic!("{other:?}"),
        }
    }

    fn regular(n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let t = (i as f64 * 360.0 / n as f64).to_radians();
                [t.cos(), t.sin()]
            })
            .collect()
    }

    #[test]
    fn octagon_with_mu_one_rolls_at_steep_pushes_and_settles_at_straight_ones() {
        let oct = regular(8);
        for delta in [10.0, 30.0, 60.0, 120.0, 150.0, 170.0] {
            for phi in [5.0, 100.0, 222.0] {
                match simulate_push(&oct, [0.0, 0.0], 1.0, phi, delta) {
                    PushResult::Rolls { rotation_deg } => {
                        assert!(rotation_deg.abs() > ROLL_LIMIT_DEG);
                        // Pushed towards +d (delta < 90), below the COF: counter-clockwise.
                        assert_eq!(rotation_deg > 0.0, delta < 90.0, "delta {delta}");
                    }
                    other => panic!("delta {delta} phi {phi}: {other:?}"),
                }
            }
        }
        for delta in [70.0, 90.0, 110.0] {
            let (edge, _, rot) = settled(simulate_push(&oct, [0.0, 0.0], 1.0, 50.0, delta));
            assert!(rot.abs() < 45.0);
            assert!(edge == 6 || edge == 7, "{edge}");
        }
    }

    #[test]
    fn a_ray_through_the_cof_is_a_tie() {
        // Square, central COF, plane at 45 degrees: the normal from the corner hits the COF.
        assert_eq!(
            simulate_push(&SQUARE, [0.5, 0.5], 0.2, 45.0, 90.0),
            PushResult::Ambiguous
        );
    }

    #[test]
    fn the_first_edge_need_not_be_the_longest() {
        // The rectangle starting at its short edge: phi is measured from that edge.
        let rect = [[4.0, 0.0], [4.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
        let (edge, final_phi, _) = settled(simulate_push(&rect, [2.0, 0.5], 0.0, 120.0, 90.0));
        // The bottom edge (edge 3 here) is 90 degrees clockwise of edge 0, so phi = 120 from
        // edge 0 is phi = 30 from it, and the push settles on it (see the clockwise hand check).
        assert_eq!(edge, 3);
        assert!((final_phi - 90.0).abs() < 1e-9);
    }
}

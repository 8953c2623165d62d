//! An exact quasi-static push of a part standing on point feet, to check the worst-case
//! pushing distance (the reference note, section 1) against: the part's motion at every
//! instant is computed from the feet's Coulomb friction alone, with no centre of rotation
//! assumed, by the principle of minimum dissipation (Mason's: among the motions the contact
//! allows, the part takes the one that dissipates least against the table):
//!
//! * **sticking** at the contact: the contact point moves with the finger, the part turns
//!   about it at the rate `omega` that minimises `D(omega) = sum w_i |v_i|` (convex); valid when
//!   the force the finger must then apply, `sum w_i v_i / |v_i|`, lies in its friction cone;
//! * otherwise **sliding**, the finger's force on a cone edge `u`: the part's twist minimises
//!   `D` subject to `u . v_P = 1` (`v_P` the contact point's velocity; its optimality condition
//!   is that the feet's friction wrench is a force along `u` through the contact), scaled so
//!   that the contact keeps up with the finger, on the edge whose slip has the right sign.
//!
//! The two-dimensional minimisations are nested golden-section searches (`D` is convex), the
//! integration steps the part's rotation by at most [`STEP_DEG`] and keeps the contact vertex
//! exactly on the finger's face. Table friction cancels (it scales `D`). Nothing here is
//! shared with the analysis; frames are the [`crate`]'s: the finger's face the line `y = s
//! sin(delta)` moving along `(cos delta, sin delta)`, the part above it, `phi` the heading of
//! the part's first edge (`V1 -> V2`).

/// Largest rotation per step, degrees.
pub const STEP_DEG: f64 = 0.05;

/// The result of one push.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeetPush {
    /// The finger's travel along its motion direction from contact until the part's first
    /// edge's heading reached the target (settled), in the part's units.
    pub travel: f64,
    /// Steps taken that stuck at the contact.
    pub sticking_steps: usize,
    /// Steps that slid.
    pub sliding_steps: usize,
}

fn rot(p: [f64; 2], a: f64) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * p[0] - s * p[1], s * p[0] + c * p[1]]
}

/// Golden-section minimum of a convex `f` on `[a, b]`.
fn golden(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, iters: usize) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..iters {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}

/// Push the part (`vertices` counter-clockwise, `cof` its centre of friction, both in its own
/// frame) standing on `feet` (`(place, weight)`, weights summing to 1, their weighted centre at
/// the COF) with a finger of friction `mu` moving along `delta` (degrees), from the part's first
/// edge at heading `phi0` (degrees) in the finger's frame until it reaches `phi_end` (the
/// edge-flat orientation the push settles at). `Err` if the part turns the other way or does
/// not get there within `limit` of travel.
// (Each argument is one quantity of the push as the note names it; a struct would only rename
// them.)
#[allow(clippy::too_many_arguments)]
pub fn push_until(
    vertices: &[[f64; 2]],
    cof: [f64; 2],
    feet: &[([f64; 2], f64)],
    mu: f64,
    delta: f64,
    phi0: f64,
    phi_end: f64,
    limit: f64,
) -> Result<FeetPush, String> {
    let e1 = [
        vertices[1][0] - vertices[0][0],
        vertices[1][1] - vertices[0][1],
    ];
    let h1 = e1[1].atan2(e1[0]);
    let dr = delta.to_radians();
    let vf = [dr.cos(), dr.sin()];
    // The part's pose: yaw (its frame to the finger frame) and the COF's place; vertices and
    // feet relative to the COF.
    let rel = |p: [f64; 2]| [p[0] - cof[0], p[1] - cof[1]];
    let verts: Vec<[f64; 2]> = vertices.iter().map(|&p| rel(p)).collect();
    let feet: Vec<([f64; 2], f64)> = feet.iter().map(|&(p, w)| (rel(p), w)).collect();
    let mut yaw = phi0.to_radians() - h1;
    let target = phi_end.to_radians() - h1;
    let dir = (target - yaw).signum();
    let mut c = [0.0, 0.0];
    let mut face = 0.0; // the face line's y
    let mut travel = 0.0;
    let (mut stick, mut slide) = (0, 0);
    // Put the lowest vertex on the face.
    let lowest = |yaw: f64, c: [f64; 2]| {
        verts
            .iter()
            .map(|&p| {
                let q = rot(p, yaw);
                [q[0] + c[0], q[1] + c[1]]
            })
            .fold([0.0, f64::INFINITY], |b, q| if q[1] < b[1] { q } else { b })
    };
    c[1] -= lowest(yaw, c)[1] - face;
    let scale = verts.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max);
    while (target - yaw) * dir > 1e-12 {
        if travel > limit {
            return Err(format!("not settled within {limit} of travel"));
        }
        let p = lowest(yaw, c);
        let feet_w: Vec<([f64; 2], f64)> = feet
            .iter()
            .map(|&(f, w)| {
                let q = rot(f, yaw);
                ([q[0] + c[0], q[1] + c[1]], w)
            })
            .collect();
        // Velocity of a foot at r for contact-point velocity vp and rate w: vp + w z x (r - p).
        let vel = |vp: [f64; 2], w: f64, r: [f64; 2]| {
            [vp[0] - w * (r[1] - p[1]), vp[1] + w * (r[0] - p[0])]
        };
        let diss = |vp: [f64; 2], w: f64| {
            feet_w
                .iter()
                .map(|&(r, wt)| {
                    let v = vel(vp, w, r);
                    wt * v[0].hypot(v[1])
                })
                .sum::<f64>()
        };
        let wmax = 50.0 / scale;
        // Sticking: the contact moves with the finger.
        let w_st = golden(&|w| diss(vf, w), -wmax, wmax, 64);
        let force = feet_w.iter().fold([0.0, 0.0], |a, &(r, wt)| {
            let v = vel(vf, w_st, r);
            let l = v[0].hypot(v[1]).max(1e-300);
            [a[0] + wt * v[0] / l, a[1] + wt * v[1] / l]
        });
        let (vp, w) = if force[1] > 0.0 && force[0].abs() <= mu * force[1] * (1.0 + 1e-9) {
            stick += 1;
            (vf, w_st)
        } else {
            slide += 1;
            // Sliding on a cone edge: u = n + sigma mu t normalised; vp = u + beta u_perp.
            let mut best = None;
            for sigma in [1.0, -1.0] {
                let l = (1.0 + mu * mu).sqrt();
                let u = [sigma * mu / l, 1.0 / l];
                let up = [-u[1], u[0]];
                let inner = |w: f64| {
                    let b = golden(
                        &|b| diss([u[0] + b * up[0], u[1] + b * up[1]], w),
                        -50.0,
                        50.0,
                        44,
                    );
                    (b, diss([u[0] + b * up[0], u[1] + b * up[1]], w))
                };
                let w = golden(&|w| inner(w).1, -wmax, wmax, 44);
                let b = inner(w).0;
                let vp = [u[0] + b * up[0], u[1] + b * up[1]];
                // Scale so the contact keeps up with the finger: vp.n = sin(delta).
                let k = vf[1] / vp[1];
                let (vp, w) = ([vp[0] * k, vp[1] * k], w * k);
                // The part slides against friction's sense: friction on it is sigma mu along t,
                // so its slip relative to the finger is -sigma.
                let slip = vp[0] - vf[0];
                if k > 0.0 && slip * sigma <= 1e-9 {
                    best = Some((vp, w));
                }
            }
            best.ok_or("no consistent sliding mode")?
        };
        if w * dir <= 0.0 {
            return Err(format!("the part turns the wrong way (rate {w})"));
        }
        // Step: at most STEP_DEG of rotation, and not past the target.
        let dyaw = (STEP_DEG.to_radians()).min((target - yaw) * dir);
        let ds = dyaw / w.abs();
        // The COF moves with the twist: v_c = vp + w z x (c - p).
        let vc = vel(vp, w, c);
        c = [c[0] + vc[0] * ds, c[1] + vc[1] * ds];
        yaw += w * ds;
        face += vf[1] * ds;
        travel += ds;
        // Back onto the face exactly (the step's second-order error).
        let low = lowest(yaw, c);
        c[1] -= low[1] - face;
    }
    Ok(FeetPush {
        travel,
        sticking_steps: stick,
        sliding_steps: slide,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_centred_square_pushed_straight_turns_flat_on_one_foot_layout_as_on_another() {
        let sq = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        let c = [5.0, 5.0];
        // Uniform-ish support (a ring of feet) against two feet along the normal.
        let ring: Vec<([f64; 2], f64)> = (0..8)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 8.0;
                ([5.0 + 3.0 * a.cos(), 5.0 + 3.0 * a.sin()], 1.0 / 8.0)
            })
            .collect();
        let r = push_until(&sq, c, &ring, 0.0, 90.0, 20.0, 0.0, 1e3).unwrap();
        assert!(r.travel > 0.0 && r.travel < 1e3);
        // Frictionless: every step slides.
        assert_eq!(r.sticking_steps, 0);
        let two = [([5.0, 9.5], 0.5), ([5.0, 0.5], 0.5)];
        let r2 = push_until(&sq, c, &two, 0.0, 90.0, 20.0, 0.0, 1e3).unwrap();
        assert!(r2.travel > r.travel, "{} {}", r2.travel, r.travel);
    }
}

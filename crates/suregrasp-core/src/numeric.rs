//! Numeric robustness, decided once for the whole crate.
//!
//! Every sign decision about points (which side of a line, collinearity) goes through
//! [`orient`], which uses Shewchuk's adaptive exact predicate (`robust::orient2d`), so it is
//! never wrong for the given floating-point inputs. Angles are in **degrees** everywhere, as in
//! the paper, and normalised only through [`norm360`] and [`cw_angle`].
//!
//! Constructed quantities (edge angles, decision lines, the deltas where lines cross) are
//! floating-point numbers; where two of them must be compared and may be equal in exact
//! arithmetic, the comparison uses one of the named tolerances below, never a literal.
//!
//! # Tolerances
//!
//! | name | value | used for |
//! |---|---|---|
//! | [`COLLINEAR_SIN_TOL`] | 1e-12 | a hull vertex whose turn has `sin < tol` is collinear and dropped |
//! | [`DUPLICATE_REL_TOL`] | 1e-12 | two input points closer than `tol * diameter` are one point |
//! | [`BOUNDARY_REL_TOL`] | 1e-9 | a COF closer than `tol * diameter` to an edge line is *on* the boundary |
//! | [`LENGTH_TIE_REL_TOL`] | 1e-9 | edge lengths this close (relative) tie for the choice of `e1` |
//! | [`ANGLE_TOL_DEG`] | 1e-9 degrees | decision deltas closer than this are one event; a query closer than this to a boundary is *on* it |
//!
//! The angle tolerance is far below anything physical (a 10 cm part turned by 1e-9 degrees moves
//! by 2 picometres) and far above the rounding error of the constructions (about 1e-13 degrees),
//! so it merges exactly-coincident events (the ties of ordinary inputs, such as
//! `atan(1/2) + atan(1/4) = atan(6/7)`) without merging distinct ones.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::numeric::{cw_angle, norm360};
//! assert_eq!(norm360(-90.0), 270.0);
//! // Clockwise from +x to -y is 90 degrees.
//! assert!((cw_angle([1.0, 0.0], [0.0, -1.0]) - 90.0).abs() < 1e-12);
//! ```

/// A hull vertex whose turn angle has `|sin| < COLLINEAR_SIN_TOL` lies on a straight edge and is
/// dropped (it would make an edge-flat line indistinguishable from its neighbour).
pub const COLLINEAR_SIN_TOL: f64 = 1e-12;
/// Two input points closer than `DUPLICATE_REL_TOL * diameter` are the same point.
pub const DUPLICATE_REL_TOL: f64 = 1e-12;
/// A COF closer than `BOUNDARY_REL_TOL * diameter` to an edge's line counts as on the boundary.
pub const BOUNDARY_REL_TOL: f64 = 1e-9;
/// Edge lengths within this relative difference are equal when choosing the longest edge `e1`
/// (ties go to the lowest input index).
pub const LENGTH_TIE_REL_TOL: f64 = 1e-9;
/// Angles (degrees) closer than this are the same angle: coincident decision events are merged,
/// and a query point this close to a region boundary is on the boundary.
pub const ANGLE_TOL_DEG: f64 = 1e-9;

/// Two outlines are the same up to a rotation when every vertex lands within
/// `SYMMETRY_REL_TOL * scale` of its image ([`crate::symmetry`]); the shipped regular parts
/// are given to 15 digits, far inside it.
pub const SYMMETRY_REL_TOL: f64 = 1e-9;

/// An angle (degrees) as printed with `decimals` decimals, in `[0, 360)`: rounded first, then
/// wrapped, so 359.9999 prints as 0.00 and never as 360.00.
///
/// ```
/// use suregrasp_core::numeric::printed_angle;
/// assert_eq!(format!("{:.2}", printed_angle(359.9999, 2)), "0.00");
/// assert_eq!(format!("{:.2}", printed_angle(-0.001, 2)), "0.00");
/// assert_eq!(format!("{:.2}", printed_angle(12.345, 2)), "12.35");
/// ```
pub fn printed_angle(a: f64, decimals: i32) -> f64 {
    let f = 10f64.powi(decimals);
    norm360((a * f).round() / f)
}

/// Sign of a turn, from the exact orientation predicate.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// `c` is to the left of the directed line `a -> b`.
    CounterClockwise,
    /// `c` is to the right of the directed line `a -> b`.
    Clockwise,
    /// `a`, `b`, `c` are exactly collinear.
    Collinear,
}

/// Exact orientation of `c` relative to the directed line `a -> b` (Shewchuk's predicate).
pub fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Orientation {
    let d = robust::orient2d(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
    );
    if d > 0.0 {
        Orientation::CounterClockwise
    } else if d < 0.0 {
        Orientation::Clockwise
    } else {
        Orientation::Collinear
    }
}

/// Twice the signed area of triangle `a b c` (positive when counter-clockwise). Not exact; use
/// [`orient`] for signs.
pub fn cross3(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Normalise an angle in degrees to `[0, 360)`.
pub fn norm360(a: f64) -> f64 {
    let r = a.rem_euclid(360.0);
    // rem_euclid can return 360.0 for tiny negative inputs.
    if r >= 360.0 {
        0.0
    } else {
        r + 0.0 // turns -0.0 into 0.0
    }
}

/// Normalise an angle in degrees to `(-180, 180]`.
pub fn norm180(a: f64) -> f64 {
    let r = norm360(a);
    if r > 180.0 {
        r - 360.0
    } else {
        r
    }
}

/// Direction of a vector as a counter-clockwise angle from +x, in degrees.
pub fn heading(v: [f64; 2]) -> f64 {
    v[1].atan2(v[0]).to_degrees()
}

/// Angle measured **clockwise** from vector `from` to vector `to`, in `[0, 360)` degrees: the
/// paper's convention for xi, phi and beta (Figures 6, 7, 15).
pub fn cw_angle(from: [f64; 2], to: [f64; 2]) -> f64 {
    // atan2 of (cross, dot) is accurate for all angles, unlike acos of a dot product.
    let cross = from[0] * to[1] - from[1] * to[0];
    let dot = from[0] * to[0] + from[1] * to[1];
    norm360(-cross.atan2(dot).to_degrees())
}

/// Friction angle alpha = atan(mu), in degrees (Figure 4).
pub fn friction_angle(mu: f64) -> f64 {
    mu.atan().to_degrees()
}

/// The friction angles (degrees) of an interval of friction coefficients: the coefficient is
/// unknown, anywhere in the interval, but fixed during a motion (Section VI). `lo == hi` for
/// one known coefficient.
#[derive(Copy, Clone, Debug, PartialEq, serde::Serialize)]
pub struct FrictionAngles {
    /// The lowest friction angle.
    pub lo: f64,
    /// The highest.
    pub hi: f64,
}

impl FrictionAngles {
    /// One known friction angle.
    pub fn fixed(alpha: f64) -> FrictionAngles {
        FrictionAngles {
            lo: alpha,
            hi: alpha,
        }
    }
    /// The angles of the coefficients `[mu_min, mu_max]`.
    pub fn of_mu(mu_min: f64, mu_max: f64) -> FrictionAngles {
        FrictionAngles {
            lo: friction_angle(mu_min),
            hi: friction_angle(mu_max),
        }
    }
    /// `true` for one friction value.
    pub fn is_fixed(self) -> bool {
        self.lo == self.hi
    }
}

/// The unit vector at clockwise angle `theta` (degrees) from `base` (any non-zero vector).
pub fn rotate_cw(base: [f64; 2], theta: f64) -> [f64; 2] {
    let (s, c) = (-theta.to_radians()).sin_cos();
    let l = (base[0] * base[0] + base[1] * base[1]).sqrt();
    let (x, y) = (base[0] / l, base[1] / l);
    [c * x - s * y, s * x + c * y]
}

/// `true` when two angles (degrees) are the same within [`ANGLE_TOL_DEG`].
pub fn same_angle(a: f64, b: f64) -> bool {
    (a - b).abs() <= ANGLE_TOL_DEG
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cw_angle_quadrants() {
        assert!((cw_angle([1.0, 0.0], [0.0, 1.0]) - 270.0).abs() < 1e-12);
        assert!((cw_angle([1.0, 0.0], [-1.0, 0.0]) - 180.0).abs() < 1e-12);
        assert_eq!(cw_angle([1.0, 0.0], [2.0, 0.0]), 0.0);
    }

    #[test]
    fn rotate_cw_inverts_cw_angle() {
        for t in [0.0, 10.0, 90.0, 200.0, 359.0] {
            let v = rotate_cw([3.0, 4.0], t);
            assert!((norm180(cw_angle([3.0, 4.0], v) - t)).abs() < 1e-9);
        }
    }

    #[test]
    fn norm_ranges() {
        assert_eq!(norm360(360.0), 0.0);
        assert_eq!(norm360(-1e-20), 0.0);
        assert_eq!(norm180(190.0), -170.0);
        assert_eq!(norm180(180.0), 180.0);
    }

    #[test]
    fn orient_is_exact_on_near_collinear_points() {
        // A classic case where the naive cross product has the wrong sign or zero.
        let a = [0.5, 0.5];
        let b = [12.0, 12.0];
        let c = [24.0, 24.0];
        assert_eq!(orient(a, b, c), Orientation::Collinear);
        let c2 = [24.0, 24.000000000000004];
        assert_eq!(orient(a, b, c2), Orientation::CounterClockwise);
    }
}

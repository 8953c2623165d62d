//! What a plan needs beyond the part to become a motion a robot can run: the gripper, where the
//! part lies on the table and how well that is known, and the obstacles around it (issue 11;
//! the derivations are the reference note "From a move (delta, phi) to a motion a robot can
//! run", cited below as *the note*).
//!
//! Lengths are in the part file's units throughout; [`Body::unit_m`] says how many metres one
//! unit is (the physics check runs at that size). Angles are degrees. The table frame is the
//! robot's: x, y on the table, angles counter-clockwise from +x.
//!
//! * [`Gripper`]: a parallel-jaw gripper, its largest opening, its fingers' length (along the
//!   plane) and thickness, how its fingers close ([`Closing`]) and the robot's positioning
//!   error `m` (a bound on how far the fingers can be from where they are sent, anywhere along
//!   the motion; the note's `m`).
//! * [`Placement`]: the part's nominal pose (its file frame in the table frame) and the
//!   uncertainty of its COF's position ([`XyUncertainty`]: a disk or a box). Its orientation
//!   bound is the analysis's `U_ori` ([`crate::uncertainty::Uncertainty::ori`]); orientation
//!   errors turn the part about its COF.
//! * [`Obstacle`]s: simple polygons in the table frame that neither the fingers nor the part
//!   may touch (Section VII, "avoiding nearby obstacles").
//! * [`Body`]: the part's size in metres, its height and mass (for the physics check only).
//!
//! [`Setup::validate`] names the field at fault, as the setup file spells it.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::setup::{Body, Closing, Gripper, Placement, Setup, XyUncertainty};
//! let setup = Setup {
//!     gripper: Gripper {
//!         max_opening: 30.0,
//!         finger_length: 40.0,
//!         finger_thickness: 1.0,
//!         closing: Closing::Both { speed_ratio: 1.0 },
//!         positioning_error: 0.5,
//!     },
//!     placement: Placement { x: 100.0, y: 50.0, theta: 30.0, xy: XyUncertainty::Disk { radius: 2.0 } },
//!     obstacles: vec![],
//!     body: Body { unit_m: 0.01, height: 2.0, mass_kg: 0.06 },
//! };
//! setup.validate().unwrap();
//! assert_eq!(Closing::Fixed { finger: 2 }.share1(), 1.0); // finger #1 does all the closing
//! let bad = Setup { gripper: Gripper { finger_length: -1.0, ..setup.gripper.clone() }, ..setup };
//! assert_eq!(bad.validate().unwrap_err().field, "gripper.finger_length");
//! ```

use geo::Validation;
use serde::Serialize;

/// How the two fingers close relative to the gripper's body.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Closing {
    /// Both fingers move; finger #2 (plane #2) at `speed_ratio` times finger #1's speed.
    Both {
        /// Speed of finger #2 over finger #1's, > 0 (1: symmetric).
        speed_ratio: f64,
    },
    /// One finger (1 or 2) is fixed to the body; the other does all the closing.
    Fixed {
        /// The finger that stays, 1 or 2.
        finger: u8,
    },
}

impl Closing {
    /// The share `k` of the closing done by finger #1 relative to the body (0 to 1): finger #1's
    /// face is `k w` below the body's closing point and finger #2's `(1 - k) w` above, at
    /// opening `w`.
    pub fn share1(&self) -> f64 {
        match *self {
            Closing::Both { speed_ratio } => 1.0 / (1.0 + speed_ratio),
            Closing::Fixed { finger: 1 } => 0.0,
            Closing::Fixed { .. } => 1.0,
        }
    }
}

/// A parallel-jaw gripper.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Gripper {
    /// Largest distance between the two finger faces.
    pub max_opening: f64,
    /// Length of each finger's face along the plane.
    pub finger_length: f64,
    /// Thickness of each finger across the plane (behind its face).
    pub finger_thickness: f64,
    /// How the fingers close.
    pub closing: Closing,
    /// The robot's positioning error `m`: the fingers are within this distance of where they
    /// are sent, along the whole motion.
    pub positioning_error: f64,
}

/// Where the part's COF may be, around its nominal place, in the table frame.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum XyUncertainty {
    /// Anywhere within `radius`.
    Disk {
        /// Radius, >= 0.
        radius: f64,
    },
    /// Anywhere in a box with these half sizes along its axes, its x axis at `angle` degrees
    /// from the table's.
    Box {
        /// Half sizes, >= 0.
        half: [f64; 2],
        /// Orientation of the box's first axis, degrees counter-clockwise from the table's x.
        angle: f64,
    },
}

impl XyUncertainty {
    /// Half the width of the set along the unit vector `u` (table frame): how far the COF can be
    /// from its nominal place along `u`, either way (the note's `rho_n`, `rho_t`).
    pub fn half_width(&self, u: [f64; 2]) -> f64 {
        match *self {
            XyUncertainty::Disk { radius } => radius,
            XyUncertainty::Box { half, angle } => {
                let (s, c) = angle.to_radians().sin_cos();
                half[0] * (u[0] * c + u[1] * s).abs() + half[1] * (-u[0] * s + u[1] * c).abs()
            }
        }
    }

    /// The outline of the set around `centre`, counter-clockwise: a box exactly, a disk as the
    /// 64-gon circumscribing its circle (so it holds the disk; its corners reach 0.12 % beyond).
    pub fn outline(&self, centre: [f64; 2]) -> Vec<[f64; 2]> {
        match *self {
            XyUncertainty::Disk { radius } => {
                let r = radius / (std::f64::consts::PI / 64.0).cos();
                (0..64)
                    .map(|i| {
                        let a = (i as f64 + 0.5) * std::f64::consts::TAU / 64.0;
                        [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
                    })
                    .collect()
            }
            XyUncertainty::Box { half, angle } => {
                let (s, c) = angle.to_radians().sin_cos();
                [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
                    .iter()
                    .map(|q| {
                        let (x, y) = (q[0] * half[0], q[1] * half[1]);
                        [centre[0] + c * x - s * y, centre[1] + s * x + c * y]
                    })
                    .collect()
            }
        }
    }
}

/// The part's nominal pose on the table and its position uncertainty.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Placement {
    /// Where the part file's origin is, table frame.
    pub x: f64,
    /// ... its y.
    pub y: f64,
    /// The part file's x axis, degrees counter-clockwise from the table's.
    pub theta: f64,
    /// Where its COF may be around the nominal place.
    pub xy: XyUncertainty,
}

impl Placement {
    /// A point of the part file's frame in the table frame, at the nominal pose.
    pub fn to_table(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.theta.to_radians().sin_cos();
        [self.x + c * p[0] - s * p[1], self.y + s * p[0] + c * p[1]]
    }
}

/// An obstacle: a simple polygon (either winding) in the table frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Obstacle {
    /// A name for messages and drawings (`obstacles[k]` when none).
    pub name: String,
    /// Its vertices.
    pub vertices: Vec<[f64; 2]>,
}

/// The part as a body, for the physics check.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Body {
    /// Metres per unit of the part file.
    pub unit_m: f64,
    /// Height of the part (a prism), in units.
    pub height: f64,
    /// Mass, kg.
    pub mass_kg: f64,
}

/// Everything a motion needs beyond the part and the analysis's spec.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Setup {
    /// The gripper.
    pub gripper: Gripper,
    /// Where the part is.
    pub placement: Placement,
    /// What must not be touched.
    pub obstacles: Vec<Obstacle>,
    /// The part's size, height and mass.
    pub body: Body,
}

/// Why a setup was rejected: the field (as the setup file names it) and the problem.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct SetupError {
    /// E.g. `gripper.finger_length`, `obstacles[2].vertices`.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

fn err(field: impl Into<String>, message: impl Into<String>) -> Result<(), SetupError> {
    Err(SetupError {
        field: field.into(),
        message: message.into(),
    })
}

/// `v` finite and > 0 (or >= 0 with `zero_ok`).
fn check_len(field: &str, v: f64, zero_ok: bool) -> Result<(), SetupError> {
    let ok = v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0));
    if ok {
        Ok(())
    } else if zero_ok {
        err(field, format!("expected a finite number >= 0, got {v}"))
    } else {
        err(field, format!("expected a finite number > 0, got {v}"))
    }
}

impl Setup {
    /// Check every value on its own: lengths positive and finite, the closing meaningful, each
    /// obstacle a simple polygon with area. (Whether the gripper fits the part is a property
    /// of each motion, not an error.)
    pub fn validate(&self) -> Result<(), SetupError> {
        let g = &self.gripper;
        check_len("gripper.max_opening", g.max_opening, false)?;
        check_len("gripper.finger_length", g.finger_length, false)?;
        check_len("gripper.finger_thickness", g.finger_thickness, false)?;
        check_len("gripper.positioning_error", g.positioning_error, true)?;
        match g.closing {
            Closing::Both { speed_ratio } => check_len("gripper.closing.both", speed_ratio, false)?,
            Closing::Fixed { finger } if finger != 1 && finger != 2 => {
                return err(
                    "gripper.closing.fixed",
                    format!("the fixed finger is 1 or 2, got {finger}"),
                )
            }
            Closing::Fixed { .. } => {}
        }
        let p = &self.placement;
        for (f, v) in [("part.x", p.x), ("part.y", p.y), ("part.theta", p.theta)] {
            if !v.is_finite() {
                return err(f, format!("expected a finite number, got {v}"));
            }
        }
        match p.xy {
            XyUncertainty::Disk { radius } => check_len("part.xy.radius", radius, true)?,
            XyUncertainty::Box { half, angle } => {
                check_len("part.xy.box[0]", half[0], true)?;
                check_len("part.xy.box[1]", half[1], true)?;
                if !angle.is_finite() {
                    return err(
                        "part.xy.angle",
                        format!("expected a finite number, got {angle}"),
                    );
                }
            }
        }
        let b = &self.body;
        check_len("units", b.unit_m, false)?;
        check_len("part.height", b.height, false)?;
        check_len("part.mass", b.mass_kg, false)?;
        for (k, o) in self.obstacles.iter().enumerate() {
            let field = format!("obstacles[{k}].vertices");
            if o.vertices.len() < 3 {
                return err(
                    field,
                    format!(
                        "an obstacle needs at least 3 vertices, got {}",
                        o.vertices.len()
                    ),
                );
            }
            if let Some(i) = o
                .vertices
                .iter()
                .position(|v| !(v[0].is_finite() && v[1].is_finite()))
            {
                return err(format!("{field}[{i}]"), "the coordinates must be finite");
            }
            if let Err(e) = polygon(&o.vertices).check_validation() {
                return err(field, format!("not a simple polygon with area: {e}"));
            }
        }
        Ok(())
    }
}

/// `true` when two simple polygons (vertex lists, either winding) overlap or touch: the
/// physics check's obstacle test, the same predicate as the swept areas'.
pub fn polygons_meet(a: &[[f64; 2]], b: &[[f64; 2]]) -> bool {
    use geo::Intersects;
    polygon(a).intersects(&polygon(b))
}

/// A `geo` polygon of these vertices (closed by geo).
pub(crate) fn polygon(vertices: &[[f64; 2]]) -> geo::Polygon<f64> {
    geo::Polygon::new(
        geo::LineString::from(vertices.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>()),
        vec![],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup() -> Setup {
        Setup {
            gripper: Gripper {
                max_opening: 30.0,
                finger_length: 40.0,
                finger_thickness: 1.0,
                closing: Closing::Both { speed_ratio: 1.0 },
                positioning_error: 0.5,
            },
            placement: Placement {
                x: 0.0,
                y: 0.0,
                theta: 0.0,
                xy: XyUncertainty::Box {
                    half: [2.0, 1.0],
                    angle: 90.0,
                },
            },
            obstacles: vec![Obstacle {
                name: "wall".into(),
                vertices: vec![[0.0, 50.0], [10.0, 50.0], [10.0, 60.0]],
            }],
            body: Body {
                unit_m: 0.01,
                height: 2.0,
                mass_kg: 0.1,
            },
        }
    }

    #[test]
    fn a_box_half_width_is_its_support_function() {
        let s = setup();
        // Turned 90 degrees: 1 along the table's x, 2 along y.
        assert!((s.placement.xy.half_width([1.0, 0.0]) - 1.0).abs() < 1e-12);
        assert!((s.placement.xy.half_width([0.0, 1.0]) - 2.0).abs() < 1e-12);
        // Along any direction the half width is the largest projection of the outline.
        for k in 0..36 {
            let a = (k as f64 * 10.0_f64).to_radians();
            let u = [a.cos(), a.sin()];
            let best = s
                .placement
                .xy
                .outline([0.0, 0.0])
                .iter()
                .map(|p| p[0] * u[0] + p[1] * u[1])
                .fold(f64::MIN, f64::max);
            assert!((best - s.placement.xy.half_width(u)).abs() < 1e-12);
        }
        // A disk's outline holds the disk: every edge's line is at least the radius away.
        let d = XyUncertainty::Disk { radius: 2.0 }.outline([1.0, 1.0]);
        for i in 0..d.len() {
            let (a, b) = (d[i], d[(i + 1) % d.len()]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let dist = ((b[0] - a[0]) * (1.0 - a[1]) - (b[1] - a[1]) * (1.0 - a[0])) / len;
            assert!((2.0 - 1e-12..2.0 + 1e-9).contains(&dist), "{dist}");
        }
    }

    #[test]
    fn bad_values_name_their_field() {
        let mut s = setup();
        s.obstacles[0].vertices = vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        assert_eq!(s.validate().unwrap_err().field, "obstacles[0].vertices");
        let mut s = setup();
        s.gripper.closing = Closing::Fixed { finger: 3 };
        assert_eq!(s.validate().unwrap_err().field, "gripper.closing.fixed");
        let mut s = setup();
        s.body.mass_kg = f64::NAN;
        assert_eq!(s.validate().unwrap_err().field, "part.mass");
        assert!(setup().validate().is_ok());
        assert_eq!(Closing::Both { speed_ratio: 1.0 }.share1(), 0.5);
        assert_eq!(Closing::Fixed { finger: 1 }.share1(), 0.0);
    }
}

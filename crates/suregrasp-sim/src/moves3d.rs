//! Planned moves on the real 3-D body: a mesh resting in one of its stable poses, squeezed by
//! two vertical plates covering the finger band, with the outcome read as the planar harness
//! reads it, plus how far the part tilted out of its pose.
//!
//! **The body.** The part is its convex hull ([`suregrasp_mesh::hull`], the merged faces fanned
//! into a `convex_mesh` collider, as [`crate::mesh3d`] does) at its real size, in metres, placed
//! in the pose's table frame (the resting face on the table, the centre of mass above the
//! origin). Its mass properties are the mesh's ([`suregrasp_mesh::mass_properties`], uniform
//! density [`Settings3d::density`]): the inertia tensor turned into the pose's frame and
//! diagonalised as [`crate::mesh3d::rapier_mass`] does. The body frame is the pose's table
//! frame, so at rest it is the frame of the pose's planar part (the outline `plan_poses` plans,
//! in millimetres there), and the planar harness's motions and reading ([`crate::squeeze`]) run
//! on it unchanged: they see only the outline and the body's planar pose.
//!
//! The fingers are vertical plates, so over the whole height they meet the hull exactly where
//! they meet the part (both project to the part's convex outline). Over a partial band they
//! meet the hull's slice, which for a non-convex part can reach past the part's slice (the
//! shipped T part standing up, fingers above 9 mm: its stem, but the hull's faces bridging
//! the T's inner corners, 2 to 15 mm further out). [`PosedPart::new`] measures the difference
//! (the two slices' support functions) and refuses such a pose rather than simulate a
//! different part; a convex decomposition would be the way to run it.
//!
//! **The fingers** are vertical kinematic plates spanning the pose's finger band
//! ([`suregrasp_mesh::outline::PlanarOutline::band`], by default the table to the part's top),
//! with the finger friction `mu` and the table friction given per move.
//!
//! **The motions** are the plan's: squeeze-grasp runs as `squeeze` (both fingers at once),
//! offset-grasp as `offset` and offset-grasp-plane2 as `offset2`, the first finger pushing
//! [`Settings3d::offset_delay`] part diameters before the second closes (the diagrams promise
//! the grasp for any delay; a long push is the tipping check's case), push-grasp as
//! `push-grasp`. Lengths of the harness ([`crate::Settings`]) are in part diameters, and the
//! part diameter here is the outline's real one (50 mm for the bracket lying on the face of
//! its L), so the clamp, the touch tolerance and the push length scale with the part.
//!
//! **The reading.** What touches each finger at the end, from the outline at the body's final
//! planar pose ([`MoveResult::fingers`]), compared with the candidate's predicted grasp as the
//! planar validation compares them ([`crate::validate::agrees`]) but on physical features
//! ([`same_grasp`]): adjacent outline edges within [`COLLINEAR_DEG`] of each other's direction
//! are one flat. (An outline from an STL file's single-precision vertices keeps such splits: the
//! shipped hex nut's outline has each flat as two edges, `e2` and `e3` both at 300 degrees, and
//! the plan names one where the part lies on both.) And the largest tilt of the body's vertical
//! from the pose's over the move ([`Move3d::max_tilt_deg`]). A move **tipped** the part when
//! that tilt exceeds [`Settings3d::tipped_deg`]; the planar reading means little then.
//!
//! # Harness settings: inertia and speeds
//!
//! The harness's settings are the planar harness's ([`Settings::default`]: yaw inertia x100,
//! tilt inertia x10, see "Modelling choices" in the crate docs), with two changes for a real
//! part. The numbers below are from `examples/moves3d_table.rs` (its `--yaw`, `--tilt` and
//! `--fixed-speed` options) over every candidate of the four shipped meshes: 136 accepted
//! candidates with the fingers over the whole height (table friction 0.5), and 184
//! tip-rejected ones with the fingers raised (table friction 1.0).
//!
//! * **Inertia.** The factors multiply the diagonal entries of the real body's tensor in the
//!   pose's frame (yaw on `zz`, tilt on `xx` and `yy`; adding a positive multiple of a diagonal
//!   entry keeps the tensor positive definite). They are there for the same reason as in the
//!   planar harness: rapier's per-contact friction points along `-K v`, not `-v`, and the
//!   angular terms of the effective mass `K` are of the order of `1/m` at natural inertia
//!   whatever the part's size. At natural inertia (x1, x1) only 44 of the 136 accepted
//!   candidates reached their grasp (2 tipped); with the factors, 134. A tilt inertia ten
//!   times too large slows tipping but does not decide whether a push tips the part (the
//!   condition is a balance of moments, free of inertia): with natural tilt inertia (yaw still
//!   x100) 122 of the 184 raised-band rejections tipped, as with x10 (118 at natural inertia
//!   throughout), and 131 of the 136 accepted candidates reached their grasp.
//! * **Speeds** ([`Settings::finger_speed`], [`Settings::squeeze_speed`]) are scaled by
//!   `sqrt(d / size_m)`, `d` the part's real diameter and `size_m` the planar harness's 10 cm,
//!   so the Froude number `v^2 / (g d)` is the planar harness's. Whether a push is
//!   quasi-static is decided by how far the part coasts after the finger's push changes: a
//!   turn of about `f v^2 / (mu_table g d)` radians with the yaw inertia `f` times inflated,
//!   which at fixed speed grows as the part shrinks. At the planar harness's 1.5 cm/s, 128 of
//!   the 136 accepted candidates reached their grasp: the bracket lying on the face of its L
//!   (50 mm across) coasted 2 to 4 degrees past the edges its pushes settle on in 6 of its 16
//!   and ended wedged; scaled (1.06 cm/s for it) none did.
//!
//! # What the runs show
//!
//! (`examples/moves3d_table.rs`, the README's table.) No candidate the tipping check accepts
//! tipped, in either setting. With the fingers over the whole height the check is very
//! conservative: it takes the push at the band's top, where a plate covering the whole side
//! pushes at the contact's middle, and only 2 of 222 rejected candidates tipped. With the
//! fingers raised to the top tenth of the lowest pose, 122 of 184 rejections tipped (122 of
//! the 146 that push with one finger first, none of the 38 squeezes: their pushes cancel). Of the
//! accepted candidates, 134 of 136 (whole height) and 75 of 80 (raised) reached their grasp:
//! the wedge's two misses are fragile in friction (the planar harness misses them too), the
//! raised misses are the hex nut's pushes with a band only 0.8 mm high at its top edge, which
//! tilt it by up to 2.4 degrees and end within 1.2 degrees of the predicted orientation, but
//! not read as flat (wedged) or still turning (rolling).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::uncertainty::Uncertainty;
//! use suregrasp_mesh::plan::{plan_poses, PoseRequest};
//! use suregrasp_mesh::{analyse, mass_properties, shapes, Mesh};
//! use suregrasp_sim::moves3d::{check_candidate, PosedPart, Settings3d};
//! use suregrasp_sim::Friction;
//! // The wedge lying on its long face.
//! let (v, t) = shapes::wedge();
//! let wedge = Mesh::new(v, t).unwrap();
//! let mp = mass_properties(&wedge);
//! let req = PoseRequest { band: None, uncertainty: Uncertainty::exact(0.3), table_mu_max: 0.5, avoid: vec![], cof_radius_mm: 0.0 };
//! let plans = plan_poses("wedge", &wedge, mp.centre_of_mass, &req).unwrap();
//! let hull = analyse(&wedge, mp.centre_of_mass).unwrap().hull;
//! let s = Settings3d::default();
//! let posed = PosedPart::from_plan(&hull, &mp, &plans[0], &s).unwrap();
//! let result = plans[0].result.as_ref().unwrap();
//! let best = result.recommended.unwrap();
//! let c = check_candidate(&posed, result, best, Friction { finger_mu: 0.3, table_mu: 0.5 }).unwrap();
//! assert!(c.tip_safe);
//! assert!(!c.run.tipped, "tilted {:.1} degrees", c.run.max_tilt_deg);
//! assert!(c.grasp_agrees, "{}", c.simulated);
//! ```

use crate::mesh3d::{hull_mesh, hull_shape, rapier_mass};
use crate::push::diameter;
use crate::squeeze::squeeze_body;
use crate::validate::{agrees, outcome_name, touch_feature};
use crate::world::{Body, HullBody, SimPart};
use crate::{End, Friction, Motion, Move, MoveResult, Settings, SimError, Touch};
use serde::Serialize;
use suregrasp_core::diagram::{DiagramKind, Label};
use suregrasp_core::feature::Feature;
use suregrasp_core::numeric::norm180;
use suregrasp_core::part::Part;
use suregrasp_mesh::hull::Hull;
use suregrasp_mesh::plan::{PosePlan, PoseResult};
use suregrasp_mesh::{MassProperties as MeshMass, Pose};

/// The unit of the planar parts `plan_poses` makes: millimetres.
pub const PART_UNIT_M: f64 = 1e-3;

/// Adjacent outline edges whose directions differ by less than this (degrees) are one flat
/// when a simulated grasp is compared with a predicted one: far above the splits of
/// single-precision vertices (1e-5 degrees on the nut), far below the smallest corner a
/// finger could tell from flat ([`Settings::flat_tol_deg`], 1 degree).
pub const COLLINEAR_DEG: f64 = 0.01;

/// Settings of the 3-D moves.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Settings3d {
    /// The planar harness's settings for the fingers, the clamp and the reading, lengths in
    /// part diameters. `size_m` is replaced by the outline's real diameter and the speeds are
    /// scaled to it (see "Harness settings"); `height_m`, `mass_kg` and `finger_band` are the
    /// prism's and unused (the body and band are the pose's). Default: [`Settings::default`].
    pub harness: Settings,
    /// Density, kg/m^3 (2700, aluminium, as the drops).
    pub density: f64,
    /// A move whose largest tilt exceeds this (degrees, 5) tipped the part. Resting and clamped
    /// parts tilt by a fraction of a degree (contact compliance); a part turning over a
    /// footprint edge passes 5 degrees on its way.
    pub tipped_deg: f64,
    /// `offset` and `offset2`: the first finger's push before the second closes, in part
    /// diameters (0.5).
    pub offset_delay: f64,
    /// Scale the harness's speeds to the part's size (true; see "Harness settings").
    pub scale_speeds: bool,
}

impl Default for Settings3d {
    fn default() -> Settings3d {
        Settings3d {
            harness: Settings::default(),
            density: 2700.0,
            tipped_deg: 5.0,
            offset_delay: 0.5,
            scale_speeds: true,
        }
    }
}

/// A mesh's pose made ready for moves: its planar part and its 3-D body.
#[derive(Clone, Debug)]
pub struct PosedPart {
    part: Part,
    sim: SimPart,
    body: HullBody,
    settings: Settings,
    tipped_deg: f64,
    offset_delay_mm: f64,
}

/// One move on the 3-D body.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Move3d {
    /// The planar reading (what touches each finger, final phi, the trajectory).
    pub result: MoveResult,
    /// Largest tilt of the body's vertical from the pose's over the move, degrees.
    pub max_tilt_deg: f64,
    /// The tilt at the end, degrees.
    pub final_tilt_deg: f64,
    /// `max_tilt_deg > tipped_deg`.
    pub tipped: bool,
}

impl PosedPart {
    /// The part resting in `pose`: `hull` the mesh's convex hull and `mp` its mass properties
    /// (mesh frame, metres), `part` the pose's planar part in millimetres in the pose's table
    /// frame (as `plan_poses` makes it), `band` the fingers' heights above the table, metres.
    ///
    /// # Errors
    ///
    /// [`SimError::BadMove`] when the part's centre of friction is not at the centre of mass's
    /// projection (the part is not this pose's), the band is empty or above the part, the
    /// hull's slice in the band is not the part's outline (a non-convex part with a partial
    /// band: the fingers would meet hull faces bridging its concavities), or rapier takes the
    /// hull as no convex shape.
    pub fn new(
        hull: &Hull,
        mp: &MeshMass,
        pose: &Pose,
        part: &Part,
        band: (f64, f64),
        s: &Settings3d,
    ) -> Result<PosedPart, SimError> {
        let bad = |m: String| Err(SimError::BadMove(m));
        let com = pose.apply(mp.centre_of_mass);
        let cof = part.cof();
        let d_mm = diameter(part.vertices());
        // The plan's COF is the centre of mass's projection, the pose frame's origin.
        if cof[0].hypot(cof[1]) > 1e-6 * d_mm || com[0].hypot(com[1]) > 1e-9 {
            return bad(format!(
                "the planar part's centre of friction ({:.4}, {:.4}) mm is not above the pose's \
                 centre of mass ({:.4}, {:.4}) mm",
                cof[0],
                cof[1],
                com[0] * 1e3,
                com[1] * 1e3
            ));
        }
        let (lo, hi) = (band.0, band.1.min(pose.top));
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && hi > lo) {
            return bad(format!(
                "the finger band {:.4}..{:.4} mm holds none of the part (its top is {:.4} mm)",
                band.0 * 1e3,
                band.1 * 1e3,
                pose.top * 1e3
            ));
        }
        // The fingers meet the hull's slice in the band; the plan is for the part's slice.
        let sim_outline: Vec<[f64; 2]> = part
            .vertices()
            .iter()
            .map(|p| [p[0] * PART_UNIT_M, p[1] * PART_UNIT_M])
            .collect();
        let slice = hull_slice(hull, pose, (lo, hi));
        let off = support_distance(&sim_outline, &slice);
        if off > 1e-6 * d_mm * PART_UNIT_M {
            return bad(format!(
                "the hull's slice in the finger band {:.3}..{:.3} mm reaches {:.3} mm past the \
                 part's outline (a non-convex part, a partial band): the 3-D body would not be \
                 the planned part",
                lo * 1e3,
                hi * 1e3,
                off * 1e3
            ));
        }
        let (pts, tris) = hull_mesh(hull, |p| pose.apply(p));
        let Some(shape) = hull_shape(pts, &tris) else {
            return bad("rapier takes the hull as no convex shape".into());
        };
        let h = &s.harness;
        let inertia = pose_inertia(&pose.rotation, &mp.inertia, h);
        let mass = rapier_mass(
            &MeshMass {
                volume: mp.volume,
                centre_of_mass: com,
                inertia,
            },
            s.density,
        );
        let sim = SimPart {
            vertices: sim_outline,
            cof: [cof[0] * PART_UNIT_M, cof[1] * PART_UNIT_M],
        };
        let size = diameter(&sim.vertices);
        // Speeds at the planar harness's Froude number (see "Harness settings").
        let froude = if s.scale_speeds {
            (size / h.size_m).sqrt()
        } else {
            1.0
        };
        Ok(PosedPart {
            part: part.clone(),
            body: HullBody {
                shape,
                mass,
                finger_z: [lo, hi],
            },
            settings: Settings {
                size_m: size,
                finger_speed: h.finger_speed * froude,
                squeeze_speed: h.squeeze_speed * froude,
                ..h.clone()
            },
            tipped_deg: s.tipped_deg,
            offset_delay_mm: s.offset_delay * size * 1e3,
            sim,
        })
    }

    /// The pose of a [`PosePlan`] with its planar part and band.
    ///
    /// # Errors
    ///
    /// As [`PosedPart::new`], and when the pose has no planar part (its [`PosePlan::result`]
    /// is an error).
    pub fn from_plan(
        hull: &Hull,
        mp: &MeshMass,
        plan: &PosePlan,
        s: &Settings3d,
    ) -> Result<PosedPart, SimError> {
        let r = plan.result.as_ref().map_err(|e| {
            SimError::BadMove(format!("pose {} has no planar part: {e}", plan.index))
        })?;
        PosedPart::new(
            hull,
            mp,
            &plan.pose,
            r.analysis.part(),
            plan.outline.band,
            s,
        )
    }

    /// The planar part (millimetres, the pose's table frame).
    pub fn part(&self) -> &Part {
        &self.part
    }

    /// The harness settings in use (`size_m` the outline's diameter).
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The body: its shape, mass properties and finger band.
    pub fn body(&self) -> &HullBody {
        &self.body
    }

    /// The delay of offset motions here, millimetres.
    pub fn offset_delay_mm(&self) -> f64 {
        self.offset_delay_mm
    }

    /// Run a two-finger move (`delay` in millimetres, for offset motions) on the body.
    ///
    /// # Errors
    ///
    /// [`SimError::BadMove`] for a push (the plans' moves all close both fingers) and for
    /// invalid parameters, as [`crate::simulate`].
    pub fn simulate(&self, mv: &Move, friction: Friction) -> Result<Move3d, SimError> {
        if mv.motion == Motion::Push {
            return Err(SimError::BadMove(
                "3-D moves are two-finger motions (a plan never pushes alone)".into(),
            ));
        }
        let (result, end) = squeeze_body(
            &self.part,
            &self.sim,
            PART_UNIT_M,
            Body::Hull(&self.body),
            mv,
            friction,
            &self.settings,
        )?;
        let max_tilt_deg = result.trajectory.max_tilt_deg;
        Ok(Move3d {
            max_tilt_deg,
            final_tilt_deg: end.tilt.to_degrees(),
            tipped: max_tilt_deg > self.tipped_deg,
            result,
        })
    }
}

/// The hull's slice between the heights `band` in `pose`, projected onto the table (metres): its
/// vertices in the band and the points where its edges cross the band's ends, whose convex hull
/// it is.
fn hull_slice(hull: &Hull, pose: &Pose, band: (f64, f64)) -> Vec<[f64; 2]> {
    let v: Vec<[f64; 3]> = hull.vertices.iter().map(|&q| pose.apply(q)).collect();
    let mut pts: Vec<[f64; 2]> = v
        .iter()
        .filter(|q| (band.0..=band.1).contains(&q[2]))
        .map(|q| [q[0], q[1]])
        .collect();
    for f in &hull.faces {
        let n = f.polygon.len();
        for k in 0..n {
            let (a, b) = (v[f.polygon[k]], v[f.polygon[(k + 1) % n]]);
            for z in [band.0, band.1] {
                if (a[2] - z) * (b[2] - z) < 0.0 {
                    let t = (z - a[2]) / (b[2] - a[2]);
                    pts.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
                }
            }
        }
    }
    pts
}

/// The largest difference of the support functions of the convex hulls of `a` and `b` (their
/// Hausdorff distance), over every edge normal of `a` (a convex polygon, counter-clockwise)
/// and 1440 directions: how much further a plate at some orientation meets one than the other.
fn support_distance(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    let h = |pts: &[[f64; 2]], (s, c): (f64, f64)| {
        pts.iter()
            .map(|p| c * p[0] + s * p[1])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let n = a.len();
    let normals = (0..n).map(|k| {
        let (p, q) = (a[k], a[(k + 1) % n]);
        (q[1] - p[1]).atan2(q[0] - p[0]) - std::f64::consts::FRAC_PI_2
    });
    let sampled = (0..1440).map(|k| f64::from(k) * std::f64::consts::TAU / 1440.0);
    normals
        .chain(sampled)
        .map(|t| (h(a, t.sin_cos()) - h(b, t.sin_cos())).abs())
        .fold(0.0, f64::max)
}

/// The inertia tensor `I` (mesh frame) in the pose's frame, `R I R^T`, with the harness's
/// factors on its diagonal (yaw on `zz`, tilt on `xx` and `yy`).
fn pose_inertia(r: &[[f64; 3]; 3], i: &[[f64; 3]; 3], h: &Settings) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (a, row) in out.iter_mut().enumerate() {
        for (b, x) in row.iter_mut().enumerate() {
            *x = (0..3)
                .flat_map(|k| (0..3).map(move |l| (k, l)))
                .map(|(k, l)| r[a][k] * i[k][l] * r[b][l])
                .sum();
        }
    }
    out[0][0] *= h.tilt_inertia_factor;
    out[1][1] *= h.tilt_inertia_factor;
    out[2][2] *= h.yaw_inertia_factor;
    out
}

/// The motion that executes a grasp type's candidates (a diagram kind's name), with its delay
/// rule: squeeze-grasp `squeeze`, offset-grasp `offset`, offset-grasp-plane2 `offset2`,
/// push-grasp `push-grasp`; `None` for a kind no plan ranks.
pub fn motion_for(grasp_type: &str) -> Option<Motion> {
    [
        (DiagramKind::SqueezeGrasp, Motion::Squeeze),
        (DiagramKind::OffsetGrasp, Motion::Offset),
        (DiagramKind::OffsetGraspPlane2, Motion::Offset2),
        (DiagramKind::PushGrasp, Motion::PushGrasp),
    ]
    .into_iter()
    .find(|(k, _)| k.name() == grasp_type)
    .map(|(_, m)| m)
}

/// A plan's candidate run on the 3-D body.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CandidateCheck {
    /// The candidate's grasp type.
    pub grasp_type: &'static str,
    /// Its predicted grasp.
    #[serde(skip)]
    pub label: Label,
    /// Its predicted final orientation of plane #1, degrees.
    pub final_phi: f64,
    /// The move run.
    pub mv: Move,
    /// The tipping check's verdict on it.
    pub tip_safe: bool,
    /// What happened.
    pub run: Move3d,
    /// The simulated outcome in the plan's words ([`outcome_name`]).
    pub simulated: String,
    /// The simulated grasp is the predicted one ([`same_grasp`]).
    pub grasp_agrees: bool,
}

/// Run candidate `index` (0-based, in [`suregrasp_core::plan::Plan::ranked`] order) of a pose's
/// plan on `posed` (the same pose's body) with the friction `friction`.
///
/// # Errors
///
/// [`SimError::BadMove`] when there is no such candidate, or as [`PosedPart::simulate`].
pub fn check_candidate(
    posed: &PosedPart,
    result: &PoseResult,
    index: usize,
    friction: Friction,
) -> Result<CandidateCheck, SimError> {
    let ranked = result.plan.ranked();
    let (Some(&(kind, c)), Some(tip)) = (ranked.get(index), result.tipping.get(index)) else {
        return Err(SimError::BadMove(format!(
            "the plan has {} candidates, no candidate {}",
            ranked.len(),
            index + 1
        )));
    };
    let motion = motion_for(kind)
        .ok_or_else(|| SimError::BadMove(format!("no motion executes {kind} candidates")))?;
    let delay = matches!(motion, Motion::Offset | Motion::Offset2).then_some(posed.offset_delay_mm);
    let mv = Move {
        motion,
        phi: c.mv.phi,
        delta: c.mv.delta,
        delay,
    };
    let run = posed.simulate(&mv, friction)?;
    Ok(CandidateCheck {
        grasp_type: kind,
        label: c.label,
        final_phi: c.final_phi,
        mv,
        tip_safe: tip.safe,
        simulated: outcome_name(&run.result),
        grasp_agrees: same_grasp(posed.part(), c.label, &run.result),
        run,
    })
}

/// Does `r` end in the grasp `label` predicts for `part`? As [`agrees`], with every feature
/// taken as the physical one it lies on: an edge as its flat (the run of adjacent edges within
/// [`COLLINEAR_DEG`] of each other's direction), a vertex inside a flat as that flat.
pub fn same_grasp(part: &Part, label: Label, r: &MoveResult) -> bool {
    if agrees(Some(label), r) == Some(true) {
        return true;
    }
    let Label::Grasp { plane1, plane2 } = label else {
        return false;
    };
    if r.end != End::Stable || r.fingers.len() != 2 {
        return false;
    }
    let flat = flats(part);
    let n = part.len();
    let physical = |f: Feature| match f {
        Feature::Edge(k) => Some(Physical::Flat(flat[k % n])),
        // A vertex between two edges of one flat is a point of that flat.
        Feature::Vertex(v) if flat[(v + n - 1) % n] == flat[v % n] => {
            Some(Physical::Flat(flat[v % n]))
        }
        Feature::Vertex(v) => Some(Physical::Vertex(v % n)),
    };
    let sim = |t: &Touch| touch_feature(t).and_then(physical);
    physical(plane1) == sim(&r.fingers[0]) && physical(plane2) == sim(&r.fingers[1])
}

/// A feature of the part as the fingers meet it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Physical {
    /// A flat: the index of its first edge.
    Flat(usize),
    Vertex(usize),
}

/// For each edge, the index of the first edge of its flat (see [`same_grasp`]).
fn flats(part: &Part) -> Vec<usize> {
    let n = part.len();
    let same = |k: usize| norm180(part.xi(k) - part.xi((k + 1) % n)).abs() < COLLINEAR_DEG;
    // Start from an edge that begins a flat (its predecessor turns), so no flat wraps; a part
    // whose edges are all one flat cannot be convex with area.
    let Some(start) = (0..n).find(|&k| !same((k + n - 1) % n)) else {
        return (0..n).collect();
    };
    let mut out = vec![0; n];
    let mut first = start;
    for i in 0..n {
        let k = (start + i) % n;
        if i > 0 && !same((k + n - 1) % n) {
            first = k;
        }
        out[k] = first;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d_f64::prelude::SharedShape;
    use suregrasp_mesh::{analyse, mass_properties, shapes, Mesh};

    fn posed_box() -> (PosedPart, suregrasp_mesh::Analysis, MeshMass) {
        // A 40 x 20 x 10 mm box lying on its largest face.
        let (v, t) = shapes::cuboid([0.04, 0.02, 0.01]);
        let mesh = Mesh::new(v, t).unwrap();
        let mp = mass_properties(&mesh);
        let a = analyse(&mesh, mp.centre_of_mass).unwrap();
        let pose = a
            .poses
            .iter()
            .find(|p| (p.top - 0.01).abs() < 1e-9)
            .unwrap();
        let outline: Vec<[f64; 2]> = pose
            .footprint
            .iter()
            .map(|p| [p[0] * 1e3, p[1] * 1e3])
            .collect();
        let (part, _) = Part::new("box", &outline, Some([0.0, 0.0]), 0.3).unwrap();
        let posed = PosedPart::new(
            &a.hull,
            &mp,
            pose,
            &part,
            pose.default_band(),
            &Settings3d::default(),
        )
        .unwrap();
        (posed, a, mp)
    }

    #[test]
    fn the_body_is_the_real_part_in_the_pose_frame() {
        let (posed, _, mp) = posed_box();
        let m = &posed.body().mass;
        // 2700 kg/m^3 times 8 cm^3, the centre of mass 5 mm up over the origin.
        assert!((m.mass() - 2700.0 * 8e-6).abs() < 1e-12);
        let c = m.local_com;
        assert!(c.x.abs() < 1e-12 && c.y.abs() < 1e-12 && (c.z - 0.005).abs() < 1e-12);
        assert_eq!(posed.body().finger_z, [0.0, 0.01]);
        assert!((posed.settings().size_m - 0.02f64.hypot(0.04)).abs() < 1e-12);
        // Speeds at the planar harness's Froude number: sqrt(44.7 mm / 100 mm) of its speeds.
        let k = (posed.settings().size_m / 0.10).sqrt();
        assert!((posed.settings().finger_speed - 0.015 * k).abs() < 1e-15);
        assert!((posed.settings().squeeze_speed - 0.005 * k).abs() < 1e-15);
        // The inflated diagonal: lying flat, the box's vertical is its own z axis.
        let i = m.principal_inertia();
        let d = 2700.0;
        let izz = mp.inertia[2][2] * d * 100.0;
        let ixx = mp.inertia[0][0] * d * 10.0;
        let mut got = [i.x, i.y, i.z];
        got.sort_by(f64::total_cmp);
        let mut want = [ixx, mp.inertia[1][1] * d * 10.0, izz];
        want.sort_by(f64::total_cmp);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-9 * w, "{got:?} {want:?}");
        }
    }

    #[test]
    fn pose_inertia_turns_the_tensor_then_inflates_its_diagonal() {
        let i = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]];
        // A quarter turn about z swaps x and y; about x swaps y and z.
        let rz = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let rx = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
        let plain = Settings {
            yaw_inertia_factor: 1.0,
            tilt_inertia_factor: 1.0,
            ..Settings::default()
        };
        let t = pose_inertia(&rz, &i, &plain);
        assert_eq!([t[0][0], t[1][1], t[2][2]], [2.0, 1.0, 3.0]);
        let t = pose_inertia(&rx, &i, &Settings::default());
        assert_eq!([t[0][0], t[1][1], t[2][2]], [10.0, 30.0, 200.0]);
        assert_eq!(t[0][1], 0.0);
    }

    #[test]
    fn posed_parts_refuse_a_foreign_part_an_empty_band_and_a_push() {
        let (posed, a, mp) = posed_box();
        let pose = a
            .poses
            .iter()
            .find(|p| (p.top - 0.01).abs() < 1e-9)
            .unwrap();
        let s = Settings3d::default();
        let off: Vec<[f64; 2]> = posed.part().vertices().to_vec();
        let (shifted, _) = Part::new("box", &off, Some([3.0, 0.0]), 0.3).unwrap();
        let e = PosedPart::new(&a.hull, &mp, pose, &shifted, pose.default_band(), &s).unwrap_err();
        assert!(e.to_string().contains("centre of friction"), "{e}");
        let e = PosedPart::new(&a.hull, &mp, pose, posed.part(), (0.02, 0.03), &s).unwrap_err();
        assert!(e.to_string().contains("finger band"), "{e}");
        let push = Move {
            motion: Motion::Push,
            phi: 0.0,
            delta: 90.0,
            delay: None,
        };
        let f = Friction {
            finger_mu: 0.3,
            table_mu: 0.5,
        };
        assert!(posed.simulate(&push, f).is_err());
        let squeeze = Move {
            motion: Motion::Squeeze,
            phi: 10.0,
            delta: 90.0,
            delay: None,
        };
        let r = posed.simulate(&squeeze, f).unwrap();
        // Squeezed 10 degrees off its long side, the box turns flat onto it.
        assert_eq!(
            r.result.fingers,
            vec![Touch::Edge { edge: 0 }, Touch::Edge { edge: 2 }]
        );
        assert!(!r.tipped && r.max_tilt_deg < 2.0);
    }

    #[test]
    fn the_nuts_hull_rapier_refuses_as_a_convex_mesh_is_rapiers_hull_of_its_points() {
        // The nut's flats are subdivided (the hole's segments face them), so its merged hull
        // faces have nearly collinear corners: rapier's convex_mesh refuses them in every pose,
        // and hull_shape falls back to rapier's hull of the same points, which spans them.
        let (v, t) = shapes::hex_nut();
        let mesh = Mesh::new(v, t).unwrap();
        let mp = mass_properties(&mesh);
        let a = analyse(&mesh, mp.centre_of_mass).unwrap();
        for pose in &a.poses {
            let (pts, tris) = hull_mesh(&a.hull, |p| pose.apply(p));
            assert!(SharedShape::convex_mesh(pts.clone(), &tris).is_none());
            let aabb = hull_shape(pts.clone(), &tris).unwrap().compute_local_aabb();
            for k in 0..3 {
                let lo = pts.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
                let hi = pts.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
                assert!((aabb.mins[k] - lo).abs() < 1e-9 && (aabb.maxs[k] - hi).abs() < 1e-9);
            }
            // Resting on the table, its top at the pose's height.
            assert!(aabb.mins[2].abs() < 1e-9 && (aabb.maxs[2] - pose.top).abs() < 1e-9);
        }
    }

    #[test]
    fn support_distance_is_how_much_further_a_plate_meets_one_set() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        // The same square as a cloud with interior and edge points: no difference.
        let cloud = [
            [0.5, 0.5],
            [1.0, 1.0],
            [0.0, 0.0],
            [1.0, 0.0],
            [0.0, 1.0],
            [0.5, 0.0],
        ];
        assert!(support_distance(&sq, &cloud) < 1e-15);
        // Stretched to 2 along x: a plate facing +x meets it 1 further.
        let long = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
        assert!((support_distance(&sq, &long) - 1.0).abs() < 1e-12);
        // A corner cut off (the T part's case the other way round): the cut's depth along the
        // corner's diagonal, found between the sampled directions by the edge normals.
        let cut = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 1.0]];
        let d = support_distance(&cut, &sq);
        assert!((d - 0.25 * std::f64::consts::SQRT_2).abs() < 1e-12, "{d}");
    }

    #[test]
    fn motions_for_the_grasp_types() {
        assert_eq!(motion_for("squeeze-grasp"), Some(Motion::Squeeze));
        assert_eq!(motion_for("offset-grasp"), Some(Motion::Offset));
        assert_eq!(motion_for("offset-grasp-plane2"), Some(Motion::Offset2));
        assert_eq!(motion_for("push-grasp"), Some(Motion::PushGrasp));
        assert_eq!(motion_for("push-stability"), None);
    }

    #[test]
    fn a_split_flat_is_one_feature() {
        // A square whose bottom side is split at (5, 0) by a point 1e-7 off the line (as
        // single-precision vertices leave it): e1 and e2 are one flat.
        let pts = [
            [0.0, 0.0],
            [5.0, -1e-7],
            [10.0, 0.0],
            [10.0, 10.0],
            [0.0, 10.0],
        ];
        let (part, _) = Part::new("split", &pts, Some([5.0, 5.0]), 0.3).unwrap();
        assert_eq!(part.len(), 5);
        let f = flats(&part);
        let bottom: Vec<usize> = (0..5)
            .filter(|&k| norm180(part.xi(k) - part.xi(f[k])).abs() < 1e-3)
            .collect();
        assert_eq!(bottom.len(), 5, "every edge is in its flat");
        let mut distinct = f.clone();
        distinct.sort_unstable();
        distinct.dedup();
        assert_eq!(distinct.len(), 4, "{f:?}");
        // The two bottom pieces share a flat; the vertex between them lies on it.
        let pieces: Vec<usize> = (0..5)
            .filter(|&k| part.edge_length(k) < 5.0 + 1e-6)
            .collect();
        assert_eq!(pieces.len(), 2);
        assert_eq!(f[pieces[0]], f[pieces[1]]);
        let top = (0..5)
            .find(|&k| norm180(part.xi(k) - part.xi(pieces[0]) - 180.0).abs() < 1e-3)
            .unwrap();
        let result = |a: usize, b: usize| MoveResult {
            end: End::Stable,
            fingers: vec![Touch::Edge { edge: a }, Touch::Edge { edge: b }],
            ..dummy_result()
        };
        let label = Label::Grasp {
            plane1: Feature::Edge(pieces[0]),
            plane2: Feature::Edge(top),
        };
        assert!(same_grasp(&part, label, &result(pieces[1], top)));
        assert!(same_grasp(&part, label, &result(pieces[0], top)));
        assert!(!same_grasp(&part, label, &result(top, pieces[0])));
        let wedged = MoveResult {
            end: End::Wedged,
            ..result(pieces[1], top)
        };
        assert!(!same_grasp(&part, label, &wedged));
    }

    fn dummy_result() -> MoveResult {
        use crate::Trajectory;
        MoveResult {
            end: End::Unsettled,
            final_phi: 0.0,
            fingers: vec![],
            edge_error_deg: None,
            trajectory: Trajectory {
                steps: 0,
                sim_time_s: 0.0,
                first_contact_travel_m: None,
                normal_travel_m: 0.0,
                settled_after_m: None,
                rotation_deg: 0.0,
                turn_last_window_deg: 0.0,
                slide_along_finger_m: 0.0,
                max_tilt_deg: 0.0,
                max_lift_m: 0.0,
                max_penetration_m: 0.0,
                lost_contact: false,
                scale_m_per_unit: 1.0,
                squeeze: None,
            },
            snapshots: vec![],
        }
    }
}

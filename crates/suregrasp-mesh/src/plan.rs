//! Plans for a 3-D part: for every stable pose, the planar part the fingers meet (its outline
//! over the finger band and the centre of friction, [`crate::planar_outline`]), its guaranteed
//! plan (the core's [`suregrasp_core::analysis::Analysis`] under the request's uncertainty), and
//! the tipping check of every candidate ([`crate::tipping`]).
//!
//! **Tipping.** Every grasp type closes both fingers (and the offset and push-grasp motions push
//! with one first), so a candidate's pushes act along both planes' inward normals, turned by at
//! most the orientation bounds (`U_phi + U_ori`) and spread by the friction cone (the highest
//! friction angle): [`crate::tipping::force_directions`]. The candidate is **safe** when every
//! such direction is safe at the finger band's top (the highest the resultant can act) for
//! every table friction up to `table_mu_max` ([`crate::tipping::safe`]). The plan's ranking is
//! kept; a pose's recommendation is its first safe candidate, and a pose whose candidates all
//! tip is reported as such.
//!
//! Units: the planar part is in millimetres (the pose's table frame scaled by 1000, so reports
//! read naturally); the tipping check in metres.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::plan::{plan_poses, PoseRequest};
//! use suregrasp_mesh::{mass_properties, shapes, Mesh, Unit};
//! use suregrasp_core::uncertainty::Uncertainty;
//! let bytes = shapes::example_file("wedge.stl").unwrap();
//! let wedge = Mesh::from_stl(&bytes[..], Unit::Mm).unwrap();
//! let com = mass_properties(&wedge).centre_of_mass;
//! let req = PoseRequest { band: None, uncertainty: Uncertainty::exact(0.3), table_mu_max: 0.5, avoid: vec![], cof_radius_mm: 0.0 };
//! let plans = plan_poses("wedge", &wedge, com, &req).unwrap();
//! assert!(!plans.is_empty());
//! let p = &plans[0];
//! assert!(p.result.as_ref().unwrap().plan.ranked().len() > 0);
//! ```

use crate::error::MeshError;
use crate::outline::{planar_outline, PlanarOutline};
use crate::poses::{stable_poses, Pose};
use crate::tipping;
use crate::Mesh;
use suregrasp_core::analysis::{Analysis, Spec};
use suregrasp_core::cof::CofRegion;
use suregrasp_core::diagram::Label;
use suregrasp_core::part::Part;
use suregrasp_core::plan::Plan;
use suregrasp_core::uncertainty::Uncertainty;

/// What a 3-D part's plans must hold for.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseRequest {
    /// The heights the fingers cover above the table (metres); `None`: each pose's whole height.
    pub band: Option<(f64, f64)>,
    /// The friction interval and the bounds (the core's).
    pub uncertainty: Uncertainty,
    /// The highest table-part friction coefficient the tipping check allows for.
    pub table_mu_max: f64,
    /// Untouchable edges of each pose's planar part (0-based; empty for meshes in practice: the
    /// edges differ from pose to pose).
    pub avoid: Vec<usize>,
    /// The COF is known only to within this distance (millimetres) of the centre of mass's
    /// projection (0: exactly there; see [`crate::outline`] for why it is an assumption).
    pub cof_radius_mm: f64,
}

/// The tipping verdict of one candidate.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TipCheck {
    /// The candidate's grasp type.
    pub grasp_type: &'static str,
    /// Its final grasp.
    #[serde(skip)]
    pub label: Label,
    /// 1-based rank across the pose's plan.
    pub overall_rank: usize,
    /// No push of the move tips the part for any table friction up to the bound.
    pub safe: bool,
    /// The highest finger band top (metres) at which it stays safe.
    pub max_safe_height_m: f64,
}

/// The plan of one pose.
#[derive(Clone, Debug)]
pub struct PoseResult {
    /// The planar part's analysis (millimetres, the pose's table frame).
    pub analysis: Analysis,
    /// Its plan.
    pub plan: Plan,
    /// One verdict per candidate, in ranking order.
    pub tipping: Vec<TipCheck>,
    /// Index into [`Plan::ranked`] of the recommended (first safe) candidate.
    pub recommended: Option<usize>,
}

/// One pose and its plan (or why there is none).
#[derive(Clone, Debug)]
pub struct PosePlan {
    /// 1-based, in the order of [`stable_poses`] (most probable first).
    pub index: usize,
    /// The pose.
    pub pose: Pose,
    /// Its planar outline and COF (metres).
    pub outline: PlanarOutline,
    /// The plan, or the reason the pose's planar part could not be analysed (e.g. the centre
    /// of friction outside a partial band's outline).
    pub result: Result<PoseResult, String>,
}

/// Every stable pose of `mesh` (centre of mass `com`, metres) with its plan under `req`.
///
/// # Errors
///
/// The mesh's own errors (hull, band); a pose whose planar part is refused carries the reason
/// in [`PosePlan::result`] instead.
pub fn plan_poses(
    name: &str,
    mesh: &Mesh,
    com: [f64; 3],
    req: &PoseRequest,
) -> Result<Vec<PosePlan>, MeshError> {
    let poses = stable_poses(mesh, com)?;
    let mut out = Vec::with_capacity(poses.len());
    for (i, pose) in poses.into_iter().enumerate() {
        let band = req.band.unwrap_or_else(|| pose.default_band());
        let outline = planar_outline(mesh, &pose, (band.0, band.1.min(pose.top)))?;
        let result = plan_pose(name, i + 1, &outline, band.1.min(pose.top), req, &pose);
        out.push(PosePlan {
            index: i + 1,
            pose,
            outline,
            result,
        });
    }
    Ok(out)
}

fn plan_pose(
    name: &str,
    index: usize,
    outline: &PlanarOutline,
    top: f64,
    req: &PoseRequest,
    pose: &Pose,
) -> Result<PoseResult, String> {
    let mm = |p: [f64; 2]| [p[0] * 1000.0, p[1] * 1000.0];
    let pts: Vec<[f64; 2]> = outline.outline.iter().map(|&p| mm(p)).collect();
    let (part, _) = Part::new(
        &format!("{name}-pose{index}"),
        &pts,
        Some(mm(outline.cof)),
        req.uncertainty.mu_min,
    )
    .map_err(|e| format!("the pose's outline is no planar part: {e}"))?;
    let analysis = Analysis::new(
        &part,
        &Spec {
            avoid: req.avoid.clone(),
            cof: if req.cof_radius_mm > 0.0 {
                CofRegion::Disk {
                    center: part.cof(),
                    radius: req.cof_radius_mm,
                }
            } else {
                CofRegion::Point
            },
            ..Spec::under(req.uncertainty)
        },
    )
    .map_err(|e| e.to_string())?;
    let plan = analysis.plan();
    let u = &req.uncertainty;
    // The direction of e1 in the table frame, counter-clockwise degrees.
    let (v0, v1) = (part.vertex(0), part.vertex(1));
    let e1 = (v1[1] - v0[1]).atan2(v1[0] - v0[0]).to_degrees();
    let spread = u.phi_total();
    let tipping: Vec<TipCheck> = plan
        .ranked()
        .into_iter()
        .map(|(kind, c)| {
            // Plane #1 runs along e1 turned clockwise by phi, the part on its left: its inward
            // normal is that direction turned counter-clockwise by 90; plane #2's is opposite.
            let n1 = e1 - c.mv.phi + 90.0;
            let mut min_h = f64::INFINITY;
            for n in [n1, n1 + 180.0] {
                let (lo, hi) = tipping::force_directions(n, u.mu_max);
                let range = (lo - spread, hi + spread);
                min_h = min_h.min(tipping::max_safe_height(
                    &pose.footprint,
                    [0.0, 0.0],
                    req.table_mu_max,
                    range,
                ));
            }
            TipCheck {
                grasp_type: kind,
                label: c.label,
                overall_rank: c.overall_rank,
                safe: top < min_h,
                max_safe_height_m: min_h,
            }
        })
        .collect();
    let recommended = tipping.iter().position(|t| t.safe);
    Ok(PoseResult {
        analysis,
        plan,
        tipping,
        recommended,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{mass_properties, shapes};

    fn request(table_mu: f64) -> PoseRequest {
        PoseRequest {
            band: None,
            uncertainty: Uncertainty::exact(0.3),
            table_mu_max: table_mu,
            avoid: vec![],
            cof_radius_mm: 0.0,
        }
    }

    /// A prism standing on its base: its pose's planar part is its cross-section, and its plan
    /// is the polygon's plan (same candidates, same margins).
    #[test]
    fn a_prism_on_its_base_plans_like_its_cross_section() {
        let section = [[0.0, 0.0], [0.04, 0.0], [0.015, 0.02]];
        let (v, t) = shapes::prism(&section, 0.005);
        let mesh = Mesh::new(v, t).unwrap();
        let com = mass_properties(&mesh).centre_of_mass;
        let plans = plan_poses("prism", &mesh, com, &request(0.0)).unwrap();
        let on_base = plans
            .iter()
            // (Its bottom cap: resting on the top cap would give the mirror image.)
            .find(|p| p.pose.normal[2] < -0.99)
            .expect("the prism can rest on its base");
        let r = on_base.result.as_ref().unwrap();
        let mm: Vec<[f64; 2]> = section
            .iter()
            .map(|p| [p[0] * 1000.0, p[1] * 1000.0])
            .collect();
        let cx = mm.iter().map(|p| p[0]).sum::<f64>() / 3.0;
        let cy = mm.iter().map(|p| p[1]).sum::<f64>() / 3.0;
        let (poly, _) = Part::new("section", &mm, Some([cx, cy]), 0.3).unwrap();
        let direct = suregrasp_core::plan::plan(&poly);
        let margins = |p: &Plan| {
            let mut v: Vec<(String, i64)> = p
                .ranked()
                .iter()
                .map(|(k, c)| {
                    (
                        format!("{k} {}", c.label),
                        (c.margin_deg * 1e4).round() as i64,
                    )
                })
                .collect();
            v.sort();
            v
        };
        assert_eq!(margins(&r.plan), margins(&direct));
        // Without table friction nothing tips.
        assert!(r.tipping.iter().all(|t| t.safe));
        assert_eq!(r.recommended, Some(0));
    }

    /// A tall thin prism standing on its end tips under any push at its top on a grippy table;
    /// lying down it does not.
    #[test]
    fn a_tall_part_standing_up_tips_and_lying_down_does_not() {
        let section = [[0.0, 0.0], [0.01, 0.0], [0.01, 0.01], [0.0, 0.01]];
        let (v, t) = shapes::prism(&section, 0.08);
        let mesh = Mesh::new(v, t).unwrap();
        let com = mass_properties(&mesh).centre_of_mass;
        let plans = plan_poses("post", &mesh, com, &request(0.6)).unwrap();
        let standing = plans
            .iter()
            .find(|p| p.pose.top > 0.07)
            .expect("standing pose");
        let lying = plans
            .iter()
            .find(|p| p.pose.top < 0.02)
            .expect("lying pose");
        let s = standing.result.as_ref().unwrap();
        assert!(!s.tipping.is_empty() && s.tipping.iter().all(|t| !t.safe));
        assert_eq!(s.recommended, None);
        let l = lying.result.as_ref().unwrap();
        assert!(l.tipping.iter().any(|t| t.safe));
    }
}

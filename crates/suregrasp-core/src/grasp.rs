//! Combining pushing and squeezing: the offset-grasp, squeeze-grasp and push-grasp diagrams
//! (Sections IV "How Can We Include Pushing Information?" and V; Figures 44-46, 58).
//!
//! * **Offset-grasp, plane #1 first (Figure 44b).** Plane #1 pushes for an unknown time, so
//!   plane #2 may arrive at any orientation along the pushing trajectory, from the start phi to
//!   the edge-flat line `xi_k` where the push settles. A move is guaranteed iff that whole
//!   trajectory lies in one squeeze basin; since the basin is an interval holding `xi_k`, that
//!   is iff the start lies in the basin of `xi_k`. So the region is the push-stability region of
//!   `e_k` clipped to the horizontal band of that basin, labelled with the basin's seek line.
//!   Starts where the part rolls forever are rejected (the rolling part passes every basin
//!   boundary).
//! * **Plane #2 first (Figure 45b).** The same diagram in plane #2's own coordinates, mapped to
//!   plane #1's: phi shifted by 180, delta reflected about 90, the pair's features swapped.
//! * **Squeeze-grasp (Figure 46).** The intersection, label by label, of the two.
//! * **Push-grasp (Figure 58).** Each push-stability region of `e_k`, labelled with the seek
//!   line that squeezing from `phi = xi_k` reaches; regions with equal labels merged.
//!
//! Regions live on the `(delta, phi)` cylinder ([`crate::region`]), so regions of one label
//! are intersected and merged directly; only a push region's clip to a basin is done in the
//! region's own unwrapped branch ([`crate::push::PushRegion`]), where a trajectory runs
//! straight to its edge. Under a friction interval the offset-grasp and push-grasp regions come
//! from [`crate::outcomes`].
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, grasp::squeeze_grasp, diagram::{Label, Location}, feature::Feature};
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let d = squeeze_grasp(&tri);
//! // Squeezing straight with plane #1 near e1 grasps e1 against V3 (Figure 2).
//! let Location::Inside(i) = d.locate(90.0, 10.0) else { panic!() };
//! assert_eq!(d.regions[i].label, Label::Grasp { plane1: Feature::Edge(0), plane2: Feature::Vertex(2) });
//! ```

use crate::cof::CofRegion;
use crate::diagram::{Boundary, BoundaryKind, Diagram, DiagramKind, Label, LabelledRegion};
use crate::numeric::{norm360, FrictionAngles};
use crate::part::Part;
use crate::push::{push_stability_regions_under, PushRegion};
use crate::region::Region;
use crate::squeeze::{seek_avoidance_robust, Seek, SeekAvoidance};

// Untouchable edges (Section VII) are honoured through `Ingredients::forbidden`: the push regions
// are cut in `Ingredients::avoiding`, the squeeze stretches here, and under a friction interval
// every walk of `crate::outcomes` fails where it reaches one.

/// Everything the combined diagrams are built from, computed once (the top-level request is
/// [`crate::analysis::Analysis`]).
#[derive(Clone, Debug)]
pub struct Ingredients {
    /// The friction angles, degrees.
    pub friction: FrictionAngles,
    /// Where the COF may be ([`crate::cof`]).
    pub cof: CofRegion,
    /// The push-stability diagram (plane #1), guaranteed for the whole friction interval.
    pub push: Diagram,
    /// Its edge regions, each unwrapped around its edge-flat line.
    pub push_regions: Vec<PushRegion>,
    /// Seek lines, avoidance regions, basins, for every friction of the interval: seek lines
    /// wedge at the lowest, basins are the highest friction's (the smallest).
    pub squeeze: SeekAvoidance,
    /// The same at the lowest friction alone (the same seek lines, the largest basins).
    pub squeeze_lo: SeekAvoidance,
    /// Plane #1 orientations (degrees in `[0, 360)`) at which a finger would lie flat on an
    /// untouchable edge (Section VII: "untouchable object faces"): `xi_k` (plane #1 on `e_k`)
    /// and `xi_k - 180` (plane #2 on it). No move may pass through them.
    pub forbidden: Vec<f64>,
}

impl Ingredients {
    /// Analyse `part` at its friction coefficient.
    pub fn new(part: &Part) -> Ingredients {
        Ingredients::robust(part, FrictionAngles::fixed(part.alpha()))
    }

    /// Analyse `part` for every friction angle of `friction` (degrees, the coefficient fixed
    /// during a motion): robust push flow and squeeze basins, and every combined diagram built
    /// from it holds for the whole interval ([`crate::outcomes`]).
    pub fn robust(part: &Part, friction: FrictionAngles) -> Ingredients {
        Ingredients::under(part, friction, CofRegion::Point)
    }

    /// Analyse `part` for every friction angle of `friction` and every COF in `cof` (validated
    /// against the part: [`CofRegion::validate`]). Squeezing does not involve the COF; pushing
    /// takes each band's extreme rays to the region.
    pub fn under(part: &Part, friction: FrictionAngles, cof: CofRegion) -> Ingredients {
        let (push, push_regions) = push_stability_regions_under(part, friction, &cof);
        let squeeze = seek_avoidance_robust(part, friction);
        let squeeze_lo = if friction.is_fixed() {
            squeeze.clone()
        } else {
            seek_avoidance_robust(part, FrictionAngles::fixed(friction.lo))
        };
        Ingredients {
            friction,
            cof,
            push,
            push_regions,
            squeeze,
            squeeze_lo,
            forbidden: Vec::new(),
        }
    }

    /// `true` when the push flow has indeterminate strips: a friction interval of positive
    /// width, or a COF region. The push-grasp and offset diagrams are then built from outcome
    /// sets ([`crate::outcomes`]); otherwise from the push regions' unions.
    pub fn is_interval(&self) -> bool {
        !self.friction.is_fixed() || !self.cof.is_point()
    }

    /// The same analysis with edges `avoid` (0-based) untouchable: no move may lie a finger
    /// flat on them while pushing, while squeezing, or in the final grasp. (A finger touching
    /// only an end vertex of such an edge is allowed.) Push regions are cut where the push
    /// would pass such an edge-flat orientation; combined regions also where the squeeze would.
    pub fn avoiding(mut self, part: &Part, avoid: &[usize]) -> Ingredients {
        if avoid.is_empty() {
            return self;
        }
        self.forbidden = avoid
            .iter()
            .flat_map(|&k| [norm360(part.xi(k)), norm360(part.xi(k) - 180.0)])
            .collect();
        let mut kept = Vec::new();
        for r in self.push_regions {
            let Some((lo, hi)) = free_interval(&self.forbidden, r.xi) else {
                continue;
            };
            let traps: Vec<_> = r.traps.iter().flat_map(|t| t.clip_phi(lo, hi)).collect();
            if !traps.is_empty() {
                kept.push(PushRegion { traps, ..r });
            }
        }
        // A part that rolls forever passes every orientation: the rolling region goes.
        let regions = kept
            .iter()
            .map(|r| LabelledRegion {
                label: Label::Edge { edge: r.edge },
                final_phi: Some(r.xi),
                region: Region::new(r.traps.clone()),
            })
            .filter(|r| !r.region.is_empty())
            .collect();
        self.push_regions = kept;
        self.push = Diagram::from_regions(self.push.kind, self.push.alpha, regions, Vec::new());
        self
    }

    /// `true` when the closed stretch of orientations between `a` and `b` (the shorter way,
    /// unwrapped as given) holds a forbidden orientation.
    pub(crate) fn crosses_forbidden(&self, a: f64, b: f64) -> bool {
        let (lo, hi) = (a.min(b), a.max(b));
        self.forbidden.iter().any(|&f| {
            let g = lo + norm360(f - lo);
            g <= hi + crate::numeric::ANGLE_TOL_DEG
                || (g - 360.0 - lo).abs() <= crate::numeric::ANGLE_TOL_DEG
        })
    }
}

/// The open interval around `phi` (unwrapped, same branch) free of forbidden orientations, or
/// `None` if `phi` itself is forbidden; `(phi - 360, phi + 360)` when nothing is forbidden.
pub(crate) fn free_interval(forbidden: &[f64], phi: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (phi - 360.0, phi + 360.0);
    for &f in forbidden {
        let d = norm360(f - phi);
        if d <= crate::numeric::ANGLE_TOL_DEG || 360.0 - d <= crate::numeric::ANGLE_TOL_DEG {
            return None;
        }
        hi = hi.min(phi + d);
        lo = lo.max(phi + d - 360.0);
    }
    Some((lo, hi))
}

fn grasp_label(s: &Seek) -> Label {
    Label::Grasp {
        plane1: s.pair.plane1,
        plane2: s.pair.plane2,
    }
}

/// Seek lines as drawn boundaries.
fn seek_lines(sa: &SeekAvoidance) -> Vec<Boundary> {
    sa.seeks
        .iter()
        .flat_map(|s| Boundary::wrapped(BoundaryKind::Seek, [0.0, s.phi], [180.0, s.phi]))
        .collect()
}

/// The seek/avoidance diagram (Figure 42): basins as horizontal bands labelled with their
/// grasp, avoidance regions labelled [`Label::Wedged`].
pub fn seek_avoidance_diagram(part: &Part) -> Diagram {
    seek_avoidance_diagram_with(part, &Ingredients::new(part))
}

/// [`seek_avoidance_diagram`] from a precomputed analysis.
pub fn seek_avoidance_diagram_with(part: &Part, a: &Ingredients) -> Diagram {
    let sa = &a.squeeze;
    let band = |lo: f64, hi: f64| Region::band(0.0, 180.0, lo, hi);
    let mut regions: Vec<LabelledRegion> = sa
        .basins
        .iter()
        .filter_map(|b| {
            let s = &sa.seeks[b.seek];
            // Squeezing runs from the start to the seek line: keep the starts from which that
            // stretch passes no avoided edge.
            let seek_phi = b.lo + norm360(s.phi - b.lo);
            let (flo, fhi) = free_interval(&a.forbidden, seek_phi)?;
            Some(LabelledRegion {
                label: grasp_label(s),
                final_phi: Some(norm360(s.phi)),
                region: band(b.lo.max(flo), b.hi.min(fhi)),
            })
        })
        .collect();
    let mut extra = seek_lines(sa);
    for a in &sa.avoidances {
        // Wedging is guaranteed only where it happens for every friction value; the rest of the
        // avoidance region (possible wedging) bounds the basins but is labelled nothing.
        let mut lines = vec![a.lo, a.hi];
        if let Some((lo, hi)) = a.sure {
            regions.push(LabelledRegion {
                label: Label::Wedged {
                    plane1: a.pair.plane1,
                    plane2: a.pair.plane2,
                },
                final_phi: None,
                region: band(lo, hi),
            });
            lines.extend([lo, hi].into_iter().filter(|&p| p != a.lo && p != a.hi));
        }
        for phi in lines {
            extra.extend(Boundary::wrapped(
                BoundaryKind::Avoidance,
                [0.0, phi],
                [180.0, phi],
            ));
        }
    }
    Diagram {
        kind: DiagramKind::SeekAvoidance,
        alpha: part.alpha(),
        regions,
        boundaries: extra,
    }
}

/// Group `(seek index, region)` pieces by seek line, merging each group.
fn merge_by_seek(sa: &SeekAvoidance, pieces: Vec<(usize, Region)>) -> Vec<LabelledRegion> {
    let mut by: std::collections::BTreeMap<usize, Vec<Region>> = Default::default();
    for (s, r) in pieces {
        if !r.is_empty() {
            by.entry(s).or_default().push(r);
        }
    }
    by.into_iter()
        .map(|(s, rs)| {
            let refs: Vec<&Region> = rs.iter().collect();
            LabelledRegion {
                label: grasp_label(&sa.seeks[s]),
                final_phi: Some(norm360(sa.seeks[s].phi)),
                region: Region::union(&refs),
            }
        })
        .filter(|r| !r.region.is_empty())
        .collect()
}

/// Per seek line, the plane #1-first region: each edge's push region clipped, in its own
/// branch, to the basin around its edge-flat line (a trajectory runs from the start to `xi` in
/// that branch); under a friction interval, [`crate::outcomes::offset_grasp`].
fn offset_pieces(part: &Part, a: &Ingredients) -> Vec<(usize, Region)> {
    if a.is_interval() {
        return crate::outcomes::offset_grasp(part, a);
    }
    let sa = &a.squeeze;
    let mut out = Vec::new();
    for r in &a.push_regions {
        let Some(b) = sa.basin_of(r.xi) else { continue };
        let basin = &sa.basins[b];
        let (lo, hi) = basin.around(r.xi);
        let seek_phi = lo + norm360(sa.seeks[basin.seek].phi - lo);
        if a.crosses_forbidden(r.xi, seek_phi) {
            continue; // squeezing from the settled push would lie a finger on an avoided edge
        }
        let traps = r.traps.iter().flat_map(|t| t.clip_phi(lo, hi)).collect();
        out.push((basin.seek, Region::new(traps)));
    }
    out
}

/// The offset-grasp diagram, plane #1 touching first (Figure 44b).
pub fn offset_grasp(part: &Part) -> Diagram {
    offset_grasp_with(part, &Ingredients::new(part))
}

/// [`offset_grasp`] from a precomputed analysis.
pub fn offset_grasp_with(part: &Part, a: &Ingredients) -> Diagram {
    let regions = merge_by_seek(&a.squeeze, offset_pieces(part, a));
    Diagram::from_regions(
        DiagramKind::OffsetGrasp,
        part.alpha(),
        regions,
        seek_lines(&a.squeeze),
    )
}

/// For each seek line, the same grasp with plane roles swapped, in plane #1 coordinates (the
/// seek at `phi + 180` with the two features exchanged).
fn swapped_seeks(sa: &SeekAvoidance) -> Vec<Option<usize>> {
    let mut by_pair: std::collections::HashMap<_, Vec<usize>> = Default::default();
    for (i, t) in sa.seeks.iter().enumerate() {
        by_pair
            .entry((t.pair.plane1, t.pair.plane2))
            .or_default()
            .push(i);
    }
    sa.seeks
        .iter()
        .map(|seek| {
            let target = norm360(seek.phi + 180.0);
            by_pair
                .get(&(seek.pair.plane2, seek.pair.plane1))?
                .iter()
                .copied()
                .find(|&t| crate::numeric::norm180(sa.seeks[t].phi - target).abs() <= 1e-6)
        })
        .collect()
}

/// Per seek line (plane #1 coordinates), the plane #2-first region: the plane #1-first region
/// of the swapped grasp, seen from plane #1 (Figure 45).
fn offset2_pieces(part: &Part, a: &Ingredients) -> Vec<(usize, Region)> {
    let swapped = swapped_seeks(&a.squeeze);
    offset_pieces(part, a)
        .into_iter()
        .filter_map(|(s, r)| Some((swapped[s]?, r.plane2_to_plane1())))
        .collect()
}

/// The offset-grasp diagram with plane #2 touching first, in plane #1's coordinates (Figure
/// 45b).
pub fn offset_grasp_plane2(part: &Part) -> Diagram {
    offset_grasp_plane2_with(part, &Ingredients::new(part))
}

/// [`offset_grasp_plane2`] from a precomputed analysis.
pub fn offset_grasp_plane2_with(part: &Part, a: &Ingredients) -> Diagram {
    let regions = merge_by_seek(&a.squeeze, offset2_pieces(part, a));
    Diagram::from_regions(
        DiagramKind::OffsetGraspPlane2,
        part.alpha(),
        regions,
        seek_lines(&a.squeeze),
    )
}

/// Every diagram of [`DiagramKind::ALL`], in that order, from one analysis: the same diagrams
/// as the single-kind functions, with the plane #1-first pieces computed once (offset plane
/// #1, offset plane #2 and squeeze-grasp are all made from them; under a friction interval
/// they are the costliest step, [`crate::outcomes::offset_grasp`]).
pub fn all_diagrams_with(part: &Part, a: &Ingredients) -> Vec<Diagram> {
    let sa = &a.squeeze;
    let pieces = offset_pieces(part, a);
    let swapped = swapped_seeks(sa);
    let pieces2: Vec<(usize, Region)> = pieces
        .iter()
        .filter_map(|(s, r)| Some((swapped[*s]?, r.plane2_to_plane1())))
        .collect();
    let one = merge_by_seek(sa, pieces);
    let two = merge_by_seek(sa, pieces2);
    let squeeze = squeeze_from(part, sa, &one, &two);
    let kinds = DiagramKind::ALL;
    let offset = |kind, regions| Diagram::from_regions(kind, part.alpha(), regions, seek_lines(sa));
    let out = vec![
        a.push.clone(),
        seek_avoidance_diagram_with(part, a),
        offset(DiagramKind::OffsetGrasp, one),
        offset(DiagramKind::OffsetGraspPlane2, two),
        squeeze,
        push_grasp_with(part, a),
    ];
    debug_assert!(out.iter().zip(kinds).all(|(d, k)| d.kind == k));
    out
}

/// The squeeze-grasp diagram from the merged plane #1-first and plane #2-first regions.
fn squeeze_from(
    part: &Part,
    sa: &SeekAvoidance,
    one: &[LabelledRegion],
    two: &[LabelledRegion],
) -> Diagram {
    let mut regions = Vec::new();
    for r1 in one {
        if let Some(r2) = two.iter().find(|r2| r2.label == r1.label) {
            let region = r1.region.intersect(&r2.region);
            if !region.is_empty() {
                regions.push(LabelledRegion {
                    label: r1.label,
                    final_phi: r1.final_phi,
                    region,
                });
            }
        }
    }
    Diagram::from_regions(
        DiagramKind::SqueezeGrasp,
        part.alpha(),
        regions,
        seek_lines(sa),
    )
}

/// The squeeze-grasp diagram (Figure 46): moves guaranteed whichever plane touches first.
pub fn squeeze_grasp(part: &Part) -> Diagram {
    squeeze_grasp_with(part, &Ingredients::new(part))
}

/// [`squeeze_grasp`] from a precomputed analysis.
pub fn squeeze_grasp_with(part: &Part, a: &Ingredients) -> Diagram {
    let sa = &a.squeeze;
    let one = merge_by_seek(sa, offset_pieces(part, a));
    let two = merge_by_seek(sa, offset2_pieces(part, a));
    squeeze_from(part, sa, &one, &two)
}

/// The push-grasp diagram (Figure 58): push until settled, then squeeze.
pub fn push_grasp(part: &Part) -> Diagram {
    push_grasp_with(part, &Ingredients::new(part))
}

/// [`push_grasp`] from a precomputed analysis: each edge's push region labelled with the seek
/// line squeezing from its edge-flat line reaches, merged by label (the divergent line between
/// two regions of one label is no boundary); under a friction interval,
/// [`crate::outcomes::push_grasp`].
pub fn push_grasp_with(part: &Part, a: &Ingredients) -> Diagram {
    let sa = &a.squeeze;
    let pieces = if a.is_interval() {
        crate::outcomes::push_grasp(part, a)
    } else {
        let mut pieces = Vec::new();
        for r in &a.push_regions {
            let Some(b) = sa.basin_of(r.xi) else { continue };
            let basin = &sa.basins[b];
            let (lo, _) = basin.around(r.xi);
            let seek_phi = lo + norm360(sa.seeks[basin.seek].phi - lo);
            if a.crosses_forbidden(r.xi, seek_phi) {
                continue;
            }
            pieces.push((basin.seek, Region::new(r.traps.clone())));
        }
        pieces
    };
    let regions = merge_by_seek(sa, pieces);
    Diagram::from_regions(
        DiagramKind::PushGrasp,
        part.alpha(),
        regions,
        seek_lines(sa),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::fixtures::triangle;

    #[test]
    fn squeeze_grasp_is_inside_both_offset_diagrams() {
        let p = triangle();
        let a = Ingredients::new(&p);
        let s = squeeze_grasp_with(&p, &a);
        let o1 = offset_grasp_with(&p, &a);
        let o2 = offset_grasp_plane2_with(&p, &a);
        assert!(!s.regions.is_empty());
        for r in &s.regions {
            let a1 = o1.area_of(r.label);
            let a2 = o2.area_of(r.label);
            assert!(r.region.area() <= a1.min(a2) + 1e-6);
        }
    }

    #[test]
    fn push_grasp_covers_only_settling_pushes() {
        let p = triangle();
        let a = Ingredients::new(&p);
        let pg = push_grasp_with(&p, &a);
        let total: f64 = pg.regions.iter().map(|r| r.region.area()).sum();
        assert!(total <= 180.0 * 360.0 + 1e-6);
        assert!(total > 0.0);
    }
}

//! Contact pairs: which features the two parallel squeezing planes can touch at once
//! (Section IV, "Where Can the Squeezing Planes Contact the Polygon?", Figures 30-33).
//!
//! Plane #1 at orientation `phi` touches the feature of its first-contact band (push's bands,
//! Figure 10); plane #2, at `phi + 180`, touches the feature of the band holding `phi + 180`.
//! Overlaying the two sets of edge-flat lines (plane #2's shifted by 180 degrees, Figure 32)
//! partitions the phi circle into open intervals of (V-V) pairs and points of (E-V), (V-E) and
//! (E-E) pairs (antipodal pairs; rotating-calipers order). There are at most `2n` of each.
//!
//! A (V-V) pair's interval is its realizable range `(phi_min, phi_max)` (Figure 40):
//! `phi_min = max(xi_i, xi_j - 180)`, `phi_max = min(xi_{i-1}, xi_{j-1} - 180)`.
//!
//! # Examples
//!
//! ```
//! use suregrasp_core::{part::Part, contact_pairs::contact_pairs, feature::Feature};
//! let (rect, _) = Part::new("rect", &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None, 0.25).unwrap();
//! let pairs = contact_pairs(&rect);
//! // A rectangle: 4 (E-E) points (each edge against its opposite) and 4 (V-V) intervals.
//! assert_eq!(pairs.iter().filter(|p| p.is_point()).count(), 4);
//! assert_eq!(pairs.len(), 8);
//! assert_eq!(pairs[0].plane1, Feature::Edge(0));
//! assert_eq!(pairs[0].plane2, Feature::Edge(2));
//! ```

use crate::feature::Feature;
use crate::numeric::{norm360, ANGLE_TOL_DEG};
use crate::part::Part;
use crate::push::bands;
use serde::Serialize;

/// Two features touched at once, plane #1's first, over a range of plane #1 orientations.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct ContactPair {
    /// Feature against plane #1.
    pub plane1: Feature,
    /// Feature against plane #2.
    pub plane2: Feature,
    /// Lowest plane #1 orientation (degrees, in `[0, 360]`).
    pub phi_min: f64,
    /// Highest; equal to `phi_min` for a pair with an edge (an edge-flat line).
    pub phi_max: f64,
}

impl ContactPair {
    /// `true` for (E-V), (V-E), (E-E) pairs, which exist only at one orientation.
    pub fn is_point(&self) -> bool {
        matches!(self.plane1, Feature::Edge(_)) || matches!(self.plane2, Feature::Edge(_))
    }
}

/// All contact pairs of `part`, in ascending phi from 0 (points and intervals interleaved).
pub fn contact_pairs(part: &Part) -> Vec<ContactPair> {
    let b = bands(part);
    let n = b.len();
    // Edge-flat points of plane #1 (band i's bottom edge) and of plane #2 (shifted by 180),
    // sorted together; a plane-1 point and a plane-2 point at the same phi are one (E-E) pair.
    let mut raw: Vec<(f64, Option<usize>, Option<usize>)> = Vec::with_capacity(2 * n);
    for (i, band) in b.iter().enumerate() {
        raw.push((band.lo, Some(edge_at(n, i)), None));
        let mut x = norm360(band.lo - 180.0);
        if 360.0 - x <= ANGLE_TOL_DEG {
            x = 0.0;
        }
        raw.push((x, None, Some(edge_at(n, i))));
    }
    raw.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut pts: Vec<(f64, Option<usize>, Option<usize>)> = Vec::with_capacity(2 * n);
    for p in raw {
        if let Some(last) = pts.last_mut() {
            let mergeable = (p.0 - last.0).abs() <= ANGLE_TOL_DEG
                && (last.1.is_none() != p.1.is_none())
                && (last.2.is_none() != p.2.is_none());
            if mergeable {
                last.1 = last.1.or(p.1);
                last.2 = last.2.or(p.2);
                continue;
            }
        }
        pts.push(p);
    }
    let vertex1 = |phi: f64| Feature::Vertex(b[band_index(&b, phi)].vertex);
    let vertex2 = |phi: f64| Feature::Vertex(b[band_index(&b, norm360(phi + 180.0))].vertex);
    let mut out = Vec::with_capacity(2 * pts.len());
    for (k, &(phi, e1, e2)) in pts.iter().enumerate() {
        let f1 = e1.map(Feature::Edge).unwrap_or_else(|| vertex1(phi));
        let f2 = e2.map(Feature::Edge).unwrap_or_else(|| vertex2(phi));
        out.push(ContactPair {
            plane1: f1,
            plane2: f2,
            phi_min: phi,
            phi_max: phi,
        });
        let next = pts.get(k + 1).map_or(360.0, |p| p.0);
        if next - phi > ANGLE_TOL_DEG {
            let mid = 0.5 * (phi + next);
            out.push(ContactPair {
                plane1: vertex1(mid),
                plane2: vertex2(mid),
                phi_min: phi,
                phi_max: next,
            });
        }
    }
    out
}

/// The edge at the bottom of ascending band `i`.
fn edge_at(n: usize, i: usize) -> usize {
    (n - i) % n
}

/// Index of the ascending band holding `phi` in `[0, 360)`.
fn band_index(b: &[crate::push::Band], phi: f64) -> usize {
    b.partition_point(|band| band.lo <= phi).saturating_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_pairs_cover_the_circle_in_order() {
        let (t, _) = Part::new(
            "t",
            &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]],
            Some([2.6, 1.0]),
            0.25,
        )
        .unwrap();
        let pairs = contact_pairs(&t);
        // 3 plane-1 edge points, 3 plane-2 edge points, 6 (V-V) intervals.
        assert_eq!(pairs.len(), 12);
        let mut at = 0.0;
        for p in &pairs {
            assert!((p.phi_min - at).abs() < 1e-9);
            at = p.phi_max;
        }
        assert!((at - 360.0).abs() < 1e-9);
        // The paper's Figure 32: plane #1 on V3 can meet V1, e1 and V2 on plane #2.
        let with_v3: Vec<Feature> = pairs
            .iter()
            .filter(|p| p.plane1 == Feature::Vertex(2))
            .map(|p| p.plane2)
            .collect();
        assert_eq!(
            with_v3,
            vec![Feature::Vertex(1), Feature::Edge(0), Feature::Vertex(0)]
        );
    }
}

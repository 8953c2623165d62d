//! The centre of friction known only to a region (the paper's `U_COF`, which Section VI names
//! and defers): a disk or a convex polygon that holds the true COF, wherever in it.
//!
//! **What pushing needs of it.** In vertex band `V` the rotation boundary is
//! `T_V = clamp(delta + phi_c - 90, phi_c - alpha, phi_c + alpha)` ([`crate::push`]), and the
//! COF enters only through `phi_c = beta_c + 90`, `beta_c` being the clockwise angle of the
//! ray from `V` to the COF. `T_V` is nondecreasing in `phi_c`, so over a region the boundary
//! lies between its values at the two extreme rays from `V` to the region (the tangents to a
//! disk, the outermost vertices of a polygon): [`CofRegion::ray_offsets`]. The robust flow of a
//! band is then the friction interval's with `phi_c` taken at the low ray for "surely down"
//! and at the high ray for "surely up" ([`crate::push::Band`]).
//!
//! **Exact where a band decides alone.** A push-stability region (Figure 23) needs, for every
//! COF, the flow down above the edge and up below it in each band it spans: conditions on one
//! band each, so taking each band's extremes separately is exact. The walks of
//! [`crate::outcomes`] (push-grasp, offset-grasp) chain several bands, whose extreme rays come
//! from different points of the region; treating them separately is sound (it allows every
//! combination, a superset of the real ones) but can lose moves: the tests measure how many.
//! Squeezing does not involve the COF (Section IV).
//!
//! **Balance** ([`crate::decision`]) is taken at the worst COF of the region.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::cof::CofRegion;
//! use suregrasp_core::part::Part;
//! let (tri, _) = Part::new("triangle", &[[0.0, 0.0], [10.0, 0.0], [3.0, 2.5]], Some([2.6, 1.0]), 0.25).unwrap();
//! let disk = CofRegion::Disk { center: [2.6, 1.0], radius: 0.3 };
//! disk.validate(&tri).unwrap();
//! // Seen from V1 = (0, 0), 2.78 away, the disk spans asin(0.3 / 2.79) = 6.18 degrees each way.
//! let (lo, hi) = disk.ray_offsets(tri.cof(), tri.vertex(0));
//! assert!((hi - 6.182).abs() < 1e-3 && (lo + 6.182).abs() < 1e-3);
//! // A disk reaching past e1 (y = 0) leaves the part.
//! assert!(CofRegion::Disk { center: [2.6, 1.0], radius: 1.2 }.validate(&tri).is_err());
//! ```

use crate::numeric::{cw_angle, norm180, orient, Orientation, BOUNDARY_REL_TOL};
use crate::part::Part;
use serde::Serialize;

/// Where the centre of friction may be, in the part's input coordinates.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum CofRegion {
    /// Exactly the part's COF ([`Part::cof`]).
    Point,
    /// Anywhere in the closed disk.
    Disk {
        /// Its centre.
        center: [f64; 2],
        /// Its radius (0 is the centre alone).
        radius: f64,
    },
    /// Anywhere in the closed convex polygon (either winding).
    Polygon {
        /// Its vertices.
        vertices: Vec<[f64; 2]>,
    },
}

/// Why a COF region cannot be used for a part; `field` names the part-file field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct CofRegionError {
    /// `cof.radius`, `cof.center` or `cof.polygon`.
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

fn err(field: &'static str, message: String) -> CofRegionError {
    CofRegionError { field, message }
}

impl CofRegion {
    /// `true` when the region has no extent: [`CofRegion::Point`], or a disk of radius 0.
    pub fn is_point(&self) -> bool {
        match self {
            CofRegion::Point => true,
            CofRegion::Disk { radius, .. } => *radius == 0.0,
            CofRegion::Polygon { .. } => false,
        }
    }

    /// The region's reference point: the disk's centre, the polygon's area centroid; `None`
    /// for [`CofRegion::Point`] (the part's COF).
    pub fn center(&self) -> Option<[f64; 2]> {
        match self {
            CofRegion::Point => None,
            CofRegion::Disk { center, .. } => Some(*center),
            CofRegion::Polygon { vertices } => Some(centroid(vertices)),
        }
    }

    /// Check the region against `part`: finite, a disk's radius nonnegative, a polygon convex
    /// with positive area, the part's COF inside the region, and the region strictly inside
    /// the part (at least `BOUNDARY_REL_TOL` times its size from every edge line: the rotation
    /// rule needs the COF inside, Section III).
    ///
    /// # Errors
    ///
    /// [`CofRegionError`] naming the field and the problem.
    pub fn validate(&self, part: &Part) -> Result<(), CofRegionError> {
        let finite = |p: [f64; 2]| p[0].is_finite() && p[1].is_finite();
        let n = part.len();
        let size = diameter(part.vertices());
        // Signed distance of `p` inside edge k's line (positive inside: the part is
        // counter-clockwise in the paper's numbering).
        let inside = |k: usize, p: [f64; 2]| {
            let (a, b) = (part.vertex(k), part.vertex(k + 1));
            let e = [b[0] - a[0], b[1] - a[1]];
            ((p[1] - a[1]) * e[0] - (p[0] - a[0]) * e[1]) / e[0].hypot(e[1])
        };
        let edge_name = |k: usize| {
            format!(
                "e{} (input vertices {}-{})",
                k + 1,
                part.input_index(k),
                part.input_index((k + 1) % n)
            )
        };
        match self {
            CofRegion::Point => Ok(()),
            CofRegion::Disk { center, radius } => {
                if !finite(*center) {
                    return Err(err(
                        "cof.center",
                        format!("the centre {center:?} is not finite"),
                    ));
                }
                if !(radius.is_finite() && *radius >= 0.0) {
                    return Err(err(
                        "cof.radius",
                        format!("the radius must be a finite number >= 0, not {radius}"),
                    ));
                }
                for k in 0..n {
                    let d = inside(k, *center);
                    if d - radius <= BOUNDARY_REL_TOL * size {
                        return Err(err(
                            if d <= 0.0 { "cof.center" } else { "cof.radius" },
                            format!(
                                "the COF disk (centre ({}, {}), radius {radius}) reaches edge {}: it is {} from the edge's line; the COF must lie strictly inside the part",
                                center[0], center[1], edge_name(k), d
                            ),
                        ));
                    }
                }
                let c = part.cof();
                if (c[0] - center[0]).hypot(c[1] - center[1]) > radius * (1.0 + 1e-12) {
                    return Err(err(
                        "cof.center",
                        format!("the part's COF ({}, {}) lies outside the disk", c[0], c[1]),
                    ));
                }
                Ok(())
            }
            CofRegion::Polygon { vertices } => {
                if vertices.len() < 3 {
                    return Err(err(
                        "cof.polygon",
                        format!(
                            "a COF polygon needs at least 3 vertices, not {}",
                            vertices.len()
                        ),
                    ));
                }
                if let Some(i) = vertices.iter().position(|&p| !finite(p)) {
                    return Err(err(
                        "cof.polygon",
                        format!("vertex {i} {:?} is not finite", vertices[i]),
                    ));
                }
                let m = vertices.len();
                let mut sense = None;
                for i in 0..m {
                    let o = orient(vertices[i], vertices[(i + 1) % m], vertices[(i + 2) % m]);
                    match (o, sense) {
                        (Orientation::Collinear, _) => {}
                        (o, None) => sense = Some(o),
                        (o, Some(s)) if o != s => {
                            return Err(err(
                                "cof.polygon",
                                format!(
                                "the polygon is not convex (it turns the other way at vertex {})",
                                (i + 1) % m
                            ),
                            ))
                        }
                        _ => {}
                    }
                }
                if sense.is_none() || signed_area(vertices).abs() <= 1e-12 * size * size {
                    return Err(err(
                        "cof.polygon",
                        "the polygon has no area (its vertices are collinear)".into(),
                    ));
                }
                if signed_area(vertices).abs() * 2.0 < winding_area(vertices) * (1.0 - 1e-9) {
                    return Err(err(
                        "cof.polygon",
                        "the polygon winds round more than once".into(),
                    ));
                }
                for (i, &p) in vertices.iter().enumerate() {
                    for k in 0..n {
                        let d = inside(k, p);
                        if d <= BOUNDARY_REL_TOL * size {
                            return Err(err(
                                "cof.polygon",
                                format!(
                                    "vertex {i} ({}, {}) of the COF polygon is not strictly inside the part (edge {}); the COF must lie strictly inside",
                                    p[0], p[1], edge_name(k)
                                ),
                            ));
                        }
                    }
                }
                let c = part.cof();
                if !contains(vertices, c) {
                    return Err(err(
                        "cof.polygon",
                        format!(
                            "the part's COF ({}, {}) lies outside the polygon",
                            c[0], c[1]
                        ),
                    ));
                }
                Ok(())
            }
        }
    }

    /// The clockwise angles (degrees) of the extreme rays from `from` to the region, relative
    /// to the ray from `from` to `cof` (a point of the region): `(lo, hi)` with `lo <= 0 <= hi`.
    /// The region must not hold `from` ([`CofRegion::validate`] keeps it inside the part, away
    /// from every vertex).
    pub fn ray_offsets(&self, cof: [f64; 2], from: [f64; 2]) -> (f64, f64) {
        let to = |p: [f64; 2]| [p[0] - from[0], p[1] - from[1]];
        let reference = to(cof);
        let off = |p: [f64; 2]| norm180(cw_angle(reference, to(p)));
        match self {
            CofRegion::Point => (0.0, 0.0),
            CofRegion::Disk { center, radius } => {
                let d = to(*center);
                let dist = d[0].hypot(d[1]);
                let half = (radius / dist).clamp(0.0, 1.0).asin().to_degrees();
                let c = off(*center);
                ((c - half).min(0.0), (c + half).max(0.0))
            }
            CofRegion::Polygon { vertices } => vertices
                .iter()
                .map(|&p| off(p))
                .fold((0.0_f64, 0.0_f64), |(lo, hi), o| (lo.min(o), hi.max(o))),
        }
    }

    /// The range of the COF's projection parameter onto the segment `a -> b` (0 at `a`, 1 at
    /// `b`) over the region, given the part's `cof`.
    pub fn projection_range(&self, cof: [f64; 2], a: [f64; 2], b: [f64; 2]) -> (f64, f64) {
        let e = [b[0] - a[0], b[1] - a[1]];
        let len2 = e[0] * e[0] + e[1] * e[1];
        let t = |p: [f64; 2]| ((p[0] - a[0]) * e[0] + (p[1] - a[1]) * e[1]) / len2;
        match self {
            CofRegion::Point => (t(cof), t(cof)),
            CofRegion::Disk { center, radius } => {
                let (tc, r) = (t(*center), radius / len2.sqrt());
                (tc - r, tc + r)
            }
            CofRegion::Polygon { vertices } => vertices
                .iter()
                .map(|&p| t(p))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                }),
        }
    }

    /// Points of the region for checks and drawings: the centre (or centroid), and `k` points
    /// on the boundary (a polygon's vertices and points along its sides).
    pub fn sample_boundary(&self, cof: [f64; 2], k: usize) -> Vec<[f64; 2]> {
        match self {
            CofRegion::Point => vec![cof],
            CofRegion::Disk { center, radius } => std::iter::once(*center)
                .chain((0..k).map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / k as f64;
                    [center[0] + radius * a.cos(), center[1] + radius * a.sin()]
                }))
                .collect(),
            CofRegion::Polygon { vertices } => {
                let m = vertices.len();
                let per = k.div_ceil(m).max(1);
                let mut out = vec![centroid(vertices)];
                for i in 0..m {
                    let (a, b) = (vertices[i], vertices[(i + 1) % m]);
                    for j in 0..per {
                        let s = j as f64 / per as f64;
                        out.push([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
                    }
                }
                out
            }
        }
    }

    /// A point of the region from two numbers in `[0, 1)` (uniform in area).
    pub fn point_at(&self, cof: [f64; 2], u: f64, v: f64) -> [f64; 2] {
        match self {
            CofRegion::Point => cof,
            CofRegion::Disk { center, radius } => {
                let (r, a) = (radius * u.sqrt(), std::f64::consts::TAU * v);
                [center[0] + r * a.cos(), center[1] + r * a.sin()]
            }
            CofRegion::Polygon { vertices } => {
                // A fan from vertex 0, a triangle picked by area, a uniform point in it.
                let m = vertices.len();
                let tri = |i: usize| {
                    0.5 * crate::numeric::cross3(vertices[0], vertices[i], vertices[i + 1]).abs()
                };
                let total: f64 = (1..m - 1).map(tri).sum();
                let mut pick = u * total;
                let mut i = 1;
                while i < m - 2 && pick > tri(i) {
                    pick -= tri(i);
                    i += 1;
                }
                let s = (pick / tri(i)).clamp(0.0, 1.0);
                let (mut a, mut b) = (s, v);
                if a + b > 1.0 {
                    (a, b) = (1.0 - a, 1.0 - b);
                }
                let (p0, p1, p2) = (vertices[0], vertices[i], vertices[i + 1]);
                [
                    p0[0] + a * (p1[0] - p0[0]) + b * (p2[0] - p0[0]),
                    p0[1] + a * (p1[1] - p0[1]) + b * (p2[1] - p0[1]),
                ]
            }
        }
    }
}

/// `COF within R of (x, y)`, `COF anywhere in the polygon (x, y), ...`; `COF known` for
/// [`CofRegion::Point`].
impl std::fmt::Display for CofRegion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CofRegion::Point => write!(f, "COF known"),
            CofRegion::Disk { center, radius } => {
                write!(f, "COF within {radius} of ({}, {})", center[0], center[1])
            }
            CofRegion::Polygon { vertices } => {
                let pts: Vec<String> = vertices
                    .iter()
                    .map(|p| format!("({}, {})", p[0], p[1]))
                    .collect();
                write!(f, "COF anywhere in the polygon {}", pts.join(" "))
            }
        }
    }
}

fn signed_area(v: &[[f64; 2]]) -> f64 {
    let m = v.len();
    0.5 * (0..m)
        .map(|i| v[i][0] * v[(i + 1) % m][1] - v[(i + 1) % m][0] * v[i][1])
        .sum::<f64>()
}

/// The sum of the fan triangles' unsigned areas about vertex 0, doubled: twice the area for a
/// simple convex polygon, more for one that winds round twice.
fn winding_area(v: &[[f64; 2]]) -> f64 {
    (1..v.len() - 1)
        .map(|i| crate::numeric::cross3(v[0], v[i], v[i + 1]).abs())
        .sum()
}

fn centroid(v: &[[f64; 2]]) -> [f64; 2] {
    let m = v.len();
    let (mut cx, mut cy, mut a2) = (0.0, 0.0, 0.0);
    for i in 0..m {
        let (p, q) = (v[i], v[(i + 1) % m]);
        let w = p[0] * q[1] - q[0] * p[1];
        cx += (p[0] + q[0]) * w;
        cy += (p[1] + q[1]) * w;
        a2 += w;
    }
    [cx / (3.0 * a2), cy / (3.0 * a2)]
}

/// `p` in the closed convex polygon `v` (either winding), with a relative slack for rounding.
fn contains(v: &[[f64; 2]], p: [f64; 2]) -> bool {
    let m = v.len();
    let s = signed_area(v).signum();
    let size = diameter(v);
    (0..m).all(|i| {
        let (a, b) = (v[i], v[(i + 1) % m]);
        let e = [b[0] - a[0], b[1] - a[1]];
        let d = s * ((p[1] - a[1]) * e[0] - (p[0] - a[0]) * e[1]) / e[0].hypot(e[1]);
        d >= -1e-12 * size
    })
}

fn diameter(v: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in v {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::triangle;

    #[test]
    fn a_polygon_sees_its_outermost_vertices() {
        let tri = triangle();
        let sq = CofRegion::Polygon {
            vertices: vec![[2.4, 0.8], [2.8, 0.8], [2.8, 1.2], [2.4, 1.2]],
        };
        sq.validate(&tri).unwrap();
        let from = tri.vertex(0);
        let (lo, hi) = sq.ray_offsets(tri.cof(), from);
        let off = |p: [f64; 2]| norm180(cw_angle(tri.cof(), p)); // (from is the origin)
        let all: Vec<f64> = [[2.4, 0.8], [2.8, 0.8], [2.8, 1.2], [2.4, 1.2]]
            .iter()
            .map(|&p| off(p))
            .collect();
        let want = all
            .iter()
            .fold((0.0_f64, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        assert_eq!((lo, hi), want);
        assert!(lo < -1.0 && hi > 1.0);
    }

    #[test]
    fn regions_that_leave_the_part_name_the_field() {
        let tri = triangle();
        let e = CofRegion::Disk {
            center: [2.6, 1.0],
            radius: -1.0,
        }
        .validate(&tri)
        .unwrap_err();
        assert_eq!(e.field, "cof.radius");
        let e = CofRegion::Disk {
            center: [20.0, 1.0],
            radius: 0.1,
        }
        .validate(&tri)
        .unwrap_err();
        assert_eq!(e.field, "cof.center");
        let e = CofRegion::Polygon {
            vertices: vec![[2.4, 0.8], [2.8, 0.8], [2.8, -0.2]],
        }
        .validate(&tri)
        .unwrap_err();
        assert_eq!(e.field, "cof.polygon");
        assert!(e.message.contains("vertex 2"), "{}", e.message);
        // A bow tie is not convex.
        let e = CofRegion::Polygon {
            vertices: vec![[2.4, 0.8], [2.8, 1.2], [2.8, 0.8], [2.4, 1.2]],
        }
        .validate(&tri)
        .unwrap_err();
        assert!(e.message.contains("not convex"), "{}", e.message);
        // The part's own COF must be in the region.
        let e = CofRegion::Disk {
            center: [3.0, 1.0],
            radius: 0.2,
        }
        .validate(&tri)
        .unwrap_err();
        assert!(e.message.contains("outside the disk"), "{}", e.message);
    }

    #[test]
    fn sampled_points_lie_in_the_region() {
        let tri = triangle();
        let regions = [
            CofRegion::Disk {
                center: [2.6, 1.0],
                radius: 0.3,
            },
            CofRegion::Polygon {
                vertices: vec![[2.2, 0.7], [3.0, 0.8], [2.7, 1.3]],
            },
        ];
        for r in regions {
            for i in 0..50 {
                let p = r.point_at(
                    tri.cof(),
                    (i as f64 * 0.618) % 1.0,
                    (i as f64 * 0.377) % 1.0,
                );
                let (lo, hi) = r.ray_offsets(tri.cof(), tri.vertex(1));
                let o = norm180(cw_angle(
                    [tri.cof()[0] - 10.0, tri.cof()[1]],
                    [p[0] - 10.0, p[1]],
                ));
                assert!(o >= lo - 1e-9 && o <= hi + 1e-9, "{o} not in [{lo}, {hi}]");
            }
        }
    }
}

//! Small planar helpers: the 2-D convex hull, polygon area and distances.
//!
//! Hand-written because parry3d exports no 2-D hull in its 3-D build (its `convex_hull2` is
//! crate-private there) and `suregrasp-core`'s hull is private to its `Part`; the hull is
//! Andrew's monotone chain on Shewchuk's exact orientation predicate (the `robust` crate, as in
//! the core), so collinear points are dropped exactly, not by a tolerance.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::geom2::{area, convex_hull};
//! let h = convex_hull(&[[0.0, 0.0], [2.0, 0.0], [1.0, 0.5], [2.0, 1.0], [0.0, 1.0], [1.0, 1.0]]);
//! assert_eq!(h, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
//! assert_eq!(area(&h), 2.0);
//! ```

use robust::{orient2d, Coord};

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    orient2d(
        Coord { x: a[0], y: a[1] },
        Coord { x: b[0], y: b[1] },
        Coord { x: c[0], y: c[1] },
    )
}

/// The convex hull, counter-clockwise, starting at the lowest-x (then lowest-y) point, without
/// collinear or repeated points. Fewer than three points come back as they are (deduplicated).
pub fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    convex_hull_indices(points)
        .into_iter()
        .map(|i| points[i])
        .collect()
}

/// [`convex_hull`] as indices into `points` (of repeated points, the first in sorted order).
pub fn convex_hull_indices(points: &[[f64; 2]]) -> Vec<usize> {
    let mut p: Vec<usize> = (0..points.len()).collect();
    p.sort_by(|&a, &b| {
        let (a, b) = (points[a], points[b]);
        a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1]))
    });
    p.dedup_by(|a, b| points[*a] == points[*b]);
    if p.len() < 3 {
        return p;
    }
    let turn =
        |h: &[usize], q: usize| orient(points[h[h.len() - 2]], points[h[h.len() - 1]], points[q]);
    let mut lower: Vec<usize> = Vec::new();
    for &q in &p {
        while lower.len() >= 2 && turn(&lower, q) <= 0.0 {
            lower.pop();
        }
        lower.push(q);
    }
    let mut upper: Vec<usize> = Vec::new();
    for &q in p.iter().rev() {
        while upper.len() >= 2 && turn(&upper, q) <= 0.0 {
            upper.pop();
        }
        upper.push(q);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Signed area (positive counter-clockwise).
pub fn area(poly: &[[f64; 2]]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}

/// Area centroid of a counter-clockwise polygon with positive area.
pub fn centroid(poly: &[[f64; 2]]) -> [f64; 2] {
    let n = poly.len();
    let (mut cx, mut cy, mut a2) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let c = a[0] * b[1] - a[1] * b[0];
        a2 += c;
        cx += (a[0] + b[0]) * c;
        cy += (a[1] + b[1]) * c;
    }
    [cx / (3.0 * a2), cy / (3.0 * a2)]
}

/// Signed distance of `p` from the line through the edge `a -> b` of a counter-clockwise
/// polygon: positive outside (to the right of the edge), negative inside.
pub fn edge_distance(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = (dx * dx + dy * dy).sqrt();
    ((p[0] - a[0]) * dy - (p[1] - a[1]) * dx) / len
}

/// Distance of `p` from the segment `a b`.
pub fn segment_distance(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
    (qx * qx + qy * qy).sqrt()
}

/// How far `p` lies inside a convex counter-clockwise polygon: the distance to its boundary,
/// positive inside, negative outside (minus the largest edge-line distance).
pub fn inside_margin(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| -edge_distance(poly[i], poly[(i + 1) % n], p))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_of_collinear_points_is_their_ends() {
        let h = convex_hull(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [0.5, 0.5]]);
        assert_eq!(h, vec![[0.0, 0.0], [2.0, 2.0]]);
    }

    #[test]
    fn margins_and_distances_of_a_unit_square() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!((inside_margin(&sq, [0.25, 0.5]) - 0.25).abs() < 1e-15);
        assert!((inside_margin(&sq, [1.5, 0.5]) + 0.5).abs() < 1e-15);
        assert!((segment_distance([0.0, 0.0], [1.0, 0.0], [2.0, 1.0]) - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(centroid(&sq), [0.5, 0.5]);
        assert_eq!(edge_distance([0.0, 0.0], [1.0, 0.0], [0.3, -2.0]), 2.0);
    }
}

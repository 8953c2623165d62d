//! Drawing huge parts: fewer vertices, the same picture.
//!
//! A part with more than [`HUGE`] vertices has thousands of regions and boundary segments far
//! below a pixel; drawn exactly, its twelve SVGs run to hundreds of megabytes (a random
//! 10^4-gon: 63 MB) for nothing visible. Its drawings are therefore simplified, only in screen
//! space and only for drawing (the analysis and the JSON are never touched):
//!
//! * every outline (region polygons, the part, its final-configuration sketches) is reduced
//!   with Ramer-Douglas-Peucker at [`TOL_PX`]: every vertex left out lies within that distance
//!   of the line drawn;
//! * boundary segments of one kind are joined end to start into polylines, each reduced the
//!   same way, and drawn as one path per kind;
//! * edge-flat lines closer than [`TOL_PX`] to the previous one drawn are left out;
//! * the part's edges are drawn as one outline, not one coloured line each (at well under a
//!   pixel per edge the colours cannot be told apart).
//! * regions of one fill are drawn as one path, without tooltips (regions do not overlap, so
//!   the union draws the same; no pointer can find a sub-pixel region).
//!
//! The drawing says so in a note under the plot. Parts up to [`HUGE`] vertices are drawn
//! exactly as before.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability};
//! let pts: Vec<[f64; 2]> = (0..2500)
//!     .map(|k| { let a = k as f64 * std::f64::consts::TAU / 2500.0; [3.0 * a.cos(), 2.0 * a.sin()] })
//!     .collect();
//! let (p, _) = Part::new("ellipse", &pts, None, 0.3).unwrap();
//! let svg = suregrasp_render::diagram_svg(&p, &push_stability(&p));
//! assert!(svg.contains("class=\"simplified-note\""));
//! assert!(svg.len() < 2_000_000);
//! ```

/// Parts with more vertices than this get simplified drawings.
pub const HUGE: usize = 2000;

/// The largest distance (px at the SVG's own size) from a vertex left out to the line drawn.
pub(crate) const TOL_PX: f64 = 0.05;

/// The note drawn on a simplified picture.
pub(crate) fn note(n: usize) -> String {
    format!(
        "drawing simplified for a part of {n} vertices (every outline within {TOL_PX} px; the JSON has the exact geometry)"
    )
}

/// Distance from `p` to the segment `a b`.
fn distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Ramer-Douglas-Peucker on an open polyline, keeping both ends; iterative (no recursion
/// depth to overflow on 10^5 points).
pub(crate) fn polyline(pts: &[[f64; 2]], tol: f64) -> Vec<[f64; 2]> {
    let n = pts.len();
    if n <= 2 {
        return pts.to_vec();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0, n - 1)];
    while let Some((i, j)) = stack.pop() {
        let (mut far, mut dmax) = (i, 0.0);
        for k in i + 1..j {
            let d = distance(pts[k], pts[i], pts[j]);
            if d > dmax {
                (far, dmax) = (k, d);
            }
        }
        if dmax > tol {
            keep[far] = true;
            stack.push((i, far));
            stack.push((far, j));
        }
    }
    pts.iter()
        .zip(&keep)
        .filter(|(_, &k)| k)
        .map(|(p, _)| *p)
        .collect()
}

/// Ramer-Douglas-Peucker on a closed polygon: split at its first vertex and the vertex
/// farthest from it, reduce both halves. At least three vertices are kept.
pub(crate) fn polygon(pts: &[[f64; 2]], tol: f64) -> Vec<[f64; 2]> {
    let n = pts.len();
    if n <= 4 {
        return pts.to_vec();
    }
    let far = (1..n)
        .max_by(|&a, &b| {
            let da = (pts[a][0] - pts[0][0]).hypot(pts[a][1] - pts[0][1]);
            let db = (pts[b][0] - pts[0][0]).hypot(pts[b][1] - pts[0][1]);
            da.total_cmp(&db)
        })
        .unwrap_or(1);
    let mut out = polyline(&pts[..=far], tol);
    let mut back: Vec<[f64; 2]> = pts[far..].to_vec();
    back.push(pts[0]);
    let back = polyline(&back, tol);
    out.extend_from_slice(&back[1..back.len() - 1]);
    if out.len() < 3 {
        return pts.to_vec();
    }
    out
}

/// Segments joined into polylines where one ends exactly where the next begins (in the given
/// order, the way outlines and sweeps produce them), each then reduced.
pub(crate) fn chains(segs: &[([f64; 2], [f64; 2])], tol: f64) -> Vec<Vec<[f64; 2]>> {
    let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    for &(a, b) in segs {
        if current.last() != Some(&a) {
            if current.len() >= 2 {
                out.push(polyline(&current, tol));
            }
            current = vec![a];
        }
        current.push(b);
    }
    if current.len() >= 2 {
        out.push(polyline(&current, tol));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every input vertex lies within `tol` of the simplified closed outline.
    fn within(orig: &[[f64; 2]], simple: &[[f64; 2]], tol: f64) -> bool {
        orig.iter().all(|&p| {
            (0..simple.len())
                .any(|k| distance(p, simple[k], simple[(k + 1) % simple.len()]) <= tol + 1e-12)
        })
    }

    #[test]
    fn a_fine_circle_keeps_its_shape_with_far_fewer_vertices() {
        let pts: Vec<[f64; 2]> = (0..20_000)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 20_000.0;
                [150.0 + 100.0 * a.cos(), 150.0 + 100.0 * a.sin()]
            })
            .collect();
        let s = polygon(&pts, TOL_PX);
        assert!(s.len() < 400, "{}", s.len());
        assert!(s.len() > 50, "{}", s.len());
        assert!(within(&pts, &s, TOL_PX));
    }

    #[test]
    fn corners_stay_and_straight_runs_go() {
        // A square with 100 points per side: only the corners matter.
        let mut pts = Vec::new();
        for side in 0..4 {
            for i in 0..100 {
                let t = i as f64 / 100.0;
                pts.push(match side {
                    0 => [t, 0.0],
                    1 => [1.0, t],
                    2 => [1.0 - t, 1.0],
                    _ => [0.0, 1.0 - t],
                });
            }
        }
        let s = polygon(&pts, 1e-9);
        assert_eq!(s.len(), 4, "{s:?}");
        assert!(within(&pts, &s, 1e-9));
    }

    #[test]
    fn chains_join_only_touching_segments() {
        let segs = [
            ([0.0, 0.0], [1.0, 0.0]),
            ([1.0, 0.0], [2.0, 0.0]),
            ([5.0, 5.0], [6.0, 6.0]),
        ];
        let c = chains(&segs, 0.01);
        assert_eq!(
            c,
            vec![vec![[0.0, 0.0], [2.0, 0.0]], vec![[5.0, 5.0], [6.0, 6.0]]]
        );
    }
}

//! The part's real outline beside its convex hull.
//!
//! The analysis works on the hull ([`Part`] keeps only the hull's vertices and their input
//! indices), so a non-convex part drawn from the `Part` alone loses its notches. With the
//! user's outline ([`Options::input_outline`](crate::Options::input_outline)) the drawings
//! show the outline itself, filled, and the hull's edges solid where they run along it and
//! dashed where they bridge a notch (class `hull-only`): the fingers touch the hull, so a
//! dashed edge is still an edge `e_k` a finger can lie flat on.
//!
//! An outline that does not belong to the part (fewer than three points, a point that is not
//! finite, or a hull vertex whose input index does not hold it) is ignored: the drawing is
//! then the hull alone, as without one.
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{part::Part, push::push_stability};
//! use suregrasp_render::{diagram_svg_with, DrawOptions};
//! // An L bracket: the notch at the top right disappears in the hull.
//! let l = [[0.0, 0.0], [10.0, 0.0], [10.0, 3.0], [3.0, 3.0], [3.0, 8.0], [0.0, 8.0]];
//! let (part, _) = Part::new("bracket", &l, None, 0.3).unwrap();
//! let opts = DrawOptions { input_outline: Some(&l), ..DrawOptions::default() };
//! let svg = diagram_svg_with(&part, &push_stability(&part), &opts);
//! assert!(svg.contains("class=\"input-outline\""));
//! assert!(svg.contains("hull-only"));
//! ```

use suregrasp_core::part::Part;

/// The outline to draw for a part: its hull, and the user's outline when it was given and
/// differs from the hull.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Outline {
    /// The hull vertices, paper order (as [`Part::vertices`]).
    pub hull: Vec<[f64; 2]>,
    /// The user's outline, when it is not the hull itself.
    pub input: Option<Vec<[f64; 2]>>,
    /// Per hull edge `k`: it bridges a notch (does not run along the user's outline).
    pub hull_only: Vec<bool>,
    /// Input indices of the outline's vertices that are not hull vertices (their positions in
    /// `input`).
    pub inner: Vec<usize>,
}

impl Outline {
    /// The outline of `part`, with `input` (the user's outline, as given to [`Part::new`]) if it
    /// belongs to the part.
    pub fn new(part: &Part, input: Option<&[[f64; 2]]>) -> Outline {
        let hull = part.vertices().to_vec();
        let n = hull.len();
        let plain = Outline {
            hull: hull.clone(),
            input: None,
            hull_only: vec![false; n],
            inner: Vec::new(),
        };
        let Some(input) = input else {
            return plain;
        };
        let m = input.len();
        let belongs = m >= 3
            && input.iter().all(|p| p[0].is_finite() && p[1].is_finite())
            && (0..n).all(|k| input.get(part.input_index(k)) == Some(&hull[k]));
        if !belongs {
            return plain;
        }
        // The hull runs counter-clockwise; walk the outline the same way.
        let ccw = signed_area(input) >= 0.0;
        let next = |i: usize| if ccw { (i + 1) % m } else { (i + m - 1) % m };
        let tol = 1e-9 * part.scale().max(f64::MIN_POSITIVE);
        let mut hull_only = vec![false; n];
        let mut on_hull = vec![false; m];
        for k in 0..n {
            on_hull[part.input_index(k)] = true;
        }
        for (k, flag) in hull_only.iter_mut().enumerate() {
            let (a, b) = (part.input_index(k), part.input_index(k + 1));
            let (pa, pb) = (input[a], input[b]);
            let mut i = next(a);
            let mut steps = 0;
            while i != b && steps < m {
                if distance_to_segment(input[i], pa, pb) > tol {
                    *flag = true;
                }
                i = next(i);
                steps += 1;
            }
        }
        let inner: Vec<usize> = (0..m)
            .filter(|&i| {
                !on_hull[i] && {
                    // Collinear points on a hull edge are not inner points.
                    (0..n).all(|k| distance_to_segment(input[i], hull[k], hull[(k + 1) % n]) > tol)
                }
            })
            .collect();
        if !hull_only.iter().any(|&f| f) {
            return plain;
        }
        Outline {
            hull,
            input: Some(input.to_vec()),
            hull_only,
            inner,
        }
    }

    /// The same outline through `f` (e.g. to the screen).
    pub fn map(&self, f: impl Fn([f64; 2]) -> [f64; 2]) -> Outline {
        Outline {
            hull: self.hull.iter().map(|&p| f(p)).collect(),
            input: self
                .input
                .as_ref()
                .map(|v| v.iter().map(|&p| f(p)).collect()),
            hull_only: self.hull_only.clone(),
            inner: self.inner.clone(),
        }
    }

    /// The polygon that is filled: the user's outline if any, else the hull.
    pub fn filled(&self) -> &[[f64; 2]] {
        self.input.as_deref().unwrap_or(&self.hull)
    }

    /// Every segment drawn: the hull's edges and the user's outline's.
    pub fn segments(&self) -> Vec<([f64; 2], [f64; 2])> {
        let ring = |v: &[[f64; 2]]| -> Vec<([f64; 2], [f64; 2])> {
            (0..v.len()).map(|i| (v[i], v[(i + 1) % v.len()])).collect()
        };
        let mut s = ring(&self.hull);
        if let Some(i) = &self.input {
            s.extend(ring(i));
        }
        s
    }
}

fn signed_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
        .sum::<f64>()
        / 2.0
}

/// Euclidean distance from `p` to the segment `a b`.
pub(crate) fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: [[f64; 2]; 6] = [
        [0.0, 0.0],
        [10.0, 0.0],
        [10.0, 3.0],
        [3.0, 3.0],
        [3.0, 8.0],
        [0.0, 8.0],
    ];

    #[test]
    fn an_l_bracket_has_one_bridging_hull_edge_and_one_inner_vertex() {
        for outline in [L.to_vec(), L.iter().rev().copied().collect::<Vec<_>>()] {
            let (p, _) = Part::new("l", &outline, None, 0.3).unwrap();
            let o = Outline::new(&p, Some(&outline));
            assert_eq!(o.input.as_deref(), Some(outline.as_slice()));
            assert_eq!(o.hull_only.iter().filter(|&&f| f).count(), 1, "{o:?}");
            // The bridging edge joins (10, 3) and (3, 8).
            let k = o.hull_only.iter().position(|&f| f).unwrap();
            let ends = [o.hull[k], o.hull[(k + 1) % o.hull.len()]];
            assert!(
                ends.contains(&[10.0, 3.0]) && ends.contains(&[3.0, 8.0]),
                "{ends:?}"
            );
            let inner: Vec<[f64; 2]> = o.inner.iter().map(|&i| outline[i]).collect();
            assert_eq!(inner, vec![[3.0, 3.0]]);
        }
    }

    #[test]
    fn a_convex_outline_or_a_foreign_one_draws_the_hull_alone() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.5, 1.0], [0.0, 1.0]];
        let (p, _) = Part::new("sq", &sq, None, 0.3).unwrap();
        // A collinear extra vertex is no notch.
        let o = Outline::new(&p, Some(&sq));
        assert!(o.input.is_none() && o.inner.is_empty());
        assert!(Outline::new(&p, Some(&[[0.0, 0.0], [5.0, 5.0]]))
            .input
            .is_none());
        assert!(Outline::new(&p, Some(&L)).input.is_none());
        assert!(Outline::new(&p, None).input.is_none());
        assert_eq!(Outline::new(&p, None).filled(), p.vertices());
    }
}

//! Whether an outline crosses itself: a sweep over x with exact predicates.

use crate::numeric::{orient, Orientation};

/// Two non-adjacent edges of the closed outline (as given, exact repeats of consecutive points
/// merged) that cross or touch, each as the input indices of its ends; `None` for a simple
/// outline. Exact predicates. A sweep over x tests each edge only against the edges whose
/// x-range overlaps its own: O(n log n + n k) for k edges crossing a vertical line (a few for
/// ordinary outlines).
pub(super) fn self_crossing(pts: &[[f64; 2]]) -> Option<[[usize; 2]; 2]> {
    let mut q: Vec<usize> = Vec::with_capacity(pts.len());
    for (i, p) in pts.iter().enumerate() {
        if q.last().is_none_or(|&j| pts[j] != *p) {
            q.push(i);
        }
    }
    while q.len() > 1 && pts[q[0]] == pts[q[q.len() - 1]] {
        q.pop();
    }
    let m = q.len();
    if m < 4 {
        return None;
    }
    let ends = |e: usize| (pts[q[e]], pts[q[(e + 1) % m]]);
    let x_range = |e: usize| {
        let (a, b) = ends(e);
        (a[0].min(b[0]), a[0].max(b[0]))
    };
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| x_range(a).0.total_cmp(&x_range(b).0));
    let mut active: Vec<usize> = Vec::new();
    for &e in &order {
        let x = x_range(e).0;
        active.retain(|&a| x_range(a).1 >= x);
        for &a in &active {
            let adjacent = (a + 1) % m == e || (e + 1) % m == a;
            let ((p1, p2), (q1, q2)) = (ends(a), ends(e));
            if !adjacent && segments_meet(p1, p2, q1, q2) {
                let (a, e) = (a.min(e), a.max(e));
                return Some([[q[a], q[(a + 1) % m]], [q[e], q[(e + 1) % m]]]);
            }
        }
        active.push(e);
    }
    None
}

/// The closed segments `p1 p2` and `q1 q2` have a point in common (exact).
fn segments_meet(p1: [f64; 2], p2: [f64; 2], q1: [f64; 2], q2: [f64; 2]) -> bool {
    let sign = |o: Orientation| match o {
        Orientation::CounterClockwise => 1,
        Orientation::Clockwise => -1,
        Orientation::Collinear => 0,
    };
    let (o1, o2) = (sign(orient(p1, p2, q1)), sign(orient(p1, p2, q2)));
    let (o3, o4) = (sign(orient(q1, q2, p1)), sign(orient(q1, q2, p2)));
    if o1 * o2 > 0 || o3 * o4 > 0 {
        return false;
    }
    if o1 == 0 && o2 == 0 {
        // On one line: the projections must overlap, on both axes.
        let overlap =
            |k: usize| p1[k].min(p2[k]) <= q1[k].max(q2[k]) && q1[k].min(q2[k]) <= p1[k].max(p2[k]);
        return overlap(0) && overlap(1);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn self_crossing_outlines_are_found_and_simple_ones_are_not() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(self_crossing(&square), None);
        let ell = [
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ];
        assert_eq!(self_crossing(&ell), None);
        let bow = [[0.0, 0.0], [4.0, 0.0], [0.0, 3.0], [1.0, 3.0]];
        assert_eq!(self_crossing(&bow), Some([[1, 2], [3, 0]]));
        // Touching at a repeated point, and running back along an earlier edge.
        let eight = [
            [0.0, 0.0],
            [2.0, 1.0],
            [4.0, 0.0],
            [4.0, 2.0],
            [2.0, 1.0],
            [0.0, 2.0],
        ];
        assert!(self_crossing(&eight).is_some());
        let fold = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [2.0, 0.0], [1.0, 2.0]];
        assert!(self_crossing(&fold).is_some());
        // Consecutive repeats are not crossings.
        let rep = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.0, 0.0],
        ];
        assert_eq!(self_crossing(&rep), None);
        // A convex 10^4-gon is checked quickly (a few edges cross each vertical line).
        let big: Vec<[f64; 2]> = (0..10_000)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 10_000.0;
                [a.cos(), a.sin()]
            })
            .collect();
        assert_eq!(self_crossing(&big), None);
    }
}

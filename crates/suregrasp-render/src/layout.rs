//! Label placement: spreading margin labels apart and finding room for a label inside a
//! region's polygon. Both work on the exact geometry (no raster, no sampling of the drawing).

use suregrasp_core::region::linf_to_segment;

/// Positions for labels wanted at `desired` (one coordinate each, any order) that keep at least
/// `gap` between neighbours and stay in `[lo, hi]`, moving each as little as possible (clusters
/// of overlapping labels are centred on the mean of what they want). `None` when they cannot
/// all fit.
pub fn spread(desired: &[f64], gap: f64, lo: f64, hi: f64) -> Option<Vec<f64>> {
    let n = desired.len();
    if n == 0 {
        return Some(Vec::new());
    }
    if (n - 1) as f64 * gap > hi - lo {
        return None;
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| desired[a].total_cmp(&desired[b]));
    // Clusters of consecutive labels (in `order`): (first index into order, count, start).
    let mut clusters: Vec<(usize, usize, f64)> = Vec::new();
    let place = |first: usize, count: usize, order: &[usize]| {
        let mean = order[first..first + count]
            .iter()
            .map(|&i| desired[i])
            .sum::<f64>()
            / count as f64;
        let start = mean - (count - 1) as f64 * gap / 2.0;
        start.clamp(lo, hi - (count - 1) as f64 * gap)
    };
    for k in 0..n {
        clusters.push((k, 1, place(k, 1, &order)));
        while clusters.len() >= 2 {
            let (f1, c1, s1) = clusters[clusters.len() - 2];
            let (_, c2, s2) = clusters[clusters.len() - 1];
            if s1 + c1 as f64 * gap <= s2 + 1e-9 {
                break;
            }
            clusters.pop();
            clusters.pop();
            clusters.push((f1, c1 + c2, place(f1, c1 + c2, &order)));
        }
    }
    let mut out = vec![0.0; n];
    for (first, count, start) in clusters {
        for j in 0..count {
            out[order[first + j]] = start + j as f64 * gap;
        }
    }
    Some(out)
}

/// The best centre for a `w` x `h` label inside the simple polygon `poly` (screen coordinates),
/// with its fit: the max-norm clearance to the outline and to the `obstacles` (segments drawn
/// across the polygon, such as an edge's own convergent line) in units of the label's half
/// size, so the label box lies inside the polygon and clear of the obstacles exactly when the
/// fit is at least 1.
///
/// Candidates are centres of the vertical chords through the polygon at several abscissae per
/// slab between consecutive vertex abscissae (the polygons are unions of vertical-sided
/// trapezoids, so the widest chords lie there).
pub fn label_spot(
    poly: &[[f64; 2]],
    obstacles: &[([f64; 2], [f64; 2])],
    w: f64,
    h: f64,
) -> Option<([f64; 2], f64)> {
    let n = poly.len();
    if n < 3 {
        return None;
    }
    let (sx, sy) = (2.0 / w, 2.0 / h);
    let scaled = |p: [f64; 2]| [p[0] * sx, p[1] * sy];
    // Every segment that limits the label, scaled so the label is a unit square.
    let mut segs: Vec<([f64; 2], [f64; 2])> = (0..n)
        .map(|i| (scaled(poly[i]), scaled(poly[(i + 1) % n])))
        .collect();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in poly {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    if x1 - x0 < w || y1 - y0 < h {
        return None; // the label cannot fit at all
    }
    let near: Vec<([f64; 2], [f64; 2])> = obstacles
        .iter()
        .filter(|(a, b)| {
            a[0].max(b[0]) >= x0
                && a[0].min(b[0]) <= x1
                && a[1].max(b[1]) >= y0
                && a[1].min(b[1]) <= y1
        })
        .copied()
        .collect();
    segs.extend(near.iter().map(|&(a, b)| (scaled(a), scaled(b))));
    let mut xs: Vec<f64> = poly.iter().map(|p| p[0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    let mut best: Option<([f64; 2], f64)> = None;
    for win in xs.windows(2) {
        let (a, b) = (win[0], win[1]);
        for t in [0.5, 0.25, 0.75, 0.1, 0.9] {
            let x = a + t * (b - a);
            // Crossings of the vertical line x with the outline.
            let mut ys: Vec<f64> = Vec::new();
            for i in 0..n {
                let (p, q) = (poly[i], poly[(i + 1) % n]);
                if (p[0] <= x) != (q[0] <= x) {
                    ys.push(p[1] + (x - p[0]) / (q[0] - p[0]) * (q[1] - p[1]));
                }
            }
            ys.sort_by(f64::total_cmp);
            // Where the obstacles cross the line: candidates are the centres of the chords
            // and of their pieces between obstacles.
            let mut cuts: Vec<f64> = near
                .iter()
                .filter(|(p, q)| (p[0] <= x) != (q[0] <= x))
                .map(|(p, q)| p[1] + (x - p[0]) / (q[0] - p[0]) * (q[1] - p[1]))
                .collect();
            cuts.sort_by(f64::total_cmp);
            // (A piece shorter than the label cannot beat the best fit found so far once that
            // is at least 1, so those are skipped: this keeps many-sided parts fast.)
            let mut centres: Vec<(f64, f64)> = Vec::new();
            for pair in ys.chunks_exact(2) {
                let (lo, hi) = (pair[0], pair[1]);
                centres.push((0.5 * (lo + hi), hi - lo));
                let mut at = lo;
                for &c in cuts.iter().filter(|&&c| c > lo && c < hi) {
                    centres.push((0.5 * (at + c), c - at));
                    at = c;
                }
                if at > lo {
                    centres.push((0.5 * (at + hi), hi - at));
                }
            }
            for (cy, height) in centres {
                let bound = height / h; // the fit can be no better than this
                if best.is_some_and(|(_, f)| bound <= f + 1e-9) {
                    continue;
                }
                let c = [x, cy];
                let cn = [c[0] * sx, c[1] * sy];
                let mut fit = bound;
                for &(a, b) in &segs {
                    fit = fit.min(linf_to_segment(cn, a, b));
                    if best.is_some_and(|(_, f)| fit <= f + 1e-9) {
                        break;
                    }
                }
                if best.is_none_or(|(_, f)| fit > f + 1e-9) {
                    best = Some((c, fit));
                }
            }
        }
    }
    best
}

/// Signed area of a polygon (positive counter-clockwise in a y-up frame).
pub fn area(poly: &[[f64; 2]]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1])
        .sum::<f64>()
        / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_keeps_order_gaps_and_bounds() {
        let p = spread(&[10.0, 11.0, 50.0, 12.0], 10.0, 0.0, 100.0).unwrap();
        assert_eq!(p[2], 50.0);
        let mut s = [p[0], p[1], p[3]];
        s.sort_by(f64::total_cmp);
        assert!((s[1] - s[0] - 10.0).abs() < 1e-9 && (s[2] - s[1] - 10.0).abs() < 1e-9);
        assert!((s[1] - 11.0).abs() < 1e-9); // centred on the mean
        let p = spread(&[0.0, 0.0], 10.0, 0.0, 100.0).unwrap();
        assert_eq!(p, vec![0.0, 10.0]);
        assert!(spread(&[0.0; 12], 10.0, 0.0, 100.0).is_none());
    }

    #[test]
    fn label_spot_prefers_the_roomy_part() {
        // An L: a thin vertical bar and a wide foot.
        let l = [
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 30.0],
            [10.0, 30.0],
            [10.0, 200.0],
            [0.0, 200.0],
        ];
        let (c, fit) = label_spot(&l, &[], 20.0, 10.0).unwrap();
        assert!(c[0] > 10.0 && c[1] < 30.0, "{c:?}");
        assert!(fit >= 1.0);
        assert!(label_spot(&l, &[], 200.0, 10.0).is_none());
        assert!(label_spot(&l, &[], 95.0, 40.0).unwrap().1 < 1.0);
        // A line across the foot at mid-height pushes the label above or below it.
        let line = [([0.0, 15.0], [100.0, 15.0])];
        let (c, _) = label_spot(&l, &line, 20.0, 6.0).unwrap();
        assert!((c[1] - 15.0).abs() > 3.0, "{c:?}");
    }
}

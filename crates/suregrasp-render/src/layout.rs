//! Label placement: spreading margin labels apart and finding room for a label inside a
//! region's polygon, and a greedy placer for labels around a drawing (the part panel's, the
//! pose numbers). All work on the exact geometry (no raster, no sampling of the drawing).
//!
//! # Example
//!
//! ```
//! use suregrasp_core::{grasp::push_grasp, part::Part};
//! let c = 9.238795325112868;
//! let s = 3.826834323650898;
//! let pts = [[-s, -c], [s, -c], [c, -s], [c, s], [s, c], [-s, c], [-c, s], [-c, -s]];
//! let (oct, _) = Part::new("octagon", &pts, Some([0.0, 0.0]), 1.0).unwrap();
//! // The octagon's push-grasp regions are 45-degree triangles: each label is fitted inside one.
//! let svg = suregrasp_render::diagram_svg(&oct, &push_grasp(&oct));
//! assert_eq!(svg.matches("class=\"region-label\"").count(), 9);
//! ```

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
/// fit is at least 1. `None` only for a polygon of fewer than three vertices or no extent.
///
/// The search is the "pole of inaccessibility" branch and bound (as in Mapbox's polylabel) in
/// the max norm, in coordinates where the label is a unit square: the clearance is 1-Lipschitz
/// there, so a square cell of half-size `s` can hold no point better than its centre's fit plus
/// `s`; cells are split until none can beat the best by more than [`PRECISION`] (or a
/// budget of cells, [`MIN_CELLS`] to [`MAX_CELLS`] by the polygon's size, is spent). Hand-written rather than taken from the `polylabel` crate,
/// which measures Euclidean distance to the outline only: here the label is a box, and drawn
/// lines inside the polygon count too.
pub fn label_spot(
    poly: &[[f64; 2]],
    obstacles: &[([f64; 2], [f64; 2])],
    w: f64,
    h: f64,
) -> Option<([f64; 2], f64)> {
    spot(poly, obstacles, w, h, false)
}

/// [`label_spot`], then moved right along its row as far as the fit stays at least
/// [`RIGHT_SHARE`] of the best: an anchor for a leader line to the right margin (in a long
/// thin region every point of the middle row is about as deep, and the shortest leader is
/// the clearest).
pub fn anchor_spot(
    poly: &[[f64; 2]],
    obstacles: &[([f64; 2], [f64; 2])],
    w: f64,
    h: f64,
) -> Option<([f64; 2], f64)> {
    spot(poly, obstacles, w, h, true)
}

/// How much of the best fit [`anchor_spot`] gives up to move right.
pub const RIGHT_SHARE: f64 = 0.6;

fn spot(
    poly: &[[f64; 2]],
    obstacles: &[([f64; 2], [f64; 2])],
    w: f64,
    h: f64,
    right: bool,
) -> Option<([f64; 2], f64)> {
    let n = poly.len();
    if n < 3 || !(w > 0.0 && h > 0.0) {
        return None;
    }
    let (sx, sy) = (2.0 / w, 2.0 / h);
    let scaled = |p: [f64; 2]| [p[0] * sx, p[1] * sy];
    let ring: Vec<[f64; 2]> = poly.iter().map(|&p| scaled(p)).collect();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in &ring {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    if !(x1 > x0 && y1 > y0) {
        return None;
    }
    let mut segs: Vec<([f64; 2], [f64; 2])> =
        (0..n).map(|i| (ring[i], ring[(i + 1) % n])).collect();
    let outline = segs.len();
    segs.extend(
        obstacles
            .iter()
            .map(|&(a, b)| (scaled(a), scaled(b)))
            .filter(|(a, b)| {
                a[0].max(b[0]) >= x0
                    && a[0].min(b[0]) <= x1
                    && a[1].max(b[1]) >= y0
                    && a[1].min(b[1]) <= y1
            }),
    );
    // Signed clearance: inside, the distance to the nearest outline or obstacle segment;
    // outside, minus the distance to the outline.
    let fit = |c: [f64; 2]| -> f64 {
        let d_out = segs[..outline]
            .iter()
            .map(|&(a, b)| linf_to_segment(c, a, b))
            .fold(f64::INFINITY, f64::min);
        if inside(&ring, c) {
            segs[outline..]
                .iter()
                .map(|&(a, b)| linf_to_segment(c, a, b))
                .fold(d_out, f64::min)
        } else {
            -d_out
        }
    };
    // Initial cells: squares covering the bounding box, at most about 256 of them.
    let (bw, bh) = (x1 - x0, y1 - y0);
    let mut size = bw.min(bh);
    while (bw / size).ceil() * (bh / size).ceil() > 256.0 {
        size *= 2.0;
    }
    let half = size / 2.0;
    let mut heap: std::collections::BinaryHeap<Cell> = std::collections::BinaryHeap::new();
    let mut best = {
        // Seed: the centroid (often a good spot), else the bounding box's centre.
        let c = centroid(&ring).unwrap_or([0.5 * (x0 + x1), 0.5 * (y0 + y1)]);
        (c, fit(c))
    };
    let mut x = x0;
    while x < x1 {
        let mut y = y0;
        while y < y1 {
            let c = [x + half, y + half];
            heap.push(Cell::new(c, half, fit(c)));
            y += size;
        }
        x += size;
    }
    // The cells looked at, fewer for polygons of many sides (each look measures every side).
    let budget = (WORK / segs.len().max(1)).clamp(MIN_CELLS, MAX_CELLS);
    let mut looked = 0;
    while let Some(cell) = heap.pop() {
        if cell.fit > best.1 {
            best = (cell.c, cell.fit);
        }
        if cell.bound - best.1 <= PRECISION || looked >= budget {
            continue;
        }
        let h2 = cell.half / 2.0;
        for (dx, dy) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
            let c = [cell.c[0] + dx * h2, cell.c[1] + dy * h2];
            heap.push(Cell::new(c, h2, fit(c)));
            looked += 1;
        }
    }
    let (mut c, mut f) = best;
    if right && f > 0.0 {
        // Scan the row from the right end towards the best spot, a quarter label at a time.
        let mut x = x1;
        while x > c[0] {
            let p = [x, c[1]];
            let fp = fit(p);
            if fp >= RIGHT_SHARE * f {
                (c, f) = (p, fp);
                break;
            }
            x -= 0.5;
        }
    }
    Some(([c[0] / sx, c[1] / sy], f))
}

/// How close to the best possible fit [`label_spot`] gets (in label half-sizes).
pub const PRECISION: f64 = 0.02;
/// The most cells [`label_spot`] looks at for one label, and the fewest (a polygon of many
/// sides gets fewer: at most [`WORK`] segment distances are measured, beyond the first cells).
pub const MAX_CELLS: usize = 4000;
pub const MIN_CELLS: usize = 200;
pub const WORK: usize = 200_000;

/// A cell of the search: centre, half-size, fit at the centre and the best fit it may hold.
struct Cell {
    c: [f64; 2],
    half: f64,
    fit: f64,
    bound: f64,
}

impl Cell {
    fn new(c: [f64; 2], half: f64, fit: f64) -> Cell {
        Cell {
            c,
            half,
            fit,
            bound: fit + half,
        }
    }
}

impl PartialEq for Cell {
    fn eq(&self, o: &Cell) -> bool {
        self.bound.total_cmp(&o.bound).is_eq()
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, o: &Cell) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cell {
    fn cmp(&self, o: &Cell) -> std::cmp::Ordering {
        self.bound.total_cmp(&o.bound)
    }
}

/// Whether `p` lies inside the polygon `ring` (even-odd rule).
pub fn inside(ring: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = ring.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                c = !c;
            }
        }
    }
    c
}

/// Area centroid of a polygon, if it has area.
fn centroid(ring: &[[f64; 2]]) -> Option<[f64; 2]> {
    let n = ring.len();
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        let c = p[0] * q[1] - q[0] * p[1];
        a += c;
        cx += (p[0] + q[0]) * c;
        cy += (p[1] + q[1]) * c;
    }
    (a.abs() > 1e-12).then(|| [cx / (3.0 * a), cy / (3.0 * a)])
}

/// An axis-aligned box `[x0, y0, x1, y1]` (screen coordinates).
pub type Box2 = [f64; 4];

/// Whether two boxes overlap (touching edges do not).
pub fn overlaps(a: Box2, b: Box2) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// Whether the segment `p q` meets the box `b` (Liang-Barsky clipping).
pub fn segment_meets_box(p: [f64; 2], q: [f64; 2], b: Box2) -> bool {
    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (den, num) in [
        (-dx, p[0] - b[0]),
        (dx, b[2] - p[0]),
        (-dy, p[1] - b[1]),
        (dy, b[3] - p[1]),
    ] {
        if den == 0.0 {
            if num < 0.0 {
                return false;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// A greedy label placer: each label takes the first of its candidate positions (nearest its
/// anchor in its preferred direction first, then turning away from it and moving out) whose
/// box stays inside `bounds`, overlaps no box placed before and no blocked box, meets no
/// drawn segment and does not lie on a filled polygon. Labels placed first win, so callers
/// place the most important first. Hand-written (a few dozen labels around one polygon need
/// no general map-labelling solver); it never moves a placed label.
pub struct Placer {
    bounds: Box2,
    boxes: Vec<Box2>,
    segments: Vec<([f64; 2], [f64; 2])>,
    filled: Vec<Vec<[f64; 2]>>,
}

/// Margin kept between two labels' boxes, px.
const LABEL_CLEARANCE: f64 = 1.0;

impl Placer {
    /// A placer over `bounds`, avoiding `segments` and the insides of `filled`.
    pub fn new(
        bounds: Box2,
        segments: Vec<([f64; 2], [f64; 2])>,
        filled: Vec<Vec<[f64; 2]>>,
    ) -> Placer {
        Placer {
            bounds,
            boxes: Vec::new(),
            segments,
            filled,
        }
    }

    /// Keep labels off `b` (a mark, or a text placed by other means).
    pub fn block(&mut self, b: Box2) {
        self.boxes.push(b);
    }

    /// Whether a label box may go at `b` (`on_part`: it may lie on the filled polygons).
    fn free_of(&self, b: Box2, on_part: bool) -> bool {
        let c = LABEL_CLEARANCE;
        let grown = [b[0] - c, b[1] - c, b[2] + c, b[3] + c];
        b[0] >= self.bounds[0]
            && b[1] >= self.bounds[1]
            && b[2] <= self.bounds[2]
            && b[3] <= self.bounds[3]
            && !self.boxes.iter().any(|&o| overlaps(o, grown))
            && !self
                .segments
                .iter()
                .any(|&(p, q)| segment_meets_box(p, q, b))
            && (on_part
                || !self.filled.iter().any(|poly| {
                    let mid = [0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])];
                    [mid, [b[0], b[1]], [b[2], b[1]], [b[2], b[3]], [b[0], b[3]]]
                        .iter()
                        .any(|&p| inside(poly, p))
                }))
    }

    /// [`Placer::place`] for a label that may lie on the filled polygons (such as the COF's,
    /// inside the part).
    pub fn place_on_part(
        &mut self,
        anchor: [f64; 2],
        dir: [f64; 2],
        gap: f64,
        w: f64,
        h: f64,
    ) -> Option<[f64; 2]> {
        self.search(anchor, dir, gap, w, h, true)
    }

    /// Place a `w` x `h` label near `anchor`, preferably in the unit direction `dir` with its
    /// box `gap` px from the anchor; returns the box's centre, or `None` (and places nothing)
    /// when no candidate is free.
    pub fn place(
        &mut self,
        anchor: [f64; 2],
        dir: [f64; 2],
        gap: f64,
        w: f64,
        h: f64,
    ) -> Option<[f64; 2]> {
        self.search(anchor, dir, gap, w, h, false)
    }

    fn search(
        &mut self,
        anchor: [f64; 2],
        dir: [f64; 2],
        gap: f64,
        w: f64,
        h: f64,
        on_part: bool,
    ) -> Option<[f64; 2]> {
        const TURNS: [f64; 13] = [
            0.0, 25.0, -25.0, 50.0, -50.0, 80.0, -80.0, 115.0, -115.0, 150.0, -150.0, 180.0, 0.0,
        ];
        for extra in [0.0, 5.0, 12.0, 22.0, 34.0, 48.0] {
            for &t in &TURNS {
                let (s, c) = t.to_radians().sin_cos();
                let u = [c * dir[0] - s * dir[1], s * dir[0] + c * dir[1]];
                let extent = u[0].abs() * w / 2.0 + u[1].abs() * h / 2.0;
                let r = gap + extra + extent;
                let centre = [anchor[0] + u[0] * r, anchor[1] + u[1] * r];
                let b = [
                    centre[0] - w / 2.0,
                    centre[1] - h / 2.0,
                    centre[0] + w / 2.0,
                    centre[1] + h / 2.0,
                ];
                if self.free_of(b, on_part) {
                    self.boxes.push(b);
                    return Some(centre);
                }
            }
        }
        None
    }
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
        assert!(label_spot(&l, &[], 200.0, 10.0).unwrap().1 < 1.0);
        assert!(label_spot(&l, &[], 95.0, 40.0).unwrap().1 < 1.0);
        // A line across the foot at mid-height pushes the label above or below it.
        let line = [([0.0, 15.0], [100.0, 15.0])];
        let (c, _) = label_spot(&l, &line, 20.0, 6.0).unwrap();
        assert!((c[1] - 15.0).abs() > 3.0, "{c:?}");
    }

    #[test]
    fn boxes_and_segments() {
        let b = [0.0, 0.0, 10.0, 5.0];
        assert!(overlaps(b, [9.0, 4.0, 12.0, 8.0]));
        assert!(!overlaps(b, [10.0, 0.0, 12.0, 8.0]));
        assert!(segment_meets_box([-5.0, 2.0], [15.0, 2.0], b));
        assert!(segment_meets_box([2.0, 2.0], [3.0, 3.0], b));
        assert!(!segment_meets_box([-5.0, 6.0], [15.0, 6.0], b));
        assert!(!segment_meets_box([11.0, -1.0], [20.0, 9.0], b));
        assert!(segment_meets_box([-1.0, -1.0], [11.0, 6.0], b));
    }

    #[test]
    fn the_placer_turns_away_from_taken_room() {
        let square = vec![[40.0, 40.0], [60.0, 40.0], [60.0, 60.0], [40.0, 60.0]];
        let segs: Vec<_> = (0..4).map(|i| (square[i], square[(i + 1) % 4])).collect();
        let mut p = Placer::new([0.0, 0.0, 100.0, 100.0], segs, vec![square]);
        let up = [0.0, -1.0];
        let a = p.place([50.0, 40.0], up, 3.0, 20.0, 10.0).unwrap();
        assert!(a[1] < 40.0 - 5.0 && (a[0] - 50.0).abs() < 1e-9, "{a:?}");
        // The same spot is taken: the second label goes elsewhere, clear of the first.
        let b = p.place([50.0, 40.0], up, 3.0, 20.0, 10.0).unwrap();
        let boxes = |c: [f64; 2]| [c[0] - 10.0, c[1] - 5.0, c[0] + 10.0, c[1] + 5.0];
        assert!(!overlaps(boxes(a), boxes(b)), "{a:?} {b:?}");
        // Never on the square, never outside the bounds.
        for _ in 0..20 {
            if let Some(c) = p.place([50.0, 50.0], up, 2.0, 20.0, 10.0) {
                let bx = boxes(c);
                assert!(bx[0] >= 0.0 && bx[3] <= 100.0);
                assert!(!overlaps(bx, [40.0, 40.0, 60.0, 60.0]), "{c:?}");
            }
        }
    }

    #[test]
    fn label_spot_is_near_the_optimum_in_a_triangle() {
        // A right triangle with legs 72 x 72 (the octagon's push-grasp triangles): a box w x h
        // fits exactly when w/72 + h/72 <= 1, with its corner on the hypotenuse.
        let tri = [[0.0, 0.0], [72.0, 0.0], [0.0, 72.0]];
        let (c, fit) = label_spot(&tri, &[], 48.0, 16.0).unwrap();
        // Largest scaling k with k(48 + 16)/72 <= 1: fit = 72/64.
        assert!((fit - 72.0 / 64.0).abs() < 2.0 * PRECISION, "{fit}");
        assert!(inside(&tri, c));
        assert!(label_spot(&tri, &[], 60.0, 20.0).unwrap().1 < 1.0);
        // A sliver still gets a point inside it (an anchor for a leader line).
        let sliver = [[0.0, 0.0], [300.0, 0.0], [300.0, 0.4], [0.0, 0.4]];
        let (c, fit) = label_spot(&sliver, &[], 40.0, 12.0).unwrap();
        assert!(fit > 0.0 && fit < 0.1 && inside(&sliver, c), "{c:?} {fit}");
        // The anchor for a leader: as deep, near the right end.
        let (a, f) = anchor_spot(&sliver, &[], 2.0, 2.0).unwrap();
        assert!(
            inside(&sliver, a) && f >= RIGHT_SHARE * fit.min(0.2) && a[0] > 290.0,
            "{a:?} {f}"
        );
    }
}

//! The squeeze basins as functions of the friction angle (Section VI): how far over a friction
//! interval an orientation stays in a seek line's basin.

use super::wedging_angles;
use crate::contact_pairs::contact_pairs;
use crate::feature::Feature;
use crate::numeric::{cw_angle, norm180, FrictionAngles, ANGLE_TOL_DEG};
use crate::part::Part;

/// How the squeeze basins shrink as the friction angle grows over an interval (Section VI,
/// with the coefficient unknown but fixed during a motion).
///
/// Outside (V-V) wedging the squeeze flow turns the part the way that narrows it, whatever the
/// friction; only what is stuck grows with alpha: an edge pair wedges once `alpha >
/// max(lambda, rho) - 90`, and a (V-V) pair holds `(phi_s - alpha, phi_s + alpha)`. So every
/// basin is nested, shrinking as alpha grows, and a plane orientation `x` lies in the basin of
/// a seek line exactly for the friction angles below a threshold, which
/// [`BasinFamily::reach`] computes from the pairs between the seek line and `x`.
#[derive(Clone, Debug)]
pub struct BasinFamily {
    items: Vec<FamilyItem>,
    alpha_lo: f64,
    alpha_hi: f64,
    /// Per (seek item, direction), built on first use: the items met walking away from the
    /// seek line until its basin ends at the lowest friction (unwrapped start, end, the
    /// constraint once passed whole, and the tightest constraint of the items before it), so
    /// that [`BasinFamily::reach`] is a binary search.
    walks: std::cell::RefCell<std::collections::HashMap<(usize, bool), Vec<Step>>>,
}

/// One item on a walk away from a seek line (see [`BasinFamily::walks`]).
#[derive(Copy, Clone, Debug)]
struct Step {
    /// Where the item starts, unwrapped, measured away from the seek line (increasing).
    start: f64,
    item: FamilyItem,
    wrap: f64,
    /// The tightest constraint of the items before this one.
    before: f64,
}

#[derive(Copy, Clone, Debug)]
enum FamilyItem {
    /// An edge pair at `phi`, wedging for `alpha > wedge_above`.
    Point { phi: f64, wedge_above: f64 },
    /// A (V-V) pair over `(lo, hi)`, stuck within `alpha` of `phi_s`.
    Span { lo: f64, hi: f64, phi_s: f64 },
}

impl BasinFamily {
    /// The family of `part` for the friction angles `alpha` (degrees).
    pub fn new(part: &Part, alpha: FrictionAngles) -> BasinFamily {
        let (alpha_lo, alpha_hi) = (alpha.lo, alpha.hi);
        let e1 = [
            part.vertex(1)[0] - part.vertex(0)[0],
            part.vertex(1)[1] - part.vertex(0)[1],
        ];
        let items = contact_pairs(part)
            .iter()
            .map(|p| {
                if p.is_point() {
                    let (lambda, rho) = wedging_angles(part, p, p.phi_min);
                    FamilyItem::Point {
                        phi: p.phi_min,
                        wedge_above: lambda.max(rho) - 90.0,
                    }
                } else {
                    let (Feature::Vertex(i), Feature::Vertex(j)) = (p.plane1, p.plane2) else {
                        unreachable!("interval pairs are (V-V)")
                    };
                    let dir = [
                        part.vertex(j)[0] - part.vertex(i)[0],
                        part.vertex(j)[1] - part.vertex(i)[1],
                    ];
                    let mid = 0.5 * (p.phi_min + p.phi_max);
                    FamilyItem::Span {
                        lo: p.phi_min,
                        hi: p.phi_max,
                        phi_s: mid + norm180(cw_angle(e1, dir) + 90.0 - mid),
                    }
                }
            })
            .collect();
        BasinFamily {
            items,
            alpha_lo,
            alpha_hi,
            walks: Default::default(),
        }
    }

    /// For the seek line at `seek_phi` (a seek for every friction of the interval) and a plane
    /// orientation `x` unwrapped around it (`|x - seek_phi| < 360`): the largest friction angle
    /// `t` such that `x` lies in the seek line's basin for every `alpha` in `[alpha_lo, t)`
    /// (capped at `alpha_hi`), or `None` when `x` is not in it even at `alpha_lo`.
    pub fn reach(&self, seek_phi: f64, x: f64) -> Option<f64> {
        let i = self.items.iter().position(|it| {
            matches!(it, FamilyItem::Point { phi, .. } if norm180(phi - seek_phi).abs() <= ANGLE_TOL_DEG)
        })?;
        let base = match self.items[i] {
            FamilyItem::Point { phi, .. } => phi,
            FamilyItem::Span { .. } => unreachable!(),
        };
        // The seek line in the branch of x's frame.
        let shift = seek_phi - base;
        // The tightest constraint met between the seek line and x (none: x is in the basin for
        // every friction). The seek line itself is in its basin even where an avoidance region
        // begins right at it (the tie rule of the module docs: avoidance regions are open).
        if (x - seek_phi).abs() <= ANGLE_TOL_DEG {
            return Some(self.alpha_hi);
        }
        let up = x > seek_phi;
        let mut walks = self.walks.borrow_mut();
        let steps = walks
            .entry((i, up))
            .or_insert_with(|| self.walk(i, base, up));
        // Distance from the seek line, in the walk's direction.
        let dist = if up { x - seek_phi } else { seek_phi - x };
        // The last item starting before x.
        let k = steps.partition_point(|s| s.start < dist);
        if k == 0 {
            return Some(self.alpha_hi);
        }
        let st = steps[k - 1];
        let xu = x - shift; // x in the walk's frame
        let own = match st.item {
            FamilyItem::Point { wedge_above, .. } => wedge_above,
            FamilyItem::Span { lo, hi, phi_s } => {
                if up {
                    phi_s + st.wrap - xu.min(hi + st.wrap)
                } else {
                    xu.max(lo + st.wrap) - (phi_s + st.wrap)
                }
            }
        };
        let thr = st.before.min(own);
        (thr > self.alpha_lo).then(|| thr.min(self.alpha_hi))
    }

    /// The items met walking from the seek item `i` (at `base`) up (or down) until the basin
    /// ends at the lowest friction.
    fn walk(&self, i: usize, base: f64, up: bool) -> Vec<Step> {
        let m = self.items.len();
        let mut steps = Vec::new();
        let mut before = f64::INFINITY;
        let mut wrap = 0.0;
        for step in 1..m {
            let k = if up {
                (i + step) % m
            } else {
                (i + m - step) % m
            };
            if up && k == 0 {
                wrap += 360.0;
            }
            if !up && k == m - 1 {
                wrap -= 360.0;
            }
            let item = self.items[k];
            let (start, whole) = match item {
                FamilyItem::Point { phi, wedge_above } => (phi + wrap, wedge_above),
                FamilyItem::Span { lo, hi, phi_s } => {
                    if up {
                        (lo + wrap, phi_s - hi)
                    } else {
                        (hi + wrap, lo - phi_s)
                    }
                }
            };
            let dist = if up { start - base } else { base - start };
            steps.push(Step {
                start: dist,
                item,
                wrap,
                before,
            });
            before = before.min(whole);
            if before <= self.alpha_lo {
                break;
            }
        }
        steps
    }
}

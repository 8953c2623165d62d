//! Vertex bands and their rotation boundaries (Section III, Figures 10-17): where in a band
//! the part turns clockwise or counter-clockwise, for one friction value or an interval, and
//! when (in delta) each band's flow properties switch.

use crate::numeric::{cw_angle, FrictionAngles};
use crate::part::Part;

/// Where a band's flow property changes, as a function of delta.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(super) enum Switch {
    /// The property holds for every delta.
    Always,
    /// It holds for no delta.
    Never,
    /// It changes at this delta (a "down" property holds above it, an "up" one below it).
    At(f64),
}

impl Switch {
    /// When does `clamp(delta + phi_c - 90, phi_c - a, phi_c + b) > lo` hold (nondecreasing
    /// in delta, so: above some delta)?
    pub(super) fn above(phi_c: f64, a: f64, b: f64, lo: f64) -> Switch {
        if phi_c - a > lo {
            Switch::Always
        } else if phi_c + b <= lo {
            Switch::Never
        } else {
            Switch::At(lo - phi_c + 90.0)
        }
    }
    /// When does `clamp(delta + phi_c - 90, phi_c - a, phi_c + b) < hi` hold (below some
    /// delta)?
    pub(super) fn below(phi_c: f64, a: f64, b: f64, hi: f64) -> Switch {
        if phi_c + b < hi {
            Switch::Always
        } else if phi_c - a >= hi {
            Switch::Never
        } else {
            Switch::At(hi - phi_c + 90.0)
        }
    }
    pub(super) fn holds_above(self, delta: f64) -> bool {
        match self {
            Switch::Always => true,
            Switch::Never => false,
            Switch::At(d) => delta > d,
        }
    }
    pub(super) fn holds_below(self, delta: f64) -> bool {
        match self {
            Switch::Always => true,
            Switch::Never => false,
            Switch::At(d) => delta < d,
        }
    }
}

/// A vertex first-contact band in ascending phi order, with its rotation boundary.
///
/// With a friction interval `alpha in [alpha_lo, alpha_hi]` (Section VI) the boundary becomes
/// a strip: the part surely turns down below `t_min` and surely up above `t_max`, and either
/// way in between (the robust flow: `T` is nondecreasing in the friction cone's reach on each
/// side). With one friction value both are the nominal `T_V`.
#[derive(Copy, Clone, Debug)]
pub struct Band {
    /// 0-based vertex index in the paper's numbering.
    pub vertex: usize,
    /// Bottom of the band (`xi` of the edge below; the lowest band starts at 0).
    pub lo: f64,
    /// Top of the band.
    pub hi: f64,
    /// Plane orientation whose normal points at the COF, in the band's branch.
    pub phi_c: f64,
    alpha_lo: f64,
    alpha_hi: f64,
    /// Surely down just above `lo` (`t_min > lo`).
    pub(super) sure_down: Switch,
    /// Possibly down just above `lo` (`t_max > lo`).
    pub(super) maybe_down: Switch,
    /// Surely up just below `hi` (`t_max < hi`).
    pub(super) sure_up: Switch,
    /// Possibly up just below `hi` (`t_min < hi`).
    pub(super) maybe_up: Switch,
}

impl Band {
    fn new(vertex: usize, lo: f64, hi: f64, phi_c: f64, alpha_lo: f64, alpha_hi: f64) -> Band {
        Band {
            vertex,
            lo,
            hi,
            phi_c,
            alpha_lo,
            alpha_hi,
            sure_down: Switch::above(phi_c, alpha_hi, alpha_lo, lo),
            maybe_down: Switch::above(phi_c, alpha_lo, alpha_hi, lo),
            sure_up: Switch::below(phi_c, alpha_lo, alpha_hi, hi),
            maybe_up: Switch::below(phi_c, alpha_hi, alpha_lo, hi),
        }
    }
    /// Below `t_min` the part turns clockwise (phi decreases) for every friction in the
    /// interval.
    pub fn t_min(&self, delta: f64) -> f64 {
        (delta + self.phi_c - 90.0).clamp(self.phi_c - self.alpha_hi, self.phi_c + self.alpha_lo)
    }
    /// Above `t_max` the part turns counter-clockwise for every friction in the interval.
    pub fn t_max(&self, delta: f64) -> f64 {
        (delta + self.phi_c - 90.0).clamp(self.phi_c - self.alpha_lo, self.phi_c + self.alpha_hi)
    }
    /// The nominal rotation boundary `T_V(delta)` (equal to `t_min` and `t_max` for a single
    /// friction value): below it the part turns clockwise, above it counter-clockwise.
    pub fn t(&self, delta: f64) -> f64 {
        self.t_min(delta)
    }
    /// `t_min` clamped to the band: the top of the surely-down part.
    pub fn c_min(&self, delta: f64) -> f64 {
        self.t_min(delta).clamp(self.lo, self.hi)
    }
    /// `t_max` clamped to the band: the bottom of the surely-up part.
    pub fn c_max(&self, delta: f64) -> f64 {
        self.t_max(delta).clamp(self.lo, self.hi)
    }
    /// The friction angles of the interval for which the band turns down just above its
    /// bottom at `delta` (`T > lo`), as a closed interval, or `None`. At a fixed delta the
    /// condition is a half-line in alpha: `alpha > lo - phi_c` when `delta + phi_c - 90 > lo`,
    /// else `alpha < phi_c - lo` (the clamp's lower or upper limit decides).
    pub(crate) fn down_alphas(&self, delta: f64) -> Option<(f64, f64)> {
        let x = delta + self.phi_c - 90.0;
        if x > self.lo {
            let c = self.lo - self.phi_c;
            (c < self.alpha_hi).then(|| (c.max(self.alpha_lo), self.alpha_hi))
        } else {
            let c = self.phi_c - self.lo;
            (c > self.alpha_lo).then(|| (self.alpha_lo, c.min(self.alpha_hi)))
        }
    }
    /// The friction angles for which the band turns up just below its top at `delta`
    /// (`T < hi`): `alpha > phi_c - hi` when `delta + phi_c - 90 < hi`, else
    /// `alpha < hi - phi_c`.
    pub(crate) fn up_alphas(&self, delta: f64) -> Option<(f64, f64)> {
        let x = delta + self.phi_c - 90.0;
        if x < self.hi {
            let c = self.phi_c - self.hi;
            (c < self.alpha_hi).then(|| (c.max(self.alpha_lo), self.alpha_hi))
        } else {
            let c = self.hi - self.phi_c;
            (c > self.alpha_lo).then(|| (self.alpha_lo, c.min(self.alpha_hi)))
        }
    }
    /// `T_V(delta)` for the friction angle `alpha`.
    pub(crate) fn t_at(&self, delta: f64, alpha: f64) -> f64 {
        (delta + self.phi_c - 90.0).clamp(self.phi_c - alpha, self.phi_c + alpha)
    }
    /// Deltas where `c_min` or `c_max` bends, in `(0, 180)`.
    pub(super) fn bends(&self) -> impl Iterator<Item = f64> + '_ {
        let mut v = vec![
            90.0 - self.alpha_lo,
            90.0 + self.alpha_lo,
            90.0 - self.alpha_hi,
            90.0 + self.alpha_hi,
        ];
        for s in [self.sure_down, self.maybe_down, self.sure_up, self.maybe_up] {
            if let Switch::At(d) = s {
                v.push(d);
            }
        }
        v.into_iter().filter(|d| *d > 0.0 && *d < 180.0)
    }
}

/// The vertex bands of `part`, in ascending phi from 0 (band 0 is `V_1`'s, `(0, xi_n)`).
pub fn bands(part: &Part) -> Vec<Band> {
    bands_robust(part, FrictionAngles::fixed(part.alpha()))
}

/// The bands with the friction angle anywhere in `alpha` (degrees).
pub fn bands_robust(part: &Part, alpha: FrictionAngles) -> Vec<Band> {
    let (alpha_lo, alpha_hi) = (alpha.lo, alpha.hi);
    let n = part.len();
    let e1 = sub(part.vertex(1), part.vertex(0));
    (0..n)
        .map(|b| {
            let vertex = (n - b) % n;
            let lo = if b == 0 { 0.0 } else { part.xi(vertex) };
            let hi = if b == n - 1 {
                360.0
            } else {
                part.xi((vertex + n - 1) % n)
            };
            let beta_c = cw_angle(e1, sub(part.cof(), part.vertex(vertex)));
            let mid = 0.5 * (lo + hi);
            let phi_c = mid + crate::numeric::norm180(beta_c + 90.0 - mid);
            Band::new(vertex, lo, hi, phi_c, alpha_lo, alpha_hi)
        })
        .collect()
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

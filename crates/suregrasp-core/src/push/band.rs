//! Vertex bands and their rotation boundaries (Section III, Figures 10-17): where in a band
//! the part turns clockwise or counter-clockwise, for one friction value or an interval, and
//! when (in delta) each band's flow properties switch.

use crate::cof::CofRegion;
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
///
/// With a COF region ([`crate::cof`]) `phi_c` ranges over `[phi_c_lo, phi_c_hi]` (the extreme
/// rays from the vertex to the region) and `T` is nondecreasing in it: "surely down" takes
/// `phi_c_lo`, "surely up" `phi_c_hi`.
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
    /// The lowest `phi_c` over the COF region (`phi_c` for a known COF).
    pub phi_c_lo: f64,
    /// The highest.
    pub phi_c_hi: f64,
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
    fn new(vertex: usize, lo: f64, hi: f64, phi_c: [f64; 3], alpha: FrictionAngles) -> Band {
        let [phi_c, c_lo, c_hi] = phi_c;
        let (alpha_lo, alpha_hi) = (alpha.lo, alpha.hi);
        Band {
            vertex,
            lo,
            hi,
            phi_c,
            phi_c_lo: c_lo,
            phi_c_hi: c_hi,
            alpha_lo,
            alpha_hi,
            sure_down: Switch::above(c_lo, alpha_hi, alpha_lo, lo),
            maybe_down: Switch::above(c_hi, alpha_lo, alpha_hi, lo),
            sure_up: Switch::below(c_hi, alpha_lo, alpha_hi, hi),
            maybe_up: Switch::below(c_lo, alpha_hi, alpha_lo, hi),
        }
    }
    /// `true` when the COF is known (`phi_c` one value).
    pub fn cof_known(&self) -> bool {
        self.phi_c_lo == self.phi_c_hi
    }
    /// Below `t_min` the part turns clockwise (phi decreases) for every friction in the
    /// interval.
    pub fn t_min(&self, delta: f64) -> f64 {
        let c = self.phi_c_lo;
        (delta + c - 90.0).clamp(c - self.alpha_hi, c + self.alpha_lo)
    }
    /// Above `t_max` the part turns counter-clockwise for every friction in the interval.
    pub fn t_max(&self, delta: f64) -> f64 {
        let c = self.phi_c_hi;
        (delta + c - 90.0).clamp(c - self.alpha_lo, c + self.alpha_hi)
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
    /// bottom at `delta` (`T > lo`), as a closed interval, or `None`, with `phi_c` at `c`. At a
    /// fixed delta the condition is a half-line in alpha: `alpha > lo - c` when
    /// `delta + c - 90 > lo`, else `alpha < c - lo` (the clamp's lower or upper limit decides).
    fn down_alphas_at(&self, delta: f64, c: f64) -> Option<(f64, f64)> {
        let x = delta + c - 90.0;
        if x > self.lo {
            let k = self.lo - c;
            (k < self.alpha_hi).then(|| (k.max(self.alpha_lo), self.alpha_hi))
        } else {
            let k = c - self.lo;
            (k > self.alpha_lo).then(|| (self.alpha_lo, k.min(self.alpha_hi)))
        }
    }
    /// The friction angles for which the band turns up just below its top at `delta`
    /// (`T < hi`) with `phi_c` at `c`: `alpha > c - hi` when `delta + c - 90 < hi`, else
    /// `alpha < hi - c`.
    fn up_alphas_at(&self, delta: f64, c: f64) -> Option<(f64, f64)> {
        let x = delta + c - 90.0;
        if x < self.hi {
            let k = c - self.hi;
            (k < self.alpha_hi).then(|| (k.max(self.alpha_lo), self.alpha_hi))
        } else {
            let k = self.hi - c;
            (k > self.alpha_lo).then(|| (self.alpha_lo, k.min(self.alpha_hi)))
        }
    }
    /// The friction angles for which the band turns down just above its bottom at `delta` for
    /// some COF of the region (`T` at `phi_c_hi`, the largest).
    pub(crate) fn down_alphas(&self, delta: f64) -> Option<(f64, f64)> {
        self.down_alphas_at(delta, self.phi_c_hi)
    }
    /// ... for every COF of the region (`T` at `phi_c_lo`).
    pub(crate) fn sure_down_alphas(&self, delta: f64) -> Option<(f64, f64)> {
        self.down_alphas_at(delta, self.phi_c_lo)
    }
    /// The friction angles for which the band turns up just below its top at `delta` for some
    /// COF of the region (`T` at `phi_c_lo`, the smallest).
    pub(crate) fn up_alphas(&self, delta: f64) -> Option<(f64, f64)> {
        self.up_alphas_at(delta, self.phi_c_lo)
    }
    /// ... for every COF of the region (`T` at `phi_c_hi`).
    pub(crate) fn sure_up_alphas(&self, delta: f64) -> Option<(f64, f64)> {
        self.up_alphas_at(delta, self.phi_c_hi)
    }
    /// `T_V(delta)` for the friction angle `alpha`, with `phi_c` at its highest (`high`) or
    /// lowest over the COF region.
    pub(crate) fn t_at(&self, delta: f64, alpha: f64, high: bool) -> f64 {
        let c = if high { self.phi_c_hi } else { self.phi_c_lo };
        (delta + c - 90.0).clamp(c - alpha, c + alpha)
    }
    /// The deltas where the alpha sets change form (`delta + c - 90` passes `lo` or `hi`, for
    /// `c` at either end of the COF range), in `(0, 180)` or not.
    pub(crate) fn form_deltas(&self) -> Vec<f64> {
        let mut v = vec![
            self.lo - self.phi_c_lo + 90.0,
            self.hi - self.phi_c_lo + 90.0,
        ];
        if !self.cof_known() {
            v.push(self.lo - self.phi_c_hi + 90.0);
            v.push(self.hi - self.phi_c_hi + 90.0);
        }
        v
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
    bands_under(part, alpha, &CofRegion::Point)
}

/// The bands with the friction angle anywhere in `alpha` and the COF anywhere in `cof`
/// ([`CofRegion::validate`]d against `part`).
pub fn bands_under(part: &Part, alpha: FrictionAngles, cof: &CofRegion) -> Vec<Band> {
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
            // (Clockwise ray angles add to beta, hence to phi_c; Figure 15.)
            let (o_lo, o_hi) = cof.ray_offsets(part.cof(), part.vertex(vertex));
            Band::new(vertex, lo, hi, [phi_c, phi_c + o_lo, phi_c + o_hi], alpha)
        })
        .collect()
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

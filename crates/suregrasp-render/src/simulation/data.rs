//! The plain data a simulation picture is drawn from: no dependency on the physics crate.
//! The picture draws at most [`MAX_POSES`] of the snapshots, always the first and the last.
//!
//! # Example
//!
//! ```
//! use suregrasp_render::simulation::{simulation_svg, SimSnapshot, Simulation};
//! let snap = |t: f64, y: f64| SimSnapshot {
//!     time_s: t,
//!     outline: vec![[0.0, y], [30.0, y], [0.0, y + 20.0]],
//!     cof: [10.0, y + 7.0],
//!     fingers: vec![Some([[-10.0, y], [40.0, y]])],
//! };
//! let sim = Simulation {
//!     title: "push".to_string(),
//!     snapshots: vec![snap(0.0, 0.0), snap(1.0, 15.0), snap(2.0, 30.0)],
//!     motion: vec![[0.0, 1.0]],
//! };
//! let svg = simulation_svg(&sim);
//! assert_eq!(svg.matches("class=\"pose\"").count(), 3);
//! ```

/// One moment of a simulated move, in the table frame (millimetres, y up).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SimSnapshot {
    /// Simulated time, seconds.
    pub time_s: f64,
    /// The part's outline at that moment.
    pub outline: Vec<[f64; 2]>,
    /// The part's centre of friction at that moment.
    pub cof: [f64; 2],
    /// Each finger's contact face as a segment (finger 1, then finger 2), running so that the
    /// part lies on its left (the finger's body on its right); `None` while that finger is not
    /// there yet.
    pub fingers: Vec<Option<[[f64; 2]; 2]>>,
}

/// A simulated move to draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Simulation {
    /// The picture's title (the part, the move, the outcome).
    pub title: String,
    /// The moments, in time order (all of them: the picture draws up to [`MAX_POSES`] and
    /// traces the paths through every one).
    pub snapshots: Vec<SimSnapshot>,
    /// The direction each finger moves in when it starts (unit vectors or any length; a zero
    /// vector draws no arrow).
    pub motion: Vec<[f64; 2]>,
}

/// The most poses drawn, spread evenly over time, always the first and the last.
pub const MAX_POSES: usize = 8;

/// The poses drawn: indices into `n` snapshots, at most [`MAX_POSES`], evenly spread by
/// index, the first and the last always among them.
pub(super) fn picks(n: usize) -> Vec<usize> {
    if n <= MAX_POSES {
        return (0..n).collect();
    }
    let mut v: Vec<usize> = (0..MAX_POSES)
        .map(|i| i * (n - 1) / (MAX_POSES - 1))
        .collect();
    v.dedup();
    v
}

/// Both coordinates finite.
pub(super) fn finite(p: &[f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_keep_the_ends() {
        assert_eq!(picks(3), vec![0, 1, 2]);
        let p = picks(100);
        assert_eq!(p.len(), MAX_POSES);
        assert_eq!((p[0], p[MAX_POSES - 1]), (0, 99));
        assert!(picks(0).is_empty());
    }
}

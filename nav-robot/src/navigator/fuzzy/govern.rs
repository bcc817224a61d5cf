//! The speed governor near walls ahead.

use super::NavigatorConfig;
use crate::navigator::front_min;
use crate::sonar::{RingLayout, Scan};

/// The sonars the governor watches: axes within 60° of the heading (on the
/// Pioneer's front ring: ±10, ±30, ±50°).
fn governed_sector() -> f64 {
    60f64.to_radians()
}

/// The speed governor: keeps the controllers' turn rate `v_r − v_l` and
/// scales the forward speed `(v_r + v_l)/2` by
/// `clamp((f − stop)/(slow − stop), 0, 1)`, `f` the nearest reading of the
/// sonars within 60° of the heading. FLC-RO's row S never stops (its slowest
/// cell, Z/M, still moves the centre at 0.1 m/s; Z/F at 0.18 m/s): within
/// ~0.3 m of a wall ahead, turning while creeping forward sweeps the body's
/// front corners (0.334 m from the axle) into it.
///
/// ```
/// use nav_robot::navigator::fuzzy::{NavigatorConfig, govern};
/// use nav_robot::sonar::{Ring, RingLayout, derive};
/// let c = NavigatorConfig::default();
/// let front = RingLayout::pioneer(&[Ring::Front]);
/// let s = derive(&front, vec![5.0, 5.0, 5.0, 0.15, 5.0, 5.0, 5.0, 5.0], 5.0);
/// let (r, l) = govern(&c, &front, &s, 0.0, 0.35);
/// assert!((r + l).abs() < 1e-12 && l > r); // turns on the spot, same rate
/// ```
pub fn govern(
    c: &NavigatorConfig,
    ring: &RingLayout,
    scan: &Scan,
    v_r: f64,
    v_l: f64,
) -> (f64, f64) {
    let f = front_min(ring, scan, governed_sector());
    let span = (c.slow_distance - c.stop_distance).max(1e-9);
    let k = ((f - c.stop_distance) / span).clamp(0.0, 1.0);
    let (v, w) = (0.5 * (v_r + v_l), 0.5 * (v_r - v_l));
    (k * v + w, k * v - w)
}

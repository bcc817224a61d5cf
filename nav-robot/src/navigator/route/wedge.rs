//! The wedge monitor: the robot has stayed within a few centimetres of one
//! spot for several seconds, turning back and forth between behaviours
//! that each undo the other (FLC-RO turning away from a face that the
//! route's turn on the spot turns toward). The progress monitor would only
//! notice after `give_up_time`; this one notices within `wedge_time`, and
//! the navigator then forgets its echo map so that the route is planned
//! afresh from what the sonars see now.

use crate::geometry::Vec2;

/// Where the robot has been since it was last found wedged.
#[derive(Debug, Clone, Default)]
pub struct Wedge {
    /// The spot the robot has stayed near, and since when.
    anchor: Option<(Vec2, f64)>,
}

impl Wedge {
    /// Records the robot at `p` at time `t`; true when it has stayed within
    /// `radius` of one spot for `patience` seconds. The monitor then starts
    /// over, so that it fires at most once per `patience` seconds.
    ///
    /// ```
    /// use nav_robot::navigator::route::wedge::Wedge;
    /// let mut w = Wedge::default();
    /// // Driving: never wedged.
    /// assert!((0..100).all(|k| !w.wedged([0.05 * k as f64, 0.0], 0.3 * k as f64, 0.1, 10.0)));
    /// // Dithering within 3 cm of (5, 0) from t = 30 s on: wedged once 10 s have passed.
    /// let jitter = |k: usize| [5.0 + 0.03 * (k % 2) as f64, 0.0];
    /// let at = |k: usize| 30.0 + 0.3 * k as f64;
    /// let first = (0..100).find(|&k| w.wedged(jitter(k), at(k), 0.1, 10.0)).unwrap();
    /// assert!((at(first) - 40.0).abs() < 0.35);
    /// // And not again for another 10 s.
    /// assert!((first + 1..first + 33).all(|k| !w.wedged(jitter(k), at(k), 0.1, 10.0)));
    /// ```
    pub fn wedged(&mut self, p: Vec2, t: f64, radius: f64, patience: f64) -> bool {
        match self.anchor {
            Some((a, since)) if (p[0] - a[0]).hypot(p[1] - a[1]) <= radius => {
                if t - since >= patience {
                    self.anchor = Some((p, t));
                    return true;
                }
                false
            }
            _ => {
                self.anchor = Some((p, t));
                false
            }
        }
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.anchor = None;
    }
}

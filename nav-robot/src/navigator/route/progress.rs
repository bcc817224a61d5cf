//! The progress monitor: the navigator gives up when it has stopped
//! exploring. Progress is reaching ground the robot's centre has not been
//! on before (a cell of a coarse grid) or getting nearer the target than
//! ever. Escaping a cul-de-sac passes over new ground all the time, even
//! while the route grows longer; circling between the same gaps does not.
//! In a bounded scene there are finitely many cells, so a navigator that
//! keeps making progress either arrives or runs out of new ground, and
//! then the monitor ends the episode with the status `gave-up` instead of
//! letting it circle until the time limit.

use crate::geometry::Vec2;
use std::collections::HashSet;

/// Cells visited, and when progress was last made.
#[derive(Debug, Clone)]
pub struct Progress {
    visited: HashSet<(i64, i64)>,
    nearest: f64,
    since: f64,
}

impl Default for Progress {
    fn default() -> Self {
        Progress { visited: HashSet::new(), nearest: f64::INFINITY, since: 0.0 }
    }
}

impl Progress {
    /// Records the robot at `p`, `d` from the target, at time `t`; true
    /// when no progress was made for more than `patience` seconds. Cells are
    /// `cell` metres square.
    ///
    /// ```
    /// use nav_robot::navigator::route::progress::Progress;
    /// let mut m = Progress::default();
    /// // Driving away from the target over new ground: progress.
    /// for k in 0..100 {
    ///     assert!(!m.stalled([0.1 * k as f64, 0.0], 5.0 + 0.1 * k as f64, 0.3 * k as f64, 0.5, 20.0));
    /// }
    /// // Then circling inside one cell: stalled once 20 s have passed.
    /// let t0 = 30.0;
    /// assert!(!m.stalled([9.9, 0.0], 14.9, t0 + 10.0, 0.5, 20.0));
    /// assert!(m.stalled([9.9, 0.0], 14.9, t0 + 21.0, 0.5, 20.0));
    /// ```
    pub fn stalled(&mut self, p: Vec2, d: f64, t: f64, cell: f64, patience: f64) -> bool {
        let key = ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64);
        // Non-short-circuit `|`: the cell is recorded either way.
        if self.visited.insert(key) | (d < self.nearest) {
            self.since = t;
        }
        self.nearest = self.nearest.min(d);
        t - self.since > patience
    }

    /// Counts `t` as the time of the last progress (the ground covered and
    /// the nearest approach are kept).
    pub fn restart(&mut self, t: f64) {
        self.since = t;
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        *self = Progress::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn getting_nearer_counts_as_progress_on_old_ground() {
        let mut m = Progress::default();
        // Within one cell for 100 s, but each step 1 mm nearer the target.
        for k in 0..=1000 {
            let t = 0.1 * k as f64;
            assert!(!m.stalled([0.2, 0.2], 3.0 - 0.001 * k as f64, t, 0.5, 10.0), "t = {t}");
        }
        // Standing still from then on: stalled after 10 s, not before.
        assert!(!m.stalled([0.2, 0.2], 2.0, 109.9, 0.5, 10.0));
        assert!(m.stalled([0.2, 0.2], 2.0, 110.1, 0.5, 10.0));
    }
}

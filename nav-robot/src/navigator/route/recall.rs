//! The guard's memory of echoes: points seen in the last few seconds,
//! kept until a sonar looking at them from about the same direction sees
//! past them.
//!
//! The front ring sees a face only within the incidence cutoff (40° from
//! its normal), so a face met at an angle stops echoing once the robot has
//! turned along it, and the front corners then drive into an obstacle that
//! the current scan does not show. A plain memory of recent echoes closes
//! gaps instead: each echo is spread over its cone, and remembered cones
//! fill the space between obstacles. This memory keeps a point only while
//! nothing contradicts it: a reading that passes beyond the point, with the
//! point inside its cone and seen from within `view_tol` of the direction
//! it was first seen from (a surface that echoed from one direction echoes
//! from nearby ones, so seeing past it from there means it is not there;
//! from a very different direction it may just be specular).

use super::super::{MERGE_RADIUS, echo_points};
use crate::geometry::{Vec2, wrap_angle};
use crate::robot::Pose;
use crate::sonar::{RingLayout, Scan};
use std::collections::VecDeque;

/// A remembered echo point.
#[derive(Debug, Clone, Copy)]
struct Seen {
    /// When it was seen, seconds.
    t: f64,
    /// Where, world frame.
    at: Vec2,
    /// The direction of the ray it was seen along, world frame, radians.
    from: f64,
}

/// Echo points of the last `horizon` seconds that no later reading has seen
/// past (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct Recall {
    points: VecDeque<Seen>,
    /// This scan's readings: sonar origin, axis and range, world frame
    /// (kept to reuse the allocation).
    readings: Vec<(Vec2, f64, f64)>,
}

impl Recall {
    /// Drops points older than `horizon` before `t` and points this scan
    /// sees past, then adds this scan's echo points nearer than
    /// `max_range`, each spread over the beam `offsets` (radians) of its
    /// reading. `half_cone` is the beam's half width, `view_tol` how far
    /// from a point's first direction of view a reading may be and still
    /// contradict it, radians; `miss` the range of a reading without echo.
    #[allow(clippy::too_many_arguments)]
    pub fn update(
        &mut self,
        t: f64,
        horizon: f64,
        pose: Pose,
        ring: &RingLayout,
        scan: &Scan,
        max_range: f64,
        offsets: &[f64],
        half_cone: f64,
        view_tol: f64,
    ) {
        while self.points.front().is_some_and(|p| t - p.t > horizon + 1e-9) {
            self.points.pop_front();
        }
        let (s, c) = pose.theta.sin_cos();
        let mut readings = std::mem::take(&mut self.readings);
        readings.clear();
        readings.extend(
            ring.mounts()
                .iter()
                .zip(ring.axes())
                .zip(&scan.ranges)
                .map(|((m, a), &r)| (m.origin(pose, (s, c)), pose.theta + a, r)),
        );
        self.points.retain(|p| {
            !readings.iter().any(|&(o, axis, r)| {
                let (dx, dy) = (p.at[0] - o[0], p.at[1] - o[1]);
                let dir = dy.atan2(dx);
                dx.hypot(dy) < r - MERGE_RADIUS
                    && wrap_angle(dir - axis).abs() <= half_cone
                    && wrap_angle(dir - p.from).abs() <= view_tol
            })
        });
        let r2 = MERGE_RADIUS * MERGE_RADIUS;
        let pts = echo_points(pose, ring, scan, max_range, offsets);
        let dirs = readings
            .iter()
            .filter(|(_, _, r)| *r < max_range)
            .flat_map(|&(_, axis, _)| offsets.iter().map(move |o| axis + o));
        // A new point replaces older scans' points near it (a face seen on
        // many scans stays as many points as one sighting), never this
        // scan's: the points of one short reading's cone are closer than
        // the merge radius, and each of them may be the one that echoed.
        for (at, from) in pts.zip(dirs) {
            self.points.retain(|q| {
                q.t >= t || (q.at[0] - at[0]).powi(2) + (q.at[1] - at[1]).powi(2) >= r2
            });
            self.points.push_back(Seen { t, at, from });
        }
        self.readings = readings;
    }

    /// The remembered points, oldest first.
    pub fn points(&self) -> impl Iterator<Item = Vec2> + '_ {
        self.points.iter().map(|p| p.at)
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.points.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sonar::{Ring, derive};

    /// A front-ring scan with sonar `i` reading `r` and the others nothing.
    fn scan(front: &RingLayout, i: usize, r: f64) -> Scan {
        let mut ranges = vec![5.0; 8];
        if let Some(x) = ranges.get_mut(i) {
            *x = r;
        }
        derive(front, ranges, 5.0)
    }

    #[test]
    fn a_point_stays_until_a_reading_from_its_side_sees_past_it() {
        let front = RingLayout::pioneer(&[Ring::Front]);
        let offsets = crate::navigator::cone_offsets(30.0, 3);
        let (half, tol) = (16f64.to_radians(), 20f64.to_radians());
        let at = Pose { x: 0.0, y: 0.0, theta: 0.0 };
        let mut m = Recall::default();
        // The +10° sonar (index 3) echoes at 0.3 m: three points 0.078 m
        // apart, nearer each other than the merge radius, all kept.
        m.update(0.0, 3.0, at, &front, &scan(&front, 3, 0.3), 1.5, &offsets, half, tol);
        assert_eq!(m.points().count(), 3);
        // Turned to face +y from below the points: the −10° sonar's cone
        // covers them and sees nothing, but from about 80° off the
        // direction they were seen from (a face may be specular there).
        let side = Pose { x: 0.45, y: -0.5, theta: std::f64::consts::FRAC_PI_2 };
        m.update(0.3, 3.0, side, &front, &scan(&front, 9, 0.0), 1.5, &offsets, half, tol);
        assert_eq!(m.points().count(), 3);
        // Back where they were seen from, the same sonar sees past them (to
        // 1.6 m, beyond the 1.5 m of points kept): gone.
        m.update(0.6, 3.0, at, &front, &scan(&front, 3, 1.6), 1.5, &offsets, half, tol);
        assert_eq!(m.points().count(), 0);
        // A point that nothing contradicts is forgotten after the horizon:
        // the +90° sonar's echo, then the robot facing −y, no cone near it.
        m.update(1.0, 3.0, at, &front, &scan(&front, 0, 0.5), 1.5, &offsets, half, tol);
        let away = Pose { theta: -std::f64::consts::FRAC_PI_2, ..at };
        m.update(3.9, 3.0, away, &front, &scan(&front, 9, 0.0), 1.5, &offsets, half, tol);
        assert_eq!(m.points().count(), 3, "2.9 s old");
        m.update(4.1, 3.0, away, &front, &scan(&front, 9, 0.0), 1.5, &offsets, half, tol);
        assert_eq!(m.points().count(), 0);
    }
}

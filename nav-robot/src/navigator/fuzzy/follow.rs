//! Wall following (the escape from local minima) and the Bug2 leave rule,
//! and the guard that keeps FLC-RT from turning into a near obstacle.

use super::{Active, FuzzyNavigator, target_clear};
use crate::geometry::{Vec2, signed_line_distance, wrap_angle};
use crate::robot::Pose;
use crate::sonar::{RingLayout, Scan};

/// D_RO below which FLC-RT may not turn toward the nearest obstacle's side
/// (see `FuzzyNavigator::turns_into`), metres: nearer than the footprint's
/// front corners sweep while turning (0.33 m from the axle).
const TURN_INTO_GUARD: f64 = 0.3;

/// Heading error (counter-clockwise, radians; positive = turned away to the
/// left) relative to a straight wall on the right, from the −90° reading
/// `r90` and the −50° reading `r50`. For a flat wall within ±15° of
/// parallel the −90° cone reads the perpendicular distance `d`, and the
/// −50° cone's edge ray nearest to the normal (at −65°) meets it at
/// `25° + α` incidence: `r50 ≈ (d + 0.017)/cos(25° + α)` (0.017 m: the
/// mounts' lateral offset). Beyond α = 15° the −65° ray passes the 40°
/// incidence cutoff and the −50° sonar loses the wall: the error is then
/// only known to exceed 15°, and it is capped at `ALPHA_MAX_DEG` = 30°
/// (the same happens next to a small obstacle, which the −50° sonar misses
/// at any heading: the ratio then says nothing, and an uncapped estimate
/// would steer hard toward the obstacle). Lower clamp −25°: the −50° cone
/// then holds the normal and the ratio saturates.
///
/// ```
/// use nav_robot::navigator::fuzzy::wall_heading_error;
/// let d = 0.7;
/// let r50 = (d + 0.017) / 25f64.to_radians().cos();
/// assert!(wall_heading_error(d, r50).abs() < 1e-9);
/// assert!(wall_heading_error(d, 5.0) > 0.5); // turned away: the −50° sees nothing (capped)
/// ```
pub fn wall_heading_error(r90: f64, r50: f64) -> f64 {
    let ratio = ((r90 + 0.017) / r50.max(1e-9)).clamp(0.0, 1.0);
    (ratio.acos() - 25f64.to_radians()).clamp(-25f64.to_radians(), ALPHA_MAX_DEG.to_radians())
}
/// Cap of [`wall_heading_error`], degrees (see there).
const ALPHA_MAX_DEG: f64 = 30.0;

impl FuzzyNavigator {
    /// Would FLC-RT, at `(d_rt, θ_rt)`, turn the robot toward an obstacle
    /// nearer than `TURN_INTO_GUARD` on that side (whatever its bearing)? The
    /// front sector test lets a wall alongside pass; this catches FLC-RT
    /// turning into it (Table 1's PB column turns left for a target behind
    /// on the right, even with a wall on the left).
    pub(super) fn turns_into(&self, scan: &Scan, d_rt: f64, theta_rt: f64) -> bool {
        if scan.d_ro >= TURN_INTO_GUARD || scan.d_ro >= d_rt {
            return false;
        }
        let (r, l) = self.controllers.rt.wheel_speeds(d_rt, theta_rt);
        // Left turn (v_r > v_l) toward an obstacle on the left (θ_RO < 0),
        // or right turn toward one on the right.
        (r - l) * scan.theta_ro < 0.0 && (r - l).abs() > 0.02
    }

    /// Wall following with the obstacle on the right, through FLC-RT toward
    /// a virtual target (FLC-RO when too close).
    pub(super) fn follow(&self, scan: &Scan) -> (f64, f64, Active) {
        let c = self.config;
        if scan.d_ro < c.follow_guard {
            let (r, l) = self.controllers.ro.wheel_speeds(scan.d_ro, scan.theta_ro);
            return (r, l, Active::RO);
        }
        // Desired heading change, counter-clockwise, relative to the heading.
        let turn = if scan.d_ro > c.follow_lost {
            -0.6 // wall lost (outer corner): curve right, toward where it was
        } else if let Some((r90, r50)) = self.right_side_readings(scan) {
            // The wall is abeam on the right. The side sonar's axis says
            // nothing about the wall's angle (its cone reads the
            // perpendicular distance for any heading within ±15° of
            // parallel), so the tangent from θ_RO would be "straight on"
            // whatever the heading, and steering on distance alone is
            // undamped. The heading error comes from the −50° sonar.
            let alpha = wall_heading_error(r90, r50);
            let corr = (1.2 * (scan.d_ro - c.follow_distance)).clamp(-0.7, 0.7);
            -alpha - corr
        } else {
            // Bearing of the wall (ccw, relative); the tangent with the wall
            // on the right is bearing + 90°; steer toward the wall when too
            // far, away when too near.
            let bearing = -scan.theta_ro;
            let corr = (1.2 * (scan.d_ro - c.follow_distance)).clamp(-0.7, 0.7);
            wrap_angle(bearing + std::f64::consts::FRAC_PI_2 - corr)
        };
        // FLC-RT on a virtual target 1 m away in that direction (clockwise
        // convention: θ = −turn). Right turns are kept out of Table 1's PB
        // column, which turns left (F/UM).
        let theta = (-turn).clamp(-1.5, 0.75);
        let (r, l) = self.controllers.rt.wheel_speeds(1.0, theta);
        (r, l, Active::RT)
    }

    /// The −90° and −50° readings when the −90° sonar has the nearest
    /// reading (the wall is abeam on the right).
    fn right_side_readings(&self, scan: &Scan) -> Option<(f64, f64)> {
        let (side, front) = (self.side_right?, self.right_front?);
        if scan.nearest != Some(side) {
            return None;
        }
        Some((*scan.ranges.get(side)?, *scan.ranges.get(front)?))
    }

    /// Bug2 leave rule.
    pub(super) fn may_leave(
        &mut self,
        pose: Pose,
        target: Vec2,
        d_rt: f64,
        theta_rt: f64,
        scan: &Scan,
        ring: &RingLayout,
    ) -> bool {
        let c = self.config;
        let side = signed_line_distance([pose.x, pose.y], self.state.hit, target);
        let crossed = side * self.state.prev_side < 0.0;
        self.state.prev_side = side;
        if d_rt > self.state.d_hit - c.leave_margin {
            return false;
        }
        // The sonars toward the target must be clear all the way to it (up
        // to `leave_clear`), not just nearby: leaving in the mouth of a U
        // with its back wall between robot and target leads back into it.
        let clear = target_clear(ring, scan, theta_rt, d_rt, c.leave_clear);
        // Off the M-line, leave only when the target itself is in plain view.
        let on_line = side.abs() <= c.mline_tolerance || crossed;
        clear && (on_line || d_rt <= c.leave_clear)
    }
}

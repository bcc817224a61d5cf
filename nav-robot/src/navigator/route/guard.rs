//! The collision guard: before a command goes to the wheels, the footprint
//! is swept along it for one control period against the echo points of the
//! last few seconds (a short memory in the world frame, so that a wall
//! seen in front is still there when the robot backs or turns toward it
//! with its blind rear). A command whose sweep comes within `margin` of a
//! point is replaced by the first safe one of: the same turn rate at half
//! and at no forward speed, the turn on the spot either way, a slow
//! straight reverse, and standing still (the command of a dynamic window,
//! Fox et al. 1997, reduced to its admissibility test).

use crate::geometry::Vec2;
use crate::robot::{Pose, RobotParams};

/// Sub-steps of the sweep over one period: the footprint's corners move at
/// most `0.334 m × ω × dt / SWEEP_STEPS` between checks.
const SWEEP_STEPS: usize = 4;

/// True when the footprint, driven at `(v_r, v_l)` for `dt` from `pose`,
/// comes within `margin` of one of `points` at any of the sweep's
/// sub-steps (the start pose is not checked: where the robot is now is
/// not something a command can change).
///
/// ```
/// use nav_robot::navigator::route::guard::sweep_hits;
/// use nav_robot::robot::{Pose, RobotParams};
/// let p = RobotParams::default(); // 0.51 m × 0.43 m, centred on the axle
/// let at = Pose { x: 0.0, y: 0.0, theta: 0.0 };
/// let wall = [[0.4, 0.0]]; // 0.145 m ahead of the front face
/// assert!(!sweep_hits(&p, at, 0.2, 0.2, 0.3, &wall, 0.02)); // 6 cm forward
/// assert!(sweep_hits(&p, at, 0.5, 0.5, 0.3, &wall, 0.02)); // 15 cm: no
/// assert!(!sweep_hits(&p, at, -0.5, -0.5, 0.3, &wall, 0.02)); // backing away
/// ```
pub fn sweep_hits(
    robot: &RobotParams,
    pose: Pose,
    v_r: f64,
    v_l: f64,
    dt: f64,
    points: &[Vec2],
    margin: f64,
) -> bool {
    Sweep { robot, pose, dt, points, margin, escape: false }.hits((v_r, v_l))
}

/// How far `p` lies outside the footprint at `q`, in the box norm: the
/// larger of its distances beyond the half length and the half width
/// (negative inside). The footprint grown by `m` holds `p` when this is at
/// most `m`.
pub(super) fn box_gap([hx, hy]: [f64; 2], q: Pose, p: Vec2) -> f64 {
    let (s, c) = q.theta.sin_cos();
    let (dx, dy) = (p[0] - q.x, p[1] - q.y);
    let (lx, ly) = (c * dx + s * dy, -s * dx + c * dy);
    (lx.abs() - hx).max(ly.abs() - hy)
}

/// One period's test of commands: the footprint at `pose`, driven for
/// `dt`, kept `margin` from `points`. With `escape`, a point already within
/// `margin` of the footprint counts only where the sweep brings the
/// footprint nearer it than it is now, so that a robot that has come that
/// close (an unseen face, a turn's corner) may still leave or slide along,
/// never close in.
#[derive(Debug, Clone, Copy)]
pub struct Sweep<'a> {
    /// The robot's body and kinematics.
    pub robot: &'a RobotParams,
    /// Where it is now.
    pub pose: Pose,
    /// The control period, seconds.
    pub dt: f64,
    /// The echo points to keep clear of.
    pub points: &'a [Vec2],
    /// Clearance kept from each point, metres.
    pub margin: f64,
    /// See the type's documentation.
    pub escape: bool,
}

impl Sweep<'_> {
    /// Does `cmd` bring the footprint within the margin of a point at any
    /// of the sweep's sub-steps ([`sweep_hits`], with `escape`)?
    pub fn hits(&self, (v_r, v_l): (f64, f64)) -> bool {
        let Sweep { robot, pose, dt, points, margin, escape } = *self;
        let half = robot.half_extents();
        (1..=SWEEP_STEPS).any(|k| {
            let q = robot.step(pose, v_r, v_l, dt * k as f64 / SWEEP_STEPS as f64);
            points.iter().any(|&p| {
                let gap = box_gap(half, q, p);
                gap <= margin && !(escape && gap >= box_gap(half, pose, p))
            })
        })
    }

    /// Would the guard send `cmd` as one of its fallbacks: its sweep clear
    /// and, when it reverses, `rear_clear`?
    pub fn admissible(&self, cmd: (f64, f64), rear_clear: impl Fn((f64, f64)) -> bool) -> bool {
        !self.hits(cmd) && (cmd.0 + cmd.1 >= 0.0 || rear_clear(cmd))
    }

    /// The command to send instead of `(v_r, v_l)`: the command itself when
    /// its sweep is clear, otherwise the first admissible one of the
    /// fallbacks listed in the module documentation, `turn_speed` being
    /// the wheel speed of a turn on the spot. A fallback that reverses is
    /// only taken when `rear_clear` says so (the sonars do not see behind;
    /// see [`Trail`]).
    pub fn guard(
        &self,
        (v_r, v_l): (f64, f64),
        turn_speed: f64,
        rear_clear: impl Fn((f64, f64)) -> bool,
    ) -> ((f64, f64), Guarded) {
        if !self.hits((v_r, v_l)) {
            return ((v_r, v_l), Guarded::Kept);
        }
        let (v, w) = (0.5 * (v_r + v_l), 0.5 * (v_r - v_l));
        // Prefer turning the way the command turned.
        let side = if w < 0.0 { -1.0 } else { 1.0 };
        let fallbacks = [
            (0.5 * v + w, 0.5 * v - w),
            (w, -w),
            (side * turn_speed, -side * turn_speed),
            (-side * turn_speed, side * turn_speed),
            (-turn_speed, -turn_speed),
        ];
        fallbacks
            .into_iter()
            .find(|&c| self.admissible(c, &rear_clear))
            .map_or(((0.0, 0.0), Guarded::Stopped), |c| (c, Guarded::Replaced))
    }
}

/// What the guard did to a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Guarded {
    /// The command was safe and is unchanged.
    Kept,
    /// The command was replaced by a slower or turning one.
    Replaced,
    /// Nothing but standing still was safe.
    Stopped,
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: RobotParams =
        RobotParams { wheel_separation: 0.33, max_wheel_speed: 1.2, length: 0.51, width: 0.43 };
    const AT: Pose = Pose { x: 0.0, y: 0.0, theta: 0.0 };

    /// The sweep test of these tests: the robot `P` at `AT`, a 0.3 s
    /// period, a 2 cm margin.
    fn at<'a>(points: &'a [Vec2], escape: bool) -> Sweep<'a> {
        Sweep { robot: &P, pose: AT, dt: 0.3, points, margin: 0.02, escape }
    }

    #[test]
    fn a_turn_on_the_spot_sweeps_the_corners() {
        // A point 0.3 m ahead, 0.1 m left: outside the grown footprint
        // (|x| ≤ 0.275, |y| ≤ 0.235) now. Turned left by φ it is at
        // (0.3 cos φ + 0.1 sin φ, 0.1 cos φ − 0.3 sin φ) in the robot frame:
        // (0.316, 0.007) at φ = 0.3, still ahead of the face. Turned right
        // (φ = −0.3) it is at (0.257, 0.184): inside.
        let pt = [[0.3, 0.1]];
        // ω = (v_r − v_l)/0.33: ±0.165 m/s wheels for 0.3 s turn 0.3 rad.
        assert!(!sweep_hits(&P, AT, 0.165, -0.165, 0.3, &pt, 0.02), "left");
        assert!(sweep_hits(&P, AT, -0.165, 0.165, 0.3, &pt, 0.02), "right");
    }

    #[test]
    fn a_robot_already_within_the_margin_may_slide_along_or_leave_but_not_close_in() {
        // A point beside the left face's middle, 0.23 m from the axis: 1.5
        // cm outside the face (half width 0.215), inside the 2 cm margin.
        let side = [[0.0, 0.23]];
        // Straight on keeps it 1.5 cm from the face: within the margin at
        // every sub-step, so the plain sweep refuses it; so does every
        // fallback (standing, the turns on the spot swing the face nearer,
        // backing keeps 1.5 cm): stopped for good.
        assert_eq!(at(&side, false).guard((0.2, 0.2), 0.15, |_| true).1, Guarded::Stopped);
        // With `escape` the same command is kept (never nearer than now)...
        assert_eq!(at(&side, true).guard((0.2, 0.2), 0.15, |_| true), ((0.2, 0.2), Guarded::Kept));
        // ... and a right turn (v_l > v_r) is not: the body turns about a
        // centre on its right, which swings the left face into the point.
        // Its fallbacks close in too (half speed with the same turn, both
        // turns on the spot: a point at the middle of a face comes nearer
        // as the face turns under it); the straight reverse keeps 1.5 cm.
        assert!(at(&side, true).hits((0.1, 0.3)));
        assert_eq!(
            at(&side, true).guard((0.1, 0.3), 0.15, |_| true),
            ((-0.15, -0.15), Guarded::Replaced)
        );
    }

    #[test]
    fn the_guard_falls_back_in_order() {
        // A wall across the front 0.29 m ahead, 0.015 m beyond the grown
        // face: forward is unsafe; so is the smallest turn on the spot, as
        // the grown corner (0.275, 0.235) turned by 0.09 rad (wheels ±0.05
        // m/s) reaches x = 0.275 cos 0.09 + 0.235 sin 0.09 = 0.295; backing
        // is safe.
        let wall: Vec<Vec2> = (0..21).map(|k| [0.29, -0.5 + 0.05 * k as f64]).collect();
        let (c, g) = at(&wall, false).guard((0.4, 0.3), 0.15, |_| true);
        assert_eq!(g, Guarded::Replaced);
        assert_eq!(c, (-0.15, -0.15));
        // Nothing around: kept.
        assert_eq!(at(&[], false).guard((0.4, 0.3), 0.15, |_| true), ((0.4, 0.3), Guarded::Kept));
        // Boxed in front and behind: stop.
        let mut boxed = wall.clone();
        boxed.extend(wall.iter().map(|p| [-p[0], p[1]]));
        assert_eq!(at(&boxed, false).guard((0.4, 0.3), 0.15, |_| true).1, Guarded::Stopped);
        // Nothing seen behind, but the rear is not known to be clear: stop.
        assert_eq!(at(&wall, false).guard((0.4, 0.3), 0.15, |_| false).1, Guarded::Stopped);
    }
}

/// Where the robot's own body has been: the footprints of the last poses.
/// A static obstacle cannot be inside any of them, so a reverse whose rear
/// stays inside the trail cannot hit one, although no sonar looks back.
#[derive(Debug, Clone, Default)]
pub struct Trail {
    poses: std::collections::VecDeque<Pose>,
}

impl Trail {
    /// Remembers `pose`, keeping the last `len` poses; a pose within 2 cm
    /// and 0.05 rad of one already remembered is not added (standing, or
    /// dithering between two headings in place, must not push the way back
    /// out of the trail).
    pub fn push(&mut self, pose: Pose, len: usize) {
        if self.poses.iter().any(|q| {
            (q.x - pose.x).hypot(q.y - pose.y) < 0.02
                && crate::geometry::wrap_angle(q.theta - pose.theta).abs() < 0.05
        }) {
            return;
        }
        self.poses.push_back(pose);
        while self.poses.len() > len {
            self.poses.pop_front();
        }
    }

    /// True when `p` lies inside the footprint at one of the remembered
    /// poses.
    pub fn covers(&self, robot: &RobotParams, p: Vec2) -> bool {
        let half = robot.half_extents();
        self.poses.iter().any(|&q| box_gap(half, q, p) <= 0.0)
    }

    /// True when driving `(v_r, v_l)` for `dt` keeps the footprint's rear
    /// corners and the middle of its rear face inside the trail at every
    /// sub-step of the sweep.
    pub fn covers_rear(
        &self,
        robot: &RobotParams,
        pose: Pose,
        (v_r, v_l): (f64, f64),
        dt: f64,
    ) -> bool {
        let [hx, hy] = robot.half_extents();
        (1..=SWEEP_STEPS).all(|k| {
            let q = robot.step(pose, v_r, v_l, dt * k as f64 / SWEEP_STEPS as f64);
            let (s, c) = q.theta.sin_cos();
            [(-hx, hy), (-hx, 0.0), (-hx, -hy)]
                .into_iter()
                .all(|(lx, ly)| self.covers(robot, [q.x + c * lx - s * ly, q.y + s * lx + c * ly]))
        })
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.poses.clear();
    }
}

#[cfg(test)]
mod trail_tests {
    use super::*;

    const P: RobotParams =
        RobotParams { wheel_separation: 0.33, max_wheel_speed: 1.2, length: 0.51, width: 0.43 };

    #[test]
    fn the_trail_covers_where_the_body_was_and_standing_still_keeps_it() {
        let mut t = Trail::default();
        // Driven 1 m along +x in 10 cm steps, heading +x.
        for k in 0..=10 {
            t.push(Pose { x: 0.1 * k as f64, y: 0.0, theta: 0.0 }, 40);
        }
        let at = Pose { x: 1.0, y: 0.0, theta: 0.0 };
        // Backing 6 cm keeps the rear face (x = 0.745 − 0.06) inside the
        // footprint at x = 0.9 (which spans 0.645..1.155).
        assert!(t.covers_rear(&P, at, (-0.2, -0.2), 0.3));
        // A point beside the track, 0.3 m off the centre line (the
        // footprint's half width is 0.215), is not covered.
        assert!(!t.covers(&P, [0.5, 0.3]));
        // Standing still for 100 steps does not flush the trail.
        for _ in 0..100 {
            t.push(at, 40);
        }
        assert!(t.covers(&P, [0.2, 0.0]));
        // Nor does turning back and forth where it stands.
        for k in 0..100 {
            t.push(Pose { theta: if k % 2 == 0 { 0.4 } else { -0.4 }, ..at }, 40);
        }
        assert!(t.covers(&P, [0.2, 0.0]));
        // Forty new poses do.
        for k in 1..=40 {
            t.push(Pose { x: 1.0 + 0.1 * k as f64, y: 0.0, theta: 0.0 }, 40);
        }
        assert!(!t.covers(&P, [0.2, 0.0]));
    }
}

//! Giving way to movers: every command is rolled out over a short horizon
//! against where the movers are forecast to be, and when it would bring the
//! footprint into one, the command among a few alternatives (half speed,
//! stopping, a dash straight ahead, backing straight away, a turn on the
//! spot, arcs of the dash and of the back-off: [`Moves`]) that meets them
//! latest is sent instead. This is the velocity
//! obstacle's test (Fiorini & Shiller 1998, "Motion planning in dynamic
//! environments using velocity obstacles") by sampling, with the command
//! held for the whole horizon; the movers here do not give way, so
//! standing still in a mover's lane is no refuge.
//!
//! Where the movers will be comes from a [`Forecast`]: the true paths for
//! the perfect-prediction diagnostic (`oracle_movers`,
//! [`truth`](super::truth)).

use super::guard::box_gap;
use crate::geometry::Vec2;
use crate::robot::{Pose, RobotParams};

/// Time between the roll-out's checks, seconds: a mover at 0.4 m/s and the
/// footprint's corners at 0.5 m/s move 4 and 5 cm between two.
pub const ROLLOUT_STEP: f64 = 0.1;

/// Where the movers will be.
pub trait Forecast {
    /// Appends to `out` the movers' outline points (world frame) forecast
    /// for time `t`, those within `range` of `centre` at least.
    fn movers_at(&self, t: f64, centre: Vec2, range: f64, out: &mut Vec<Vec2>);
}

/// The movers' forecast outline points at each of a roll-out's check times.
#[derive(Debug, Default, Clone)]
pub struct Horizon {
    /// `frames[k]`: the points at `now + (k + 1) × ROLLOUT_STEP`.
    frames: Vec<Vec<Vec2>>,
}

impl Horizon {
    /// The forecast over `horizon` seconds from `now`, the points within
    /// `reach` of `centre` (the farthest the footprint gets in that time,
    /// plus the margin).
    pub fn fill(
        &mut self,
        forecast: &dyn Forecast,
        now: f64,
        horizon: f64,
        centre: Vec2,
        reach: f64,
    ) {
        let n = (horizon / ROLLOUT_STEP).ceil().clamp(0.0, 1000.0) as usize;
        self.frames.resize_with(n, Vec::new);
        let r2 = reach * reach;
        for (k, frame) in self.frames.iter_mut().enumerate() {
            frame.clear();
            forecast.movers_at(now + (k + 1) as f64 * ROLLOUT_STEP, centre, reach, frame);
            frame.retain(|p| (p[0] - centre[0]).powi(2) + (p[1] - centre[1]).powi(2) <= r2);
        }
    }

    /// No mover point anywhere on the horizon.
    pub fn is_empty(&self) -> bool {
        self.frames.iter().all(Vec::is_empty)
    }

    /// The first check time (seconds after now) at which the footprint,
    /// driven at `cmd` from `pose` and stopping where it would come within
    /// `margin` of one of `statics`, is within `margin` of a mover point;
    /// infinity when it never is on the horizon.
    pub fn first_contact(
        &self,
        robot: &RobotParams,
        pose: Pose,
        cmd: (f64, f64),
        statics: &[Vec2],
        margin: f64,
    ) -> f64 {
        let half = robot.half_extents();
        let mut q = pose;
        let mut moving = true;
        for (k, frame) in self.frames.iter().enumerate() {
            if moving {
                let next = robot.step(q, cmd.0, cmd.1, ROLLOUT_STEP);
                // A static point the footprint closes in on stops it there.
                let blocked = statics.iter().any(|&p| {
                    let gap = box_gap(half, next, p);
                    gap <= margin && gap < box_gap(half, q, p)
                });
                if blocked {
                    moving = false;
                } else {
                    q = next;
                }
            }
            if frame.iter().any(|&p| box_gap(half, q, p) <= margin) {
                return (k + 1) as f64 * ROLLOUT_STEP;
            }
        }
        f64::INFINITY
    }
}

/// What giving way did to a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaveWay {
    /// The command meets no mover on the horizon (or none is near).
    Kept,
    /// An alternative that meets the movers later was sent instead.
    Replaced,
}

/// The alternatives giving way may send instead of a command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moves {
    /// Wheel speed of the dash straight ahead, m/s.
    pub dash_speed: f64,
    /// Wheel speed of backing straight away and of the turns on the spot,
    /// m/s.
    pub turn_speed: f64,
    /// Difference of the wheel speeds between two arcs, m/s.
    pub arc: f64,
    /// Arcs each way of the dash and of the back-off: the wheels `arc`,
    /// `2 arc`, … `arcs × arc` apart (0: none).
    pub arcs: usize,
}

impl Moves {
    /// At most this many arcs each way.
    pub const MAX_ARCS: usize = 4;

    /// The six straight moves and turns, and four arcs per step.
    const MAX_ALTERNATIVES: usize = 6 + 4 * Self::MAX_ARCS;

    /// The alternatives in the order tried: half the command's speed,
    /// stop, the dash, straight back, a turn on the spot either way, then
    /// the dash's and the back-off's arcs, gentlest first.
    fn alternatives(&self, cmd: (f64, f64)) -> ([(f64, f64); Self::MAX_ALTERNATIVES], usize) {
        let (d, t) = (self.dash_speed, self.turn_speed);
        let mut out = [(0.0, 0.0); Self::MAX_ALTERNATIVES];
        out[..6].copy_from_slice(&[
            (0.5 * cmd.0, 0.5 * cmd.1),
            (0.0, 0.0),
            (d, d),
            (-t, -t),
            (t, -t),
            (-t, t),
        ]);
        let mut n = 6;
        for k in 1..=self.arcs.min(Self::MAX_ARCS) {
            let h = 0.5 * k as f64 * self.arc;
            for (a, b) in [(d + h, d - h), (d - h, d + h), (-t + h, -t - h), (-t - h, -t + h)] {
                out[n] = (a, b);
                n += 1;
            }
        }
        (out, n)
    }
}

/// The command to send instead of `cmd`: `cmd` itself when its roll-out
/// meets no mover on the horizon; otherwise, of `cmd` and the alternatives
/// ([`Moves`]) that `admissible` accepts (the collision guard's test for
/// one period), the one whose roll-out meets the movers latest, the first
/// tried of those that meet them equally late.
#[allow(clippy::too_many_arguments)]
pub fn give_way(
    horizon: &Horizon,
    robot: &RobotParams,
    pose: Pose,
    cmd: (f64, f64),
    statics: &[Vec2],
    margin: f64,
    moves: &Moves,
    admissible: impl Fn((f64, f64)) -> bool,
) -> ((f64, f64), GaveWay) {
    if horizon.is_empty() {
        return (cmd, GaveWay::Kept);
    }
    let contact = |c: (f64, f64)| horizon.first_contact(robot, pose, c, statics, margin);
    let own = contact(cmd);
    if own.is_infinite() {
        return (cmd, GaveWay::Kept);
    }
    let (alternatives, n) = moves.alternatives(cmd);
    let mut best = (cmd, own);
    for &c in &alternatives[..n] {
        if best.1.is_infinite() {
            break;
        }
        if !admissible(c) {
            continue;
        }
        let t = contact(c);
        if t > best.1 {
            best = (c, t);
        }
    }
    if best.0 == cmd { (cmd, GaveWay::Kept) } else { (best.0, GaveWay::Replaced) }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const P: RobotParams =
        RobotParams { wheel_separation: 0.33, max_wheel_speed: 1.2, length: 0.51, width: 0.43 };
    const AT: Pose = Pose { x: 0.0, y: 0.0, theta: 0.0 };
    const M: Moves = Moves { dash_speed: 0.5, turn_speed: 0.27, arc: 0.0, arcs: 0 };

    /// A single point mover crossing the x axis at `x0` along +y at
    /// `speed`, at y = `y0` at time 0.
    struct Crossing {
        x0: f64,
        y0: f64,
        speed: f64,
    }

    impl Forecast for Crossing {
        fn movers_at(&self, t: f64, _: Vec2, _: f64, out: &mut Vec<Vec2>) {
            out.push([self.x0, self.y0 + self.speed * t]);
        }
    }

    fn horizon(f: &dyn Forecast, h: f64) -> Horizon {
        let mut hz = Horizon::default();
        hz.fill(f, 0.0, h, [0.0, 0.0], 10.0);
        hz
    }

    #[test]
    fn first_contact_is_when_the_mover_enters_the_grown_footprint() {
        // The footprint's front face is at x = 0.255, its sides at
        // y = ±0.215. A point at x = 0.2 rising from y = -1 at 0.5 m/s
        // enters the footprint grown by 0.05 (|y| ≤ 0.265) when
        // -1 + 0.5 t ≥ -0.265: t ≥ 1.47 s, the check at 1.5 s.
        let m = Crossing { x0: 0.2, y0: -1.0, speed: 0.5 };
        let hz = horizon(&m, 3.0);
        let t = hz.first_contact(&P, AT, (0.0, 0.0), &[], 0.05);
        assert!((t - 1.5).abs() < 1e-9, "{t}");
        // On a 1 s horizon it never does.
        assert!(horizon(&m, 1.0).first_contact(&P, AT, (0.0, 0.0), &[], 0.05).is_infinite());
        // Backing at 0.3 m/s: the front face is at 0.255 − 0.3 t, past
        // x = 0.2 − 0.05 by t = 0.35 s, long before the point arrives.
        assert!(hz.first_contact(&P, AT, (-0.3, -0.3), &[], 0.05).is_infinite());
    }

    #[test]
    fn a_static_point_stops_the_rollout_where_it_stands() {
        // Driving at 0.5 m/s toward a wall point at x = 0.6 stops once
        // the front face (0.255 + 0.5 t) would come within 0.05 of it:
        // after the check at t = 0.5 s (front at 0.505, gap 0.095) the
        // next (0.555, gap 0.045) is refused. A mover at x = 0.4 rising
        // from y = -1 at 0.5 m/s: stopped with its front at 0.505, the
        // footprint covers x = 0.4, so the contact is when |y| ≤ 0.265, as
        // above: 1.5 s.
        let m = Crossing { x0: 0.4, y0: -1.0, speed: 0.5 };
        let hz = horizon(&m, 3.0);
        let t = hz.first_contact(&P, AT, (0.5, 0.5), &[[0.6, 0.0]], 0.05);
        assert!((t - 1.5).abs() < 1e-9, "{t}");
        // Without the wall the rear face (−0.255 + 0.5 t) is within 0.05
        // of x = 0.4 only until t = 1.41 s, and the point is within 0.05
        // of the sides only from 1.47 s: never both.
        assert!(hz.first_contact(&P, AT, (0.5, 0.5), &[], 0.05).is_infinite());
    }

    #[test]
    fn the_command_that_meets_the_mover_latest_is_sent() {
        // The mover crosses x = 0.6 from y = -1 at 0.5 m/s: it is within
        // |y| ≤ 0.265 for checks 1.5 … 2.5 s. Driving on at 0.3 m/s the
        // front face (0.255 + 0.3 t) is within 0.05 of it from 1.0 s:
        // contact at 1.5 s. At half speed from 1.97 s: contact at 2.0 s.
        // Standing still its gap stays 0.345: never. So: stop.
        let m = Crossing { x0: 0.6, y0: -1.0, speed: 0.5 };
        let hz = horizon(&m, 3.0);
        let (c, g) = give_way(&hz, &P, AT, (0.3, 0.3), &[], 0.05, &M, |_| true);
        assert_eq!((c, g), ((0.0, 0.0), GaveWay::Replaced));
        // With standing refused by `admissible`: backing away meets
        // nothing (half speed meets it at 2.0 s, the dash at 1.5 s).
        let (c, _) = give_way(&hz, &P, AT, (0.3, 0.3), &[], 0.05, &M, |c| c != (0.0, 0.0));
        assert_eq!(c, (-0.27, -0.27));
    }

    #[test]
    fn standing_in_a_movers_lane_is_no_refuge() {
        // A mover coming up x = 0 from y = -1.2 at 0.5 m/s reaches a
        // robot standing there at 1.87 s (check 1.9 s). A dash at 0.5 m/s
        // takes the rear face past x = 0.05 by 0.61 s, backing at
        // 0.27 m/s the front face past -0.05 by 1.13 s: both clear it.
        let m = Crossing { x0: 0.0, y0: -1.2, speed: 0.5 };
        let hz = horizon(&m, 3.0);
        assert!((hz.first_contact(&P, AT, (0.0, 0.0), &[], 0.05) - 1.9).abs() < 1e-9);
        let (c, g) = give_way(&hz, &P, AT, (0.0, 0.0), &[], 0.05, &M, |_| true);
        assert_eq!((c, g), ((0.5, 0.5), GaveWay::Replaced));
        let no_forward = |c: (f64, f64)| c.0 + c.1 <= 0.0;
        let (c, _) = give_way(&hz, &P, AT, (0.0, 0.0), &[], 0.05, &M, no_forward);
        assert_eq!(c, (-0.27, -0.27));
        // With no mover near, the command stands.
        let far = Crossing { x0: 0.0, y0: -20.0, speed: 0.5 };
        let hz = horizon(&far, 3.0);
        let (c, g) = give_way(&hz, &P, AT, (0.2, 0.3), &[], 0.05, &M, |_| true);
        assert_eq!((c, g), ((0.2, 0.3), GaveWay::Kept));
    }

    /// A single point mover coming down the x axis toward the robot.
    struct HeadOn {
        x0: f64,
        speed: f64,
    }

    impl Forecast for HeadOn {
        fn movers_at(&self, t: f64, _: Vec2, _: f64, out: &mut Vec<Vec2>) {
            out.push([self.x0 - self.speed * t, 0.0]);
        }
    }

    #[test]
    fn an_arc_leaves_a_lane_that_no_straight_move_leaves() {
        // A point at x = 2 coming down the axis at 0.6 m/s, reverses
        // refused. Standing, the front face (0.255) plus the margin is
        // reached at (2 − 0.305) / 0.6 = 2.8 s; a turn on the spot keeps
        // the footprint (half-diagonal 0.334) on the axis: by 2.8 s; the
        // dash and half speed meet it sooner. The dash's arc (wheels 0.6
        // and 0.4: 0.5 m/s on a 0.825 m radius) lifts the body's lowest
        // corner above y = 0.05 at about 1.65 s, at x = 0.74, while the
        // point is still ahead of it at x = 1.0, and the body keeps
        // rising faster than the point nears.
        let m = HeadOn { x0: 2.0, speed: 0.6 };
        let hz = horizon(&m, 3.0);
        let forward = |c: (f64, f64)| c.0 + c.1 >= 0.0;
        let (c, g) = give_way(&hz, &P, AT, (0.3, 0.3), &[], 0.05, &M, forward);
        assert_eq!(g, GaveWay::Replaced);
        assert!(hz.first_contact(&P, AT, c, &[], 0.05).is_finite(), "{c:?}");
        let arcs = Moves { arc: 0.2, arcs: 1, ..M };
        let (c, g) = give_way(&hz, &P, AT, (0.3, 0.3), &[], 0.05, &arcs, forward);
        assert_eq!((c, g), ((0.6, 0.4), GaveWay::Replaced));
        assert!(hz.first_contact(&P, AT, c, &[], 0.05).is_infinite());
    }
}

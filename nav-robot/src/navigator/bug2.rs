//! `bug2`: Lumelsky & Stepanov's Bug2 (1987, *Path-planning strategies for a
//! point mobile automaton moving amidst unknown obstacles of arbitrary
//! shape*, Algorithmica 2) on the sonar ring.
//!
//! - **Goal**: drive toward the target along the M-line, the segment from
//!   the start S to the target T (a proportional heading controller,
//!   [`heading_control`]). A *hit* is a front reading (sonars within
//!   `front_deg` of the heading) below `hit_distance` and nearer than the
//!   target: the hit point H and its D_RT are recorded.
//! - **Follow**: follow the obstacle's boundary keeping it on the `side`
//!   given in the config (a fixed local direction, as Bug2 prescribes:
//!   `right` keeps the obstacle on the robot's right, circling it
//!   clockwise). The follower holds `follow_distance` on the perpendicular
//!   estimate `min(r_side, r_diag·sin|a_diag|)` from the sonars nearest ±90°
//!   and ±50° on that side, turns away on the spot when a front reading is
//!   below `front_turn`, and arcs toward the wall at an outer corner (the
//!   estimate beyond `lost_distance`).
//! - **Leave rule** ([`may_leave`]): back on the M-line (crossing it, or
//!   within `mline_tolerance`, between S and T) nearer the target than H by
//!   `leave_margin`, and not blocked toward the target when the ring can see
//!   that way (sonars within 30° of its bearing read more than
//!   `min(D_RT, leave_clear)`).
//! - **Gave up**: back within `return_radius` of H after having gone more
//!   than `min_departure` away from it, with no leave point on the way:
//!   Bug2's verdict that the target is unreachable. The robot stops and
//!   reports mode `gave-up` for the rest of the episode (it ends as a
//!   timeout), instead of circling for ever.

use super::configured::{ConfigFactory, Configured};
use super::steer::{heading_control, wheels};
use super::{Command, Label, LegendEntry, Navigator, NavigatorEntry, Observation, Rgb, front_min};
use crate::geometry::{Vec2, signed_line_distance};
use crate::scenario::Scenario;
use crate::sonar::{RingLayout, Scan};
use serde::Deserialize;

/// `bug2` in the registry.
pub const BUG2: NavigatorEntry = NavigatorEntry {
    name: "bug2",
    summary: "Bug2 on the sonars: M-line, boundary following, leave rule (Lumelsky & Stepanov 1987)",
    prepare: |_| Ok(Box::new(Bug2Factory::new(Bug2Config::default()))),
};

/// Which side the followed obstacle is kept on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Obstacle on the robot's left (circling it counter-clockwise).
    Left,
    /// Obstacle on the robot's right (circling it clockwise).
    Right,
}

impl Side {
    /// +1 for left, −1 for right: the sign of the wall's bearing.
    fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// Bug2's parameters (defaults: the tuned values, see the README's
/// "Baselines").
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bug2Config {
    /// Top forward speed toward the goal, m/s.
    pub v_max: f64,
    /// Forward speed while following, m/s.
    pub v_follow: f64,
    /// Heading controller gain, 1/s.
    pub k_heading: f64,
    /// Turn-rate limit, rad/s.
    pub omega_max: f64,
    /// Half-width of the front sector, degrees.
    pub front_deg: f64,
    /// A front reading below this is a hit, metres.
    pub hit_distance: f64,
    /// Side the obstacle is kept on.
    pub side: Side,
    /// Perpendicular distance held to the boundary, metres.
    pub follow_distance: f64,
    /// Follower gain on the distance error, rad/s per metre.
    pub k_follow: f64,
    /// While following, a front reading below this turns the robot away on
    /// the spot, metres.
    pub front_turn: f64,
    /// A perpendicular estimate beyond this is an outer corner, metres.
    pub lost_distance: f64,
    /// Distance to the M-line that counts as on it, metres.
    pub mline_tolerance: f64,
    /// How much nearer the target than H a leave point must be, metres.
    pub leave_margin: f64,
    /// Toward the target, readings must exceed `min(D_RT, leave_clear)` to
    /// leave, metres.
    pub leave_clear: f64,
    /// Back within this of H means a full loop round the obstacle, metres.
    pub return_radius: f64,
    /// How far from H the robot must have gone before a return counts,
    /// metres.
    pub min_departure: f64,
    /// Forward speed scales down linearly as the nearest reading within
    /// ±60° falls from this to `stop_distance`, metres.
    pub slow_distance: f64,
    /// See `slow_distance`.
    pub stop_distance: f64,
}

impl Default for Bug2Config {
    fn default() -> Self {
        Bug2Config {
            v_max: 0.5,
            v_follow: 0.35,
            k_heading: 2.0,
            omega_max: 1.5,
            front_deg: 35.0,
            hit_distance: 0.5,
            side: Side::Right,
            follow_distance: 0.4,
            k_follow: 2.0,
            front_turn: 0.45,
            lost_distance: 1.0,
            mline_tolerance: 0.1,
            leave_margin: 0.2,
            leave_clear: 1.0,
            return_radius: 0.3,
            min_departure: 1.0,
            slow_distance: 0.45,
            stop_distance: 0.2,
        }
    }
}

/// Builds [`Bug2`] navigators with one configuration.
pub type Bug2Factory = ConfigFactory<Bug2>;

impl Configured for Bug2 {
    type Config = Bug2Config;
    const NAME: &'static str = "bug2";

    fn configured(config: Bug2Config, scenario: &Scenario) -> Bug2 {
        Bug2::new(config, &scenario.sonar.layout())
    }
}

const GOAL: Rgb = [31, 119, 180];
const FOLLOW: Rgb = [44, 160, 44];
const GAVE_UP: Rgb = [127, 127, 127];
const LEGEND: &[LegendEntry] = &[
    LegendEntry { colour: GOAL, text: "path: Bug2 along the M-line" },
    LegendEntry { colour: FOLLOW, text: "path: Bug2 boundary following" },
    LegendEntry { colour: GAVE_UP, text: "Bug2 gave up (back at the hit point)" },
];

/// Bug2's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode {
    /// Toward the target on the M-line.
    Goal,
    /// Following a boundary from the hit point `hit` (D_RT `d_hit` there).
    Follow {
        /// The hit point H.
        hit: Vec2,
        /// D_RT at H.
        d_hit: f64,
        /// Farthest the robot has been from H, metres.
        departed: f64,
        /// Signed distance to the M-line at the previous step.
        prev_side: f64,
    },
    /// Back at H: the target is unreachable; stopped.
    GaveUp,
}

/// Bug2's leave rule: at `p`, on the M-line from `s` to `t` (its signed
/// distance changed sign since `prev_side`, or is within `tol`, and `p`
/// projects between `s` and `t`), nearer `t` than `d_hit` by `margin`.
///
/// ```
/// use nav_robot::navigator::bug2::may_leave;
/// let (s, t) = ([0.0, 0.0], [4.0, 0.0]);
/// // Crossed the M-line at x = 3 (from above to below), hit at x = 1 (D_RT 3): leave.
/// assert!(may_leave([3.0, -0.05], 0.2, s, t, 3.0, 0.2, 0.1));
/// // The same crossing, but not nearer than the hit point by the margin.
/// assert!(!may_leave([3.0, -0.05], 0.2, s, t, 1.1, 0.2, 0.1));
/// // Nearer, but off the M-line and on the same side as before.
/// assert!(!may_leave([3.0, 0.5], 0.6, s, t, 3.0, 0.2, 0.1));
/// // On the line but beyond the target: not on the M-line segment.
/// assert!(!may_leave([4.5, 0.0], 0.2, s, t, 3.0, 0.2, 0.1));
/// ```
pub fn may_leave(
    p: Vec2,
    prev_side: f64,
    s: Vec2,
    t: Vec2,
    d_hit: f64,
    margin: f64,
    tol: f64,
) -> bool {
    let side = signed_line_distance(p, s, t);
    let e = [t[0] - s[0], t[1] - s[1]];
    let len2 = e[0] * e[0] + e[1] * e[1];
    let proj = ((p[0] - s[0]) * e[0] + (p[1] - s[1]) * e[1]) / len2.max(1e-12);
    let on_line = side.abs() < tol || side * prev_side < 0.0;
    let d = (t[0] - p[0]).hypot(t[1] - p[1]);
    on_line && (0.0..=1.0).contains(&proj) && d < d_hit - margin
}

/// The Bug2 navigator.
#[derive(Debug, Clone)]
pub struct Bug2 {
    /// Parameters.
    pub config: Bug2Config,
    side_sonar: Option<usize>,
    diag_sonar: Option<usize>,
    start: Option<Vec2>,
    mode: Mode,
}

impl Bug2 {
    /// A Bug2 navigator for the sonars of `ring`, in Goal mode.
    pub fn new(config: Bug2Config, ring: &RingLayout) -> Bug2 {
        let sg = config.side.sign();
        let tol = 25f64.to_radians();
        Bug2 {
            config,
            side_sonar: ring.nearest_axis(sg * 90f64.to_radians(), tol),
            diag_sonar: ring.nearest_axis(sg * 50f64.to_radians(), tol),
            start: None,
            mode: Mode::Goal,
        }
    }

    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The perpendicular distance estimate to the followed boundary.
    fn wall_distance(&self, ring: &RingLayout, scan: &Scan) -> f64 {
        let read = |i: Option<usize>, f: &dyn Fn(f64) -> f64| {
            i.and_then(|i| Some(f(*scan.ranges.get(i)?) * ring.axis(i)?.sin().abs()))
                .unwrap_or(f64::INFINITY)
        };
        read(self.side_sonar, &|r| r).min(read(self.diag_sonar, &|r| r))
    }

    /// The boundary follower's `(v, ω)`.
    fn follow(&self, obs: &Observation<'_>) -> (f64, f64) {
        let c = &self.config;
        let sg = c.side.sign();
        let front = front_min(obs.ring, obs.scan, c.front_deg.to_radians());
        if front < c.front_turn {
            return (0.0, -sg * c.omega_max);
        }
        let d = self.wall_distance(obs.ring, obs.scan);
        if d > c.lost_distance {
            let w = c.v_follow / (c.follow_distance + 0.5 * obs.robot.width);
            return (c.v_follow, sg * w.min(c.omega_max));
        }
        (c.v_follow, (sg * c.k_follow * (d - c.follow_distance)).clamp(-c.omega_max, c.omega_max))
    }

    /// Is the way toward the target (bearing `b`, CCW from the heading)
    /// blocked, as far as the ring can see?
    fn blocked_toward(&self, obs: &Observation<'_>, b: f64, d_rt: f64) -> bool {
        let need = d_rt.min(self.config.leave_clear);
        obs.ring
            .within(b, 30f64.to_radians())
            .any(|i| obs.scan.ranges.get(i).is_some_and(|&r| r <= need))
    }
}

impl Navigator for Bug2 {
    fn step(&mut self, obs: &Observation<'_>) -> Command {
        let c = self.config;
        let p = [obs.pose.x, obs.pose.y];
        let s = *self.start.get_or_insert(p);
        let t = obs.target;
        let d_rt = (t[0] - p[0]).hypot(t[1] - p[1]);
        let bearing_t = (t[1] - p[1]).atan2(t[0] - p[0]);
        let rel_t = crate::geometry::wrap_angle(bearing_t - obs.pose.theta);
        let front = front_min(obs.ring, obs.scan, c.front_deg.to_radians());
        let side_now = signed_line_distance(p, s, t);
        self.mode = match self.mode {
            Mode::Goal if front < c.hit_distance && front < d_rt => {
                Mode::Follow { hit: p, d_hit: d_rt, departed: 0.0, prev_side: side_now }
            }
            Mode::Follow { hit, d_hit, departed, prev_side } => {
                let away = (p[0] - hit[0]).hypot(p[1] - hit[1]);
                let departed = departed.max(away);
                if may_leave(p, prev_side, s, t, d_hit, c.leave_margin, c.mline_tolerance)
                    && !self.blocked_toward(obs, rel_t, d_rt)
                {
                    Mode::Goal
                } else if departed > c.min_departure && away < c.return_radius {
                    Mode::GaveUp
                } else {
                    Mode::Follow { hit, d_hit, departed, prev_side: side_now }
                }
            }
            m => m,
        };
        let ((v, w), label) = match self.mode {
            Mode::Goal => (
                heading_control(obs.pose.theta, bearing_t, c.v_max, c.k_heading, c.omega_max),
                Label { source: "bug2", mode: "goal", colour: GOAL },
            ),
            Mode::Follow { .. } => {
                (self.follow(obs), Label { source: "bug2", mode: "follow", colour: FOLLOW })
            }
            Mode::GaveUp => {
                ((0.0, 0.0), Label { source: "bug2", mode: "gave-up", colour: GAVE_UP })
            }
        };
        let near = front_min(obs.ring, obs.scan, 60f64.to_radians());
        let k = ((near - c.stop_distance) / (c.slow_distance - c.stop_distance).max(1e-9))
            .clamp(0.0, 1.0);
        let (v_r, v_l) = wheels(obs.robot, k * v, w);
        Command { v_r, v_l, label }
    }

    fn reset(&mut self) {
        self.start = None;
        self.mode = Mode::Goal;
    }

    fn legend(&self) -> &'static [LegendEntry] {
        LEGEND
    }
}

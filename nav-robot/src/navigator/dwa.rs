//! `dwa`: the dynamic window approach (Fox, Burgard & Thrun 1997, *The
//! dynamic window approach to collision avoidance*, IEEE RAM 4(1)) on the
//! sonar echo points.
//!
//! Each period T the navigator:
//! 1. takes the **dynamic window**: the `(v, ω)` reachable from its last
//!    command within one period under the acceleration limits
//!    (`[v − a_v·T, v + a_v·T] ∩ [v_min, v_max]`, the same for ω with
//!    `a_ω` within `±omega_max`),
//!    and also within the wheel limit (`|v| + |ω|·2L/2 ≤ max_wheel_speed`);
//! 2. samples it on an `n_v × n_omega` grid;
//! 3. forward-simulates each `(v, ω)` as a circular arc for `horizon`
//!    seconds (checked every `sim_step`) against the echo points of this scan and
//!    of the `memory` seconds before it, kept in the world frame
//!    ([`EchoMemory`]): `free` is the arc length driven before the robot's disc
//!    (`robot_radius + margin`) first touches a point (unbounded if it
//!    never does), and `clear` the smallest clearance (point distance minus
//!    `robot_radius`) along it ([`arc_check`]);
//! 4. keeps the **admissible** pairs, `v ≤ sqrt(2·free·a_v)` (Fox's rule:
//!    the robot can still stop before the obstacle);
//! 5. scores them `α·heading + β·dist + γ·velocity` with each term in
//!    [0, 1]: heading `1 − |e|/π` with `e` the angle between the heading
//!    after `heading_time` seconds at `(v, ω)` and the direction from there
//!    to the target (Fox et al. take the predicted pose), dist
//!    `min(clear, dist_cap)/dist_cap`, velocity `v/v_max`; and commands the
//!    best as wheel speeds with the robot's wheel separation.
//!
//! Fox et al. score `dist` as the free length along the arc; turning on the
//! spot goes nowhere and would score as free as open space, so the robot
//! stops facing the obstacle that blocks the target for ever. The smallest
//! clearance along the arc, as in most implementations since (e.g. ROS
//! `base_local_planner`'s obstacle cost), scores turning on the spot by the
//! clearance where the robot stands; it saturates at `dist_cap` so that
//! obstacles farther than that do not hold the robot back. The
//! admissibility rule keeps Fox's free length.
//!
//! If nothing is admissible the robot brakes at `a_v` (down to a stop,
//! below `v_min`) and turns at the window's edge away from the nearest point
//! (mode `brake`).
//!
//! `v_min > 0` keeps the window off standstill (ROS's `min_vel_x`): with
//! `v = 0` allowed, a robot facing the obstacle that hides the target scores
//! best standing still (perfect heading, no loss of clearance) and stays
//! there; the floor makes it choose an arc round the obstacle, and it turns
//! on the spot only when braking.
//!
//! The simulator applies wheel speeds at once; the acceleration limits are
//! the navigator's own, the Pioneer 3-DX's ARIA defaults (`p3dx.p`:
//! TransAccel 300 mm/s², RotAccel 100°/s²), so that the window means what it
//! means on the robot.

use super::configured::{ConfigFactory, Configured};
use super::steer::wheels;
use super::{
    Command, EchoMemory, Label, LegendEntry, Navigator, NavigatorEntry, Observation, Rgb,
    cone_offsets,
};
use crate::geometry::{Vec2, wrap_angle};
use crate::robot::{Pose, RobotParams};
use crate::scenario::Scenario;
use crate::sonar::SonarConfig;
use serde::Deserialize;

/// `dwa` in the registry.
pub const DWA: NavigatorEntry = NavigatorEntry {
    name: "dwa",
    summary: "dynamic window approach on the sonar points (Fox, Burgard & Thrun 1997)",
    prepare: |_| Ok(Box::new(DwaFactory::new(DwaConfig::default()))),
};

/// The DWA navigator's parameters (defaults: the tuned weights and horizon,
/// see the README's "Baselines"; the limits are the Pioneer's).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DwaConfig {
    /// Top forward speed, m/s (the window never goes backwards).
    pub v_max: f64,
    /// Slowest forward speed the window samples, m/s (0 allows standing
    /// still; braking may still stop the robot).
    pub v_min: f64,
    /// Turn-rate limit, rad/s (100°/s, MobileSim's cap).
    pub omega_max: f64,
    /// Translational acceleration limit a_v, m/s² (ARIA 300 mm/s²).
    pub a_v: f64,
    /// Rotational acceleration limit a_ω, rad/s² (ARIA 100°/s²).
    pub a_omega: f64,
    /// Samples of v across the window.
    pub n_v: usize,
    /// Samples of ω across the window.
    pub n_omega: usize,
    /// How far ahead each arc is simulated, seconds.
    pub horizon: f64,
    /// Time step of the arc simulation, seconds.
    pub sim_step: f64,
    /// The heading term is taken at the pose this many seconds ahead, s.
    pub heading_time: f64,
    /// Robot disc radius for the arc check, metres (the footprint's
    /// half-diagonal is 0.334).
    pub robot_radius: f64,
    /// Extra clearance on top of `robot_radius`, metres.
    pub margin: f64,
    /// A clearance above this scores as open space, metres.
    pub dist_cap: f64,
    /// Weight α of the heading term.
    pub alpha: f64,
    /// Weight β of the clearance term.
    pub beta: f64,
    /// Weight γ of the velocity term.
    pub gamma: f64,
    /// How long echo points are remembered, seconds (0: this scan only).
    pub memory: f64,
    /// Points per echo spread over the sonar's beam ([`cone_offsets`]; 1:
    /// on the axis only).
    pub cone_points: usize,
}

impl Default for DwaConfig {
    fn default() -> Self {
        DwaConfig {
            v_max: 0.6,
            v_min: 0.1,
            omega_max: 100f64.to_radians(),
            a_v: 0.3,
            a_omega: 100f64.to_radians(),
            n_v: 7,
            n_omega: 15,
            horizon: 2.0,
            sim_step: 0.1,
            heading_time: 1.0,
            robot_radius: 0.3,
            margin: 0.05,
            dist_cap: 0.3,
            alpha: 0.5,
            beta: 2.0,
            gamma: 0.5,
            cone_points: 3,
            memory: 5.0,
        }
    }
}

/// Builds [`Dwa`] navigators with one configuration.
pub type DwaFactory = ConfigFactory<Dwa>;

impl Configured for Dwa {
    type Config = DwaConfig;
    const NAME: &'static str = "dwa";

    fn configured(config: DwaConfig, scenario: &Scenario) -> Dwa {
        Dwa::new(config, &scenario.sonar)
    }
}

const TRACK: Rgb = [31, 119, 180];
const BRAKE: Rgb = [214, 39, 40];
const LEGEND: &[LegendEntry] = &[
    LegendEntry { colour: TRACK, text: "path: DWA best admissible arc" },
    LegendEntry { colour: BRAKE, text: "path: DWA braking (nothing admissible)" },
];

/// The dynamic window: `[v_lo, v_hi] × [w_lo, w_hi]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Slowest forward speed, m/s.
    pub v_lo: f64,
    /// Fastest forward speed, m/s.
    pub v_hi: f64,
    /// Lowest turn rate, rad/s.
    pub w_lo: f64,
    /// Highest turn rate, rad/s.
    pub w_hi: f64,
}

/// The window reachable from `(v, ω)` within `dt` under `c`'s limits.
///
/// ```
/// use nav_robot::navigator::dwa::{DwaConfig, window};
/// let c = DwaConfig { v_min: 0.1, v_max: 0.6, omega_max: 1.0, a_v: 0.5, a_omega: 2.0, ..DwaConfig::default() };
/// let w = window(&c, 0.5, 0.0, 0.3);
/// assert!((w.v_lo - 0.35).abs() < 1e-12 && (w.v_hi - 0.6).abs() < 1e-12);
/// assert!((w.w_lo + 0.6).abs() < 1e-12 && (w.w_hi - 0.6).abs() < 1e-12);
/// let w = window(&c, 0.0, 0.9, 0.3); // from rest: up to 0.15, floor 0.1
/// assert!((w.v_lo - 0.1).abs() < 1e-12 && (w.v_hi - 0.15).abs() < 1e-12);
/// assert!((w.w_lo - 0.3).abs() < 1e-12 && w.w_hi == 1.0);
/// ```
pub fn window(c: &DwaConfig, v: f64, omega: f64, dt: f64) -> Window {
    Window {
        v_lo: (v - c.a_v * dt).max(c.v_min).min(c.v_max),
        v_hi: (v + c.a_v * dt).max(c.v_min).min(c.v_max),
        w_lo: (omega - c.a_omega * dt).clamp(-c.omega_max, c.omega_max),
        w_hi: (omega + c.a_omega * dt).clamp(-c.omega_max, c.omega_max),
    }
}

/// The pose after `t` seconds on the arc `(v, ω)` from `p` (exact circle).
pub fn arc_pose(p: Pose, v: f64, omega: f64, t: f64) -> Pose {
    if omega.abs() < 1e-9 {
        let (s, c) = p.theta.sin_cos();
        return Pose { x: p.x + v * t * c, y: p.y + v * t * s, theta: p.theta };
    }
    let th = p.theta + omega * t;
    let r = v / omega;
    Pose {
        x: p.x + r * (th.sin() - p.theta.sin()),
        y: p.y - r * (th.cos() - p.theta.cos()),
        theta: th,
    }
}

/// What the arc `(v, ω)` meets from `p` in `horizon` seconds, checked
/// every `step` seconds: `free`, the arc length driven before a disc of
/// `radius` first comes within reach of a point (`None` if it never does;
/// `Some(0.0)` if it touches one already at `p`), and `clear`, the smallest
/// distance from the disc's centre to a point minus `body` over the checked
/// poses up to that contact (`∞` with no points). Turning on the spot
/// (`v = 0`) stays at `p`.
///
/// ```
/// use nav_robot::navigator::dwa::arc_check;
/// use nav_robot::robot::Pose;
/// let p = Pose { x: 0.0, y: 0.0, theta: 0.0 };
/// // Straight at 0.5 m/s toward a point at (2.02, 0), disc 0.3: touches after
/// // 1.72 m, first seen at t = 3.5 s (1.75 m) with 0.1 s steps; clearance
/// // there 0.27 − 0.3.
/// let (free, clear) = arc_check(p, 0.5, 0.0, &[[2.02, 0.0]], 0.3, 0.3, 4.0, 0.1);
/// assert!((free.unwrap() - 1.75).abs() < 1e-9);
/// assert!((clear + 0.03).abs() < 1e-9);
/// // A point 1 m beside a 1.5 m straight arc: clearance 1 − 0.3, no contact.
/// let (free, clear) = arc_check(p, 0.5, 0.0, &[[1.0, 1.0]], 0.3, 0.3, 3.0, 0.1);
/// assert!(free.is_none() && (clear - 0.7).abs() < 1e-9);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn arc_check(
    p: Pose,
    v: f64,
    omega: f64,
    points: &[Vec2],
    radius: f64,
    body: f64,
    horizon: f64,
    step: f64,
) -> (Option<f64>, f64) {
    let nearest = |q: Pose| {
        points
            .iter()
            .map(|o| (o[0] - q.x).powi(2) + (o[1] - q.y).powi(2))
            .fold(f64::INFINITY, f64::min)
    };
    let r2 = radius * radius;
    let mut clear2 = nearest(p);
    if clear2 < r2 {
        return (Some(0.0), clear2.sqrt() - body);
    }
    if v.abs() < 1e-12 {
        return (None, clear2.sqrt() - body);
    }
    let n = (horizon / step).ceil() as usize;
    for k in 1..=n {
        let t = (k as f64 * step).min(horizon);
        let d = nearest(arc_pose(p, v, omega, t));
        clear2 = clear2.min(d);
        if d < r2 {
            return (Some(v.abs() * t), clear2.sqrt() - body);
        }
    }
    (None, clear2.sqrt() - body)
}

/// The DWA navigator.
#[derive(Debug, Clone)]
pub struct Dwa {
    /// Parameters.
    pub config: DwaConfig,
    max_range: f64,
    offsets: Vec<f64>,
    memory: EchoMemory,
    /// The last command, `(v, ω)`.
    last: (f64, f64),
    near: Vec<Vec2>,
}

impl Dwa {
    /// A DWA navigator at rest, for the sonars of `sonar` (readings at its
    /// `max_range` are misses; echoes are spread over its `cone_deg`).
    pub fn new(config: DwaConfig, sonar: &SonarConfig) -> Dwa {
        Dwa {
            config,
            max_range: sonar.max_range,
            offsets: cone_offsets(sonar.cone_deg, config.cone_points),
            memory: EchoMemory::default(),
            last: (0.0, 0.0),
            near: Vec::new(),
        }
    }

    /// The best admissible `(v, ω)` at `pose` toward `target` among
    /// `points` from the last command, `None` if nothing is admissible.
    pub fn choose(
        &self,
        pose: Pose,
        target: Vec2,
        points: &[Vec2],
        robot: &RobotParams,
        dt: f64,
    ) -> Option<(f64, f64)> {
        let c = &self.config;
        let w = window(c, self.last.0, self.last.1, dt);
        let radius = c.robot_radius + c.margin;
        let lerp = |lo: f64, hi: f64, k: usize, n: usize| {
            if n <= 1 { 0.5 * (lo + hi) } else { lo + (hi - lo) * k as f64 / (n - 1) as f64 }
        };
        let mut best: Option<(f64, (f64, f64))> = None;
        for i in 0..c.n_v.max(1) {
            let v = lerp(w.v_lo, w.v_hi, i, c.n_v);
            for j in 0..c.n_omega.max(1) {
                let omega = lerp(w.w_lo, w.w_hi, j, c.n_omega);
                if v.abs() + 0.5 * omega.abs() * robot.wheel_separation
                    > robot.max_wheel_speed + 1e-12
                {
                    continue;
                }
                let (free, clear) = arc_check(
                    pose,
                    v,
                    omega,
                    points,
                    radius,
                    c.robot_radius,
                    c.horizon,
                    c.sim_step,
                );
                if free.is_some_and(|f| v > (2.0 * f * c.a_v).sqrt()) {
                    continue;
                }
                let end = arc_pose(pose, v, omega, c.heading_time);
                let e = wrap_angle((target[1] - end.y).atan2(target[0] - end.x) - end.theta);
                let score = c.alpha * (1.0 - e.abs() / std::f64::consts::PI)
                    + c.beta * clear.clamp(0.0, c.dist_cap) / c.dist_cap
                    + c.gamma * v / c.v_max.max(1e-9);
                if best.is_none_or(|(s, _)| score > s) {
                    best = Some((score, (v, omega)));
                }
            }
        }
        best.map(|(_, vw)| vw)
    }
}

impl Navigator for Dwa {
    fn step(&mut self, obs: &Observation<'_>) -> Command {
        let c = self.config;
        self.memory.update(
            obs.t,
            c.memory,
            obs.pose,
            obs.ring,
            obs.scan,
            self.max_range,
            &self.offsets,
        );
        let reach = c.v_max * c.horizon + c.robot_radius + c.margin;
        let (px, py) = (obs.pose.x, obs.pose.y);
        self.near.clear();
        self.near.extend(
            self.memory
                .points()
                .filter(|q| (q[0] - px).powi(2) + (q[1] - py).powi(2) < reach * reach),
        );
        let (vw, label) = match self.choose(obs.pose, obs.target, &self.near, obs.robot, obs.dt) {
            Some(vw) => (vw, Label { source: "dwa", mode: "track", colour: TRACK }),
            None => {
                // Brake and turn away from the nearest point.
                let w = window(&c, self.last.0, self.last.1, obs.dt);
                let away = self
                    .near
                    .iter()
                    .map(|q| (q, (q[0] - px).powi(2) + (q[1] - py).powi(2)))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .map_or(0.0, |(q, _)| {
                        wrap_angle((q[1] - py).atan2(q[0] - px) - obs.pose.theta)
                    });
                let omega = if away > 0.0 { w.w_lo } else { w.w_hi };
                let v = (self.last.0 - c.a_v * obs.dt).max(0.0);
                ((v, omega), Label { source: "dwa", mode: "brake", colour: BRAKE })
            }
        };
        self.last = vw;
        let (v_r, v_l) = wheels(obs.robot, vw.0, vw.1);
        Command { v_r, v_l, label }
    }

    fn reset(&mut self) {
        self.memory.clear();
        self.last = (0.0, 0.0);
        self.near.clear();
    }

    fn legend(&self) -> &'static [LegendEntry] {
        LEGEND
    }
}

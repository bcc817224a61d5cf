//! `apf`: artificial potential fields (Khatib 1986, *Real-time obstacle
//! avoidance for manipulators and mobile robots*, IJRR 5(1)) on the sonar
//! echo points, with the local-minimum escapes of Koren & Borenstein 1991
//! (*Potential field methods and their inherent limitations for mobile robot
//! navigation*, ICRA).
//!
//! Each step the force on the robot at `p` is
//! - attractive, toward the target `g`: `k_att·(g − p)` within
//!   `attract_radius` of it (Khatib's quadratic well), `k_att·attract_radius`
//!   along `(g − p)/|g − p|` beyond it (conic, so a far target does not
//!   swamp the obstacles);
//! - repulsive, from every sonar echo point `q` (this scan's, plus the
//!   `memory` seconds before it, world frame) whose clearance
//!   `ρ = |p − q| − robot_radius` (floored at `rho_min`) is within the
//!   influence radius `rho0`: Khatib's FIRAS term
//!   `k_rep·(1/ρ − 1/ρ0)·(1/ρ²)·(p − q)/|p − q|`.
//!
//! The force's direction is the desired heading: a proportional heading
//! controller ([`heading_control`]) turns toward it under `omega_max` and
//! the wheel limit, at `v_max·cos(error)`, slowed as the nearest front
//! reading falls from `slow_distance` to `stop_distance`.
//!
//! **Local minima.** When the best D_RT has not improved by `progress_eps`
//! for `stuck_time` seconds the robot is at a local minimum (or an
//! oscillation about one), and one of Koren & Borenstein's escapes runs
//! (`escape`):
//! - `virtual-obstacle`: a virtual repulsive point is placed
//!   `virtual_offset` metres from where the robot is stuck toward the target
//!   (where it wants to go and cannot; on the robot itself the push would
//!   have no direction), with the same FIRAS law, gain `k_virtual` and
//!   radius `virtual_radius` on the distance to the point; they accumulate
//!   and fill the well.
//! - `random-walk`: for `walk_time` seconds a unit force of gain `k_walk`
//!   in a random direction (uniform over the circle) is added to the
//!   repulsion and the attraction is switched off. The direction comes from
//!   a ChaCha8 stream seeded by the episode's seed (the scenario's `seed`,
//!   xor a constant for this stream), so a seed gives one trajectory.

use super::configured::{ConfigFactory, Configured};
use super::steer::{heading_control, wheels};
use super::{
    Command, EchoMemory, Label, LegendEntry, Navigator, NavigatorEntry, Observation, Rgb,
    cone_offsets, front_min,
};
use crate::geometry::Vec2;
use crate::scenario::Scenario;
use crate::sonar::SonarConfig;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;

/// `apf` in the registry.
pub const APF: NavigatorEntry = NavigatorEntry {
    name: "apf",
    summary: "artificial potential fields on the sonar points (Khatib 1986), local-minimum escape (Koren & Borenstein 1991)",
    prepare: |_| Ok(Box::new(ApfFactory::new(ApfConfig::default()))),
};

/// Koren & Borenstein's two escapes from a local minimum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Escape {
    /// Virtual repulsive points where the robot got stuck.
    VirtualObstacle,
    /// A random push for a while.
    RandomWalk,
}

/// The APF navigator's parameters (defaults: the tuned values, see the
/// README's "Baselines").
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ApfConfig {
    /// Attractive gain k_att, 1/s (force in m/s per metre of error).
    pub k_att: f64,
    /// Radius of the quadratic well around the target, metres; conic beyond.
    pub attract_radius: f64,
    /// Repulsive gain k_rep.
    pub k_rep: f64,
    /// Influence radius ρ0 of an obstacle point, metres of clearance.
    pub rho0: f64,
    /// Smallest clearance used in the repulsion, metres (keeps it finite).
    pub rho_min: f64,
    /// Robot radius subtracted from point distances, metres.
    pub robot_radius: f64,
    /// How long echo points are remembered, seconds (0: this scan only).
    pub memory: f64,
    /// Points per echo spread over the sonar's beam ([`cone_offsets`]; 1:
    /// on the axis only).
    pub cone_points: usize,
    /// Top forward speed, m/s.
    pub v_max: f64,
    /// Heading controller gain, 1/s.
    pub k_heading: f64,
    /// Turn-rate limit, rad/s.
    pub omega_max: f64,
    /// Forward speed scales down linearly as the nearest reading within
    /// ±60° falls from this to `stop_distance`, metres.
    pub slow_distance: f64,
    /// See `slow_distance`: at or below it the robot only turns.
    pub stop_distance: f64,
    /// Seconds without progress that mean a local minimum.
    pub stuck_time: f64,
    /// Improvement of the best D_RT that counts as progress, metres.
    pub progress_eps: f64,
    /// Which escape.
    pub escape: Escape,
    /// Virtual obstacle gain.
    pub k_virtual: f64,
    /// Virtual obstacle influence radius, metres.
    pub virtual_radius: f64,
    /// How far toward the target from the stuck position a virtual
    /// obstacle is placed, metres.
    pub virtual_offset: f64,
    /// Random walk: duration, seconds.
    pub walk_time: f64,
    /// Random walk: gain of the random unit force.
    pub k_walk: f64,
}

impl Default for ApfConfig {
    fn default() -> Self {
        ApfConfig {
            k_att: 1.0,
            attract_radius: 1.0,
            k_rep: 0.01,
            rho0: 0.5,
            rho_min: 0.05,
            robot_radius: 0.3,
            cone_points: 3,
            memory: 2.0,
            v_max: 0.5,
            k_heading: 2.0,
            omega_max: 1.5,
            slow_distance: 0.5,
            stop_distance: 0.2,
            stuck_time: 6.0,
            progress_eps: 0.1,
            escape: Escape::VirtualObstacle,
            k_virtual: 0.5,
            virtual_radius: 1.0,
            virtual_offset: 0.3,
            walk_time: 4.0,
            k_walk: 1.0,
        }
    }
}

/// Builds [`Apf`] navigators with one configuration.
pub type ApfFactory = ConfigFactory<Apf>;

impl Configured for Apf {
    type Config = ApfConfig;
    const NAME: &'static str = "apf";

    fn configured(config: ApfConfig, scenario: &Scenario) -> Apf {
        Apf::new(config, scenario.seed, &scenario.sonar)
    }
}

const TRACK: Rgb = [31, 119, 180];
const ESCAPE: Rgb = [214, 39, 40];
const LEGEND: &[LegendEntry] = &[
    LegendEntry { colour: TRACK, text: "path: APF toward the target" },
    LegendEntry { colour: ESCAPE, text: "path: APF local-minimum escape" },
];

/// The stream id xored into the episode seed for the random walk.
const WALK_STREAM: u64 = 0x0a9f_0001;

/// The attractive force at `p` toward `g` (Khatib's quadratic well inside
/// `radius`, conic beyond).
///
/// ```
/// use nav_robot::navigator::apf::attraction;
/// let f = attraction([0.0, 0.0], [3.0, 4.0], 2.0, 1.0); // 5 m away, conic
/// assert!((f[0] - 1.2).abs() < 1e-12 && (f[1] - 1.6).abs() < 1e-12);
/// ```
pub fn attraction(p: Vec2, g: Vec2, k: f64, radius: f64) -> Vec2 {
    let e = [g[0] - p[0], g[1] - p[1]];
    let d = e[0].hypot(e[1]);
    let s = if d <= radius || d == 0.0 { k } else { k * radius / d };
    [s * e[0], s * e[1]]
}

/// Khatib's FIRAS repulsion at `p` from a point `q`: with clearance
/// `ρ = max(|p − q| − body, rho_min)`, `k·(1/ρ − 1/ρ0)/ρ²` along
/// `(p − q)/|p − q|` when `ρ < ρ0`, else zero.
///
/// ```
/// use nav_robot::navigator::apf::repulsion;
/// // 0.8 m away, body 0.3: ρ = 0.5, (1/0.5 − 1/1)/0.25 = 4.
/// let f = repulsion([0.0, 0.0], [0.8, 0.0], 1.0, 1.0, 0.3, 0.05);
/// assert!((f[0] + 4.0).abs() < 1e-12 && f[1] == 0.0);
/// ```
pub fn repulsion(p: Vec2, q: Vec2, k: f64, rho0: f64, body: f64, rho_min: f64) -> Vec2 {
    let e = [p[0] - q[0], p[1] - q[1]];
    let d = e[0].hypot(e[1]);
    let rho = (d - body).max(rho_min);
    if rho >= rho0 || d == 0.0 {
        return [0.0, 0.0];
    }
    let s = k * (1.0 / rho - 1.0 / rho0) / (rho * rho) / d;
    [s * e[0], s * e[1]]
}

/// The APF navigator.
#[derive(Debug, Clone)]
pub struct Apf {
    /// Parameters.
    pub config: ApfConfig,
    seed: u64,
    max_range: f64,
    cone_deg: f64,
    offsets: Vec<f64>,
    rng: ChaCha8Rng,
    memory: EchoMemory,
    virtuals: Vec<Vec2>,
    best_d: f64,
    t_best: f64,
    /// Random walk: its direction and when it ends.
    walk: Option<(Vec2, f64)>,
}

impl Apf {
    /// An APF navigator for an episode with sonar noise seed `seed` and the
    /// sonars of `sonar` (readings at its `max_range` are misses; echoes are
    /// spread over its `cone_deg`).
    pub fn new(config: ApfConfig, seed: u64, sonar: &SonarConfig) -> Apf {
        Apf {
            config,
            seed,
            max_range: sonar.max_range,
            cone_deg: sonar.cone_deg,
            offsets: cone_offsets(sonar.cone_deg, config.cone_points),
            rng: ChaCha8Rng::seed_from_u64(seed ^ WALK_STREAM),
            memory: EchoMemory::default(),
            virtuals: Vec::new(),
            best_d: f64::INFINITY,
            t_best: 0.0,
            walk: None,
        }
    }

    /// The total force at the robot's position `p`, given the obstacle
    /// points and the target (the virtual obstacles and a running random
    /// walk included).
    pub fn force(&self, p: Vec2, target: Vec2, points: impl Iterator<Item = Vec2>) -> Vec2 {
        let c = &self.config;
        let mut f = match self.walk {
            Some((dir, _)) => [c.k_walk * dir[0], c.k_walk * dir[1]],
            None => attraction(p, target, c.k_att, c.attract_radius),
        };
        for q in points {
            let r = repulsion(p, q, c.k_rep, c.rho0, c.robot_radius, c.rho_min);
            f = [f[0] + r[0], f[1] + r[1]];
        }
        for q in &self.virtuals {
            let r = repulsion(p, *q, c.k_virtual, c.virtual_radius, 0.0, c.rho_min);
            f = [f[0] + r[0], f[1] + r[1]];
        }
        f
    }
}

impl Navigator for Apf {
    fn step(&mut self, obs: &Observation<'_>) -> Command {
        let c = self.config;
        let p = [obs.pose.x, obs.pose.y];
        let d_rt = (obs.target[0] - p[0]).hypot(obs.target[1] - p[1]);
        if d_rt < self.best_d - c.progress_eps {
            self.best_d = d_rt;
            self.t_best = obs.t;
        }
        if self.walk.is_some_and(|(_, end)| obs.t >= end) {
            self.walk = None;
            self.best_d = d_rt;
            self.t_best = obs.t;
        }
        if self.walk.is_none() && obs.t - self.t_best > c.stuck_time {
            match c.escape {
                Escape::VirtualObstacle => {
                    let k = c.virtual_offset / d_rt.max(1e-9);
                    let (dx, dy) = (obs.target[0] - p[0], obs.target[1] - p[1]);
                    self.virtuals.push([p[0] + k * dx, p[1] + k * dy]);
                }
                Escape::RandomWalk => {
                    let a: f64 = self.rng.random::<f64>() * std::f64::consts::TAU;
                    self.walk = Some(([a.cos(), a.sin()], obs.t + c.walk_time));
                }
            }
            self.best_d = d_rt;
            self.t_best = obs.t;
        }
        self.memory.update(
            obs.t,
            c.memory,
            obs.pose,
            obs.ring,
            obs.scan,
            self.max_range,
            &self.offsets,
        );
        let f = self.force(p, obs.target, self.memory.points());
        let phi = f[1].atan2(f[0]);
        let (v, w) = heading_control(obs.pose.theta, phi, c.v_max, c.k_heading, c.omega_max);
        let near = front_min(obs.ring, obs.scan, 60f64.to_radians());
        let k = ((near - c.stop_distance) / (c.slow_distance - c.stop_distance).max(1e-9))
            .clamp(0.0, 1.0);
        let (v_r, v_l) = wheels(obs.robot, k * v, w);
        let escaping = self.walk.is_some()
            || self.virtuals.iter().any(|q| (q[0] - p[0]).hypot(q[1] - p[1]) < c.virtual_radius);
        let label = if escaping {
            Label { source: "apf", mode: "escape", colour: ESCAPE }
        } else {
            Label { source: "apf", mode: "track", colour: TRACK }
        };
        Command { v_r, v_l, label }
    }

    fn reset(&mut self) {
        let sonar = SonarConfig {
            max_range: self.max_range,
            cone_deg: self.cone_deg,
            ..SonarConfig::default()
        };
        *self = Apf::new(self.config, self.seed, &sonar);
    }

    fn legend(&self) -> &'static [LegendEntry] {
        LEGEND
    }
}

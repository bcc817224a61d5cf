//! `vfh`: the vector field histogram (Borenstein & Koren 1991, *The vector
//! field histogram — fast obstacle avoidance for mobile robots*, IEEE TRA
//! 7(3)) with the VFH+ refinements (Ulrich & Borenstein 1998, *VFH+:
//! reliable obstacle avoidance for fast mobile robots*, ICRA): enlarged
//! obstacles, a binary histogram with hysteresis, and a cost over candidate
//! directions.
//!
//! Each step:
//! 1. **Polar histogram** of `sectors` equal sectors round the robot from
//!    the echo points of the last `memory` seconds ([`EchoMemory`]) within
//!    `window` metres: a point at distance `d` adds `(window − d)` (the
//!    linear `a − b·d` of VFH with `a = b·window`, `b = 1`) to every sector
//!    within the enlargement angle `asin(min(1, r/d))` of its direction, `r =
//!    robot_radius + safety` (VFH+'s enlarged obstacle cells).
//! 2. **Binary histogram** with hysteresis: a sector is blocked above
//!    `tau_high`, free below `tau_low`, and as it was in between.
//! 3. **Candidates**: for every valley (run of free sectors) its centre if
//!    it is narrower than `wide` sectors, else the two directions `wide/2`
//!    sectors in from its edges, and the target's direction if the valley
//!    holds it.
//! 4. **Cost** (VFH+): `mu_target·Δ(c, target) + mu_heading·Δ(c, heading) +
//!    mu_previous·Δ(c, previous choice)` in sectors; the cheapest wins and a
//!    proportional heading controller ([`heading_control`]) turns toward it
//!    at `v_max·cos(error)`, slowed near obstacles ahead.
//!
//! Points farther than the target by more than `robot_radius` are left out
//! of the histogram: an obstacle behind the target does not block the way
//! to it (paper-1's target sits 0.5 m in front of two blocks).
//!
//! If every sector is blocked the robot turns on the spot toward the least
//! dense sector (mode `blocked`). Like DWA it is a local method: no escape
//! from a concave trap.

use super::configured::{ConfigFactory, Configured};
use super::steer::{heading_control, wheels};
use super::{
    Command, EchoMemory, Label, LegendEntry, Navigator, NavigatorEntry, Observation, Rgb,
    cone_offsets, front_min,
};
use crate::geometry::wrap_angle;
use crate::scenario::Scenario;
use crate::sonar::SonarConfig;
use serde::Deserialize;
use std::f64::consts::TAU;

/// `vfh` in the registry.
pub const VFH: NavigatorEntry = NavigatorEntry {
    name: "vfh",
    summary: "vector field histogram on the sonar points (Borenstein & Koren 1991, VFH+ Ulrich & Borenstein 1998)",
    prepare: |_| Ok(Box::new(VfhFactory::new(VfhConfig::default()))),
};

/// The VFH+ navigator's parameters (defaults: the tuned values, see the
/// README's "Baselines").
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VfhConfig {
    /// Number of histogram sectors round the robot (72: 5° each).
    pub sectors: usize,
    /// Radius of the active window, metres.
    pub window: f64,
    /// Robot radius for the obstacle enlargement, metres.
    pub robot_radius: f64,
    /// Extra enlargement, metres.
    pub safety: f64,
    /// A sector denser than this is blocked.
    pub tau_high: f64,
    /// A sector less dense than this is free.
    pub tau_low: f64,
    /// Valleys at least this many sectors wide are wide.
    pub wide: usize,
    /// Cost weight of the distance to the target's direction.
    pub mu_target: f64,
    /// Cost weight of the distance to the current heading.
    pub mu_heading: f64,
    /// Cost weight of the distance to the previous choice.
    pub mu_previous: f64,
    /// How long echo points are remembered, seconds.
    pub memory: f64,
    /// Points per echo spread over the sonar's beam ([`cone_offsets`]).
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
    /// See `slow_distance`.
    pub stop_distance: f64,
}

impl Default for VfhConfig {
    fn default() -> Self {
        VfhConfig {
            sectors: 72,
            window: 1.5,
            robot_radius: 0.3,
            safety: 0.15,
            tau_high: 4.0,
            tau_low: 2.67,
            wide: 16,
            mu_target: 5.0,
            mu_heading: 2.0,
            mu_previous: 2.0,
            memory: 1.5,
            cone_points: 3,
            v_max: 0.5,
            k_heading: 2.0,
            omega_max: 1.5,
            slow_distance: 0.5,
            stop_distance: 0.2,
        }
    }
}

/// Builds [`Vfh`] navigators with one configuration.
pub type VfhFactory = ConfigFactory<Vfh>;

impl Configured for Vfh {
    type Config = VfhConfig;
    const NAME: &'static str = "vfh";

    fn configured(config: VfhConfig, scenario: &Scenario) -> Vfh {
        Vfh::new(config, &scenario.sonar)
    }
}

const TRACK: Rgb = [31, 119, 180];
const BLOCKED: Rgb = [214, 39, 40];
const LEGEND: &[LegendEntry] = &[
    LegendEntry { colour: TRACK, text: "path: VFH+ chosen valley direction" },
    LegendEntry { colour: BLOCKED, text: "path: VFH+ every sector blocked" },
];

/// The sector (0 = world +x, counter-clockwise) of world direction `a`.
fn sector_of(a: f64, n: usize) -> usize {
    ((a.rem_euclid(TAU) / TAU * n as f64).floor() as usize).min(n - 1)
}

/// Distance between sectors `a` and `b` on a ring of `n`, in sectors.
fn sector_distance(a: usize, b: usize, n: usize) -> usize {
    let d = a.abs_diff(b);
    d.min(n - d)
}

/// The polar obstacle density of VFH+ at `p` from `points`: sector `k`
/// covers world directions `[k, k + 1)·2π/n`; a point at `d < window` adds
/// `window − d` to every sector whose centre is within `asin(min(1, r/d))`
/// of its direction.
///
/// ```
/// use nav_robot::navigator::vfh::polar_histogram;
/// // One point 1 m along +x, window 2, r = 0.5: enlargement asin(0.5) = 30°.
/// let h = polar_histogram([0.0, 0.0], &[[1.0, 0.0]], 36, 2.0, 0.5);
/// // 10° sectors: centres at 5, 15, 25° (and 355, 345, 335°) are inside.
/// assert_eq!(h[0], 1.0);
/// assert_eq!(h[2], 1.0);
/// assert_eq!(h[3], 0.0); // centre 35°
/// assert_eq!(h[33], 1.0); // centre 335°
/// assert_eq!(h[32], 0.0);
/// ```
pub fn polar_histogram(
    p: [f64; 2],
    points: &[[f64; 2]],
    n: usize,
    window: f64,
    r: f64,
) -> Vec<f64> {
    let mut h = vec![0.0; n];
    let width = TAU / n as f64;
    for q in points {
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        let d = dx.hypot(dy);
        if d >= window || d == 0.0 {
            continue;
        }
        let beta = dy.atan2(dx);
        let gamma = (r / d).min(1.0).asin();
        let m = window - d;
        for (k, hk) in h.iter_mut().enumerate() {
            let centre = (k as f64 + 0.5) * width;
            if wrap_angle(centre - beta).abs() <= gamma {
                *hk += m;
            }
        }
    }
    h
}

/// The VFH+ navigator.
#[derive(Debug, Clone)]
pub struct Vfh {
    /// Parameters.
    pub config: VfhConfig,
    max_range: f64,
    offsets: Vec<f64>,
    memory: EchoMemory,
    blocked: Vec<bool>,
    previous: Option<usize>,
    near: Vec<[f64; 2]>,
}

impl Vfh {
    /// A VFH+ navigator for the sonars of `sonar`.
    pub fn new(config: VfhConfig, sonar: &SonarConfig) -> Vfh {
        Vfh {
            config,
            max_range: sonar.max_range,
            offsets: cone_offsets(sonar.cone_deg, config.cone_points),
            memory: EchoMemory::default(),
            blocked: vec![false; config.sectors.max(4)],
            previous: None,
            near: Vec::new(),
        }
    }

    /// The cheapest candidate direction (a sector) given the binary
    /// histogram, the target's and the heading's sectors; `None` if every
    /// sector is blocked.
    fn choose(&self, target: usize, heading: usize) -> Option<usize> {
        let c = &self.config;
        let n = self.blocked.len();
        let start = (0..n).find(|&k| self.blocked[k])?;
        let mut candidates = Vec::new();
        // Walk the ring once from a blocked sector, collecting free runs.
        let mut k = 1;
        while k <= n {
            let i = (start + k) % n;
            if self.blocked[i] {
                k += 1;
                continue;
            }
            let first = k;
            while k <= n && !self.blocked[(start + k) % n] {
                k += 1;
            }
            let len = k - first;
            let at = |j: usize| (start + first + j) % n;
            if len < c.wide {
                candidates.push(at(len / 2));
            } else {
                candidates.push(at(c.wide / 2));
                candidates.push(at(len - 1 - c.wide / 2));
                if (0..len).any(|j| at(j) == target) {
                    candidates.push(target);
                }
            }
        }
        let cost = |s: usize| {
            c.mu_target * sector_distance(s, target, n) as f64
                + c.mu_heading * sector_distance(s, heading, n) as f64
                + c.mu_previous * self.previous.map_or(0, |p| sector_distance(s, p, n)) as f64
        };
        candidates.into_iter().min_by(|a, b| cost(*a).total_cmp(&cost(*b)))
    }
}

impl Navigator for Vfh {
    fn step(&mut self, obs: &Observation<'_>) -> Command {
        let c = self.config;
        let n = self.blocked.len();
        self.memory.update(
            obs.t,
            c.memory,
            obs.pose,
            obs.ring,
            obs.scan,
            self.max_range,
            &self.offsets,
        );
        let p = [obs.pose.x, obs.pose.y];
        self.near.clear();
        let d_rt = (obs.target[0] - p[0]).hypot(obs.target[1] - p[1]);
        let beyond = (d_rt + c.robot_radius).powi(2);
        self.near.extend(
            self.memory.points().filter(|q| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) < beyond),
        );
        let h = polar_histogram(p, &self.near, n, c.window, c.robot_radius + c.safety);
        for (b, hk) in self.blocked.iter_mut().zip(&h) {
            if *hk > c.tau_high {
                *b = true;
            } else if *hk < c.tau_low {
                *b = false;
            }
        }
        let width = TAU / n as f64;
        let t = obs.target;
        let target = sector_of((t[1] - p[1]).atan2(t[0] - p[0]), n);
        let heading = sector_of(obs.pose.theta, n);
        let (phi, label) = if self.blocked.iter().all(|b| !b) {
            // Nothing in the way: straight for the target.
            self.previous = Some(target);
            (
                (t[1] - p[1]).atan2(t[0] - p[0]),
                Label { source: "vfh", mode: "track", colour: TRACK },
            )
        } else {
            match self.choose(target, heading) {
                Some(s) => {
                    self.previous = Some(s);
                    let phi = if s == target {
                        (t[1] - p[1]).atan2(t[0] - p[0])
                    } else {
                        (s as f64 + 0.5) * width
                    };
                    (phi, Label { source: "vfh", mode: "track", colour: TRACK })
                }
                None => {
                    let least = (0..n).min_by(|a, b| h[*a].total_cmp(&h[*b])).unwrap_or(heading);
                    (
                        (least as f64 + 0.5) * width,
                        Label { source: "vfh", mode: "blocked", colour: BLOCKED },
                    )
                }
            }
        };
        let (v, w) = heading_control(obs.pose.theta, phi, c.v_max, c.k_heading, c.omega_max);
        let v = if label.mode == "blocked" { 0.0 } else { v };
        let near = front_min(obs.ring, obs.scan, 60f64.to_radians());
        let k = ((near - c.stop_distance) / (c.slow_distance - c.stop_distance).max(1e-9))
            .clamp(0.0, 1.0);
        let (v_r, v_l) = wheels(obs.robot, k * v, w);
        Command { v_r, v_l, label }
    }

    fn reset(&mut self) {
        self.memory.clear();
        self.blocked.iter_mut().for_each(|b| *b = false);
        self.previous = None;
        self.near.clear();
    }

    fn legend(&self) -> &'static [LegendEntry] {
        LEGEND
    }
}

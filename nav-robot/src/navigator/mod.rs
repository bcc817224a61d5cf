//! The switching navigator: the paper's Fig. 4 (FLC-RT drives, FLC-RO takes
//! over when an obstacle is near, with hysteresis) plus a Bug2-style
//! wall-following mode that gets the robot out of local minima (the U-trap).
//!
//! Modes:
//! - **Goal**: FLC-RT on `(D_RT, θ_RT)`.
//! - **Avoid**: FLC-RO on `(D_RO, θ_RO)`. Entered when the nearest
//!   obstacle is inside the front sector (`|θ_RO| < front_sector_deg`: a
//!   wall alongside does not block), nearer than the target (`D_RO < D_RT`:
//!   a target in front of an obstacle is still approached, which the
//!   paper's test 1 needs), and either `D_RO < switch_on` with the way
//!   toward the target blocked ([`target_clear`]) or `D_RO < follow_guard`
//!   (too close whatever the target). Left when `D_RO > switch_off`, the
//!   target is nearer than the obstacle, or the way toward the target is
//!   clear to `switch_off` (hysteresis: `switch_off > switch_on`).
//! - **Follow**: entered from Goal/Avoid when the robot has made no progress
//!   (the best `D_RT` so far has not improved by `progress_eps` for
//!   `stuck_time` seconds, with at least one avoidance in that window): a
//!   local minimum. The robot keeps the obstacle on its right (circling it
//!   clockwise) by steering FLC-RT toward a virtual target 1 m ahead along
//!   the wall tangent, corrected to hold `follow_distance`. The right-hand
//!   side is chosen because Table 1's PB column (F/UM) turns the robot left
//!   even for a target far on its right: following with the wall on the
//!   right, the robot meets the M-line with the target on its left, where
//!   FLC-RT turns toward it. Closer than
//!   `follow_guard` FLC-RO takes over. Bug2 leave rule: the robot leaves when
//!   it is back on the M-line (the line from where following began to the
//!   target) nearer the target than where it began by `leave_margin`, and
//!   the sonars toward the target are clear.

mod config;
mod follow;
mod sensing;

pub use config::NavigatorConfig;
pub use follow::wall_heading_error;
pub use sensing::{govern, target_clear, target_errors};

use crate::controllers::Controllers;
use crate::geometry::Vec2;
use crate::robot::Pose;
use crate::sonar::Scan;
use serde::Serialize;

/// The navigator's mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Toward the target with FLC-RT.
    Goal,
    /// Away from the nearest obstacle with FLC-RO.
    Avoid,
    /// Wall following (Bug2) toward the leave point.
    Follow,
}

impl Mode {
    /// Short name for CSV and plots.
    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Goal => "goal",
            Mode::Avoid => "avoid",
            Mode::Follow => "follow",
        }
    }
}

/// Which of the paper's two controllers produced a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Active {
    /// FLC-RT.
    RT,
    /// FLC-RO.
    RO,
}

impl Active {
    /// `RT` or `RO`.
    pub fn as_str(self) -> &'static str {
        match self {
            Active::RT => "RT",
            Active::RO => "RO",
        }
    }
}

/// One control decision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Right wheel speed, m/s.
    pub v_r: f64,
    /// Left wheel speed, m/s.
    pub v_l: f64,
    /// The controller that produced it.
    pub active: Active,
    /// The navigator's mode.
    pub mode: Mode,
}

/// The switching navigator.
#[derive(Debug)]
pub struct Navigator {
    /// Settings.
    pub config: NavigatorConfig,
    controllers: Controllers,
    mode: Mode,
    best_d: f64,
    t_best: f64,
    avoided_since_best: bool,
    /// Follow mode: where following began (M-line origin) and its D_RT.
    hit: Vec2,
    d_hit: f64,
    /// Follow mode: side of the M-line at the previous step.
    prev_side: f64,
    /// Follow mode: when it began.
    t_follow: f64,
    /// Switches between FLC-RT and FLC-RO so far.
    switches: u32,
    last_active: Option<Active>,
}

impl Navigator {
    /// A navigator in Goal mode.
    pub fn new(config: NavigatorConfig, controllers: Controllers) -> Navigator {
        Navigator {
            config,
            controllers,
            mode: Mode::Goal,
            best_d: f64::INFINITY,
            t_best: 0.0,
            avoided_since_best: false,
            hit: [0.0, 0.0],
            d_hit: 0.0,
            prev_side: 0.0,
            t_follow: 0.0,
            switches: 0,
            last_active: None,
        }
    }

    /// Back to the initial state (Goal mode, no history).
    pub fn reset(&mut self) {
        let config = self.config;
        let controllers = std::mem::replace(
            &mut self.controllers,
            Controllers {
                rt: Box::new(|_: f64, _: f64| (0.0, 0.0)),
                ro: Box::new(|_: f64, _: f64| (0.0, 0.0)),
                source: String::new(),
            },
        );
        *self = Navigator::new(config, controllers);
    }

    /// Current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Number of RT ↔ RO hand-overs so far.
    pub fn switches(&self) -> u32 {
        self.switches
    }

    /// Where the controllers come from.
    pub fn controller_source(&self) -> &str {
        &self.controllers.source
    }

    /// Decides the wheel speeds at time `t` from the pose, target and scan.
    pub fn step(&mut self, t: f64, pose: Pose, target: Vec2, scan: &Scan) -> Command {
        let c = self.config;
        let (d_rt, theta_rt) = target_errors(pose, target);
        // Progress bookkeeping for the local-minimum detector.
        if d_rt < self.best_d - c.progress_eps {
            self.best_d = d_rt;
            self.t_best = t;
            self.avoided_since_best = false;
        }
        let ahead = scan.d_ro < d_rt && scan.theta_ro.abs() < c.front_sector_deg.to_radians();
        let obstacle_near = ahead
            && ((scan.d_ro < c.switch_on && !target_clear(scan, theta_rt, d_rt, c.switch_on))
                || scan.d_ro < c.follow_guard);
        let avoid_done = scan.d_ro > c.switch_off
            || scan.d_ro >= d_rt
            || target_clear(scan, theta_rt, d_rt, c.switch_off);
        let stuck = c.escape && self.avoided_since_best && t - self.t_best > c.stuck_time;
        let leave = self.mode == Mode::Follow
            && (self.may_leave(pose, target, d_rt, theta_rt, scan)
                || t - self.t_follow > c.follow_timeout);
        let current = self.mode;
        self.mode = match current {
            Mode::Goal | Mode::Avoid if stuck => {
                self.hit = [pose.x, pose.y];
                self.d_hit = d_rt;
                self.prev_side = 0.0;
                self.t_follow = t;
                Mode::Follow
            }
            Mode::Goal if obstacle_near => Mode::Avoid,
            Mode::Avoid if avoid_done => Mode::Goal,
            Mode::Follow if leave => {
                self.best_d = d_rt;
                self.t_best = t;
                self.avoided_since_best = false;
                Mode::Goal
            }
            m => m,
        };
        let (v_r, v_l, active) = match self.mode {
            Mode::Goal if self.turns_into(scan, d_rt, theta_rt) => {
                // FLC-RT would turn into a near obstacle: FLC-RO for this step.
                self.avoided_since_best = true;
                let (r, l) = self.controllers.ro.wheel_speeds(scan.d_ro, scan.theta_ro);
                (r, l, Active::RO)
            }
            Mode::Goal => {
                let (r, l) = self.controllers.rt.wheel_speeds(d_rt, theta_rt);
                (r, l, Active::RT)
            }
            Mode::Avoid => {
                self.avoided_since_best = true;
                let (r, l) = self.controllers.ro.wheel_speeds(scan.d_ro, scan.theta_ro);
                (r, l, Active::RO)
            }
            Mode::Follow => self.follow(scan),
        };
        let (v_r, v_l) = govern(&c, scan, v_r, v_l);
        if self.last_active.is_some_and(|prev| prev != active) {
            self.switches += 1;
        }
        self.last_active = Some(active);
        Command { v_r, v_l, active, mode: self.mode }
    }
}

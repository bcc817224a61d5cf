//! The fuzzy switching navigator (`fuzzy-it2`, `fuzzy-t1`): the paper's Fig. 4 (FLC-RT drives, FLC-RO takes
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
mod govern;

pub use config::NavigatorConfig;
pub use follow::wall_heading_error;
pub use govern::govern;

use super::{
    Command, Label, LegendEntry, Navigator, NavigatorEntry, NavigatorError, NavigatorFactory,
    Observation, Rgb, target_clear, target_errors,
};
use crate::controllers::{ControllerChoice, Controllers, LoadedChoice, workspace_specs_dir};
use crate::geometry::Vec2;
use crate::robot::Pose;
use crate::scenario::Scenario;
use crate::sonar::{RingLayout, Scan};
use serde::Serialize;

/// `fuzzy-it2`: the paper's IT2 FLC-RT and FLC-RO (compiled in, or the
/// `--specs`/`--rt`/`--ro` overrides).
pub const IT2: NavigatorEntry = NavigatorEntry {
    name: "fuzzy-it2",
    summary: "the paper's IT2 FLC-RT/FLC-RO switched as in its Fig. 4, with a Bug2 wall-following escape",
    prepare: |o| prepare("fuzzy-it2", &o.controllers),
};

/// `fuzzy-t1`: the same navigator and rule tables with every footprint of
/// uncertainty collapsed (`specs/variants/type1`), interpreted.
pub const TYPE1: NavigatorEntry = NavigatorEntry {
    name: "fuzzy-t1",
    summary: "the same navigator with the type-1 twins of the specs (specs/variants/type1)",
    prepare: |_| {
        prepare(
            "fuzzy-t1",
            &ControllerChoice::from_dir(&workspace_specs_dir().join("variants/type1")),
        )
    },
};

fn prepare(
    navigator: &'static str,
    choice: &ControllerChoice,
) -> Result<Box<dyn NavigatorFactory>, NavigatorError> {
    let loaded =
        choice.load().map_err(|source| NavigatorError::Controllers { navigator, source })?;
    Ok(Box::new(FuzzyFactory { loaded }))
}

/// Builds [`FuzzyNavigator`]s from specs loaded once.
#[derive(Debug)]
pub struct FuzzyFactory {
    loaded: LoadedChoice,
}

impl NavigatorFactory for FuzzyFactory {
    fn build(&self, scenario: &Scenario) -> Box<dyn Navigator> {
        Box::new(FuzzyNavigator::new(
            scenario.navigator,
            self.loaded.controllers(),
            &scenario.sonar.layout(),
        ))
    }

    fn describe(&self) -> String {
        self.loaded.source().to_string()
    }
}

const RT_GOAL: Rgb = [31, 119, 180];
const RO: Rgb = [214, 39, 40];
const RT_FOLLOW: Rgb = [44, 160, 44];

const LEGEND: &[LegendEntry] = &[
    LegendEntry { colour: RT_GOAL, text: "path: FLC-RT to target" },
    LegendEntry { colour: RO, text: "path: FLC-RO" },
    LegendEntry { colour: RT_FOLLOW, text: "path: FLC-RT wall following" },
];

/// The label of a command from `active` in `mode`.
fn label(active: Active, mode: Mode) -> Label {
    let colour = match (active, mode) {
        (Active::RO, _) => RO,
        (Active::RT, Mode::Follow) => RT_FOLLOW,
        (Active::RT, Mode::Goal | Mode::Avoid) => RT_GOAL,
    };
    Label { source: active.as_str(), mode: mode.as_str(), colour }
}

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

/// The switching navigator.
#[derive(Debug)]
pub struct FuzzyNavigator {
    /// Settings.
    pub config: NavigatorConfig,
    controllers: Controllers,
    /// The sonars the wall follower reads: nearest −90° and −50°.
    side_right: Option<usize>,
    right_front: Option<usize>,
    state: State,
}

/// What the navigator remembers between steps.
#[derive(Debug, Clone, Copy)]
struct State {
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
}

impl State {
    /// Goal mode, no history.
    const START: State = State {
        mode: Mode::Goal,
        best_d: f64::INFINITY,
        t_best: 0.0,
        avoided_since_best: false,
        hit: [0.0, 0.0],
        d_hit: 0.0,
        prev_side: 0.0,
        t_follow: 0.0,
    };
}

impl FuzzyNavigator {
    /// A navigator in Goal mode for a robot with the sonars of `ring`.
    pub fn new(
        config: NavigatorConfig,
        controllers: Controllers,
        ring: &RingLayout,
    ) -> FuzzyNavigator {
        let side = |deg: f64| ring.nearest_axis(deg.to_radians(), 1e-9);
        FuzzyNavigator {
            config,
            controllers,
            side_right: side(-90.0),
            right_front: side(-50.0),
            state: State::START,
        }
    }

    /// Current mode.
    pub fn mode(&self) -> Mode {
        self.state.mode
    }

    /// Where the controllers come from.
    pub fn controller_source(&self) -> &str {
        &self.controllers.source
    }

    /// Decides the wheel speeds at time `t` from the pose, target and scan.
    fn decide(
        &mut self,
        t: f64,
        pose: Pose,
        target: Vec2,
        scan: &Scan,
        ring: &RingLayout,
    ) -> (f64, f64, Active) {
        let c = self.config;
        let (d_rt, theta_rt) = target_errors(pose, target);
        // Progress bookkeeping for the local-minimum detector.
        if d_rt < self.state.best_d - c.progress_eps {
            self.state.best_d = d_rt;
            self.state.t_best = t;
            self.state.avoided_since_best = false;
        }
        let ahead = scan.d_ro < d_rt && scan.theta_ro.abs() < c.front_sector_deg.to_radians();
        let obstacle_near = ahead
            && ((scan.d_ro < c.switch_on
                && !target_clear(ring, scan, theta_rt, d_rt, c.switch_on))
                || scan.d_ro < c.follow_guard);
        let avoid_done = scan.d_ro > c.switch_off
            || scan.d_ro >= d_rt
            || target_clear(ring, scan, theta_rt, d_rt, c.switch_off);
        let stuck =
            c.escape && self.state.avoided_since_best && t - self.state.t_best > c.stuck_time;
        let leave = self.state.mode == Mode::Follow
            && (self.may_leave(pose, target, d_rt, theta_rt, scan, ring)
                || t - self.state.t_follow > c.follow_timeout);
        let current = self.state.mode;
        self.state.mode = match current {
            Mode::Goal | Mode::Avoid if stuck => {
                self.state.hit = [pose.x, pose.y];
                self.state.d_hit = d_rt;
                self.state.prev_side = 0.0;
                self.state.t_follow = t;
                Mode::Follow
            }
            Mode::Goal if obstacle_near => Mode::Avoid,
            Mode::Avoid if avoid_done => Mode::Goal,
            Mode::Follow if leave => {
                self.state.best_d = d_rt;
                self.state.t_best = t;
                self.state.avoided_since_best = false;
                Mode::Goal
            }
            m => m,
        };
        let (v_r, v_l, active) = match self.state.mode {
            Mode::Goal if self.turns_into(scan, d_rt, theta_rt) => {
                // FLC-RT would turn into a near obstacle: FLC-RO for this step.
                self.state.avoided_since_best = true;
                let (r, l) = self.controllers.ro.wheel_speeds(scan.d_ro, scan.theta_ro);
                (r, l, Active::RO)
            }
            Mode::Goal => {
                let (r, l) = self.controllers.rt.wheel_speeds(d_rt, theta_rt);
                (r, l, Active::RT)
            }
            Mode::Avoid => {
                self.state.avoided_since_best = true;
                let (r, l) = self.controllers.ro.wheel_speeds(scan.d_ro, scan.theta_ro);
                (r, l, Active::RO)
            }
            Mode::Follow => self.follow(scan),
        };
        let (v_r, v_l) = govern(&c, ring, scan, v_r, v_l);
        (v_r, v_l, active)
    }
}

impl Navigator for FuzzyNavigator {
    fn step(&mut self, obs: &Observation<'_>) -> Command {
        let (v_r, v_l, active) = self.decide(obs.t, obs.pose, obs.target, obs.scan, obs.ring);
        Command { v_r, v_l, label: label(active, self.state.mode) }
    }

    fn reset(&mut self) {
        self.state = State::START;
    }

    fn legend(&self) -> &'static [LegendEntry] {
        LEGEND
    }
}

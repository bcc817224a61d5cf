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

use crate::controllers::Controllers;
use crate::geometry::{Vec2, signed_line_distance, wrap_angle};
use crate::robot::Pose;
use crate::sonar::{N_SONARS, SONAR_ANGLES_DEG, Scan};
use serde::{Deserialize, Serialize};

/// Navigator settings (the `[navigator]` table of a scenario).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NavigatorConfig {
    /// D_RO below which FLC-RO takes over, metres.
    pub switch_on: f64,
    /// D_RO above which FLC-RT takes back over, metres (> `switch_on`).
    pub switch_off: f64,
    /// Seconds without progress before wall following starts.
    pub stuck_time: f64,
    /// Improvement of the best D_RT that counts as progress, metres.
    pub progress_eps: f64,
    /// Enable the wall-following escape (false: the paper's bare Fig. 4).
    pub escape: bool,
    /// Sonar reading to hold on the wall side while following, metres.
    pub follow_distance: f64,
    /// While following, D_RO below which FLC-RO takes over, metres.
    pub follow_guard: f64,
    /// Obstacles hand control to FLC-RO only inside this front sector
    /// (|θ_RO| below it), degrees: a wall beside the robot does not block it.
    pub front_sector_deg: f64,
    /// While following, a nearest reading beyond this means the wall was
    /// lost (an outer corner): turn toward it.
    pub follow_lost: f64,
    /// How much nearer the target than the start of following the robot
    /// must be to leave, metres.
    pub leave_margin: f64,
    /// Distance to the M-line that counts as "on it", metres.
    pub mline_tolerance: f64,
    /// To leave wall following, the sonars toward the target must read
    /// more than `min(D_RT, leave_clear)`, metres; a target nearer than
    /// this in plain view is left for off the M-line too.
    pub leave_clear: f64,
    /// Speed governor: the forward speed is scaled down linearly as the
    /// nearest of the six front sonars (±10, ±30, ±50°) falls from
    /// `slow_distance` to `stop_distance`, metres; the turn rate is kept.
    pub slow_distance: f64,
    /// See `slow_distance`: at or below it the robot only turns on the spot.
    pub stop_distance: f64,
    /// Wall following that lasts longer than this (seconds) gives up and
    /// returns to Goal mode with a fresh progress record.
    pub follow_timeout: f64,
}

impl Default for NavigatorConfig {
    fn default() -> Self {
        NavigatorConfig {
            switch_on: 0.7,
            switch_off: 1.1,
            stuck_time: 8.0,
            progress_eps: 0.1,
            escape: true,
            follow_distance: 0.7,
            follow_guard: 0.45,
            front_sector_deg: 60.0,
            follow_lost: 1.3,
            leave_margin: 0.3,
            mline_tolerance: 0.12,
            leave_clear: 2.5,
            slow_distance: 0.45,
            stop_distance: 0.2,
            follow_timeout: 50.0,
        }
    }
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

/// D_RT (eq. 4) and θ_RT in the controllers' clockwise convention:
/// `wrap(θ_R − θ_T)`, positive when the target is on the robot's right.
///
/// ```
/// use nav_robot::navigator::target_errors;
/// use nav_robot::robot::Pose;
/// // Target straight to the left of a robot facing +x.
/// let (d, th) = target_errors(Pose { x: 0.0, y: 0.0, theta: 0.0 }, [0.0, 2.0]);
/// assert_eq!(d, 2.0);
/// assert!((th + std::f64::consts::FRAC_PI_2).abs() < 1e-12); // left = negative
/// ```
pub fn target_errors(pose: Pose, target: Vec2) -> (f64, f64) {
    let ex = target[0] - pose.x;
    let ey = target[1] - pose.y;
    let d = (ex * ex + ey * ey).sqrt();
    let theta_t = ey.atan2(ex);
    (d, wrap_angle(pose.theta - theta_t))
}

/// Is the way toward the target free? Every sonar whose axis is within 45°
/// of the target's bearing reads more than `min(d_rt, need)`. `theta_rt` is
/// clockwise (the controllers' convention). A target outside the ring's
/// field of view (beyond ±120°, i.e. more than 15° behind the side
/// sonars' beam edges) is not known to be clear.
pub fn target_clear(scan: &Scan, theta_rt: f64, d_rt: f64, need: f64) -> bool {
    let bearing = -theta_rt;
    if bearing.abs() > 120f64.to_radians() {
        return false;
    }
    let need = d_rt.min(need);
    (0..N_SONARS).all(|i| {
        (SONAR_ANGLES_DEG[i].to_radians() - bearing).abs() > 45f64.to_radians()
            || scan.ranges[i] > need
    })
}

/// D_RO below which FLC-RT may not turn toward the nearest obstacle's side
/// (see `Navigator::turns_into`), metres. 0.45 (`follow_guard`) made
/// paper-1 slower to escape; 0.3 is enough for the grazing cases.
const TURN_INTO_GUARD: f64 = 0.3;

/// Index of the right side sonar (−90°).
const SIDE_RIGHT: usize = N_SONARS - 1;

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
/// at any heading; an uncapped estimate, up to 57°, steered hard into the
/// moving triangle of paper-2b: one collision in seeds 1–50; 25°: six
/// paper-1 timeouts, 35°: one). Lower clamp −25°: the −50° cone then holds
/// the normal and the ratio saturates.
///
/// ```
/// use nav_robot::navigator::wall_heading_error;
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

/// The speed governor: keeps the controllers' turn rate `v_r − v_l` and
/// scales the forward speed `(v_r + v_l)/2` by
/// `clamp((f − stop)/(slow − stop), 0, 1)`, `f` the nearest of the six
/// front sonars. FLC-RO's row S never stops (its slowest cell, Z/M, still
/// moves the centre at 0.1 m/s; Z/F at 0.18 m/s): within ~0.3 m of a wall
/// ahead, turning while creeping forward swept the body's front corners
/// (0.334 m from the axle) into it.
///
/// ```
/// use nav_robot::navigator::{NavigatorConfig, govern};
/// use nav_robot::sonar::derive;
/// let c = NavigatorConfig::default();
/// let s = derive([5.0, 5.0, 5.0, 0.15, 5.0, 5.0, 5.0, 5.0], 5.0);
/// let (r, l) = govern(&c, &s, 0.0, 0.35);
/// assert!((r + l).abs() < 1e-12 && l > r); // turns on the spot, same rate
/// ```
pub fn govern(c: &NavigatorConfig, scan: &Scan, v_r: f64, v_l: f64) -> (f64, f64) {
    let f = scan.ranges[1..N_SONARS - 1].iter().copied().fold(f64::INFINITY, f64::min);
    let span = (c.slow_distance - c.stop_distance).max(1e-9);
    let k = ((f - c.stop_distance) / span).clamp(0.0, 1.0);
    let (v, w) = (0.5 * (v_r + v_l), 0.5 * (v_r - v_l));
    (k * v + w, k * v - w)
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

    /// Would FLC-RT, at `(d_rt, θ_rt)`, turn the robot toward an obstacle
    /// nearer than `TURN_INTO_GUARD` on that side (whatever its bearing)? The
    /// front sector test lets a wall alongside pass; this catches FLC-RT
    /// turning into it (Table 1's PB column turns left for a target behind
    /// on the right, even with a wall on the left).
    fn turns_into(&self, scan: &Scan, d_rt: f64, theta_rt: f64) -> bool {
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
    fn follow(&self, scan: &Scan) -> (f64, f64, Active) {
        let c = self.config;
        if scan.d_ro < c.follow_guard {
            let (r, l) = self.controllers.ro.wheel_speeds(scan.d_ro, scan.theta_ro);
            return (r, l, Active::RO);
        }
        // Desired heading change, counter-clockwise, relative to the heading.
        let turn = if scan.d_ro > c.follow_lost {
            -0.6 // wall lost (outer corner): curve right, toward where it was
        } else if scan.nearest == Some(SIDE_RIGHT) {
            // The wall is abeam on the right. The side sonar's axis says
            // nothing about the wall's angle (its cone reads the
            // perpendicular distance for any heading within ±15° of
            // parallel), so the tangent from θ_RO would be "straight on"
            // whatever the heading: distance-only steering, undamped, that
            // drove away from the wall after a corner and lost it. The
            // heading error comes from the −50° sonar instead.
            let alpha = wall_heading_error(scan.ranges[SIDE_RIGHT], scan.ranges[SIDE_RIGHT - 1]);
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

    /// Bug2 leave rule.
    fn may_leave(
        &mut self,
        pose: Pose,
        target: Vec2,
        d_rt: f64,
        theta_rt: f64,
        scan: &Scan,
    ) -> bool {
        let c = self.config;
        let side = signed_line_distance([pose.x, pose.y], self.hit, target);
        let crossed = side * self.prev_side < 0.0;
        self.prev_side = side;
        if d_rt > self.d_hit - c.leave_margin {
            return false;
        }
        // The sonars toward the target must be clear all the way to it (up
        // to `leave_clear`), not just nearby: a leave point in the mouth of
        // the U with the back wall ahead drove the robot back into the trap.
        let clear = target_clear(scan, theta_rt, d_rt, c.leave_clear);
        // Off the M-line, leave only when the target itself is in plain view.
        let on_line = side.abs() <= c.mline_tolerance || crossed;
        clear && (on_line || d_rt <= c.leave_clear)
    }
}

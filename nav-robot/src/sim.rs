//! The episode loop: sonar scan → navigator → kinematics → collision and
//! arrival checks, once per control period T.

use crate::controllers::Controllers;
use crate::geometry::Vec2;
use crate::metrics::{Metrics, MetricsAcc};
use crate::navigator::{Active, Mode, Navigator, target_errors};
use crate::robot::{Pose, RobotParams};
use crate::scenario::Scenario;
use crate::sonar::{N_SONARS, Scan, SonarRing};
use crate::world::World;

/// One simulated step, recorded before the robot moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRecord {
    /// Time, seconds.
    pub t: f64,
    /// Pose at `t`.
    pub pose: Pose,
    /// Commanded right wheel speed (after clamping), m/s.
    pub v_r: f64,
    /// Commanded left wheel speed (after clamping), m/s.
    pub v_l: f64,
    /// Controller that produced the command.
    pub active: Active,
    /// Navigator mode.
    pub mode: Mode,
    /// D_RO, metres.
    pub d_ro: f64,
    /// θ_RO (clockwise convention), radians.
    pub theta_ro: f64,
    /// The eight readings.
    pub ranges: [f64; N_SONARS],
}

/// A finished episode.
#[derive(Debug, Clone)]
pub struct Episode {
    /// Every step, in order.
    pub records: Vec<StepRecord>,
    /// The final pose.
    pub final_pose: Pose,
    /// Positions of the moving obstacles at each record.
    pub mover_trails: Vec<Vec<Vec2>>,
    /// The metrics.
    pub metrics: Metrics,
}

/// A running simulation of one scenario.
#[derive(Debug)]
pub struct Sim {
    /// The scenario.
    pub scenario: Scenario,
    robot: RobotParams,
    world: World,
    ring: SonarRing,
    nav: Navigator,
    pose: Pose,
    t: f64,
    steps: usize,
    acc: MetricsAcc,
    reached: bool,
    collision: bool,
}

impl Sim {
    /// Sets up a scenario with the given controllers.
    pub fn new(scenario: Scenario, controllers: Controllers) -> Sim {
        let world = scenario.world();
        let ring = SonarRing::new(scenario.sonar, scenario.seed);
        let nav = Navigator::new(scenario.navigator, controllers);
        let pose = scenario.start_pose();
        let robot = scenario.robot;
        let mut s = Sim {
            scenario,
            robot,
            world,
            ring,
            nav,
            pose,
            t: 0.0,
            steps: 0,
            acc: MetricsAcc::default(),
            reached: false,
            collision: false,
        };
        s.reached = s.distance_to_target() < s.scenario.tolerance;
        s
    }

    /// Back to the start (same seed), keeping the controllers.
    pub fn reset(&mut self) {
        self.world.set_time(0.0);
        self.ring = SonarRing::new(self.scenario.sonar, self.scenario.seed);
        self.nav.reset();
        self.pose = self.scenario.start_pose();
        self.t = 0.0;
        self.steps = 0;
        self.acc = MetricsAcc::default();
        self.collision = false;
        self.reached = self.distance_to_target() < self.scenario.tolerance;
    }

    fn distance_to_target(&self) -> f64 {
        target_errors(self.pose, self.scenario.target).0
    }

    /// The world (obstacles at the current time).
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Current pose.
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// True once the target is reached, a collision happened or time ran out.
    pub fn done(&self) -> bool {
        self.reached || self.collision || self.t + 1e-9 >= self.scenario.time_limit
    }

    /// Advances one control period; `None` if the episode is over.
    pub fn step(&mut self) -> Option<StepRecord> {
        if self.done() {
            return None;
        }
        let dt = self.scenario.dt;
        let scan: Scan = self.ring.scan(&self.world, self.pose);
        let cmd = self.nav.step(self.t, self.pose, self.scenario.target, &scan);
        let (v_r, v_l) = self.robot.clamp(cmd.v_r, cmd.v_l);
        let rec = StepRecord {
            t: self.t,
            pose: self.pose,
            v_r,
            v_l,
            active: cmd.active,
            mode: cmd.mode,
            d_ro: scan.d_ro,
            theta_ro: scan.theta_ro,
            ranges: scan.ranges,
        };
        let next = self.robot.step(self.pose, v_r, v_l, dt);
        let moved = ((next.x - self.pose.x).powi(2) + (next.y - self.pose.y).powi(2)).sqrt();
        self.pose = next;
        self.steps += 1;
        self.t = self.steps as f64 * dt;
        self.world.set_time(self.t);
        self.collision = self.world.footprint_collides(&self.robot, self.pose);
        let clearance = if self.collision {
            0.0
        } else {
            self.world.clearance(&self.robot, self.pose, self.acc.clearance())
        };
        self.acc.add(moved, next.theta - rec.pose.theta, 0.5 * (v_r + v_l), dt, clearance);
        self.reached = !self.collision && self.distance_to_target() < self.scenario.tolerance;
        Some(rec)
    }

    /// The metrics so far.
    pub fn metrics(&self) -> Metrics {
        let s = self.scenario.start;
        let tg = self.scenario.target;
        let straight = ((tg[0] - s.x).powi(2) + (tg[1] - s.y).powi(2)).sqrt();
        self.acc.finish(
            &self.scenario.name,
            self.reached,
            self.collision,
            self.t,
            self.steps,
            self.nav.switches(),
            self.distance_to_target(),
            straight,
        )
    }

    /// Runs the episode to the end.
    pub fn run(&mut self) -> Episode {
        let steps = (self.scenario.time_limit / self.scenario.dt).ceil() as usize;
        let cap = steps.min(crate::scenario::limits::MAX_STEPS as usize) + 1;
        let mut records = Vec::with_capacity(cap);
        let mut mover_trails: Vec<Vec<Vec2>> =
            self.world.movers.iter().map(|_| Vec::with_capacity(cap)).collect();
        loop {
            for (trail, p) in mover_trails.iter_mut().zip(self.world.mover_offsets()) {
                trail.push(*p);
            }
            match self.step() {
                Some(r) => records.push(r),
                None => break,
            }
        }
        Episode { records, final_pose: self.pose, mover_trails, metrics: self.metrics() }
    }
}

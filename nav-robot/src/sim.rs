//! The episode loop: sonar scan → navigator → kinematics → collision and
//! arrival checks, once per control period T.

use crate::controllers::Controllers;
use crate::geometry::Vec2;
use crate::metrics::{Contact, Metrics, MetricsAcc};
use crate::navigator::fuzzy::FuzzyNavigator;
use crate::navigator::{Label, LegendEntry, Navigator, Observation, target_errors};
use crate::robot::{Pose, RobotParams};
use crate::scenario::Scenario;
use crate::sonar::{Scan, SonarRing, derive};
use crate::uncertainty::Disturbances;
use crate::world::World;

/// One simulated step, recorded before the robot moves.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRecord {
    /// Time, seconds.
    pub t: f64,
    /// Pose at `t`.
    pub pose: Pose,
    /// Commanded right wheel speed (after clamping), m/s.
    pub v_r: f64,
    /// Commanded left wheel speed (after clamping), m/s.
    pub v_l: f64,
    /// What produced the command (controller and mode, from the navigator).
    pub label: Label,
    /// D_RO, metres.
    pub d_ro: f64,
    /// θ_RO (clockwise convention), radians.
    pub theta_ro: f64,
    /// The sonar readings, in the ring layout's order.
    pub ranges: Vec<f64>,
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
    /// The navigator's legend (colours of the labels in `records`).
    pub legend: &'static [LegendEntry],
}

/// A running simulation of one scenario.
pub struct Sim {
    /// The scenario.
    pub scenario: Scenario,
    robot: RobotParams,
    world: World,
    ring: SonarRing,
    nav: Box<dyn Navigator>,
    disturbances: Disturbances,
    pose: Pose,
    t: f64,
    steps: usize,
    acc: MetricsAcc,
    reached: bool,
    collision: bool,
    contact: Contact,
    gave_up: bool,
    switches: u32,
    last_source: Option<&'static str>,
}

impl std::fmt::Debug for Sim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Sim")
            .field("scenario", &self.scenario.name)
            .field("t", &self.t)
            .field("pose", &self.pose)
            .finish_non_exhaustive()
    }
}

impl Sim {
    /// Sets up a scenario driven by `nav`.
    pub fn new(scenario: Scenario, nav: Box<dyn Navigator>) -> Sim {
        let world = scenario.world();
        let ring = SonarRing::new(scenario.sonar.clone(), scenario.seed);
        let disturbances =
            Disturbances::new(&scenario.uncertainty, scenario.seed, ring.layout().len());
        let pose = scenario.start_pose();
        let robot = scenario.robot;
        let mut s = Sim {
            scenario,
            robot,
            world,
            ring,
            nav,
            disturbances,
            pose,
            t: 0.0,
            steps: 0,
            acc: MetricsAcc::default(),
            reached: false,
            collision: false,
            contact: Contact::None,
            gave_up: false,
            switches: 0,
            last_source: None,
        };
        s.reached = s.distance_to_target() < s.scenario.tolerance;
        s
    }

    /// The fuzzy navigator (`fuzzy-it2` with these controllers) on a
    /// scenario: its `[navigator]` settings and sonar layout.
    pub fn with_controllers(scenario: Scenario, controllers: Controllers) -> Sim {
        let nav = FuzzyNavigator::new(scenario.navigator, controllers, &scenario.sonar.layout());
        Sim::new(scenario, Box::new(nav))
    }

    /// Back to the start (same seed), keeping the navigator.
    pub fn reset(&mut self) {
        self.world.set_time(0.0);
        self.ring = SonarRing::new(self.scenario.sonar.clone(), self.scenario.seed);
        self.disturbances = Disturbances::new(
            &self.scenario.uncertainty,
            self.scenario.seed,
            self.ring.layout().len(),
        );
        self.nav.reset();
        self.pose = self.scenario.start_pose();
        self.t = 0.0;
        self.steps = 0;
        self.acc = MetricsAcc::default();
        self.collision = false;
        self.contact = Contact::None;
        self.gave_up = false;
        self.switches = 0;
        self.last_source = None;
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

    /// True once the target is reached, a collision happened, the navigator
    /// gave up or time ran out.
    pub fn done(&self) -> bool {
        self.reached || self.collision || self.gave_up || self.t + 1e-9 >= self.scenario.time_limit
    }

    /// Advances one control period; `None` if the episode is over.
    pub fn step(&mut self) -> Option<StepRecord> {
        if self.done() {
            return None;
        }
        let dt = self.scenario.dt;
        let mut scan: Scan = self.ring.scan(&self.world, self.pose);
        let d = &mut self.disturbances;
        if !d.calibration.is_exact() {
            let (lo, hi) = (self.scenario.sonar.min_range, self.scenario.sonar.max_range);
            d.calibration.apply(&mut scan.ranges, lo, hi);
            scan = derive(self.ring.layout(), scan.ranges, hi);
        }
        // The navigator is given the pose with the odometry's heading drift.
        let believed = Pose { theta: self.pose.theta + d.odometry.advance(), ..self.pose };
        let obs = Observation {
            t: self.t,
            dt,
            pose: believed,
            target: self.scenario.target,
            scan: &scan,
            ring: self.ring.layout(),
            robot: &self.robot,
        };
        let cmd = self.nav.step(&obs);
        let (v_r, v_l) = self.robot.clamp(cmd.v_r, cmd.v_l);
        if self.last_source.is_some_and(|prev| prev != cmd.label.source) {
            self.switches += 1;
        }
        self.last_source = Some(cmd.label.source);
        let rec = StepRecord {
            t: self.t,
            pose: self.pose,
            v_r,
            v_l,
            label: cmd.label,
            d_ro: scan.d_ro,
            theta_ro: scan.theta_ro,
            ranges: scan.ranges,
        };
        // What the wheels do: the command of `latency_steps` periods ago,
        // reached at the wheels' acceleration, with wheel noise and slip.
        let (a_r, a_l) = self.disturbances.latency.delay((v_r, v_l));
        let (a_r, a_l) = self.disturbances.inertia.apply((a_r, a_l), dt);
        let (a_r, a_l) = self.disturbances.actuator.apply(a_r, a_l);
        let next = self.robot.step(self.pose, a_r, a_l, dt);
        let moved = ((next.x - self.pose.x).powi(2) + (next.y - self.pose.y).powi(2)).sqrt();
        self.pose = next;
        self.steps += 1;
        self.t = self.steps as f64 * dt;
        self.world.set_time(self.t);
        self.collision = self.world.footprint_collides(&self.robot, self.pose);
        if self.collision {
            // Who hit whom: would the robot have been hit had it stood still?
            let still_hit = self.world.footprint_collides(&self.robot, rec.pose);
            self.contact = if still_hit { Contact::HitByMover } else { Contact::RobotHit };
        }
        let clearance = if self.collision {
            0.0
        } else {
            self.world.clearance(&self.robot, self.pose, self.acc.clearance())
        };
        self.acc.add(moved, next.theta - rec.pose.theta, 0.5 * (v_r + v_l), dt, clearance);
        self.reached = !self.collision && self.distance_to_target() < self.scenario.tolerance;
        self.gave_up = !self.reached && !self.collision && self.nav.gave_up();
        Some(rec)
    }

    /// The metrics so far.
    pub fn metrics(&self) -> Metrics {
        let s = self.scenario.start;
        let tg = self.scenario.target;
        let straight = ((tg[0] - s.x).powi(2) + (tg[1] - s.y).powi(2)).sqrt();
        let mut m = self.acc.finish(
            &self.scenario.name,
            self.reached,
            self.collision,
            self.t,
            self.steps,
            self.switches,
            self.distance_to_target(),
            straight,
        );
        m.contact = self.contact;
        m.gave_up = self.gave_up;
        m
    }

    /// The navigator's map and route as they are now
    /// ([`Navigator::map_view`]).
    pub fn map_view(&self) -> Option<crate::navigator::map_view::MapView> {
        self.nav.map_view()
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
        Episode {
            records,
            final_pose: self.pose,
            mover_trails,
            metrics: self.metrics(),
            legend: self.nav.legend(),
        }
    }
}

//! The navigator seam: what every navigator sees each control period
//! ([`Observation`]) and what it returns ([`Command`]), the [`Navigator`]
//! trait the simulator, `sweep`, `bench`, the CSV and the plots drive, and
//! the registry of navigators by name ([`NAVIGATORS`]).
//!
//! Adding a navigator is one new file (a type implementing [`Navigator`], a
//! [`NavigatorFactory`] that builds it for a scenario, and a
//! [`NavigatorEntry`] constant) plus one line in [`NAVIGATORS`]. A navigator
//! made from one settings value implements [`configured::Configured`] and
//! takes [`configured::ConfigFactory`] as its factory, as the baselines do.
//!
//! - [`fuzzy`]: the paper's two IT2 controllers switched as in its Fig. 4,
//!   with a Bug2-style wall-following escape (`fuzzy-it2`), and the same
//!   with the type-1 specs (`fuzzy-t1`).
//! - [`route`]: the same two controllers tracking a route planned on the
//!   navigator's memory of sonar echoes (`fuzzy-route`).
//! - [`apf`], [`dwa`], [`bug2`], [`vfh`]: the conventional baselines
//!   (potential fields, dynamic window, Bug2, vector field histogram), on the same sonar ring, robot limits and
//!   time step.

pub mod apf;
pub mod bug2;
pub mod configured;
pub mod dwa;
pub mod fuzzy;
pub mod map_view;
mod registry;
pub mod route;
mod sensing;
pub mod steer;
pub mod vfh;

pub use fuzzy::NavigatorConfig;
pub use registry::{
    NAVIGATORS, NavigatorEntry, NavigatorError, NavigatorOptions, find, names, parse_navigator,
};
pub use sensing::{
    EchoMemory, MERGE_RADIUS, cone_offsets, echo_points, front_min, target_clear, target_errors,
};

use crate::geometry::Vec2;
use crate::robot::{Pose, RobotParams};
use crate::scenario::Scenario;
use crate::sonar::{RingLayout, Scan};
use serde::Serialize;

/// What a navigator knows at one control step.
#[derive(Debug, Clone, Copy)]
pub struct Observation<'a> {
    /// Time since the start, seconds.
    pub t: f64,
    /// The control period T, seconds.
    pub dt: f64,
    /// The robot's pose (the paper's navigator knows it: eqs. 4–7 need it).
    pub pose: Pose,
    /// The target position, metres.
    pub target: Vec2,
    /// This step's sonar readings, with D_RO and θ_RO (eqs. 8–11).
    pub scan: &'a Scan,
    /// Where the sonars are (ask it by bearing, not by index).
    pub ring: &'a RingLayout,
    /// The robot's geometry and wheel-speed limits.
    pub robot: &'a RobotParams,
}

/// An RGB colour, for plots.
pub type Rgb = [u8; 3];

/// What produced a command, as data: `source` (the controller or method, e.g.
/// `RT`) and `mode` (the behaviour, e.g. `goal`) go to the CSV; `colour`
/// colours the path in plots. A change of `source` between steps counts as
/// one switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Label {
    /// The controller or method that produced the command.
    pub source: &'static str,
    /// The navigator's behaviour at that step.
    pub mode: &'static str,
    /// Path colour in plots.
    #[serde(skip)]
    pub colour: Rgb,
}

/// One legend line of a navigator's plots: the colour of some [`Label`]s
/// and what it means.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LegendEntry {
    /// The colour.
    pub colour: Rgb,
    /// Its meaning.
    pub text: &'static str,
}

/// One control decision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Right wheel speed, m/s (the simulator clamps it to the robot's limit).
    pub v_r: f64,
    /// Left wheel speed, m/s.
    pub v_l: f64,
    /// What produced it.
    pub label: Label,
}

/// A navigator: one observation in, wheel speeds out, once per period.
pub trait Navigator: Send {
    /// Decides the wheel speeds for this step.
    fn step(&mut self, obs: &Observation<'_>) -> Command;
    /// Back to the state before the first step.
    fn reset(&mut self);
    /// The colours its labels use and their meanings, in legend order.
    fn legend(&self) -> &'static [LegendEntry];
    /// True once the navigator has declared the target unreachable for it
    /// (the episode ends there with the outcome `gave-up` instead of running
    /// to the time limit). Navigators that never give up keep the default.
    fn gave_up(&self) -> bool {
        false
    }
    /// Its map and route as they are now, for traces; navigators without
    /// a map keep the default (none).
    fn map_view(&self) -> Option<map_view::MapView> {
        None
    }
}

/// Builds a navigator for each episode; shared between threads, so specs
/// and settings are loaded and checked once per run, not once per episode.
pub trait NavigatorFactory: Send + Sync {
    /// A fresh navigator for `scenario` (its `[navigator]` settings, its
    /// sonar layout and robot).
    fn build(&self, scenario: &Scenario) -> Box<dyn Navigator>;
    /// Where its controllers or settings come from, for reports.
    fn describe(&self) -> String;
}

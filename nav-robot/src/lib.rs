//! # nav-robot: a simulated Pioneer 3-DX driven by the paper's two IT2 fuzzy controllers
//!
//! Reproduces Hachani & Nechadi's reactive navigation (FLC-RT toward the
//! target, FLC-RO away from obstacles, switched as in their Fig. 4) on a
//! simulated Pioneer 3-DX with its front sonar ring, and adds a Bug2-style
//! wall-following escape for the U-trap. See the README for every modelling
//! choice and the sign convention.
//!
//! ```no_run
//! use nav_robot::{controllers::Controllers, scenario::Scenario, sim::Sim};
//! let sc = Scenario::from_file("specs/scenarios/paper-1.toml").unwrap();
//! let mut sim = Sim::with_controllers(sc, Controllers::default_pair().unwrap());
//! let ep = sim.run();
//! println!("reached: {}", ep.metrics.reached);
//! ```

pub mod bench;
pub mod cli;
pub mod controllers;
pub mod csv;
pub mod families;
pub mod geometry;
pub mod map_plot;
pub mod metrics;
pub mod navigator;
pub mod oracle;
pub mod planner;
pub mod plot;
pub mod robot;
pub mod scenario;
pub mod sim;
pub mod sonar;
pub mod stats;
pub mod study;
pub mod sweep;
pub mod uncertainty;
pub mod world;

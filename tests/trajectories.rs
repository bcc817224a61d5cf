//! Snapshots of the three paper trajectories (every 5th step, rounded to
//! 1e-6): they change only when the behaviour changes.
#![allow(clippy::unwrap_used)]

use nav_robot::controllers::Controllers;
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sim::Sim;
use std::fmt::Write as _;

fn trajectory(i: usize) -> String {
    let sc = Scenario::from_file(&paper_scenarios()[i]).unwrap();
    let ep = Sim::with_controllers(sc, Controllers::default_pair().unwrap()).run();
    let m = &ep.metrics;
    let mut s = format!(
        "reached={} collision={} steps={} time_s={:.1} path_length_m={:.6} min_clearance_m={:.6} switches={}\nt,x,y,theta,controller,mode\n",
        m.reached, m.collision, m.steps, m.time_s, m.path_length_m, m.min_clearance_m, m.switches
    );
    for r in ep.records.iter().step_by(5) {
        let _ = writeln!(
            s,
            "{:.1},{:.6},{:.6},{:.6},{},{}",
            r.t, r.pose.x, r.pose.y, r.pose.theta, r.label.source, r.label.mode
        );
    }
    let p = ep.final_pose;
    let _ = writeln!(s, "end,{:.6},{:.6},{:.6}", p.x, p.y, p.theta);
    s
}

#[test]
fn paper_1() {
    insta::assert_snapshot!(trajectory(0));
}

#[test]
fn paper_2() {
    insta::assert_snapshot!(trajectory(1));
}

#[test]
fn paper_2b() {
    insta::assert_snapshot!(trajectory(2));
}

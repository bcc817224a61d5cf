//! `fuzzy-route`: the paper's scenes, the blending spec's meaning, and the
//! compiled-in and interpreted specs driving identical trajectories.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::controllers::{ControllerChoice, RouteBlend, workspace_specs_dir};
use nav_robot::families::{
    Family, generate,
    split::{Split, episode_seed},
};
use nav_robot::navigator::{NavigatorFactory, NavigatorOptions, find};
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sim::Sim;

fn route(choice: ControllerChoice) -> Box<dyn NavigatorFactory> {
    (find("fuzzy-route").unwrap().prepare)(&NavigatorOptions { controllers: choice }).unwrap()
}

#[test]
fn paper_scenes_are_reached_without_collision() {
    let f = route(ControllerChoice::default());
    for p in paper_scenarios() {
        let sc = Scenario::from_file(&p).unwrap();
        let m = Sim::new(sc.clone(), f.build(&sc)).run().metrics;
        assert!(m.reached && !m.collision, "{}: {m:?}", p.display());
    }
}

#[test]
fn blending_spec_means_what_its_comments_say() {
    // Clear ahead, nothing closing: only the Clear/None rule fires, No/Cruise:
    // route only at full speed (the end terms are symmetric about 0 and 1;
    // 101 samples leave a residue below 1e-3).
    let o = RouteBlend::infer(3.0, 0.0);
    assert!(o.avoid.abs() < 1e-3 && (o.speed - 1.0).abs() < 1e-3, "{o:?}");
    // A wall 0.1 m ahead: Near only: Full/Stop.
    let o = RouteBlend::infer(0.1, 0.0);
    assert!((o.avoid - 1.0).abs() < 1e-3 && o.speed.abs() < 1e-3, "{o:?}");
    // Clear but a mover closing at 0.3 m/s: stop, no avoidance.
    let o = RouteBlend::infer(3.0, 0.3);
    assert!(o.avoid.abs() < 1e-3 && o.speed.abs() < 1e-3, "{o:?}");
    // Close (0.35 m, the Close peak): Some/Slow: half-blended, slow.
    let o = RouteBlend::infer(0.35, 0.0);
    assert!((o.avoid - 0.5).abs() < 0.05 && (o.speed - 0.45).abs() < 0.05, "{o:?}");
}

#[test]
fn interpreted_specs_drive_identical_trajectories() {
    let generated = route(ControllerChoice::default());
    let interpreted = route(ControllerChoice::from_dir(&workspace_specs_dir()));
    assert!(interpreted.describe().contains("specs"), "{}", interpreted.describe());
    let mut scenes: Vec<Scenario> =
        paper_scenarios().iter().map(|p| Scenario::from_file(p).unwrap()).collect();
    for fam in [Family::Clutter, Family::Trap, Family::Corridor, Family::Dynamic] {
        scenes.push(generate(fam, episode_seed(1, fam, Split::Dev, 0)).unwrap().scenario);
    }
    for sc in scenes {
        let a = nav_robot::csv::to_csv(&Sim::new(sc.clone(), generated.build(&sc)).run());
        let b = nav_robot::csv::to_csv(&Sim::new(sc.clone(), interpreted.build(&sc)).run());
        assert_eq!(a, b, "{}", sc.name);
    }
}

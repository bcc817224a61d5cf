//! Acceptance: the paper's three scenarios, determinism, the sign
//! convention, scenario errors.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::controllers::Controllers;
use nav_robot::geometry::Vec2;
use nav_robot::navigator::fuzzy::{FuzzyNavigator, Mode};
use nav_robot::navigator::{Command, Navigator, NavigatorConfig, Observation, target_errors};
use nav_robot::robot::{Pose, RobotParams};
use nav_robot::scenario::{Scenario, ScenarioError, paper_scenarios};
use nav_robot::sim::Sim;
use nav_robot::sonar::{Ring, RingLayout, derive};

fn run(path: &std::path::Path, seed: Option<u64>) -> nav_robot::sim::Episode {
    let mut sc = Scenario::from_file(path).unwrap();
    if let Some(s) = seed {
        sc.seed = s;
    }
    Sim::with_controllers(sc, Controllers::default_pair().unwrap()).run()
}

#[test]
fn paper_scenarios_reach_the_target() {
    for p in paper_scenarios() {
        let sc = Scenario::from_file(&p).unwrap();
        let ep = run(&p, None);
        let m = &ep.metrics;
        assert!(m.reached, "{}: not reached: {m:?}", m.scenario);
        assert!(!m.collision, "{}: collision", m.scenario);
        assert!(m.time_s <= sc.time_limit);
        assert!(m.final_distance_m < sc.tolerance);
        assert!(m.min_clearance_m > 0.0);
    }
}

#[test]
fn same_seed_same_csv_bytes() {
    let p = &paper_scenarios()[2];
    let a = nav_robot::csv::to_csv(&run(p, None));
    let b = nav_robot::csv::to_csv(&run(p, None));
    assert_eq!(a.as_bytes(), b.as_bytes());
    let c = nav_robot::csv::to_csv(&run(p, Some(12345)));
    assert_ne!(a, c, "another seed changes the sonar noise");
}

#[test]
fn interpreted_specs_give_the_same_trajectory_as_the_default() {
    // Generated (compile time) and interpreted (run time) controllers agree
    // bit for bit, so every paper scenario gives a byte-identical CSV.
    let dir = nav_robot::controllers::workspace_specs_dir();
    for p in paper_scenarios() {
        let sc = Scenario::from_file(&p).unwrap();
        let interpreted = Controllers::from_specs_dir(&dir).unwrap();
        let generated = Controllers::default_pair().unwrap();
        assert_eq!(generated.source, "generated");
        let a = nav_robot::csv::to_csv(&Sim::with_controllers(sc.clone(), interpreted).run());
        let b = nav_robot::csv::to_csv(&Sim::with_controllers(sc, generated).run());
        assert_eq!(a, b, "{}", p.display());
    }
}

fn front() -> RingLayout {
    RingLayout::pioneer(&[Ring::Front])
}

fn nav() -> FuzzyNavigator {
    FuzzyNavigator::new(NavigatorConfig::default(), Controllers::default_pair().unwrap(), &front())
}

/// One step of `n` at time `t` with the front ring reading `ranges`.
fn step(n: &mut FuzzyNavigator, t: f64, pose: Pose, target: Vec2, ranges: [f64; 8]) -> Command {
    let ring = front();
    let scan = derive(&ring, ranges.to_vec(), 5.0);
    let robot = RobotParams::default();
    let obs = Observation { t, dt: 0.3, pose, target, scan: &scan, ring: &ring, robot: &robot };
    n.step(&obs)
}

const FAR: [f64; 8] = [5.0; 8];

#[test]
fn turns_toward_the_target() {
    // Robot at the origin facing +x. Target ahead-left (2, 1): θ_RT < 0
    // (clockwise convention), FLC-RT must give v_r > v_l (a left turn).
    let pose = Pose { x: 0.0, y: 0.0, theta: 0.0 };
    let (_, th) = target_errors(pose, [2.0, 1.0]);
    assert!(th < 0.0);
    let c = step(&mut nav(), 0.0, pose, [2.0, 1.0], FAR);
    assert_eq!(c.label.mode, Mode::Goal.as_str());
    assert!(c.v_r > c.v_l, "{c:?}");
    // Target ahead-right: a right turn.
    let c = step(&mut nav(), 0.0, pose, [2.0, -1.0], FAR);
    assert!(c.v_l > c.v_r, "{c:?}");
    // Straight ahead: straight, full speed.
    let c = step(&mut nav(), 0.0, pose, [3.0, 0.0], FAR);
    assert!((c.v_r - c.v_l).abs() < 1e-9 && c.v_r > 0.3);
}

#[test]
fn turns_away_from_obstacles() {
    let pose = Pose { x: 0.0, y: 0.0, theta: 0.0 };
    // Obstacle at 0.35 m on sonar 2 (+30°, front-left), target far ahead:
    // FLC-RO takes over and turns right (v_l > v_r).
    let mut r = FAR;
    r[2] = 0.35;
    let c = step(&mut nav(), 0.0, pose, [5.0, 0.0], r);
    assert_eq!(c.label.mode, "avoid");
    assert_eq!(c.label.source, "RO");
    assert!(c.v_l > c.v_r, "{c:?}");
    // Mirror: sonar 5 (−30°, front-right): turn left.
    let mut r = FAR;
    r[5] = 0.35;
    let c = step(&mut nav(), 0.0, pose, [5.0, 0.0], r);
    assert_eq!(c.label.mode, "avoid");
    assert_eq!(c.label.source, "RO");
    assert!(c.v_r > c.v_l, "{c:?}");
}

#[test]
fn hysteresis_keeps_avoiding_between_thresholds() {
    let pose = Pose { x: 0.0, y: 0.0, theta: 0.0 };
    let cfg = NavigatorConfig::default();
    let mut n = nav();
    let mut r = FAR;
    r[3] = 0.4;
    assert_eq!(step(&mut n, 0.0, pose, [5.0, 0.0], r).label.source, "RO");
    assert_eq!(n.mode(), Mode::Avoid);
    // Between switch_on and switch_off, still blocked: stays in Avoid.
    r[3] = 0.5 * (cfg.switch_on + cfg.switch_off);
    step(&mut n, 0.3, pose, [5.0, 0.0], r);
    assert_eq!(n.mode(), Mode::Avoid);
    // Beyond switch_off: back to FLC-RT.
    r[3] = cfg.switch_off + 0.1;
    assert_eq!(step(&mut n, 0.6, pose, [5.0, 0.0], r).label.source, "RT");
    assert_eq!(n.mode(), Mode::Goal);
    // After a reset: Goal mode again, whatever came before.
    r[3] = 0.4;
    step(&mut n, 0.9, pose, [5.0, 0.0], r);
    assert_eq!(n.mode(), Mode::Avoid);
    n.reset();
    assert_eq!(n.mode(), Mode::Goal);
}

#[test]
fn bad_toml_gives_a_located_error() {
    let p = std::path::Path::new("bad.toml");
    let src = "time_limit = 10\ntolerance = 0.2\nstart = { x = 0, y = 0 }\ntarget = [1, 1\n";
    match Scenario::from_str_at(src, p) {
        Err(e @ ScenarioError::Parse { line: 4, .. }) => {
            assert!(e.to_string().starts_with("bad.toml:4:"))
        }
        other => panic!("{other:?}"),
    }
    // Unknown key.
    let src = "time_limit = 10\ntolerance = 0.2\nstart = { x = 0, y = 0 }\ntarget = [1, 1]\n[sonar]\nrange = 3\n";
    assert!(matches!(Scenario::from_str_at(src, p), Err(ScenarioError::Parse { line: 6, .. })));
    // Semantic error: a two-vertex polygon.
    let src = "time_limit = 10\ntolerance = 0.2\nstart = { x = 0, y = 0 }\ntarget = [1, 1]\n[[obstacles]]\nvertices = [[0, 0], [1, 1]]\n";
    assert!(matches!(Scenario::from_str_at(src, p), Err(ScenarioError::Invalid { .. })));
    // Start inside an obstacle.
    let src = "time_limit = 10\ntolerance = 0.2\nstart = { x = 0, y = 0 }\ntarget = [1, 1]\n[[obstacles]]\nvertices = [[-1, -1], [1, -1], [0, 1]]\n";
    assert!(matches!(Scenario::from_str_at(src, p), Err(ScenarioError::Invalid { .. })));
    // Missing file.
    assert!(matches!(Scenario::from_file("/nonexistent/x.toml"), Err(ScenarioError::Io { .. })));
}

#[test]
fn cli_exit_codes() {
    let exe = env!("CARGO_BIN_EXE_nav-robot");
    let dir = std::env::temp_dir().join(format!("nav-robot-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "time_limit = \n").unwrap();
    let out = std::process::Command::new(exe)
        .args(["run", "--out"])
        .arg(&dir)
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.toml:1:"));
    let p1 = &paper_scenarios()[0];
    let out = std::process::Command::new(exe)
        .args(["run", "--json", "--out"])
        .arg(&dir)
        .arg(p1)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for k in [
        "scenario",
        "reached",
        "collision",
        "time_s",
        "steps",
        "path_length_m",
        "min_clearance_m",
        "switches",
    ] {
        assert!(v[0].get(k).is_some(), "missing {k}");
    }
    assert!(dir.join("paper-1.csv").exists() && dir.join("paper-1.svg").exists());
    // The paper navigator keeps no map: no map plot.
    assert!(!dir.join("paper-1-map.svg").exists());
    // `fuzzy-route` does: its map and route at the end, with the scene's
    // true outlines drawn over it.
    let out = std::process::Command::new(exe)
        .args(["run", "--navigator", "fuzzy-route", "--out"])
        .arg(&dir)
        .arg(p1)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let map = std::fs::read_to_string(dir.join("paper-1-map.svg")).unwrap();
    assert!(map.contains("the echo map and route at the end"), "{}", &map[..map.len().min(400)]);
    let _ = std::fs::remove_dir_all(&dir);
}

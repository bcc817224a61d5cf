//! `fuzzy-route`: the paper's scenes, the blending spec's meaning, and the
//! compiled-in and interpreted specs driving identical trajectories.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::controllers::{ControllerChoice, RouteBlend, RouteTurn, workspace_specs_dir};
use nav_robot::families::{
    clutter, corridor, dynamic, generate,
    split::{Split, episode_seed},
    trap,
};
use nav_robot::navigator::{NavigatorFactory, NavigatorOptions, find};
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sim::Sim;

/// The scenario in the TOML text `src`, as if read from the file `name`.
fn scene(src: &str, name: &str) -> Scenario {
    match Scenario::from_str_at(src, std::path::Path::new(name)) {
        Ok(sc) => sc,
        Err(e) => panic!("{e}"),
    }
}

fn route(choice: ControllerChoice) -> Box<dyn NavigatorFactory> {
    (find("fuzzy-route").unwrap().prepare)(&NavigatorOptions {
        controllers: choice,
        ..Default::default()
    })
    .unwrap()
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
    // Clear and a mover closing at 0.3 m/s: the same, route only at full
    // speed (only Clear/Fast fires, No/Cruise).
    let o = RouteBlend::infer(3.0, 0.3);
    assert!(o.avoid.abs() < 1e-3 && (o.speed - 1.0).abs() < 1e-3, "{o:?}");
    // Close with a mover closing: Some/Slow, as without it.
    let (a, b) = (RouteBlend::infer(0.35, 0.3), RouteBlend::infer(0.35, 0.0));
    assert!((a.avoid - b.avoid).abs() < 1e-12 && (a.speed - b.speed).abs() < 1e-12, "{a:?} {b:?}");
    // Close (0.35 m, the Close peak): Some/Slow: half-blended, slow.
    let o = RouteBlend::infer(0.35, 0.0);
    assert!((o.avoid - 0.5).abs() < 0.05 && (o.speed - 0.45).abs() < 0.05, "{o:?}");
}

#[test]
fn turning_spec_means_what_its_comments_say() {
    // Waypoint 0.5 rad off the heading: only Ahead fires (its upper MF is 1
    // up to 0.85 rad, Off's 0 below 0.95): FLC-RT only (the symmetric No
    // term's sampled centroid is within 1e-3 of 0).
    let o = RouteTurn::infer(0.5, 2.0);
    assert!(o.spin.abs() < 1e-3 && o.creep.abs() < 1e-3, "{o:?}");
    // Behind (3 rad), room in front: turn where it stands.
    let o = RouteTurn::infer(3.0, 2.0);
    assert!((o.spin - 1.0).abs() < 1e-3 && o.creep.abs() < 1e-3, "{o:?}");
    // Behind and a wall 0.1 m ahead: turn, backing off.
    let o = RouteTurn::infer(3.0, 0.1);
    assert!((o.spin - 1.0).abs() < 1e-3 && (o.creep + 1.0).abs() < 1e-3, "{o:?}");
    // At 1.0 rad Ahead and Off are symmetric about the crossing (upper 0.25
    // each, lower 0 each): spin is half way, 0.5 by symmetry.
    let o = RouteTurn::infer(1.0, 2.0);
    assert!((o.spin - 0.5).abs() < 1e-3, "{o:?}");
}

#[test]
fn interpreted_specs_drive_identical_trajectories() {
    let generated = route(ControllerChoice::default());
    let interpreted = route(ControllerChoice::from_dir(&workspace_specs_dir()));
    assert!(interpreted.describe().contains("specs"), "{}", interpreted.describe());
    let mut scenes: Vec<Scenario> =
        paper_scenarios().iter().map(|p| Scenario::from_file(p).unwrap()).collect();
    for fam in [clutter::FAMILY, trap::FAMILY, corridor::FAMILY, dynamic::FAMILY] {
        for i in 0..3 {
            scenes.push(generate(fam, episode_seed(1, fam, Split::Dev, i)).unwrap().scenario);
        }
    }
    // The held-out families too (test seeds: they have no dev half).
    for &fam in nav_robot::families::FAMILIES.iter().filter(|f| f.held_out()) {
        for i in 0..2 {
            scenes.push(generate(fam, episode_seed(1, fam, Split::Test, i)).unwrap().scenario);
        }
    }
    for sc in scenes {
        let a = nav_robot::csv::to_csv(&Sim::new(sc.clone(), generated.build(&sc)).run());
        let b = nav_robot::csv::to_csv(&Sim::new(sc.clone(), interpreted.build(&sc)).run());
        assert_eq!(a, b, "{}", sc.name);
    }
}

#[test]
fn route_config_files_are_read_and_bad_ones_refused_with_their_place() {
    let dir = std::env::temp_dir().join(format!("nav-route-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bench = |file: &std::path::Path| {
        std::process::Command::new(env!("CARGO_BIN_EXE_nav-robot"))
            .args([
                "bench",
                "--navigators",
                "fuzzy-route",
                "--families",
                "paper",
                "--episodes",
                "2",
            ])
            .arg("--route-config")
            .arg(file)
            .output()
            .unwrap()
    };
    // Every default, as `navigators --route-defaults` writes them out: the
    // same table as no file at all.
    let printed = std::process::Command::new(env!("CARGO_BIN_EXE_nav-robot"))
        .args(["navigators", "--route-defaults"])
        .output()
        .unwrap();
    assert!(printed.status.success());
    let text = String::from_utf8(printed.stdout).unwrap();
    // A few of the documented defaults, as the config's docs state them.
    for line in ["guard_memory = 3.4", "track_memory = 0.9", "give_way_arcs = 1", "give_way = true"]
    {
        assert!(text.lines().any(|l| l == line), "{line} missing from:\n{text}");
    }
    assert_eq!(
        toml::from_str::<nav_robot::navigator::route::RouteConfig>(&text).unwrap(),
        nav_robot::navigator::route::RouteConfig::default()
    );
    let defaults = dir.join("defaults.toml");
    std::fs::write(&defaults, &text).unwrap();
    let with = bench(&defaults);
    let without = std::process::Command::new(env!("CARGO_BIN_EXE_nav-robot"))
        .args(["bench", "--navigators", "fuzzy-route", "--families", "paper", "--episodes", "2"])
        .output()
        .unwrap();
    assert!(with.status.success(), "{}", String::from_utf8_lossy(&with.stderr));
    let table = |o: &std::process::Output| {
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .filter(|l| l.starts_with("fuzzy-route"))
            .map(|l| l[..60].to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(table(&with), table(&without));
    // A misspelt field: exit 2, the field and its line named.
    let typo = dir.join("typo.toml");
    std::fs::write(&typo, "cell = 0.1\nlookahed = 0.5\n").unwrap();
    let o = bench(&typo);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("typo.toml") && err.contains("lookahed") && err.contains("line 2"),
        "{err}"
    );
    // Out of range: exit 2, the field named at its value's line and column
    // (`1e-9` starts at column 10 of line 2; `0` at column 16 of line 1).
    for (name, text, expected) in [
        (
            "absurd",
            "lookahead = 0.5\n  cell = 1e-9\n",
            "absurd.toml:2:10: `cell` = 0.000000001 is outside [0.01, 1]",
        ),
        ("count", "replan_every = 0\n", "count.toml:1:16: `replan_every` = 0 is outside [1, 1000]"),
    ] {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, text).unwrap();
        let o = bench(&file);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(expected), "{err}");
    }
    // A missing file.
    let o = bench(&dir.join("missing.toml"));
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot read route settings"));
}

#[test]
fn bench_with_interpreted_specs_gives_the_compiled_table() {
    let bench = |extra: &[&str]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_nav-robot"))
            .args(["bench", "--navigators", "fuzzy-route", "--families", "clutter,paper"])
            .args(["--episodes", "2", "--split", "dev"])
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        // The rows without the µs/step column (wall time differs).
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .filter(|l| l.starts_with("fuzzy-route"))
            .map(|l| l.rsplit_once(' ').map_or(l, |(a, _)| a).trim_end().to_string())
            .collect::<Vec<_>>()
    };
    let dir = workspace_specs_dir();
    let interpreted = bench(&["--specs", dir.to_str().unwrap()]);
    assert_eq!(interpreted.len(), 2);
    assert_eq!(bench(&[]), interpreted);
}

#[test]
fn an_enclosed_target_ends_in_gave_up_long_before_the_time_limit() {
    use nav_robot::sweep::Outcome;
    // The target in the middle of a closed 1.6 m box; the robot 2 m away
    // outside it. Nothing can reach it: the navigator must say so, not
    // circle the box for ten minutes.
    let src = r#"
name = "enclosed"
dt = 0.3
time_limit = 600.0
seed = 4
tolerance = 0.25
start = { x = 0.0, y = 0.0, heading_deg = 0.0 }
target = [3.0, 0.0]

[[obstacles]]
name = "near wall"
vertices = [[2.2, -0.8], [2.3, -0.8], [2.3, 0.8], [2.2, 0.8]]

[[obstacles]]
name = "far wall"
vertices = [[3.7, -0.8], [3.8, -0.8], [3.8, 0.8], [3.7, 0.8]]

[[obstacles]]
name = "lower wall"
vertices = [[2.2, -0.8], [3.8, -0.8], [3.8, -0.7], [2.2, -0.7]]

[[obstacles]]
name = "upper wall"
vertices = [[2.2, 0.7], [3.8, 0.7], [3.8, 0.8], [2.2, 0.8]]
"#;
    let sc = scene(src, "enclosed.toml");
    let m = Sim::new(sc.clone(), route(ControllerChoice::default()).build(&sc)).run().metrics;
    assert_eq!(Outcome::of(&m), Outcome::GaveUp, "{m:?}");
    assert!(m.gave_up && !m.reached && !m.collision);
    // Each lap round the box at a wider radius (the tight cost keeps the
    // route off the walls) is new ground, so it takes a few laps; still far
    // short of the 600 s limit.
    assert!(m.time_s < 300.0, "gave up only after {} s", m.time_s);
}

#[test]
fn a_doorway_seen_head_on_is_driven_through_without_turning_back() {
    // A straight corridor 1 m wide with a 0.85 m doorway 3 m ahead, seen
    // head-on: from about 1 m every forward cone holds a jamb and smears
    // its arc across the gap, which then reads closed until the robot is
    // within about 0.6 m. The probe keeps the gap open to the route until
    // it has been seen from close by, so the robot drives straight through
    // instead of turning back (without the probe it turned back on 9 of
    // these 15 sonar seeds, driving 8.7-10 m instead of 6.5, and one of
    // them timed out).
    let src = r#"
name = "doorway"
dt = 0.3
time_limit = 200.0
tolerance = 0.25
start = { x = 0.55, y = 0.55, heading_deg = 0.0 }
target = [7.15, 0.55]

[[obstacles]]
vertices = [[-0.05, -0.05], [7.75, -0.05], [7.75, 0.05], [-0.05, 0.05]]

[[obstacles]]
vertices = [[-0.05, 1.05], [7.75, 1.05], [7.75, 1.15], [-0.05, 1.15]]

[[obstacles]]
vertices = [[-0.05, 0.05], [0.05, 0.05], [0.05, 1.05], [-0.05, 1.05]]

[[obstacles]]
vertices = [[7.65, 0.05], [7.75, 0.05], [7.75, 1.05], [7.65, 1.05]]

[[obstacles]]
name = "lower jamb"
vertices = [[3.475, 0.05], [3.625, 0.05], [3.625, 0.125], [3.475, 0.125]]

[[obstacles]]
name = "upper jamb"
vertices = [[3.475, 0.975], [3.625, 0.975], [3.625, 1.05], [3.475, 1.05]]
"#;
    let f = route(ControllerChoice::default());
    for seed in 1..=15 {
        let mut sc = scene(src, "doorway.toml");
        sc.seed = seed;
        let m = Sim::new(sc.clone(), f.build(&sc)).run().metrics;
        assert!(m.reached && !m.collision, "seed {seed}: {m:?}");
        assert!(m.path_length_m < 7.5, "seed {seed}: turned back, path {} m", m.path_length_m);
    }
}

#[test]
fn a_way_that_leaves_the_box_around_start_and_target_is_followed() {
    // Two parallel corridors 1 m wide, joined 10 m away; the target in the
    // other corridor, 2 m from the start through a 1 m wall. The echo map
    // starts as the box around start and target grown by `margin` (6 m),
    // which ends 4 m short of the bend: cells off the map block every
    // route, so without growing the map the navigator gave up on all three
    // seeds. It grows as the robot nears its edge, and the robot drives
    // round the bend (about 22 m, the shortest way).
    let src = r#"
name = "u-turn"
dt = 0.3
time_limit = 300.0
tolerance = 0.25
start = { x = 0.0, y = 0.5, heading_deg = 0.0 }
target = [0.0, 2.5]

[[obstacles]]
vertices = [[-1.1, -0.1], [11.1, -0.1], [11.1, 0.0], [-1.1, 0.0]]

[[obstacles]]
vertices = [[-1.1, 3.0], [11.1, 3.0], [11.1, 3.1], [-1.1, 3.1]]

[[obstacles]]
vertices = [[-1.1, 0.0], [-1.0, 0.0], [-1.0, 3.0], [-1.1, 3.0]]

[[obstacles]]
vertices = [[11.0, 0.0], [11.1, 0.0], [11.1, 3.0], [11.0, 3.0]]

[[obstacles]]
name = "middle wall"
vertices = [[-1.0, 1.0], [10.0, 1.0], [10.0, 2.0], [-1.0, 2.0]]
"#;
    let f = route(ControllerChoice::default());
    for seed in 1..=3 {
        let mut sc = scene(src, "u-turn.toml");
        sc.seed = seed;
        let m = Sim::new(sc.clone(), f.build(&sc)).run().metrics;
        assert!(m.reached && !m.collision, "seed {seed}: {m:?}");
        assert!(m.path_length_m < 25.0, "seed {seed}: path {} m", m.path_length_m);
    }
}

#[test]
fn with_perfect_sensing_the_paper_scenes_are_reached_and_the_guard_margin_holds() {
    // The diagnostic settings (navigator/route/truth.rs): the map holds the
    // true outlines and the guard sweeps against them, sampled every 1 cm.
    // The guard then keeps every sample outside the footprint grown by
    // `guard_margin` (2.2 cm) in x and y at the end of every step (the
    // sweep's last sub-step is the step's pose). The edge between two
    // samples 1 cm apart cannot cut into that box along a face, and at a
    // corner by at most half its length, 0.5 cm along the diagonal: still
    // 2.2 √2 − 0.5 ≈ 2.6 cm from the footprint's corner. So the true
    // clearance stays at least 2.2 cm; the test allows 2.1.
    let route = nav_robot::navigator::route::RouteConfig {
        oracle_map: true,
        oracle_guard: true,
        ..Default::default()
    };
    let f =
        (find("fuzzy-route").unwrap().prepare)(&NavigatorOptions { route, ..Default::default() })
            .unwrap();
    for p in paper_scenarios() {
        let sc = Scenario::from_file(&p).unwrap();
        let m = Sim::new(sc.clone(), f.build(&sc)).run().metrics;
        assert!(m.reached && !m.collision, "{}: {m:?}", p.display());
        if sc.moving.is_empty() {
            assert!(m.min_clearance_m >= 0.021, "{}: {}", p.display(), m.min_clearance_m);
        }
    }
}

#[test]
fn with_perfect_prediction_the_robot_gives_way_to_a_crossing_mover() {
    // An open 7 × 5 m field, the target 5 m ahead, a 0.4 m square
    // shuttling across the way at x = 2.5 between y = ±2 at 0.3 m/s.
    // Starting at y = -2 (phase 0) its centre reaches the robot's line after
    // 6.7 s, about when the robot gets there at its 0.4 m/s: without a
    // forecast the robot drives into its path and the episode ends in a
    // collision. Given the mover's true path (`oracle_movers`,
    // navigator/route/give_way.rs) the robot lets it pass, whatever the
    // phase (0–9 s, a third of the 26.7 s period).
    let src = |phase: u32| {
        format!(
            "name = \"crossing\"\ntime_limit = 60\ntolerance = 0.25\ndt = 0.3\nseed = 7\n\
             start = {{ x = 0, y = 0, heading_deg = 0 }}\ntarget = [5, 0]\n\
             bounds = [-1, -2.5, 6, 2.5]\n[[moving]]\n\
             vertices = [[-0.2, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.2, 0.2]]\n\
             waypoints = [[2.5, -2.0], [2.5, 2.0]]\nspeed = 0.3\nphase = {phase}\n"
        )
    };
    let plain = route(ControllerChoice::default());
    let sc = scene(&src(0), "crossing.toml");
    let m = Sim::new(sc.clone(), plain.build(&sc)).run().metrics;
    assert!(m.collision, "without a forecast the mover is met: {m:?}");
    let route =
        nav_robot::navigator::route::RouteConfig { oracle_movers: true, ..Default::default() };
    let f =
        (find("fuzzy-route").unwrap().prepare)(&NavigatorOptions { route, ..Default::default() })
            .unwrap();
    for phase in 0..10 {
        let sc = scene(&src(phase), "crossing.toml");
        let m = Sim::new(sc.clone(), f.build(&sc)).run().metrics;
        assert!(m.reached && !m.collision, "phase {phase}: {m:?}");
    }
}

#[test]
fn a_door_in_a_long_wall_is_passed_or_gone_round_and_taken_with_perfect_sensing() {
    // specs/scenarios/door-in-wall.toml: a 1.0 m door on the straight line
    // to the target 6 m away, the way round either end of the wall about
    // 16 m. With the sonars the robot reaches the target without collision
    // on every seed, through the door or round the wall (the jambs' arcs
    // smear across the door: README, Known gaps). With the perfect-sensing
    // map of what the front field has seen (`oracle_seen`) it drives
    // through the door every time: under 6.5 m, against 5.9 m for the
    // straight line from start to target.
    let sc =
        Scenario::from_file(workspace_specs_dir().join("scenarios/door-in-wall.toml")).unwrap();
    let sonar = route(ControllerChoice::default());
    let seen = nav_robot::navigator::route::RouteConfig { oracle_seen: true, ..Default::default() };
    let seen = (find("fuzzy-route").unwrap().prepare)(&NavigatorOptions {
        route: seen,
        ..Default::default()
    })
    .unwrap();
    // With `claim_occupied` (an echo whose arc meets a mapped cell puts its
    // evidence there alone) the jambs, once mapped, stop smearing into the
    // door: 3 of seeds 1-8 go through it, against 1 without.
    let claim =
        nav_robot::navigator::route::RouteConfig { claim_occupied: true, ..Default::default() };
    let claim = (find("fuzzy-route").unwrap().prepare)(&NavigatorOptions {
        route: claim,
        ..Default::default()
    })
    .unwrap();
    let mut through = [0, 0];
    for seed in 1..=8 {
        let sc = Scenario { seed, ..sc.clone() };
        for (k, f) in [&sonar, &claim].into_iter().enumerate() {
            let m = Sim::new(sc.clone(), f.build(&sc)).run().metrics;
            assert!(m.reached && !m.collision, "sonar ({k}), seed {seed}: {m:?}");
            through[k] += usize::from(m.path_length_m < 6.5);
        }
        if seed <= 4 {
            let m = Sim::new(sc.clone(), seen.build(&sc)).run().metrics;
            assert!(m.reached && !m.collision, "perfect sensing, seed {seed}: {m:?}");
            assert!(m.path_length_m < 6.5, "perfect sensing, seed {seed}: went round, {m:?}");
        }
    }
    assert_eq!(through, [1, 3], "through the door: default, claim_occupied");
}

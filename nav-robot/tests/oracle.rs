//! The feasibility oracle (`oracle/`) on hand-built scenes whose answers
//! are derived by hand in the comments, on generated scenes against the
//! planner's shortest path, and the `feasibility` command's errors and
//! determinism.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::families::split::{Split, episode_seed};
use nav_robot::families::{clutter, corridor, dynamic, generate, trap};
use nav_robot::oracle::command::run;
use nav_robot::oracle::{OracleConfig, conservative, relaxed};
use nav_robot::scenario::Scenario;
use std::process::Command;

/// Cell 0.05 m (half-diagonal e = 0.0354 m), margin 0.02 m, v = 1.2 m/s.
fn cfg() -> OracleConfig {
    OracleConfig::default()
}

fn scene(src: &str) -> Scenario {
    Scenario::from_str_at(src, "oracle.toml".as_ref()).unwrap()
}

fn open_field() -> Scenario {
    scene(
        r#"
dt = 0.3
time_limit = 60
tolerance = 0.25
start = { x = 1.01, y = 2.01 }
target = [7.0, 2.0]
bounds = [0.0, 0.0, 10.0, 4.0]
"#,
    )
}

#[test]
fn open_field_arrives_at_the_speed_limit() {
    let sc = open_field();
    // Relaxed: the dilation radius is (v·dt + 2e)/h = (0.36 + 0.0707)/0.05
    // = 8.61 cells, i.e. at most 8 cells along x per step (also with
    // |dy| ≤ 3 cells: ⌊√(8.61² − 9)⌋ = 8). R_0 is the start's cell (20, 40)
    // (centre (1.025, 2.025); the next centres are 0.037 m > e away). The
    // goal is the centres within 0.25 + e = 0.2854 m of (7, 2), on rows 39
    // and 40 the cells i ≥ 134. 20 + 8k ≥ 134 first at k = 15: 4.5 s.
    let r = relaxed(&sc, &cfg());
    assert!(r.feasible);
    assert_eq!(r.arrival_s, Some(15.0 * 0.3));
    // Bracket by the distance: the real robot driving straight at 1.2 m/s
    // is within 0.25 m after ⌈5.75 / 0.36⌉ = 16 steps (4.8 s), which the
    // relaxation must not exceed; it cannot beat (5.75 − 2e)/(v·dt + 2e)
    // = 13.2 steps either.
    let t = r.arrival_s.unwrap();
    assert!((14.0 * 0.3..=16.0 * 0.3).contains(&t), "{t}");
    // Conservative: n = ⌊0.36 / (0.05·√2)⌋ = 5 sub-steps of ρ = 0.072 m =
    // 1.44 cells (the 8-neighbourhood, one cell of x per sub-step). The
    // first sub-step goes to the start's cell (20, 40), so after k periods
    // i = 20 + 4 + 5(k − 1). The goal is the centres within 0.25 m of
    // (7, 2): on rows 39 and 40 the cells i ≥ 135. 19 + 5k ≥ 135 at k = 24.
    let c = conservative(&sc, &cfg());
    assert!(c.feasible);
    assert_eq!(c.arrival_s, Some(24.0 * 0.3));
    // A lower speed cap slows both: at 0.6 m/s the relaxed radius is
    // (0.18 + 0.0707)/0.05 = 5.01 cells, 5 a step: 20 + 5k ≥ 134 at k = 23.
    let slow = OracleConfig { speed_mps: Some(0.6), ..cfg() };
    assert_eq!(relaxed(&sc, &slow).arrival_s, Some(23.0 * 0.3));
    // A start exactly on a cell corner is e from four centres, up to
    // rounding; at (7.15, 0.75) all four come out above e (test episode 691
    // of `clutter`, seed 1, which was once relaxed-infeasible for that).
    // It must still be in R_0: to (1.15, 0.75) is the same 6 m as above.
    let mut corner = open_field();
    (corner.start.x, corner.start.y, corner.target) = (7.15, 0.75, [1.15, 0.75]);
    let r = relaxed(&corner, &cfg());
    assert!(r.feasible && (14.0 * 0.3..=16.0 * 0.3).contains(&r.arrival_s.unwrap()), "{r:?}");
}

/// A 10 × 1 m corridor (the bounds) with a 0.4 × 0.8 m block running back
/// and forth along it between x = 3 and 7 at 0.4 m/s: the 0.1 m it leaves
/// on either side is far narrower than any disc that could stand for the
/// robot, and it cannot be jumped: from 0.2 + 0.18 m before its face to as
/// far past the other is 0.76 m, less the block's 0.12 m a step, against
/// 0.43 m a step of the relaxation.
fn blocked_corridor(with_mover: bool) -> Scenario {
    let mover = r#"
[[moving]]
vertices = [[-0.2, -0.4], [0.2, -0.4], [0.2, 0.4], [-0.2, 0.4]]
waypoints = [[3.0, 0.5], [7.0, 0.5]]
speed = 0.4
mode = "ping-pong"
"#;
    scene(&format!(
        r#"
dt = 0.3
time_limit = 120
tolerance = 0.25
start = {{ x = 1.0, y = 0.5 }}
target = [9.0, 0.5]
bounds = [0.0, 0.0, 10.0, 1.0]
{}
"#,
        if with_mover { mover } else { "" }
    ))
}

#[test]
fn a_corridor_swept_without_a_gap_is_infeasible() {
    let r = relaxed(&blocked_corridor(true), &cfg());
    assert!(!r.feasible && r.arrival_s.is_none(), "{r:?}");
    assert!(!conservative(&blocked_corridor(true), &cfg()).feasible);
    // The control: without the block, 7.75 m at 0.36 m a step is 22 steps
    // for the real robot; the relaxation is no later.
    let free = relaxed(&blocked_corridor(false), &cfg());
    assert!(free.feasible && free.arrival_s.unwrap() <= 22.0 * 0.3 + 1e-9, "{free:?}");
    assert!(conservative(&blocked_corridor(false), &cfg()).feasible);
}

/// A wall at x ∈ [4.9, 5.1] across a 10 × 6 m field with a 1 m door at
/// y ∈ [2.5, 3.5], plugged at t = 0 by a 0.2 × 1 m block that slides up
/// inside the wall at 0.05 m/s (movers may overlap statics): the gap under
/// it is 0.05·t m.
fn door(with_mover: bool, time_limit: f64) -> Scenario {
    let mover = r#"
[[moving]]
vertices = [[-0.1, -0.5], [0.1, -0.5], [0.1, 0.5], [-0.1, 0.5]]
waypoints = [[5.0, 3.0], [5.0, 5.9]]
speed = 0.05
mode = "ping-pong"
"#;
    scene(&format!(
        r#"
dt = 0.3
time_limit = {time_limit}
tolerance = 0.25
start = {{ x = 1.0, y = 3.0 }}
target = [9.0, 3.0]
bounds = [0.0, 0.0, 10.0, 6.0]
[[obstacles]]
vertices = [[4.9, 0.0], [5.1, 0.0], [5.1, 2.5], [4.9, 2.5]]
[[obstacles]]
vertices = [[4.9, 3.5], [5.1, 3.5], [5.1, 6.0], [4.9, 6.0]]
{}
"#,
        if with_mover { mover } else { "" }
    ))
}

#[test]
fn a_door_blocked_for_a_while_needs_waiting() {
    // Without the block the real robot drives straight through the door:
    // from (1, 3) to within 0.25 m of (9, 3) is 7.75 m, ⌈7.75 / 0.36⌉ = 22
    // steps (6.6 s); the relaxation is no later.
    let free = relaxed(&door(false, 30.0), &cfg());
    assert!(free.feasible && free.arrival_s.unwrap() <= 6.6 + 1e-9, "{free:?}");
    // With it. Lower bound: a step cannot jump the wall (from a centre
    // 0.18 m before its face to 0.18 m past the other is 0.56 m > 0.43 m),
    // so some step ends on a centre with x in [4.775, 5.225]. Those nearest
    // the faces (0.125 m off) are clear of the wall's corner for
    // y > 2.5 + √(0.18² − 0.125²) = 2.6295 and of the block for
    // y < 2.5 + 0.05·t − 0.1295: first at t > 5.18 s, i.e. the step at
    // 5.4 s (centres deeper in the wall need longer; above the block there
    // is no room). From x ≤ 5.225 to the goal (x ≥ 9 − 0.2854) is ≥ 3.49 m,
    // 9 steps of 0.4307 m: arrival ≥ 5.4 + 2.7 = 8.1 s.
    // Upper bound, a disc strategy checked by hand at the step times (any
    // such strategy is inside the relaxation): drive to (4.6, 2.75) (3.61 m,
    // 11 steps), wait there (0.3 m from the wall and the block), step to
    // (4.95, 2.75) at 9.6 s (0.25 m above the lower wall, the block's
    // bottom at 2.98: 0.23 m > 0.215), to (5.31, 2.75) at 9.9 s (0.326 m
    // from the wall's corner (5.1, 2.5), 0.323 m from the block's (5.1,
    // 2.995)), then 3.45 m more in 10 steps: 12.9 s.
    let r = relaxed(&door(true, 30.0), &cfg());
    let t = r.arrival_s.expect("feasible by waiting");
    assert!((8.1 - 1e-9..=12.9 + 1e-9).contains(&t), "{t}");
    assert!(t > free.arrival_s.unwrap());
    // With a time limit of 7.8 s (last step at 7.8 s) it cannot be done.
    assert!(!relaxed(&door(true, 7.8), &cfg()).feasible);
    assert!(relaxed(&door(false, 7.8), &cfg()).feasible);
    // Conservative: body 0.334 + 0.02 + ρ/2 = 0.39 m, plus the block's
    // 0.05·0.15 m within a period. Inside the wall the centre needs
    // y > 2.89 and y < 2.5 + 0.05·t_mid − 0.3975: not before t_mid = 15.75 s.
    let c = conservative(&door(true, 30.0), &cfg());
    let tc = c.arrival_s.expect("the holonomic agent waits too");
    assert!(tc > 15.75 && tc >= t, "{tc} vs relaxed {t}");
}

#[test]
fn generated_scenes_against_the_planner() {
    // Static families: the planner's path for the 0.334 m disc is a disc
    // path for the robot too, driven at 1.2 m/s it arrives within
    // ⌈(ℓ − 0.25)/0.36⌉ steps; the relaxation can be no later. It cannot be
    // earlier than the straight line allows: (d − 0.25 − 2e)/(0.36 + 2e).
    // On dynamic scenes a conservative success implies a relaxed one no
    // later.
    let e = 0.05 / 2f64.sqrt();
    for family in [clutter::FAMILY, trap::FAMILY, corridor::FAMILY, dynamic::FAMILY] {
        for i in 0..6 {
            let g = generate(family, episode_seed(5, family, Split::Dev, i)).unwrap();
            let sc = &g.scenario;
            let r = relaxed(sc, &cfg());
            let c = conservative(sc, &cfg());
            if let Some(tc) = c.arrival_s {
                assert!(r.arrival_s.is_some_and(|t| t <= tc), "{family} {i}: {r:?} {c:?}");
            }
            if family == dynamic::FAMILY {
                continue;
            }
            let t = r.arrival_s.expect("static scenes are solvable");
            let steps = (t / sc.dt).round();
            let upper = ((g.shortest_path_m - 0.25) / 0.36).ceil();
            let d = (sc.target[0] - sc.start.x).hypot(sc.target[1] - sc.start.y);
            let lower = (d - 0.25 - 2.0 * e) / (0.36 + 2.0 * e);
            assert!(
                steps <= upper && steps >= lower.floor(),
                "{family} {i}: {steps} steps, ℓ {}",
                g.shortest_path_m
            );
        }
    }
}

#[test]
fn verdicts_do_not_depend_on_the_thread_count() {
    let go =
        |threads| {
            rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(|| {
                run(&[dynamic::FAMILY, trap::FAMILY], 6, 1, Split::Test, &cfg()).unwrap()
            })
        };
    let one = go(1);
    assert_eq!(one.len(), 12);
    assert_eq!(one, go(2));
    assert_eq!(one[7].family, trap::FAMILY);
    assert_eq!(one[7].index, 1);
    assert_eq!(one[7].seed, episode_seed(1, trap::FAMILY, Split::Test, 1));
}

fn nav_robot(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_nav-robot")).args(args).output().unwrap()
}

#[test]
fn bad_arguments_exit_2_with_a_message() {
    for (args, needle) in [
        (vec!["feasibility", "--cell", "0"], "must be in [0.01, 0.1]"),
        (vec!["feasibility", "--cell", "x"], "not a number"),
        (vec!["feasibility", "--speed", "0"], "must be above 0"),
        (vec!["feasibility", "--margin", "0.6"], "must be in [0, 0.5]"),
        (vec!["feasibility", "--families", "bogus"], "bogus"),
        (
            vec!["feasibility", "--episodes", "1", "--pair", "/nonexistent/b.json"],
            "/nonexistent/b.json",
        ),
    ] {
        let out = nav_robot(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn pairs_with_a_bench_file_and_refuses_another_seed() {
    let dir = std::env::temp_dir().join(format!("nav-robot-oracle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bench = dir.join("b.json");
    let b = bench.to_str().unwrap();
    let ok = nav_robot(&[
        "bench",
        "--navigators",
        "fuzzy-route",
        "--families",
        "dynamic",
        "--episodes",
        "3",
        "--seed",
        "1",
        "--split",
        "test",
        "--json",
        b,
    ]);
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let json = dir.join("f.json");
    let out = nav_robot(&[
        "feasibility",
        "--families",
        "dynamic",
        "--episodes",
        "3",
        "--seed",
        "1",
        "--pair",
        b,
        "--json",
        json.to_str().unwrap(),
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(text.contains("paired with the bench run: 3 episodes"), "{text}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["schema"], "nav-robot-feasibility/1");
    assert_eq!(v["episodes"].as_array().unwrap().len(), 3);
    let paired: u64 =
        v["pairing"].as_array().unwrap().iter().map(|r| r["n"].as_u64().unwrap()).sum();
    assert_eq!(paired, 3);
    let wrong = nav_robot(&["feasibility", "--episodes", "3", "--seed", "2", "--pair", b]);
    assert_eq!(wrong.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&wrong.stderr).contains("another --seed or --split"));
    let _ = std::fs::remove_dir_all(&dir);
}

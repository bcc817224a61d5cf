//! The bad inputs of issue 12, each rejected with its `file:line:col`, and
//! the CLI's exit code 2 for them.
#![allow(clippy::unwrap_used)]

use nav_robot::scenario::limits::{self, Range};
use nav_robot::scenario::{Scenario, ScenarioError, Violation, paper_scenarios};
use std::path::Path;

fn paper1() -> String {
    std::fs::read_to_string(&paper_scenarios()[0]).unwrap()
}

/// Loads `src`; returns (line, col, key, violation) of the rejection.
fn rejected(src: &str) -> (usize, usize, String, Violation) {
    match Scenario::from_str_at(src, Path::new("s.toml")) {
        Err(e @ ScenarioError::Invalid { .. }) => {
            let msg = e.to_string();
            let ScenarioError::Invalid { line, col, key, violation, .. } = e else {
                unreachable!()
            };
            assert!(msg.starts_with(&format!("s.toml:{line}:{col}: `{key}` ")), "{msg}");
            (line, col, key.to_string(), violation)
        }
        other => panic!("{other:?}"),
    }
}

/// 1-based (line, col) of the first occurrence of `needle` in `src`.
fn pos(src: &str, needle: &str) -> (usize, usize) {
    let at = src.find(needle).unwrap();
    let line = src[..at].matches('\n').count() + 1;
    let col = at - src[..at].rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

#[test]
fn huge_time_limit_is_refused_not_allocated() {
    // 1e12 s is beyond the one-day range; 86400 s at 0.3 s is 288 000 steps,
    // beyond MAX_STEPS = 200 000.
    let src = paper1().replace("time_limit = 120.0", "time_limit = 1e12");
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "1e12"));
    assert_eq!(key, "time_limit");
    assert_eq!(v, Violation::OutOfRange { value: 1e12, range: limits::TIME_LIMIT });
    let src = paper1().replace("time_limit = 120.0", "time_limit = 86400");
    let (_, _, key, v) = rejected(&src);
    assert_eq!(key, "time_limit");
    assert_eq!(v, Violation::TooManySteps { steps: 288_000.0, max: 200_000 });
}

#[test]
fn nan_start_is_refused_at_the_nan() {
    let src = paper1().replace("start = { x = 0.0", "start = { x = nan");
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "nan"));
    assert_eq!(key, "start.x");
    assert!(matches!(v, Violation::NotFinite { value } if value.is_nan()));
    let src = paper1().replace("target = [3.0, 2.0]", "target = [3.0, -inf]");
    let (line, col, key, _) = rejected(&src);
    assert_eq!((line, col), pos(&src, "-inf"));
    assert_eq!(key, "target[1]");
}

#[test]
fn too_many_rays_are_refused() {
    let src = format!("{}rays_per_sonar = 100000000\n", paper1());
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "100000000"));
    assert_eq!(key, "sonar.rays_per_sonar");
    assert_eq!(v, Violation::OutOfRange { value: 1e8, range: Range::closed(1.0, 64.0) });
    // 0 rays is refused too (the ring would quietly cast 1).
    let (_, _, _, v) = rejected(&format!("{}rays_per_sonar = 0\n", paper1()));
    assert_eq!(v, Violation::OutOfRange { value: 0.0, range: Range::closed(1.0, 64.0) });
}

#[test]
fn bad_polygons_are_refused_at_the_vertex() {
    // Repeated vertex: the triangle's first vertex again as its third.
    let tri = "vertices = [[1.0, 0.55], [1.5, 0.75], [1.1, 1.1]]";
    let src =
        paper1().replace(tri, "vertices = [[1.0, 0.55], [1.5, 0.75], [1.0, 0.55], [1.1, 1.1]]");
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "[1.0, 0.55], [1.1, 1.1]"));
    assert_eq!(key, "obstacles[0].vertices[2]");
    assert_eq!(v, Violation::RepeatedVertex { first: 0, index: 2 });
    // Self-intersecting: the quadrilateral with vertices 1 and 2 swapped is a
    // bow-tie, edge 0 (2.1,−0.1)→(2.7,0.6) crossing edge 2 (2.8,0)→(2.2,0.5).
    let quad = "vertices = [[2.1, -0.1], [2.8, 0.0], [2.7, 0.6], [2.2, 0.5]]";
    let src =
        paper1().replace(quad, "vertices = [[2.1, -0.1], [2.7, 0.6], [2.8, 0.0], [2.2, 0.5]]");
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "[2.8, 0.0], [2.2"));
    assert_eq!(key, "obstacles[1].vertices[2]");
    assert_eq!(v, Violation::SelfIntersecting { a: 0, b: 2 });
}

#[test]
fn cross_field_rules_and_counts() {
    // Hysteresis: switch_off below the default switch_on (0.7).
    let src = format!("{}\n[navigator]\nswitch_off = 0.5\n", paper1());
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "0.5\n"));
    assert_eq!(key, "navigator.switch_off");
    assert_eq!(v, Violation::BelowOther { value: 0.5, other: "navigator.switch_on", bound: 0.7 });
    // min_range not below max_range.
    let (_, _, key, _) = rejected(&format!("{}min_range = 6.0\n", paper1()));
    assert_eq!(key, "sonar.min_range");
    // Bounds inverted.
    let src =
        paper1().replace("target = [3.0, 2.0]", "target = [3.0, 2.0]\nbounds = [5, -1, -1, 4]");
    let (_, _, key, _) = rejected(&src);
    assert_eq!(key, "bounds[0]");
    // A moving obstacle without waypoints.
    let src = format!(
        "{}\n[[moving]]\nvertices = [[0, 0], [0.2, 0], [0, 0.2]]\nwaypoints = []\nspeed = 0.1\n",
        paper1().replace("[sonar]", "[sonar0]").split("[sonar0]").next().unwrap()
    );
    let (_, _, key, v) = rejected(&src);
    assert_eq!((key.as_str(), v), ("moving[0].waypoints", Violation::NoWaypoints));
}

#[test]
fn work_is_bounded() {
    // 1000 squares of 4 vertices, 200 000 steps of 0.01 s: 2000 s, within the
    // time range, but 200 000 · 8 · (5 + 4000) · 4000 = 2.6·10¹³ ray–edge tests.
    let mut src = String::from(
        "dt = 0.01\ntime_limit = 2000\ntolerance = 0.2\nstart = { x = -5, y = -5 }\ntarget = [1, 1]\n",
    );
    for i in 0..1000 {
        let (x, y) = ((i % 40) as f64, (i / 40) as f64);
        src.push_str(&format!(
            "[[obstacles]]\nvertices = [[{x}, {y}], [{}, {y}], [{}, {}], [{x}, {}]]\n",
            x + 0.5,
            x + 0.5,
            y + 0.5,
            y + 0.5
        ));
    }
    let (line, _, key, v) = rejected(&src);
    assert_eq!((line, key.as_str()), (2, "time_limit"));
    let work = 200_000.0 * 8.0 * (5.0 + 4000.0) * 4000.0;
    assert_eq!(v, Violation::TooMuchWork { work, max: limits::MAX_WORK });
    // The paper's scenarios are far inside every limit.
    for p in paper_scenarios() {
        Scenario::from_file(p).unwrap();
    }
}

#[test]
fn cli_exits_2_with_the_location() {
    let dir = std::env::temp_dir().join(format!("nav-robot-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("huge.toml");
    std::fs::write(&f, paper1().replace("time_limit = 120.0", "time_limit = 1e12")).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nav-robot"))
        .arg("run")
        .arg(&f)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("{}:10:14: `time_limit`", f.display())), "{err}");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nav-robot"))
        .args(["sweep", "--noise-scale", "nan"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--noise-scale"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    // 100 000 nested arrays and inline tables under an unknown key: a located
    // error on line 1, with no stack overflow on the way (the process would
    // abort).
    for (open, close) in [("[", "]"), ("{a=", "}")] {
        let src = format!("x = {}1{}\n", open.repeat(100_000), close.repeat(100_000));
        let e = Scenario::from_str_at(&src, Path::new("deep.toml")).unwrap_err();
        assert!(matches!(e, ScenarioError::Parse { line: 1, .. }), "{e}");
    }
}

#[test]
fn absurd_numbers_are_shown_in_exponent_form() {
    let src = paper1().replace("target = [3.0, 2.0]", "target = [1e300, 2.0]");
    let msg = Scenario::from_str_at(&src, Path::new("s.toml")).unwrap_err().to_string();
    assert!(msg.ends_with("`target[0]` must be in [-10000, 10000], got 1e300"), "{msg}");
    let src = paper1().replace("tolerance = 0.25", "tolerance = -1e-300");
    let msg = Scenario::from_str_at(&src, Path::new("s.toml")).unwrap_err().to_string();
    assert!(msg.ends_with("got -1e-300"), "{msg}");
    // Ordinary numbers stay as they are written.
    let src = paper1().replace("tolerance = 0.25", "tolerance = 250.5");
    let msg = Scenario::from_str_at(&src, Path::new("s.toml")).unwrap_err().to_string();
    assert!(msg.ends_with("got 250.5"), "{msg}");
}

#[test]
fn a_target_buried_in_an_obstacle_is_refused_at_the_target() {
    // The "block right of the target" spans x 3.5–3.9, y 1.4–2.6: a target
    // at (3.7, 2.0) lies 0.2 m inside its nearest edges (x = 3.5 and 3.9).
    // With tolerance 0.1 every point within it is inside the block:
    // refused. With the paper's 0.25 a point 0.05 m outside the block is
    // within the tolerance, so the loader cannot rule it out: accepted.
    let src = paper1()
        .replace("target = [3.0, 2.0]", "target = [3.7, 2.0]")
        .replace("tolerance = 0.25", "tolerance = 0.1");
    let (line, col, key, v) = rejected(&src);
    assert_eq!((line, col), pos(&src, "[3.7, 2.0]"));
    assert_eq!(key, "target");
    let Violation::TargetBuried { obstacle, depth, tolerance } = v else { panic!("{v:?}") };
    assert_eq!((obstacle, tolerance), (3, 0.1));
    assert!((depth - 0.2).abs() < 1e-12, "{depth}");
    let src = paper1().replace("target = [3.0, 2.0]", "target = [3.7, 2.0]");
    assert!(Scenario::from_str_at(&src, Path::new("s.toml")).is_ok());
}

#[test]
fn a_negative_wheel_accel_is_refused_at_its_value() {
    let src = format!("{}\n[uncertainty]\nwheel_accel = -2.5\n", paper1());
    let (line, col, key, _) = rejected(&src);
    assert_eq!((line, col), pos(&src, "-2.5"));
    assert_eq!(key, "uncertainty.wheel_accel");
}

//! Property tests of the scenario loader on mutated and generated files:
//! it never panics, every rejection carries a `line:col` inside the text
//! (pointing at the offending number when one is to blame), and every
//! accepted scenario is inside the documented limits and simulates a few
//! steps without a NaN. Each case is bounded by construction: the inputs
//! are a few kilobytes, and at most 5 steps are simulated.
#![allow(clippy::unwrap_used)]

use nav_robot::controllers::Controllers;
use nav_robot::scenario::limits;
use nav_robot::scenario::{Scenario, ScenarioError, Violation, paper_scenarios};
use nav_robot::sim::Sim;
use proptest::prelude::*;
use std::path::Path;

fn sources() -> Vec<String> {
    paper_scenarios().iter().map(|p| std::fs::read_to_string(p).unwrap()).collect()
}

/// Byte ranges of the numeric literals of `src` (outside comments and strings).
fn numbers(src: &str) -> Vec<(usize, usize)> {
    let b = src.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut in_str, mut in_comment) = (0, false, false);
    while i < b.len() {
        let c = b[i];
        if in_comment {
            in_comment = c != b'\n';
        } else if in_str {
            in_str = c != b'"';
        } else if c == b'#' {
            in_comment = true;
        } else if c == b'"' {
            in_str = true;
        } else if (c.is_ascii_digit() || c == b'-') && (i == 0 || !b[i - 1].is_ascii_alphanumeric())
        {
            let start = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b"-+._".contains(&b[i])) {
                i += 1;
            }
            out.push((start, i));
            continue;
        }
        i += 1;
    }
    out
}

const SPECIAL: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "+nan",
    "1e308",
    "-1e308",
    "1e12",
    "1e-300",
    "0",
    "-0.0",
    "-1",
    "-5",
    "100000000",
    "18446744073709551615",
    "9223372036854775807",
    "3",
    "0.3",
    "86400",
    "64",
    "65",
];

#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the k-th number by a special value or a random float.
    Number(usize, String),
    DeleteLine(usize),
    DuplicateLine(usize),
    /// Insert bytes at a position (made valid UTF-8 lossily).
    Insert(usize, Vec<u8>),
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), prop_oneof![
            proptest::sample::select(SPECIAL).prop_map(str::to_string),
            any::<f64>().prop_map(|x| format!("{x:e}")),
            any::<i64>().prop_map(|x| x.to_string()),
        ]).prop_map(|(k, v)| Mutation::Number(k, v)),
        1 => any::<usize>().prop_map(Mutation::DeleteLine),
        1 => any::<usize>().prop_map(Mutation::DuplicateLine),
        1 => (any::<usize>(), proptest::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(p, b)| Mutation::Insert(p, b)),
        1 => any::<usize>().prop_map(Mutation::Truncate),
    ]
}

fn apply(src: &str, m: &Mutation) -> String {
    let lines: Vec<&str> = src.lines().collect();
    let floor = |p: usize| {
        let mut p = p % (src.len() + 1);
        while !src.is_char_boundary(p) {
            p -= 1;
        }
        p
    };
    match m {
        Mutation::Number(k, v) => {
            let nums = numbers(src);
            if nums.is_empty() {
                return src.to_string();
            }
            let (a, b) = nums[k % nums.len()];
            format!("{}{v}{}", &src[..a], &src[b..])
        }
        // A chain of mutations can have truncated the text to nothing.
        Mutation::DeleteLine(_) | Mutation::DuplicateLine(_) if lines.is_empty() => String::new(),
        Mutation::DeleteLine(k) => {
            let k = k % lines.len();
            lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != k)
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join("\n")
        }
        Mutation::DuplicateLine(k) => {
            let k = k % lines.len();
            let mut v = lines.clone();
            v.insert(k, lines[k]);
            v.join("\n")
        }
        Mutation::Insert(p, bytes) => {
            let p = floor(*p);
            format!("{}{}{}", &src[..p], String::from_utf8_lossy(bytes), &src[p..])
        }
        Mutation::Truncate(p) => src[..floor(*p)].to_string(),
    }
}

/// Is the scenario inside the documented limits? (An independent restatement
/// of the ranges, not a call to the validator.)
fn within_limits(s: &Scenario) -> bool {
    let fin = |v: f64| v.is_finite() && v.abs() <= 1e4;
    let steps = (s.time_limit / s.dt).ceil();
    s.dt > 0.0
        && s.dt <= 10.0
        && s.time_limit > 0.0
        && s.time_limit <= 86_400.0
        && steps <= limits::MAX_STEPS as f64
        && s.tolerance > 0.0
        && s.tolerance <= 100.0
        && fin(s.start.x)
        && fin(s.start.y)
        && s.start.heading_deg.abs() <= 360.0
        && s.target.iter().all(|v| fin(*v))
        && s.obstacles
            .iter()
            .all(|o| o.vertices.len() >= 3 && o.vertices.iter().flatten().all(|v| fin(*v)))
        && s.moving.iter().all(|m| {
            m.vertices.len() >= 3
                && !m.waypoints.is_empty()
                && m.waypoints.iter().flatten().all(|v| fin(*v))
                && (0.0..=100.0).contains(&m.speed)
        })
        && (1..=64).contains(&s.sonar.rays_per_sonar)
        && s.sonar.max_range > 0.0
        && s.sonar.max_range <= 100.0
        && s.sonar.min_range >= 0.0
        && s.sonar.min_range < s.sonar.max_range
        && (0.0..=1.0).contains(&s.sonar.dropout)
        && s.navigator.switch_off >= s.navigator.switch_on
}

/// The loader's verdict on `src`, checked.
fn check(src: &str) -> Result<(), TestCaseError> {
    let lines = src.split('\n').count();
    match Scenario::from_str_at(src, Path::new("f.toml")) {
        Ok(s) => {
            prop_assert!(within_limits(&s), "accepted out of limits: {s:?}");
            let mut sim = Sim::with_controllers(s, Controllers::default_pair().unwrap());
            for _ in 0..5 {
                match sim.step() {
                    Some(r) => prop_assert!(
                        r.pose.x.is_finite() && r.pose.y.is_finite() && r.d_ro.is_finite(),
                        "{r:?}"
                    ),
                    None => break,
                }
            }
        }
        Err(e) => {
            let (line, col) = e.location().expect("a loader error on text is located");
            prop_assert!(line >= 1 && line <= lines, "line {line} of {lines}: {e}");
            prop_assert!(col >= 1, "{e}");
            let text_line = src.split('\n').nth(line - 1).unwrap_or("");
            prop_assert!(col <= text_line.chars().count() + 1, "col {col} past `{text_line}`: {e}");
            prop_assert!(e.to_string().starts_with(&format!("f.toml:{line}:{col}: ")), "{e}");
            // A bad number is located at that number's literal.
            if let ScenarioError::Invalid {
                violation: Violation::NotFinite { value } | Violation::OutOfRange { value, .. },
                ..
            } = e
            {
                let rest: String = text_line.chars().skip(col - 1).collect();
                let lit: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || "+-._".contains(*c))
                    .collect();
                let parsed: f64 = lit.replace('_', "").parse().unwrap_or(f64::NAN);
                prop_assert!(
                    parsed == value || (parsed.is_nan() && value.is_nan()),
                    "located at `{lit}` for value {value}: {src}"
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_paper_scenarios(which in 0usize..3, ms in proptest::collection::vec(mutation(), 1..4)) {
        let mut src = sources()[which].clone();
        for m in &ms {
            src = apply(&src, m);
        }
        check(&src)?;
    }

    #[test]
    fn random_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..256)) {
        check(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn generated_scenarios(
        nums in proptest::collection::vec(prop_oneof![
            3 => -10.0f64..10.0,
            1 => proptest::sample::select(&[0.0, -1.0, 1e9, f64::NAN, f64::INFINITY, 1e-300][..]),
        ], 8),
        polys in proptest::collection::vec(
            proptest::collection::vec((-5i32..5, -5i32..5), 0..7), 0..4),
        rays in 0usize..100,
    ) {
        let f = |x: f64| if x.is_nan() { "nan".to_string() } else if x.is_infinite() { "inf".to_string() } else { format!("{x:?}") };
        let mut src = format!(
            "dt = {}\ntime_limit = {}\ntolerance = {}\nstart = {{ x = {}, y = {}, heading_deg = {} }}\ntarget = [{}, {}]\n",
            f(nums[0].abs()), f(nums[1].abs() * 10.0), f(nums[2].abs()), f(nums[3]), f(nums[4]), f(nums[5]), f(nums[6]), f(nums[7]),
        );
        for p in &polys {
            let vs: Vec<String> = p.iter().map(|(x, y)| format!("[{}, {}]", x + 10, y)).collect();
            src.push_str(&format!("[[obstacles]]\nvertices = [{}]\n", vs.join(", ")));
        }
        src.push_str(&format!("[sonar]\nrays_per_sonar = {rays}\n"));
        check(&src)?;
    }
}

#[test]
fn number_scanner_finds_the_literals() {
    // Independent check of the mutator's scanner on a known line.
    let src = "a = 1.5 # 9\nb = [-2, 3e4]\nname = \"x 7\"\n";
    let found: Vec<&str> = numbers(src).iter().map(|&(a, b)| &src[a..b]).collect();
    assert_eq!(found, ["1.5", "-2", "3e4"]);
}

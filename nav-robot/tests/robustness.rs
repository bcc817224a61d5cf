//! Robustness over seeds, sweep determinism, and the type-1 baseline specs.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nav_robot::controllers::workspace_specs_dir;
use nav_robot::navigator::{NavigatorFactory, NavigatorOptions, find};
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sweep::{Outcome, run_all, summarise, summary_table};

/// The default navigator (`fuzzy-it2`, compiled-in controllers).
fn fuzzy_it2() -> Box<dyn NavigatorFactory> {
    (find("fuzzy-it2").unwrap().prepare)(&NavigatorOptions::default()).unwrap()
}

fn paper() -> Vec<Scenario> {
    paper_scenarios().iter().map(|p| Scenario::from_file(p).unwrap()).collect()
}

/// Seeds 1–20 × the three paper scenarios, in parallel (rayon): all 60
/// reach the target and none collides. A regression in either number fails.
#[test]
fn seeds_1_to_20_succeed_without_collisions() {
    let seeds: Vec<u64> = (1..=20).collect();
    let results = run_all(&paper(), &seeds, fuzzy_it2().as_ref());
    assert_eq!(results.len(), 60);
    let ok = results.iter().filter(|(_, m)| m.reached).count();
    let crashed: Vec<(String, u64)> = results
        .iter()
        .filter(|(_, m)| Outcome::of(m) == Outcome::Collision)
        .map(|(s, m)| (m.scenario.clone(), *s))
        .collect();
    assert!(crashed.is_empty(), "collisions: {crashed:?}");
    assert!(
        ok >= 60,
        "only {ok} of 60 reached the target\n{}",
        summary_table(&summarise(&results))
    );
    // paper-2, the U-trap, succeeds with every seed.
    assert!(results.iter().filter(|(_, m)| m.scenario == "paper-2").all(|(_, m)| m.reached));
}

#[test]
fn sweep_output_is_deterministic() {
    let seeds: Vec<u64> = (1..=6).collect();
    let a = summary_table(&summarise(&run_all(&paper(), &seeds, fuzzy_it2().as_ref())));
    let b = summary_table(&summarise(&run_all(&paper(), &seeds, fuzzy_it2().as_ref())));
    assert_eq!(a, b);
    // Rows in scenario order, whatever thread finished first.
    let names: Vec<&str> = a.lines().skip(1).filter_map(|l| l.split_whitespace().next()).collect();
    assert_eq!(names, ["paper-1", "paper-2", "paper-2b"]);
}

#[test]
fn sweep_cli_is_deterministic_and_json() {
    let exe = env!("CARGO_BIN_EXE_nav-robot");
    let run = || {
        std::process::Command::new(exe)
            .args(["sweep", "--seeds", "1..4", "--json"])
            .arg(&paper_scenarios()[1])
            .output()
            .unwrap()
    };
    let (a, b) = (run(), run());
    assert_eq!(a.stdout, b.stdout);
    assert_eq!(a.status.code(), Some(0), "{}", String::from_utf8_lossy(&a.stderr));
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(v[0]["scenario"], "paper-2");
    assert_eq!(v[0]["runs"], 4);
    assert_eq!(v[0]["success_rate"], 1.0);
    let bad = std::process::Command::new(exe).args(["sweep", "--seeds", "9..2"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn type1_variant_has_lower_equal_upper_and_the_same_rules() {
    let dir = workspace_specs_dir();
    for f in ["flc_rt.fzl", "flc_ro.fzl"] {
        let t1 = fuzzy_dsl::Spec::from_file(dir.join("variants/type1").join(f)).unwrap();
        let it2 = fuzzy_dsl::Spec::from_file(dir.join(f)).unwrap();
        let (m1, m2) = (t1.model(), it2.model());
        let vars1 = m1.inputs.iter().chain(m1.outputs.iter());
        let vars2 = m2.inputs.iter().chain(m2.outputs.iter());
        let mut n = 0;
        for (v1, v2) in vars1.zip(vars2) {
            assert_eq!(v1.name, v2.name);
            assert_eq!(v1.terms.len(), v2.terms.len());
            for (a, b) in v1.terms.iter().zip(&v2.terms) {
                assert!(a.set.is_type1(), "{f}: {}.{} is not type-1", v1.name, a.name);
                assert!(!b.set.is_type1(), "{f}: the paper's {}.{} should be IT2", v2.name, b.name);
                n += 1;
            }
        }
        assert!(n >= 14, "{f}: only {n} terms checked"); // 15 in FLC-RT, 14 in FLC-RO
        // Same rule tables: same rule count and the same table text.
        assert_eq!(m1.rules.len(), m2.rules.len(), "{f}");
        let rules = |p: std::path::PathBuf| {
            let s = std::fs::read_to_string(p).unwrap();
            let i = s.find("rules (").unwrap();
            s[i..].to_string()
        };
        assert_eq!(rules(dir.join("variants/type1").join(f)), rules(dir.join(f)), "{f}");
    }
}

//! The MATLAB/FuzzyLite tipper (`specs/examples/tipper_t1.fzl`) against the
//! `fuzzylite` 6.0 binary, an implementation nobody here wrote: the same
//! engine written as FLL is evaluated by `fuzzylite -of fld` on a grid of
//! inputs, and the interpreter must agree to 1e-6.
//!
//! Beyond the spec itself, variants built from one template exercise the
//! other constructs FuzzyLite shares with `.fzl`: the s-norms
//! (`AlgebraicSum`, `BoundedSum`), `AlgebraicProduct`, hedges and `not`,
//! parentheses, and the type-1 defuzzifiers (`Bisector`, `MeanOfMaximum`,
//! `SmallestOfMaximum`, `LargestOfMaximum`), all with FuzzyLite's midpoint
//! sampling (`sampling = midpoint`, the same resolution).
//!
//! FuzzyLite does not fire a rule whose activation degree is within its
//! `macheps` (1e-6) of 0: `activation_threshold = 1e-6` says the same in
//! `.fzl` (without it, at service = 1.25 the `excellent` rule would fire at
//! 4e-8 and move the centroid by 1.5e-6).
//!
//! The test is skipped, with a message, only if `fuzzylite` is not installed
//! (CI installs the Debian package).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use fuzzy_dsl::Spec;

const TOL: f64 = 1e-6;

/// One engine in both languages.
struct Variant {
    name: &'static str,
    /// `.fzl` settings: `and`, `or`, `defuzzifier`.
    fzl: [&'static str; 3],
    /// FLL: conjunction (also the implication: `.fzl` has one t-norm for
    /// both), disjunction, defuzzifier.
    fll: [&'static str; 3],
    /// The rules, in the syntax both languages share.
    rules: [&'static str; 3],
}

const TIPPER_RULES: [&str; 3] = [
    "if service is poor or food is rancid then tip is cheap",
    "if service is good then tip is average",
    "if service is excellent or food is delicious then tip is generous",
];

const HEDGED_RULES: [&str; 3] = [
    "if service is very poor or food is not delicious then tip is cheap",
    "if service is somewhat good and (food is seldom rancid or food is extremely delicious) then tip is average",
    "if service is not not excellent or (service is good and food is very delicious) then tip is generous",
];

const VARIANTS: [Variant; 7] = [
    Variant {
        name: "centroid",
        fzl: ["min", "max", "centroid"],
        fll: ["Minimum", "Maximum", "Centroid"],
        rules: TIPPER_RULES,
    },
    Variant {
        name: "bisector",
        fzl: ["min", "max", "bisector"],
        fll: ["Minimum", "Maximum", "Bisector"],
        rules: TIPPER_RULES,
    },
    Variant {
        name: "mean_of_maximum",
        fzl: ["min", "max", "mean_of_maximum"],
        fll: ["Minimum", "Maximum", "MeanOfMaximum"],
        rules: TIPPER_RULES,
    },
    Variant {
        name: "smallest_of_maximum",
        fzl: ["min", "probabilistic", "smallest_of_maximum"],
        fll: ["Minimum", "AlgebraicSum", "SmallestOfMaximum"],
        rules: TIPPER_RULES,
    },
    Variant {
        name: "largest_of_maximum",
        fzl: ["min", "bounded", "largest_of_maximum"],
        fll: ["Minimum", "BoundedSum", "LargestOfMaximum"],
        rules: TIPPER_RULES,
    },
    Variant {
        name: "hedges_probabilistic",
        fzl: ["product", "probabilistic", "centroid"],
        fll: ["AlgebraicProduct", "AlgebraicSum", "Centroid"],
        rules: HEDGED_RULES,
    },
    Variant {
        name: "hedges_bounded_bisector",
        fzl: ["min", "bounded", "bisector"],
        fll: ["Minimum", "BoundedSum", "Bisector"],
        rules: HEDGED_RULES,
    },
];

const RESOLUTION: usize = 200;

fn fzl(v: &Variant) -> String {
    let [and, or, defuzzifier] = v.fzl;
    let rules: String = v.rules.iter().map(|r| format!("        {r};\n")).collect();
    format!(
        "controller tipper {{
    and = {and};
    or = {or};
    activation_threshold = 1e-6;
    type_reduction = centroid;
    defuzzifier = {defuzzifier};
    sampling = midpoint;
    resolution = {RESOLUTION};
    coverage = allow;
    input service [0, 10] {{ poor = gauss(0, 1.5); good = gauss(5, 1.5); excellent = gauss(10, 1.5); }}
    input food [0, 10] {{ rancid = trap(0, 0, 1, 3); delicious = trap(7, 9, 10, 10); }}
    output tip [0, 30] {{ cheap = tri(0, 5, 10); average = tri(10, 15, 20); generous = tri(20, 25, 30); }}
    rules {{
{rules}    }}
}}
"
    )
}

fn fll(v: &Variant) -> String {
    let [conjunction, disjunction, defuzzifier] = v.fll;
    let rules: String = v.rules.iter().map(|r| format!("  rule: {r}\n")).collect();
    format!(
        "Engine: tipper
InputVariable: service
  enabled: true
  range: 0.000 10.000
  lock-range: false
  term: poor Gaussian 0.000 1.500
  term: good Gaussian 5.000 1.500
  term: excellent Gaussian 10.000 1.500
InputVariable: food
  enabled: true
  range: 0.000 10.000
  lock-range: false
  term: rancid Trapezoid 0.000 0.000 1.000 3.000
  term: delicious Trapezoid 7.000 9.000 10.000 10.000
OutputVariable: tip
  enabled: true
  range: 0.000 30.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: {defuzzifier} {RESOLUTION}
  default: nan
  lock-previous: false
  term: cheap Triangle 0.000 5.000 10.000
  term: average Triangle 10.000 15.000 20.000
  term: generous Triangle 20.000 25.000 30.000
RuleBlock: rules
  enabled: true
  conjunction: {conjunction}
  disjunction: {disjunction}
  implication: {conjunction}
  activation: General
{rules}"
    )
}

/// The grid: both inputs from 0 to 10 in steps of 0.25, plus points inside
/// the food gap and near the trapezoids' corners.
fn grid() -> Vec<(f64, f64)> {
    let mut axis: Vec<f64> = (0..=40).map(|k| f64::from(k) * 0.25).collect();
    axis.extend([0.1, 2.9, 3.1, 4.2, 6.9, 7.1, 8.95, 9.05]);
    let mut out = Vec::new();
    for &s in &axis {
        for &f in &axis {
            out.push((s, f));
        }
    }
    out
}

/// A fresh scratch directory for this test's files.
fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fzl-tipper-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `fuzzylite`'s outputs on `points`, or `None` if the binary is absent.
fn fuzzylite(dir: &Path, fll: &str, points: &[(f64, f64)]) -> Option<Vec<f64>> {
    let engine = dir.join("tipper.fll");
    let data = dir.join("inputs.fld");
    std::fs::write(&engine, fll).unwrap();
    let mut fld = String::from("service food\n");
    for (s, f) in points {
        fld.push_str(&format!("{s:?} {f:?}\n"));
    }
    std::fs::write(&data, fld).unwrap();
    let run = Command::new("fuzzylite")
        .arg("-i")
        .arg(&engine)
        .args(["-of", "fld", "-decimals", "12", "-d"])
        .arg(&data)
        .output();
    let out = match run {
        Ok(out) => out,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        Err(e) => panic!("cannot run fuzzylite: {e}"),
    };
    assert!(out.status.success(), "fuzzylite failed: {}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| l.chars().next().is_some_and(|c| c.is_ascii_digit()))
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), points.len(), "fuzzylite output:\n{text}");
    for (row, (s, f)) in rows.iter().zip(points) {
        assert!((row[0] - s).abs() < 1e-9 && (row[1] - f).abs() < 1e-9, "row {row:?}");
    }
    Some(rows.iter().map(|r| r[2]).collect())
}

#[test]
fn tipper_matches_fuzzylite() {
    let points = grid();
    let mut skipped = false;
    for v in &VARIANTS {
        let dir = scratch_dir(v.name);
        let Some(expected) = fuzzylite(&dir, &fll(v), &points) else {
            skipped = true;
            break;
        };
        let spec = Spec::from_source(&format!("{}.fzl", v.name), &fzl(v))
            .unwrap_or_else(|e| panic!("{e}"));
        let mut worst = 0.0f64;
        for (&(s, f), &want) in points.iter().zip(&expected) {
            let got = spec.eval(&[s, f]).unwrap()[0];
            assert!(
                (got - want).abs() <= TOL,
                "{}: service = {s}, food = {f}: fzl {got}, fuzzylite {want}",
                v.name
            );
            worst = worst.max((got - want).abs());
        }
        eprintln!("{}: {} points, largest difference {worst:e}", v.name, points.len());
        std::fs::remove_dir_all(&dir).ok();
    }
    if skipped {
        eprintln!("SKIPPED: the `fuzzylite` binary is not installed (apt-get install fuzzylite)");
    }
}

#[test]
fn the_example_spec_is_the_centroid_variant() {
    // `specs/examples/tipper_t1.fzl` and the template's centroid variant
    // are the same controller: same outputs on the grid, bit for bit.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../specs/examples/tipper_t1.fzl");
    let file = Spec::from_file(path).unwrap_or_else(|e| panic!("{e}"));
    let template = Spec::from_source("t.fzl", &fzl(&VARIANTS[0])).unwrap();
    for (s, f) in grid() {
        let (a, b) = (file.eval(&[s, f]).unwrap()[0], template.eval(&[s, f]).unwrap()[0]);
        assert_eq!(a.to_bits(), b.to_bits(), "service = {s}, food = {f}");
    }
}

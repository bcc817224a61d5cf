//! `fzl import`: a FuzzyLite engine imported and checked against the
//! hand-converted spec and FuzzyLite's binary; located errors for what the
//! language cannot express; no panic on mangled FLL.
#![allow(clippy::unwrap_used)]

use std::process::Command;

use fuzzy_dsl::Spec;
use fuzzy_dsl::interop::fll_import::import;
use proptest::prelude::*;

const DIMMER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/specs/dimmer.fll");

#[test]
fn dimmer_imports_as_the_hand_converted_spec_and_as_fuzzylite_computes() {
    let fll = std::fs::read_to_string(DIMMER).unwrap();
    let imported = import(&fll).unwrap();
    let spec = Spec::from_source("imported.fzl", &imported.fzl).unwrap();
    let hand_path = DIMMER.replace(".fll", ".fzl");
    let hand = Spec::from_file(&hand_path).unwrap();
    let xs: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
    for &x in &xs {
        let (a, b) = (spec.eval(&[x]).unwrap()[0], hand.eval(&[x]).unwrap()[0]);
        assert_eq!(a.to_bits(), b.to_bits(), "ambient {x}");
    }
    assert!(imported.warnings.iter().any(|w| w.contains("`default: nan`")));

    let Some(theirs) = fuzzylite(std::path::Path::new(DIMMER), "ambient", &xs) else { return };
    for (&x, &y) in xs.iter().zip(&theirs) {
        let ours = spec.eval(&[x]).unwrap()[0];
        assert!((ours - y).abs() < 1e-6, "ambient {x}: {ours} vs FuzzyLite {y}");
    }
}

const FUZZYLITE: &str = "/usr/bin/fuzzylite";

/// A scratch directory of this test process.
fn scratch() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("fzl-import-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// FuzzyLite's first output for the engine in `fll` at each of `xs` of
/// its one input `input`; `None` (saying so on stderr) without its binary.
fn fuzzylite(fll: &std::path::Path, input: &str, xs: &[f64]) -> Option<Vec<f64>> {
    if !std::path::Path::new(FUZZYLITE).exists() {
        eprintln!(
            "SKIPPED the FuzzyLite comparison: {FUZZYLITE} not found (`apt-get install -y fuzzylite`)"
        );
        return None;
    }
    let fld = scratch().join(format!("{input}.fld"));
    let data: Vec<String> =
        std::iter::once(input.to_string()).chain(xs.iter().map(f64::to_string)).collect();
    std::fs::write(&fld, data.join("\n") + "\n").unwrap();
    let out = Command::new(FUZZYLITE)
        .args(["-i", fll.to_str().unwrap(), "-of", "fld", "-d", fld.to_str().unwrap()])
        .args(["-decimals", "12"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let theirs: Vec<f64> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(theirs.len(), xs.len());
    Some(theirs)
}

/// A rising and a falling `Binary` edge with FuzzyLite's `inf` / `-inf`
/// direction, as FuzzyLite's own FLL exporter writes them.
const BINARY_INF: &str = "Engine: edges
InputVariable: x
  enabled: true
  range: 0 10
  lock-range: false
  term: high Binary 4 inf
  term: low Binary 6 -inf 0.5
  term: mid Triangle 2 5 8
OutputVariable: y
  enabled: true
  range: 0 1
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0.5
  lock-previous: false
  term: L Triangle 0 0 0.5
  term: M Triangle 0.2 0.5 0.8
  term: H Triangle 0.5 1 1
RuleBlock: rb
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is high and x is not low then y is H
  rule: if x is low then y is L
  rule: if x is mid then y is M with 0.5
";

/// `Binary 4 inf` and `Binary 6 -inf` import (as `binary(4, 5)` and
/// `binary(6, 5)`, `ShapeSpec::sides`), and the imported spec computes
/// what FuzzyLite computes from the original FLL on a grid through both
/// edges.
#[test]
fn binary_terms_with_infinite_directions_import_as_fuzzylite_computes() {
    let dir = scratch();
    let original = dir.join("edges.fll");
    std::fs::write(&original, BINARY_INF).unwrap();
    let imported = import(BINARY_INF).unwrap();
    for term in ["high = binary(4, 5);", "low = binary(6, 5) height 0.5;"] {
        assert!(imported.fzl.contains(term), "`{term}` not in\n{}", imported.fzl);
    }
    let spec = Spec::from_source("imported.fzl", &imported.fzl).unwrap();
    // Every 0.05 (4 and 6 among them), and 10⁻³ either side of both edges
    // (FuzzyLite's tolerance is 10⁻⁶).
    let mut xs: Vec<f64> = (0..=200).map(|k| k as f64 / 20.0).collect();
    xs.extend([3.999, 4.001, 5.999, 6.001]);
    let ours: Vec<f64> = xs.iter().map(|&x| spec.eval(&[x]).unwrap()[0]).collect();
    // The edges matter: the output jumps across each.
    let at = |x: f64| ours[xs.iter().position(|&v| v == x).unwrap()];
    assert!((at(4.001) - at(3.999)).abs() > 0.05, "{} {}", at(3.999), at(4.001));
    assert!((at(6.001) - at(5.999)).abs() > 0.05, "{} {}", at(5.999), at(6.001));
    // FuzzyLite's own export of the engine writes the infinities as it
    // reads them, and imports the same.
    if std::path::Path::new(FUZZYLITE).exists() {
        let exported = dir.join("edges_fuzzylite.fll");
        let out = Command::new(FUZZYLITE)
            .args(["-i", original.to_str().unwrap(), "-o", exported.to_str().unwrap()])
            .args(["-of", "fll"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = std::fs::read_to_string(&exported).unwrap();
        for term in ["term: high Binary 4.000 inf\n", "term: low Binary 6.000 -inf 0.500\n"] {
            assert!(text.contains(term), "`{term}` not in\n{text}");
        }
        let again = Spec::from_source("imported.fzl", &import(&text).unwrap().fzl).unwrap();
        for (&x, &y) in xs.iter().zip(&ours) {
            assert_eq!(again.eval(&[x]).unwrap()[0].to_bits(), y.to_bits(), "x = {x}");
        }
    }
    let Some(theirs) = fuzzylite(&original, "x", &xs) else { return };
    let diff = ours.iter().zip(&theirs).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    eprintln!("Binary ±inf: max |fzl - fuzzylite| over {} inputs: {diff:e}", xs.len());
    assert!(diff < 1e-6, "fzl and FuzzyLite differ by {diff}");
}

const BASE: &str = "Engine: e
InputVariable: x
  enabled: true
  range: 0 1
  term: A Trapezoid 0 0 0.2 1
  term: B Trapezoid 0 0.8 1 1
OutputVariable: y
  enabled: true
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0.5
  lock-previous: false
  term: L Triangle 0 0 1
  term: H Triangle 0 1 1 0.5
RuleBlock: rules
  conjunction: AlgebraicProduct
  implication: AlgebraicProduct
  activation: General
  rule: if x is A then y is L
  rule: if x is B then y is H with 0.5
";

#[test]
fn the_supported_subset_maps_term_by_term() {
    let fzl = import(BASE).unwrap().fzl;
    for needle in [
        "controller e {",
        "and = product;",
        "type_reduction = centroid;",
        "resolution = 100;",
        "sampling = midpoint;",
        "activation_threshold = 0.000001;",
        "output y [0, 1] default 0.5 {",
        "H = tri(0, 1, 1) height 0.5;",
        "if x is B then y is H weight 0.5;",
    ] {
        assert!(fzl.contains(needle), "`{needle}` not in\n{fzl}");
    }
}

#[test]
fn or_not_hedges_parentheses_settings_and_shapes_map() {
    let fll = BASE
        .replace("  implication: AlgebraicProduct\n", "  disjunction: AlgebraicSum\n  implication: AlgebraicProduct\n")
        .replace("activation: General", "activation: Threshold >= 0.25")
        .replace("Centroid 100", "Bisector 50")
        .replace(
            "term: L Triangle 0 0 1",
            "term: L Bell 0 0.2 2 0.9\n  term: M SigmoidDifference 0.2 10 10 0.8\n  term: D Discrete 0 1 0.5 0.25 1 0",
        )
        .replace(
            "rule: if x is A then y is L\n",
            "rule: if (x is very A or x is not somewhat B) and x is extremely seldom A then y is M\n",
        );
    let fzl = import(&fll).unwrap().fzl;
    for needle in [
        "or = probabilistic;",
        "resolution = 50;",
        "sampling = midpoint;",
        "defuzzifier = bisector;",
        "activation_threshold = 0.25;",
        "L = bell(0, 0.2, 2) height 0.9;",
        "M = sigmoid_difference(0.2, 10, 10, 0.8);",
        "D = discrete((0, 1), (0.5, 0.25), (1, 0));",
        "if (x is very A or x is not somewhat B) and x is extremely seldom A then y is M;",
    ] {
        assert!(fzl.contains(needle), "`{needle}` not in\n{fzl}");
    }
}

#[test]
fn unsupported_constructs_are_located_errors() {
    let cases = [
        (
            "term: L Triangle 0 0 1",
            "term: L Constant 0.3",
            "14:11: FLL term kind `Constant` is not supported",
        ),
        ("if x is A then", "if x is any A then", "20:17: the hedge `any` is not supported"),
        ("then y is L\n", "then y is very L\n", "20:29: `very` in a consequent is not supported"),
        ("if x is A then", "if (x is A then", "20:20: expected `)`, found `then`"),
        (
            "Centroid 100",
            "WeightedAverage",
            "11:16: defuzzifier `WeightedAverage` (Centroid, Bisector",
        ),
        (
            "lock-previous: false",
            "lock-previous: true",
            "13:3: `lock-previous: true` (a stateful output) is not supported",
        ),
        (
            "implication: AlgebraicProduct",
            "implication: Minimum",
            "18:3: a conjunction different from the implication",
        ),
        (
            "activation: General",
            "activation: Highest 2",
            "19:15: activation `Highest` (only General and Threshold >=) is not supported",
        ),
        (
            "aggregation: Maximum",
            "aggregation: AlgebraicSum",
            "10:16: aggregation `AlgebraicSum` (only Maximum) is not supported",
        ),
        (
            "range: 0 1\n  term: A",
            "range: 0 one\n  term: A",
            "4:12: expected a finite number, found `one`",
        ),
    ];
    for (from, to, msg) in cases {
        assert!(BASE.contains(from), "{from}");
        let err = import(&BASE.replacen(from, to, 1)).unwrap_err().to_string();
        assert!(err.starts_with(msg), "{to}: {err}");
    }
    // Through the command: exit 1, the file name in front.
    let dir = std::env::temp_dir().join(format!("fzl-import-err-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bell.fll");
    std::fs::write(&file, BASE.replace("term: L Triangle 0 0 1", "term: L Constant 0.2")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fzl"))
        .args(["import", file.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bell.fll:14:11: FLL term kind `Constant` is not supported"), "{err}");
}

#[test]
fn a_gap_in_the_terms_is_reported_on_the_converted_spec() {
    let gap = BASE
        .replace("term: B Trapezoid 0 0.8 1 1", "term: B Trapezoid 0.5 0.8 1 1")
        .replace("term: A Trapezoid 0 0 0.2 1", "term: A Trapezoid 0 0 0.2 0.4");
    // A warning (FuzzyLite takes the default there; so does the spec).
    let warnings = import(&gap).unwrap().warnings;
    assert!(
        warnings.iter().any(|w| w.starts_with("imported.fzl:") && w.contains("not covered")),
        "{warnings:?}"
    );
    // An error the validator finds is an error of the import.
    let twice = BASE.replace("then y is L\n", "then y is L and y is H\n");
    let err = import(&twice).unwrap_err().to_string();
    assert!(
        err.contains("the converted spec is invalid") && err.contains("appears twice"),
        "{err}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Never a panic on mangled FLL: a slice cut out, random text put in.
    #[test]
    fn import_survives_mangled_fll(at in 0usize..2_000, cut in 0usize..30, insert in "[ a-zA-Z0-9:.#\\n-]{0,10}") {
        let at = at % (BASE.len() + 1);
        let end = (at + cut).min(BASE.len());
        let mangled = format!("{}{insert}{}", &BASE[..at], &BASE[end..]);
        let _ = import(&mangled);
    }
}

/// `import(export(spec))` evaluates as `spec` bit for bit when the spec
/// samples as FuzzyLite does (`sampling = midpoint`): every construct of the
/// tipper's variants (`or`, `not`, hedges, parentheses, s-norms,
/// defuzzifiers, thresholds) and `discrete` terms map both ways.
#[test]
fn import_of_export_is_exact_with_midpoint_sampling() {
    use fuzzy_dsl::interop::{ExportOptions, fll};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs/examples/tipper_t1.fzl");
    let base = std::fs::read_to_string(path).unwrap();
    let rule = "if service is good then tip is average;";
    assert!(base.contains(rule) && base.contains("or = max;"), "the tipper changed");
    // The third variant has `discrete` terms (with a height on the output).
    let discrete: &[(&str, &str)] = &[
        ("rancid = trap(0, 0, 1, 3);", "rancid = discrete((1, 1), (2, 0.4), (3, 0));"),
        ("average = tri(10, 15, 20);", "average = discrete((10, 0), (15, 1), (20, 0)) height 0.7;"),
    ];
    let variants = [
        (
            "bounded",
            "bisector",
            "0.2",
            "if (service is extremely good or food is seldom delicious) and service is not very poor then tip is average;",
            &[][..],
        ),
        (
            "probabilistic",
            "largest_of_maximum",
            "1e-6",
            "if service is somewhat good then tip is average weight 0.5;",
            &[][..],
        ),
        (
            "max",
            "centroid",
            "1e-6",
            "if service is good or food is rancid then tip is average;",
            discrete,
        ),
    ];
    for (or, defuzzifier, threshold, rule_text, terms) in variants {
        let mut base = base.clone();
        for (old, new) in terms {
            assert!(base.contains(old), "the tipper changed: `{old}`");
            base = base.replace(old, new);
        }
        let text = base
            .replace("or = max;", &format!("or = {or};"))
            .replace("defuzzifier = centroid;", &format!("defuzzifier = {defuzzifier};"))
            .replace(
                "activation_threshold = 1e-6;",
                &format!("activation_threshold = {threshold};"),
            )
            .replace(rule, rule_text);
        let spec = Spec::from_source("tipper.fzl", &text).unwrap();
        let exported = fll::export(spec.model(), ExportOptions::default()).unwrap();
        let imported = import(&exported.text).unwrap();
        let back = Spec::from_source("imported.fzl", &imported.fzl).unwrap();
        // Every setting but `coverage` (FLL has no such check) comes back.
        let mut settings = spec.model().settings;
        settings.coverage = back.model().settings.coverage;
        assert_eq!(back.model().settings, settings, "{}", imported.fzl);
        assert!(imported.fzl.contains(rule_text), "{}", imported.fzl);
        for (_, new) in terms {
            assert!(imported.fzl.contains(new), "`{new}` not in\n{}", imported.fzl);
        }
        for i in 0..=40 {
            for j in 0..=40 {
                let x = [i as f64 / 4.0, j as f64 / 4.0];
                let (a, b) = (spec.eval(&x).unwrap(), back.eval(&x).unwrap());
                assert_eq!(a[0].to_bits(), b[0].to_bits(), "{x:?}: {} vs {}", a[0], b[0]);
            }
        }
    }
}

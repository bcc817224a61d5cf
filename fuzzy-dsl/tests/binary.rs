//! `binary(start, direction)` (FuzzyLite 6's `Binary`): values computed by
//! hand from its definition (`h` for `x ≥ start` when `direction > start`,
//! for `x ≤ start` when `direction < start`, else 0), its parameter checks,
//! the `LMF ≤ UMF` check across its jump, its coverage, and its FLL and FCL
//! export. `fuzzy-dsl/fzl/tests/export_fuzzylite.rs` compares it with the
//! `fuzzylite` binary; `tests/differential.rs` compares generated code with
//! the interpreter on `docs/shapes/shapes.fzl`, which has a `binary` term.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::{Interval, Mf};
use fuzzy_dsl::interop::{ExportOptions, fcl, fll};
use fuzzy_dsl::validate::check;

/// `(x, μ(x))` pairs of one MF, exactly.
#[track_caller]
fn values(m: Mf, pairs: &[(f64, f64)]) {
    for &(x, want) in pairs {
        assert_eq!(m.eval(x), want, "{m:?} at {x}");
        assert_eq!(m.eval_as(x as f32), want as f32, "{m:?} at {x} in f32");
    }
    assert_eq!(m.eval(f64::NAN), 0.0, "{m:?} at NaN");
}

#[test]
fn rising_and_falling_edges() {
    let up = Mf::Binary { start: 0.5, direction: 1.0, h: 1.0 };
    values(up, &[(-1e300, 0.0), (0.0, 0.0), (0.4999, 0.0), (0.5, 1.0), (0.7, 1.0), (1e300, 1.0)]);
    assert_eq!(up.eval(f64::INFINITY), 1.0);
    assert_eq!(up.eval(f64::NEG_INFINITY), 0.0);
    // Only the side of `start` matters, not how far `direction` is.
    let far = Mf::Binary { start: 0.5, direction: 1e9, h: 1.0 };
    values(far, &[(0.4999, 0.0), (0.5, 1.0), (3.0, 1.0)]);
    let down = Mf::Binary { start: 0.5, direction: -3.0, h: 0.8 };
    values(down, &[(-7.0, 0.8), (0.5, 0.8), (0.5001, 0.0), (2.0, 0.0)]);
    assert_eq!(down.support(), Some((f64::NEG_INFINITY, 0.5)));
    assert_eq!(up.support(), Some((0.5, f64::INFINITY)));
    assert_eq!(up.breakpoints(), ([0.5, 0.0, 0.0, 0.0], 1));
    // Built by hand with `direction == start` (validation refuses it), it
    // is 0 everywhere, as in FuzzyLite (whose direction is then NaN).
    values(
        Mf::Binary { start: 0.5, direction: 0.5, h: 1.0 },
        &[(0.0, 0.0), (0.5, 0.0), (1.0, 0.0)],
    );
}

fn spec(terms: &str) -> String {
    format!(
        "controller c {{ input x [0, 4] {{ {terms} }} output y [0, 1] {{ L = tri(0, 0, 1); H = tri(0, 1, 1); }}
         rules {{ if x is A then y is H; if x is not A then y is L; }} }}"
    )
}

fn first_error(terms: &str) -> String {
    let diags = check("c.fzl", &spec(terms)).unwrap_err();
    diags.items.first().unwrap().message.clone()
}

#[test]
fn the_keyword_builds_it() {
    let model =
        check("c.fzl", &spec("A = binary(1, 4) lower binary(2, 3) height 0.5;")).unwrap().model;
    let set = model.inputs[0].terms[0].set;
    assert_eq!(set.upper, Mf::Binary { start: 1.0, direction: 4.0, h: 1.0 });
    assert_eq!(set.lower, Mf::Binary { start: 2.0, direction: 3.0, h: 0.5 });
    // `direction` names a side only: outside the universe is fine.
    let model = check("c.fzl", &spec("A = binary(1, -10);")).unwrap().model;
    assert_eq!(
        model.inputs[0].terms[0].set.upper,
        Mf::Binary { start: 1.0, direction: -10.0, h: 1.0 }
    );
    // The membership interval the interpreter computes: [0.5, 1] on [2, 4].
    let s = Spec::from_source("c.fzl", &spec("A = binary(1, 4) lower binary(2, 3) height 0.5;"))
        .unwrap();
    let set = s.model().inputs[0].terms[0].set;
    assert_eq!(set.eval(0.5), Interval { lo: 0.0, hi: 0.0 });
    assert_eq!(set.eval(1.0), Interval { lo: 0.0, hi: 1.0 });
    assert_eq!(set.eval(2.0), Interval { lo: 0.5, hi: 1.0 });
}

#[test]
fn parameter_checks() {
    assert_eq!(
        first_error("A = binary(2, 2);"),
        "`start` and `direction` of `binary` must differ, found 2"
    );
    assert_eq!(
        first_error("A = binary(5, 6);"),
        "parameter `start` = 5 of `binary` is outside the universe [0, 4] of `x`"
    );
    assert_eq!(first_error("A = binary(2);"), "`binary` takes 2 arguments, found 1");
    assert_eq!(
        first_error("A = binary((0, 1), (2, 0));"),
        "`binary` takes numbers, not `(x, y)` points"
    );
}

/// Across the jump the check compares the one-sided limits: a lower edge
/// that starts before the upper one is 1 where the upper is still 0.
#[test]
fn a_lower_edge_before_the_upper_is_found() {
    let e = first_error("A = binary(2, 4) lower binary(1, 4);");
    assert!(e.starts_with("lower MF of `A` exceeds its upper MF near x = 1"), "{e}");
    // Falling edges: the lower one must end first.
    let e = first_error("A = binary(2, 0) lower binary(3, 0);");
    assert!(e.starts_with("lower MF of `A` exceeds its upper MF near x = 2"), "{e}");
    assert!(check("c.fzl", &spec("A = binary(2, 0) lower binary(1, 0);")).is_ok());
}

#[test]
fn coverage_gaps_end_at_the_edge() {
    let src = "controller c { input x [0, 4] { A = binary(1, 4); B = binary(0.5, 0); }
        output y [0, 1] { L = tri(0, 0, 1); }
        rules { if x is A then y is L; if x is B then y is L; } }";
    let warnings = check("c.fzl", src).unwrap().warnings;
    let messages: Vec<&str> = warnings.items.iter().map(|d| d.message.as_str()).collect();
    // [0, 0.5] and [1, 4] are covered (both edges closed): (0.5, 1) is not.
    assert_eq!(
        messages,
        ["input `x` is not covered on (0.5, 1): no term's upper MF is positive there"]
    );
}

#[test]
fn fll_exports_it_and_fcl_refuses_its_vertical_edge() {
    let src = "controller c { input x [0, 4] { A = binary(1, 4) height 0.5; B = binary(1, 0); }
        type_reduction = centroid;
        output y [0, 1] { L = tri(0, 0, 1); }
        rules { if x is A then y is L; if x is B then y is L; } }";
    let model = check("c.fzl", src).unwrap().model;
    let options = ExportOptions { mfs: None, tr_as_centroid: false };
    let text = fll::export(&model, options).unwrap().text;
    assert!(text.contains("  term: A Binary 1 4 0.5\n"), "{text}");
    assert!(text.contains("  term: B Binary 1 0\n"), "{text}");
    let err = fcl::export(&model, options).unwrap_err().to_string();
    assert_eq!(
        err,
        "1:33: term `A` of `x`: a curved or discontinuous shape (FCL terms are \
         piecewise-linear point lists) has no FCL equivalent"
    );
}

#[test]
fn fll_import_reads_it() {
    let fll = "Engine: e
InputVariable: x
  range: 0 4
  term: A Binary 1 4 0.5
  term: B Binary 1 0
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0.5
  term: L Triangle 0 0 1
RuleBlock: rb
  conjunction: Minimum
  implication: Minimum
  activation: General
  rule: if x is A then y is L
  rule: if x is B then y is L
";
    let imported = fuzzy_dsl::interop::fll_import::import(fll).unwrap();
    assert!(imported.fzl.contains("A = binary(1, 4) height 0.5;"), "{}", imported.fzl);
    assert!(imported.fzl.contains("B = binary(1, 0);"), "{}", imported.fzl);
    // FuzzyLite writes the direction it keeps, ±∞: `start ± 1` here, the
    // same side of `start`.
    let infinite = fll.replace("Binary 1 4", "Binary 1 inf").replace("Binary 1 0", "Binary 1 -inf");
    let imported = fuzzy_dsl::interop::fll_import::import(&infinite).unwrap();
    assert!(imported.fzl.contains("A = binary(1, 2) height 0.5;"), "{}", imported.fzl);
    assert!(imported.fzl.contains("B = binary(1, 0);"), "{}", imported.fzl);
    // A NaN direction (FuzzyLite's term is then 0 everywhere) is an error
    // at its column.
    let err = fuzzy_dsl::interop::fll_import::import(&fll.replace("Binary 1 0", "Binary 1 nan"))
        .unwrap_err()
        .to_string();
    assert_eq!(err, "5:20: expected a finite number, `inf` or `-inf`, found `nan`");
}

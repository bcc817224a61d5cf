//! `fzl export`: FCL against a hand-written expected file, the IT2 choice
//! and its warning, and the located refusals.
#![allow(clippy::unwrap_used)]

use std::process::{Command, Output};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

fn fzl(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fzl")).args(args).output().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn fcl_of_the_lower_mfs_matches_the_hand_written_file() {
    let spec = format!("{DATA}/heater.fzl");
    let out = fzl(&["export", &spec, "--to", "fcl", "--mfs", "lower"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let expected = std::fs::read_to_string(format!("{DATA}/heater_lower.fcl")).unwrap();
    assert_eq!(text(&out.stdout), expected);
    let err = text(&out.stderr);
    assert!(err.contains("warning:") && err.contains("exported as its lower MF"), "{err}");
}

#[test]
fn fll_of_an_it2_spec_needs_a_choice_and_warns() {
    let spec = format!("{DATA}/heater.fzl");
    let out = fzl(&["export", &spec, "--to", "fll"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("choose which MFs to export (--mfs upper | lower)"));
    let out = fzl(&["export", &spec, "--to", "fll", "--mfs", "upper"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let fll = text(&out.stdout);
    // The upper MF of `warm`, the spec's weight, t-norm and default.
    assert!(fll.contains("  term: warm Triangle 10 20 30\n"), "{fll}");
    assert!(fll.contains("  rule: if temp is warm then power is low with 0.5\n"), "{fll}");
    assert!(fll.contains("  conjunction: AlgebraicProduct\n"), "{fll}");
    assert!(fll.contains("  default: 50\n"), "{fll}");
    // Half a step of 201 samples over [0, 100] on each side: 0.25.
    assert!(fll.contains("  range: -0.25 100.25\n"), "{fll}");
    assert!(text(&out.stderr).contains("exported as its upper MF"));
}

#[test]
fn centre_of_sets_and_gaussian_valleys_are_refused_with_their_location() {
    let dir = std::env::temp_dir().join(format!("fzl-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cos = dir.join("cos.fzl");
    std::fs::write(
        &cos,
        "controller c {
    input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
    output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    rules { if x is A then y is L; if x is B then y is H; } }",
    )
    .unwrap();
    let out = fzl(&["export", cos.to_str().unwrap(), "--to", "fll"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("`type_reduction = centre_of_sets` has no FLL equivalent"));
    let out = fzl(&["export", cos.to_str().unwrap(), "--to", "fll", "--tr-as-centroid"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(text(&out.stderr).contains("is exported as a centroid defuzzifier"));

    let gauss = dir.join("gauss.fzl");
    std::fs::write(
        &gauss,
        "controller g {
    type_reduction = centroid;
    input x [0, 1] {
        A = gauss(0, 0.3);
        B = gauss(1, 0.3);
    }
    output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    rules { if x is A then y is L; if x is B then y is H; } }",
    )
    .unwrap();
    let out = fzl(&["export", gauss.to_str().unwrap(), "--to", "fcl"]);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("gauss.fzl: 4:9: term `A` of `x`: a curved or discontinuous shape"),
        "{err}"
    );
}

/// FCL: `or` is `OR` with the s-norm in the rule block, `not` is `IS NOT`,
/// parentheses kept where `or` is inside `and`; any other hedge is refused
/// at its rule. FLL keeps the hedges, the s-norm and the defuzzifier.
#[test]
fn conditions_export_to_fcl_and_fll_and_fcl_refuses_hedges_at_the_rule() {
    use fuzzy_dsl::Spec;
    use fuzzy_dsl::interop::{ExportOptions, fcl, fll};
    let src = |rule: &str| {
        format!(
            "controller c {{
    or = bounded;
    type_reduction = centroid;
    defuzzifier = bisector;
    input a [0, 1] {{ L = tri(0, 0, 1); H = tri(0, 1, 1); }}
    input b [0, 1] {{ L = tri(0, 0, 1); H = tri(0, 1, 1); }}
    output y [0, 1] {{ L = tri(0, 0, 1); H = tri(0, 1, 1); }}
    rules {{
        if a is L then y is L;
        {rule}
    }}
}}"
        )
    };
    let plain =
        Spec::from_source("c.fzl", &src("if (a is H or b is not H) and a is not L then y is H;"))
            .unwrap();
    let fcl = fcl::export(plain.model(), ExportOptions::default()).unwrap().text;
    assert!(fcl.contains("    OR : BSUM;\n"), "{fcl}");
    assert!(fcl.contains("    METHOD : COA;\n"), "{fcl}");
    assert!(
        fcl.contains("    RULE 2 : IF (a IS H OR b IS NOT H) AND a IS NOT L THEN y IS H;\n"),
        "{fcl}"
    );
    let hedged = Spec::from_source("c.fzl", &src("if a is very H or b is H then y is H;")).unwrap();
    let err = fcl::export(hedged.model(), ExportOptions::default()).unwrap_err().to_string();
    assert_eq!(err, "10:9: the hedge `very` has no FCL equivalent");
    let fll = fll::export(hedged.model(), ExportOptions::default()).unwrap().text;
    assert!(fll.contains("  rule: if a is very H or b is H then y is H\n"), "{fll}");
    assert!(fll.contains("  disjunction: BoundedSum\n"), "{fll}");
    assert!(fll.contains("  defuzzifier: Bisector 101\n"), "{fll}");
    assert!(fll.contains("  activation: General\n"), "{fll}");
}

#[test]
fn discrete_terms_export_to_fcl_and_fll_as_point_lists() {
    let dir = std::env::temp_dir().join(format!("fzl-export-discrete-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("d.fzl");
    std::fs::write(
        &spec,
        "controller d {
            type_reduction = centroid;
            input x [0, 4] { A = discrete((0, 1), (2, 0.5), (4, 0)); B = tri(0, 4, 4); }
            output y [0, 1] { L = discrete((0, 1), (0.5, 0.2), (1, 0)) height 0.5; H = tri(0, 1, 1); }
            rules { if x is A then y is L; if x is B then y is H; }
        }",
    )
    .unwrap();
    let spec = spec.to_str().unwrap();
    let out = fzl(&["export", spec, "--to", "fcl"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let fcl = text(&out.stdout);
    // FCL's point lists: linear between the points, constant beyond them,
    // the same as `discrete`; the height multiplies each y.
    assert!(fcl.contains("    TERM A := (0, 1) (2, 0.5) (4, 0);\n"), "{fcl}");
    assert!(fcl.contains("    TERM L := (0, 0.5) (0.5, 0.1) (1, 0);\n"), "{fcl}");
    let out = fzl(&["export", spec, "--to", "fll"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let fll = text(&out.stdout);
    assert!(fll.contains("  term: A Discrete 0 1 2 0.5 4 0\n"), "{fll}");
    assert!(fll.contains("  term: L Discrete 0 1 0.5 0.2 1 0 0.5\n"), "{fll}");
}

//! Diagnostics: names.

use super::{render, shapes, spec};

#[test]
fn unknown_variable() {
    let src = spec(&[("rules (d, a)", "rules (d, alpha)")]);
    let expected = r#"t.fzl:5:15: error: unknown input `alpha`
  |
5 |     rules (d, alpha) -> (v) {
  |               ^^^^^
  = help: inputs: d, a"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn unknown_term_in_cell() {
    let src = spec(&[("B  F  Z", "B  F  ZZ")]);
    let expected = r#"t.fzl:8:14: error: unknown term `ZZ` of output `v`
  |
8 |        B  F  ZZ
  |              ^^
  = help: did you mean `Z`? (terms of `v`: Z, F)"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn unknown_term_in_list() {
    let src = spec(&[("    }\n}", "    }\n    rules { if d is S then v is Fast; }\n}")]);
    let expected = r#"t.fzl:10:33: error: unknown term `Fast` of output `v`
   |
10 |     rules { if d is S then v is Fast; }
   |                                 ^^^^
   = help: terms of `v`: Z, F"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn output_used_as_input() {
    let src = spec(&[("    }\n}", "    }\n    rules { if v is Z then v is F; }\n}")]);
    let expected = r#"t.fzl:10:16: error: `v` is an output, not an input
   |
10 |     rules { if v is Z then v is F; }
   |                ^
   = help: inputs: d, a

t.fzl:10:28: error: `v` appears twice in this rule (first at 10:16)
   |
10 |     rules { if v is Z then v is F; }
   |                            ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn unknown_mf_function() {
    let src = spec(&[("F = tri(0, 1, 1)", "F = triangle(0, 1, 1)")]);
    let expected = r#"t.fzl:4:45: error: unknown membership function `triangle`
  |
4 |     output v [0, 1] { Z = tri(0, 0, 1); F = triangle(0, 1, 1); }
  |                                             ^^^^^^^^
  = help: membership functions: {shapes}"#
        .replace("{shapes}", &shapes());
    assert_eq!(render(&src), expected);
}

#[test]
fn duplicate_variable() {
    let src = spec(&[("output v [0, 1]", "output d [0, 1]")]);
    let expected = r#"t.fzl:4:12: error: variable `d` is already declared at 2:11
  |
4 |     output d [0, 1] { Z = tri(0, 0, 1); F = tri(0, 1, 1); }
  |            ^

t.fzl:5:22: error: unknown output `v`
  |
5 |     rules (d, a) -> (v) {
  |                      ^
  = help: outputs: none"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn duplicate_term() {
    let src = spec(&[("P = tri(-1, 1, 1);", "P = tri(-1, 1, 1); N = tri(0, 1, 1);")]);
    let expected = r#"t.fzl:3:62: error: term `N` of input `a` is already defined at 3:23
  |
3 |     input a [-1, 1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); N = tri(0, 1, 1); }
  |                                                              ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn unknown_setting() {
    let src = spec(&[("controller t {\n", "controller t {\n    t_norm = min;\n")]);
    let expected = r#"t.fzl:2:5: error: unknown setting `t_norm`
  |
2 |     t_norm = min;
  |     ^^^^^^
  = help: settings: and, or, type_reduction, algorithm, resolution, sampling, defuzzifier, coverage, activation_threshold, precision"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn unknown_setting_value() {
    let src = spec(&[("controller t {\n", "controller t {\n    algorithm = ekmm;\n")]);
    let expected = r#"t.fzl:2:17: error: unknown type-reduction algorithm `ekmm`
  |
2 |     algorithm = ekmm;
  |                 ^^^^
  = help: did you mean `ekm`? (one of: km, ekm, eiasc, exhaustive, wu_mendel, nie_tan)"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn duplicate_setting() {
    let src = spec(&[("controller t {\n", "controller t {\n    and = min;\n    and = product;\n")]);
    let expected = r#"t.fzl:3:5: error: setting `and` is already set at 2:5
  |
3 |     and = product;
  |     ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn resolution_not_integer() {
    let src = spec(&[("controller t {\n", "controller t {\n    resolution = 1;\n")]);
    let expected = r#"t.fzl:2:18: error: resolution must be an integer from 2 to 1000000, found 1
  |
2 |     resolution = 1;
  |                  ^
  = help: the number of sample points of each output universe, e.g. `resolution = 101;`"#;
    assert_eq!(render(&src), expected);
}

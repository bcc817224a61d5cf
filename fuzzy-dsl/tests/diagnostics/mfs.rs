//! Diagnostics: mfs.

use super::{render, spec};

#[test]
fn wrong_argument_count() {
    let src = spec(&[("Z = tri(0, 0, 1)", "Z = trap(0, 0, 1)")]);
    let expected = r#"t.fzl:4:31: error: `trap` takes 4 arguments, found 3
  |
4 |     output v [0, 1] { Z = trap(0, 0, 1); F = tri(0, 1, 1); }
  |                               ^^^^^^^^^
  = help: write `trap(a, b, c, d)`"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn tri_out_of_order() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = tri(0, 1.5, 1)")]);
    let expected = r#"t.fzl:2:40: error: parameters of `tri` out of order: b = 1.5 is above c = 1
  |
2 |     input d [0, 2] m { S = tri(0, 1.5, 1); B = tri(0, 2, 2); }
  |                                        ^
  = help: `tri` needs a <= b <= c"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn sigma_not_positive() {
    let src = spec(&[("N = tri(-1, -1, 1)", "N = gauss(-1, -0.5)")]);
    let expected = r#"t.fzl:3:37: error: `sigma` of `gauss` must be positive, found -0.5
  |
3 |     input a [-1, 1] { N = gauss(-1, -0.5); P = tri(-1, 1, 1); }
  |                                     ^^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn uncertain_mean_out_of_order() {
    let src = spec(&[("N = tri(-1, -1, 1)", "N = gauss_uncertain_mean(0, -1, 0.5)")]);
    let expected = r#"t.fzl:3:51: error: parameters of `gauss_uncertain_mean` out of order: m1 = 0 is above m2 = -1
  |
3 |     input a [-1, 1] { N = gauss_uncertain_mean(0, -1, 0.5); P = tri(-1, 1, 1); }
  |                                                   ^^
  = help: `gauss_uncertain_mean` needs m1 <= m2"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn non_finite_parameter() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = tri(0, 0, 1e999)")]);
    let expected = r#"t.fzl:2:38: error: parameter `c` of `tri` is not a finite number
  |
2 |     input d [0, 2] m { S = tri(0, 0, 1e999); B = tri(0, 2, 2); }
  |                                      ^^^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn parameter_outside_universe() {
    let src = spec(&[("B = tri(0, 2, 2)", "B = tri(0, 2, 2.5)")]);
    let expected = r#"t.fzl:2:56: error: parameter `c` = 2.5 of `tri` is outside the universe [0, 2] of `d`
  |
2 |     input d [0, 2] m { S = tri(0, 0, 2); B = tri(0, 2, 2.5); }
  |                                                        ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn height_out_of_range() {
    let src = spec(&[("F = tri(0, 1, 1)", "F = tri(0, 1, 1) height 1.5")]);
    let expected = r#"t.fzl:4:65: error: height 1.5 is not in (0, 1]
  |
4 |     output v [0, 1] { Z = tri(0, 0, 1); F = tri(0, 1, 1) height 1.5; }
  |                                                                 ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn empty_universe() {
    let src = spec(&[("input a [-1, 1]", "input a [1, -1]")]);
    let expected = r#"t.fzl:3:13: error: empty universe of `a`: lower bound 1 is not below upper bound -1
  |
3 |     input a [1, -1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
  |             ^^^^^^^
  = help: write the universe as `[lo, hi]` with lo < hi"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn non_finite_universe() {
    let src = spec(&[("input d [0, 2]", "input d [0, 1/0]")]);
    let expected = r#"t.fzl:2:17: error: universe bound of `d` is not a finite number
  |
2 |     input d [0, 1/0] m { S = tri(0, 0, 2); B = tri(0, 2, 2); }
  |                 ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn lower_exceeds_upper() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = tri(0, 0, 2) lower tri(0, 0.5, 1.5)")]);
    let expected = r#"t.fzl:2:47: error: lower MF of `S` exceeds its upper MF near x = 0.5
  |
2 |     input d [0, 2] m { S = tri(0, 0, 2) lower tri(0, 0.5, 1.5); B = tri(0, 2, 2); }
  |                                               ^^^^^^^^^^^^^^^^
  = help: at x = 0.5: lower 1 > upper 0.75"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn lower_exceeds_upper_gauss() {
    let src = spec(&[("N = tri(-1, -1, 1)", "N = gauss(-1, 0.5) lower gauss(-1, 0.6) height 0.9")]);
    let expected = r#"t.fzl:3:48: error: lower MF of `N` exceeds its upper MF near x = -0.584
  |
3 |     input a [-1, 1] { N = gauss(-1, 0.5) lower gauss(-1, 0.6) height 0.9; P = tri(-1, 1, 1); }
  |                                                ^^^^^^^^^^^^^^
  = help: at x = -0.584: lower 0.707713 > upper 0.707433"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn coverage_gap() {
    let src = spec(&[
        ("S = tri(0, 0, 2)", "S = tri(0, 0, 0.5)"),
        ("B = tri(0, 2, 2)", "B = tri(1, 2, 2)"),
    ]);
    let expected = r#"t.fzl:2:11: warning: input `d` is not covered on [0.5, 1]: no term's upper MF is positive there
  |
2 |     input d [0, 2] m { S = tri(0, 0, 0.5); B = tri(1, 2, 2); }
  |           ^
  = help: add a term there or widen a neighbouring one; where no rule fires the outputs take their defaults (`coverage = allow;` silences this)"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn coverage_gap_as_error_or_allowed() {
    let gap = [
        ("S = tri(0, 0, 2)", "S = tri(0, 0, 0.5)"),
        ("B = tri(0, 2, 2)", "B = tri(1, 2, 2)"),
        ("controller t {\n", "controller t {\n    coverage = error;\n"),
    ];
    let expected = r#"t.fzl:3:11: error: input `d` is not covered on [0.5, 1]: no term's upper MF is positive there
  |
3 |     input d [0, 2] m { S = tri(0, 0, 0.5); B = tri(1, 2, 2); }
  |           ^
  = help: add a term there or widen a neighbouring one; where no rule fires the outputs take their defaults (`coverage = allow;` silences this)"#;
    assert_eq!(render(&spec(&gap)), expected);
    let allowed = [gap[0], gap[1], ("controller t {\n", "controller t {\n    coverage = allow;\n")];
    assert_eq!(render(&spec(&allowed)), "");
}

#[test]
fn coverage_gap_point() {
    let src = spec(&[
        ("N = tri(-1, -1, 1)", "N = tri(-1, -1, 0)"),
        ("P = tri(-1, 1, 1)", "P = tri(0, 1, 1)"),
    ]);
    let expected = r#"t.fzl:3:11: warning: input `a` is not covered at 0: no term's upper MF is positive there
  |
3 |     input a [-1, 1] { N = tri(-1, -1, 0); P = tri(0, 1, 1); }
  |           ^
  = help: add a term there or widen a neighbouring one; where no rule fires the outputs take their defaults (`coverage = allow;` silences this)"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn default_outside_universe() {
    let src = spec(&[("output v [0, 1]", "output v [0, 1] m/s default 2")]);
    let expected = r#"t.fzl:4:33: error: default 2 of output `v` is outside its universe [0, 1]
  |
4 |     output v [0, 1] m/s default 2 { Z = tri(0, 0, 1); F = tri(0, 1, 1); }
  |                                 ^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn default_on_input() {
    let src = spec(&[("input a [-1, 1]", "input a [-1, 1] default 0")]);
    let expected = r#"t.fzl:3:21: error: input `a` cannot have a `default`: only outputs do
  |
3 |     input a [-1, 1] default 0 { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
  |                     ^^^^^^^"#;
    assert_eq!(render(&src), expected);
}

//! Diagnostics: `discrete` point lists (at least two points, `x` strictly
//! increasing and in the universe, `y` in [0, 1], the lower MF under the
//! upper one, checked exactly at the union of both MFs' breakpoints).

use super::{render, shapes, spec};

#[test]
fn fewer_than_two_points() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete((0, 1))")]);
    let expected = r#"t.fzl:2:36: error: `discrete` needs at least 2 points, found 1
  |
2 |     input d [0, 2] m { S = discrete((0, 1)); B = tri(0, 2, 2); }
  |                                    ^^^^^^^^
  = help: write `discrete((x1, y1), (x2, y2), …)`"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn x_not_strictly_increasing() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete((0, 1), (1.5, 0.5), (1, 0), (2, 0))")]);
    let expected = r#"t.fzl:2:57: error: points of `discrete` out of order: point 3 has x = 1, not above point 2's x = 1.5
  |
2 |     input d [0, 2] m { S = discrete((0, 1), (1.5, 0.5), (1, 0), (2, 0)); B = tri(0, 2, 2); }
  |                                                         ^^^^^^
  = help: `discrete` needs strictly increasing x: x1 < x2 < …"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn repeated_x() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete((0, 1), (1, 1), (1, 0))")]);
    let expected = r#"t.fzl:2:53: error: points of `discrete` out of order: point 3 has x = 1, not above point 2's x = 1
  |
2 |     input d [0, 2] m { S = discrete((0, 1), (1, 1), (1, 0)); B = tri(0, 2, 2); }
  |                                                     ^^^^^^
  = help: `discrete` needs strictly increasing x: x1 < x2 < …"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn y_outside_unit_interval() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete((0, 1), (2, 1.5))")]);
    let expected = r#"t.fzl:2:49: error: `y` = 1.5 of point 2 of `discrete` is not in [0, 1]
  |
2 |     input d [0, 2] m { S = discrete((0, 1), (2, 1.5)); B = tri(0, 2, 2); }
  |                                                 ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn x_outside_universe() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete((-0.5, 1), (2.5, 0))")]);
    let expected = r#"t.fzl:2:38: error: `x` = -0.5 of point 1 of `discrete` is outside the universe [0, 2] of `d`
  |
2 |     input d [0, 2] m { S = discrete((-0.5, 1), (2.5, 0)); B = tri(0, 2, 2); }
  |                                      ^^^^

t.fzl:2:49: error: `x` = 2.5 of point 2 of `discrete` is outside the universe [0, 2] of `d`
  |
2 |     input d [0, 2] m { S = discrete((-0.5, 1), (2.5, 0)); B = tri(0, 2, 2); }
  |                                                 ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn lower_above_upper_at_a_shared_point() {
    let src = spec(&[(
        "S = tri(0, 0, 2)",
        "S = discrete((0, 1), (2, 0)) lower discrete((0, 0.5), (1, 0.9), (2, 0))",
    )]);
    let expected = r#"t.fzl:2:59: error: lower MF of `S` exceeds its upper MF near x = 1
  |
2 |     input d [0, 2] m { S = discrete((0, 1), (2, 0)) lower discrete((0, 0.5), (1, 0.9), (2, 0)); B = tri(0, 2, 2); }
  |                                                           ^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^
  = help: at x = 1: lower 0.9 > upper 0.5"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn lower_above_upper_at_a_lower_breakpoint() {
    let src = spec(&[(
        "S = tri(0, 0, 2)",
        "S = tri(0, 0, 2) lower discrete((0, 0.2), (0.5, 0.8), (2, 0))",
    )]);
    let expected = r#"t.fzl:2:47: error: lower MF of `S` exceeds its upper MF near x = 0.5
  |
2 |     input d [0, 2] m { S = tri(0, 0, 2) lower discrete((0, 0.2), (0.5, 0.8), (2, 0)); B = tri(0, 2, 2); }
  |                                               ^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^
  = help: at x = 0.5: lower 0.8 > upper 0.75"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn misspelled_discrete() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrte((0, 1), (2, 0))")]);
    let expected = r#"t.fzl:2:28: error: unknown membership function `discrte`
  |
2 |     input d [0, 2] m { S = discrte((0, 1), (2, 0)); B = tri(0, 2, 2); }
  |                            ^^^^^^^
  = help: did you mean `discrete`? (membership functions: {shapes})"#
        .replace("{shapes}", &shapes());
    assert_eq!(render(&src), expected);
}

#[test]
fn numbers_instead_of_points() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete(0, 1, 2, 0)")]);
    let expected = r#"t.fzl:2:37: error: `discrete` takes `(x, y)` points, not numbers
  |
2 |     input d [0, 2] m { S = discrete(0, 1, 2, 0); B = tri(0, 2, 2); }
  |                                     ^
  = help: write `discrete((x1, y1), (x2, y2), …)`"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn points_given_to_a_number_shape() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = tri((0, 1), (2, 0))")]);
    let expected = r#"t.fzl:2:32: error: `tri` takes numbers, not `(x, y)` points
  |
2 |     input d [0, 2] m { S = tri((0, 1), (2, 0)); B = tri(0, 2, 2); }
  |                                ^^^^^^
  = help: write `tri(a, b, c)`"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn non_finite_coordinate() {
    let src = spec(&[("S = tri(0, 0, 2)", "S = discrete((0, 1e999), (2, 0))")]);
    let expected = r#"t.fzl:2:41: error: `y` of point 1 of `discrete` is not a finite number
  |
2 |     input d [0, 2] m { S = discrete((0, 1e999), (2, 0)); B = tri(0, 2, 2); }
  |                                         ^^^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn lower_touching_upper_is_valid() {
    // Equal at x = 0.5 (both 1), below elsewhere: valid, no warning.
    let src = spec(&[(
        "S = tri(0, 0, 2)",
        "S = discrete((0, 1), (1, 1), (2, 0)) lower discrete((0, 0.2), (0.5, 1), (2, 0))",
    )]);
    assert_eq!(render(&src), "");
}

#[test]
fn a_hole_between_discrete_terms_is_a_coverage_gap() {
    let src = spec(&[
        ("S = tri(0, 0, 2)", "S = discrete((0, 1), (0.5, 0), (2, 0))"),
        ("B = tri(0, 2, 2)", "B = discrete((0, 0), (1, 0), (2, 1))"),
    ]);
    let text = render(&src);
    assert!(text.contains("input `d` is not covered on [0.5, 1]"), "{text}");
}

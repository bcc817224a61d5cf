//! Diagnostics: rules.

use super::{render, spec};

#[test]
fn parse_error() {
    let src = spec(&[("S = tri(0, 0, 2);", "S = tri(0, 0, 2)")]);
    let expected = r#"t.fzl:2:41: error: expected `;`, `height` or `lower`, found `B`
  |
2 |     input d [0, 2] m { S = tri(0, 0, 2) B = tri(0, 2, 2); }
  |                                         ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn duplicate_list_rule() {
    let src = spec(&[(
        "    }\n}",
        "    }\n    rules {\n        if d is S and a is N then v is Z;\n    }\n}",
    )]);
    let expected = r#"t.fzl:11:9: error: duplicate rule: the rule at 7:11 says the same
   |
11 |         if d is S and a is N then v is Z;
   |         ^^
   = help: `if d is S and a is N then v is Z`"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn contradictory_rule() {
    let src = spec(&[(
        "    }\n}",
        "    }\n    rules {\n        if a is P and d is B then v is F;\n    }\n}",
    )]);
    let expected = r#"t.fzl:11:9: error: contradictory rule: the rule at 8:14 has the same conditions but concludes `v is Z`
   |
11 |         if a is P and d is B then v is F;
   |         ^^
   = help: this rule concludes `v is F`: `if a is P and d is B then v is F`"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn weight_out_of_range() {
    let src = spec(&[("    }\n}", "    }\n    rules { if d is S then v is Z weight 1.5; }\n}")]);
    let expected = r#"t.fzl:10:42: error: rule weight 1.5 is not in (0, 1]
   |
10 |     rules { if d is S then v is Z weight 1.5; }
   |                                          ^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn no_rules() {
    let src = spec(&[(
        "    rules (d, a) -> (v) {\n          N  P\n       S  Z  F\n       B  F  Z\n    }\n",
        "",
    )]);
    let expected = r#"t.fzl:1:12: error: controller `t` has no rules
  |
1 | controller t {
  |            ^
  = help: add a `rules { if … then …; }` list or a rule table"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn output_not_concluded() {
    let src = spec(&[("    }\n}", "    }\n    output w [0, 1] { Z = tri(0, 0, 1); }\n}")]);
    let expected = r#"t.fzl:10:12: error: output `w` is not concluded by any rule
   |
10 |     output w [0, 1] { Z = tri(0, 0, 1); }
   |            ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn unused_term_warning() {
    let src = spec(&[
        ("F = tri(0, 1, 1);", "F = tri(0, 1, 1); M = tri(0, 0.5, 1);"),
        ("rules (d, a)", "rules (d, a)"),
    ]);
    let expected = r#"t.fzl:4:59: warning: term `M` of output `v` is not used by any rule
  |
4 |     output v [0, 1] { Z = tri(0, 0, 1); F = tri(0, 1, 1); M = tri(0, 0.5, 1); }
  |                                                           ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn tab_in_source() {
    let src = spec(&[("S = tri(0, 0, 2);", "S =\ttri(0, 2, 1);")]);
    let expected = r#"t.fzl:2:38: error: parameters of `tri` out of order: b = 2 is above c = 1
  |
2 |     input d [0, 2] m { S =    tri(0, 2, 1); B = tri(0, 2, 2); }
  |                                         ^
  = help: `tri` needs a <= b <= c"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn three_errors() {
    let src = spec(&[
        ("S = tri(0, 0, 2)", "S = tri(0, 0, 2) height 0"),
        ("F = tri(0, 1, 1)", "F = trap(0, 1, 1)"),
        ("B  F  Z", "B  F  X"),
    ]);
    let expected = r#"t.fzl:2:48: error: height 0 is not in (0, 1]
  |
2 |     input d [0, 2] m { S = tri(0, 0, 2) height 0; B = tri(0, 2, 2); }
  |                                                ^

t.fzl:4:49: error: `trap` takes 4 arguments, found 3
  |
4 |     output v [0, 1] { Z = tri(0, 0, 1); F = trap(0, 1, 1); }
  |                                                 ^^^^^^^^^
  = help: write `trap(a, b, c, d)`

t.fzl:8:14: error: unknown term `X` of output `v`
  |
8 |        B  F  X
  |              ^
  = help: terms of `v`: Z, F"#;
    assert_eq!(render(&src), expected);
    let d = fuzzy_dsl::validate::check("t.fzl", &src).expect_err("three errors");
    assert_eq!((d.errors().count(), d.warnings().count()), (3, 0));
}

//! Diagnostics: tables.

use super::{render, spec};

#[test]
fn duplicate_column() {
    let src = spec(&[("      N  P\n", "      N  N\n")]);
    let expected = r#"t.fzl:6:11: error: missing column for term `P` of input `a`
  |
6 |           N  N
  |           ^^^^

t.fzl:6:14: error: duplicate column `N` (first at 6:11)
  |
6 |           N  N
  |              ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn duplicate_row() {
    let src = spec(&[("       B  F  Z\n", "       S  F  Z\n")]);
    let expected = r#"t.fzl:5:5: error: missing row for term `B` of input `d`
  |
5 |     rules (d, a) -> (v) {
  |     ^^^^^

t.fzl:8:8: error: duplicate row `S` (first at 7:8)
  |
8 |        S  F  Z
  |        ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn header_not_a_term() {
    let src = spec(&[("      N  P\n", "      N  Q\n")]);
    let expected = r#"t.fzl:6:11: error: missing column for term `P` of input `a`
  |
6 |           N  Q
  |           ^^^^

t.fzl:6:14: error: unknown term `Q` of input `a`
  |
6 |           N  Q
  |              ^
  = help: terms of `a`: N, P"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn row_label_not_a_term() {
    let src = spec(&[("       B  F  Z\n", "       M  F  Z\n")]);
    let expected = r#"t.fzl:5:5: error: missing row for term `B` of input `d`
  |
5 |     rules (d, a) -> (v) {
  |     ^^^^^

t.fzl:8:8: error: unknown term `M` of input `d`
  |
8 |        M  F  Z
  |        ^
  = help: terms of `d`: S, B"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn too_few_cells() {
    let src = spec(&[("B  F  Z", "B  F")]);
    let expected = r#"t.fzl:8:12: error: row `B` has too few cells: 1 for 2 columns
  |
8 |        B  F
  |            ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn too_many_cells() {
    let src = spec(&[("B  F  Z", "B  F  Z  Z")]);
    let expected = r#"t.fzl:8:17: error: row `B` has too many cells: 3 for 2 columns
  |
8 |        B  F  Z  Z
  |                 ^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn wrong_number_of_parts() {
    let src = spec(&[("B  F  Z", "B  F/Z  Z")]);
    let expected = r#"t.fzl:8:11: error: cell `F/Z` has 2 parts but the table has 1 output
  |
8 |        B  F/Z  Z
  |           ^^^
  = help: write one term (or `-`) per output: v"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn table_needs_two_inputs() {
    let src = spec(&[(
        "rules (d, a) -> (v) {\n          N  P\n       S  Z  F\n       B  F  Z\n    }",
        "rules (d) -> (v) {\n          S  B\n       x  Z  F\n    }\n    rules { if a is N then v is Z; if a is P then v is F; }",
    )]);
    let expected = r#"t.fzl:5:12: error: a rule table needs exactly two inputs, found 1
  |
5 |     rules (d) -> (v) {
  |            ^
  = help: rows are the terms of the first input, columns those of the second; use a `rules { if … }` list for other shapes"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn missing_row() {
    let src = spec(&[("       B  F  Z\n", "")]);
    let expected = r#"t.fzl:5:5: error: missing row for term `B` of input `d`
  |
5 |     rules (d, a) -> (v) {
  |     ^^^^^"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn missing_column() {
    let src = spec(&[(
        "      N  P\n       S  Z  F\n       B  F  Z\n",
        "      N\n       S  Z\n       B  F\n    }\n    rules { if a is P then v is F;",
    )]);
    let expected = r#"t.fzl:6:11: error: missing column for term `P` of input `a`
  |
6 |           N
  |           ^"#;
    assert_eq!(render(&src), expected);
}

//! One test per diagnostic kind, each asserting the full rendered text
//! (file, line, column, source line, caret, help) of a small spec that
//! differs from [`BASE`] by a few textual replacements. The expected strings
//! were checked by hand, line by line (columns, carets, numbers in messages).

#[path = "diagnostics/connectives.rs"]
mod connectives;
#[path = "diagnostics/discrete.rs"]
mod discrete;
#[path = "diagnostics/mfs.rs"]
mod mfs;
#[path = "diagnostics/names.rs"]
mod names;
#[path = "diagnostics/rules.rs"]
mod rules;
#[path = "diagnostics/tables.rs"]
mod tables;

use fuzzy_dsl::validate::check;

/// A valid spec: two inputs, one output, a complete 2×2 table.
const BASE: &str = r#"controller t {
    input d [0, 2] m { S = tri(0, 0, 2); B = tri(0, 2, 2); }
    input a [-1, 1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
    output v [0, 1] { Z = tri(0, 0, 1); F = tri(0, 1, 1); }
    rules (d, a) -> (v) {
          N  P
       S  Z  F
       B  F  Z
    }
}
"#;

/// `BASE` with each `(old, new)` replacement applied once, in order.
fn spec(replacements: &[(&str, &str)]) -> String {
    let mut s = BASE.to_string();
    for (old, new) in replacements {
        assert!(s.contains(old), "`{old}` not in the spec");
        s = s.replacen(old, new, 1);
    }
    s
}

/// Everything `check` reports about `src` (named `t.fzl`), rendered.
fn render(src: &str) -> String {
    match check("t.fzl", src) {
        Ok(c) => c.warnings.to_string(),
        Err(d) => d.to_string(),
    }
}

#[test]
fn base_is_valid_without_warnings() {
    let checked = check("t.fzl", BASE).expect("valid");
    assert!(checked.warnings.is_empty());
    assert_eq!(checked.model.rules.len(), 4);
    assert_eq!(checked.model.rules[1].text, "if d is S and a is P then v is F");
    assert_eq!(checked.model.outputs[0].default, Some(0.5));
}

/// The `.fzl` functions as an unknown function's help lists them: every
/// registered shape in registry order (which starts with the paper's).
fn shapes() -> String {
    let all = fuzzy_dsl::shapes::ShapeKind::keywords();
    assert_eq!(all[..4], ["tri", "trap", "gauss", "gauss_uncertain_mean"]);
    all.join(", ")
}

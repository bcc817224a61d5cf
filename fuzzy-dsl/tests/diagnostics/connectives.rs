//! Diagnostics: `or`, `not`, hedges, parentheses, and the settings that
//! came with them (`or`, `defuzzifier`, `activation_threshold`).

use super::{render, spec};
use fuzzy_dsl::validate::check;

/// `BASE` with a rule list added after the table.
fn with_rules(rules: &str) -> String {
    spec(&[("    }\n}", &format!("    }}\n    rules {{ {rules} }}\n}}"))])
}

#[test]
fn unknown_hedge_with_did_you_mean() {
    let expected = r#"t.fzl:10:21: error: unknown hedge `vrey`
   |
10 |     rules { if d is vrey S then v is Z; }
   |                     ^^^^
   = help: did you mean `very`? (hedges: not, very, somewhat, extremely, seldom)"#;
    assert_eq!(render(&with_rules("if d is vrey S then v is Z;")), expected);
}

#[test]
fn misspelled_connective() {
    // `S adn a` reads as hedges `S adn` of term `a`; the parse fails at the
    // next `is`, and the help names the connective.
    let expected = r#"t.fzl:10:29: error: expected `and`, `or` or `then`, found `is`
   |
10 |     rules { if d is S adn a is N then v is Z; }
   |                             ^^
   = help: `adn` is not a connective: did you mean `and`?"#;
    assert_eq!(render(&with_rules("if d is S adn a is N then v is Z;")), expected);
}

#[test]
fn unclosed_parenthesis() {
    let expected = r#"t.fzl:10:34: error: expected `and` or `or`, found `then`
   |
10 |     rules { if (d is S or a is N then v is Z; }
   |                                  ^^^^"#;
    assert_eq!(render(&with_rules("if (d is S or a is N then v is Z;")), expected);
}

#[test]
fn unknown_term_after_a_hedge() {
    let expected = r#"t.fzl:10:30: error: unknown term `Q` of input `d`
   |
10 |     rules { if d is not very Q then v is Z; }
   |                              ^
   = help: terms of `d`: S, B"#;
    assert_eq!(render(&with_rules("if d is not very Q then v is Z;")), expected);
}

#[test]
fn or_rules_resolve_with_their_text() {
    let src = with_rules("if (d is S or a is N) and d is not very B then v is Z weight 0.5;");
    let checked = check("t.fzl", &src).unwrap_or_else(|e| panic!("{e}"));
    let rule = checked.model.rules.last().expect("the list rule");
    assert_eq!(rule.text, "if (d is S or a is N) and d is not very B then v is Z weight 0.5");
    // A variable twice is fine with `or` or hedges, an error in a plain
    // conjunction.
    let expected = r#"t.fzl:10:27: error: `d` appears twice in this rule (first at 10:16)
   |
10 |     rules { if d is S and d is B then v is Z; }
   |                           ^"#;
    assert_eq!(render(&with_rules("if d is S and d is B then v is Z;")), expected);
}

#[test]
fn duplicate_or_rule() {
    let expected = r#"t.fzl:10:46: error: duplicate rule: the rule at 10:13 says the same
   |
10 |     rules { if d is S or a is N then v is Z; if d is S or a is N then v is Z; }
   |                                              ^^
   = help: `if d is S or a is N then v is Z`"#;
    let rule = "if d is S or a is N then v is Z;";
    assert_eq!(render(&with_rules(&format!("{rule} {rule}"))), expected);
}

#[test]
fn unknown_s_norm() {
    let src = spec(&[("controller t {\n", "controller t {\n    or = maximum;\n")]);
    let expected = r#"t.fzl:2:10: error: unknown s-norm `maximum`
  |
2 |     or = maximum;
  |          ^^^^^^^
  = help: one of: max, probabilistic, bounded"#;
    assert_eq!(render(&src), expected);
}

#[test]
fn defuzzifier_needs_a_type1_centroid_controller() {
    let it2 = spec(&[
        ("controller t {\n", "controller t {\n    defuzzifier = bisector;\n"),
        ("S = tri(0, 0, 2);", "S = tri(0, 0, 2) lower tri(0, 0, 1) height 0.5;"),
    ]);
    let expected = r#"t.fzl:2:5: error: defuzzifier `bisector` needs a type-1 controller, but term `S` of `d` has a `lower` MF
  |
2 |     defuzzifier = bisector;
  |     ^^^^^^^^^^^
  = help: IT2 controllers are defuzzified by type reduction: use `defuzzifier = centroid;`"#;
    assert_eq!(render(&it2), expected);
    let coset =
        spec(&[("controller t {\n", "controller t {\n    defuzzifier = mean_of_maximum;\n")]);
    let expected = r#"t.fzl:2:5: error: defuzzifier `mean_of_maximum` needs `type_reduction = centroid;`
  |
2 |     defuzzifier = mean_of_maximum;
  |     ^^^^^^^^^^^
  = help: it works on the aggregated output set, which centre of sets does not build"#;
    assert_eq!(render(&coset), expected);
    let ok = spec(&[(
        "controller t {\n",
        "controller t {\n    defuzzifier = largest_of_maximum;\n    type_reduction = centroid;\n",
    )]);
    assert_eq!(render(&ok), "");
}

#[test]
fn activation_threshold_out_of_range() {
    let src = spec(&[("controller t {\n", "controller t {\n    activation_threshold = 2;\n")]);
    let expected = r#"t.fzl:2:28: error: activation_threshold must be a number from 0 to 1, found 2
  |
2 |     activation_threshold = 2;
  |                            ^
  = help: rules whose upper firing is below it do not fire, e.g. `activation_threshold = 1e-6;` (FuzzyLite's `General` activation)"#;
    assert_eq!(render(&src), expected);
}

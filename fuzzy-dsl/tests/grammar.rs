//! Grammar-level tests of `fzl.pest`, in the manner of pest's own grammar
//! tests: each rule parsed on its own (`FzlParser::parse(Rule::x, …)`), with
//! inputs it must match completely and inputs it must reject.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::syntax::{FzlParser, Rule};
use pest::Parser as _;
use pest::iterators::Pair;

/// `rule` matches the whole of `src`.
#[track_caller]
fn accepts(r: Rule, src: &str) {
    match FzlParser::parse(r, src) {
        Ok(pairs) => {
            let end = pairs.last().map_or(0, |p| p.as_span().end());
            assert_eq!(end, src.len(), "{r:?} matched only {:?} of {src:?}", &src[..end]);
        }
        Err(e) => panic!("{r:?} rejected {src:?}:\n{e}"),
    }
}

/// `rule` does not match the whole of `src` (it fails, or stops early).
#[track_caller]
fn rejects(r: Rule, src: &str) {
    if let Ok(pairs) = FzlParser::parse(r, src) {
        let end = pairs.last().map_or(0, |p| p.as_span().end());
        assert!(end < src.len(), "{r:?} accepted {src:?}");
    }
}

/// The first pair `rule` produces on `src`.
fn pair(r: Rule, src: &str) -> Pair<'_, Rule> {
    FzlParser::parse(r, src).unwrap().next().unwrap()
}

/// The rules of the pairs directly inside the first pair.
fn children(r: Rule, src: &str) -> Vec<Rule> {
    pair(r, src).into_inner().map(|p| p.as_rule()).collect()
}

#[test]
fn ident() {
    for ok in ["x", "_", "d_rt", "NB", "a1", "_2"] {
        accepts(Rule::ident, ok);
    }
    for bad in ["", "1a", "-x", "é", " x"] {
        rejects(Rule::ident, bad);
    }
    rejects(Rule::ident, "a-b");
}

#[test]
fn keywords_end_at_a_word_boundary() {
    let cases = [
        (Rule::kw_controller, "controller"),
        (Rule::kw_input, "input"),
        (Rule::kw_output, "output"),
        (Rule::kw_rules, "rules"),
        (Rule::kw_lower, "lower"),
        (Rule::kw_height, "height"),
        (Rule::kw_default, "default"),
        (Rule::kw_if, "if"),
        (Rule::kw_is, "is"),
        (Rule::kw_and, "and"),
        (Rule::kw_or, "or"),
        (Rule::kw_then, "then"),
        (Rule::kw_weight, "weight"),
        (Rule::kw_pi, "pi"),
    ];
    for (r, kw) in cases {
        accepts(r, kw);
        // `iffy` is an identifier, not `if` followed by `fy`.
        assert!(FzlParser::parse(r, &format!("{kw}x")).is_err(), "{r:?}");
        assert!(FzlParser::parse(r, &format!("{kw}_")).is_err(), "{r:?}");
        rejects(r, &kw.to_uppercase());
    }
}

#[test]
fn number() {
    for ok in ["0", "12", "1.5", "1.", ".5", "1e3", "1E-3", "2.5e+10", ".5e2"] {
        accepts(Rule::number, ok);
    }
    for bad in ["", ".", "e3", "-1", "1e", "+1"] {
        rejects(Rule::number, bad);
    }
    // No whitespace inside a number (atomic).
    rejects(Rule::number, "1 .5");
}

#[test]
fn expressions() {
    for ok in ["1", "-pi / 2", "2 * (1 + 2) * -1", "--1.5e1", "(pi)", "1-2-3", "+1"] {
        accepts(Rule::expr, ok);
    }
    for bad in ["", "1 +", "* 2", "(1", "pie", "1 2"] {
        rejects(Rule::expr, bad);
    }
    assert_eq!(
        children(Rule::expr, "1 + 2 - 3"),
        [Rule::product, Rule::add_op, Rule::product, Rule::add_op, Rule::product]
    );
    assert_eq!(
        children(Rule::product, "2 * 3 / 4"),
        [Rule::unary, Rule::mul_op, Rule::unary, Rule::mul_op, Rule::unary]
    );
    assert_eq!(children(Rule::unary, "- + 2"), [Rule::neg, Rule::neg, Rule::number]);
    accepts(Rule::unary, "pi");
    rejects(Rule::unary, "*");
}

#[test]
fn operators() {
    accepts(Rule::add_op, "+");
    accepts(Rule::add_op, "-");
    rejects(Rule::add_op, "*");
    accepts(Rule::mul_op, "*");
    accepts(Rule::mul_op, "/");
    rejects(Rule::mul_op, "+");
    accepts(Rule::neg, "-");
    accepts(Rule::neg, "+");
    rejects(Rule::neg, "!");
}

#[test]
fn setting() {
    accepts(Rule::setting, "and = min;");
    accepts(Rule::setting, "resolution = 10 * 10 + 1;");
    rejects(Rule::setting, "and = min");
    rejects(Rule::setting, "and min;");
    rejects(Rule::setting, "= min;");
    accepts(Rule::setting_value, "km");
    accepts(Rule::setting_value, "-2.5");
    rejects(Rule::setting_value, "1 km");
    assert_eq!(children(Rule::setting_value, "2"), [Rule::expr]);
    assert_eq!(children(Rule::setting_value, "km"), [Rule::ident]);
}

#[test]
fn variable() {
    accepts(Rule::variable, "input d [0, 5] m { S = tri(0, 0, 1); }");
    accepts(Rule::variable, "output v [-1, 1] m/s default 0 { }");
    accepts(Rule::variable, "input t [-pi, pi] rad {}");
    rejects(Rule::variable, "input d [0, 5] { S = tri(0, 0, 1) }");
    rejects(Rule::variable, "input d [0] { }");
    rejects(Rule::variable, "variable d [0, 1] { }");
    accepts(Rule::var_kind, "input");
    accepts(Rule::var_kind, "output");
    rejects(Rule::var_kind, "inputs");
}

#[test]
fn universe() {
    accepts(Rule::universe, "[0, 5]");
    accepts(Rule::universe, "[ -pi , 2*pi ]");
    rejects(Rule::universe, "[0 5]");
    rejects(Rule::universe, "(0, 5)");
    rejects(Rule::universe, "[0, 5, 6]");
}

#[test]
fn unit() {
    for ok in ["m", "m/s", "rad/s/s", "deg"] {
        accepts(Rule::unit, ok);
    }
    // `default` is a keyword, not a unit; units are atomic.
    assert!(FzlParser::parse(Rule::unit, "default").is_err());
    rejects(Rule::unit, "m / s");
    rejects(Rule::unit, "/s");
}

#[test]
fn default_and_height_and_weight() {
    accepts(Rule::default, "default 0.25");
    accepts(Rule::default, "default -pi/2");
    rejects(Rule::default, "default");
    rejects(Rule::default, "defaults 1");
    accepts(Rule::height, "height 0.8");
    rejects(Rule::height, "height");
    rejects(Rule::height, "height x");
    accepts(Rule::weight, "weight 0.5");
    rejects(Rule::weight, "weight");
}

#[test]
fn terms_and_mfs() {
    accepts(Rule::term_def, "S = trap(0, 0, 1, 2.5) lower trap(0, 0, 1, 2) height 0.8;");
    accepts(Rule::term_def, "P = gauss_uncertain_mean(0.8, 1.2, 0.4);");
    rejects(Rule::term_def, "S = tri(0, 1, 2)");
    rejects(Rule::term_def, "S tri(0, 1, 2);");
    rejects(Rule::term_def, "S = tri(0, 1, 2) lower;");
    accepts(Rule::lower, "lower tri(0, 1, 2) height 0.5");
    rejects(Rule::lower, "lower");
    accepts(Rule::mf, "tri(0, 1, 2)");
    accepts(Rule::mf, "f()");
    accepts(Rule::mf, "gauss(0, 1) height 0.9");
    rejects(Rule::mf, "tri 0, 1, 2");
    rejects(Rule::mf, "tri(0, 1, 2");
    rejects(Rule::mf, "(0, 1)");
    accepts(Rule::args, "1, 2, 3");
    accepts(Rule::args, "1, 2,");
    rejects(Rule::args, ", 1");
    rejects(Rule::args, "1,, 2");
}

#[test]
fn point_arguments() {
    // `discrete`: `(x, y)` points, type-1 or with a `lower` clause.
    accepts(Rule::mf, "discrete((0, 0), (1, 1))");
    accepts(Rule::mf, "discrete((0, 0.5), (1 + 1, -(-1)), (pi, 0),) height 0.9");
    accepts(Rule::term_def, "D = discrete((0, 0), (2, 1)) lower discrete((0, 0), (2, 0.8));");
    accepts(Rule::point, "(0, 1)");
    accepts(Rule::point, "( -1 , 2 * 0.5 )");
    accepts(Rule::point, "((1), (2))");
    rejects(Rule::point, "(1)");
    rejects(Rule::point, "(1, 2, 3)");
    rejects(Rule::point, "(1,)");
    rejects(Rule::point, "1, 2");
    rejects(Rule::mf, "discrete((0, 0) (1, 1))");
    rejects(Rule::mf, "discrete((0, 0), (1, 1)");
    // A point is one `point` pair with two `expr`s; `(x)` stays a number.
    assert_eq!(children(Rule::args, "(0, 1), (2), 3"), [Rule::point, Rule::expr, Rule::expr]);
    assert_eq!(children(Rule::point, "(0, 1)"), [Rule::expr, Rule::expr]);
    // Mixed calls parse (validation refuses them, located).
    accepts(Rule::mf, "tri((0, 1), 2, 3)");
}

#[test]
fn rule_lists() {
    accepts(Rule::rules_list, "rules { }");
    accepts(
        Rule::rules_list,
        "rules { if a is B then c is D; if a is E and f is G then c is H, i is J weight 0.5; }",
    );
    rejects(Rule::rules_list, "rules { if a is B then c is D }");
    rejects(Rule::rules_list, "rules if a is B then c is D;");
    accepts(Rule::rule, "if a is B then c is D;");
    accepts(Rule::rule, "if a is B or e is F then c is D;");
    accepts(Rule::rule, "if (a is B or e is F) and g is not very H then c is D;");
    rejects(Rule::rule, "if (a is B or e is F then c is D;");
    rejects(Rule::rule, "if a is B or then c is D;");
    rejects(Rule::rule, "if a is B and () then c is D;");
    rejects(Rule::rule, "if a is B then;");
    rejects(Rule::rule, "if then c is D;");
    rejects(Rule::rule, "a is B then c is D;");
    accepts(Rule::antecedent, "d_rt is NB");
    accepts(Rule::antecedent, "d_rt is very NB");
    accepts(Rule::antecedent, "d_rt is not somewhat NB");
    rejects(Rule::antecedent, "d_rt NB");
    rejects(Rule::antecedent, "d_rt is");
    accepts(Rule::consequent, "v is F");
    rejects(Rule::consequent, "v = F");
}

#[test]
fn conditions_and_binds_tighter_than_or() {
    use Rule::{conjunction, kw_or};
    // `a or b and c` is `a or (b and c)`: two conjunctions joined by `or`.
    let top = children(Rule::condition, "a is A or b is B and c is C");
    assert_eq!(top, [conjunction, kw_or, conjunction]);
    let second = pair(Rule::condition, "a is A or b is B and c is C").into_inner().nth(2).unwrap();
    let inner: Vec<Rule> = second.into_inner().map(|p| p.as_rule()).collect();
    assert_eq!(inner, [Rule::antecedent, Rule::kw_and, Rule::antecedent]);
    // Parentheses make a nested condition.
    let grouped = pair(Rule::conjunction, "(a is A or b is B) and c is C");
    let inner: Vec<Rule> = grouped.into_inner().map(|p| p.as_rule()).collect();
    assert_eq!(inner, [Rule::condition, Rule::kw_and, Rule::antecedent]);
}

#[test]
fn hedges_are_the_words_before_the_term() {
    use Rule::{hedge, ident, kw_is};
    assert_eq!(children(Rule::antecedent, "x is not very T"), [ident, kw_is, hedge, hedge, ident]);
    // A lone word after `is` is the term, even if it is a hedge's name.
    assert_eq!(children(Rule::antecedent, "x is very"), [ident, kw_is, ident]);
    // Connectives and `is` end the clause.
    accepts(Rule::antecedent, "x is T");
    rejects(Rule::antecedent, "x is T and");
    let c = pair(Rule::condition, "x is T and y is U");
    assert_eq!(c.into_inner().next().unwrap().into_inner().count(), 3);
}

#[test]
fn rule_tables() {
    accepts(Rule::rules_table, "rules (a, b) -> (c, d) {\n  x y\n  u c/d c/d\n}");
    accepts(Rule::rules_table, "rules (a, b) -> c { }");
    rejects(Rule::rules_table, "rules (a, b) c { }");
    rejects(Rule::rules_table, "rules a -> c { }");
    rejects(Rule::rules_table, "rules (a, b) -> (c) {");
    accepts(Rule::names, "a");
    accepts(Rule::names, "a, b ,c");
    rejects(Rule::names, "a,");
    rejects(Rule::names, "");
}

/// The cells of each table line, as the parser sees them.
fn lines(body: &str) -> Vec<Vec<&str>> {
    let p = pair(Rule::table_body, body);
    assert_eq!(p.as_span().end(), body.len(), "table_body stopped early in {body:?}");
    p.into_inner()
        .map(|line| {
            assert_eq!(line.as_rule(), Rule::table_line);
            line.into_inner().map(|c| c.as_str()).collect()
        })
        .collect()
}

#[test]
fn table_body_splits_lines_and_cells() {
    assert_eq!(
        lines("  N Z  P \n S Z/L - Z/R\n"),
        [vec!["N", "Z", "P"], vec!["S", "Z/L", "-", "Z/R"], vec![]]
    );
    // Comments are gaps; `/` inside a cell is not a comment start.
    assert_eq!(
        lines("N /* c */ Z // N Z\nS a/b//x\nM /*x*/P"),
        [vec!["N", "Z"], vec!["S", "a/b"], vec!["M", "P"]]
    );
    // A block comment over several lines ends the line.
    assert_eq!(lines("a /* 1\n 2 */ b"), [vec!["a"], vec!["b"]]);
    // Tabs, carriage returns and a BOM are blanks.
    assert_eq!(lines("a\tb\r\nc"), [vec!["a", "b"], vec!["c"]]);
    assert_eq!(lines(""), [Vec::<&str>::new()]);
}

#[test]
fn table_body_stops_at_the_brace() {
    // `}` ends the body, also inside what would be a cell.
    let p = pair(Rule::table_body, "a b}c");
    assert_eq!(p.as_str(), "a b");
    // An unterminated block comment is not a gap: the body ends before it.
    let p = pair(Rule::table_body, "a /* b");
    assert_eq!(p.as_str(), "a ");
    // A `}` in a comment does not end it.
    assert_eq!(lines("a // }\nb /* } */ c"), [vec!["a"], vec!["b", "c"]]);
}

#[test]
fn table_line_and_cell() {
    accepts(Rule::table_line, "  a  b/c  // note");
    rejects(Rule::table_line, "a\nb");
    accepts(Rule::cell, "Z/-");
    accepts(Rule::cell, "é");
    rejects(Rule::cell, "");
    rejects(Rule::cell, "a b");
    rejects(Rule::cell, "a}");
    rejects(Rule::cell, "//x");
}

#[test]
fn controller_and_file() {
    accepts(Rule::controller, "controller c { and = min; input x [0, 1] { A = tri(0, 0, 1); } }");
    accepts(Rule::controller, "controller c { }");
    rejects(Rule::controller, "controller { }");
    rejects(Rule::controller, "controller c { x }");
    rejects(Rule::controller, "controller c");
    accepts(Rule::file, "// header\ncontroller c { /* body */ }\n");
    accepts(Rule::file, "\u{feff}controller c {}");
    rejects(Rule::file, "controller c {} controller d {}");
    rejects(Rule::file, "controller c {} /* unterminated");
    rejects(Rule::file, "");
    assert_eq!(children(Rule::file, "controller c {}"), [Rule::controller, Rule::EOI]);
}

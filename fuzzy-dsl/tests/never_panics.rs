//! `check` never panics, whatever the input, and whatever it accepts has
//! finite parameters.

use fuzzy_dsl::shapes::Param;
use fuzzy_dsl::validate::check;
use proptest::prelude::*;

const VALID: &str = r#"// a valid spec
controller p {
    and = product;
    algorithm = ekm;
    input d [0, 5] m {
        S = trap(0, 0, 1, 2.5) lower trap(0, 0, 1, 2) height 0.8;
        M = tri(1, 2.5, 4) lower tri(1.5, 2.5, 3.5) height 0.8;
        B = discrete((2.5, 0), (4, 1), (5, 1)) lower discrete((2.5, 0), (4, 0.7), (5, 0.9));
    }
    input t [-pi, pi] rad {
        N = gauss_uncertain_sigma(-1, 0.3, 0.5);
        Z = gauss(0, 0.4) lower gauss(0, 0.3) height 0.9;
        P = gauss_uncertain_mean(0.8, 1.2, 0.4);
    }
    output v [0, 0.5] m/s default 0 { Z = tri(0, 0, 0.2); F = trap(0.1, 0.3, 0.5, 0.5); }
    output w [-1, 1] { L = tri(-1, -1, 1); R = tri(-1, 1, 1); }
    rules (d, t) -> (v, w) {
            N    Z    P     // columns
        S   Z/L  Z/-  Z/R
        M   F/L  -    F/R
        B   F/L  F/-  F/R
    }
    rules {
        if d is M and t is Z then v is F, w is L weight 0.5;
    }
}
"#;

/// Every number in an accepted model is finite.
fn assert_finite(src: &str) {
    let Ok(checked) = check("p.fzl", src) else {
        return;
    };
    let m = &checked.model;
    for v in m.inputs.iter().chain(&m.outputs) {
        assert!(v.universe.lo.is_finite() && v.universe.hi.is_finite());
        assert!(v.default.is_none_or(f64::is_finite));
        for t in &v.terms {
            for mf in [t.set.upper, t.set.lower] {
                // Every field of whatever shape, from the registry.
                let mut params = Vec::new();
                mf.fields(|_, value| match value {
                    Param::Number(v) => params.push(v),
                    Param::Points(points) => {
                        params.extend(points.iter().flat_map(|&(x, y)| [x, y]))
                    }
                });
                assert!(params.iter().all(|p| p.is_finite()), "{mf:?}");
            }
        }
    }
    assert!(m.rules.iter().all(|r| r.weight.is_finite() && r.weight > 0.0));
}

#[test]
fn the_valid_spec_is_valid() {
    let c = check("p.fzl", VALID).expect("valid");
    assert_eq!(c.model.rules.len(), 9);
    assert_finite(VALID);
}

/// Characters and strings that tend to break parsers and number handling.
fn piece() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<char>().prop_map(|c| c.to_string()),
        Just("\t".to_string()),
        Just("\n".to_string()),
        Just("é".to_string()),
        Just("\u{1F600}".to_string()),
        Just("\u{200B}".to_string()),
        Just("1e999".to_string()),
        Just("-1e-400".to_string()),
        Just("99999999999999999999999999".to_string()),
        Just("0/0".to_string()),
        Just("((((".to_string()),
        Just("}".to_string()),
        Just("/*".to_string()),
        Just("//".to_string()),
    ]
}

#[derive(Debug, Clone)]
enum Edit {
    Insert(usize, String),
    Delete(usize, usize),
    Replace(usize, String),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), piece()).prop_map(|(i, s)| Edit::Insert(i, s)),
        (any::<usize>(), 1usize..8).prop_map(|(i, n)| Edit::Delete(i, n)),
        (any::<usize>(), piece()).prop_map(|(i, s)| Edit::Replace(i, s)),
    ]
}

fn apply(src: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<String> = src.chars().map(String::from).collect();
    for e in edits {
        let n = chars.len().max(1);
        match e {
            Edit::Insert(i, s) => chars.insert(i % (n + 1).min(chars.len() + 1), s.clone()),
            Edit::Delete(i, k) => {
                let start = i % n;
                let end = (start + k).min(chars.len());
                chars.drain(start.min(end)..end);
            }
            Edit::Replace(i, s) => {
                if !chars.is_empty() {
                    chars[i % n] = s.clone();
                }
            }
        }
    }
    chars.concat()
}

/// The spec's tokens (words, numbers, punctuation), whitespace kept apart.
fn tokens(src: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for c in src.chars() {
        let word = c.is_alphanumeric() || c == '_' || c == '.';
        match out.last_mut() {
            Some(last)
                if word && last.chars().all(|l| l.is_alphanumeric() || l == '_' || l == '.') =>
            {
                last.push(c)
            }
            _ => out.push(c.to_string()),
        }
    }
    out
}

const TOKENS: [&str; 20] = [
    "controller",
    "input",
    "output",
    "rules",
    "if",
    "is",
    "and",
    "then",
    "weight",
    "lower",
    "height",
    "default",
    "pi",
    "->",
    "-",
    "/",
    ";",
    "{",
    "}",
    "1e308",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_strings(s in "\\PC{0,200}") {
        assert_finite(&s);
    }

    #[test]
    fn byte_level_mutations(edits in prop::collection::vec(edit(), 1..6)) {
        assert_finite(&apply(VALID, &edits));
    }

    #[test]
    fn token_level_mutations(
        ops in prop::collection::vec((any::<usize>(), 0usize..3, any::<usize>()), 1..5)
    ) {
        let mut toks = tokens(VALID);
        for (i, op, k) in ops {
            let i = i % toks.len();
            match op {
                0 => { toks.remove(i); }
                1 => toks.insert(i, TOKENS[k % TOKENS.len()].to_string()),
                _ => { let j = k % toks.len(); toks.swap(i, j); }
            }
            if toks.is_empty() { break; }
        }
        assert_finite(&toks.concat());
    }
}

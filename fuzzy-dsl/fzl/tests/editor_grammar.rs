//! The VS Code grammar (`editors/vscode/syntaxes/fzl.tmLanguage.json`)
//! highlights every shape of the registry: its list of shape names is
//! written out by hand, so this test keeps it from falling behind.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::shapes::ShapeKind;
use serde_json::Value;

const GRAMMAR: &str = include_str!("../../../editors/vscode/syntaxes/fzl.tmLanguage.json");

/// Every `match` regex of the grammar, depth first.
fn matches(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::Object(map) => {
            for (k, v) in map {
                match (k.as_str(), v) {
                    ("match", Value::String(s)) => out.push(s.clone()),
                    _ => matches(v, out),
                }
            }
        }
        Value::Array(items) => items.iter().for_each(|v| matches(v, out)),
        Value::Null | Value::Bool(_) | Value::Number(_) | Value::String(_) => {}
    }
}

#[test]
fn the_editor_grammar_lists_every_shape() {
    let grammar: Value = serde_json::from_str(GRAMMAR).unwrap();
    let mut regexes = Vec::new();
    matches(&grammar, &mut regexes);
    let shapes = regexes.iter().find(|r| r.contains("gauss_uncertain_mean")).unwrap();
    let inner = shapes.split_once("\\b(").unwrap().1.split_once(')').unwrap().0;
    let listed: Vec<&str> = inner.split('|').collect();
    for k in ShapeKind::ALL {
        assert!(listed.contains(&k.keyword()), "`{}` is not highlighted: {shapes}", k.keyword());
    }
    assert_eq!(listed.len(), ShapeKind::ALL.len(), "{listed:?}");
}

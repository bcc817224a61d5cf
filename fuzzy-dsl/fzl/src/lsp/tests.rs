//! The server driven through [`Server::handle`]: features on a small spec,
//! and random edit sequences that must never panic.

#![allow(clippy::unwrap_used)]

use lsp_server::{Message, Notification, Request, RequestId};
use proptest::prelude::*;
use serde_json::{Value, json};

use super::Server;

const URI: &str = "file:///t/spec.fzl";

/// Rows `a`, columns `b`; cell `y/z`. `Hx` in the second row is unknown.
const SPEC: &str = "controller c {
    and = min;
    input a [0, 1] m { L = tri(0, 0, 1); H = tri(0, 1, 1) lower tri(0.5, 1, 1) height 0.5; }
    input b [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    output y [0, 1] { Lo = tri(0, 0, 1); Hi = tri(0, 1, 1); }
    output z [0, 1] { Zero = tri(0, 0, 1); One = tri(0, 1, 1); }
    rules (a, b) -> (y, z) {
          L        H
       L  Lo/Zero  Lo/One
       H  Hi/One   Hx/One
    }
}
";

fn open(server: &mut Server, text: &str) -> Vec<Message> {
    let params =
        json!({"textDocument": {"uri": URI, "languageId": "fzl", "version": 1, "text": text}});
    server.handle(Message::Notification(Notification::new("textDocument/didOpen".into(), params)))
}

fn change(server: &mut Server, text: &str) -> Vec<Message> {
    let params =
        json!({"textDocument": {"uri": URI, "version": 2}, "contentChanges": [{"text": text}]});
    server.handle(Message::Notification(Notification::new("textDocument/didChange".into(), params)))
}

fn diagnostics(out: &[Message]) -> Vec<Value> {
    let [Message::Notification(n)] = out else { panic!("expected one notification: {out:?}") };
    assert_eq!(n.method, "textDocument/publishDiagnostics");
    n.params["diagnostics"].as_array().unwrap().clone()
}

/// The 0-based line and UTF-16 column of the `k`-th byte of `text`
/// (ASCII-only text in these tests, so bytes are columns).
fn pos(text: &str, k: usize) -> Value {
    let line = text[..k].matches('\n').count();
    let col = k - text[..k].rfind('\n').map_or(0, |i| i + 1);
    json!({"line": line, "character": col})
}

fn request(server: &mut Server, method: &str, params: Value) -> Value {
    let out =
        server.handle(Message::Request(Request::new(RequestId::from(1), method.into(), params)));
    let [Message::Response(r)] = &out[..] else { panic!("expected one response") };
    r.response_result.clone().unwrap()
}

fn at(server: &mut Server, method: &str, text: &str, k: usize) -> Value {
    request(server, method, json!({"textDocument": {"uri": URI}, "position": pos(text, k)}))
}

fn labels(v: &Value) -> Vec<String> {
    v.as_array().unwrap().iter().map(|i| i["label"].as_str().unwrap().to_string()).collect()
}

#[test]
fn unknown_cell_term_is_located_and_fixed() {
    let mut s = Server::default();
    let d = diagnostics(&open(&mut s, SPEC));
    assert_eq!(d.len(), 1, "{d:?}");
    let k = SPEC.find("Hx").unwrap();
    assert_eq!(d[0]["range"]["start"], pos(SPEC, k));
    assert_eq!(d[0]["range"]["end"], pos(SPEC, k + 2));
    assert_eq!(d[0]["severity"], 1);
    let msg = d[0]["message"].as_str().unwrap();
    assert!(
        msg.contains("unknown term `Hx` of output `y`") && msg.contains("did you mean `Hi`"),
        "{msg}"
    );
    let fixed = SPEC.replace("Hx", "Hi");
    assert!(diagnostics(&change(&mut s, &fixed)).is_empty());
}

#[test]
fn warnings_are_warnings_with_related_places() {
    let mut s = Server::default();
    // `Zero` never concluded: a warning. `a` declared twice: an error that
    // names the first declaration's place.
    let text = SPEC.replace("Hx", "Hi").replace("Lo/Zero", "Lo/One");
    let d = diagnostics(&open(&mut s, &text));
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0]["severity"], 2);
    let dup = text.replace("input b [0, 1]", "input a [0, 1]");
    let d = diagnostics(&change(&mut s, &dup));
    let twice =
        d.iter().find(|d| d["message"].as_str().unwrap().contains("already declared")).unwrap();
    let first = text.find("input a").unwrap() + "input ".len();
    assert_eq!(twice["relatedInformation"][0]["location"]["range"]["start"], pos(&dup, first));
}

#[test]
fn a_contradiction_points_at_the_other_rule() {
    let mut s = Server::default();
    let text = SPEC
        .replace("Hx", "Hi")
        .replace("    }\n}\n", "    }\n    rules { if a is L and b is L then y is Hi; }\n}\n");
    let d = diagnostics(&open(&mut s, &text));
    let c = d.iter().find(|d| d["message"].as_str().unwrap().contains("contradictory")).unwrap();
    let (cell, rule) = (text.find("Lo/Zero").unwrap(), text.find("if a is L").unwrap());
    let related = &c["relatedInformation"][0]["location"]["range"]["start"];
    let here = &c["range"]["start"];
    // One of the two is flagged, and the related place is the other.
    assert!(
        (here == &pos(&text, rule) && related == &pos(&text, cell))
            || (here == &pos(&text, cell) && related == &pos(&text, rule)),
        "{c}"
    );
}

#[test]
fn completion_in_cells_headers_and_rules() {
    let mut s = Server::default();
    open(&mut s, SPEC);
    // Second part of a cell: the terms of `z` and `-`.
    let k = SPEC.find("Lo/One").unwrap() + 3;
    assert_eq!(labels(&at(&mut s, "textDocument/completion", SPEC, k)), ["Zero", "One", "-"]);
    // First part: the terms of `y`.
    let k = SPEC.find("Hi/One").unwrap();
    assert_eq!(labels(&at(&mut s, "textDocument/completion", SPEC, k)), ["Lo", "Hi", "-"]);
    // A row label: terms of `a`; the header: terms of `b`.
    let k = SPEC.find("       H  Hi").unwrap() + 7;
    assert_eq!(labels(&at(&mut s, "textDocument/completion", SPEC, k)), ["L", "H"]);
    // While typing a list rule that does not parse: last good names.
    let typing = SPEC.replace("    }\n}\n", "    }\n    rules { if a is L then z is \n}\n");
    change(&mut s, &typing);
    let k = typing.find("z is ").unwrap() + 5;
    assert_eq!(labels(&at(&mut s, "textDocument/completion", &typing, k)), ["Zero", "One"]);
    let k = typing.find(" then").unwrap() + 6;
    assert_eq!(labels(&at(&mut s, "textDocument/completion", &typing, k)), ["y", "z"]);
    // Shapes with snippets after `=`.
    let shape = SPEC.replace("L = tri(0, 0, 1); H = tri(0, 1, 1); }\n    output", "L = ");
    change(&mut s, &shape);
    let items = at(&mut s, "textDocument/completion", &shape, shape.find("L = ").unwrap() + 4);
    let tri = items.as_array().unwrap().iter().find(|i| i["label"] == "tri").unwrap();
    assert_eq!(tri["insertText"], "tri(${1:a}, ${2:b}, ${3:c})");
    assert_eq!(tri["insertTextFormat"], 2);
    // The point-list shape, from the same registry, with a two-point snippet.
    let discrete = items.as_array().unwrap().iter().find(|i| i["label"] == "discrete").unwrap();
    assert_eq!(discrete["insertText"], "discrete((${1:x1}, ${2:y1}), (${3:x2}, ${4:y2}))");
}

#[test]
fn hover_definition_references() {
    let mut s = Server::default();
    let text = SPEC.replace("Hx", "Hi");
    open(&mut s, &text);
    // A cell: its rule.
    let cell = text.find("Lo/One").unwrap();
    let h = at(&mut s, "textDocument/hover", &text, cell + 4);
    let v = h["contents"]["value"].as_str().unwrap();
    assert!(v.starts_with("**rule** `if a is L and b is H then y is Lo, z is One`"), "{v}");
    // A list rule with `or`, parentheses and hedges: its words as written.
    let list = text.replace(
        "    }\n}\n",
        "    }\n    rules { if (a is very L or b is not H) and a is H then y is Lo; }\n}\n",
    );
    change(&mut s, &list);
    let k = list.find("very L").unwrap() + 5;
    let v = at(&mut s, "textDocument/hover", &list, k)["contents"]["value"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(v.contains("`if (a is very L or b is not H) and a is H then y is Lo`"), "{v}");
    change(&mut s, &text);
    // A term with a lower MF: both MFs and the FOU. Term H of `a` has
    // upper tri(0, 1, 1), lower tri(0.5, 1, 1) height 0.5 on [0, 1]: UMF area
    // 1/2, LMF area 0.5·0.5/2 = 0.125, FOU area 0.375 (75 % of the UMF's).
    let def = text.find("H = tri(0, 1, 1) lower").unwrap();
    let v = at(&mut s, "textDocument/hover", &text, def)["contents"]["value"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(v.contains("upper MF: `tri(a = 0, b = 1, c = 1)`"), "{v}");
    assert!(v.contains("lower MF: `tri(a = 0.5, b = 1, c = 1) height 0.5`"), "{v}");
    assert!(v.contains("FOU: area 0.375 of the upper MF's 0.5 (75 %)"), "{v}");
    assert!(v.contains("used 1 time"), "{v}");
    // A setting.
    let v = at(&mut s, "textDocument/hover", &text, text.find("and =").unwrap());
    assert!(v["contents"]["value"].as_str().unwrap().contains("`min`, `product`"));
    // Definition from a cell part to the term of the right output.
    let d = at(&mut s, "textDocument/definition", &text, cell + 3);
    let one = text.find("One = tri").unwrap();
    assert_eq!(d["range"]["start"], pos(&text, one));
    // References of `One` of `z`: its definition and three cells.
    let params = json!({"textDocument": {"uri": URI}, "position": pos(&text, one), "context": {"includeDeclaration": true}});
    assert_eq!(request(&mut s, "textDocument/references", params).as_array().unwrap().len(), 4);
}

#[test]
fn symbols_and_formatting() {
    let mut s = Server::default();
    let text = SPEC.replace("Hx", "Hi");
    open(&mut s, &text);
    let syms =
        request(&mut s, "textDocument/documentSymbol", json!({"textDocument": {"uri": URI}}));
    let c = &syms[0];
    assert_eq!(c["name"], "c");
    let names: Vec<&str> =
        c["children"].as_array().unwrap().iter().map(|s| s["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["and", "a", "b", "y", "z", "rules (a, b) -> (y, z)"]);
    assert_eq!(c["children"][1]["children"][1]["name"], "H");
    let edits = request(
        &mut s,
        "textDocument/formatting",
        json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}}),
    );
    let formatted = fuzzy_dsl::format::format(&text).unwrap();
    assert_ne!(formatted, text);
    assert_eq!(edits[0]["newText"], formatted.as_str());
}

#[test]
fn a_syntax_error_is_located_and_features_degrade() {
    let mut s = Server::default();
    let text = "controller c {\n    input x [0, 1] { A = tri(0, 0, 1) }\n}\n";
    let d = diagnostics(&open(&mut s, text));
    assert_eq!(d.len(), 1);
    assert_eq!(d[0]["range"]["start"], pos(text, text.find(" }").unwrap() + 1));
    assert_eq!(at(&mut s, "textDocument/hover", text, 30), Value::Null);
    assert_eq!(
        request(
            &mut s,
            "textDocument/formatting",
            json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}})
        ),
        Value::Null
    );
}

/// One edit: replace bytes `[a, b)` (as fractions of the length) by text
/// made of pieces of the language.
fn edit() -> impl Strategy<Value = (f64, f64, String)> {
    let piece = prop::sample::select(vec![
        "{", "}", "(", ")", ";", ",", "/", "-", "->", "=", " ", "\n", "//", "/*", "*/", "is", "if",
        "then", "and", "rules", "input", "output", "lower", "height", "tri(", "Z", "M/F", "θ", "𝜃",
        "1.5", "-pi", "\t", "é",
    ]);
    (0.0..=1.0f64, 0.0..=0.05f64, prop::collection::vec(piece, 0..6).prop_map(|v| v.concat()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,200}", line in 0u32..6, character in 0u32..80) {
        let mut s = Server::default();
        prop_assert_eq!(open(&mut s, &text).len(), 1);
        let p = json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": character}});
        for m in ["textDocument/hover", "textDocument/completion", "textDocument/definition"] {
            request(&mut s, m, p.clone());
        }
        request(&mut s, "textDocument/documentSymbol", json!({"textDocument": {"uri": URI}}));
    }

    #[test]
    fn random_edits_never_panic(edits in prop::collection::vec(edit(), 1..12), probes in prop::collection::vec((0u32..90, 0u32..60), 4)) {
        let base = include_str!("../../../../specs/flc_rt.fzl");
        let mut s = Server::default();
        open(&mut s, base);
        let mut text = base.to_string();
        for (at_frac, len_frac, insert) in edits {
            let mut a = (at_frac * text.len() as f64) as usize;
            while !text.is_char_boundary(a) { a -= 1; }
            let mut b = (a + (len_frac * text.len() as f64) as usize).min(text.len());
            while !text.is_char_boundary(b) { b -= 1; }
            text.replace_range(a..b.max(a), &insert);
            let out = change(&mut s, &text);
            prop_assert_eq!(out.len(), 1);
            for &(line, character) in &probes {
                let p = json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": character}});
                for m in ["textDocument/hover", "textDocument/completion", "textDocument/definition"] {
                    request(&mut s, m, p.clone());
                }
                let mut r = p.clone();
                r["context"] = json!({"includeDeclaration": true});
                request(&mut s, "textDocument/references", r);
            }
            request(&mut s, "textDocument/documentSymbol", json!({"textDocument": {"uri": URI}}));
            request(&mut s, "textDocument/formatting", json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}}));
        }
    }
}

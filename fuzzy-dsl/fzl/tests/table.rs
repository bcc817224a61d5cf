//! `fzl table`: the paper controllers' rule tables as the paper prints them
//! (Tables 1 and 2), in text and Markdown, and list rules regrouped into
//! tables where they test exactly two inputs (snapshots: read them before
//! accepting).
#![allow(clippy::unwrap_used)]

use std::process::Command;

fn table(file: &str, markdown: bool) -> String {
    let mut args = vec!["table", file];
    if markdown {
        args.push("--markdown");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_fzl")).args(&args).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

const SPECS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs");

#[test]
fn paper_tables() {
    insta::assert_snapshot!("flc_rt_text", table(&format!("{SPECS}/flc_rt.fzl"), false));
    insta::assert_snapshot!("flc_ro_text", table(&format!("{SPECS}/flc_ro.fzl"), false));
    insta::assert_snapshot!("flc_rt_markdown", table(&format!("{SPECS}/flc_rt.fzl"), true));
}

#[test]
fn list_rules_in_table_form() {
    let f = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/three_inputs.fzl");
    insta::assert_snapshot!("three_inputs_text", table(f, false));
    insta::assert_snapshot!("three_inputs_markdown", table(f, true));
}

/// A group whose rules use `or` or hedges cannot be a grid: it is a list,
/// each rule as written; a group of plain conjunctions stays a table.
#[test]
fn rules_with_or_or_hedges_are_a_list() {
    use fuzzy_dsl::Spec;
    use fuzzy_dsl::view::table::{Style, render};
    let head = "controller t {
    input a [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
    input b [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
    output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    rules { if a is S and b is S then y is L; ";
    let or = Spec::from_source("t.fzl", &format!("{head}if a is B or b is B then y is H; }} }}"))
        .unwrap();
    assert_eq!(
        render(or.model(), Style::Text),
        "t: rules\n  if a is S and b is S then y is L\n  if a is B or b is B then y is H\n"
    );
    let very =
        Spec::from_source("t.fzl", &format!("{head}if a is very B and b is B then y is H; }} }}"))
            .unwrap();
    assert_eq!(
        render(very.model(), Style::Markdown),
        "t: rules\n- `if a is S and b is S then y is L`\n- `if a is very B and b is B then y is H`\n"
    );
    let plain =
        Spec::from_source("t.fzl", &format!("{head}if a is B and b is B then y is H; }} }}"))
            .unwrap();
    assert!(render(plain.model(), Style::Text).starts_with("t: rules (a, b) -> (y)\n"));
}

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

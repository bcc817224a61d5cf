//! `fzl --help` and every subcommand's help, snapshot-tested (read the
//! snapshots in `tests/snapshots/` before accepting a change).
#![allow(clippy::unwrap_used)]

use std::process::Command;

fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_fzl")).args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn top_level_help() {
    insta::assert_snapshot!("fzl", help(&["--help"]));
}

#[test]
fn subcommand_help() {
    for cmd in ["check", "eval", "plot", "export", "table", "fmt", "import", "fou"] {
        insta::assert_snapshot!(format!("fzl_{cmd}"), help(&[cmd, "--help"]));
    }
}

#[test]
fn usage_errors_list_the_valid_choices_and_exit_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_fzl"))
        .args(["export", "x.fzl", "--to", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("[possible values: fll, fcl]"), "{err}");
    let out = Command::new(env!("CARGO_BIN_EXE_fzl")).args(["frobnicate"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("unrecognized subcommand 'frobnicate'"), "{err}");
}

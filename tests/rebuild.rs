//! Editing a spec rebuilds the controller: a scratch crate outside the
//! workspace (in the system temp dir) uses `controller!` on its own
//! `spec.fzl`; it is built and run with `cargo run --offline`, the spec's
//! output default is edited, and the rerun must print the new value without
//! touching any Rust file (cargo sees the spec through the `include_str!` the
//! macro emits). The scratch crate has its own target directory under this
//! workspace's target directory, so reruns are incremental.
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

const MAIN: &str = r#"
fuzzy_macros::controller!(C = "../spec.fzl");
fn main() {
    // NaN fires no rule: the output is its default.
    println!("{}", C::infer(f64::NAN).y);
}
"#;

fn spec(default: &str) -> String {
    format!(
        "controller c {{
    input x [0, 1] {{ L = tri(0, 0, 1); H = tri(0, 1, 1); }}
    output y [0, 1] default {default} {{ L = tri(0, 0, 1); H = tri(0, 1, 1); }}
    rules {{ if x is L then y is L; if x is H then y is H; }}
}}
"
    )
}

fn run(dir: &Path, target: &Path) -> String {
    let out = Command::new(env!("CARGO"))
        .args(["run", "--offline", "--quiet"])
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .env_remove("RUSTFLAGS")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap().trim().to_string()
}

#[test]
fn editing_the_spec_changes_the_built_controller() {
    let root = integration_tests::workspace_root();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
        .join("rebuild-check");
    let dir = std::env::temp_dir().join(format!("fzl-rebuild-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("src")).unwrap();
    let dep = |name: &str| format!("{}", root.join(name).display()).replace('\\', "/");
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[package]\nname = \"fzl-rebuild\"\nversion = \"0.0.0\"\nedition = \"2024\"\n\n\
             [dependencies]\nfuzzy-dsl = {{ path = \"{}\", default-features = false }}\n\
             fuzzy-macros = {{ path = \"{}\" }}\n\n[workspace]\n",
            dep("fuzzy-dsl"),
            dep("fuzzy-macros")
        ),
    )
    .unwrap();
    // The workspace's lock file: the same (already downloaded) versions.
    std::fs::copy(root.join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
    std::fs::write(dir.join("src/main.rs"), MAIN).unwrap();
    std::fs::write(dir.join("spec.fzl"), spec("0.25")).unwrap();
    assert_eq!(run(&dir, &target), "0.25");
    // Make sure the edit is newer than the first build's fingerprint.
    std::thread::sleep(std::time::Duration::from_millis(1100));
    std::fs::write(dir.join("spec.fzl"), spec("0.75")).unwrap();
    assert_eq!(run(&dir, &target), "0.75");
    std::fs::remove_dir_all(&dir).ok();
}

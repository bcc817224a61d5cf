//! Detects the generated controllers: when `src/controllers/generated.rs`
//! exists (it holds the `fuzzy_macros::controller!` invocations for
//! `specs/flc_rt.fzl` and `specs/flc_ro.fzl`), the crate is built with
//! `cfg(has_generated)` and uses them by default.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(has_generated)");
    println!("cargo::rerun-if-changed=src/controllers/generated.rs");
    println!("cargo::rerun-if-changed=src/controllers");
    if std::path::Path::new("src/controllers/generated.rs").exists() {
        println!("cargo::rustc-cfg=has_generated");
    }
}

//! Workspace-level tests of the `.fzl` code generator: the paper controllers
//! compiled by `fuzzy_macros::controller!`, shared by the test binaries and
//! the benchmarks, and helpers to load the same specs in the interpreter.
//!
//! The tests live beside this file (`[[test]]` targets in `Cargo.toml`):
//! `snapshots.rs` (generated code), `ui.rs` (compile-fail specs),
//! `differential.rs` (generated vs interpreter), `alloc.rs` (no
//! allocation), `reference.rs` (PyIT2FLS, generated side), `rebuild.rs`
//! (editing a spec rebuilds the controller).

use std::path::PathBuf;

use fuzzy_dsl::Spec;

fuzzy_macros::controller!(pub FlcRt = "../specs/flc_rt.fzl");
fuzzy_macros::controller!(pub FlcRo = "../specs/flc_ro.fzl");
fuzzy_macros::controller!(
    pub FlcRtCentroid = "../specs/flc_rt.fzl",
    type_reduction = centroid,
    resolution = 101
);

fuzzy_macros::controller!(
    pub FlcRtExhaustive = "../specs/flc_rt.fzl",
    algorithm = exhaustive
);

fuzzy_macros::controller!(pub FlcRtF32 = "../specs/flc_rt.fzl", precision = f32);

fuzzy_macros::controller!(
    pub FlcRtExhaustiveF32 = "../specs/flc_rt.fzl",
    algorithm = exhaustive,
    precision = f32
);

/// The workspace root (the parent of this crate's directory).
pub fn workspace_root() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(PathBuf::from).unwrap_or(here)
}

/// A spec of the workspace (`specs/flc_rt.fzl`) loaded in the interpreter.
///
/// # Panics
/// If the spec cannot be read or is invalid (the message is rendered).
pub fn interpreter(relative: &str) -> Spec {
    Spec::from_file(workspace_root().join(relative)).unwrap_or_else(|e| panic!("{e}"))
}

/// `interpreter(relative)` with the settings changed as by
/// `controller!(…, key = value, …)`.
///
/// # Panics
/// If the spec is invalid or a setting is not accepted.
pub fn interpreter_with(relative: &str, overrides: &[(&str, &str)]) -> Spec {
    let spec = interpreter(relative);
    let mut s = spec.model().settings;
    for (k, v) in overrides {
        fuzzy_dsl::validate::settings::apply_text(&mut s, k, v).unwrap_or_else(|e| panic!("{e}"));
    }
    spec.with_settings(s)
}

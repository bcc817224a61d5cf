//! What cannot be derived from the shape registry (`fuzzy_dsl::shapes`) is
//! checked against it: every registered `.fzl` function has its row in the
//! shape table of `docs/shapes/README.md`, a term in `docs/shapes/shapes.fzl`
//! and its plot, and is listed in the README; every FuzzyLite term the
//! registry imports is listed where the README and the FLL importer's docs
//! name them. Each failure names the missing entry.

use std::path::Path;

use fuzzy_dsl::shapes::ShapeKind;

fn read(path: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn every_shape_is_documented_and_plotted() {
    let table = read("docs/shapes/README.md");
    let plots = read("docs/shapes/shapes.fzl");
    let readme = read("README.md");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/shapes");
    let mut missing = Vec::new();
    for k in ShapeKind::ALL {
        let kw = k.keyword();
        if !table.contains(&format!("| `{kw}(")) {
            missing.push(format!("docs/shapes/README.md: a table row `| `{kw}(…)` |`"));
        }
        if !plots.contains(&format!(" {kw}(")) {
            missing.push(format!("docs/shapes/shapes.fzl: a term using `{kw}(…)`"));
        }
        if !root.join(format!("shapes_{kw}.svg")).exists() {
            missing
                .push(format!("docs/shapes/shapes_{kw}.svg (`fzl plot docs/shapes/shapes.fzl`)"));
        }
        if !readme.contains(&format!("`{kw}(")) {
            missing.push(format!("README.md: `{kw}(…)` in the list of shapes"));
        }
    }
    assert!(missing.is_empty(), "missing:\n{}", missing.join("\n"));
}

#[test]
fn every_fll_term_is_listed() {
    let readme = read("README.md");
    let importer = read("fuzzy-dsl/src/interop/fll_import.rs");
    let mut missing = Vec::new();
    for k in ShapeKind::ALL {
        let Some(fll) = k.spec().fll else { continue };
        if !readme.contains(&format!("`{fll}`")) && !readme.contains(&format!("`{fll} ")) {
            missing.push(format!("README.md: `{fll}` in the terms `fzl import` reads"));
        }
        if !importer.contains(&format!("`{fll}`")) && !importer.contains(&format!("`{fll} ")) {
            missing.push(format!("fuzzy-dsl/src/interop/fll_import.rs docs: `{fll}`"));
        }
    }
    assert!(missing.is_empty(), "missing:\n{}", missing.join("\n"));
}

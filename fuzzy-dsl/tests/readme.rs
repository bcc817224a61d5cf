//! The README's tutorial spec stays valid and does what the README says.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_dsl::Spec;

/// The code block of the README that follows the line `marker`.
fn block_after(marker: &str) -> String {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md"))
        .expect("README.md");
    let start = readme.find(marker).expect(marker) + marker.len();
    let end = start + readme[start..].find("```").expect("end of block");
    readme[start..end].to_string()
}

#[test]
fn tutorial_spec_is_valid_and_heats_when_cold() {
    let src = block_after("// src/heater.fzl\n");
    let spec = Spec::from_source("heater.fzl", &src).unwrap_or_else(|e| panic!("{e}"));
    assert!(spec.warnings().is_empty(), "{}", spec.warnings());
    let power = |e: f64| spec.eval(&[e]).unwrap()[0];
    // Cold → High power, Ok → Mid, Hot → Low; symmetric terms give 50 at 0.
    assert!(power(-4.0) > 75.0 && power(4.0) < 25.0);
    assert!((power(0.0) - 50.0).abs() < 1e-9, "{}", power(0.0));
    assert!(power(-1.0) > power(0.0) && power(0.0) > power(1.0));
}

//! The generated code of both paper controllers, formatted with prettyplease
//! (`tests/snapshots/snapshots__*.snap`). These snapshots are documentation:
//! they show exactly what `controller!(pub FlcRt = "specs/flc_rt.fzl")` expands
//! to (minus the `include_str!` line, whose path depends on the machine).
//! Review changes with `cargo insta review`.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::codegen::{Options, generate_pretty};

fn generated(relative: &str, type_name: &str) -> String {
    let spec = integration_tests::interpreter(relative);
    generate_pretty(spec.model(), &Options::new(type_name).spec_path(relative)).unwrap()
}

#[test]
fn flc_rt_generated_code() {
    insta::assert_snapshot!("flc_rt", generated("specs/flc_rt.fzl", "FlcRt"));
}

#[test]
fn flc_ro_generated_code() {
    insta::assert_snapshot!("flc_ro", generated("specs/flc_ro.fzl", "FlcRo"));
}

#[test]
fn flc_rt_centroid_generated_code_is_the_centroid_pipeline() {
    let spec = integration_tests::interpreter_with(
        "specs/flc_rt.fzl",
        &[("type_reduction", "centroid"), ("resolution", "11")],
    );
    let code = generate_pretty(spec.model(), &Options::new("FlcRtCentroid")).unwrap();
    insta::assert_snapshot!("flc_rt_centroid11", code);
}

#[test]
fn connectives_generated_code() {
    // Every rule-condition construct: `or`, parentheses, `not`, the four
    // hedges, weights, the activation threshold, midpoint sampling.
    insta::assert_snapshot!(
        "connectives_it2",
        generated("specs/examples/connectives_it2.fzl", "Connectives")
    );
}

#[test]
fn tipper_bisector_generated_code() {
    // A type-1 controller defuzzified by `bisector`.
    let spec = integration_tests::interpreter_with(
        "specs/examples/tipper_t1.fzl",
        &[("defuzzifier", "bisector"), ("resolution", "20")],
    );
    let options = Options::new("Tipper").spec_path("specs/examples/tipper_t1.fzl");
    insta::assert_snapshot!("tipper_bisector20", generate_pretty(spec.model(), &options).unwrap());
}

#[test]
fn flc_rt_exhaustive_lanes_are_the_dense_body() {
    // A branch-free type reduction: `infer_lanes` loops over the lanes around
    // the dense body (every term and rule, which LLVM vectorises), not around
    // `infer_scalar` (sparse firing, branches). The snapshot is that function.
    let spec =
        integration_tests::interpreter_with("specs/flc_rt.fzl", &[("algorithm", "exhaustive")]);
    let options = Options::new("FlcRtExhaustive").spec_path("specs/flc_rt.fzl");
    let code = generate_pretty(spec.model(), &options).unwrap();
    let start = code.find("    pub fn infer_lanes(").unwrap();
    let end = start + code[start..].find("\n    }\n").unwrap() + "\n    }\n".len();
    let lanes = &code[start..end];
    assert!(!lanes.contains("infer_scalar") && !lanes.contains("__seg_"), "{lanes}");
    insta::assert_snapshot!("flc_rt_exhaustive_lanes", lanes);
}

#[test]
fn flc_rt_exhaustive_sparse_batch_runs_each_arm_in_lanes() {
    // The sparse batch: `arm_lanes` loops over the lanes around one arm
    // (`infer_arm::<ARM>`), and `infer_batch_sparse` sorts the batch by arm
    // (`fuzzy_dsl::core::arms::bucketed`) and runs each arm's `arm_lanes`.
    let spec =
        integration_tests::interpreter_with("specs/flc_rt.fzl", &[("algorithm", "exhaustive")]);
    let options = Options::new("FlcRtExhaustive").spec_path("specs/flc_rt.fzl");
    let code = generate_pretty(spec.model(), &options).unwrap();
    let start = code.find("    /// [`Self::infer_arm`] on `LANES` inputs").unwrap();
    let from_batch = code[start..].find("    pub fn infer_batch_sparse(").unwrap();
    let end = start
        + from_batch
        + code[start + from_batch..].find("\n    }\n").unwrap()
        + "\n    }\n".len();
    insta::assert_snapshot!("flc_rt_exhaustive_sparse_batch", &code[start..end]);
}

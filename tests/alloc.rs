//! A counting global allocator proves that generated inference allocates
//! nothing: per call of `infer`, `infer_interval`, `infer_array` and per
//! `infer_batch` and `infer_batch_simd` over 1024 inputs, for every paper controller, and
//! `infer_batch_sparse` of the exhaustive one (its sort's scratch is on the stack), including
//! NaN and infinite inputs; and that the interpreter's `eval_with` allocates
//! only on its first call with a scratch. (Its own test binary: a `#[global_allocator]`
//! is per binary.)
// A global allocator needs `unsafe impl GlobalAlloc`; it only forwards to
// `System` and counts.
#![allow(unsafe_code, clippy::unwrap_used)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use integration_tests::{
    FlcRo, FlcRoOutput, FlcRt, FlcRtCentroid, FlcRtCentroidOutput, FlcRtExhaustive,
    FlcRtExhaustiveOutput, FlcRtOutput,
};

// The rule-condition constructs (`or`, `not`, hedges, activation threshold,
// midpoint sampling) and a type-1 defuzzifier.
fuzzy_macros::controller!(Connectives = "../specs/examples/connectives_it2.fzl");
fuzzy_macros::controller!(
    TipperBisector = "../specs/examples/tipper_t1.fzl",
    defuzzifier = bisector
);

struct Counting;

thread_local! {
    // Per thread, so that the test harness's own threads do not count.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    ALLOCATIONS.with(|c| c.set(c.get() + 1));
}

// SAFETY: forwards every call to `System` unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract is passed through.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract is passed through.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: the caller's contract is passed through.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made while running `f`.
fn allocations(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

const XS: [f64; 9] = [0.0, 0.3, 1.0, 2.5, 7.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

#[test]
fn generated_inference_never_allocates() {
    // The counter works (so a zero below means something).
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 16]))) >= 1);

    let d: Vec<f64> = (0..1024).map(|k| XS[k % XS.len()] * 1.7).collect();
    let th: Vec<f64> = (0..1024).map(|k| XS[(k / 9) % XS.len()] - 1.0).collect();
    let mut rt = vec![FlcRtOutput::default(); 1024];
    let mut ro = vec![FlcRoOutput::default(); 1024];
    let mut rc = vec![FlcRtCentroidOutput::default(); 1024];
    let mut ex = vec![FlcRtExhaustiveOutput::default(); 1024];
    let mut sink = 0.0;
    let n = allocations(|| {
        for &a in &XS {
            for &b in &XS {
                sink += FlcRt::infer(a, b).v_r + FlcRt::infer_interval(a, b).v_l.hi;
                sink += FlcRt::infer_array([a, b])[0].lo;
                sink += FlcRo::infer(a, b).v_l + FlcRo::infer_interval(a, b).v_r.lo;
                sink += FlcRtCentroid::infer(a, b).v_r;
                sink += Connectives::infer(a, b).u + TipperBisector::infer(a, b).tip;
            }
        }
    });
    assert_eq!(n, 0, "allocations per inference");
    let n = allocations(|| {
        assert_eq!(FlcRt::infer_batch(&d, &th, &mut rt), 1024);
        assert_eq!(FlcRo::infer_batch(&d, &th, &mut ro), 1024);
        assert_eq!(FlcRtCentroid::infer_batch(&d, &th, &mut rc), 1024);
        assert_eq!(FlcRt::infer_batch_simd(&d, &th, &mut rt), 1024);
        assert_eq!(FlcRo::infer_batch_simd(&d, &th, &mut ro), 1024);
        assert_eq!(FlcRtCentroid::infer_batch_simd(&d, &th, &mut rc), 1024);
        assert_eq!(FlcRtExhaustive::infer_batch_sparse(&d, &th, &mut ex), 1024);
    });
    assert_eq!(n, 0, "allocations per batch");
    assert!(sink.is_finite());
    assert!(rt.iter().all(|o| o.v_r.is_finite() && o.v_l.is_finite()));
    assert!(ro.iter().all(|o| o.v_r.is_finite() && o.v_l.is_finite()));
    assert!(ex.iter().all(|o| o.v_r.is_finite() && o.v_l.is_finite()));
}

#[test]
fn interpreter_eval_with_allocates_only_on_its_first_call() {
    // `Spec::eval_with` documents that after the first call with a given
    // scratch nothing allocates: the claim the nav-robot interpreted
    // controllers rely on.
    for (path, overrides) in [
        ("specs/flc_rt.fzl", &[][..]),
        ("specs/flc_ro.fzl", &[][..]),
        ("specs/flc_rt.fzl", &[("type_reduction", "centroid")][..]),
    ] {
        let spec = integration_tests::interpreter_with(path, overrides);
        let mut scratch = fuzzy_dsl::Scratch::default();
        let mut out = [fuzzy_dsl::core::Interval::ZERO; 2];
        assert!(allocations(|| spec.eval_with(&mut scratch, &[1.0, 0.2], &mut out).unwrap()) > 0);
        let n = allocations(|| {
            for &a in &XS {
                for &b in &XS {
                    spec.eval_with(&mut scratch, &[a, b], &mut out).unwrap();
                }
            }
        });
        assert_eq!(n, 0, "{path} {overrides:?}: allocations after the first call");
    }
    // One output: the rule-condition programs and the type-1 defuzzifiers.
    for (path, overrides) in [
        ("specs/examples/connectives_it2.fzl", &[][..]),
        ("specs/examples/tipper_t1.fzl", &[("defuzzifier", "bisector")][..]),
        ("specs/examples/tipper_t1.fzl", &[("defuzzifier", "mean_of_maximum")][..]),
    ] {
        let spec = integration_tests::interpreter_with(path, overrides);
        let mut scratch = fuzzy_dsl::Scratch::default();
        let mut out = [fuzzy_dsl::core::Interval::ZERO; 1];
        assert!(allocations(|| spec.eval_with(&mut scratch, &[1.0, 0.2], &mut out).unwrap()) > 0);
        let n = allocations(|| {
            for &a in &XS {
                for &b in &XS {
                    spec.eval_with(&mut scratch, &[a, b], &mut out).unwrap();
                }
            }
        });
        assert_eq!(n, 0, "{path} {overrides:?}: allocations after the first call");
    }
}

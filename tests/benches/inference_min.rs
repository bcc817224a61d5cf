//! The fastest of many short runs of each FLC-RT inference path, for A/B
//! comparisons of two builds on a shared machine, where criterion's means
//! and medians move by ±30 % with the other processes' load.
//!
//! `cargo bench -p integration-tests --bench inference_min [-- c b]`
//!
//! Each line is the minimum over 300 runs of 2,560 calls (the 64 inputs of
//! `inference.rs`, cycled) of the time per call: a run that no other process
//! interrupted. `c` adds centroid 101 (generated and interpreted), `b` the
//! batches of 1024 (`infer_batch_simd` and `infer_batch_sparse` of the
//! exhaustive controller, `infer_batch_simd` of it with `precision = f32`, `infer_batch_simd` and `infer_batch` of the KM
//! one). Copy the binary
//! (`target/release/deps/inference_min-*`) per build and run the copies in
//! turn, so that both see the same load. The published figures are
//! criterion's (`inference.rs`).
#![allow(clippy::unwrap_used, missing_docs)]

mod handwritten;
mod inputs;

use inputs::inputs;

use std::hint::black_box;
use std::time::Instant;

use fuzzy_dsl::core::Interval;
use integration_tests::{
    FlcRt, FlcRtCentroid, FlcRtExhaustive, FlcRtExhaustiveF32, FlcRtExhaustiveF32Output,
    FlcRtExhaustiveOutput, FlcRtF32, FlcRtOutput, interpreter, interpreter_with,
};

/// The fastest of 300 runs of `reps` calls of `f(k)`, `k` cycling over
/// 0..64, in ns per call (or per element, with `per` elements per call).
fn min_ns(reps: usize, per: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..300 {
        let t = Instant::now();
        for k in 0..reps {
            f(k & 63);
        }
        best = best.min(t.elapsed().as_nanos() as f64 / (reps * per) as f64);
    }
    best
}

fn main() {
    let what: String = std::env::args().skip(1).collect();
    let (pi, n) = (std::f64::consts::PI, 1024);
    let xs = inputs([0.0, -pi], [6.0, pi], 64);
    let xs32: Vec<[f32; 2]> = xs.iter().map(|x| [x[0] as f32, x[1] as f32]).collect();
    let hand = handwritten::HandwrittenRt::new();
    let spec = interpreter("specs/flc_rt.fzl");
    let centroid = interpreter_with("specs/flc_rt.fzl", &[("type_reduction", "centroid")]);
    let (mut scratch, mut out) = (fuzzy_dsl::Scratch::default(), [Interval::ZERO; 2]);
    let xb = inputs([0.0, -pi], [6.0, pi], n);
    let d: Vec<f64> = xb.iter().map(|x| x[0]).collect();
    let th: Vec<f64> = xb.iter().map(|x| x[1]).collect();
    let d32: Vec<f32> = d.iter().map(|&x| x as f32).collect();
    let th32: Vec<f32> = th.iter().map(|&x| x as f32).collect();
    let mut out_ex = vec![FlcRtExhaustiveOutput::default(); n];
    let mut out_ex32 = vec![FlcRtExhaustiveF32Output::default(); n];
    let mut out_km = vec![FlcRtOutput::default(); n];
    let mut rows: Vec<(&str, f64)> = Vec::new();
    // Two rounds, the better of each kept.
    for _ in 0..2 {
        let r = 2560;
        rows.push((
            "generated",
            min_ns(r, 1, |k| {
                black_box(FlcRt::infer_array(black_box(xs[k])));
            }),
        ));
        rows.push((
            "f32",
            min_ns(r, 1, |k| {
                black_box(FlcRtF32::infer_array(black_box(xs32[k])));
            }),
        ));
        rows.push((
            "handwritten",
            min_ns(r, 1, |k| {
                let [a, b] = black_box(xs[k]);
                black_box(hand.infer(a, b));
            }),
        ));
        rows.push((
            "interpreted",
            min_ns(r, 1, |k| {
                spec.eval_with(&mut scratch, black_box(&xs[k]), &mut out).unwrap();
                black_box(out);
            }),
        ));
        rows.push((
            "exhaustive",
            min_ns(r, 1, |k| {
                black_box(FlcRtExhaustive::infer_array(black_box(xs[k])));
            }),
        ));
        if what.contains('c') {
            rows.push((
                "centroid101 generated",
                min_ns(256, 1, |k| {
                    black_box(FlcRtCentroid::infer_array(black_box(xs[k])));
                }),
            ));
            rows.push((
                "centroid101 interpreted",
                min_ns(256, 1, |k| {
                    centroid.eval_with(&mut scratch, black_box(&xs[k]), &mut out).unwrap();
                    black_box(out);
                }),
            ));
        }
        if what.contains('b') {
            rows.push((
                "batch1024_simd",
                min_ns(1, n, |_| {
                    FlcRtExhaustive::infer_batch_simd(black_box(&d), black_box(&th), &mut out_ex);
                }),
            ));
            rows.push((
                "batch1024_simd_f32",
                min_ns(1, n, |_| {
                    FlcRtExhaustiveF32::infer_batch_simd(
                        black_box(&d32),
                        black_box(&th32),
                        &mut out_ex32,
                    );
                }),
            ));
            rows.push((
                "batch1024_sparse",
                min_ns(1, n, |_| {
                    FlcRtExhaustive::infer_batch_sparse(black_box(&d), black_box(&th), &mut out_ex);
                }),
            ));
            rows.push((
                "batch1024_simd_km",
                min_ns(1, n, |_| {
                    FlcRt::infer_batch_simd(black_box(&d), black_box(&th), &mut out_km);
                }),
            ));
            rows.push((
                "batch1024 (km)",
                min_ns(1, n, |_| {
                    FlcRt::infer_batch(black_box(&d), black_box(&th), &mut out_km);
                }),
            ));
        }
    }
    let best =
        |name: &str| rows.iter().filter(|r| r.0 == name).map(|r| r.1).fold(f64::INFINITY, f64::min);
    let hand_ns = best("handwritten");
    let mut seen = Vec::new();
    for &(name, _) in &rows {
        if !seen.contains(&name) {
            seen.push(name);
            let t = best(name);
            println!("{name:24} {t:8.1} ns   handwritten / this {:.2}", hand_ns / t);
        }
    }
}

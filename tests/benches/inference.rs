//! Generated vs interpreted inference (criterion).
//!
//! `cargo bench -p integration-tests --bench inference`
//!
//! - `inference/{flc_rt,flc_ro}/{generated,interpreted}`: one inference (both
//!   outputs, centre of sets, KM), cycling through 64 fixed inputs;
//! - `inference/flc_rt_centroid101/{generated,interpreted}`: centroid type
//!   reduction over 101 samples (KM);
//! - `inference/flc_rt_exhaustive/{generated,interpreted}`: the same
//!   controller with `algorithm = exhaustive`;
//! - `inference/flc_rt/batch1024{,_exhaustive}/generated`: `infer_batch`
//!   over 1024 inputs (throughput reported per inference);
//! - `inference/flc_rt/batch1024_simd{,_km}`: `infer_batch_simd` (8 lanes,
//!   run-time AVX-512/AVX2 dispatch) of the exhaustive and the KM controller;
//! - `inference/flc_rt/batch1024_simd_f32`: `infer_batch_simd` of the
//!   exhaustive controller with `precision = f32` (16 lanes);
//! - `inference/flc_rt/batch1024_sparse`: `infer_batch_sparse` of the
//!   exhaustive controller (the batch sorted by sparse-firing arm, each arm
//!   in 8 lanes);
//! - `inference/flc_rt/f32`: the same controller with `precision = f32`;
//! - `inference/flc_rt/handwritten`: a plain hand-written Rust FLC-RT
//!   (`handwritten.rs`), on the same 64 inputs as `inference/flc_rt/*`, so
//!   that every run shows the generated code's ratio to it.
#![allow(clippy::unwrap_used, missing_docs)]

mod handwritten;
mod inputs;

use inputs::inputs;

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use fuzzy_dsl::core::Interval;
use integration_tests::{
    FlcRo, FlcRt, FlcRtCentroid, FlcRtExhaustive, FlcRtExhaustiveF32, FlcRtF32, FlcRtOutput,
    interpreter, interpreter_with,
};

fn bench_pair(
    c: &mut Criterion,
    group: &str,
    spec: &fuzzy_dsl::Spec,
    generated: fn([f64; 2]) -> [Interval; 2],
) {
    let u = &spec.model().inputs;
    let xs = inputs([u[0].universe.lo, u[1].universe.lo], [u[0].universe.hi, u[1].universe.hi], 64);
    let mut g = c.benchmark_group(format!("inference/{group}"));
    g.throughput(Throughput::Elements(1));
    let mut k = 0;
    g.bench_function("generated", |b| {
        b.iter(|| {
            k = (k + 1) & 63;
            generated(black_box(xs[k]))
        })
    });
    let mut scratch = fuzzy_dsl::Scratch::default();
    let mut out = [Interval::ZERO; 2];
    g.bench_function("interpreted", |b| {
        b.iter(|| {
            k = (k + 1) & 63;
            spec.eval_with(&mut scratch, black_box(&xs[k]), &mut out).unwrap();
            out
        })
    });
    g.finish();
}

/// The hand-written baseline agrees with the generated code (to 1e-9, on a
/// grid over both universes, outside them and at NaN) before it is timed.
fn check_handwritten(h: &handwritten::HandwrittenRt) {
    let mut xs: Vec<[f64; 2]> = inputs([-1.0, -4.0], [7.0, 4.0], 4096);
    xs.extend([[f64::NAN, 0.0], [1.0, f64::NAN], [f64::INFINITY, f64::NEG_INFINITY]]);
    for [d, t] in xs {
        let g = FlcRt::infer_interval(d, t);
        let [vr, vl] = h.infer(d, t);
        for (a, b) in [(g.v_r.lo, vr[0]), (g.v_r.hi, vr[1]), (g.v_l.lo, vl[0]), (g.v_l.hi, vl[1])] {
            assert!((a - b).abs() < 1e-9, "handwritten differs at ({d}, {t}): {a} vs {b}");
        }
    }
}

fn inference(c: &mut Criterion) {
    bench_pair(c, "flc_rt", &interpreter("specs/flc_rt.fzl"), FlcRt::infer_array);
    let hand = handwritten::HandwrittenRt::new();
    check_handwritten(&hand);
    {
        let xs = inputs([0.0, -std::f64::consts::PI], [6.0, std::f64::consts::PI], 64);
        let mut g = c.benchmark_group("inference/flc_rt");
        g.throughput(Throughput::Elements(1));
        let mut k = 0;
        let xs32: Vec<[f32; 2]> = xs.iter().map(|x| [x[0] as f32, x[1] as f32]).collect();
        let mut k32 = 0;
        g.bench_function("f32", |b| {
            b.iter(|| {
                k32 = (k32 + 1) & 63;
                FlcRtF32::infer_array(black_box(xs32[k32]))
            })
        });
        g.bench_function("handwritten", |b| {
            b.iter(|| {
                k = (k + 1) & 63;
                let [d, t] = black_box(xs[k]);
                hand.infer(d, t)
            })
        });
        g.finish();
    }
    bench_pair(c, "flc_ro", &interpreter("specs/flc_ro.fzl"), FlcRo::infer_array);
    let centroid = interpreter_with("specs/flc_rt.fzl", &[("type_reduction", "centroid")]);
    bench_pair(c, "flc_rt_centroid101", &centroid, FlcRtCentroid::infer_array);
    let exhaustive = interpreter_with("specs/flc_rt.fzl", &[("algorithm", "exhaustive")]);
    bench_pair(c, "flc_rt_exhaustive", &exhaustive, FlcRtExhaustive::infer_array);

    let n = 1024;
    let xs = inputs([0.0, -std::f64::consts::PI], [6.0, std::f64::consts::PI], n);
    let d: Vec<f64> = xs.iter().map(|x| x[0]).collect();
    let th: Vec<f64> = xs.iter().map(|x| x[1]).collect();
    let mut out = vec![FlcRtOutput::default(); n];
    let mut g = c.benchmark_group("inference/flc_rt");
    g.throughput(Throughput::Elements(n as u64));
    g.bench_function("batch1024/generated", |b| {
        b.iter(|| FlcRt::infer_batch(black_box(&d), black_box(&th), &mut out))
    });
    let mut out_exhaustive = vec![integration_tests::FlcRtExhaustiveOutput::default(); n];
    g.bench_function("batch1024_exhaustive/generated", |b| {
        b.iter(|| FlcRtExhaustive::infer_batch(black_box(&d), black_box(&th), &mut out_exhaustive))
    });
    // Lanes (`infer_batch_simd`, run-time CPU-feature dispatch): the
    // exhaustive controller reduces in lanes, the KM one lane by lane.
    g.bench_function("batch1024_simd", |b| {
        b.iter(|| {
            FlcRtExhaustive::infer_batch_simd(black_box(&d), black_box(&th), &mut out_exhaustive)
        })
    });
    let d32: Vec<f32> = d.iter().map(|&x| x as f32).collect();
    let th32: Vec<f32> = th.iter().map(|&x| x as f32).collect();
    let mut out_f32 = vec![integration_tests::FlcRtExhaustiveF32Output::default(); n];
    g.bench_function("batch1024_simd_f32", |b| {
        b.iter(|| {
            FlcRtExhaustiveF32::infer_batch_simd(black_box(&d32), black_box(&th32), &mut out_f32)
        })
    });
    g.bench_function("batch1024_sparse", |b| {
        b.iter(|| {
            FlcRtExhaustive::infer_batch_sparse(black_box(&d), black_box(&th), &mut out_exhaustive)
        })
    });
    g.bench_function("batch1024_simd_km", |b| {
        b.iter(|| FlcRt::infer_batch_simd(black_box(&d), black_box(&th), &mut out))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30);
    targets = inference
}
criterion_main!(benches);

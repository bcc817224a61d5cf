//! Interpreter speed: FLC-RT and FLC-RO, centre-of-sets and centroid (101
//! points). `cargo bench -p fuzzy-dsl`.
#![allow(missing_docs, clippy::unwrap_used)]

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzy_dsl::core::Interval;
use fuzzy_dsl::model::TypeReduction;
use fuzzy_dsl::{Scratch, Spec};

fn load(name: &str) -> Spec {
    Spec::from_file(format!("{}/../specs/{name}.fzl", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// 64 inputs spread over the universes (a fixed, deterministic sweep), so the
/// benchmark does not measure one branch pattern.
fn inputs(spec: &Spec) -> Vec<[f64; 2]> {
    let [a, b] = [&spec.model().inputs[0].universe, &spec.model().inputs[1].universe];
    (0..64)
        .map(|i| {
            let s = (i as f64 * 0.618_033_988_749_895).fract();
            let t = (i as f64 * 0.414_213_562_373_095).fract();
            [a.lo + s * (a.hi - a.lo), b.lo + t * (b.hi - b.lo)]
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("interpreter");
    group.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    for name in ["flc_rt", "flc_ro"] {
        let cos = load(name);
        let mut settings = cos.model().settings;
        settings.type_reduction = TypeReduction::Centroid;
        settings.resolution = 101;
        let centroid = cos.clone().with_settings(settings);
        for (label, spec) in [("cos", &cos), ("centroid101", &centroid)] {
            let xs = inputs(spec);
            let mut scratch = Scratch::default();
            let mut out = [Interval::ZERO; 2];
            let mut i = 0;
            group.bench_function(format!("{name}/{label}"), |b| {
                b.iter(|| {
                    i = (i + 1) & 63;
                    spec.eval_with(&mut scratch, black_box(&xs[i]), &mut out).unwrap();
                    black_box(out)
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! `bench/episode/<navigator>`: one whole paper-1 episode (default seed)
//! for every registered navigator.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nav_robot::navigator::{NAVIGATORS, NavigatorOptions};
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sim::Sim;
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let sc = Scenario::from_file(&paper_scenarios()[0]).unwrap();
    let mut g = c.benchmark_group("bench");
    g.measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1)).sample_size(20);
    for entry in NAVIGATORS {
        let factory = (entry.prepare)(&NavigatorOptions::default()).unwrap();
        let mut sim = Sim::new(sc.clone(), factory.build(&sc));
        let steps = sim.run().metrics.steps as u64;
        g.throughput(Throughput::Elements(steps));
        g.bench_function(format!("episode/{}", entry.name), |b| {
            b.iter(|| {
                sim.reset();
                while sim.step().is_some() {}
                black_box(sim.metrics().steps)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

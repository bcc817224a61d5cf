//! `sim/step` (sonar + control + kinematics + collision) and
//! `sim/episode/paper-1`.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nav_robot::controllers::Controllers;
use nav_robot::scenario::{Scenario, paper_scenarios};
use nav_robot::sim::Sim;
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let sc = Scenario::from_file(&paper_scenarios()[0]).unwrap();
    let mut g = c.benchmark_group("sim");
    g.measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(1));
    let mut sim = Sim::with_controllers(sc.clone(), Controllers::default_pair().unwrap());
    g.bench_function("step", |b| {
        b.iter(|| {
            if sim.step().is_none() {
                sim.reset();
            }
            black_box(sim.pose())
        })
    });
    let steps =
        Sim::with_controllers(sc.clone(), Controllers::default_pair().unwrap()).run().metrics.steps
            as u64;
    g.throughput(Throughput::Elements(steps));
    let mut sim = Sim::with_controllers(sc, Controllers::default_pair().unwrap());
    g.bench_function("episode/paper-1", |b| {
        b.iter(|| {
            sim.reset();
            while sim.step().is_some() {}
            black_box(sim.metrics().steps)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

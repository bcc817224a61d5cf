//! `raycast/{hand,parry_polyline,parry_bvh}/{5,50,500}`: the sonar's ray
//! cast (nearest hit of a 5 m ray over all obstacles) three ways, on
//! scenes of 5, 50 and 500 polygon obstacles at the same density (one
//! obstacle per 2 m × 2 m cell):
//!
//! - `hand`: the simulator's `World::cast_ray` (a slab test on each
//!   obstacle's box, then every edge of the boxes the ray meets);
//! - `parry_polyline`: every edge in one parry `Polyline`, cast with parry's
//!   `RayCast` through the polyline's segment BVH;
//! - `parry_bvh`: a parry `Bvh` over the obstacles' boxes, the hand-written
//!   edge test at the leaves it reaches.
//!
//! The setup checks that the three agree on every ray to 1e-9 m.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use nav_robot::geometry::{Polygon, Vec2};
use nav_robot::world::World;
use parry2d_f64::math::{Point, Vector};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::{Ray, RayCast};
use parry2d_f64::shape::Polyline;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Duration;

const RANGE: f64 = 5.0;

/// `n` random convex polygons (3–6 vertices, radius 0.2–0.7 m), one per cell
/// of a 2 m grid, and 512 rays from random points in the grid.
fn scene(n: usize, rng: &mut ChaCha8Rng) -> (Vec<Polygon>, Vec<(Vec2, Vec2)>) {
    let cols = (n as f64).sqrt().ceil() as usize;
    let polys = (0..n)
        .map(|i| {
            let c = [(i % cols) as f64 * 2.0 + 1.0, (i / cols) as f64 * 2.0 + 1.0];
            let k = rng.random_range(3..=6);
            let r = rng.random_range(0.2..0.7);
            let phase: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let vs = (0..k)
                .map(|j| {
                    let a = phase + std::f64::consts::TAU * j as f64 / k as f64;
                    [c[0] + r * a.cos(), c[1] + r * a.sin()]
                })
                .collect();
            Polygon::new(vs).unwrap()
        })
        .collect();
    let side = cols as f64 * 2.0;
    let rays = (0..512)
        .map(|_| {
            let o = [rng.random_range(0.0..side), rng.random_range(0.0..side)];
            let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            (o, [a.cos(), a.sin()])
        })
        .collect();
    (polys, rays)
}

fn all_edges(polys: &[Polygon]) -> Polyline {
    let mut pts = Vec::new();
    let mut idx = Vec::new();
    for p in polys {
        let base = pts.len() as u32;
        let n = p.vertices.len() as u32;
        pts.extend(p.vertices.iter().map(|v| Point::new(v[0], v[1])));
        idx.extend((0..n).map(|i| [base + i, base + (i + 1) % n]));
    }
    Polyline::new(pts, Some(idx))
}

fn bvh_cast(bvh: &Bvh, polys: &[Polygon], o: Vec2, d: Vec2) -> Option<f64> {
    let ray = Ray::new(Point::new(o[0], o[1]), Vector::new(d[0], d[1]));
    bvh.cast_ray(&ray, RANGE, |leaf, best| {
        polys[leaf as usize].cast_ray(o, d, best, [0.0, 0.0]).map(|h| h.t)
    })
    .map(|(_, t)| t)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("raycast");
    g.measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for n in [5usize, 50, 500] {
        let (polys, rays) = scene(n, &mut rng);
        let world = World::new(polys.clone(), vec![], None);
        let line = all_edges(&polys);
        let aabbs: Vec<_> = polys.iter().map(|p| p.aabb).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);
        // The three agree on every ray.
        let mut hits = 0;
        for &(o, d) in &rays {
            let a = world.cast_ray(o, d, RANGE).map(|h| h.t);
            let ray = Ray::new(Point::new(o[0], o[1]), Vector::new(d[0], d[1]));
            let b = line.cast_local_ray(&ray, RANGE, false);
            let c = bvh_cast(&bvh, &polys, o, d);
            hits += usize::from(a.is_some());
            for other in [b, c] {
                match (a, other) {
                    (None, None) => {}
                    (Some(x), Some(y)) => assert!((x - y).abs() < 1e-9, "{x} vs {y}"),
                    _ => panic!("n = {n}: {a:?} vs {other:?} at {o:?} {d:?}"),
                }
            }
        }
        assert!(hits > rays.len() / 10, "only {hits} hits");
        g.throughput(Throughput::Elements(rays.len() as u64));
        g.bench_with_input(BenchmarkId::new("hand", n), &rays, |b, rays| {
            b.iter(|| {
                rays.iter()
                    .filter_map(|&(o, d)| world.cast_ray(o, d, RANGE))
                    .map(|h| h.t)
                    .sum::<f64>()
            })
        });
        g.bench_with_input(BenchmarkId::new("parry_polyline", n), &rays, |b, rays| {
            b.iter(|| {
                rays.iter()
                    .filter_map(|&(o, d)| {
                        let ray = Ray::new(Point::new(o[0], o[1]), Vector::new(d[0], d[1]));
                        line.cast_local_ray_and_get_normal(&ray, RANGE, false)
                    })
                    .map(|h| h.time_of_impact)
                    .sum::<f64>()
            })
        });
        g.bench_with_input(BenchmarkId::new("parry_bvh", n), &rays, |b, rays| {
            b.iter(|| rays.iter().filter_map(|&(o, d)| bvh_cast(&bvh, &polys, o, d)).sum::<f64>())
        });
        black_box(&world);
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

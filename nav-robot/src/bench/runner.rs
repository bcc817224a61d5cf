//! Runs a bench: generates each episode's scene once, then every
//! (navigator, episode) pair on it, in parallel with rayon.
//!
//! Determinism: every episode is a pure function of its seed and the
//! navigator (the navigators are built fresh per episode, the scene and
//! the sonar noise derive from the episode seed, [`crate::families`]);
//! rayon's indexed `collect` keeps the input order; and nothing is summed
//! across episodes here ([`super::aggregate`] folds the rows sequentially).
//! The only thing that depends on the machine is the timing, kept apart in
//! [`Timing`].
//!
//! The work goes in blocks of [`BLOCK`] episodes (scenes, then their runs),
//! so memory stays bounded for any episode count.

use super::progress::Progress;
use super::shard::Shard;
use super::{BenchConfig, BenchError, BenchResult, CellTiming, EpisodeRow, Run, Timing, round6};
use crate::families::split::{Split, episode_seed};
use crate::families::{Family, GeneratedScene, generate};
use crate::navigator::{
    LegendEntry, Navigator, NavigatorFactory, NavigatorOptions, Observation, find,
};
use crate::sim::{Episode, Sim};
use crate::sweep::Outcome;
use rayon::prelude::*;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Episodes (scenes) generated and run per block.
pub const BLOCK: usize = 1024;

/// The scene of episode `index` of `family`: the family's generator at the
/// episode seed.
pub fn scene(
    family: Family,
    seed: u64,
    split: Split,
    index: u64,
) -> Result<GeneratedScene, BenchError> {
    generate(family, episode_seed(seed, family, split, index)).map_err(|e| BenchError::Generate {
        family,
        index,
        source: Box::new(e),
    })
}

/// Sets up each navigator of `config` once with `options` (its specs loaded
/// and checked), after checking that no held-out family is asked for on
/// the dev split ([`Family::check_split`]).
pub fn prepare(
    config: &BenchConfig,
    options: &NavigatorOptions,
) -> Result<Vec<Box<dyn NavigatorFactory>>, BenchError> {
    for f in &config.families {
        f.check_split(config.split)?;
    }
    config
        .navigators
        .iter()
        .map(|name| {
            let entry = find(name).map_err(BenchError::Navigator)?;
            (entry.prepare)(options).map_err(BenchError::Navigator)
        })
        .collect()
}

/// A navigator that adds the wall time of each [`Navigator::step`] to a
/// shared counter (the simulator owns the navigator, so the counter is
/// how the time comes back out).
struct Timed {
    inner: Box<dyn Navigator>,
    ns: Arc<AtomicU64>,
}

impl Navigator for Timed {
    fn step(&mut self, obs: &Observation<'_>) -> crate::navigator::Command {
        let t0 = Instant::now();
        let c = self.inner.step(obs);
        let ns = u64::try_from(t0.elapsed().as_nanos()).unwrap_or(u64::MAX);
        self.ns.fetch_add(ns, Ordering::Relaxed);
        c
    }

    fn reset(&mut self) {
        self.inner.reset();
    }

    fn legend(&self) -> &'static [LegendEntry] {
        self.inner.legend()
    }

    fn gave_up(&self) -> bool {
        self.inner.gave_up()
    }
}

/// Runs one navigator on one scene without keeping the trajectory; returns
/// the run, its control steps and the nanoseconds spent in the navigator.
pub fn run_one(scene: &GeneratedScene, factory: &dyn NavigatorFactory) -> (Run, CellTiming) {
    let ns = Arc::new(AtomicU64::new(0));
    let nav = Timed { inner: factory.build(&scene.scenario), ns: Arc::clone(&ns) };
    let mut sim = Sim::new(scene.scenario.clone(), Box::new(nav));
    while sim.step().is_some() {}
    let m = sim.metrics();
    let run = Run {
        outcome: Outcome::of(&m),
        time_s: round6(m.time_s),
        path_m: round6(m.path_length_m),
        min_clearance_m: round6(m.min_clearance_m),
        near_s: round6(m.time_near_s),
        turn_rad: round6(m.total_turn_rad),
        mean_abs_accel: round6(m.mean_abs_accel),
    };
    (run, CellTiming { steps: m.steps as u64, step_ns: ns.load(Ordering::Relaxed) })
}

/// Runs one navigator on one scene and keeps the whole trajectory (for
/// plots and `--trace`); the same episode as [`run_one`]'s, step for step.
pub fn trace(
    scene: &GeneratedScene,
    factory: &dyn NavigatorFactory,
) -> (Episode, Option<crate::navigator::map_view::MapView>) {
    let mut sim = Sim::new(scene.scenario.clone(), factory.build(&scene.scenario));
    let ep = sim.run();
    (ep, sim.map_view())
}

/// Runs `config`'s shard `shard` with `factories` (one per navigator, in
/// config order), ticking `progress` once per scene and once per run.
pub fn run(
    config: &BenchConfig,
    shard: Shard,
    factories: &[Box<dyn NavigatorFactory>],
    progress: &Progress,
) -> Result<BenchResult, BenchError> {
    let start = Instant::now();
    let mut episodes = config.families.iter().enumerate().flat_map(|(fi, &f)| {
        config.indices().filter(move |&i| shard.contains(i)).map(move |i| (fi, f, i))
    });
    let mut timing = vec![vec![CellTiming::default(); config.families.len()]; factories.len()];
    let mut rows = Vec::new();
    loop {
        let block: Vec<(usize, Family, u64)> = episodes.by_ref().take(BLOCK).collect();
        if block.is_empty() {
            break;
        }
        let scenes: Vec<GeneratedScene> = block
            .par_iter()
            .map(|&(_, f, i)| {
                let s = scene(f, config.seed, config.split, i);
                progress.tick();
                s
            })
            .collect::<Result<_, _>>()?;
        let pairs: Vec<(usize, usize)> =
            (0..scenes.len()).flat_map(|s| (0..factories.len()).map(move |n| (s, n))).collect();
        let runs: Vec<(Run, CellTiming)> = pairs
            .par_iter()
            .map(|&(s, n)| {
                let r = run_one(&scenes[s], factories[n].as_ref());
                progress.tick();
                r
            })
            .collect();
        let mut runs = runs.into_iter();
        for (&(fi, family, index), sc) in block.iter().zip(&scenes) {
            let mut row = EpisodeRow {
                family,
                index,
                seed: episode_seed(config.seed, family, config.split, index),
                scene: sc.scenario.name.clone(),
                shortest_m: round6(sc.shortest_path_m),
                runs: Vec::with_capacity(factories.len()),
            };
            for cells in timing.iter_mut() {
                if let Some((run, t)) = runs.next() {
                    row.runs.push(run);
                    cells[fi].steps += t.steps;
                    cells[fi].step_ns += t.step_ns;
                }
            }
            rows.push(row);
        }
    }
    Ok(BenchResult {
        config: config.clone(),
        shard,
        rows,
        timing: Timing { cells: timing, wall_s: start.elapsed().as_secs_f64() },
    })
}

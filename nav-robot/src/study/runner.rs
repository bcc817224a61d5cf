//! Runs the grid: every (family, level, episode) job once, every arm on it.
//!
//! Scenes are generated once per (family, episode) and shared by the
//! levels; each job builds the level's scenario ([`episode_scene`]) and
//! runs each arm with a fresh navigator on an identical copy. Jobs run in
//! parallel (rayon) and come back in index order, so the result does not
//! depend on the thread count.

use super::arms::Arm;
use super::{episode_scene, spl};
use crate::families::split::Split;
use crate::families::{Family, GenError, GeneratedScene, generate};
use crate::sim::Sim;
use crate::sweep::Outcome;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

/// What a study run covers.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Families, in report order.
    pub families: Vec<Family>,
    /// Uncertainty levels.
    pub levels: Vec<f64>,
    /// Episodes per (family, level): indices `0..episodes`.
    pub episodes: u64,
    /// Base seed of the episode seeds.
    pub seed: u64,
    /// Which half of the seeds (`test` for the reported numbers).
    pub split: Split,
    /// `(k, n)`: only the episodes with `index % n == k − 1` (`--shard K/N`,
    /// round robin like `bench --shard`).
    pub shard: (u64, u64),
}

impl Grid {
    /// The episode indices this run (shard) holds.
    pub fn indices(&self) -> impl Iterator<Item = u64> + '_ {
        // `(0, _)` and `(_, 0)` (not what `--shard` accepts) mean the whole run.
        let (k, n) = if self.shard.0 == 0 || self.shard.1 == 0 { (1, 1) } else { self.shard };
        (0..self.episodes).filter(move |i| i % n == k - 1)
    }
}

/// One arm's run on one episode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Run {
    /// How it ended.
    pub outcome: Outcome,
    /// Shortest-path SPL.
    pub spl: f64,
    /// Σ|Δθ|, radians.
    pub total_turn_rad: f64,
    /// Mean |Δv|/T, m/s².
    pub mean_abs_accel: f64,
}

/// Every arm on one (family, level, episode).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Record {
    /// The family.
    pub family: Family,
    /// The uncertainty level.
    pub level: f64,
    /// The episode index.
    pub index: u64,
    /// Its seed.
    pub seed: u64,
    /// One run per arm, in arm order.
    pub runs: Vec<Run>,
}

/// Runs `arm` on the scene at `level`.
pub fn run_arm(arm: &Arm, scene: &GeneratedScene, level: f64) -> Run {
    let sc = episode_scene(&scene.scenario, level);
    let nav = arm.navigator(&sc);
    let m = Sim::new(sc, nav).run().metrics;
    let outcome = Outcome::of(&m);
    Run {
        outcome,
        spl: spl(outcome == Outcome::Success, scene.shortest_path_m, m.path_length_m),
        total_turn_rad: m.total_turn_rad,
        mean_abs_accel: m.mean_abs_accel,
    }
}

/// A progress bar on stderr (hidden when `show` is false).
pub fn progress(total: u64, show: bool) -> ProgressBar {
    let target = if show { ProgressDrawTarget::stderr() } else { ProgressDrawTarget::hidden() };
    let bar = ProgressBar::with_draw_target(Some(total), target);
    if let Ok(style) =
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} episodes, eta {eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Runs every arm on every (family, level, episode) of `grid` (this shard),
/// family-major, then level, then episode index.
pub fn run_grid(grid: &Grid, arms: &[Arm], bar: &ProgressBar) -> Result<Vec<Record>, GenError> {
    let keys: Vec<(Family, u64)> =
        grid.families.iter().flat_map(|&f| grid.indices().map(move |i| (f, i))).collect();
    let scenes: Vec<GeneratedScene> = keys
        .par_iter()
        .map(|&(f, i)| generate(f, super::seed_of(grid.seed, f, grid.split, i)))
        .collect::<Result<_, _>>()?;
    let jobs: Vec<(usize, f64)> =
        (0..keys.len()).flat_map(|k| grid.levels.iter().map(move |&l| (k, l))).collect();
    let mut records: Vec<Record> = jobs
        .par_iter()
        .map(|&(k, level)| {
            let (family, index) = keys[k];
            let runs = arms.iter().map(|a| run_arm(a, &scenes[k], level)).collect();
            bar.inc(1);
            Record {
                family,
                level,
                index,
                seed: super::seed_of(grid.seed, family, grid.split, index),
                runs,
            }
        })
        .collect();
    // Family-major, then level, then index (jobs were family, index, level).
    let level_pos = |l: f64| grid.levels.iter().position(|&x| x == l).unwrap_or(0);
    let fam_pos = |f: Family| grid.families.iter().position(|&x| x == f).unwrap_or(0);
    records.sort_by_key(|r| (fam_pos(r.family), level_pos(r.level), r.index));
    bar.finish_and_clear();
    Ok(records)
}

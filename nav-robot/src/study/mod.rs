//! `nav-robot study`: does the footprint of uncertainty help? A paired grid
//! of FOU scale × uncertainty level × family (issue 9).
//!
//! - [`arms`]: the controllers of each FOU scale, built in memory from a
//!   pair of specs by [`fuzzy_dsl::transform::fou::scale_spec`] and driven
//!   by the `fuzzy-it2` navigator
//!   ([`FuzzyNavigator`](crate::navigator::fuzzy::FuzzyNavigator)).
//! - [`runner`]: one job per (family, level, episode): its scene, its
//!   disturbances, and every arm on it, in parallel, in index order.
//! - [`cells`]: per (scale, level, family) success with Wilson 95 %
//!   intervals, McNemar's exact test of scale `s` against scale 0 on the
//!   same episodes, mean SPL and smoothness.
//! - [`tune`]: the fair tuning protocol (random search with the same
//!   budget and the same dev episodes for the IT2 specs and their type-1
//!   twins).
//! - [`heatmap`]: the SVG of the IT2 − type-1 success differences.
//! - [`command`]: the `study` and `tune` subcommands.
//!
//! **Uncertainty level `L`** (one combined axis): the scene's `[uncertainty]`
//! table becomes [`UncertaintyConfig::combined`]`(L)` (wheel noise and slip
//! 5 %·L, sonar bias 2 cm·L and scale error 2 %·L, heading drift 0.5°·L per
//! period, no latency) and the scene's own sonar noise and dropout are
//! multiplied by `1 + L` ([`scale_noise`]). Level 0 is the family's nominal
//! scene (its own sonar noise, nothing else).
//!
//! **Pairing.** Episode `i` of family `f` has the seed
//! [`episode_seed`]`(seed, f, Test, i)`; the scene and every noise stream
//! derive from it and the level alone ([`Source`](crate::families::split::Source)
//! streams), never from a generator the controllers consume, so every arm
//! of a (level, family, episode) sees the identical scene and disturbances
//! (tested in `tests/study.rs`).

pub mod arms;
pub mod cells;
pub mod command;
pub mod heatmap;
pub mod runner;
pub mod tune;

use crate::families::Family;
use crate::families::split::{Split, episode_seed};
use crate::scenario::Scenario;
use crate::sweep::scale_noise;
use crate::uncertainty::UncertaintyConfig;

/// The FOU scales of the full grid (0 = the type-1 twin, 1 = the spec).
pub const SCALES: [f64; 5] = [0.0, 0.25, 0.5, 1.0, 2.0];

/// The uncertainty levels of the full grid.
pub const LEVELS: [f64; 5] = [0.0, 1.0, 2.0, 4.0, 8.0];

/// A generated scene at uncertainty `level` (module docs): the combined
/// disturbances and the sonar noise × (1 + level).
pub fn episode_scene(scene: &Scenario, level: f64) -> Scenario {
    let mut sc = scene.clone();
    sc.uncertainty = UncertaintyConfig::combined(level);
    scale_noise(&mut sc, 1.0 + level);
    sc
}

/// The episode seed of episode `index` of `family` in `split`.
pub fn seed_of(base: u64, family: Family, split: Split, index: u64) -> u64 {
    episode_seed(base, family, split, index)
}

/// Shortest-path SPL of one run (Anderson et al. 2018):
/// `S · ℓ / max(p, ℓ)` with `ℓ` the planner's shortest path.
pub fn spl(reached: bool, shortest_m: f64, driven_m: f64) -> f64 {
    if !reached || !(shortest_m > 0.0) {
        return 0.0;
    }
    shortest_m / driven_m.max(shortest_m)
}

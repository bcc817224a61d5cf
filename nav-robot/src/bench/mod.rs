//! `nav-robot bench`: every (navigator, family, episode) triple of a seeded
//! scene set, summarised per navigator and family with 95 % Wilson
//! intervals, SPL against the planner's shortest path, and McNemar's test
//! between navigators on the same episodes (definitions in
//! `BENCH-NOTES.md`).
//!
//! - [`runner`]: generates the scenes ([`crate::families`]) and runs the
//!   triples in parallel; the result is in index order, whatever the thread
//!   count.
//! - [`aggregate`]: per-(navigator, family) cells and paired comparisons,
//!   folded sequentially from the per-episode records.
//! - [`json`]: the stable `--json` schema, and reading it back.
//! - [`shard`]: `--shard K/N` slices; [`merge`] puts the slices together
//!   into exactly the single-run result.
//! - [`table`]: the text tables; [`report`] and [`charts`]: the HTML page.
//! - [`progress`]: the terminal progress bar.
//! - [`command`]: the `bench` and `bench-merge` subcommands.
//!
//! Episode `i` of family `f` has the seed
//! [`episode_seed`](crate::families::split::episode_seed)`(seed, f, split, i)`;
//! its scene and every noise stream derive from that seed alone, so the
//! navigators see the same episodes (they are paired) and any episode can
//! be re-run alone (`bench --only i`).

pub mod aggregate;
pub mod charts;
pub mod command;
pub mod json;
pub mod merge;
pub mod progress;
pub mod report;
pub mod runner;
pub mod shard;
pub mod table;

use crate::families::split::Split;
use crate::families::{Family, GenError};
use crate::navigator::NavigatorError;
use crate::sweep::Outcome;
use std::path::PathBuf;

/// What a bench run covers.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchConfig {
    /// Navigator names, in report order.
    pub navigators: Vec<String>,
    /// Families, in report order.
    pub families: Vec<Family>,
    /// Episodes per family (indices `0..episodes`).
    pub episodes: u64,
    /// Base seed of the episode seeds.
    pub seed: u64,
    /// Which half of the seeds.
    pub split: Split,
    /// Only this episode index (`--only`), instead of `0..episodes`.
    pub only: Option<u64>,
}

impl BenchConfig {
    /// The episode indices of every family, ascending (`--only i`: just
    /// `i`). A range, never a list: any episode count fits in memory.
    pub fn indices(&self) -> std::ops::Range<u64> {
        match self.only {
            Some(i) => i..i.saturating_add(1),
            None => 0..self.episodes,
        }
    }

    /// How many of [`BenchConfig::indices`] shard `shard` holds.
    ///
    /// ```
    /// use nav_robot::bench::{BenchConfig, shard::Shard};
    /// use nav_robot::families::{paper, split::Split};
    /// let c = BenchConfig { navigators: vec![], families: vec![paper::FAMILY], episodes: 5,
    ///     seed: 1, split: Split::Test, only: None };
    /// let n = |k| c.count_in(Shard { index: k, count: 3 });
    /// assert_eq!((n(1), n(2), n(3)), (2, 2, 1)); // {0, 3}, {1, 4}, {2}
    /// ```
    pub fn count_in(&self, shard: shard::Shard) -> u64 {
        let r = self.indices();
        // Indices i in [lo, hi) with i mod N = K − 1.
        let below = |x: u64| x / shard.count + u64::from(x % shard.count >= shard.index);
        below(r.end) - below(r.start)
    }
}

/// One navigator's run of one episode, rounded to 10⁻⁶ of its unit so that
/// the JSON stays short and reads back to the same numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    /// How it ended.
    pub outcome: Outcome,
    /// Simulated time at the end, seconds.
    pub time_s: f64,
    /// Path length of the robot's centre, metres.
    pub path_m: f64,
    /// Smallest footprint-to-obstacle distance, metres (10 m cap).
    pub min_clearance_m: f64,
    /// Time within [`SAFETY_DISTANCE_M`](crate::metrics::SAFETY_DISTANCE_M), seconds.
    pub near_s: f64,
    /// Σ|Δθ|, radians.
    pub turn_rad: f64,
    /// Mean |Δv|/T, m/s².
    pub mean_abs_accel: f64,
}

impl Run {
    /// SPL of this run (Anderson et al. 2018): `S · ℓ / max(p, ℓ)` with `ℓ`
    /// the planner's shortest path.
    ///
    /// ```
    /// use nav_robot::bench::Run;
    /// use nav_robot::sweep::Outcome;
    /// let r = Run { outcome: Outcome::Success, time_s: 30.0, path_m: 8.0,
    ///     min_clearance_m: 0.3, near_s: 0.0, turn_rad: 1.0, mean_abs_accel: 0.1 };
    /// assert_eq!(r.spl(6.0), 0.75);
    /// assert_eq!(r.spl(9.0), 1.0); // a path shorter than ℓ counts as ℓ
    /// assert_eq!(Run { outcome: Outcome::Timeout, ..r }.spl(6.0), 0.0);
    /// ```
    pub fn spl(&self, shortest_m: f64) -> f64 {
        if self.outcome == Outcome::Success && shortest_m > 0.0 {
            shortest_m / self.path_m.max(shortest_m)
        } else {
            0.0
        }
    }
}

/// One episode (a scene of one family) and every navigator's run of it.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeRow {
    /// The family.
    pub family: Family,
    /// The episode index within the family.
    pub index: u64,
    /// The episode seed.
    pub seed: u64,
    /// The scene's name.
    pub scene: String,
    /// The planner's shortest path (SPL's `ℓ`), metres.
    pub shortest_m: f64,
    /// One run per navigator, in [`BenchConfig::navigators`] order.
    pub runs: Vec<Run>,
}

/// Wall-clock cost of one (navigator, family) cell: not deterministic, so
/// kept apart from everything that is compared between runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CellTiming {
    /// Control steps.
    pub steps: u64,
    /// Nanoseconds spent in `Navigator::step` over those steps.
    pub step_ns: u64,
}

impl CellTiming {
    /// Mean wall time per control step, microseconds (0 without steps).
    pub fn us_per_step(&self) -> f64 {
        if self.steps == 0 { 0.0 } else { self.step_ns as f64 / self.steps as f64 / 1000.0 }
    }
}

/// The timing of a run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Timing {
    /// `cells[navigator][family]`, in config order.
    pub cells: Vec<Vec<CellTiming>>,
    /// Wall time of the run, seconds (after a merge: the sum over shards).
    pub wall_s: f64,
}

/// A finished bench run (or shard of one).
#[derive(Debug, Clone, PartialEq)]
pub struct BenchResult {
    /// What it covers.
    pub config: BenchConfig,
    /// Which slice ([`shard::Shard::WHOLE`] for a whole or merged run).
    pub shard: shard::Shard,
    /// The episodes, family-major in config order, indices ascending.
    pub rows: Vec<EpisodeRow>,
    /// Wall-clock costs.
    pub timing: Timing,
}

/// Why a bench command failed.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// A navigator could not be set up.
    #[error("cannot set up the navigators")]
    Navigator(#[source] NavigatorError),
    /// A family cannot run as asked (a held-out family on the dev split).
    #[error(transparent)]
    Family(#[from] crate::families::FamilyError),
    /// A scene could not be generated.
    #[error("cannot generate episode {index} of {family}")]
    Generate {
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
        /// The generator's error (boxed: it carries a scenario error).
        #[source]
        source: Box<GenError>,
    },
    /// A file could not be read or written.
    #[error("`{path}`")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A bench JSON file could not be read.
    #[error("`{path}`")]
    Json {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        #[source]
        source: json::JsonError,
    },
    /// Shard files do not make one run.
    #[error("cannot merge")]
    Merge(#[source] merge::MergeError),
    /// The JSON could not be produced.
    #[error("cannot write the JSON")]
    Serialize(#[source] serde_json::Error),
    /// A scenario could not be written as TOML.
    #[error("cannot write the scenario")]
    Scene(#[source] crate::families::files::GenFileError),
    /// A trajectory plot failed.
    #[error("episode {index} of {family} with `{navigator}`")]
    Plot {
        /// The navigator.
        navigator: String,
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
        /// The plotting error.
        #[source]
        source: crate::plot::PlotError,
    },
}

/// Rounds to 10⁻⁶ (µm, µs, µrad): what the JSON keeps of a run.
pub(crate) fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

//! `nav-robot feasibility`: both oracle sweeps ([`super`]) on the bench's
//! episodes (same seeds, scenes from [`crate::bench::runner::scene`]), in
//! parallel and deterministic; per family the success of each sweep with
//! its Wilson interval; `--json FILE` with per-episode verdicts, and
//! `--pair BENCH.json` to cross the verdicts with a bench run's outcomes.

use super::{Assessment, OracleConfig, assess};
use crate::bench::runner::scene;
use crate::bench::{BenchError, BenchResult, json as bench_json};
use crate::cli::error_chain;
use crate::families::Family;
use crate::families::split::{Split, episode_seed};
use crate::stats::{Rate, wilson};
use crate::sweep::Outcome;
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Smallest and largest `--cell`, metres: finer costs memory and time
/// quadratically; coarser loosens the relaxation by more than 7 cm a step.
pub const CELL_RANGE: (f64, f64) = (0.01, 0.1);

/// Largest `--speed`, m/s: the default robot's wheel limit.
pub const MAX_SPEED_MPS: f64 = 1.2;

/// Largest `--margin`, metres.
pub const MAX_MARGIN_M: f64 = 0.5;

/// Options of `feasibility`.
#[derive(Debug, clap::Args)]
pub struct FeasibilityArgs {
    /// Families, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "NAMES",
        value_enum,
        default_value = "dynamic"
    )]
    pub families: Vec<Family>,
    /// Episodes per family (indices `0..N`, as in `bench`).
    #[arg(long, default_value_t = 100,
          value_parser = clap::value_parser!(u64).range(1..=crate::bench::command::MAX_EPISODES))]
    pub episodes: u64,
    /// Base seed of the episode seeds (as in `bench`).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Which half of the seeds.
    #[arg(long, value_enum, default_value_t = Split::Test)]
    pub split: Split,
    /// Grid cell side, metres, in [0.01, 0.1].
    #[arg(long, value_name = "M", default_value_t = super::DEFAULT_CELL_M, value_parser = cell_size)]
    pub cell: f64,
    /// The conservative agent's clearance beyond the circumscribed disc,
    /// metres, in [0, 0.5].
    #[arg(long, value_name = "M", default_value_t = super::DEFAULT_MARGIN_M, value_parser = margin)]
    pub margin: f64,
    /// Top speed of both sweeps, m/s, in (0, 1.2] (default: the robot's
    /// `max_wheel_speed`). Below it the relaxed rate bounds only navigators
    /// that never drive faster.
    #[arg(long, value_name = "M/S", value_parser = speed)]
    pub speed: Option<f64>,
    /// Write the per-episode verdicts as JSON.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// A `bench --json` file of the same episodes: print each navigator's
    /// outcomes against the verdicts.
    #[arg(long, value_name = "BENCH.json")]
    pub pair: Option<PathBuf>,
}

/// Why a `--cell` or `--margin` value was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LengthArgError {
    /// Not a number.
    #[error("not a number: {0}")]
    NotANumber(#[source] std::num::ParseFloatError),
    /// Zero where a speed is needed.
    #[error("must be above 0")]
    NotPositive,
    /// NaN or outside the range.
    #[error("must be in [{lo}, {hi}], got {}", crate::scenario::validate::Shown(*got))]
    OutOfRange {
        /// Smallest allowed.
        lo: f64,
        /// Largest allowed.
        hi: f64,
        /// The value given.
        got: f64,
    },
}

fn length_in(s: &str, lo: f64, hi: f64) -> Result<f64, LengthArgError> {
    let x: f64 = s.trim().parse().map_err(LengthArgError::NotANumber)?;
    if (lo..=hi).contains(&x) { Ok(x) } else { Err(LengthArgError::OutOfRange { lo, hi, got: x }) }
}

fn cell_size(s: &str) -> Result<f64, LengthArgError> {
    length_in(s, CELL_RANGE.0, CELL_RANGE.1)
}

fn speed(s: &str) -> Result<f64, LengthArgError> {
    let x = length_in(s, 0.0, MAX_SPEED_MPS)?;
    if x > 0.0 { Ok(x) } else { Err(LengthArgError::NotPositive) }
}

fn margin(s: &str) -> Result<f64, LengthArgError> {
    length_in(s, 0.0, MAX_MARGIN_M)
}

/// Why the command failed.
#[derive(Debug, thiserror::Error)]
pub enum FeasibilityError {
    /// A scene could not be generated.
    #[error("cannot generate the scenes")]
    Scene(#[source] BenchError),
    /// A file could not be read or written.
    #[error("`{path}`")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The `--pair` file is not a bench JSON file.
    #[error("`{path}`")]
    BenchJson {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        #[source]
        source: bench_json::JsonError,
    },
    /// The `--pair` file's episodes are not these.
    #[error(
        "`{path}`: episode {index} of {family} has seed {found}, the oracle's has {expected} \
         (another --seed or --split?)"
    )]
    SeedMismatch {
        /// The file.
        path: PathBuf,
        /// The family.
        family: Family,
        /// The episode index.
        index: u64,
        /// The bench file's seed.
        found: u64,
        /// The oracle's seed.
        expected: u64,
    },
    /// The `--pair` file shares no episode with this run.
    #[error("`{path}`: no episode in common with this run")]
    NothingPaired {
        /// The file.
        path: PathBuf,
    },
    /// The JSON could not be produced.
    #[error("cannot write the JSON")]
    Serialize(#[source] serde_json::Error),
}

/// One episode's verdicts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeVerdict {
    /// The family.
    pub family: Family,
    /// The episode index.
    pub index: u64,
    /// The episode seed.
    pub seed: u64,
    /// The scene's name.
    pub scene: String,
    /// The scene's time limit, seconds.
    pub time_limit_s: f64,
    /// Movers in the scene.
    pub movers: usize,
    /// Both sweeps.
    #[serde(flatten)]
    pub verdict: Assessment,
}

/// One family's rates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamilySummary {
    /// The family.
    pub family: Family,
    /// Episodes.
    pub n: u64,
    /// Relaxed-feasible episodes (the upper bound on the robot).
    pub relaxed: Rate,
    /// Conservative-feasible episodes (the holonomic agent's).
    pub conservative: Rate,
    /// Conservative-feasible without the movers.
    pub conservative_static: Rate,
}

/// The verdicts of `families × 0..episodes`, family-major, in index order.
pub fn run(
    families: &[Family],
    episodes: u64,
    seed: u64,
    split: Split,
    cfg: &OracleConfig,
) -> Result<Vec<EpisodeVerdict>, FeasibilityError> {
    let jobs: Vec<(Family, u64)> =
        families.iter().flat_map(|&f| (0..episodes).map(move |i| (f, i))).collect();
    jobs.par_iter()
        .map(|&(family, index)| {
            let sc = scene(family, seed, split, index).map_err(FeasibilityError::Scene)?;
            let s = &sc.scenario;
            Ok(EpisodeVerdict {
                family,
                index,
                seed: episode_seed(seed, family, split, index),
                scene: s.name.clone(),
                time_limit_s: s.time_limit,
                movers: s.moving.len(),
                verdict: assess(s, cfg),
            })
        })
        .collect()
}

/// Per-family rates, in `families` order.
pub fn summarise(families: &[Family], verdicts: &[EpisodeVerdict]) -> Vec<FamilySummary> {
    families
        .iter()
        .map(|&family| {
            let mine: Vec<&EpisodeVerdict> =
                verdicts.iter().filter(|v| v.family == family).collect();
            let n = mine.len() as u64;
            let count = |f: &dyn Fn(&Assessment) -> bool| {
                mine.iter().filter(|v| f(&v.verdict)).count() as u64
            };
            FamilySummary {
                family,
                n,
                relaxed: wilson(count(&|a| a.relaxed.feasible), n),
                conservative: wilson(count(&|a| a.conservative.feasible), n),
                conservative_static: wilson(count(&|a| a.conservative_static.feasible), n),
            }
        })
        .collect()
}

fn pct(r: &Rate) -> String {
    format!("{:5.1} [{:5.1}, {:5.1}]", 100.0 * r.rate, 100.0 * r.lo, 100.0 * r.hi)
}

fn median(mut xs: Vec<f64>) -> Option<f64> {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(xs[n / 2]),
        _ => Some(0.5 * (xs[n / 2 - 1] + xs[n / 2])),
    }
}

/// The per-family table.
pub fn table(summary: &[FamilySummary], verdicts: &[EpisodeVerdict]) -> String {
    let mut s = format!(
        "{:<9} {:>6}  {:<31} {:>9}  {:<31} {:>9}  {:<22}\n",
        "family",
        "n",
        "relaxed % [95% CI] (upper bound)",
        "t_arr s",
        "conservative % (holonomic agent)",
        "t_arr s",
        "conservative, no movers"
    );
    for f in summary {
        let arrivals = |pick: &dyn Fn(&Assessment) -> Option<f64>| {
            let xs =
                verdicts.iter().filter(|v| v.family == f.family).filter_map(|v| pick(&v.verdict));
            median(xs.collect()).map_or_else(|| "-".to_string(), |m| format!("{m:.1}"))
        };
        s.push_str(
            format!(
                "{:<9} {:>6}  {:<22} {:>8} {:>9}  {:<22} {:>8} {:>9}  {:<22}",
                f.family.name(),
                f.n,
                pct(&f.relaxed),
                format!("{}/{}", f.relaxed.k, f.n),
                arrivals(&|a| a.relaxed.arrival_s),
                pct(&f.conservative),
                format!("{}/{}", f.conservative.k, f.n),
                arrivals(&|a| a.conservative.arrival_s),
                pct(&f.conservative_static),
            )
            .trim_end(),
        );
        s.push('\n');
    }
    s.push_str("t_arr: median earliest arrival of the feasible episodes.\n");
    s
}

/// A navigator's outcomes on one family against the verdicts.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PairRow {
    /// The navigator.
    pub navigator: String,
    /// The family.
    pub family: Family,
    /// The outcome.
    pub outcome: &'static str,
    /// Episodes with this outcome.
    pub n: u64,
    /// Of them, relaxed-infeasible: no navigator of the robot can succeed.
    pub relaxed_infeasible: u64,
    /// Of them, relaxed-feasible.
    pub relaxed_feasible: u64,
    /// Of them, conservative-feasible (a holonomic agent surely succeeds).
    pub conservative_feasible: u64,
    /// Of them, conservative-feasible without the movers.
    pub conservative_static_feasible: u64,
}

/// Crosses a bench run's outcomes with the verdicts of the same episodes
/// (matched by family and index, the seeds checked); bench episodes the
/// oracle did not run are left out. Rows per navigator, family and
/// outcome (outcomes that never occur are left out).
pub fn pair(
    bench: &BenchResult,
    verdicts: &[EpisodeVerdict],
    path: &Path,
) -> Result<(Vec<PairRow>, u64), FeasibilityError> {
    let find = |f: Family, i: u64| verdicts.iter().find(|v| v.family == f && v.index == i);
    let mut matched: Vec<(&crate::bench::EpisodeRow, &EpisodeVerdict)> = Vec::new();
    for row in &bench.rows {
        if let Some(v) = find(row.family, row.index) {
            if v.seed != row.seed {
                return Err(FeasibilityError::SeedMismatch {
                    path: path.to_path_buf(),
                    family: row.family,
                    index: row.index,
                    found: row.seed,
                    expected: v.seed,
                });
            }
            matched.push((row, v));
        }
    }
    if matched.is_empty() {
        return Err(FeasibilityError::NothingPaired { path: path.to_path_buf() });
    }
    let mut rows = Vec::new();
    for (ni, name) in bench.config.navigators.iter().enumerate() {
        for &family in &bench.config.families {
            for outcome in Outcome::ALL {
                let mine = matched
                    .iter()
                    .filter(|(r, _)| r.family == family && r.runs[ni].outcome == outcome);
                let mut row = PairRow {
                    navigator: name.clone(),
                    family,
                    outcome: outcome.name(),
                    n: 0,
                    relaxed_infeasible: 0,
                    relaxed_feasible: 0,
                    conservative_feasible: 0,
                    conservative_static_feasible: 0,
                };
                for (_, v) in mine {
                    row.n += 1;
                    if v.verdict.relaxed.feasible {
                        row.relaxed_feasible += 1;
                    } else {
                        row.relaxed_infeasible += 1;
                    }
                    row.conservative_feasible += u64::from(v.verdict.conservative.feasible);
                    row.conservative_static_feasible +=
                        u64::from(v.verdict.conservative_static.feasible);
                }
                if row.n > 0 {
                    rows.push(row);
                }
            }
        }
    }
    Ok((rows, matched.len() as u64))
}

/// The pairing table.
pub fn pair_table(rows: &[PairRow], paired: u64) -> String {
    let mut s = format!(
        "\npaired with the bench run: {paired} episodes\n{:<12} {:<9} {:<13} {:>6} {:>18} {:>16} {:>21} {:>12}\n",
        "navigator",
        "family",
        "outcome",
        "n",
        "relaxed-infeasible",
        "relaxed-feasible",
        "conservative-feasible",
        "(no movers)"
    );
    for r in rows {
        s.push_str(&format!(
            "{:<12} {:<9} {:<13} {:>6} {:>18} {:>16} {:>21} {:>12}\n",
            r.navigator,
            r.family.name(),
            r.outcome,
            r.n,
            r.relaxed_infeasible,
            r.relaxed_feasible,
            r.conservative_feasible,
            r.conservative_static_feasible
        ));
    }
    s
}

/// The `--json` schema tag.
pub const SCHEMA: &str = "nav-robot-feasibility/1";

#[derive(Serialize)]
struct ConfigJson<'a> {
    families: Vec<&'static str>,
    episodes: u64,
    seed: u64,
    split: &'static str,
    oracle: &'a OracleConfig,
}

#[derive(Serialize)]
struct FileOut<'a> {
    schema: &'static str,
    config: ConfigJson<'a>,
    summary: &'a [FamilySummary],
    episodes: &'a [EpisodeVerdict],
    #[serde(skip_serializing_if = "Option::is_none")]
    pairing: Option<&'a [PairRow]>,
}

/// `feasibility`: prints the table (and the pairing); exit 0, or 2 on an
/// error.
pub fn feasibility(args: FeasibilityArgs) -> i32 {
    match inner(&args) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            2
        }
    }
}

fn inner(args: &FeasibilityArgs) -> Result<(), FeasibilityError> {
    let cfg = OracleConfig { cell_m: args.cell, margin_m: args.margin, speed_mps: args.speed };
    // Read the pairing file first: a bad path fails before the long run.
    let bench = match &args.pair {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|source| FeasibilityError::Io { path: p.clone(), source })?;
            let b = bench_json::from_str(&text)
                .map_err(|source| FeasibilityError::BenchJson { path: p.clone(), source })?;
            Some((p, b))
        }
        None => None,
    };
    let verdicts = run(&args.families, args.episodes, args.seed, args.split, &cfg)?;
    let summary = summarise(&args.families, &verdicts);
    println!(
        "feasibility oracle: {} episodes per family, seed {}, split {}, cell {} m, margin {} m, speed {}",
        args.episodes,
        args.seed,
        args.split.name(),
        cfg.cell_m,
        cfg.margin_m,
        cfg.speed_mps.map_or_else(|| "the robot's top speed".to_string(), |v| format!("{v} m/s"))
    );
    print!("{}", table(&summary, &verdicts));
    let pairing = match &bench {
        Some((p, b)) => {
            let (rows, paired) = pair(b, &verdicts, p)?;
            print!("{}", pair_table(&rows, paired));
            Some(rows)
        }
        None => None,
    };
    if let Some(path) = &args.json {
        let file = FileOut {
            schema: SCHEMA,
            config: ConfigJson {
                families: args.families.iter().map(|f| f.name()).collect(),
                episodes: args.episodes,
                seed: args.seed,
                split: args.split.name(),
                oracle: &cfg,
            },
            summary: &summary,
            episodes: &verdicts,
            pairing: pairing.as_deref(),
        };
        let mut text = serde_json::to_string_pretty(&file).map_err(FeasibilityError::Serialize)?;
        text.push('\n');
        std::fs::write(path, text)
            .map_err(|source| FeasibilityError::Io { path: path.clone(), source })?;
    }
    Ok(())
}

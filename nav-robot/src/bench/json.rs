//! The `--json` file: a stable schema (`"schema": "nav-robot-bench/1"`)
//! that `bench-merge` reads back.
//!
//! ```text
//! {
//!   "schema": "nav-robot-bench/1",
//!   "config": { "navigators": [..], "families": [..], "episodes": N, "seed": S,
//!               "split": "test", "only": null, "safety_distance_m": 0.2 },
//!   "shard": "1/1",
//!   "run_columns": ["outcome", "time_s", "path_m", "min_clearance_m", "near_s",
//!                   "turn_rad", "mean_abs_accel"],
//!   "episodes": [ { "family": "paper", "index": 0, "seed": ..., "scene": "...",
//!                   "shortest_m": 4.1, "runs": [ ["success", 25.8, ...], ... ] } ],
//!   "summary": { "cells": [..], "paired": [..] },
//!   "timing": { "wall_s": .., "cells": [ { "navigator", "family", "steps",
//!               "step_ns", "us_per_step" } ] }
//! }
//! ```
//!
//! `episodes` is the data: one entry per episode, family-major in config
//! order, and in it one compact run per navigator (config order), a tuple
//! in `run_columns` order. `summary` is derived from `episodes`
//! ([`super::aggregate`]) and `timing` is the only part that depends on the
//! machine and the moment: everything but `timing` is identical between
//! runs of the same config, whatever the thread count or sharding.
//! Numbers are shortest round-trip decimals, so a file reads back to the
//! same bits.

use super::aggregate::{Summary, summarise};
use super::shard::{Shard, ShardError};
use super::{BenchConfig, BenchResult, CellTiming, EpisodeRow, Run, Timing};
use crate::families::Family;
use crate::families::split::Split;
use crate::metrics::SAFETY_DISTANCE_M;
use crate::sweep::Outcome;
use clap::ValueEnum;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The schema tag; changes whenever the layout does.
pub const SCHEMA: &str = "nav-robot-bench/2";

/// The names of a run tuple's fields, in order.
pub const RUN_COLUMNS: [&str; 7] =
    ["outcome", "time_s", "path_m", "min_clearance_m", "near_s", "turn_rad", "mean_abs_accel"];

/// Why a bench file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum JsonError {
    /// Not JSON of the bench layout.
    #[error("not a bench JSON file")]
    Parse(#[source] serde_json::Error),
    /// Another schema (another version of the bench).
    #[error("schema `{found}`, expected `{SCHEMA}`")]
    Schema {
        /// The file's schema tag.
        found: String,
    },
    /// An unknown family, split or outcome name.
    #[error("unknown {what} `{name}`")]
    Name {
        /// `family`, `split` or `outcome`.
        what: &'static str,
        /// The name found.
        name: String,
    },
    /// A bad `shard` field.
    #[error("bad shard")]
    Shard(#[source] ShardError),
    /// An episode's run count differs from the navigator count.
    #[error("episode {index} of {family}: {found} runs for {expected} navigators")]
    Runs {
        /// The family.
        family: String,
        /// The episode index.
        index: u64,
        /// Runs found.
        found: usize,
        /// Navigators in the config.
        expected: usize,
    },
    /// A timing cell names a navigator or family not in the config.
    #[error("timing cell ({navigator}, {family}) is not in the config")]
    Timing {
        /// The navigator.
        navigator: String,
        /// The family.
        family: String,
    },
    /// Written with another safety distance.
    #[error("safety distance {found} m, this build uses {SAFETY_DISTANCE_M} m")]
    Safety {
        /// The file's distance.
        found: f64,
    },
}

#[derive(Debug, Serialize, Deserialize)]
struct ConfigJson {
    navigators: Vec<String>,
    families: Vec<String>,
    episodes: u64,
    seed: u64,
    split: String,
    only: Option<u64>,
    safety_distance_m: f64,
}

type RunTuple = (String, f64, f64, f64, f64, f64, f64);

#[derive(Debug, Serialize, Deserialize)]
struct EpisodeJson {
    family: String,
    index: u64,
    seed: u64,
    scene: String,
    shortest_m: f64,
    runs: Vec<RunTuple>,
}

#[derive(Debug, Serialize, Deserialize)]
struct TimingCellJson {
    navigator: String,
    family: String,
    steps: u64,
    step_ns: u64,
    us_per_step: f64,
}

#[derive(Debug, Serialize, Deserialize)]
struct TimingJson {
    wall_s: f64,
    cells: Vec<TimingCellJson>,
}

#[derive(Debug, Serialize)]
struct FileOut<'a> {
    schema: &'static str,
    config: ConfigJson,
    shard: String,
    run_columns: [&'static str; 7],
    episodes: Vec<EpisodeJson>,
    summary: &'a Summary,
    timing: TimingJson,
}

/// What is read back: `summary` is derived, so it is recomputed, not read.
#[derive(Debug, Deserialize)]
struct FileIn {
    schema: String,
    config: ConfigJson,
    shard: String,
    episodes: Vec<EpisodeJson>,
    timing: TimingJson,
}

fn outcome_of(name: &str) -> Result<Outcome, JsonError> {
    Outcome::ALL
        .into_iter()
        .find(|&o| Outcome::name(o) == name)
        .ok_or_else(|| JsonError::Name { what: "outcome", name: name.to_string() })
}

fn family_of(name: &str) -> Result<Family, JsonError> {
    Family::from_str(name, false)
        .map_err(|_| JsonError::Name { what: "family", name: name.to_string() })
}

fn split_of(name: &str) -> Result<Split, JsonError> {
    Split::from_str(name, false)
        .map_err(|_| JsonError::Name { what: "split", name: name.to_string() })
}

/// The run as JSON text (pretty-printed), with its summary.
pub fn to_string(result: &BenchResult) -> Result<String, serde_json::Error> {
    let cfg = &result.config;
    let summary = summarise(result);
    let file = FileOut {
        schema: SCHEMA,
        config: ConfigJson {
            navigators: cfg.navigators.clone(),
            families: cfg.families.iter().map(|f| f.name().to_string()).collect(),
            episodes: cfg.episodes,
            seed: cfg.seed,
            split: cfg.split.name().to_string(),
            only: cfg.only,
            safety_distance_m: SAFETY_DISTANCE_M,
        },
        shard: result.shard.to_string(),
        run_columns: RUN_COLUMNS,
        episodes: result
            .rows
            .iter()
            .map(|r| EpisodeJson {
                family: r.family.name().to_string(),
                index: r.index,
                seed: r.seed,
                scene: r.scene.clone(),
                shortest_m: r.shortest_m,
                runs: r
                    .runs
                    .iter()
                    .map(|x| {
                        (
                            Outcome::name(x.outcome).to_string(),
                            x.time_s,
                            x.path_m,
                            x.min_clearance_m,
                            x.near_s,
                            x.turn_rad,
                            x.mean_abs_accel,
                        )
                    })
                    .collect(),
            })
            .collect(),
        summary: &summary,
        timing: TimingJson {
            wall_s: result.timing.wall_s,
            cells: cfg
                .navigators
                .iter()
                .zip(&result.timing.cells)
                .flat_map(|(n, cells)| {
                    cfg.families.iter().zip(cells).map(move |(f, t)| TimingCellJson {
                        navigator: n.clone(),
                        family: f.name().to_string(),
                        steps: t.steps,
                        step_ns: t.step_ns,
                        us_per_step: t.us_per_step(),
                    })
                })
                .collect(),
        },
    };
    let value = serde_json::to_value(&file)?;
    let mut out = String::new();
    layout(&value, 0, &mut out)?;
    out.push('\n');
    Ok(out)
}

fn has_object(v: &Value) -> bool {
    match v {
        Value::Object(_) => true,
        Value::Array(xs) => xs.iter().any(has_object),
        _ => false,
    }
}

/// Pretty-prints `v` like `serde_json::to_string_pretty`, except that an
/// array holding no objects goes on one line: one episode's runs, or a
/// list of names, stay one line each.
fn layout(v: &Value, indent: usize, out: &mut String) -> Result<(), serde_json::Error> {
    let pad = |n: usize, out: &mut String| out.extend(std::iter::repeat_n("  ", n));
    match v {
        Value::Object(map) if !map.is_empty() => {
            out.push_str("{\n");
            for (i, (k, x)) in map.iter().enumerate() {
                pad(indent + 1, out);
                out.push_str(&serde_json::to_string(k)?);
                out.push_str(": ");
                layout(x, indent + 1, out)?;
                out.push_str(if i + 1 < map.len() { ",\n" } else { "\n" });
            }
            pad(indent, out);
            out.push('}');
        }
        Value::Array(xs) if !xs.is_empty() && has_object(v) => {
            out.push_str("[\n");
            for (i, x) in xs.iter().enumerate() {
                pad(indent + 1, out);
                layout(x, indent + 1, out)?;
                out.push_str(if i + 1 < xs.len() { ",\n" } else { "\n" });
            }
            pad(indent, out);
            out.push(']');
        }
        _ => out.push_str(&serde_json::to_string(v)?),
    }
    Ok(())
}

/// Reads a run back from JSON text.
pub fn from_str(text: &str) -> Result<BenchResult, JsonError> {
    let f: FileIn = serde_json::from_str(text).map_err(JsonError::Parse)?;
    if f.schema != SCHEMA {
        return Err(JsonError::Schema { found: f.schema });
    }
    if f.config.safety_distance_m != SAFETY_DISTANCE_M {
        return Err(JsonError::Safety { found: f.config.safety_distance_m });
    }
    let families = f.config.families.iter().map(|n| family_of(n)).collect::<Result<Vec<_>, _>>()?;
    let config = BenchConfig {
        navigators: f.config.navigators,
        families,
        episodes: f.config.episodes,
        seed: f.config.seed,
        split: split_of(&f.config.split)?,
        only: f.config.only,
    };
    let shard: Shard = f.shard.parse().map_err(JsonError::Shard)?;
    let mut rows = Vec::with_capacity(f.episodes.len());
    for e in f.episodes {
        if e.runs.len() != config.navigators.len() {
            return Err(JsonError::Runs {
                family: e.family,
                index: e.index,
                found: e.runs.len(),
                expected: config.navigators.len(),
            });
        }
        let runs = e
            .runs
            .iter()
            .map(|(o, time_s, path_m, min_clearance_m, near_s, turn_rad, mean_abs_accel)| {
                Ok(Run {
                    outcome: outcome_of(o)?,
                    time_s: *time_s,
                    path_m: *path_m,
                    min_clearance_m: *min_clearance_m,
                    near_s: *near_s,
                    turn_rad: *turn_rad,
                    mean_abs_accel: *mean_abs_accel,
                })
            })
            .collect::<Result<Vec<_>, JsonError>>()?;
        rows.push(EpisodeRow {
            family: family_of(&e.family)?,
            index: e.index,
            seed: e.seed,
            scene: e.scene,
            shortest_m: e.shortest_m,
            runs,
        });
    }
    let mut cells =
        vec![vec![CellTiming::default(); config.families.len()]; config.navigators.len()];
    for c in f.timing.cells {
        let n = config.navigators.iter().position(|x| *x == c.navigator);
        let fam = family_of(&c.family)
            .ok()
            .and_then(|fam| config.families.iter().position(|x| *x == fam));
        match (n, fam) {
            (Some(n), Some(fi)) => cells[n][fi] = CellTiming { steps: c.steps, step_ns: c.step_ns },
            _ => return Err(JsonError::Timing { navigator: c.navigator, family: c.family }),
        }
    }
    Ok(BenchResult { config, shard, rows, timing: Timing { cells, wall_s: f.timing.wall_s } })
}

//! The `bench` and `bench-merge` subcommands: options, and what they print
//! and write.

use super::progress::Progress;
use super::shard::Shard;
use super::{BenchConfig, BenchError, BenchResult, aggregate, json, merge, report, runner, table};
use crate::cli::error_chain;
use crate::controllers::ControllerChoice;
use crate::families::Family;
use crate::families::split::Split;
use crate::navigator::{NAVIGATORS, NavigatorEntry, NavigatorOptions, parse_navigator};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// Episodes per family when `--episodes` is not given. With every
/// registered navigator on every family (100 episodes each) a release build
/// takes about 9 s of CPU, DWA (≈ 0.5–1 ms per step) most of it, so it
/// stays well under a minute on two shared cores (README, *Bench*).
pub const DEFAULT_EPISODES: u64 = 20;

/// Most episodes per family any command accepts (`bench`, `feasibility`,
/// `study`, `tune`): about twelve hours of one navigator on two cores. Larger
/// counts are refused by the argument parser instead of running for years or
/// failing to allocate the job list.
pub const MAX_EPISODES: u64 = 1_000_000;

/// Options of `bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Navigators, comma-separated (default: every registered one, see
    /// `nav-robot navigators`).
    #[arg(long, value_delimiter = ',', value_name = "NAMES", value_parser = parse_navigator)]
    pub navigators: Vec<&'static NavigatorEntry>,
    /// Families, comma-separated (default: the five tuned ones; the
    /// held-out `maze` and `office` run only when named, on `--split test`).
    #[arg(long, value_delimiter = ',', value_name = "NAMES", value_enum)]
    pub families: Vec<Family>,
    /// Episodes per family.
    #[arg(long, default_value_t = DEFAULT_EPISODES,
          value_parser = clap::value_parser!(u64).range(1..=MAX_EPISODES))]
    pub episodes: u64,
    /// Base seed of the episode seeds.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Which half of the seeds: tune on `dev`, report on `test`.
    #[arg(long, value_enum, default_value_t = Split::Test)]
    pub split: Split,
    /// Write the run (per-episode records, summary, timing) as JSON.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write an HTML report with SVG charts into DIR.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Run only the K-th of N disjoint slices of the episodes (`K/N`).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Run only episode INDEX of each family (to reproduce one episode).
    #[arg(long, value_name = "INDEX", conflicts_with = "shard")]
    pub only: Option<u64>,
    /// With `--only`: write each run's scenario TOML, trajectory CSV and
    /// SVG into DIR.
    #[arg(long, value_name = "DIR", requires = "only")]
    pub trace: Option<PathBuf>,
    /// Interpret the fuzzy navigators' specs (`flc_rt.fzl`, `flc_ro.fzl`,
    /// `route_blend.fzl`, `route_turn.fzl`) from DIR instead of the
    /// compiled-in controllers.
    #[arg(long, value_name = "DIR")]
    pub specs: Option<PathBuf>,
    /// `fuzzy-route`'s settings: a TOML file of `RouteConfig` fields.
    #[arg(long, value_name = "FILE")]
    pub route_config: Option<PathBuf>,
}

/// The navigator options `args` ask for (`--specs`, `--route-config`).
pub fn options(args: &BenchArgs) -> Result<NavigatorOptions, BenchError> {
    let controllers = args.specs.as_deref().map(ControllerChoice::from_dir).unwrap_or_default();
    let route = match &args.route_config {
        Some(p) => NavigatorOptions::read_route(p).map_err(BenchError::Navigator)?,
        None => Default::default(),
    };
    Ok(NavigatorOptions { controllers, route })
}

/// Options of `bench-merge`.
#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// Shard JSON files written by `bench --shard K/N --json FILE`.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Write the merged run as JSON.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write an HTML report with SVG charts into DIR.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
}

fn fail(e: &BenchError) -> i32 {
    eprintln!("error: {}", error_chain(e));
    2
}

fn write(path: &Path, body: &str) -> Result<(), BenchError> {
    std::fs::write(path, body).map_err(|source| BenchError::Io { path: path.to_path_buf(), source })
}

/// The config `args` ask for.
pub fn config(args: &BenchArgs) -> BenchConfig {
    let navigators: Vec<&NavigatorEntry> = if args.navigators.is_empty() {
        NAVIGATORS.iter().collect()
    } else {
        args.navigators.clone()
    };
    BenchConfig {
        navigators: navigators.iter().map(|e| e.name.to_string()).collect(),
        families: if args.families.is_empty() { Family::tuned() } else { args.families.clone() },
        episodes: args.episodes,
        seed: args.seed,
        split: args.split,
        only: args.only,
    }
}

/// `bench`: prints the tables; exit 0, or 2 on an error.
pub fn bench(args: BenchArgs) -> i32 {
    match bench_inner(&args) {
        Ok(()) => 0,
        Err(e) => fail(&e),
    }
}

fn bench_inner(args: &BenchArgs) -> Result<(), BenchError> {
    let cfg = config(args);
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let options = options(args)?;
    let factories = runner::prepare(&cfg, &options)?;
    // One tick per scene generated and per run.
    let total = cfg
        .count_in(shard)
        .saturating_mul(cfg.families.len() as u64)
        .saturating_mul(cfg.navigators.len() as u64 + 1);
    let progress = Progress::new(total, args.json.is_none() && std::io::stdout().is_terminal());
    let result = runner::run(&cfg, shard, &factories, &progress);
    progress.finish();
    let result = result?;
    if let Some(dir) = &args.trace {
        report::trace_dir(&result, &factories, dir)?;
    }
    output(&result, args.json.as_deref(), args.report.as_deref(), Some(&factories))
}

/// Prints the tables and writes the JSON and the report. The report's
/// gallery re-runs the worst failures, so it needs the navigators
/// (`factories`); a merged run sets them up from the config.
fn output(
    result: &BenchResult,
    json_path: Option<&Path>,
    report_dir: Option<&Path>,
    factories: Option<&[Box<dyn crate::navigator::NavigatorFactory>]>,
) -> Result<(), BenchError> {
    let summary = aggregate::summarise(result);
    print!("{}", table::heading(result));
    print!("{}", table::cells(result, &summary));
    print!("{}", table::paired(&summary));
    if let Some(path) = json_path {
        let text = json::to_string(result).map_err(BenchError::Serialize)?;
        write(path, &text)?;
    }
    if let Some(dir) = report_dir {
        let owned;
        let factories = match factories {
            Some(f) => f,
            None => {
                owned = runner::prepare(&result.config, &NavigatorOptions::default())?;
                &owned
            }
        };
        report::write(result, &summary, factories, dir)?;
    }
    Ok(())
}

/// `bench-merge`: prints the merged tables; exit 0, or 2 on an error.
pub fn bench_merge(args: MergeArgs) -> i32 {
    let run = || -> Result<(), BenchError> {
        let mut parts = Vec::new();
        for path in &args.files {
            let text = std::fs::read_to_string(path)
                .map_err(|source| BenchError::Io { path: path.clone(), source })?;
            let part = json::from_str(&text)
                .map_err(|source| BenchError::Json { path: path.clone(), source })?;
            parts.push((path.clone(), part));
        }
        let merged = merge::merge(parts).map_err(BenchError::Merge)?;
        output(&merged, args.json.as_deref(), args.report.as_deref(), None)
    };
    match run() {
        Ok(()) => 0,
        Err(e) => fail(&e),
    }
}

//! The command line: `nav-robot run [SCENARIO.toml ...]`,
//! `nav-robot sweep [SCENARIO.toml ...] --seeds 1..50` and
//! `nav-robot gen --family NAME --count N --seed S --out DIR`.

use crate::controllers::ControllerChoice;
use crate::metrics::{Metrics, table};
use crate::navigator::{NavigatorEntry, NavigatorFactory, NavigatorOptions, parse_navigator};
use crate::scenario::{Scenario, paper_scenarios};
use crate::sim::Sim;
use clap::{Parser, Subcommand};
use rayon::prelude::*;
use std::path::PathBuf;

/// Simulated Pioneer 3-DX navigating with the paper's two IT2 fuzzy controllers.
#[derive(Debug, Parser)]
#[command(name = "nav-robot", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run scenarios and print their metrics (default: the paper's three).
    Run(RunArgs),
    /// Run every (scenario, seed) pair in parallel and print per-scenario
    /// success / collision / timeout rates.
    Sweep(SweepArgs),
    /// List the navigators `--navigator` accepts.
    Navigators(NavigatorsArgs),
    /// Every (navigator, family, episode) of generated scenes: rates with
    /// 95 % intervals, SPL, paired tests; JSON, shards and an HTML report.
    Bench(crate::bench::command::BenchArgs),
    /// Merge `bench --shard K/N --json` files into the single-run result.
    BenchMerge(crate::bench::command::MergeArgs),
    /// Write generated scenario files of a procedural family.
    Gen(GenArgs),
    /// The omniscient feasibility oracle on the bench's episodes: an upper
    /// bound on any navigator's success (relaxed), and what a holonomic
    /// agent surely achieves (conservative).
    Feasibility(crate::oracle::command::FeasibilityArgs),
    /// Does type-2 help? FOU scale × uncertainty level × family, paired
    /// episodes on test seeds, IT2 at each scale against type-1.
    Study(crate::study::command::StudyArgs),
    /// The fair tuning protocol: the same random-search budget on dev
    /// episodes for the IT2 specs and their type-1 twins.
    Tune(crate::study::command::TuneArgs),
}

/// Options of `gen`.
#[derive(Debug, clap::Args)]
pub struct GenArgs {
    /// The family.
    #[arg(long, value_enum)]
    pub family: crate::families::Family,
    /// Number of scenes (episodes 0..N).
    #[arg(long, default_value_t = 10)]
    pub count: u64,
    /// Base seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Seed half: `dev` for tuning, `test` for reported numbers (the
    /// held-out families have only `test`).
    #[arg(long, value_enum, default_value_t = crate::families::split::Split::Dev)]
    pub split: crate::families::split::Split,
    /// Output directory (created).
    #[arg(long, default_value = "scenes")]
    pub out: PathBuf,
}

/// Options of `sweep`.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// Scenario files (default: specs/scenarios/paper-1, paper-2, paper-2b).
    pub scenarios: Vec<PathBuf>,
    /// Seeds: `A..B` (inclusive), `A..=B`, `N`, or a comma-separated mix
    /// (at most 100000).
    #[arg(long, default_value = "1..50", value_parser = seed_list)]
    pub seeds: SeedList,
    /// Multiply the sonar noise (σ, proportional σ, dropout rate) by X, in
    /// [0, 100].
    #[arg(long, value_name = "X", default_value_t = 1.0, value_parser = noise_scale)]
    pub noise_scale: f64,
    /// Where the controllers come from.
    #[command(flatten)]
    pub controllers: ControllerArgs,
    /// Print the summaries as JSON.
    #[arg(long)]
    pub json: bool,
    /// Disable the wall-following escape (the paper's bare Fig. 4 switching).
    #[arg(long)]
    pub no_escape: bool,
}

/// The seeds of `sweep --seeds`, parsed and checked by [`crate::sweep::parse_seeds`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SeedList(pub Vec<u64>);

fn seed_list(s: &str) -> Result<SeedList, crate::sweep::SeedsError> {
    crate::sweep::parse_seeds(s).map(SeedList)
}

/// Largest `--noise-scale`: with the scenario limit on σ (10 m) the scaled
/// noise stays finite, and the dropout is capped at 1 anyway.
pub const MAX_NOISE_SCALE: f64 = 100.0;

/// Why a `--noise-scale` value was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoiseScaleError {
    /// Not a number.
    #[error("not a number: {0}")]
    NotANumber(#[source] std::num::ParseFloatError),
    /// NaN, negative or above [`MAX_NOISE_SCALE`].
    #[error("must be in [0, {MAX_NOISE_SCALE}], got {}", crate::scenario::validate::Shown(*.0))]
    OutOfRange(f64),
}

fn noise_scale(s: &str) -> Result<f64, NoiseScaleError> {
    let x: f64 = s.trim().parse().map_err(NoiseScaleError::NotANumber)?;
    if (0.0..=MAX_NOISE_SCALE).contains(&x) { Ok(x) } else { Err(NoiseScaleError::OutOfRange(x)) }
}

/// Options of `run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Scenario files (default: specs/scenarios/paper-1, paper-2, paper-2b).
    pub scenarios: Vec<PathBuf>,
    /// Print a JSON array of metrics instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Directory for `<scenario>.csv` and `<scenario>.svg` (and `<scenario>-map.svg`, the echo map and route at the end, for `fuzzy-route`).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Where the controllers come from.
    #[command(flatten)]
    pub controllers: ControllerArgs,
    /// Override every scenario's seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Disable the wall-following escape (the paper's bare Fig. 4 switching).
    #[arg(long)]
    pub no_escape: bool,
}

/// The navigator and controller options of `run` and `sweep` (default: the
/// fuzzy navigator with both controllers compiled in).
#[derive(Debug, clap::Args)]
pub struct ControllerArgs {
    /// The navigator (see `nav-robot navigators`).
    #[arg(long, value_name = "NAME", default_value = "fuzzy-it2", value_parser = parse_navigator)]
    pub navigator: &'static NavigatorEntry,
    /// Load `flc_rt.fzl` and `flc_ro.fzl` from DIR at run time (interpreter)
    /// instead of the compiled-in controllers.
    #[arg(long, value_name = "DIR")]
    pub specs: Option<PathBuf>,
    /// Interpret FLC-RT from this spec file (overrides `--specs`).
    #[arg(long, value_name = "FILE")]
    pub rt: Option<PathBuf>,
    /// Interpret FLC-RO from this spec file (overrides `--specs`).
    #[arg(long, value_name = "FILE")]
    pub ro: Option<PathBuf>,
    /// `fuzzy-route`'s settings: a TOML file of `RouteConfig` fields
    /// (missing ones keep their defaults).
    #[arg(long, value_name = "FILE")]
    pub route_config: Option<PathBuf>,
}

impl ControllerArgs {
    /// `--specs DIR`, then `--rt FILE` / `--ro FILE` on top.
    pub fn choice(&self) -> ControllerChoice {
        let mut c = self.specs.as_deref().map(ControllerChoice::from_dir).unwrap_or_default();
        if let Some(p) = &self.rt {
            c.rt = Some(p.clone());
        }
        if let Some(p) = &self.ro {
            c.ro = Some(p.clone());
        }
        c
    }

    /// Loads and checks the navigator's specs and settings once.
    pub fn factory(&self) -> Result<Box<dyn NavigatorFactory>, crate::navigator::NavigatorError> {
        (self.navigator.prepare)(&self.options()?)
    }

    /// The options every navigator's set-up gets.
    pub fn options(&self) -> Result<NavigatorOptions, crate::navigator::NavigatorError> {
        let route = match &self.route_config {
            Some(p) => NavigatorOptions::read_route(p)?,
            None => Default::default(),
        };
        Ok(NavigatorOptions { controllers: self.choice(), route })
    }
}

/// Arguments of `nav-robot navigators`.
#[derive(Debug, clap::Args)]
pub struct NavigatorsArgs {
    /// Print `fuzzy-route`'s settings with their defaults instead, as the
    /// TOML file `--route-config` reads (every field; edit a copy).
    #[arg(long)]
    pub route_defaults: bool,
}

/// `nav-robot navigators`: the registry's names and summaries, or the
/// route navigator's default settings (exit code 0; 2 when they cannot be
/// written as TOML).
fn navigators(args: &NavigatorsArgs) -> i32 {
    if !args.route_defaults {
        for e in crate::navigator::NAVIGATORS {
            println!("{:<12} {}", e.name, e.summary);
        }
        return 0;
    }
    match toml::to_string(&crate::navigator::route::RouteConfig::default()) {
        Ok(text) => {
            println!(
                "# fuzzy-route's settings (RouteConfig), every field at its default;\n\
                 # pass an edited copy with --route-config FILE (run, sweep, bench).\n\
                 # Each field is documented in nav-robot/src/navigator/route/config.rs.\n"
            );
            print!("{text}");
            0
        }
        Err(e) => {
            eprintln!("error: the route settings cannot be written as TOML: {e}");
            2
        }
    }
}

/// Runs the command (its arguments were checked by clap's value parsers:
/// a bad `--seeds` or `--noise-scale` exits with 2 before this); returns the
/// process exit code (0 all reached, 1 some
/// scenario did not reach its target, 2 a scenario or spec failed to load
/// or an output could not be written).
pub fn main_with(cli: Cli) -> i32 {
    match cli.command {
        Command::Run(args) => run(args),
        Command::Sweep(args) => sweep(args),
        Command::Bench(args) => crate::bench::command::bench(args),
        Command::BenchMerge(args) => crate::bench::command::bench_merge(args),
        Command::Navigators(args) => navigators(&args),
        Command::Gen(args) => gen_scenes(args),
        Command::Feasibility(args) => crate::oracle::command::feasibility(args),
        Command::Study(args) => crate::study::command::study(args),
        Command::Tune(args) => crate::study::command::tune_command(args),
    }
}

/// `gen`: exit 0 when every scene was written, 2 otherwise.
fn gen_scenes(args: GenArgs) -> i32 {
    match crate::families::files::write_scenes(
        args.family,
        args.count,
        args.seed,
        args.split,
        &args.out,
    ) {
        Ok(written) => {
            for w in written {
                println!("{}  shortest path {:.3} m", w.path.display(), w.shortest_path_m);
            }
            0
        }
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            2
        }
    }
}

/// An error and its sources, `: `-separated.
pub fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut src = e.source();
    while let Some(c) = src {
        s.push_str(": ");
        s.push_str(&c.to_string());
        src = c.source();
    }
    s
}

fn load_all(paths: &[PathBuf], code: &mut i32) -> Vec<Scenario> {
    let paths = if paths.is_empty() { paper_scenarios() } else { paths.to_vec() };
    let mut out = Vec::new();
    for p in &paths {
        match Scenario::from_file(p) {
            Ok(s) => out.push(s),
            Err(e) => {
                eprintln!("error: {e}");
                *code = 2;
            }
        }
    }
    out
}

/// `sweep`: exit 0 when every run reached its target, 1 when some did not,
/// 2 on a load error or a bad option.
fn sweep(args: SweepArgs) -> i32 {
    let seeds = args.seeds.0;
    let mut code = 0;
    let mut scenarios = load_all(&args.scenarios, &mut code);
    if code != 0 {
        return code;
    }
    for s in &mut scenarios {
        crate::sweep::scale_noise(s, args.noise_scale);
        if args.no_escape {
            s.navigator.escape = false;
        }
    }
    let factory = match args.controllers.factory() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            return 2;
        }
    };
    let results = crate::sweep::run_all(&scenarios, &seeds, factory.as_ref());
    let rows = crate::sweep::summarise(&results);
    if args.json {
        match serde_json::to_string_pretty(&rows) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return 2;
            }
        }
    } else {
        print!("{}", crate::sweep::summary_table(&rows));
    }
    if results.iter().all(|(_, m)| m.reached) { 0 } else { 1 }
}

fn run(args: RunArgs) -> i32 {
    let paths = if args.scenarios.is_empty() { paper_scenarios() } else { args.scenarios.clone() };
    let mut code = 0;
    let mut scenarios = Vec::new();
    for p in &paths {
        match Scenario::from_file(p) {
            Ok(mut s) => {
                if let Some(seed) = args.seed {
                    s.seed = seed;
                }
                if args.no_escape {
                    s.navigator.escape = false;
                }
                scenarios.push(s);
            }
            Err(e) => {
                eprintln!("error: {e}");
                code = 2;
            }
        }
    }
    // Load and check the navigator's specs once, for a clean error.
    let factory = match args.controllers.factory() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            return 2;
        }
    };
    // Each run's metrics and files: `<scenario>.csv`, `.svg`, and for a
    // navigator with a map (`fuzzy-route`) `<scenario>-map.svg`, the map
    // and route at the end.
    type Files = Vec<(String, String)>;
    let results: Vec<Result<(Metrics, Files), String>> = scenarios
        .into_par_iter()
        .map(|sc| {
            let mut sim = Sim::new(sc.clone(), factory.build(&sc));
            let ep = sim.run();
            let name = &ep.metrics.scenario;
            let mut files = vec![
                (format!("{name}.csv"), crate::csv::to_csv(&ep)),
                (
                    format!("{name}.svg"),
                    crate::plot::render_svg(&sc, &ep).map_err(|e| e.to_string())?,
                ),
            ];
            if let Some(map) = sim.map_view() {
                let svg =
                    crate::map_plot::render_map_svg(&sc, &ep, &map).map_err(|e| e.to_string())?;
                files.push((format!("{name}-map.svg"), svg));
            }
            Ok((ep.metrics, files))
        })
        .collect();
    let mut rows = Vec::new();
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("error: cannot create `{}`: {e}", args.out.display());
        return 2;
    }
    for r in results {
        match r {
            Ok((m, files)) => {
                for (file, body) in files {
                    let f = args.out.join(file);
                    if let Err(e) = std::fs::write(&f, body) {
                        eprintln!("error: cannot write `{}`: {e}", f.display());
                        code = 2;
                    }
                }
                rows.push(m);
            }
            Err(e) => {
                eprintln!("error: {e}");
                code = 2;
            }
        }
    }
    if args.json {
        match serde_json::to_string_pretty(&rows) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                code = 2;
            }
        }
    } else if !rows.is_empty() {
        print!("{}", table(&rows));
    }
    let missed: Vec<String> = rows
        .iter()
        .filter(|m| !m.reached)
        .map(|m| format!("{} ({})", m.scenario, crate::sweep::Outcome::of(m).name()))
        .collect();
    if !missed.is_empty() {
        eprintln!("did not reach the target: {}", missed.join(", "));
        if code == 0 {
            code = 1;
        }
    }
    code
}

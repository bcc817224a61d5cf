//! `nav-robot study` and `nav-robot tune`.

use super::arms::{ArmsError, Driver, SpecPair, arms};
use super::cells::{Cell, cells, table};
use super::runner::{Grid, Record, progress, run_grid};
use super::tune::{Budget, dev_episodes, dimension, tune};
use super::{LEVELS, SCALES};
use crate::controllers::workspace_specs_dir;
use crate::families::Family;
use crate::families::split::Split;
use fuzzy_dsl::model::Model;
use fuzzy_dsl::transform::fou::{rewrite_sets, scale_source};
use serde::Serialize;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Options of `study`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  nav-robot study --quick\n  \
    nav-robot study --episodes 1000 --heatmap docs/study/untuned.svg --json > untuned.json\n  \
    nav-robot study --it2 specs/variants/tuned/it2 --t1 specs/variants/tuned/type1")]
pub struct StudyArgs {
    /// The whole grid with 40 episodes per cell instead of `--episodes`:
    /// a smoke run, not a result.
    #[arg(long)]
    pub quick: bool,
    /// Paired episodes per (family, level) cell.
    #[arg(long, default_value_t = 1000,
          value_parser = clap::value_parser!(u64).range(1..=crate::bench::command::MAX_EPISODES))]
    pub episodes: u64,
    /// Families (default: the five tuned ones; held-out families only when
    /// named, on `--split test`).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub families: Vec<Family>,
    /// Uncertainty levels (default 0,1,2,4,8).
    #[arg(long, value_delimiter = ',')]
    pub levels: Vec<f64>,
    /// FOU scales; 0 must come first (default 0,0.25,0.5,1,2).
    #[arg(long, value_delimiter = ',')]
    pub scales: Vec<f64>,
    /// Base seed of the episode seeds.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Seed half (`test` for reported numbers; `dev` while tuning).
    #[arg(long, value_enum, default_value_t = Split::Test)]
    pub split: Split,
    /// Directory with the IT2 `flc_rt.fzl` and `flc_ro.fzl` to scale
    /// (default: the workspace's specs/).
    #[arg(long)]
    pub it2: Option<PathBuf>,
    /// Directory with type-1 specs to use as the scale-0 arm (the equally
    /// tuned twins) instead of the IT2 specs at scale 0.
    #[arg(long)]
    pub t1: Option<PathBuf>,
    /// Only episodes `i` with `i mod N = K − 1` (K/N, like bench).
    #[arg(long, default_value = "1/1", value_parser = parse_shard)]
    pub shard: (u64, u64),
    /// Print JSON (config, cells, per-episode records) instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the heatmap SVG here.
    #[arg(long)]
    pub heatmap: Option<PathBuf>,
    /// The navigator driving every arm's FLC-RT and FLC-RO.
    #[arg(long, value_enum, default_value_t = Driver::FuzzyIt2)]
    pub navigator: Driver,
}

/// `K/N` with 1 ≤ K ≤ N.
fn parse_shard(s: &str) -> Result<(u64, u64), String> {
    let (k, n) = s.split_once('/').ok_or_else(|| format!("`{s}` is not K/N"))?;
    let num = |p: &str| p.trim().parse::<u64>().map_err(|_| format!("`{p}` is not a whole number"));
    let (k, n) = (num(k)?, num(n)?);
    if k == 0 || n == 0 || k > n {
        return Err(format!("`{s}`: need 1 ≤ K ≤ N"));
    }
    Ok((k, n))
}

/// What `study --json` prints.
#[derive(Debug, Serialize)]
pub struct StudyJson<'a> {
    /// The navigator driving the arms.
    pub navigator: &'static str,
    /// Where the IT2 specs come from.
    pub it2: String,
    /// Where the type-1 arm comes from.
    pub type1: String,
    /// FOU scales (arm order).
    pub scales: &'a [f64],
    /// Levels.
    pub levels: &'a [f64],
    /// Episodes per cell.
    pub episodes: u64,
    /// Base seed.
    pub seed: u64,
    /// Seed half.
    pub split: &'static str,
    /// `[K, N]`.
    pub shard: [u64; 2],
    /// Wall-clock seconds.
    pub seconds: f64,
    /// The cells.
    pub cells: &'a [Cell],
    /// Every episode.
    pub records: &'a [Record],
}

/// `study`: exit 0, or 2 on a bad spec or scene.
pub fn study(args: StudyArgs) -> i32 {
    let levels = if args.levels.is_empty() { LEVELS.to_vec() } else { args.levels.clone() };
    let scales = if args.scales.is_empty() { SCALES.to_vec() } else { args.scales.clone() };
    let families = if args.families.is_empty() { Family::tuned() } else { args.families.clone() };
    if let Some(e) = families.iter().find_map(|f| f.check_split(args.split).err()) {
        eprintln!("error: {e}");
        return 2;
    }
    let mut episodes = args.episodes;
    if args.quick {
        episodes = 40;
    }
    if scales.first() != Some(&0.0)
        || levels.iter().chain(&scales).any(|x| !(x.is_finite() && *x >= 0.0))
    {
        eprintln!("error: --scales must start with 0 and scales and levels must be finite and ≥ 0");
        return 2;
    }
    let it2_dir = args.it2.clone().unwrap_or_else(workspace_specs_dir);
    let it2_label = args.it2.as_ref().map_or("specs/".to_string(), |d| d.display().to_string());
    let built = (|| -> Result<_, ArmsError> {
        let it2 = SpecPair::load(&it2_dir)?;
        let t1 = args.t1.as_deref().map(SpecPair::load).transpose()?;
        let arms = arms(&it2, t1.as_ref(), &scales)?;
        Ok(arms.into_iter().map(|a| a.driven_by(args.navigator)).collect::<Vec<_>>())
    })();
    let arms = match built {
        Ok(a) => a,
        Err(e) => {
            eprintln!("error: {}", crate::cli::error_chain(&e));
            return 2;
        }
    };
    let grid = Grid {
        families,
        levels: levels.clone(),
        episodes,
        seed: args.seed,
        split: args.split,
        shard: args.shard,
    };
    let total = (grid.indices().count() * grid.families.len() * grid.levels.len()) as u64;
    let bar = progress(total, !args.json && std::io::stderr().is_terminal());
    let t0 = Instant::now();
    let records = match run_grid(&grid, &arms, &bar) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {}", crate::cli::error_chain(&e));
            return 2;
        }
    };
    let seconds = t0.elapsed().as_secs_f64();
    let cells = cells(&records, &scales);
    if let Some(path) = &args.heatmap {
        let title = format!(
            "IT2 (FOU scale s) − type-1 success, {} paired test episodes per cell, {}; IT2 specs: {}{}",
            grid.indices().count(),
            args.navigator.name(),
            it2_label,
            args.t1.as_ref().map(|t| format!(", type-1: {}", t.display())).unwrap_or_default()
        );
        if let Err(e) = std::fs::write(path, super::heatmap::svg(&cells, &title)) {
            eprintln!("error: cannot write `{}`: {e}", path.display());
            return 2;
        }
    }
    if args.json {
        let out = StudyJson {
            navigator: args.navigator.name(),
            it2: it2_label.clone(),
            type1: args
                .t1
                .as_ref()
                .map_or("the IT2 specs at FOU scale 0".into(), |t| t.display().to_string()),
            scales: &scales,
            levels: &levels,
            episodes,
            seed: args.seed,
            split: args.split.name(),
            shard: [args.shard.0, args.shard.1],
            seconds,
            cells: &cells,
            records: &records,
        };
        match serde_json::to_string(&out) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return 2;
            }
        }
    } else {
        print!("{}", table(&cells));
        println!(
            "{} episodes × {} arms in {seconds:.1} s ({}; IT2: {}; type-1: {})",
            records.len(),
            arms.len(),
            args.navigator.name(),
            it2_label,
            args.t1.as_ref().map_or("IT2 at FOU 0".into(), |t| t.display().to_string())
        );
    }
    0
}

/// Most candidates per arm `tune` accepts: each costs a full dev bench.
pub const MAX_CANDIDATES: u64 = 10_000;

/// Options of `tune`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Example:\n  nav-robot tune --candidates 40 --episodes 60 --out specs/variants/tuned"
)]
pub struct TuneArgs {
    /// Candidates per arm (the start included).
    #[arg(long, default_value_t = 40,
          value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=MAX_CANDIDATES))]
    pub candidates: usize,
    /// Dev episodes per candidate.
    #[arg(long, default_value_t = 60,
          value_parser = clap::value_parser!(u64).range(1..=crate::bench::command::MAX_EPISODES))]
    pub episodes: u64,
    /// Base seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Writes OUT/it2/flc_{rt,ro}.fzl and OUT/type1/flc_{rt,ro}.fzl.
    #[arg(long, default_value = "specs/variants/tuned")]
    pub out: PathBuf,
}

/// `tune`: both arms, same budget; exit 0, or 2 on an error.
pub fn tune_command(args: TuneArgs) -> i32 {
    match tune_both(&args) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

fn tune_both(args: &TuneArgs) -> Result<(), String> {
    let dir = workspace_specs_dir();
    let it2 = SpecPair::load(&dir).map_err(|e| crate::cli::error_chain(&e))?;
    let t1 = it2.scaled(0.0).map_err(|e| crate::cli::error_chain(&e))?;
    let budget = Budget { candidates: args.candidates, episodes: args.episodes, seed: args.seed };
    let episodes = dev_episodes(&budget).map_err(|e| crate::cli::error_chain(&e))?;
    let command = format!(
        "nav-robot tune --candidates {} --episodes {} --seed {} --out {}",
        args.candidates,
        args.episodes,
        args.seed,
        args.out.display()
    );
    // The texts each arm's tuned specs are written from: the spec files,
    // and for the type-1 arm their scale-0 rewrite (so that unchanged
    // terms are written type-1 too).
    let mut bases = Vec::new();
    for file in ["flc_rt.fzl", "flc_ro.fzl"] {
        let path = dir.join(file);
        let source =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let t1_text = scale_source(file, &source, 0.0).map_err(|e| format!("{file}: {e}"))?;
        bases.push((file, source, t1_text));
    }
    let base_of = |name: &str, i: usize| -> Result<(String, Model), String> {
        let (file, source, t1_text) = &bases[i];
        let text = if name == "type1" { t1_text } else { source };
        let spec = fuzzy_dsl::Spec::from_source(file, text).map_err(|e| format!("{file}: {e}"))?;
        Ok((text.clone(), spec.model().clone()))
    };
    let write = |name: &str, pair: &SpecPair| -> Result<[String; 2], String> {
        let mut out = [String::new(), String::new()];
        for (i, spec) in [&pair.rt, &pair.ro].into_iter().enumerate() {
            let (text, model) = base_of(name, i)?;
            out[i] = rewrite_sets(bases[i].0, &text, &model, spec.model())
                .map_err(|e| format!("{}: {e}", bases[i].0))?;
        }
        Ok(out)
    };
    for (name, start) in [("it2", &it2), ("type1", &t1)] {
        let t0 = Instant::now();
        eprintln!(
            "{name}: {} parameters, {} candidates × {} dev episodes",
            dimension(start),
            args.candidates,
            args.episodes
        );
        let tuned = tune(
            start,
            &budget,
            &episodes,
            |p| write(name, p).is_ok(),
            |k, s, best| {
                let s = s.map_or("no valid draw".into(), |s| format!("{s:.4}"));
                eprintln!("  {name} candidate {k:>3}: {s} (best {best:.4})");
            },
        )
        .map_err(|e| crate::cli::error_chain(&e))?;
        eprintln!(
            "{name}: score {:.4} → {:.4} in {:.0} s",
            tuned.start_score,
            tuned.score,
            t0.elapsed().as_secs_f64()
        );
        let texts = write(name, &tuned.pair)?;
        let out = args.out.join(name);
        std::fs::create_dir_all(&out)
            .map_err(|e| format!("cannot create `{}`: {e}", out.display()))?;
        for (i, text) in texts.iter().enumerate() {
            let header = format!(
                "// TUNED: made by `{command}` (the {name} arm of the fair protocol,\n\
                 // nav-robot/src/study/tune.rs: local random search over every term's\n\
                 // position and width, {} candidates × {} dev episodes; dev score\n\
                 // {:.4} → {:.4}). The comments below describe the untuned spec.\n",
                args.candidates, args.episodes, tuned.start_score, tuned.score
            );
            let path = out.join(bases[i].0);
            std::fs::write(&path, header + text)
                .map_err(|e| format!("cannot write `{}`: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}

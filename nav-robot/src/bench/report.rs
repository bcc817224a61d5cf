//! `--report DIR`: `DIR/index.html`, a static page (no script) with the
//! outcome rates and their Wilson whiskers per family and navigator, the
//! SPL distributions, the tables, and a gallery of the worst failures,
//! each with its trajectory (`DIR/gallery/*.svg`, [`crate::plot::render_svg`])
//! and the command that reproduces it. Also `--trace DIR` (every run of an
//! `--only` episode as scenario TOML, trajectory CSV and SVG).
//!
//! The worst failures of a navigator are its failed episodes ordered by how
//! many of the other navigators succeeded on the same episode (most first:
//! the failures that were avoidable), then by the shortest path (shortest
//! first: the easiest scenes), then family and index;
//! [`GALLERY_PER_NAVIGATOR`] of them per navigator.

use super::aggregate::Summary;
use super::charts::{escape, rate_chart, spl_chart};
use super::table::p_value;
use super::{BenchError, BenchResult, EpisodeRow, runner};
use crate::metrics::SAFETY_DISTANCE_M;
use crate::navigator::NavigatorFactory;
use crate::stats::Rate;
use crate::sweep::Outcome;
use rayon::prelude::*;
use std::fmt::Write;
use std::path::Path;

/// Failures shown per navigator.
pub const GALLERY_PER_NAVIGATOR: usize = 3;

/// A failure chosen for the gallery.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure<'a> {
    /// The navigator's index in the config.
    pub navigator: usize,
    /// The episode.
    pub row: &'a EpisodeRow,
    /// How many other navigators succeeded on it.
    pub others_succeeded: usize,
}

/// The worst failures of each navigator (see the module docs), navigator by
/// navigator.
pub fn worst_failures(result: &BenchResult, per_navigator: usize) -> Vec<Failure<'_>> {
    let fam_pos = |r: &EpisodeRow| result.config.families.iter().position(|&f| f == r.family);
    let mut out = Vec::new();
    for n in 0..result.config.navigators.len() {
        let mut fails: Vec<Failure<'_>> = result
            .rows
            .iter()
            .filter(|r| r.runs.get(n).is_some_and(|x| x.outcome != Outcome::Success))
            .map(|row| Failure {
                navigator: n,
                row,
                others_succeeded: row
                    .runs
                    .iter()
                    .enumerate()
                    .filter(|&(m, x)| m != n && x.outcome == Outcome::Success)
                    .count(),
            })
            .collect();
        fails.sort_by(|a, b| {
            b.others_succeeded
                .cmp(&a.others_succeeded)
                .then(a.row.shortest_m.total_cmp(&b.row.shortest_m))
                .then(fam_pos(a.row).cmp(&fam_pos(b.row)))
                .then(a.row.index.cmp(&b.row.index))
        });
        out.extend(fails.into_iter().take(per_navigator));
    }
    out
}

/// The command that re-runs episode `row` with navigator `navigator` and
/// writes its trajectory into `trace/`.
pub fn reproduce_command(result: &BenchResult, navigator: &str, row: &EpisodeRow) -> String {
    format!(
        "nav-robot bench --navigators {navigator} --families {} --seed {} --split {} --only {} --trace trace",
        row.family.name(),
        result.config.seed,
        result.config.split.name(),
        row.index
    )
}

/// The same episode through scenario files: `nav-robot gen` writes
/// episodes `0..=index` of the family, `nav-robot run` drives one.
pub fn gen_run_command(result: &BenchResult, navigator: &str, row: &EpisodeRow) -> String {
    let (family, split) = (row.family, result.config.split);
    format!(
        "nav-robot gen --family {family} --count {} --seed {} --split {} --out scenes && nav-robot run scenes/{}.toml --navigator {navigator}",
        row.index + 1,
        result.config.seed,
        split.name(),
        crate::families::files::scene_stem(family, split, row.index),
    )
}

/// The command that re-runs the whole bench.
pub fn run_command(result: &BenchResult) -> String {
    let c = &result.config;
    let eps = match c.only {
        Some(i) => format!("--only {i}"),
        None => format!("--episodes {}", c.episodes),
    };
    format!(
        "nav-robot bench --navigators {} --families {} {eps} --seed {} --split {}",
        c.navigators.join(","),
        c.families.iter().map(|f| f.name()).collect::<Vec<_>>().join(","),
        c.seed,
        c.split.name()
    )
}

fn file_stem(navigator: &str, row: &EpisodeRow) -> String {
    format!("{navigator}-{}-{}", row.family.name(), row.index)
}

fn create_dir(dir: &Path) -> Result<(), BenchError> {
    std::fs::create_dir_all(dir)
        .map_err(|source| BenchError::Io { path: dir.to_path_buf(), source })
}

fn write_file(path: &Path, body: &str) -> Result<(), BenchError> {
    std::fs::write(path, body).map_err(|source| BenchError::Io { path: path.to_path_buf(), source })
}

/// Re-runs `row` with navigator `n` and renders its trajectory; also says
/// whether the re-run ended as the recorded run did.
/// An episode run again: its scene, trajectory, plot, whether its outcome
/// is the recorded one, and the navigator's map at the end.
struct Replay {
    scene: crate::families::GeneratedScene,
    ep: crate::sim::Episode,
    svg: String,
    same: bool,
    map: Option<crate::navigator::map_view::MapView>,
}

fn replay(
    result: &BenchResult,
    factories: &[Box<dyn NavigatorFactory>],
    n: usize,
    row: &EpisodeRow,
) -> Result<Replay, BenchError> {
    let cfg = &result.config;
    let scene = runner::scene(row.family, cfg.seed, cfg.split, row.index)?;
    let (ep, map) = runner::trace(&scene, factories[n].as_ref());
    let svg =
        crate::plot::render_svg(&scene.scenario, &ep).map_err(|e| plot_error(result, n, row, e))?;
    let same = row.runs.get(n).is_some_and(|r| r.outcome == Outcome::of(&ep.metrics));
    Ok(Replay { scene, ep, svg, same, map })
}

fn plot_error(
    result: &BenchResult,
    n: usize,
    row: &EpisodeRow,
    source: crate::plot::PlotError,
) -> BenchError {
    BenchError::Plot {
        navigator: result.config.navigators[n].clone(),
        family: row.family,
        index: row.index,
        source,
    }
}

/// `--trace DIR`: every run of the result (meant for an `--only` episode)
/// as `<navigator>-<family>-<index>.{toml,csv,svg}`, and for navigators
/// with a map ([`Navigator::map_view`](crate::navigator::Navigator::map_view))
/// `<navigator>-<family>-<index>-map.svg`: the map and route at the end.
pub fn trace_dir(
    result: &BenchResult,
    factories: &[Box<dyn NavigatorFactory>],
    dir: &Path,
) -> Result<(), BenchError> {
    create_dir(dir)?;
    for row in &result.rows {
        for (n, name) in result.config.navigators.iter().enumerate() {
            let Replay { scene, ep, svg, map, .. } = replay(result, factories, n, row)?;
            let stem = dir.join(file_stem(name, row));
            if let Some(map) = &map {
                let plot = crate::map_plot::render_map_svg(&scene.scenario, &ep, map)
                    .map_err(|e| plot_error(result, n, row, e))?;
                write_file(&dir.join(format!("{}-map.svg", file_stem(name, row))), &plot)?;
            }
            let comment = format!("{}: {name}", reproduce_command(result, name, row));
            let toml = crate::families::files::to_toml(&scene.scenario, &comment)
                .map_err(BenchError::Scene)?;
            write_file(&stem.with_extension("toml"), &toml)?;
            write_file(&stem.with_extension("csv"), &crate::csv::to_csv(&ep))?;
            write_file(&stem.with_extension("svg"), &svg)?;
        }
    }
    Ok(())
}

fn rate_cell(r: &Rate) -> String {
    format!(
        "{:.1}&nbsp;% <small>[{:.1}, {:.1}]</small>",
        100.0 * r.rate,
        100.0 * r.lo,
        100.0 * r.hi
    )
}

fn opt(x: Option<f64>, prec: usize) -> String {
    x.map_or_else(|| "–".to_string(), |v| format!("{v:.prec$}"))
}

const STYLE: &str = "body{font-family:sans-serif;margin:2em;max-width:1200px}\
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}\
th{background:#f3f3f3}td.l,th.l{text-align:left}code,pre{background:#f6f6f6;padding:2px 4px}\
figure{display:inline-block;margin:0 1em 1.5em 0;width:560px;vertical-align:top}\
figure img{width:560px;border:1px solid #ccc}figcaption{font-size:13px}";

/// Writes `DIR/index.html` and `DIR/gallery/`.
pub fn write(
    result: &BenchResult,
    summary: &Summary,
    factories: &[Box<dyn NavigatorFactory>],
    dir: &Path,
) -> Result<(), BenchError> {
    let gallery = dir.join("gallery");
    create_dir(&gallery)?;
    let cfg = &result.config;
    let fams: Vec<String> = cfg.families.iter().map(|f| f.name().to_string()).collect();
    let nf = fams.len();
    let by_nav = |g: &dyn Fn(&super::aggregate::Cell) -> Rate| -> Vec<Vec<Rate>> {
        summary.cells.chunks(nf.max(1)).map(|cs| cs.iter().map(g).collect()).collect()
    };
    let spl: Vec<Vec<Vec<f64>>> = (0..cfg.navigators.len())
        .map(|n| {
            cfg.families
                .iter()
                .map(|&f| {
                    result
                        .rows
                        .iter()
                        .filter(|r| r.family == f)
                        .filter_map(|r| r.runs.get(n).map(|x| x.spl(r.shortest_m)))
                        .collect()
                })
                .collect()
        })
        .collect();

    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>nav-robot bench</title><style>{STYLE}</style></head><body>\n<h1>nav-robot bench</h1>\n<p>{} navigators × {} families × {} episodes per family ({} split, base seed {}, shard {}).</p>\n<pre>{}</pre>\n",
        cfg.navigators.len(),
        nf,
        result.config.indices().end - result.config.indices().start,
        cfg.split.name(),
        cfg.seed,
        result.shard,
        escape(&run_command(result)),
    );
    h.push_str("<h2>Outcomes</h2>\n");
    for (id, title, g) in [
        (
            "success-rate",
            "Success rate",
            (|c: &super::aggregate::Cell| c.success) as fn(&_) -> Rate,
        ),
        ("collision-rate", "Collision rate", |c| c.collision),
        ("gave-up-rate", "Gave-up rate", |c| c.gave_up),
        ("timeout-rate", "Timeout rate", |c| c.timeout),
    ] {
        h.push_str(&rate_chart(id, title, &fams, &cfg.navigators, &by_nav(&g)));
        h.push('\n');
    }
    h.push_str("<h2>SPL</h2>\n<p>SPL per episode against the planner's shortest path (failures count 0): box from the first to the third quartile, median line, whiskers at the extremes, mean as a diamond.</p>\n");
    h.push_str(&spl_chart("spl", "SPL distribution", &fams, &cfg.navigators, &spl));
    h.push('\n');

    h.push_str("<h2>Table</h2>\n<table id=\"cells\"><tr><th class=\"l\">navigator</th><th class=\"l\">family</th><th>n</th><th>success [95 % CI]</th><th>collision</th><th>hit by mover</th><th>gave up</th><th>timeout</th><th>SPL</th><th>median time to goal (s)</th><th>min clearance (m)</th><th>mean min clearance (m)</th><th>time near (%)</th><th>Σ|Δθ| (rad)</th><th>|Δv|/Δt (m/s²)</th><th>µs/step</th></tr>\n");
    for (i, c) in summary.cells.iter().enumerate() {
        let us = result.timing.cells.get(i / nf.max(1)).and_then(|v| v.get(i % nf.max(1)));
        let _ = writeln!(
            h,
            "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>{}<td>{}</td></tr>",
            escape(&c.navigator),
            c.family.name(),
            c.n,
            rate_cell(&c.success),
            rate_cell(&c.collision),
            rate_cell(&c.hit_by_mover),
            rate_cell(&c.gave_up),
            rate_cell(&c.timeout),
            c.measures()
                .iter()
                .map(|&(v, p)| format!("<td>{}</td>", opt(v, p)))
                .collect::<String>(),
            opt(us.map(|t| t.us_per_step()), 2),
        );
    }
    let _ = writeln!(
        h,
        "</table>\n<p>Time to goal and smoothness over the successful episodes; clearance and time near obstacles (within {SAFETY_DISTANCE_M} m) over all. µs/step is wall time in the navigator on the machine that ran it.</p>"
    );
    if !summary.paired.is_empty() {
        h.push_str("<h2>Paired comparisons</h2>\n<p>McNemar's exact test on the same episodes: b = A succeeded where B failed, c = the reverse.</p>\n<table id=\"paired\"><tr><th class=\"l\">family</th><th class=\"l\">A</th><th class=\"l\">B</th><th>n</th><th>both</th><th>b</th><th>c</th><th>neither</th><th>p</th></tr>\n");
        for p in &summary.paired {
            let _ = writeln!(
                h,
                "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                escape(&p.family),
                escape(&p.navigator_a),
                escape(&p.navigator_b),
                p.n,
                p.both,
                p.b,
                p.c,
                p.neither,
                p_value(p.p)
            );
        }
        h.push_str("</table>\n");
    }

    h.push_str("<h2>Worst failures</h2>\n<p>Per navigator, the failures most other navigators avoided, then the shortest scenes first. Each command re-runs the episode and writes its scenario TOML, CSV and SVG into <code>trace/</code>.</p>\n<div id=\"gallery\">\n");
    let chosen = worst_failures(result, GALLERY_PER_NAVIGATOR);
    let replays: Vec<Result<_, BenchError>> =
        chosen.par_iter().map(|f| replay(result, factories, f.navigator, f.row)).collect();
    if chosen.is_empty() {
        h.push_str("<p>No failures.</p>\n");
    }
    for (f, rep) in chosen.iter().zip(replays) {
        let Replay { ep, svg, same, .. } = rep?;
        let name = &cfg.navigators[f.navigator];
        let file = format!("{}.svg", file_stem(name, f.row));
        write_file(&gallery.join(&file), &svg)?;
        let outcome = f.row.runs.get(f.navigator).map_or("?", |r| Outcome::name(r.outcome));
        let check = if same {
            String::new()
        } else {
            format!(
                " <strong>The re-run ended in {}: the episode is not reproducible.</strong>",
                Outcome::name(Outcome::of(&ep.metrics))
            )
        };
        let _ = writeln!(
            h,
            "<figure><img src=\"gallery/{f_}\" alt=\"{alt}\"><figcaption><b>{n}</b> on {fam} episode {i} (<code>{scene}</code>): {outcome}; {others} of {total} other navigators succeeded; shortest path {sp:.2} m.{check}<br><code>{cmd}</code><br>or <code>{gen}</code></figcaption></figure>",
            f_ = escape(&file),
            alt = escape(&format!("{name} on {} {}", f.row.family.name(), f.row.index)),
            n = escape(name),
            fam = f.row.family.name(),
            i = f.row.index,
            scene = escape(&f.row.scene),
            others = f.others_succeeded,
            total = cfg.navigators.len() - 1,
            sp = f.row.shortest_m,
            cmd = escape(&reproduce_command(result, name, f.row)),
            gen = escape(&gen_run_command(result, name, f.row)),
        );
    }
    h.push_str("</div>\n</body></html>\n");
    write_file(&dir.join("index.html"), &h)
}

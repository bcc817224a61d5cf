//! Per-(navigator, family) summaries and paired comparisons, folded
//! sequentially from a run's episode rows (in row order, so the floating
//! point sums are the same for a whole run and for merged shards).
//!
//! Which episodes each number covers:
//! - rates, SPL, clearance and the time near obstacles: every episode
//!   (SPL counts a failure as 0, Anderson et al. 2018);
//! - time to goal and smoothness: the successful episodes only (a collision
//!   stops early and a timeout runs to the limit, so theirs do not compare).

use super::{BenchResult, EpisodeRow};
use crate::families::Family;
use crate::stats::{PairedSummary, Rate, wilson};
use crate::sweep::Outcome;
use serde::Serialize;

/// One navigator on one family.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell {
    /// The navigator.
    pub navigator: String,
    /// The family.
    pub family: Family,
    /// Episodes.
    pub n: u64,
    /// Reached the target, with its Wilson 95 % interval.
    pub success: Rate,
    /// Ran into an obstacle (the robot's own doing).
    pub collision: Rate,
    /// Hit by a mover while it would have been hit standing still.
    pub hit_by_mover: Rate,
    /// The navigator declared the target unreachable.
    pub gave_up: Rate,
    /// Ran out of time.
    pub timeout: Rate,
    /// Mean SPL against the planner's shortest path (failures count 0).
    pub spl: Option<f64>,
    /// Median time to the goal of the successful episodes, seconds (the
    /// mean of the two middle ones for an even count).
    pub median_time_to_goal_s: Option<f64>,
    /// Smallest clearance of any episode, metres.
    pub min_clearance_m: Option<f64>,
    /// Mean over episodes of each one's smallest clearance, metres.
    pub mean_min_clearance_m: Option<f64>,
    /// Mean time within the safety distance per episode, seconds.
    pub mean_near_s: Option<f64>,
    /// Time within the safety distance over total time.
    pub near_fraction: Option<f64>,
    /// Mean Σ|Δθ| of the successful episodes, radians.
    pub mean_turn_rad: Option<f64>,
    /// Mean of the successful episodes' mean |Δv|/T, m/s².
    pub mean_abs_accel: Option<f64>,
}

impl Cell {
    /// The measures both tables (text and HTML) print after the rates, in
    /// column order, each with its decimals: SPL, median time to goal, the
    /// smallest and the mean per-episode clearance, time near obstacles (%),
    /// mean Σ|Δθ| and mean |Δv|/Δt.
    pub fn measures(&self) -> [(Option<f64>, usize); 7] {
        [
            (self.spl, 3),
            (self.median_time_to_goal_s, 1),
            (self.min_clearance_m, 3),
            (self.mean_min_clearance_m, 3),
            (self.near_fraction.map(|f| 100.0 * f), 1),
            (self.mean_turn_rad, 2),
            (self.mean_abs_accel, 3),
        ]
    }
}

/// McNemar's test between two navigators on the same episodes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Paired {
    /// A family's name, or `all` for every episode of every family.
    pub family: String,
    /// Navigator A.
    pub navigator_a: String,
    /// Navigator B.
    pub navigator_b: String,
    /// Episodes.
    pub n: u64,
    /// Both succeeded.
    pub both: u64,
    /// McNemar's `b`: A succeeded and B failed.
    pub b: u64,
    /// McNemar's `c`: B succeeded and A failed.
    pub c: u64,
    /// Both failed.
    pub neither: u64,
    /// Exact two-sided p-value.
    pub p: f64,
}

/// Everything derived from a run's rows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Navigator-major, families in config order.
    pub cells: Vec<Cell>,
    /// Every pair of navigators (i < j in config order), per family and
    /// then over all families.
    pub paired: Vec<Paired>,
}

fn mean(xs: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut sum, mut n) = (0.0, 0u64);
    for x in xs {
        sum += x;
        n += 1;
    }
    (n > 0).then(|| sum / n as f64)
}

/// The median (mean of the middle two for an even count).
///
/// ```
/// use nav_robot::bench::aggregate::median;
/// assert_eq!(median(vec![3.0, 1.0, 2.0]), Some(2.0));
/// assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), Some(2.5));
/// assert_eq!(median(vec![]), None);
/// ```
pub fn median(mut xs: Vec<f64>) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    xs.sort_by(f64::total_cmp);
    let m = xs.len() / 2;
    Some(if xs.len() % 2 == 1 { xs[m] } else { 0.5 * (xs[m - 1] + xs[m]) })
}

/// The cell of navigator `nav` (its index in the rows' runs) over `rows`.
pub fn cell(navigator: &str, family: Family, nav: usize, rows: &[&EpisodeRow]) -> Cell {
    let runs: Vec<(&EpisodeRow, &super::Run)> =
        rows.iter().filter_map(|r| r.runs.get(nav).map(|run| (*r, run))).collect();
    let n = runs.len() as u64;
    let count = |o: Outcome| runs.iter().filter(|(_, r)| r.outcome == o).count() as u64;
    let ok = || runs.iter().map(|(_, r)| r).filter(|r| r.outcome == Outcome::Success);
    let total_time: f64 = runs.iter().map(|(_, r)| r.time_s).sum();
    let total_near: f64 = runs.iter().map(|(_, r)| r.near_s).sum();
    Cell {
        navigator: navigator.to_string(),
        family,
        n,
        success: wilson(count(Outcome::Success), n),
        collision: wilson(count(Outcome::Collision), n),
        hit_by_mover: wilson(count(Outcome::HitByMover), n),
        gave_up: wilson(count(Outcome::GaveUp), n),
        timeout: wilson(count(Outcome::Timeout), n),
        spl: mean(runs.iter().map(|(row, r)| r.spl(row.shortest_m))),
        median_time_to_goal_s: median(ok().map(|r| r.time_s).collect()),
        min_clearance_m: runs.iter().map(|(_, r)| r.min_clearance_m).reduce(f64::min),
        mean_min_clearance_m: mean(runs.iter().map(|(_, r)| r.min_clearance_m)),
        mean_near_s: mean(runs.iter().map(|(_, r)| r.near_s)),
        near_fraction: (total_time > 0.0).then(|| total_near / total_time),
        mean_turn_rad: mean(ok().map(|r| r.turn_rad)),
        mean_abs_accel: mean(ok().map(|r| r.mean_abs_accel)),
    }
}

fn paired(family: &str, names: &[String], rows: &[&EpisodeRow]) -> Vec<Paired> {
    let success = |i: usize| -> Vec<bool> {
        rows.iter().map(|r| r.runs.get(i).is_some_and(|x| x.outcome == Outcome::Success)).collect()
    };
    let mut out = Vec::new();
    for i in 0..names.len() {
        for j in i + 1..names.len() {
            // Both lists come from the same rows, so their lengths agree.
            if let Ok(s) = PairedSummary::from_outcomes(&success(i), &success(j)) {
                out.push(Paired {
                    family: family.to_string(),
                    navigator_a: names[i].clone(),
                    navigator_b: names[j].clone(),
                    n: s.n,
                    both: s.both,
                    b: s.only_a,
                    c: s.only_b,
                    neither: s.neither,
                    p: s.p_value,
                });
            }
        }
    }
    out
}

/// Summarises a run.
pub fn summarise(result: &BenchResult) -> Summary {
    let cfg = &result.config;
    let of_family =
        |f: Family| -> Vec<&EpisodeRow> { result.rows.iter().filter(|r| r.family == f).collect() };
    let mut cells = Vec::new();
    for (nav, name) in cfg.navigators.iter().enumerate() {
        for &f in &cfg.families {
            cells.push(cell(name, f, nav, &of_family(f)));
        }
    }
    let mut pairs = Vec::new();
    for &f in &cfg.families {
        pairs.extend(paired(f.name(), &cfg.navigators, &of_family(f)));
    }
    if cfg.families.len() > 1 {
        let all: Vec<&EpisodeRow> = result.rows.iter().collect();
        pairs.extend(paired("all", &cfg.navigators, &all));
    }
    Summary { cells, paired: pairs }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::Run;
    use super::*;

    fn run(outcome: Outcome, time_s: f64, path_m: f64, clr: f64, near_s: f64) -> Run {
        Run {
            outcome,
            time_s,
            path_m,
            min_clearance_m: clr,
            near_s,
            turn_rad: time_s / 10.0,
            mean_abs_accel: 0.1,
        }
    }

    fn row(index: u64, shortest_m: f64, runs: Vec<Run>) -> EpisodeRow {
        EpisodeRow {
            family: crate::families::paper::FAMILY,
            index,
            seed: index,
            scene: String::new(),
            shortest_m,
            runs,
        }
    }

    #[test]
    fn cell_by_hand() {
        use Outcome::*;
        let rows = [
            row(0, 4.0, vec![run(Success, 20.0, 5.0, 0.3, 0.0)]),
            row(1, 6.0, vec![run(Success, 40.0, 6.0, 0.1, 3.0)]),
            row(2, 5.0, vec![run(Collision, 10.0, 2.0, 0.0, 1.0)]),
            row(3, 5.0, vec![run(Timeout, 120.0, 30.0, 0.5, 2.0)]),
        ];
        let refs: Vec<&EpisodeRow> = rows.iter().collect();
        let c = cell("x", crate::families::paper::FAMILY, 0, &refs);
        assert_eq!(c.n, 4);
        assert_eq!((c.success.k, c.collision.k, c.timeout.k), (2, 1, 1));
        // SPL: (4/5 + 6/6 + 0 + 0) / 4 = 0.45.
        assert!((c.spl.unwrap() - 0.45).abs() < 1e-12);
        // Successes' times 20 and 40: median 30.
        assert_eq!(c.median_time_to_goal_s, Some(30.0));
        assert_eq!(c.min_clearance_m, Some(0.0));
        assert!((c.mean_min_clearance_m.unwrap() - 0.225).abs() < 1e-12);
        // Near: 6 s of 190 s; 1.5 s per episode.
        assert!((c.near_fraction.unwrap() - 6.0 / 190.0).abs() < 1e-12);
        assert_eq!(c.mean_near_s, Some(1.5));
        // Turn over the successes: (2 + 4) / 2.
        assert!((c.mean_turn_rad.unwrap() - 3.0).abs() < 1e-12);
        // Nothing at all: no numbers, the uninformative interval.
        let e = cell("x", crate::families::paper::FAMILY, 0, &[]);
        assert_eq!((e.n, e.spl, e.success.lo, e.success.hi), (0, None, 0.0, 1.0));
    }

    #[test]
    fn pairs_count_discordant_episodes() {
        use Outcome::*;
        let s = |o| run(o, 1.0, 1.0, 1.0, 0.0);
        // A/B: (S,S) (S,C) (S,T) (T,S) (C,C): both 1, b 2, c 1, neither 1.
        let rows = [
            row(0, 1.0, vec![s(Success), s(Success)]),
            row(1, 1.0, vec![s(Success), s(Collision)]),
            row(2, 1.0, vec![s(Success), s(Timeout)]),
            row(3, 1.0, vec![s(Timeout), s(Success)]),
            row(4, 1.0, vec![s(Collision), s(Collision)]),
        ];
        let refs: Vec<&EpisodeRow> = rows.iter().collect();
        let p = paired("paper", &["a".into(), "b".into()], &refs);
        assert_eq!(p.len(), 1);
        assert_eq!((p[0].n, p[0].both, p[0].b, p[0].c, p[0].neither), (5, 1, 2, 1, 1));
        // b + c = 3, min 1: 2·(1 + 3)/8 = 1.
        assert_eq!(p[0].p, 1.0);
    }
}

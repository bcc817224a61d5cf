//! Seed sweeps: every (scenario, seed) pair run in parallel with rayon, then
//! summarised per scenario (success / collision / timeout rates, mean time
//! and path length of the successful runs, smallest clearance). The result
//! does not depend on thread scheduling: rayon's indexed `collect` keeps the
//! input order, and the summaries are folded sequentially in that order.

use crate::metrics::Metrics;
use crate::navigator::NavigatorFactory;
use crate::scenario::Scenario;
use crate::sim::Sim;
use rayon::prelude::*;
use serde::Serialize;

/// Most seeds one sweep may run (per scenario).
pub const MAX_SEEDS: u64 = 100_000;

/// Why a seed list was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SeedsError {
    /// A part is not an unsigned integer.
    #[error("bad seed `{text}`: {source}")]
    NotANumber {
        /// The text.
        text: String,
        /// The parse error.
        #[source]
        source: std::num::ParseIntError,
    },
    /// `A..B` with `B < A`.
    #[error("empty seed range `{part}`")]
    EmptyRange {
        /// The range as written.
        part: String,
    },
    /// More than [`MAX_SEEDS`] seeds.
    #[error("more than {max} seeds")]
    TooMany {
        /// The limit.
        max: u64,
    },
    /// Nothing but commas and spaces.
    #[error("no seeds")]
    Empty,
}

/// Parses a seed list: `A..B` or `A..=B` (both inclusive: `1..50` is fifty
/// seeds), a single `N`, or a comma-separated mix of those; at most
/// [`MAX_SEEDS`] seeds in all.
///
/// ```
/// use nav_robot::sweep::parse_seeds;
/// assert_eq!(parse_seeds("1..3").unwrap(), vec![1, 2, 3]);
/// assert_eq!(parse_seeds("7,9..=10").unwrap(), vec![7, 9, 10]);
/// assert!(parse_seeds("5..2").is_err());
/// assert!(parse_seeds("0..18446744073709551615").is_err()); // too many
/// ```
pub fn parse_seeds(s: &str) -> Result<Vec<u64>, SeedsError> {
    let num = |t: &str| {
        t.trim()
            .parse::<u64>()
            .map_err(|source| SeedsError::NotANumber { text: t.to_string(), source })
    };
    let mut out = Vec::new();
    let mut total: u64 = 0;
    for part in s.split(',').filter(|p| !p.trim().is_empty()) {
        let (a, b) = match part.split_once("..") {
            Some((a, b)) => (num(a)?, num(b.strip_prefix('=').unwrap_or(b))?),
            None => {
                let n = num(part)?;
                (n, n)
            }
        };
        if b < a {
            return Err(SeedsError::EmptyRange { part: part.to_string() });
        }
        // Checked: `0..18446744073709551615` has 2⁶⁴ seeds, one more than u64 holds.
        total = match (b - a).checked_add(1).and_then(|n| total.checked_add(n)) {
            Some(t) if t <= MAX_SEEDS => t,
            _ => return Err(SeedsError::TooMany { max: MAX_SEEDS }),
        };
        out.extend(a..=b);
    }
    if out.is_empty() {
        return Err(SeedsError::Empty);
    }
    Ok(out)
}

/// Multiplies a scenario's sonar noise (constant and proportional σ, and
/// the dropout probability, capped at 1) by `k`.
pub fn scale_noise(sc: &mut Scenario, k: f64) {
    sc.sonar.noise_sigma *= k;
    sc.sonar.noise_prop *= k;
    sc.sonar.dropout = (sc.sonar.dropout * k).min(1.0);
}

/// How one run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Outcome {
    /// Reached the target.
    Success,
    /// The robot ran into an obstacle (its own motion made the contact:
    /// [`Contact::RobotHit`](crate::metrics::Contact::RobotHit)).
    Collision,
    /// A mover ran into the robot, which would have been hit standing still
    /// ([`Contact::HitByMover`](crate::metrics::Contact::HitByMover)).
    HitByMover,
    /// The navigator declared the target unreachable before the time limit
    /// ([`Navigator::gave_up`](crate::navigator::Navigator::gave_up)).
    GaveUp,
    /// None of these within the time limit.
    Timeout,
}

impl Outcome {
    /// Every outcome, in report order.
    pub const ALL: [Outcome; 5] = [
        Outcome::Success,
        Outcome::Collision,
        Outcome::HitByMover,
        Outcome::GaveUp,
        Outcome::Timeout,
    ];

    /// Its name in JSON and reports (`success`, `collision`, `hit-by-mover`,
    /// `gave-up`, `timeout`).
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Success => "success",
            Outcome::Collision => "collision",
            Outcome::HitByMover => "hit-by-mover",
            Outcome::GaveUp => "gave-up",
            Outcome::Timeout => "timeout",
        }
    }

    /// The outcome of an episode's metrics.
    pub fn of(m: &Metrics) -> Outcome {
        if m.reached {
            Outcome::Success
        } else if m.collision {
            match m.contact {
                crate::metrics::Contact::HitByMover => Outcome::HitByMover,
                crate::metrics::Contact::RobotHit | crate::metrics::Contact::None => {
                    Outcome::Collision
                }
            }
        } else if m.gave_up {
            Outcome::GaveUp
        } else {
            Outcome::Timeout
        }
    }
}

/// Per-scenario summary of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Number of runs (seeds).
    pub runs: usize,
    /// Fraction that reached the target.
    pub success_rate: f64,
    /// Fraction that collided.
    pub collision_rate: f64,
    /// Fraction the navigator gave up on.
    pub gave_up_rate: f64,
    /// Fraction that ran out of time.
    pub timeout_rate: f64,
    /// Mean time of the successful runs, seconds (0 if none).
    pub mean_time_s: f64,
    /// Mean path length of the successful runs, metres (0 if none).
    pub mean_path_m: f64,
    /// Smallest clearance over all runs, metres.
    pub min_clearance_m: f64,
    /// Mean over runs of each run's smallest clearance, metres.
    pub mean_min_clearance_m: f64,
    /// Seeds that collided, ascending.
    pub collision_seeds: Vec<u64>,
    /// Seeds the navigator gave up on, ascending.
    pub gave_up_seeds: Vec<u64>,
    /// Seeds that timed out, ascending.
    pub timeout_seeds: Vec<u64>,
}

/// Runs every (scenario, seed) pair in parallel and returns the metrics in
/// input order: scenario-major, seeds in the given order, each episode with
/// a fresh navigator from `factory`.
pub fn run_all(
    scenarios: &[Scenario],
    seeds: &[u64],
    factory: &dyn NavigatorFactory,
) -> Vec<(u64, Metrics)> {
    let jobs: Vec<(&Scenario, u64)> =
        scenarios.iter().flat_map(|sc| seeds.iter().map(move |&s| (sc, s))).collect();
    jobs.into_par_iter()
        .map(|(sc, seed)| {
            let mut sc = sc.clone();
            sc.seed = seed;
            let nav = factory.build(&sc);
            (seed, Sim::new(sc, nav).run().metrics)
        })
        .collect()
}

/// Summarises `run_all`'s output per scenario, in order of first appearance.
pub fn summarise(results: &[(u64, Metrics)]) -> Vec<Summary> {
    let mut names: Vec<&str> = Vec::new();
    for (_, m) in results {
        if !names.contains(&m.scenario.as_str()) {
            names.push(&m.scenario);
        }
    }
    names
        .into_iter()
        .map(|name| {
            let runs: Vec<&(u64, Metrics)> =
                results.iter().filter(|(_, m)| m.scenario == name).collect();
            let n = runs.len().max(1) as f64;
            let seeds_of = |o: Outcome| -> Vec<u64> {
                let mut v: Vec<u64> =
                    runs.iter().filter(|(_, m)| Outcome::of(m) == o).map(|(s, _)| *s).collect();
                v.sort_unstable();
                v
            };
            let ok: Vec<&Metrics> = runs.iter().map(|(_, m)| m).filter(|m| m.reached).collect();
            let mean = |f: fn(&Metrics) -> f64| {
                if ok.is_empty() {
                    0.0
                } else {
                    ok.iter().map(|m| f(m)).sum::<f64>() / ok.len() as f64
                }
            };
            // Either party's doing: a collision.
            let mut collision_seeds = seeds_of(Outcome::Collision);
            collision_seeds.extend(seeds_of(Outcome::HitByMover));
            collision_seeds.sort_unstable();
            let gave_up_seeds = seeds_of(Outcome::GaveUp);
            let timeout_seeds = seeds_of(Outcome::Timeout);
            Summary {
                scenario: name.to_string(),
                runs: runs.len(),
                success_rate: ok.len() as f64 / n,
                collision_rate: collision_seeds.len() as f64 / n,
                gave_up_rate: gave_up_seeds.len() as f64 / n,
                timeout_rate: timeout_seeds.len() as f64 / n,
                mean_time_s: mean(|m| m.time_s),
                mean_path_m: mean(|m| m.path_length_m),
                min_clearance_m: runs
                    .iter()
                    .map(|(_, m)| m.min_clearance_m)
                    .fold(f64::INFINITY, f64::min),
                mean_min_clearance_m: runs.iter().map(|(_, m)| m.min_clearance_m).sum::<f64>() / n,
                collision_seeds,
                gave_up_seeds,
                timeout_seeds,
            }
        })
        .collect()
}

fn seed_list(v: &[u64]) -> String {
    if v.is_empty() {
        "-".to_string()
    } else {
        v.iter().map(u64::to_string).collect::<Vec<_>>().join(",")
    }
}

/// A plain-text table of summaries, one row per scenario.
pub fn summary_table(rows: &[Summary]) -> String {
    let mut s = format!(
        "{:<12} {:>5} {:>8} {:>9} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9}  failures (c: collision, g: gave up, t: timeout)\n",
        "scenario",
        "runs",
        "success",
        "collision",
        "gave_up",
        "timeout",
        "time_s",
        "path_m",
        "min_clr",
        "mean_clr"
    );
    for r in rows {
        s.push_str(&format!(
            "{:<12} {:>5} {:>8.3} {:>9.3} {:>8.3} {:>8.3} {:>8.1} {:>8.2} {:>9.3} {:>9.3}  c: {}  g: {}  t: {}\n",
            r.scenario,
            r.runs,
            r.success_rate,
            r.collision_rate,
            r.gave_up_rate,
            r.timeout_rate,
            r.mean_time_s,
            r.mean_path_m,
            r.min_clearance_m,
            r.mean_min_clearance_m,
            seed_list(&r.collision_seeds),
            seed_list(&r.gave_up_seeds),
            seed_list(&r.timeout_seeds),
        ));
    }
    s
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn seeds_parse() {
        assert_eq!(parse_seeds("3").unwrap(), vec![3]);
        assert_eq!(parse_seeds("1..50").unwrap().len(), 50);
        assert!(parse_seeds("x").is_err());
        assert_eq!(parse_seeds(" , "), Err(SeedsError::Empty));
        // 1..100000 is exactly MAX_SEEDS; one more is refused, as is the full u64 range.
        assert_eq!(parse_seeds("1..100000").unwrap().len(), 100_000);
        assert_eq!(parse_seeds("1..100000,7"), Err(SeedsError::TooMany { max: MAX_SEEDS }));
        assert_eq!(
            parse_seeds("0..18446744073709551615"),
            Err(SeedsError::TooMany { max: MAX_SEEDS })
        );
        assert_eq!(parse_seeds("9..2"), Err(SeedsError::EmptyRange { part: "9..2".into() }));
    }
}

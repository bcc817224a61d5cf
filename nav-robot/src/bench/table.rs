//! The text tables `bench` prints: one line per (navigator, family) cell,
//! then McNemar's test for every pair of navigators.

use super::BenchResult;
use super::aggregate::{Cell, Summary};
use crate::metrics::SAFETY_DISTANCE_M;
use crate::stats::Rate;

fn pct(r: &Rate) -> String {
    format!("{:5.1} [{:5.1},{:5.1}]", 100.0 * r.rate, 100.0 * r.lo, 100.0 * r.hi)
}

fn opt(x: Option<f64>, prec: usize) -> String {
    x.map_or_else(|| "-".to_string(), |v| format!("{v:.prec$}"))
}

/// A p-value: 4 decimals, scientific below 10⁻⁴, and `<1e-300` where
/// the exact value underflows `f64`.
///
/// ```
/// use nav_robot::bench::table::p_value;
/// assert_eq!(p_value(0.0625), "0.0625");
/// assert_eq!(p_value(3.1e-5), "3.1e-5");
/// assert_eq!(p_value(0.0), "<1e-300");
/// ```
pub fn p_value(p: f64) -> String {
    if p >= 1e-4 {
        format!("{p:.4}")
    } else if p > 0.0 {
        format!("{p:.1e}")
    } else {
        "<1e-300".to_string()
    }
}

/// The cells' table.
pub fn cells(result: &BenchResult, summary: &Summary) -> String {
    let mut s = format!(
        "{:<11} {:<9} {:>6}  {:<19}  {:<19}  {:<19}  {:<19}  {:<19} {:>6} {:>7} {:>7} {:>7} {:>6} {:>7} {:>7} {:>8}\n",
        "navigator",
        "family",
        "n",
        "success % [95% CI]",
        "collision %",
        "hit by mover %",
        "gave up %",
        "timeout %",
        "SPL",
        "t_goal",
        "clr_min",
        "clr_avg",
        "near%",
        "turn",
        "|dv|/dt",
        "us/step",
    );
    let fams = result.config.families.len();
    for (i, c) in summary.cells.iter().enumerate() {
        let t = result.timing.cells.get(i / fams.max(1)).and_then(|v| v.get(i % fams.max(1)));
        s.push_str(&row(c, t.map(|t| t.us_per_step())));
    }
    s.push_str(&format!(
        "collision: the robot ran into an obstacle; hit by mover: a mover ran into it (it would have been hit standing still); \
         gave up: the navigator declared the target unreachable; \
         t_goal: median time to goal (s) and turn (Σ|Δθ|, rad), |dv|/dt (m/s²): successful episodes; \
         clr: smallest clearance (m), of all episodes and mean per episode; \
         near%: time within {SAFETY_DISTANCE_M} m of an obstacle; us/step: wall time in the navigator\n"
    ));
    s
}

fn row(c: &Cell, us: Option<f64>) -> String {
    // Column widths of the measures, as in the header.
    let widths = [6, 7, 7, 7, 6, 7, 7];
    let measures: String =
        c.measures().iter().zip(widths).map(|(&(v, p), w)| format!(" {:>w$}", opt(v, p))).collect();
    format!(
        "{:<11} {:<9} {:>6}  {}  {}  {}  {}  {}{measures} {:>8}\n",
        c.navigator,
        c.family.name(),
        c.n,
        pct(&c.success),
        pct(&c.collision),
        pct(&c.hit_by_mover),
        pct(&c.gave_up),
        pct(&c.timeout),
        opt(us, 2),
    )
}

/// The paired comparisons' table (empty with fewer than two navigators).
pub fn paired(summary: &Summary) -> String {
    if summary.paired.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "McNemar (exact, two-sided) on the same episodes: b = A succeeded where B failed, c = the reverse\n",
    );
    s.push_str(&format!(
        "{:<9} {:<10} {:<10} {:>6} {:>6} {:>6} {:>9}\n",
        "family", "A", "B", "n", "b", "c", "p"
    ));
    for p in &summary.paired {
        s.push_str(&format!(
            "{:<9} {:<10} {:<10} {:>6} {:>6} {:>6} {:>9}\n",
            p.family,
            p.navigator_a,
            p.navigator_b,
            p.n,
            p.b,
            p.c,
            p_value(p.p)
        ));
    }
    s
}

/// The heading line: what ran.
pub fn heading(result: &BenchResult) -> String {
    let c = &result.config;
    let eps = match c.only {
        Some(i) => format!("episode {i}"),
        None => format!("{} episodes", c.episodes),
    };
    format!(
        "bench: {} × {} × {eps}, seed {}, split {}, shard {}, {} runs in {:.1} s\n",
        c.navigators.join(","),
        c.families.iter().map(|f| f.name()).collect::<Vec<_>>().join(","),
        c.seed,
        c.split.name(),
        result.shard,
        result.rows.len() * c.navigators.len(),
        result.timing.wall_s,
    )
}

//! Per-cell summaries: success with its Wilson 95 % interval, McNemar's
//! exact test of each scale against scale 0 on the same episodes, mean SPL
//! and smoothness (BENCH-NOTES).

use super::runner::Record;
use crate::families::Family;
use crate::stats::{PairedSummary, Rate, wilson};
use crate::sweep::Outcome;
use serde::Serialize;

/// One (scale, level, family) cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell {
    /// The family.
    pub family: Family,
    /// The uncertainty level.
    pub level: f64,
    /// The FOU scale.
    pub scale: f64,
    /// Success with its Wilson 95 % interval.
    pub success: Rate,
    /// Collisions.
    pub collisions: u64,
    /// Mean shortest-path SPL.
    pub mean_spl: f64,
    /// Mean Σ|Δθ| per episode, radians (lower is smoother).
    pub mean_turn_rad: f64,
    /// Mean |Δv|/T, m/s² (lower is smoother).
    pub mean_abs_accel: f64,
    /// This scale (A) against scale 0 (B) on the same episodes.
    pub vs_type1: PairedSummary,
}

impl Cell {
    /// Success rate minus scale 0's.
    pub fn difference(&self) -> f64 {
        self.vs_type1.rate_a.rate - self.vs_type1.rate_b.rate
    }
}

/// The cells of `records` for arms at `scales` (arm 0 is the type-1 arm),
/// family-major, then level, then scale. Records of one (family, level)
/// must be contiguous (as [`super::runner::run_grid`] returns them).
pub fn cells(records: &[Record], scales: &[f64]) -> Vec<Cell> {
    let mut out = Vec::new();
    for group in records.chunk_by(|a, b| a.family == b.family && a.level == b.level) {
        let ok = |arm: usize| -> Vec<bool> {
            group.iter().map(|r| r.runs[arm].outcome == Outcome::Success).collect()
        };
        let base = ok(0);
        let n = group.len() as u64;
        for (arm, &scale) in scales.iter().enumerate() {
            let mine = ok(arm);
            let Ok(vs) = PairedSummary::from_outcomes(&mine, &base) else { continue };
            let mean = |f: &dyn Fn(&Record) -> f64| {
                if n == 0 { 0.0 } else { group.iter().map(f).sum::<f64>() / n as f64 }
            };
            out.push(Cell {
                family: group[0].family,
                level: group[0].level,
                scale,
                success: wilson(mine.iter().filter(|&&x| x).count() as u64, n),
                collisions: group
                    .iter()
                    .filter(|r| r.runs[arm].outcome == Outcome::Collision)
                    .count() as u64,
                mean_spl: mean(&|r| r.runs[arm].spl),
                mean_turn_rad: mean(&|r| r.runs[arm].total_turn_rad),
                mean_abs_accel: mean(&|r| r.runs[arm].mean_abs_accel),
                vs_type1: vs,
            });
        }
    }
    out
}

/// The cells as a text table.
pub fn table(cells: &[Cell]) -> String {
    let mut s = format!(
        "{:<9} {:>5} {:>5} {:>22} {:>7} {:>10} {:>6} {:>8} {:>8}\n",
        "family",
        "level",
        "FOU",
        "success [95% CI]",
        "Δ vs 0",
        "McNemar p",
        "SPL",
        "turn rad",
        "|a| m/s²"
    );
    for c in cells {
        s.push_str(&format!(
            "{:<9} {:>5} {:>5} {:>4}/{:<4} {:.3} [{:.3},{:.3}] {:>+7.3} {:>10} {:>6.3} {:>8.2} {:>8.3}\n",
            c.family.name(),
            c.level,
            c.scale,
            c.success.k,
            c.success.n,
            c.success.rate,
            c.success.lo,
            c.success.hi,
            c.difference(),
            if c.scale == 0.0 { "-".to_string() } else { format_p(c.vs_type1.p_value) },
            c.mean_spl,
            c.mean_turn_rad,
            c.mean_abs_accel
        ));
    }
    s
}

/// A p-value with 3 significant digits.
pub fn format_p(p: f64) -> String {
    if p >= 0.001 { format!("{p:.3}") } else { format!("{p:.1e}") }
}

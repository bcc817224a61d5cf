//! The Karnik–Mendel algorithm (Karnik & Mendel 2001; Mendel, *Uncertain
//! Rule-Based Fuzzy Systems*, 2nd ed., §7.3).

use super::{Side, switch_count, switched_sums};

/// One end of the type-reduced interval by KM iterations.
///
/// Start from the mean with weights `(lo + up) / 2`; repeatedly find the
/// switch point `k` (`x_k ≤ y < x_{k+1}`), give the points left of it `up`
/// (left end) or `lo` (right end), recompute the mean; stop when `k` no
/// longer changes. Converges in at most `n` iterations; the loop is bounded
/// by `n + 2` anyway.
///
/// Requires `x` ascending and `Σ up > 0` (see [`super::reduce`]).
#[inline]
pub fn km(side: Side, x: &[f64], lo: &[f64], up: &[f64]) -> f64 {
    let n = x.len();
    // (lo + up) without halving: the ratio is the same, and for a type-1
    // input (lo = up) every term is exactly doubled, so the result equals the
    // classic weighted mean bit for bit.
    let mut num = 0.0;
    let mut den = 0.0;
    for i in 0..n {
        let w = lo[i] + up[i];
        num += x[i] * w;
        den += w;
    }
    let mut y = num / den;
    let mut k = usize::MAX;
    for _ in 0..n + 2 {
        let k_new = switch_count(x, y);
        if k_new == k {
            break;
        }
        k = k_new;
        let (num, den) = switched_sums(side, x, lo, up, k);
        // On the left end den > 0 always: y is a mean with positive weights,
        // so some x_i ≤ y has up_i > 0. On the right end den = 0 only when no
        // point right of y carries weight, and then y is already the answer.
        if den > 0.0 {
            y = num / den;
        } else {
            break;
        }
    }
    y
}

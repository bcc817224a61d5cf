//! The Karnik–Mendel algorithm (Karnik & Mendel 2001; Mendel, *Uncertain
//! Rule-Based Fuzzy Systems*, 2nd ed., §7.3).

use crate::core::Float;

use super::{Guess, Side, Sums, delta_sums, iterate, switch_count};

/// One end of the type-reduced interval by KM iterations.
///
/// Start from the mean with weights `(lo + up) / 2`; repeatedly find the
/// switch point `k` (`x_k ≤ y < x_{k+1}`), give the points left of it `up`
/// (left end) or `lo` (right end), recompute the mean; stop when `k` no
/// longer changes. Converges in at most `n` iterations; the loop is bounded
/// by `n + 2` anyway.
///
/// Two implementation choices make it fast without changing the sequence of
/// switch points: the means are kept as `num / den` and compared as
/// `x_i · den ≤ num` (one division, at the end), and the sums are written as
/// all-lower-weight totals plus the change `Σ x_i (up_i − lo_i)` over the
/// points on the upper side of the switch, which each iteration updates only
/// over the points whose side changed.
///
/// Requires `x` ascending; returns NaN when `Σ up = 0`.
#[inline(always)]
pub fn km<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    km_with(side, x, lo, up, &Sums::of(x, lo, up))
}

/// [`km`] with the sums of the problem given ([`super::reduce_both`]).
#[inline(always)]
pub fn km_with<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F], s: &Sums<F>) -> F {
    let n = x.len();
    let (slx, sl, sux, su) = (s.x_lo, s.lo, s.x_up, s.up);
    if !(su > F::ZERO) {
        return F::NAN;
    }
    // The start: weights lo + up (the halving cancels in the ratio).
    let guess = Guess::of(x);
    let k = switch_count(x, guess, slx + sux, sl + su);
    // All-lower totals plus the change over the points on the upper side of
    // switch point k: [0, k) on the left end, [k, n) on the right end.
    let (ux, ud) = match side {
        Side::Left => delta_sums(x, lo, up, 0, k),
        Side::Right => delta_sums(x, lo, up, k, n),
    };
    let (num, den) = (slx + ux, sl + ud);
    if !(den > F::ZERO) {
        // Right end only: no weight right of the start mean, which is then
        // the largest weighted point and the answer.
        return (slx + sux) / (sl + su);
    }
    let (num, den) = iterate(side, x, lo, up, (k, num, den), guess);
    num / den
}

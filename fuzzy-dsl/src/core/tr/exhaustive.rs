//! Exact type reduction by enumerating every switch point, in one pass.

use crate::core::Float;

use super::{Side, Sums};

/// One end of the type-reduced interval by evaluating every switch point
/// that can be the best (`algorithm = exhaustive`).
///
/// The sums for switch point `k + 1` follow from those for `k` by one
/// update (`+ x_k (up_k − lo_k)`), and candidates are compared by cross
/// multiplication (`N_k · D_best < N_best · D_k`), so the whole end costs
/// O(n) multiply-adds, one division and no data-dependent branches (KM's
/// iterations branch on the data; `inference/flc_rt_exhaustive` in
/// `cargo bench -p integration-tests --bench inference` compares them).
/// Meant for the few points of centre-of-sets type reduction. Exact: it
/// returns the minimum (left) or maximum (right) over all switch points, the
/// value KM converges to, up to rounding. Returns NaN when `Σ up = 0`.
///
/// Switch point 0 (left; `n` right), every point at its lower weight, is
/// not evaluated: it never beats switch point 1 (`n − 1`), which only adds
/// weight `up − lo ≥ 0` to the leftmost (rightmost) point and so moves the
/// mean towards it, down (up) or nowhere. That saves one comparison per
/// end, a sixth of the vectorised batch's type reduction.
///
/// ```
/// use fuzzy_dsl::core::tr::{reduce, Side, TrAlgorithm};
/// let (x, lo, up) = ([0.25f64, 0.75], [0.375, 0.125], [0.75, 0.25]);
/// // y_l = (0.25·0.75 + 0.75·0.125) / 0.875 = 9/28
/// let y = reduce(TrAlgorithm::Exhaustive, Side::Left, &x, &lo, &up);
/// assert!((y - 9.0 / 28.0).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn exhaustive<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    exhaustive_with(side, x, lo, up, &Sums::of(x, lo, up))
}

/// [`exhaustive`] with the sums of the problem given ([`super::reduce_both`]).
///
/// `0 ≤ lo_i ≤ up_i` (the contract of [`super::reduce`]): the running
/// denominator never decreases, so a candidate without weight (`den = 0`,
/// hence `num = 0`) comes before any with weight and compares false
/// against the placeholder of [`start`] (`0 · 0 < 1 · 0`): no test of its
/// own is needed.
#[inline(always)]
pub fn exhaustive_with<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F], s: &Sums<F>) -> F {
    let n = x.len().min(lo.len()).min(up.len());
    if n == 0 {
        return F::NAN;
    }
    // From every point at its lower weight, move the points to their upper
    // weight one by one: left from the first, right from the last. Plain
    // loops and no closures, so that nothing is left out of line when a
    // caller inlines many reductions (a sparse-firing arm's each).
    let (mut num, mut den) = (s.x_lo, s.lo);
    let first = match side {
        Side::Left => 0,
        Side::Right => n - 1,
    };
    let d = up[first] - lo[first];
    num += x[first] * d;
    den += d;
    let (mut best_n, mut best_d) = start(side, num, den);
    for j in 1..n {
        let i = match side {
            Side::Left => j,
            Side::Right => n - 1 - j,
        };
        let d = up[i] - lo[i];
        num += x[i] * d;
        den += d;
        // No branches: the selects compile to conditional moves.
        let (a, b) = (num * best_d, best_n * den);
        let take = match side {
            Side::Left => a < b,
            Side::Right => a > b,
        };
        best_n = if take { num } else { best_n };
        best_d = if take { den } else { best_d };
    }
    finish(best_n, best_d)
}

/// The first best candidate of [`exhaustive_with`]: switch point 1 (left)
/// / `n − 1` (right) as the fraction `num / den` if it has weight
/// (`den > 0`), else the placeholder `1 / 0` (left) / `−1 / 0` (right).
/// Every candidate with weight beats the placeholder in the
/// cross-multiplied comparison (`num · 0 < 1 · den` is `den > 0`;
/// `num · 0 > −1 · den` too), so no "no candidate yet" test is needed;
/// [`finish`] turns a placeholder that is never replaced into NaN.
#[inline(always)]
fn start<F: Float>(side: Side, num: F, den: F) -> (F, F) {
    let one = match side {
        Side::Left => F::ONE,
        Side::Right => -F::ONE,
    };
    let weighted = den > F::ZERO;
    (if weighted { num } else { one }, if weighted { den } else { F::ZERO })
}

/// The best candidate's value `num / den`; NaN when no candidate had
/// weight (`Σ up = 0`: the placeholder of [`start`] is still there).
#[inline(always)]
fn finish<F: Float>(best_n: F, best_d: F) -> F {
    if best_d > F::ZERO { best_n / best_d } else { F::NAN }
}

//! KM over few points (centre of sets): the points that carry no weight
//! dropped first, then closed forms where they are exact.
//!
//! With sparse firing most output terms of a centre-of-sets reduction fire
//! `[0, 0]`: FLC-RT's 3 and 4 term centroids usually carry weight on one or
//! two of them. A point with `lo = up = 0` adds exactly `+0` to every sum KM
//! forms and only shifts its switch counts past itself, so KM over the
//! remaining points follows the same sequence of sums and returns the same
//! bits. On what remains:
//!
//! - one point: both ends are that point (the only weighted mean),
//!   computed as `x u / u`;
//! - two points `x₁ ≤ x₂`: the left end gives the upper weight to `x₁` and
//!   the lower one to `x₂` (raising the weight of the smallest point can only
//!   lower the mean, raising that of the largest only raise it), so
//!   `y_l = (x₁ u₁ + x₂ l₂) / (u₁ + l₂)` and, mirrored,
//!   `y_r = (x₁ l₁ + x₂ u₂) / (l₁ + u₂)` (Mendel, *Uncertain Rule-Based Fuzzy
//!   Systems*, 2nd ed., §7.3: the switch point lies between `x₁` and `x₂`);
//! - more: KM iterations ([`super::km::km`]).

use crate::core::Float;

use super::{Side, km::km};

/// The most points compacted on the stack; longer problems go to KM as they
/// are (centroid type reduction over the sampled universe).
pub(super) const MAX_POINTS: usize = 8;

/// One end by KM with the weightless points dropped and the one- and
/// two-point closed forms. Same contract as [`km`]: `x` ascending, NaN when
/// `Σ up = 0`.
///
/// One and two points (where sparse firing leaves most reductions; in
/// generated code the length is a constant, so the `match` folds) take the
/// same steps as the compaction below, with the weighted points picked by
/// branches instead of stores into stack arrays at a data-dependent index
/// and loads back, which sit on the inference's dependency chain.
#[inline(always)]
pub fn km_few<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    match (x, lo, up) {
        (&[x0], &[l0], &[u0]) => one(side, x0, l0, u0),
        (&[x0, x1], &[l0, l1], &[u0, u1]) => two(side, [x0, x1], [l0, l1], [u0, u1]),
        _ => compacted(side, x, lo, up),
    }
}

/// Whether a point carries weight (is kept by the compaction).
#[inline(always)]
fn weighted<F: Float>(lo: F, up: F) -> bool {
    (up > F::ZERO) | (lo != F::ZERO)
}

/// One point: `x u / u` when `u > 0` (not `x`: a type-1 problem, `lo = up`,
/// keeps its classic `Σ x w / Σ w` bit for bit), KM when only `lo` is
/// non-zero, NaN when it carries no weight.
#[inline(always)]
fn one<F: Float>(side: Side, x: F, lo: F, up: F) -> F {
    if up > F::ZERO {
        x * up / up
    } else if weighted(lo, up) {
        km_out_of_line(side, &[x], &[lo], &[up])
    } else {
        F::NAN
    }
}

/// Both ends of a centre-of-sets reduction over one point, when its upper
/// weight is the same positive number for both (one term's merged firing,
/// at its `c_l ≤ c_r`): [`one`]'s `x u / u` on each end, which is already
/// in order (a product and a quotient by the same `u > 0` round
/// monotonically, so `c_l ≤ c_r` gives `y_l ≤ y_r`), so the caller may skip
/// [`Interval::ordered`](crate::core::Interval::ordered): the same bits
/// with fewer instructions. `None` in every other case.
#[inline(always)]
pub(crate) fn km_one_point_ends<F: Float>(
    [xl, lo_l, up_l]: [F; 3],
    [xr, lo_r, up_r]: [F; 3],
) -> Option<crate::core::Interval<F>> {
    if up_l > F::ZERO && up_r == up_l && xl <= xr {
        Some(crate::core::Interval::new(
            one(Side::Left, xl, lo_l, up_l),
            one(Side::Right, xr, lo_r, up_r),
        ))
    } else {
        None
    }
}

/// Two points: the closed form of the module documentation when both carry
/// weight (KM if its denominator is not positive), else the one that does
/// ([`one`]), else NaN.
#[inline(always)]
fn two<F: Float>(side: Side, x: [F; 2], lo: [F; 2], up: [F; 2]) -> F {
    match (weighted(lo[0], up[0]), weighted(lo[1], up[1])) {
        (true, true) => {
            let (num, den) = match side {
                Side::Left => (x[0] * up[0] + x[1] * lo[1], up[0] + lo[1]),
                Side::Right => (x[0] * lo[0] + x[1] * up[1], lo[0] + up[1]),
            };
            if den > F::ZERO { num / den } else { km_out_of_line(side, &x, &lo, &up) }
        }
        (true, false) => one(side, x[0], lo[0], up[0]),
        (false, true) => one(side, x[1], lo[1], up[1]),
        (false, false) => F::NAN,
    }
}

/// Any number of points: the weighted ones compacted into stack arrays (at
/// most [`MAX_POINTS`]; longer problems go to KM as they are), then
/// [`one`] or [`two`] over one or two of them, KM over more.
///
/// Inlined in optimised builds (the compaction then unrolls over a known
/// length), only hinted in debug builds: there the `match` of [`km_few`]
/// does not fold, and every generated reduction would carry this function
/// with its arrays and its copies of [`one`] and [`two`] in its stack
/// frame (FLC-RT's `infer_interval`: 650 KB against 565 KB, which
/// overflowed a 2 MB test thread through the nested dispatch).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn compacted<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    let n = x.len();
    if n > MAX_POINTS {
        return km(side, x, lo, up);
    }
    // Branch-free compaction: every point is written at `m`, which moves on
    // only past a point with weight (m ≤ i, so in bounds).
    let (mut cx, mut cl, mut cu) =
        ([F::ZERO; MAX_POINTS], [F::ZERO; MAX_POINTS], [F::ZERO; MAX_POINTS]);
    let mut m = 0;
    for i in 0..n {
        cx[m] = x[i];
        cl[m] = lo[i];
        cu[m] = up[i];
        m += weighted(lo[i], up[i]) as usize;
    }
    match m {
        0 => F::NAN,
        1 => one(side, cx[0], cl[0], cu[0]),
        2 => two(side, [cx[0], cx[1]], [cl[0], cl[1]], [cu[0], cu[1]]),
        _ => km_out_of_line(side, &cx[..m], &cl[..m], &cu[..m]),
    }
}

/// [`km`] as a call: the few-point reduction is inlined wherever it is
/// used (generated code reduces in every arm of sparse firing), and its
/// iterative remainder, over three or more weighted points, would otherwise
/// be copied into each of those places (and its locals into each one's
/// stack frame in an unoptimised build).
#[inline]
fn km_out_of_line<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    km(side, x, lo, up)
}

/// Both ends by KM over the samples from the first to the last that carries
/// weight ([`super::reduce_both`] for `algorithm = km`): centroid type
/// reduction, where the samples outside the fired terms' supports carry
/// none. The same bits as KM over all points (see the module
/// documentation: a weightless point changes no sum KM forms); the
/// weightless points between are kept (they add `+0`), so that nothing is
/// copied.
#[inline(always)]
pub fn km_both<F: Float>(x: &[F], lo: &[F], up: &[F]) -> crate::core::Interval<F> {
    let n = x.len().min(lo.len()).min(up.len());
    let weighted = |i: &usize| (up[*i] > F::ZERO) | (lo[*i] != F::ZERO);
    let Some(start) = (0..n).find(weighted) else {
        return crate::core::Interval::new(F::NAN, F::NAN);
    };
    let end = (start..n).rev().find(weighted).map_or(n, |e| e + 1);
    super::both(super::km::km_with, &x[start..end], &lo[start..end], &up[start..end])
}

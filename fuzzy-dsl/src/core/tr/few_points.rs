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
#[inline(always)]
pub fn km_few<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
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
        m += ((up[i] > F::ZERO) | (lo[i] != F::ZERO)) as usize;
    }
    match m {
        0 => F::NAN,
        // `x u / u`, not `x`: a type-1 problem (lo = up) keeps its classic
        // `Σ x w / Σ w` bit for bit.
        1 if cu[0] > F::ZERO => cx[0] * cu[0] / cu[0],
        2 => {
            let (num, den) = match side {
                Side::Left => (cx[0] * cu[0] + cx[1] * cl[1], cu[0] + cl[1]),
                Side::Right => (cx[0] * cl[0] + cx[1] * cu[1], cl[0] + cu[1]),
            };
            if den > F::ZERO {
                num / den
            } else {
                km_out_of_line(side, &cx[..2], &cl[..2], &cu[..2])
            }
        }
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

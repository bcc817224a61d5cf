//! The inference steps between membership evaluation and type reduction.

use super::{Float, Interval, TNorm};

/// A rule's firing interval from two membership intervals: `[T(a̲, b̲), T(ā, b̄)]`.
/// Rules with more antecedents fold this left to right.
///
/// ```
/// use fuzzy_dsl::core::{firing, Interval, TNorm};
/// let f = firing(TNorm::Min, Interval::new(0.2, 0.5), Interval::new(0.4, 0.9));
/// assert_eq!(f, Interval::new(0.2, 0.5));
/// ```
#[inline(always)]
pub fn firing<F: Float>(t: TNorm, a: Interval<F>, b: Interval<F>) -> Interval<F> {
    Interval { lo: t.apply(a.lo, b.lo), hi: t.apply(a.hi, b.hi) }
}

/// A rule's (weighted) firing interval after the activation threshold `t`:
/// `[0, 0]` when its upper firing `f̄ < t` (the rule does not fire), else
/// unchanged. With `t = 0` every firing passes unchanged.
///
/// ```
/// use fuzzy_dsl::core::{activate, Interval};
/// assert_eq!(activate(Interval::new(0.0, 1e-7), 1e-6), Interval::ZERO);
/// assert_eq!(activate(Interval::new(0.0, 1e-6), 1e-6), Interval::new(0.0, 1e-6));
/// ```
#[inline(always)]
pub fn activate<F: Float>(f: Interval<F>, t: F) -> Interval<F> {
    if f.hi < t { Interval::ZERO } else { f }
}

/// Centre-of-sets merging: rules with the same consequent term have the same
/// centroid, so their firing intervals add (exact: `Σ x w` over equal `x` is
/// `x Σ w`).
#[inline(always)]
pub fn accumulate_sum<F: Float>(acc: &mut Interval<F>, f: Interval<F>) {
    acc.lo += f.lo;
    acc.hi += f.hi;
}

/// Centroid merging: `max_i T(μ(y), f_i) = T(μ(y), max_i f_i)` for a
/// monotone t-norm, so rules with the same consequent term merge by the
/// maximum of their firing intervals (exact).
#[inline(always)]
pub fn accumulate_max<F: Float>(acc: &mut Interval<F>, f: Interval<F>) {
    if f.lo > acc.lo {
        acc.lo = f.lo;
    }
    if f.hi > acc.hi {
        acc.hi = f.hi;
    }
}

/// Centroid type reduction, aggregation step: on each sample `y_k` of the
/// output universe, `L(y_k) = max_t T(LMF_t(y_k), f̲_t)` and
/// `U(y_k) = max_t T(UMF_t(y_k), f̄_t)` over the output's terms `t`
/// (implication = the t-norm, aggregation = max).
///
/// `lower[t * n + k]` / `upper[t * n + k]` hold `LMF_t(y_k)` / `UMF_t(y_k)`
/// (sampled ahead of time); `term_firing[t]` the merged firing of term `t`;
/// `support[t] = (start, end)` the samples outside which both sampled MFs of
/// term `t` are exactly 0 (skipped: `T(0, f) = 0` cannot raise a maximum
/// that starts at 0; a term without an entry is taken whole);
/// `out_lo`, `out_up` (length `n`) are raised to `L` and `U`: pass them
/// zeroed (as a fresh `[0.0; N]` or a cleared and resized buffer are), and
/// they hold `L` and `U`. Not zeroed here, because every caller has just
/// written the zeros (a second pass was a tenth of a centroid inference).
///
/// Returns the samples that can carry weight: the hull `start..end` of
/// the supports of the terms that fired (`0..0` when none did); every
/// sample outside it is left as it was.
///
/// ```
/// use fuzzy_dsl::core::{aggregate, Interval, TNorm};
/// // One term sampled at 4 points, fired at [0.25, 0.5], 0 at the last.
/// let lower = [0.0, 0.8, 0.0, 0.0];
/// let upper = [0.5, 1.0, 0.5, 0.0];
/// let (mut lo, mut up) = ([0.0; 4], [0.0; 4]);
/// let hull =
///     aggregate(TNorm::Min, &[Interval::new(0.25, 0.5)], &lower, &upper, &[(0, 3)], &mut lo, &mut up);
/// assert_eq!(lo, [0.0, 0.25, 0.0, 0.0]);
/// assert_eq!(up, [0.5, 0.5, 0.5, 0.0]);
/// assert_eq!(hull, 0..3);
/// ```
#[inline]
pub fn aggregate<F: Float>(
    t: TNorm,
    term_firing: &[Interval<F>],
    lower: &[F],
    upper: &[F],
    support: &[(usize, usize)],
    out_lo: &mut [F],
    out_up: &mut [F],
) -> core::ops::Range<usize> {
    // One loop per t-norm, so that the inner loop has no match in it.
    match t {
        TNorm::Min => aggregate_with(
            |a, b| if a < b { a } else { b },
            term_firing,
            lower,
            upper,
            support,
            out_lo,
            out_up,
        ),
        TNorm::Product => {
            aggregate_with(|a, b| a * b, term_firing, lower, upper, support, out_lo, out_up)
        }
    }
}

#[inline(always)]
fn aggregate_with<F: Float>(
    t: impl Fn(F, F) -> F,
    term_firing: &[Interval<F>],
    lower: &[F],
    upper: &[F],
    support: &[(usize, usize)],
    out_lo: &mut [F],
    out_up: &mut [F],
) -> core::ops::Range<usize> {
    let n = out_lo.len().min(out_up.len());
    let (Some(out_lo), Some(out_up)) = (out_lo.get_mut(..n), out_up.get_mut(..n)) else {
        return 0..0;
    };
    let mut hull = n..0;
    for (ti, f) in term_firing.iter().enumerate() {
        if !(f.hi > F::ZERO) {
            continue;
        }
        // Row `ti` of the sampled MFs, within the term's support; a table
        // too short for the terms (or an index that overflows) ends the
        // aggregation.
        let (s, e) = support.get(ti).copied().unwrap_or((0, n));
        let (s, e) = (s.min(n), e.min(n).max(s.min(n)));
        let Some(row) = ti.checked_mul(n).and_then(|r| Some(r.checked_add(s)?..r.checked_add(e)?))
        else {
            break;
        };
        let (Some(lo_row), Some(up_row)) = (lower.get(row.clone()), upper.get(row)) else {
            break;
        };
        let (Some(out_lo), Some(out_up)) = (out_lo.get_mut(s..e), out_up.get_mut(s..e)) else {
            break;
        };
        if s < e {
            hull = hull.start.min(s)..hull.end.max(e);
        }
        // The maximum by `Float::max`, stored every time: packed `max`
        // over the samples (a select over the stored value becomes a masked
        // store; a store under a branch kept the loop scalar). The weights
        // are never NaN, so this is `if l > o { l } else { o }` except
        // perhaps for the sign of a zero, which no reduction sees (every
        // sum starts at +0, and a point's weight is tested as `> 0`, `≠ 0`).
        for (o, &m) in out_lo.iter_mut().zip(lo_row) {
            *o = o.max(t(m, f.lo));
        }
        for (o, &m) in out_up.iter_mut().zip(up_row) {
            *o = o.max(t(m, f.hi));
        }
    }
    if hull.start < hull.end { hull } else { 0..0 }
}

/// Centroid type reduction of an aggregated set: `lo`, `up` over the
/// samples `y` as [`aggregate`] left them, `hull` the range it returned.
/// The same bits as [`reduce_both`](super::tr::reduce_both) over all the
/// samples: KM drops the samples outside the weighted ones itself
/// (`km_both`), and they all lie within the hull, so KM is given the hull
/// only and does not scan the rest; the other algorithms see every sample.
///
/// ```
/// use fuzzy_dsl::core::{aggregate, reduce_centroid, tr::reduce_both, Interval, TNorm, TrAlgorithm};
/// let y = [0.0f64, 0.25, 0.5, 0.75, 1.0];
/// let lower = [0.0f64, 0.5, 0.0, 0.0, 0.0];
/// let upper = [0.5f64, 1.0, 0.5, 0.0, 0.0];
/// let (mut lo, mut up) = ([0.0f64; 5], [0.0f64; 5]);
/// let hull = aggregate(TNorm::Min, &[Interval::new(0.5, 1.0)], &lower, &upper, &[(0, 3)], &mut lo, &mut up);
/// for alg in TrAlgorithm::ALL {
///     let a = reduce_centroid(alg, &y, &lo, &up, hull.clone());
///     let b = reduce_both(alg, &y, &lo, &up);
///     assert_eq!((a.lo.to_bits(), a.hi.to_bits()), (b.lo.to_bits(), b.hi.to_bits()));
/// }
/// // By hand, KM's left end: the upper weight on 0, the lower ones on 0.25
/// // and 0.5: (0 · 0.5 + 0.25 · 0.5 + 0.5 · 0) / (0.5 + 0.5 + 0) = 1/8 (the
/// // switch after 0.25 gives 0.25 / 1.5 = 1/6, none or all 1/4).
/// let km = reduce_centroid(TrAlgorithm::Km, &y, &lo, &up, hull);
/// assert!((km.lo - 0.125).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn reduce_centroid<F: Float>(
    alg: super::TrAlgorithm,
    y: &[F],
    lo: &[F],
    up: &[F],
    hull: core::ops::Range<usize>,
) -> Interval<F> {
    if let (super::TrAlgorithm::Km, Some(y), Some(lo), Some(up)) =
        (alg, y.get(hull.clone()), lo.get(hull.clone()), up.get(hull))
    {
        return super::tr::reduce_both(alg, y, lo, up);
    }
    super::tr::reduce_both(alg, y, lo, up)
}

/// The type-reduced interval, or `[default, default]` when no rule fired
/// (the reduction returned NaN).
#[inline(always)]
pub fn finish<F: Float>(y: Interval<F>, default: F) -> Interval<F> {
    if y.lo.is_nan() || y.hi.is_nan() { Interval::point(default) } else { y }
}

/// Both ends of the type-reduced interval: `y_l` over the left points `xl`
/// (ascending) with weights `lo_l`, `up_l`; `y_r` over the right points `xr`
/// (ascending) with `lo_r`, `up_r`. Centre of sets passes the term centroids
/// `c_l`, `c_r` (each with the merged firing intervals permuted into its
/// order); centroid passes the output samples twice.
///
/// ```
/// use fuzzy_dsl::core::{reduce_interval, Interval, TrAlgorithm};
/// let x = [0.0f64, 1.0];
/// let (lo, up) = ([0.5, 0.5], [1.0, 1.0]);
/// let y = reduce_interval(TrAlgorithm::Eiasc, &x, &lo, &up, &x, &lo, &up);
/// assert!((y.lo - 1.0 / 3.0).abs() < 1e-15 && (y.hi - 2.0 / 3.0).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn reduce_interval<F: Float>(
    alg: super::TrAlgorithm,
    xl: &[F],
    lo_l: &[F],
    up_l: &[F],
    xr: &[F],
    lo_r: &[F],
    up_r: &[F],
) -> Interval<F> {
    // KM over one point per end (sparse firing's most common reduction):
    // in order by construction, no test needed.
    if let (super::TrAlgorithm::Km, &[xl], &[ll], &[ul], &[xr], &[lr], &[ur]) =
        (alg, xl, lo_l, up_l, xr, lo_r, up_r)
        && let Some(y) = super::tr::km_one_point_ends([xl, ll, ul], [xr, lr, ur])
    {
        return y;
    }
    Interval {
        lo: super::tr::reduce(alg, super::Side::Left, xl, lo_l, up_l),
        hi: super::tr::reduce(alg, super::Side::Right, xr, lo_r, up_r),
    }
    .ordered()
}

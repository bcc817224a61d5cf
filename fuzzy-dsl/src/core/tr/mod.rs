//! Type reduction: the interval `[y_l, y_r]` of a set of points `x_i` with
//! weight intervals `[lo_i, up_i]`.
//!
//! Every algorithm here works on one end at a time ([`Side`]) over points
//! sorted ascending (`x_0 ≤ x_1 ≤ …`): sorting is done once, ahead of time, by
//! whoever builds the inputs (the interpreter's plan or the generated code),
//! never here. Nothing allocates; all functions are `no_std`.
//!
//! The exact ends are
//!
//! ```text
//! y_l = min_k (Σ_{i<k} x_i up_i + Σ_{i≥k} x_i lo_i) / (Σ_{i<k} up_i + Σ_{i≥k} lo_i)
//! y_r = max_k (Σ_{i<k} x_i lo_i + Σ_{i≥k} x_i up_i) / (Σ_{i<k} lo_i + Σ_{i≥k} up_i)
//! ```
//!
//! KM, EKM, EIASC and the exhaustive search compute them exactly (up to
//! rounding); Wu–Mendel approximates them by the midpoints of its
//! uncertainty bounds ([`wu_mendel_bounds`]); Nie–Tan is a closed-form
//! replacement whose crisp midpoint is the Nie–Tan output (see
//! [`TrAlgorithm`]).
//!
//! The algorithms are private: the public entry points [`reduce`] and
//! [`reduce_both`] check the slices (non-empty, equal lengths) and return NaN
//! otherwise, and NaN too when `Σ up_i = 0` (nothing fired), so that the
//! caller can substitute its default. No public function here panics.

// Indexing in the algorithm modules is in bounds by construction, which is
// why they are allowed `clippy::indexing_slicing` (denied in the rest of the
// core): they are reached only through `reduce` / `reduce_both`, which
// guarantee `x.len() == lo.len() == up.len() == n ≥ 1`, and every index they
// form is `< n` (loop ranges over `0..n`, switch counts `≤ n` used as range
// ends, `n − 1` with `n ≥ 1`).
use super::Float;

#[allow(clippy::indexing_slicing)]
mod eiasc;
#[allow(clippy::indexing_slicing)]
mod ekm;
#[allow(clippy::indexing_slicing)]
mod exhaustive;
#[allow(clippy::indexing_slicing)]
mod few_points;
#[allow(clippy::indexing_slicing)]
mod km;
#[allow(clippy::indexing_slicing)]
mod nie_tan;
#[allow(clippy::indexing_slicing)]
mod wu_mendel;

pub(crate) use few_points::km_one_point_ends;

/// The Wu–Mendel inner and outer bounds of one end: `[y̲_l, ȳ_l]` for
/// [`Side::Left`], `[y̲_r, ȳ_r]` for [`Side::Right`] (Wu & Mendel 2002,
/// Theorem 1: the exact end lies inside). `None` when `Σ lo = 0` or `Σ up = 0`,
/// or when the slices are empty or of different lengths.
///
/// ```
/// use fuzzy_dsl::core::tr::{reduce, wu_mendel_bounds, Side, TrAlgorithm};
/// let (x, lo, up) = ([0.25f64, 0.75], [0.375, 0.125], [0.75, 0.25]);
/// let b = wu_mendel_bounds(Side::Left, &x, &lo, &up).unwrap();
/// let y = reduce(TrAlgorithm::Km, Side::Left, &x, &lo, &up);
/// assert!(b.lo <= y && y <= b.hi);
/// assert_eq!(wu_mendel_bounds::<f64>(Side::Left, &[], &[], &[]), None);
/// ```
pub fn wu_mendel_bounds<F: Float>(
    side: Side,
    x: &[F],
    lo: &[F],
    up: &[F],
) -> Option<crate::core::Interval<F>> {
    let n = x.len();
    if n == 0 || lo.len() != n || up.len() != n {
        return None;
    }
    wu_mendel::bounds(side, x, lo, up)
}

/// Which end of the type-reduced interval to compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// `y_l`: upper weights on the points left of the switch point.
    Left,
    /// `y_r`: upper weights on the points right of the switch point.
    Right,
}

/// The type-reduction algorithm (`algorithm = …` in a `.fzl` spec).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TrAlgorithm {
    /// Karnik–Mendel iterations (exact).
    Km,
    /// Enhanced Karnik–Mendel (Wu & Mendel 2009; exact, same result as KM).
    Ekm,
    /// Enhanced iterative algorithm with stop condition (Wu & Nie 2011; exact).
    Eiasc,
    /// Every switch point evaluated in one branch-free pass (exact): O(n)
    /// multiply-adds, one division and no data-dependent branches, meant for
    /// the few points of centre-of-sets.
    Exhaustive,
    /// Wu–Mendel uncertainty bounds (2002): each end is the midpoint of its
    /// inner and outer bound (approximate, closed form).
    WuMendel,
    /// Nie–Tan (2008): closed form `Σ x (lo + up) / Σ (lo + up)`, the same
    /// number for both ends (Nie & Tan, FUZZ-IEEE 2008).
    NieTan,
}

impl TrAlgorithm {
    /// The spelling used in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            TrAlgorithm::Km => "km",
            TrAlgorithm::Ekm => "ekm",
            TrAlgorithm::Eiasc => "eiasc",
            TrAlgorithm::Exhaustive => "exhaustive",
            TrAlgorithm::WuMendel => "wu_mendel",
            TrAlgorithm::NieTan => "nie_tan",
        }
    }

    /// All algorithms, in declaration order.
    pub const ALL: [TrAlgorithm; 6] = [
        TrAlgorithm::Km,
        TrAlgorithm::Ekm,
        TrAlgorithm::Eiasc,
        TrAlgorithm::Exhaustive,
        TrAlgorithm::WuMendel,
        TrAlgorithm::NieTan,
    ];
}

/// One end of the type-reduced interval with the chosen algorithm.
///
/// `x` ascending; `lo`, `up` the same length with `0 ≤ lo_i ≤ up_i`.
/// Returns NaN when `Σ up_i = 0` or the slices are empty or of different
/// lengths.
///
/// ```
/// use fuzzy_dsl::core::tr::{reduce, Side, TrAlgorithm};
/// // Two points, 0 and 1, with weights [0.5, 1] each:
/// // y_l = (0·1 + 1·0.5) / 1.5 = 1/3 and y_r = 2/3.
/// let x = [0.0f64, 1.0];
/// let lo = [0.5, 0.5];
/// let up = [1.0, 1.0];
/// let yl = reduce(TrAlgorithm::Km, Side::Left, &x, &lo, &up);
/// let yr = reduce(TrAlgorithm::Km, Side::Right, &x, &lo, &up);
/// assert!((yl - 1.0 / 3.0).abs() < 1e-15 && (yr - 2.0 / 3.0).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn reduce<F: Float>(alg: TrAlgorithm, side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    let n = x.len();
    if n == 0 || lo.len() != n || up.len() != n {
        return F::NAN;
    }
    // Each algorithm returns NaN itself when Σ up = 0 (nothing fired).
    match alg {
        TrAlgorithm::Km => few_points::km_few(side, x, lo, up),
        TrAlgorithm::Ekm => ekm::ekm(side, x, lo, up),
        TrAlgorithm::Eiasc => eiasc::eiasc(side, x, lo, up),
        TrAlgorithm::Exhaustive => exhaustive::exhaustive(side, x, lo, up),
        TrAlgorithm::WuMendel => wu_mendel::wu_mendel(side, x, lo, up),
        TrAlgorithm::NieTan => nie_tan::nie_tan(x, lo, up),
    }
}

/// Whether `alg` over `n` points gives the same bits over any subset that
/// keeps every point with weight: KM over at most 8 points drops the
/// weightless ones (`lo = up = 0`) before it reduces (the few-point KM of
/// [`reduce`]), so the points that cannot carry weight may be left out
/// ahead of time. Centre of sets uses it to reduce only over the terms
/// that the rules live in a segment combination conclude (the interpreter's
/// plan and generated code alike).
///
/// ```
/// use fuzzy_dsl::core::tr::{drops_weightless_points, reduce, Side, TrAlgorithm};
/// assert!(drops_weightless_points(TrAlgorithm::Km, 4));
/// assert!(!drops_weightless_points(TrAlgorithm::Km, 9));
/// assert!(!drops_weightless_points(TrAlgorithm::Eiasc, 4));
/// let (x, lo, up) = ([0.0f64, 0.25, 0.5, 1.0], [0.0, 0.25, 0.0, 0.5], [0.0, 0.5, 0.0, 0.75]);
/// let all = reduce(TrAlgorithm::Km, Side::Left, &x, &lo, &up);
/// let some = reduce(TrAlgorithm::Km, Side::Left, &[0.25f64, 1.0], &[0.25, 0.5], &[0.5, 0.75]);
/// assert_eq!(all.to_bits(), some.to_bits());
/// // By hand: the upper weight on 0.25, the lower one on 1.0.
/// assert_eq!(some, (0.25 * 0.5 + 1.0 * 0.5) / (0.5 + 0.5));
/// ```
pub const fn drops_weightless_points(alg: TrAlgorithm, n: usize) -> bool {
    matches!(alg, TrAlgorithm::Km) && n <= few_points::MAX_POINTS
}

/// Whether `alg` gives the same bits over any subset of the points that
/// keeps every point with weight *and* each end's first point (the
/// smallest `c_l` for `y_l`, the largest `c_r` for `y_r`, weightless or
/// not): `exhaustive`. Sparse-firing arms use it to reduce over the terms
/// their rules conclude plus that first point.
///
/// Why the bits stay: a weightless point (`lo = up = 0`) adds `x · 0 = ±0`
/// to sums that start at `+0` and so are never `−0`, which changes no bit;
/// every switch point of the full problem is then, bit for bit, a switch
/// point of the subset repeated (a duplicate compares equal, and the
/// strict comparison keeps the earlier one), except the all-lower
/// configuration, which the full problem evaluates when its first point is
/// weightless (its switch point 1) and the subset only if it keeps that
/// point. KM's iterations and EIASC start elsewhere and are not covered;
/// [`drops_weightless_points`] covers KM over ≤ 8 points.
///
/// ```
/// use fuzzy_dsl::core::tr::{drops_weightless_points_but_first, reduce, Side, TrAlgorithm};
/// assert!(drops_weightless_points_but_first(TrAlgorithm::Exhaustive));
/// assert!(!drops_weightless_points_but_first(TrAlgorithm::Km));
/// let (x, lo, up) = ([0.0f64, 0.25, 0.5, 1.0], [0.0, 0.25, 0.0, 0.5], [0.0, 0.5, 0.0, 0.75]);
/// let ex = TrAlgorithm::Exhaustive;
/// let all = reduce(ex, Side::Left, &x, &lo, &up);
/// // Points 1 and 3 carry weight; point 0 is the left end's first.
/// let some = reduce(ex, Side::Left, &[0.0f64, 0.25, 1.0], &[0.0, 0.25, 0.5], &[0.0, 0.5, 0.75]);
/// assert_eq!(all.to_bits(), some.to_bits());
/// ```
pub const fn drops_weightless_points_but_first(alg: TrAlgorithm) -> bool {
    matches!(alg, TrAlgorithm::Exhaustive)
}

/// The all-lower and all-upper sums `Σ x lo`, `Σ lo`, `Σ x up`, `Σ up` of
/// one problem (left to right). Centroid type reduction reduces both ends
/// over the same points and weights, so [`reduce_both`] computes them once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sums<F = f64> {
    /// `Σ x_i lo_i`.
    pub x_lo: F,
    /// `Σ lo_i`.
    pub lo: F,
    /// `Σ x_i up_i`.
    pub x_up: F,
    /// `Σ up_i`.
    pub up: F,
}

impl<F: Float> Sums<F> {
    /// The four sums, in one pass.
    #[inline(always)]
    pub fn of(x: &[F], lo: &[F], up: &[F]) -> Sums<F> {
        let mut s = Sums { x_lo: F::ZERO, lo: F::ZERO, x_up: F::ZERO, up: F::ZERO };
        for ((&xi, &l), &u) in x.iter().zip(lo).zip(up) {
            s.x_lo += xi * l;
            s.lo += l;
            s.x_up += xi * u;
            s.up += u;
        }
        s
    }
}

/// Both ends `[y_l, y_r]` over the same points and weights (centroid type
/// reduction), sharing the sums of [`Sums::of`] between the two ends where
/// the algorithm starts from them (KM, EIASC, exhaustive); the same result,
/// bit for bit, as two calls of [`reduce`], put in order
/// ([`Interval::ordered`](crate::core::Interval::ordered)): over a type-1
/// set the two ends are the same number computed by different sums, and
/// can come out an ulp the wrong way round.
///
/// ```
/// use fuzzy_dsl::core::tr::{reduce, reduce_both, Side, TrAlgorithm};
/// let (x, lo, up) = ([0.0f64, 0.5, 1.0], [0.375, 0.375, 0.125], [0.75, 0.5, 0.25]);
/// for alg in TrAlgorithm::ALL {
///     let y = reduce_both(alg, &x, &lo, &up);
///     assert_eq!(y.lo.to_bits(), reduce(alg, Side::Left, &x, &lo, &up).to_bits());
///     assert_eq!(y.hi.to_bits(), reduce(alg, Side::Right, &x, &lo, &up).to_bits());
/// }
/// ```
#[inline(always)]
pub fn reduce_both<F: Float>(
    alg: TrAlgorithm,
    x: &[F],
    lo: &[F],
    up: &[F],
) -> crate::core::Interval<F> {
    let n = x.len();
    if n == 0 || lo.len() != n || up.len() != n {
        return crate::core::Interval::new(F::NAN, F::NAN);
    }
    let y = match alg {
        TrAlgorithm::Km => few_points::km_both(x, lo, up),
        TrAlgorithm::Eiasc => both(eiasc::eiasc_with, x, lo, up),
        TrAlgorithm::Exhaustive => both(exhaustive::exhaustive_with, x, lo, up),
        _ => crate::core::Interval::new(
            reduce(alg, Side::Left, x, lo, up),
            reduce(alg, Side::Right, x, lo, up),
        ),
    };
    y.ordered()
}

/// Both ends by `end` with the sums computed once. `end` is a function item
/// (its own type, not a pointer), so that it is inlined.
#[inline(always)]
pub(crate) fn both<F: Float>(
    end: impl Fn(Side, &[F], &[F], &[F], &Sums<F>) -> F,
    x: &[F],
    lo: &[F],
    up: &[F],
) -> crate::core::Interval<F> {
    let s = Sums::of(x, lo, up);
    crate::core::Interval::new(end(Side::Left, x, lo, up, &s), end(Side::Right, x, lo, up, &s))
}

/// The switch point for the mean `y = num / den` (`den > 0`): the number of
/// points `x_i ≤ y`, decided as `x_i · den ≤ num` so that the iterations
/// need no division (one division gives the final end). `x` ascending.
///
/// `x_i · den` is non-decreasing in `i` (`x` ascending, `den > 0`, and
/// rounding is monotone), so the count is the partition point of that
/// predicate, and any exact way of finding it gives the same number:
/// - few points (centre of sets): a branch-free count, which vectorises;
/// - more (centroid type reduction over the sampled universe): a guess by
///   linear interpolation between the first and the last point (exact up
///   to rounding for evenly spaced samples), then moved one point at a time
///   until `x_{k−1} · den ≤ num < x_k · den` holds: O(1) steps for the
///   samples, where the count was a pass over all of them per KM
///   iteration, and never more than `n` steps whatever the points.
///
/// `guess` is [`Guess::of`] `x`, made once per reduction.
#[inline(always)]
pub(crate) fn switch_count<F: Float>(x: &[F], guess: Guess<F>, num: F, den: F) -> usize {
    let n = x.len();
    if n <= 16 {
        let mut k = 0;
        for &xi in x {
            k += (xi * den <= num) as usize;
        }
        return k;
    }
    let mut k = if guess.per_unit > F::ZERO {
        let t = (num / den - guess.first) * guess.per_unit;
        // Saturating: negative and NaN guesses give 0, large ones n.
        ((t.to_f64() + 1.0) as usize).min(n)
    } else {
        0
    };
    let below = |i: usize| x.get(i).is_some_and(|&xi| xi * den <= num);
    while k > 0 && !below(k - 1) {
        k -= 1;
    }
    while k < n && below(k) {
        k += 1;
    }
    k
}

/// The linear interpolation that [`switch_count`] starts from over more
/// than 16 points: the first point and the points per unit of `x`,
/// `(n − 1) / (x_{n−1} − x_0)` (0 when the points do not spread or are
/// few). Computed once per reduction, so that each KM iteration divides
/// once (`num / den`), not twice. Only a starting point: the count is the
/// same whatever the guess, since it is then moved until exact.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Guess<F> {
    first: F,
    per_unit: F,
}

impl<F: Float> Guess<F> {
    #[inline(always)]
    pub(crate) fn of(x: &[F]) -> Guess<F> {
        let n = x.len();
        match (x.first(), x.last()) {
            (Some(&first), Some(&last)) if n > 16 && last - first > F::ZERO => {
                Guess { first, per_unit: F::lit((n - 1) as f64) / (last - first) }
            }
            _ => Guess { first: F::ZERO, per_unit: F::ZERO },
        }
    }
}

/// `(Σ x_i (up_i − lo_i), Σ (up_i − lo_i))` over `i ∈ [from, to)`: what the
/// sums change by when the points `from..to` swap their lower weight for
/// their upper one. Callers keep `from ≤ to ≤ n` (switch counts).
#[inline(always)]
#[allow(clippy::indexing_slicing)]
pub(crate) fn delta_sums<F: Float>(x: &[F], lo: &[F], up: &[F], from: usize, to: usize) -> (F, F) {
    let mut a = F::ZERO;
    let mut b = F::ZERO;
    for i in from..to {
        let d = up[i] - lo[i];
        a += x[i] * d;
        b += d;
    }
    (a, b)
}

/// KM-style iterations from `start = (k, num, den)`: switch point `k`, whose
/// sums are `(num, den)` (`den > 0`); move the switch to where the mean `num / den` falls, update
/// the sums over the points that changed side, repeat until the switch stays
/// (at most `n + 2` rounds). Returns the final `(num, den)`. A configuration
/// with no weight can only arise on the right end when no point right of the
/// mean carries weight, and then the mean already is the answer: the last
/// configuration with weight is kept. `guess` is [`Guess::of`] `x`.
#[inline(always)]
pub(crate) fn iterate<F: Float>(
    side: Side,
    x: &[F],
    lo: &[F],
    up: &[F],
    start: (usize, F, F),
    guess: Guess<F>,
) -> (F, F) {
    let (mut k, mut num, mut den) = start;
    for _ in 0..x.len() + 2 {
        let k_new = switch_count(x, guess, num, den);
        if k_new == k {
            break;
        }
        let (from, to) = if k_new > k { (k, k_new) } else { (k_new, k) };
        let (dx, dd) = delta_sums(x, lo, up, from, to);
        // Left: moving the switch right puts more points on their upper
        // weight; right: fewer.
        let (n2, d2) = if (k_new > k) == (side == Side::Left) {
            (num + dx, den + dd)
        } else {
            (num - dx, den - dd)
        };
        // A subtraction that cancels most of `den` leaves rounding residue
        // (1e-17 where the true sum is 0.3), and the next switch point and
        // `num / den` garbage: sum afresh then.
        let (n2, d2) =
            if d2 < F::lit(1e-6) * den { switched_sums(side, x, lo, up, k_new) } else { (n2, d2) };
        if !(d2 > F::ZERO) {
            break;
        }
        (k, num, den) = (k_new, n2, d2);
    }
    (num, den)
}

/// The weighted mean for switch point `k`: on [`Side::Left`] the first `k`
/// points take `up` and the rest `lo`; on [`Side::Right`] the reverse.
/// Returns `(Σ x w, Σ w)`, summed left to right. Callers pass three slices
/// of the same length.
#[allow(clippy::indexing_slicing)]
pub(crate) fn switched_sums<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F], k: usize) -> (F, F) {
    let (first, rest) = match side {
        Side::Left => (up, lo),
        Side::Right => (lo, up),
    };
    let mut num = F::ZERO;
    let mut den = F::ZERO;
    for i in 0..x.len() {
        let w = if i < k { first[i] } else { rest[i] };
        num += x[i] * w;
        den += w;
    }
    (num, den)
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
mod tests {
    /// The interpolated switch count is the plain count of `x_i · den ≤ num`
    /// on evenly spaced, uneven, tied and negative points, for means below,
    /// inside and above them, exactly on points, and for tiny `den`.
    #[test]
    fn switch_count_is_the_count_of_points_below_the_mean() {
        let mut sets: Vec<Vec<f64>> = vec![
            (0..101).map(|k| k as f64 / 100.0 * 0.5).collect(),
            (0..40).map(|k| -3.0 + (k * k) as f64 / 100.0).collect(),
            vec![0.5; 30],
            (0..25).map(|k| if k < 12 { -1.0 } else { 2.0 + k as f64 }).collect(),
            (0..17).map(|k| (k as f64).exp()).collect(),
        ];
        sets.push((0..1001).map(|k| -0.06 + k as f64 * 1.769e-3).collect());
        for x in &sets {
            let (lo, hi) = (x[0], x[x.len() - 1]);
            let mut means: Vec<f64> =
                (0..=60).map(|j| lo - 1.0 + (hi - lo + 2.0) * j as f64 / 60.0).collect();
            means.extend(x.iter().copied());
            for y in means {
                for den in [1.0, 0.37, 3.0e-9, 1.0e7] {
                    let num = y * den;
                    let plain = x.iter().filter(|&&xi| xi * den <= num).count();
                    assert_eq!(
                        super::switch_count(x, super::Guess::of(x), num, den),
                        plain,
                        "y = {y}, den = {den}"
                    );
                }
            }
        }
    }
}

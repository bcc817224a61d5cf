//! Type-1 defuzzifiers of a sampled aggregated set (FuzzyLite's integral
//! defuzzifiers `Bisector`, `MeanOfMaximum`, `SmallestOfMaximum`,
//! `LargestOfMaximum`; `Centroid` is centroid type reduction with equal
//! lower and upper MFs).
//!
//! Each takes the sample points `x` (ascending) and the memberships `mu` of
//! the aggregated set on them, and returns NaN when the set is empty (all
//! `mu` 0) or the slices are empty or of different lengths, so that the
//! caller substitutes the output's default. Comparisons of memberships use
//! FuzzyLite's tolerance [`MACHEPS`], so that plateaus that differ by
//! rounding count as one, as in FuzzyLite.

/// FuzzyLite's default tolerance of `Op::isEq` (`fuzzylite::macheps`).
pub const MACHEPS: f64 = 1e-6;

use super::Float;

/// The defuzzifier of a type-1 controller (`defuzzifier = …`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Defuzzifier {
    /// The centroid `Σ x μ / Σ μ` (centroid type reduction).
    Centroid,
    /// The point that splits the area in two halves.
    Bisector,
    /// The mean of the first plateau of maximum membership.
    MeanOfMaximum,
    /// The smallest point of maximum membership.
    SmallestOfMaximum,
    /// The largest point of maximum membership.
    LargestOfMaximum,
}

impl Defuzzifier {
    /// Every defuzzifier, in documentation order.
    pub const ALL: [Defuzzifier; 5] = [
        Defuzzifier::Centroid,
        Defuzzifier::Bisector,
        Defuzzifier::MeanOfMaximum,
        Defuzzifier::SmallestOfMaximum,
        Defuzzifier::LargestOfMaximum,
    ];

    /// The spelling used in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            Defuzzifier::Centroid => "centroid",
            Defuzzifier::Bisector => "bisector",
            Defuzzifier::MeanOfMaximum => "mean_of_maximum",
            Defuzzifier::SmallestOfMaximum => "smallest_of_maximum",
            Defuzzifier::LargestOfMaximum => "largest_of_maximum",
        }
    }
}

fn is_eq<F: Float>(a: F, b: F) -> bool {
    a == b || (a - b).abs() < F::lit(MACHEPS)
}

fn is_gt<F: Float>(a: F, b: F) -> bool {
    !is_eq(a, b) && a > b
}

/// Whether the problem is well formed and the set non-empty.
fn valid<F: Float>(x: &[F], mu: &[F]) -> bool {
    !x.is_empty() && x.len() == mu.len() && mu.iter().any(|&m| m > F::ZERO)
}

/// The bisector, as FuzzyLite computes it: areas are accumulated from both
/// ends, one sample at a time on the side with the smaller area, and the
/// result is the area-weighted mean of the two last points reached.
///
/// ```
/// use fuzzy_dsl::core::defuzz::bisector;
/// // A flat set on 4 points: 2 points from each end, then
/// // (2·x[1] + 2·x[2]) / 4 = 1.5.
/// assert_eq!(bisector(&[0.0, 1.0, 2.0, 3.0], &[1.0; 4]), 1.5);
/// ```
pub fn bisector<F: Float>(x: &[F], mu: &[F]) -> F {
    if !valid(x, mu) {
        return F::NAN;
    }
    let (mut left_area, mut right_area) = (F::ZERO, F::ZERO);
    let (mut x_left, mut x_right) = (F::NAN, F::NAN);
    let mut left = x.iter().zip(mu);
    let mut right = x.iter().zip(mu).rev();
    for _ in 0..x.len() {
        let step = if left_area < right_area || is_eq(left_area, right_area) {
            left.next().map(|p| (p, true))
        } else {
            right.next().map(|p| (p, false))
        };
        match step {
            Some(((&xi, &m), true)) => {
                x_left = xi;
                left_area += m;
            }
            Some(((&xi, &m), false)) => {
                x_right = xi;
                right_area += m;
            }
            None => break,
        }
    }
    if x_right.is_nan() {
        return x_left;
    }
    (left_area * x_right + right_area * x_left) / (left_area + right_area)
}

/// The mean of the smallest and largest points of the first plateau of
/// maximum membership (FuzzyLite's `MeanOfMaximum`).
///
/// ```
/// use fuzzy_dsl::core::defuzz::mean_of_maximum;
/// assert_eq!(mean_of_maximum(&[0.0, 1.0, 2.0, 3.0], &[0.2, 0.8, 0.8, 0.1]), 1.5);
/// ```
pub fn mean_of_maximum<F: Float>(x: &[F], mu: &[F]) -> F {
    if !valid(x, mu) {
        return F::NAN;
    }
    let mut y_max = -F::ONE;
    let (mut smallest, mut largest) = (F::NAN, F::NAN);
    let mut same_plateau = false;
    for (&xi, &m) in x.iter().zip(mu) {
        if is_gt(m, y_max) {
            y_max = m;
            smallest = xi;
            largest = xi;
            same_plateau = true;
        } else if is_eq(m, y_max) && same_plateau {
            largest = xi;
        } else if m < y_max {
            same_plateau = false;
        }
    }
    (largest + smallest) / F::lit(2.0)
}

/// The first point of maximum membership (FuzzyLite's `SmallestOfMaximum`).
///
/// ```
/// use fuzzy_dsl::core::defuzz::smallest_of_maximum;
/// assert_eq!(smallest_of_maximum(&[0.0, 1.0, 2.0, 3.0], &[0.2, 0.8, 0.8, 0.1]), 1.0);
/// ```
pub fn smallest_of_maximum<F: Float>(x: &[F], mu: &[F]) -> F {
    if !valid(x, mu) {
        return F::NAN;
    }
    let (mut y_max, mut at) = (-F::ONE, F::NAN);
    for (&xi, &m) in x.iter().zip(mu) {
        if is_gt(m, y_max) {
            y_max = m;
            at = xi;
        }
    }
    at
}

/// The last point of maximum membership (FuzzyLite's `LargestOfMaximum`).
///
/// ```
/// use fuzzy_dsl::core::defuzz::largest_of_maximum;
/// assert_eq!(largest_of_maximum(&[0.0, 1.0, 2.0, 3.0], &[0.2, 0.8, 0.8, 0.1]), 2.0);
/// ```
pub fn largest_of_maximum<F: Float>(x: &[F], mu: &[F]) -> F {
    if !valid(x, mu) {
        return F::NAN;
    }
    let (mut y_max, mut at) = (-F::ONE, F::NAN);
    for (&xi, &m) in x.iter().zip(mu).rev() {
        if is_gt(m, y_max) {
            y_max = m;
            at = xi;
        }
    }
    at
}

/// The type-1 defuzzified value `d` of the aggregated set `mu` on `x`, as
/// the interval `[d, d]` (NaN when empty). [`Defuzzifier::Centroid`] is
/// centroid type reduction by `alg` with `mu` as both lower and upper MF.
#[inline]
pub fn defuzzify<F: Float>(
    d: Defuzzifier,
    alg: super::TrAlgorithm,
    x: &[F],
    mu: &[F],
) -> super::Interval<F> {
    let v = match d {
        Defuzzifier::Centroid => return super::tr::reduce_both(alg, x, mu, mu),
        Defuzzifier::Bisector => bisector(x, mu),
        Defuzzifier::MeanOfMaximum => mean_of_maximum(x, mu),
        Defuzzifier::SmallestOfMaximum => smallest_of_maximum(x, mu),
        Defuzzifier::LargestOfMaximum => largest_of_maximum(x, mu),
    };
    super::Interval::point(v)
}

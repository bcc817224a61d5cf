//! S-norms: the fuzzy OR of antecedents (`or = max | probabilistic | bounded`,
//! FuzzyLite's `Maximum`, `AlgebraicSum`, `BoundedSum`).

use super::{Float, Interval};

/// The s-norm used for OR.
///
/// ```
/// use fuzzy_dsl::core::SNorm;
/// assert_eq!(SNorm::Max.apply(0.3, 0.5), 0.5);
/// assert_eq!(SNorm::Probabilistic.apply(0.5, 0.5), 0.75);
/// assert_eq!(SNorm::Bounded.apply(0.75, 0.5), 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SNorm {
    /// `max(a, b)` (Zadeh).
    Max,
    /// `a + b − a·b` (algebraic sum).
    Probabilistic,
    /// `min(1, a + b)` (bounded sum).
    Bounded,
}

impl SNorm {
    /// Every s-norm, in documentation order.
    pub const ALL: [SNorm; 3] = [SNorm::Max, SNorm::Probabilistic, SNorm::Bounded];

    /// `S(a, b)`.
    #[inline(always)]
    pub fn apply<F: Float>(self, a: F, b: F) -> F {
        match self {
            SNorm::Max => {
                if a > b {
                    a
                } else {
                    b
                }
            }
            SNorm::Probabilistic => a + b - a * b,
            SNorm::Bounded => {
                let s = a + b;
                if s < F::ONE { s } else { F::ONE }
            }
        }
    }

    /// The spelling used in `.fzl` files (`max`, `probabilistic`, `bounded`).
    pub const fn keyword(self) -> &'static str {
        match self {
            SNorm::Max => "max",
            SNorm::Probabilistic => "probabilistic",
            SNorm::Bounded => "bounded",
        }
    }
}

/// The firing interval of `a or b`: `[S(a̲, b̲), S(ā, b̄)]` (an s-norm is
/// monotone in both arguments, so the ends stay ordered).
///
/// ```
/// use fuzzy_dsl::core::{disjunction, Interval, SNorm};
/// let f = disjunction(SNorm::Max, Interval::new(0.2, 0.5), Interval::new(0.4, 0.9));
/// assert_eq!(f, Interval::new(0.4, 0.9));
/// ```
#[inline(always)]
pub fn disjunction<F: Float>(s: SNorm, a: Interval<F>, b: Interval<F>) -> Interval<F> {
    Interval { lo: s.apply(a.lo, b.lo), hi: s.apply(a.hi, b.hi) }
}

//! Hedges and negation of a membership interval (`x is not very T`), as
//! FuzzyLite defines them (`fl::Not`, `Very`, `Somewhat`, `Extremely`,
//! `Seldom`).
//!
//! Each is applied to the lower and the upper membership. The hedges are
//! monotone increasing, so `[h(l), h(u)]` stays ordered; `not` is
//! decreasing, so the ends swap: `not [l, u] = [1 − u, 1 − l]`.

use super::{Float, Interval};

/// A modifier of a membership degree, written between `is` and the term.
///
/// ```
/// use fuzzy_dsl::core::Hedge;
/// assert_eq!(Hedge::Very.apply(0.5), 0.25);
/// assert_eq!(Hedge::Somewhat.apply(0.25), 0.5);
/// assert_eq!(Hedge::Extremely.apply(0.25), 0.125);
/// assert_eq!(Hedge::Seldom.apply(0.5), 0.5);
/// assert_eq!(Hedge::Not.apply(0.25), 0.75);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Hedge {
    /// `1 − μ`.
    Not,
    /// `μ²` (concentration).
    Very,
    /// `√μ` (dilation).
    Somewhat,
    /// `2μ²` for `μ ≤ 0.5`, else `1 − 2(1 − μ)²` (contrast intensification).
    Extremely,
    /// `√(μ/2)` for `μ ≤ 0.5`, else `1 − √((1 − μ)/2)` (contrast diffusion).
    Seldom,
}

impl Hedge {
    /// Every modifier, in documentation order.
    pub const ALL: [Hedge; 5] =
        [Hedge::Not, Hedge::Very, Hedge::Somewhat, Hedge::Extremely, Hedge::Seldom];

    /// The degree `μ ∈ [0, 1]` modified.
    #[inline(always)]
    pub fn apply<F: Float>(self, x: F) -> F {
        let (half, two) = (F::lit(0.5), F::lit(2.0));
        match self {
            Hedge::Not => F::ONE - x,
            Hedge::Very => x * x,
            Hedge::Somewhat => F::sqrt(x),
            Hedge::Extremely => {
                if x <= half {
                    two * x * x
                } else {
                    let y = F::ONE - x;
                    F::ONE - two * y * y
                }
            }
            Hedge::Seldom => {
                if x <= half {
                    F::sqrt(x / two)
                } else {
                    F::ONE - F::sqrt((F::ONE - x) / two)
                }
            }
        }
    }

    /// The membership interval modified: both ends, swapped for `not`.
    ///
    /// ```
    /// use fuzzy_dsl::core::{Hedge, Interval};
    /// assert_eq!(Hedge::Not.apply_interval(Interval::new(0.25, 0.5)), Interval::new(0.5, 0.75));
    /// assert_eq!(Hedge::Very.apply_interval(Interval::new(0.25, 0.5)), Interval::new(0.0625, 0.25));
    /// ```
    #[inline(always)]
    pub fn apply_interval<F: Float>(self, m: Interval<F>) -> Interval<F> {
        match self {
            Hedge::Not => Interval { lo: self.apply(m.hi), hi: self.apply(m.lo) },
            Hedge::Very | Hedge::Somewhat | Hedge::Extremely | Hedge::Seldom => {
                Interval { lo: self.apply(m.lo), hi: self.apply(m.hi) }
            }
        }
    }

    /// The spelling used in `.fzl` files (FuzzyLite's names).
    pub const fn keyword(self) -> &'static str {
        match self {
            Hedge::Not => "not",
            Hedge::Very => "very",
            Hedge::Somewhat => "somewhat",
            Hedge::Extremely => "extremely",
            Hedge::Seldom => "seldom",
        }
    }
}

//! Closed intervals `[lo, hi]`: firing intervals `[f̲, f̄]` and type-reduced
//! outputs `[y_l, y_r]`.

use super::Float;

/// A closed interval of reals.
///
/// For a rule's firing strength it is `[f̲, f̄]` (lower and upper firing);
/// for a type-reduced output it is `[y_l, y_r]`.
///
/// ```
/// use fuzzy_dsl::core::Interval;
/// let i = Interval::new(0.2, 0.6);
/// assert_eq!(i.midpoint(), 0.4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Interval<F = f64> {
    /// Lower end.
    pub lo: F,
    /// Upper end.
    pub hi: F,
}

impl<F: Float> Interval<F> {
    /// The empty firing `[0, 0]`.
    pub const ZERO: Interval<F> = Interval { lo: F::ZERO, hi: F::ZERO };

    /// `[lo, hi]`.
    pub const fn new(lo: F, hi: F) -> Self {
        Interval { lo, hi }
    }

    /// The degenerate interval `[x, x]`.
    pub const fn point(x: F) -> Self {
        Interval { lo: x, hi: x }
    }

    /// The interval with its ends in order: where rounding left `lo` above
    /// `hi` (both ends of one set computed by different sums, an ulp or so
    /// apart when the set is type-1 or nearly), both become the midpoint.
    /// NaN ends are kept.
    ///
    /// ```
    /// use fuzzy_dsl::core::Interval;
    /// assert_eq!(Interval::new(0.3, 0.1).ordered(), Interval::point(0.2));
    /// assert_eq!(Interval::new(0.1, 0.3).ordered(), Interval::new(0.1, 0.3));
    /// ```
    #[inline(always)]
    pub fn ordered(self) -> Self {
        if self.lo > self.hi { Interval::point(self.midpoint()) } else { self }
    }

    /// `(lo + hi) / 2`: the crisp output of an IT2 system.
    pub fn midpoint(self) -> F {
        (self.lo + self.hi) / F::lit(2.0)
    }

    /// Both ends multiplied by `w` (a rule weight).
    pub fn scale(self, w: F) -> Self {
        Interval { lo: self.lo * w, hi: self.hi * w }
    }
}

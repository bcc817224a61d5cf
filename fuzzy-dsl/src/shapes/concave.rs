//! The concave edge `concave(inflection, end)` (FuzzyLite's `Concave`).

use super::prelude::*;

/// Concave edge: `h/2` at `inflection`, `h` from `end` on (increasing if
/// `inflection < end`, decreasing if `inflection > end`; FuzzyLite's
/// `Concave`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Concave {
    /// Where the MF is `h/2`.
    pub inflection: f64,
    /// Where it reaches `h`.
    pub end: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Concave {
    const NAME: &'static str = "concave";
    const FLL: Option<&'static str> = Some("Concave");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.inflection), F::lit(self.end), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        if self.inflection == self.end { Some((self.end, f64::INFINITY)) } else { None }
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.inflection, self.end, 0.0, 0.0], 2)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.end, self.end]
    }


    /// Validation requires `inflection ≠ end`: positive everywhere.
    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

}

impl Callable for Concave {
    /// `inflection ≠ end`, both in the universe.
    const RULES: Rules = Rules { distinct: &[(0, 1)], located: &[0, 1], ..Rules::NONE };
    const WORDS: &'static str = "a concave (hyperbolic) ramp";
}

/// Increasing (`inflection < end`): `h (e − i) / (2e − i − x)` left of `end`,
/// `h` from `end` on. Decreasing (`inflection > end`): the mirror image,
/// `h (i − e) / (i − 2e + x)` right of `end`. `h/2` at the inflection.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, inflection: F, end: F, h: F) -> F {
    if inflection <= end {
        if x < end { h * (end - inflection) / (F::lit(2.0) * end - inflection - x) } else { h }
    } else if x > end {
        h * (inflection - end) / (inflection - F::lit(2.0) * end + x)
    } else {
        h
    }
}

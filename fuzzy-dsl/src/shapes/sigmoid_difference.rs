//! The difference of two sigmoids
//! `sigmoid_difference(left, rising, falling, right)` (FuzzyLite's
//! `SigmoidDifference`, MATLAB's `dsigmf`).

use super::prelude::*;

/// `h |σ(rising (x − left)) − σ(falling (x − right))|` (FuzzyLite's
/// `SigmoidDifference`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SigmoidDifference {
    /// Inflection of the first sigmoid.
    pub left: f64,
    /// Slope of the first sigmoid.
    pub rising: f64,
    /// Slope of the second sigmoid.
    pub falling: f64,
    /// Inflection of the second sigmoid.
    pub right: f64,
    /// Height.
    pub h: f64,
}

impl Shape for SigmoidDifference {
    const NAME: &'static str = "sigmoid_difference";
    const FLL: Option<&'static str> = Some("SigmoidDifference");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.left), F::lit(self.rising), F::lit(self.falling), F::lit(self.right), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.left, self.right, 0.0, 0.0], 2)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.rising, self.falling]
    }


    /// Positive except where the two sigmoids cross (isolated points, not
    /// reported as gaps).
    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

}

impl Callable for SigmoidDifference {
    /// `left ≤ right`, both in the universe; any finite slopes.
    const RULES: Rules = Rules { order: &[(0, 3)], located: &[0, 3], ..Rules::NONE };
    const WORDS: &'static str = "the difference of two sigmoids";
}

/// `h · |σ(rising (x − left)) − σ(falling (x − right))|` with the logistic
/// `σ(t) = 1 / (1 + e^{−t})`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = F::ONE / (F::ONE + F::exp(-rising * (x - left)));
    let b = F::ONE / (F::ONE + F::exp(-falling * (x - right)));
    h * F::abs(a - b)
}

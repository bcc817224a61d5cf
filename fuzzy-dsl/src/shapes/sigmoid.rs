//! The sigmoid `sigmoid(inflection, slope)` (FuzzyLite's `Sigmoid`).

use super::prelude::*;

/// Sigmoid `h / (1 + exp(−slope (x − inflection)))` (FuzzyLite's `Sigmoid`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sigmoid {
    /// Where the MF is `h/2`.
    pub inflection: f64,
    /// Steepness; negative falls.
    pub slope: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Sigmoid {
    const NAME: &'static str = "sigmoid";
    const FLL: Option<&'static str> = Some("Sigmoid");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.inflection), F::lit(self.slope), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.inflection, 0.0, 0.0, 0.0], 1)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.inflection, self.inflection]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

}

impl Callable for Sigmoid {
    /// `inflection` in the universe; any finite slope.
    const RULES: Rules = Rules { located: &[0], ..Rules::NONE };
    const WORDS: &'static str = "a sigmoid";
}

/// `h / (1 + exp(−slope · (x − inflection)))`: `h/2` at the inflection,
/// rising for a positive slope, falling for a negative one.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, inflection: F, slope: F, h: F) -> F {
    h / (F::ONE + F::exp(-slope * (x - inflection)))
}

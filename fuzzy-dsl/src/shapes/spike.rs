//! The spike `spike(center, width)` (FuzzyLite's `Spike`).

use super::prelude::*;

/// Spike `h · exp(−|10 (x − center) / width|)` (FuzzyLite's `Spike`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spike {
    /// Centre.
    pub center: f64,
    /// Width (> 0).
    pub width: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Spike {
    const NAME: &'static str = "spike";
    const FLL: Option<&'static str> = Some("Spike");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.center), F::lit(self.width), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.center, 0.0, 0.0, 0.0], 1)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.center, self.center]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

}

impl Callable for Spike {
    /// `width > 0`, `center` in the universe.
    const RULES: Rules = Rules { positive: &[1], located: &[0], ..Rules::NONE };
    const WORDS: &'static str = "an exponential spike";
}

/// `h · exp(−|10 / width · (x − center)|)`: `h` at the centre, `h · e⁻⁵` at
/// `center ± width / 2`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, center: F, width: F, h: F) -> F {
    h * F::exp(-F::abs(F::lit(10.0) / width * (x - center)))
}

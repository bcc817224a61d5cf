//! The generalised bell `bell(center, width, slope)` (FuzzyLite's `Bell`,
//! MATLAB's `gbellmf`).

use super::prelude::*;

/// Generalised bell `h / (1 + |(x − center) / width|^(2·slope))`
/// (FuzzyLite's `Bell`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bell {
    /// Centre.
    pub center: f64,
    /// Half-width at half height (> 0).
    pub width: f64,
    /// Steepness (> 0).
    pub slope: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Bell {
    const NAME: &'static str = "bell";
    const FLL: Option<&'static str> = Some("Bell");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.center), F::lit(self.width), F::lit(self.slope), F::lit(self.h))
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

impl Callable for Bell {
    /// `width > 0`, `slope > 0`, `center` in the universe.
    const RULES: Rules = Rules { positive: &[1, 2], located: &[0], ..Rules::NONE };
    const WORDS: &'static str = "a generalised bell";
}

/// `h / (1 + |(x − center) / width|^(2 · slope))`: `h` at the centre, `h/2`
/// at `center ± width`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, center: F, width: F, slope: F, h: F) -> F {
    h * (F::ONE / (F::ONE + F::pow(F::abs((x - center) / width), F::lit(2.0) * slope)))
}

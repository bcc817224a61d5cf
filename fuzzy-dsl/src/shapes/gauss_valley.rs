//! The lower MF of a Gaussian with uncertain mean `m ∈ [m1, m2]`
//! (Mendel, *Uncertain Rule-Based Fuzzy Systems*, 2nd ed., §6.3), built by
//! `gauss_uncertain_mean`.

use super::gauss::unit;
use super::prelude::*;

/// The LMF of a Gaussian with uncertain mean `m ∈ [m1, m2]`:
/// `min(g(x; m1), g(x; m2))`, i.e. the Gaussian at `m2` left of the
/// midpoint `(m1 + m2) / 2` and the one at `m1` right of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussValley {
    /// Smallest mean.
    pub m1: f64,
    /// Largest mean.
    pub m2: f64,
    /// Standard deviation (> 0).
    pub sigma: f64,
    /// Height.
    pub h: f64,
}

impl Shape for GaussValley {
    const NAME: &'static str = "gauss valley";
    const FLL: Option<&'static str> = None;
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        let (m1, m2, sigma, h) = (F::lit(self.m1), F::lit(self.m2), F::lit(self.sigma), F::lit(self.h));
        if x <= (m1 + m2) / F::lit(2.0) { h * unit(x, m2, sigma) } else { h * unit(x, m1, sigma) }
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.m1, (self.m1 + self.m2) / 2.0, self.m2, 0.0], 3)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.m1, self.m2]
    }

    /// No FuzzyLite term is this minimum of two Gaussians.
    #[cfg(feature = "std")]
    fn fll(&self) -> Result<(&'static str, Vec<f64>), &'static str> {
        Err("the lower MF of a Gaussian with uncertain mean (gauss_valley)")
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

}

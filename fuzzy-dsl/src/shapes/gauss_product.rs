//! The two-sided Gaussian `gauss_product(mean_a, sigma_a, mean_b, sigma_b)`
//! (FuzzyLite's `GaussianProduct`, MATLAB's `gauss2mf`).

use super::gauss::unit;
use super::prelude::*;

/// Two-sided Gaussian: the Gaussian at `mean_a` left of it, 1 between the
/// means, the Gaussian at `mean_b` right of it (FuzzyLite's
/// `GaussianProduct`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussProduct {
    /// Left mean.
    pub mean_a: f64,
    /// Left standard deviation (> 0).
    pub sigma_a: f64,
    /// Right mean.
    pub mean_b: f64,
    /// Right standard deviation (> 0).
    pub sigma_b: f64,
    /// Height.
    pub h: f64,
}

impl Shape for GaussProduct {
    const NAME: &'static str = "gauss_product";
    const FLL: Option<&'static str> = Some("GaussianProduct");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.mean_a), F::lit(self.sigma_a), F::lit(self.mean_b), F::lit(self.sigma_b), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.mean_a, self.mean_b, 0.0, 0.0], 2)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.mean_a, self.mean_b]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

}

impl Callable for GaussProduct {
    /// `mean_a ≤ mean_b`, both in the universe; the sigmas positive.
    const RULES: Rules = Rules { order: &[(0, 2)], positive: &[1, 3], located: &[0, 2], ..Rules::NONE };
    const WORDS: &'static str = "the product of two Gaussians";
}


/// The Gaussian at `mean_a` left of it, 1 on `[mean_a, mean_b]`, the Gaussian
/// at `mean_b` right of it (their product where both apply); times `h`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, mean_a: F, sigma_a: F, mean_b: F, sigma_b: F, h: F) -> F {
    let a = if x < mean_a { unit(x, mean_a, sigma_a) } else { F::ONE };
    let b = if x > mean_b { unit(x, mean_b, sigma_b) } else { F::ONE };
    h * a * b
}

//! The two-sided Gaussian `gauss_product(mean_a, sigma_a, mean_b, sigma_b)`
//! (FuzzyLite's `GaussianProduct`, MATLAB's `gauss2mf`).

use crate::core::Float;

use super::gauss::unit;

/// The Gaussian at `mean_a` left of it, 1 on `[mean_a, mean_b]`, the Gaussian
/// at `mean_b` right of it (their product where both apply); times `h`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, mean_a: F, sigma_a: F, mean_b: F, sigma_b: F, h: F) -> F {
    let a = if x < mean_a { unit(x, mean_a, sigma_a) } else { F::ONE };
    let b = if x > mean_b { unit(x, mean_b, sigma_b) } else { F::ONE };
    h * a * b
}

//! The two-sided Gaussian `gauss_product(mean_a, sigma_a, mean_b, sigma_b)`
//! (FuzzyLite's `GaussianProduct`, MATLAB's `gauss2mf`).

use super::gauss::unit;

/// The Gaussian at `mean_a` left of it, 1 on `[mean_a, mean_b]`, the Gaussian
/// at `mean_b` right of it (their product where both apply); times `h`.
#[inline(always)]
pub(super) fn eval(x: f64, mean_a: f64, sigma_a: f64, mean_b: f64, sigma_b: f64, h: f64) -> f64 {
    let a = if x < mean_a { unit(x, mean_a, sigma_a) } else { 1.0 };
    let b = if x > mean_b { unit(x, mean_b, sigma_b) } else { 1.0 };
    h * a * b
}

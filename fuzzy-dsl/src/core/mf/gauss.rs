//! The Gaussian `gauss(mean, sigma)`.

use crate::core::Float;

/// The unit Gaussian `exp(−(x − mean)² / (2σ²))`.
#[inline(always)]
pub(super) fn unit<F: Float>(x: F, mean: F, sigma: F) -> F {
    let z = (x - mean) / sigma;
    F::exp(-F::lit(0.5) * z * z)
}

/// `h · exp(−(x − mean)² / (2σ²))`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, mean: F, sigma: F, h: F) -> F {
    h * unit(x, mean, sigma)
}

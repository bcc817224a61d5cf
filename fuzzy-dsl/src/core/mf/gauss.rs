//! The Gaussian `gauss(mean, sigma)`.

/// The unit Gaussian `exp(−(x − mean)² / (2σ²))`.
#[inline(always)]
pub(super) fn unit(x: f64, mean: f64, sigma: f64) -> f64 {
    let z = (x - mean) / sigma;
    libm::exp(-0.5 * z * z)
}

/// `h · exp(−(x − mean)² / (2σ²))`.
#[inline(always)]
pub(super) fn eval(x: f64, mean: f64, sigma: f64, h: f64) -> f64 {
    h * unit(x, mean, sigma)
}

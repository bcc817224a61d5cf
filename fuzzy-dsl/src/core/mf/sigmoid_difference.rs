//! The difference of two sigmoids
//! `sigmoid_difference(left, rising, falling, right)` (FuzzyLite's
//! `SigmoidDifference`, MATLAB's `dsigmf`).

/// `h · |σ(rising (x − left)) − σ(falling (x − right))|` with the logistic
/// `σ(t) = 1 / (1 + e^{−t})`.
#[inline(always)]
pub(super) fn eval(x: f64, left: f64, rising: f64, falling: f64, right: f64, h: f64) -> f64 {
    let a = 1.0 / (1.0 + libm::exp(-rising * (x - left)));
    let b = 1.0 / (1.0 + libm::exp(-falling * (x - right)));
    h * libm::fabs(a - b)
}

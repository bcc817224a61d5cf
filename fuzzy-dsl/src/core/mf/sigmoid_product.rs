//! The product of two sigmoids
//! `sigmoid_product(left, rising, falling, right)` (FuzzyLite's
//! `SigmoidProduct`, MATLAB's `psigmf`).

/// `h / ((1 + e^{−rising (x − left)}) (1 + e^{−falling (x − right)}))`.
#[inline(always)]
pub(super) fn eval(x: f64, left: f64, rising: f64, falling: f64, right: f64, h: f64) -> f64 {
    let a = 1.0 + libm::exp(-rising * (x - left));
    let b = 1.0 + libm::exp(-falling * (x - right));
    h / (a * b)
}

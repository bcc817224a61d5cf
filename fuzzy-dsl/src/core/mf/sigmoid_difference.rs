//! The difference of two sigmoids
//! `sigmoid_difference(left, rising, falling, right)` (FuzzyLite's
//! `SigmoidDifference`, MATLAB's `dsigmf`).

use crate::core::Float;

/// `h · |σ(rising (x − left)) − σ(falling (x − right))|` with the logistic
/// `σ(t) = 1 / (1 + e^{−t})`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = F::ONE / (F::ONE + F::exp(-rising * (x - left)));
    let b = F::ONE / (F::ONE + F::exp(-falling * (x - right)));
    h * F::abs(a - b)
}

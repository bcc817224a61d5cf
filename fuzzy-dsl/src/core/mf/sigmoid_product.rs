//! The product of two sigmoids
//! `sigmoid_product(left, rising, falling, right)` (FuzzyLite's
//! `SigmoidProduct`, MATLAB's `psigmf`).

use crate::core::Float;

/// `h / ((1 + e^{−rising (x − left)}) (1 + e^{−falling (x − right)}))`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = F::ONE + F::exp(-rising * (x - left));
    let b = F::ONE + F::exp(-falling * (x - right));
    h / (a * b)
}

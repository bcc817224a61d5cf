//! The sigmoid `sigmoid(inflection, slope)` (FuzzyLite's `Sigmoid`).

use crate::core::Float;

/// `h / (1 + exp(−slope · (x − inflection)))`: `h/2` at the inflection,
/// rising for a positive slope, falling for a negative one.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, inflection: F, slope: F, h: F) -> F {
    h / (F::ONE + F::exp(-slope * (x - inflection)))
}

//! The spike `spike(center, width)` (FuzzyLite's `Spike`).

use crate::core::Float;

/// `h · exp(−|10 / width · (x − center)|)`: `h` at the centre, `h · e⁻⁵` at
/// `center ± width / 2`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, center: F, width: F, h: F) -> F {
    h * F::exp(-F::abs(F::lit(10.0) / width * (x - center)))
}

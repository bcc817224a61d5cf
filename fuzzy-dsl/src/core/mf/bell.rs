//! The generalised bell `bell(center, width, slope)` (FuzzyLite's `Bell`,
//! MATLAB's `gbellmf`).

use crate::core::Float;

/// `h / (1 + |(x − center) / width|^(2 · slope))`: `h` at the centre, `h/2`
/// at `center ± width`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, center: F, width: F, slope: F, h: F) -> F {
    h * (F::ONE / (F::ONE + F::pow(F::abs((x - center) / width), F::lit(2.0) * slope)))
}

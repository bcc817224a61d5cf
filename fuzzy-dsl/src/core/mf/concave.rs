//! The concave edge `concave(inflection, end)` (FuzzyLite's `Concave`).

use crate::core::Float;

/// Increasing (`inflection < end`): `h (e − i) / (2e − i − x)` left of `end`,
/// `h` from `end` on. Decreasing (`inflection > end`): the mirror image,
/// `h (i − e) / (i − 2e + x)` right of `end`. `h/2` at the inflection.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, inflection: F, end: F, h: F) -> F {
    if inflection <= end {
        if x < end { h * (end - inflection) / (F::lit(2.0) * end - inflection - x) } else { h }
    } else if x > end {
        h * (inflection - end) / (inflection - F::lit(2.0) * end + x)
    } else {
        h
    }
}

//! The raised cosine `cosine(center, width)` (FuzzyLite's `Cosine`).

use crate::core::Float;

/// `h · (1 + cos(2π (x − center) / width)) / 2` on
/// `[center − width/2, center + width/2]`, 0 outside: `h` at the centre,
/// `h/2` at `center ± width/4`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, center: F, width: F, h: F) -> F {
    if x < center - width / F::lit(2.0) || x > center + width / F::lit(2.0) {
        F::ZERO
    } else {
        h * F::lit(0.5) * (F::ONE + F::cos(F::lit(2.0) / width * F::PI * (x - center)))
    }
}

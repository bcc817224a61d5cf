//! The rectangle `rectangle(start, end)` (FuzzyLite's `Rectangle`).

use crate::core::Float;

/// `h` on `[start, end]`, 0 elsewhere.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if start <= x && x <= end { h } else { F::ZERO }
}

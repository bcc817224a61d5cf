//! The Z-shape `z_shape(start, end)` (FuzzyLite's `ZShape`, MATLAB's
//! `zmf`): a smooth step from `h` at `start` down to 0 at `end`.

use crate::core::Float;

/// 1 up to `start`, `1 − 2((x − s)/(e − s))²` up to the midpoint,
/// `2((x − e)/(e − s))²` up to `end`, then 0; times `h`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if x <= start {
        h
    } else if x <= (start + end) / F::lit(2.0) {
        let t = (x - start) / (end - start);
        h * (F::ONE - F::lit(2.0) * t * t)
    } else if x < end {
        let t = (x - end) / (end - start);
        h * F::lit(2.0) * t * t
    } else {
        F::ZERO
    }
}

//! The S-shape `s_shape(start, end)` (FuzzyLite's `SShape`, MATLAB's
//! `smf`): a smooth step from 0 at `start` to `h` at `end`.

use crate::core::Float;

/// 0 up to `start`, `2((x − s)/(e − s))²` up to the midpoint,
/// `1 − 2((x − e)/(e − s))²` up to `end`, then 1; times `h`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if x <= start {
        F::ZERO
    } else if x <= (start + end) / F::lit(2.0) {
        let t = (x - start) / (end - start);
        h * F::lit(2.0) * t * t
    } else if x < end {
        let t = (x - end) / (end - start);
        h * (F::ONE - F::lit(2.0) * t * t)
    } else {
        h
    }
}

//! The ramp `ramp(start, end)` (FuzzyLite's `Ramp`): 0 at `start`, `h` at
//! `end`, rising if `start < end` and falling if `start > end`.

use crate::core::Float;

/// Linear from 0 at `start` to `h` at `end`, constant beyond either.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if start < end {
        if x <= start {
            F::ZERO
        } else if x >= end {
            h
        } else {
            h * (x - start) / (end - start)
        }
    } else if start > end {
        if x >= start {
            F::ZERO
        } else if x <= end {
            h
        } else {
            h * (start - x) / (start - end)
        }
    } else {
        F::ZERO
    }
}

//! The ramp `ramp(start, end)` (FuzzyLite's `Ramp`): 0 at `start`, `h` at
//! `end`, rising if `start < end` and falling if `start > end`.

/// Linear from 0 at `start` to `h` at `end`, constant beyond either.
#[inline(always)]
pub(super) fn eval(x: f64, start: f64, end: f64, h: f64) -> f64 {
    if start < end {
        if x <= start {
            0.0
        } else if x >= end {
            h
        } else {
            h * (x - start) / (end - start)
        }
    } else if start > end {
        if x >= start {
            0.0
        } else if x <= end {
            h
        } else {
            h * (start - x) / (start - end)
        }
    } else {
        0.0
    }
}

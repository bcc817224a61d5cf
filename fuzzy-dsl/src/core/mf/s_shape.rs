//! The S-shape `s_shape(start, end)` (FuzzyLite's `SShape`, MATLAB's
//! `smf`): a smooth step from 0 at `start` to `h` at `end`.

/// 0 up to `start`, `2((x − s)/(e − s))²` up to the midpoint,
/// `1 − 2((x − e)/(e − s))²` up to `end`, then 1; times `h`.
#[inline(always)]
pub(super) fn eval(x: f64, start: f64, end: f64, h: f64) -> f64 {
    if x <= start {
        0.0
    } else if x <= (start + end) / 2.0 {
        let t = (x - start) / (end - start);
        h * 2.0 * t * t
    } else if x < end {
        let t = (x - end) / (end - start);
        h * (1.0 - 2.0 * t * t)
    } else {
        h
    }
}

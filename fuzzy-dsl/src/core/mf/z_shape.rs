//! The Z-shape `z_shape(start, end)` (FuzzyLite's `ZShape`, MATLAB's
//! `zmf`): a smooth step from `h` at `start` down to 0 at `end`.

/// 1 up to `start`, `1 − 2((x − s)/(e − s))²` up to the midpoint,
/// `2((x − e)/(e − s))²` up to `end`, then 0; times `h`.
#[inline(always)]
pub(super) fn eval(x: f64, start: f64, end: f64, h: f64) -> f64 {
    if x <= start {
        h
    } else if x <= (start + end) / 2.0 {
        let t = (x - start) / (end - start);
        h * (1.0 - 2.0 * t * t)
    } else if x < end {
        let t = (x - end) / (end - start);
        h * 2.0 * t * t
    } else {
        0.0
    }
}

//! The triangle `tri(a, b, c)`: the trapezoid with a one-point plateau.

/// `h` times the unit trapezoid on `(a, b, b, c)`.
#[inline(always)]
pub(super) fn eval(x: f64, a: f64, b: f64, c: f64, h: f64, slopes: [f64; 2]) -> f64 {
    super::trap::eval(x, a, b, b, c, h, slopes)
}

/// `[1/(b − a), 1/(c − b)]`.
#[inline(always)]
pub(super) fn slopes(a: f64, b: f64, c: f64) -> [f64; 2] {
    [1.0 / (b - a), 1.0 / (c - b)]
}

//! The triangle `tri(a, b, c)`: the trapezoid with a one-point plateau.

use crate::core::Float;

/// `h` times the unit trapezoid on `(a, b, b, c)`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, a: F, b: F, c: F, h: F, slopes: [F; 2]) -> F {
    super::trap::eval(x, a, b, b, c, h, slopes)
}

/// `[1/(b − a), 1/(c − b)]`.
#[inline(always)]
pub(super) fn slopes<F: Float>(a: F, b: F, c: F) -> [F; 2] {
    [F::ONE / (b - a), F::ONE / (c - b)]
}

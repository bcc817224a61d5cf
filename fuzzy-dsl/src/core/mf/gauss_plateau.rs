//! The upper MF of a Gaussian with uncertain mean `m ∈ [m1, m2]`
//! (Mendel, *Uncertain Rule-Based Fuzzy Systems*, 2nd ed., §6.3).

use crate::core::Float;

use super::gauss::unit;

/// The left Gaussian below `m1`, `h` on `[m1, m2]`, the right one above `m2`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, m1: F, m2: F, sigma: F, h: F) -> F {
    if x < m1 {
        h * unit(x, m1, sigma)
    } else if x > m2 {
        h * unit(x, m2, sigma)
    } else {
        h
    }
}

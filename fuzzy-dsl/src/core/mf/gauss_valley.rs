//! The lower MF of a Gaussian with uncertain mean `m ∈ [m1, m2]`
//! (Mendel, *Uncertain Rule-Based Fuzzy Systems*, 2nd ed., §6.3).

use crate::core::Float;

use super::gauss::unit;

/// `min(g(x; m1), g(x; m2))`: the Gaussian at `m2` left of the midpoint
/// `(m1 + m2) / 2` and the one at `m1` right of it.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, m1: F, m2: F, sigma: F, h: F) -> F {
    if x <= (m1 + m2) / F::lit(2.0) { h * unit(x, m2, sigma) } else { h * unit(x, m1, sigma) }
}

//! The Nie–Tan closed form (Nie & Tan, "Towards an efficient type-reduction
//! method for interval type-2 fuzzy logic systems", FUZZ-IEEE 2008).

use crate::core::Float;

/// `Σ x_i (lo_i + up_i) / Σ (lo_i + up_i)`.
///
/// Nie–Tan is crisp: it takes the vertical midpoint of the FOU. Applied to
/// the left points it gives this function's value for `y_l`, to the right
/// points the value for `y_r`; their midpoint `(y_l + y_r) / 2` is exactly
/// the Nie–Tan output `Σ ((x_l + x_r)/2)(lo + up) / Σ (lo + up)` (the two
/// sums share the denominator). Under centroid type reduction both ends are
/// the same number.
#[inline]
pub fn nie_tan<F: Float>(x: &[F], lo: &[F], up: &[F]) -> F {
    let mut num = F::ZERO;
    let mut den = F::ZERO;
    for i in 0..x.len() {
        let w = lo[i] + up[i];
        num += x[i] * w;
        den += w;
    }
    num / den
}

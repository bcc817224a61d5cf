//! The enhanced Karnik–Mendel algorithm (Wu & Mendel, "Enhanced Karnik–Mendel
//! algorithms", IEEE TFS 17(4), 2009).

use crate::core::Float;

use super::{Guess, Side, iterate, km::km, switched_sums};

/// One end of the type-reduced interval by EKM.
///
/// Differs from KM in its start (switch point `round(n / 2.4)` for the left
/// end, `round(n / 1.7)` for the right); like our KM it updates the sums
/// incrementally over the points whose weight changes and compares
/// `x_i · den ≤ num` instead of dividing. Exact: it stops at the same switch
/// point as KM, so the result equals KM's up to rounding.
#[inline]
pub fn ekm<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    let n = x.len();
    let start = match side {
        Side::Left => n as f64 / 2.4,
        Side::Right => n as f64 / 1.7,
    };
    let k = (libm::round(start) as usize).clamp(1, n);
    let (a, b) = switched_sums(side, x, lo, up, k);
    if !(b > F::ZERO) {
        // The starting switch point puts zero weight everywhere (possible
        // with sparse firing): KM's start never does.
        return km(side, x, lo, up);
    }
    let (a, b) = iterate(side, x, lo, up, (k, a, b), Guess::of(x));
    a / b
}

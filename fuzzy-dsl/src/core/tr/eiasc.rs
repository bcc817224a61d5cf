//! The enhanced iterative algorithm with stop condition (Wu & Nie,
//! "Comparison and practical implementation of type-reduction algorithms for
//! type-2 fuzzy sets and systems", FUZZ-IEEE 2011).

use crate::core::Float;

use super::{Side, Sums};

/// One end of the type-reduced interval by EIASC.
///
/// Left end: start from all-lower weights and move the switch point right one
/// point at a time, giving that point its upper weight, until the mean is at
/// most the next point. Right end: the mirror image from the right. Exact.
/// The stop test is `a ≤ x_{l+1} · b` (no division until the end); returns
/// NaN when `Σ up = 0`.
#[inline]
pub fn eiasc<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    eiasc_with(side, x, lo, up, &Sums::of(x, lo, up))
}

/// [`eiasc`] with the sums of the problem given ([`super::reduce_both`]).
#[inline]
pub fn eiasc_with<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F], s: &Sums<F>) -> F {
    let n = x.len();
    let (mut a, mut b) = (s.x_lo, s.lo);
    match side {
        Side::Left => {
            for l in 0..n - 1 {
                let d = up[l] - lo[l];
                a += x[l] * d;
                b += d;
                if b > F::ZERO && a <= x[l + 1] * b {
                    return a / b;
                }
            }
            let d = up[n - 1] - lo[n - 1];
            (a + x[n - 1] * d) / (b + d)
        }
        Side::Right => {
            for r in (1..n).rev() {
                let d = up[r] - lo[r];
                a += x[r] * d;
                b += d;
                if b > F::ZERO && a >= x[r - 1] * b {
                    return a / b;
                }
            }
            let d = up[0] - lo[0];
            (a + x[0] * d) / (b + d)
        }
    }
}

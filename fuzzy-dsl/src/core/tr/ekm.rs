//! The enhanced Karnik–Mendel algorithm (Wu & Mendel, "Enhanced Karnik–Mendel
//! algorithms", IEEE TFS 17(4), 2009).

use super::{Side, delta_sums, km::km, switch_count, switched_sums};

/// One end of the type-reduced interval by EKM.
///
/// Differs from KM in its start (switch point `round(n / 2.4)` for the left
/// end, `round(n / 1.7)` for the right); like our KM it updates the sums
/// incrementally over the points whose weight changes and compares
/// `x_i · den ≤ num` instead of dividing. Exact: it stops at the same switch
/// point as KM, so the result equals KM's up to rounding.
#[inline]
pub fn ekm(side: Side, x: &[f64], lo: &[f64], up: &[f64]) -> f64 {
    let n = x.len();
    let start = match side {
        Side::Left => n as f64 / 2.4,
        Side::Right => n as f64 / 1.7,
    };
    let mut k = (libm::round(start) as usize).clamp(1, n);
    let (mut a, mut b) = switched_sums(side, x, lo, up, k);
    if !(b > 0.0) {
        // The starting switch point puts zero weight everywhere (possible
        // with sparse firing): KM's start never does.
        return km(side, x, lo, up);
    }
    for _ in 0..n + 2 {
        let k_new = switch_count(x, a, b);
        if k_new == k {
            break;
        }
        let (from, to) = if k_new > k { (k, k_new) } else { (k_new, k) };
        let (da, db) = delta_sums(x, lo, up, from, to);
        // Left: points moving left of the switch gain (up − lo); right: they lose it.
        if (k_new > k) == (side == Side::Left) {
            a += da;
            b += db;
        } else {
            a -= da;
            b -= db;
        }
        k = k_new;
        if !(b > 0.0) {
            return km(side, x, lo, up);
        }
    }
    a / b
}

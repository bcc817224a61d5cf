//! The piecewise-linear `discrete((x₁, y₁), …, (xₙ, yₙ))` (FuzzyLite's
//! `Discrete`).

use crate::core::Float;

/// `h` times the piecewise-linear interpolation of `points` (sorted by
/// strictly increasing `x`, as validation ensures) at `x`, as FuzzyLite's
/// `Discrete::membership` computes it:
///
/// - at or left of the first point: `h · y₁`; at or right of the last:
///   `h · yₙ` (the end values extend to ±∞, they do not drop to 0);
/// - at a point: `h · yᵢ`;
/// - strictly between `xᵢ < x < xᵢ₊₁`:
///   `h · ((yᵢ₊₁ − yᵢ) / (xᵢ₊₁ − xᵢ) · (x − xᵢ) + yᵢ)`, FuzzyLite's
///   `Op::scale` with its operation order, clamped to `[min(yᵢ, yᵢ₊₁),
///   max(yᵢ, yᵢ₊₁)]` so that rounding never leaves the segment.
///
/// FuzzyLite compares with its tolerance `macheps = 1e-6` (an `x` within
/// 10⁻⁶ below a point takes that point's value); this function compares
/// exactly, as the other shapes of the core do, so it stays continuous. The
/// two differ by at most the segment's slope times 10⁻⁶.
///
/// NaN gives 0 like every other shape (FuzzyLite returns NaN); an empty
/// slice gives 0. The search is a binary search: O(log n), no allocation.
#[inline]
pub(super) fn eval<F: Float>(x: F, points: &[(f64, f64)], h: F) -> F {
    h * unit(x, points)
}

/// The interpolation itself (`h = 1`), the points taken in `F`.
#[inline]
fn unit<F: Float>(x: F, points: &[(f64, f64)]) -> F {
    let (Some(&(x_first, y_first)), Some(&(x_last, y_last))) = (points.first(), points.last())
    else {
        return F::ZERO;
    };
    if x.is_nan() {
        return F::ZERO;
    }
    if x <= F::lit(x_first) {
        return F::lit(y_first);
    }
    if x >= F::lit(x_last) {
        return F::lit(y_last);
    }
    // The first point with `xᵢ ≥ x`: index ≥ 1 because `x > x_first`.
    let i = points.partition_point(|&(px, _)| F::lit(px) < x);
    let (Some(&(x0, y0)), Some(&(x1, y1))) = (points.get(i.wrapping_sub(1)), points.get(i)) else {
        return F::ZERO;
    };
    let (x0, y0, x1, y1) = (F::lit(x0), F::lit(y0), F::lit(x1), F::lit(y1));
    if x1 == x {
        return y1;
    }
    let y = (y1 - y0) / (x1 - x0) * (x - x0) + y0;
    let (lo, hi) = if y0 <= y1 { (y0, y1) } else { (y1, y0) };
    // `!(y >= lo)` also maps a NaN (only possible for unsorted points built
    // by hand, which validation refuses) to a finite value.
    if !(y >= lo) {
        lo
    } else if y > hi {
        hi
    } else {
        y
    }
}

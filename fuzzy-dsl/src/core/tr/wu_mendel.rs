//! Wu–Mendel uncertainty bounds (Wu & Mendel, "Uncertainty bounds and their
//! use in the design of interval type-2 fuzzy logic systems", IEEE TFS 10(5),
//! 2002).

use crate::core::Float;

use super::{Side, km::km};
use crate::core::Interval;

/// One end of the type-reduced interval as the midpoint of its Wu–Mendel
/// inner and outer bounds (the approximation PyIT2FLS's `WM_algorithm`
/// returns, except that PyIT2FLS 0.9.0 takes `min(y⁰, yᴺ)` for the right
/// end's inner bound where the paper has `max`, so that its bounds can miss
/// the exact `y_r`; we follow the paper).
///
/// With `y⁰ = Σ x lo / Σ lo`, `yᴺ = Σ x up / Σ up` and
/// `c = Σ (up − lo) / (Σ lo · Σ up)`:
///
/// ```text
/// left:  ȳ_l = min(y⁰, yᴺ),  y̲_l = ȳ_l − c · A·B / (A + B),
///        A = Σ lo (x − x_0),  B = Σ up (x_{n−1} − x)
/// right: y̲_r = max(y⁰, yᴺ),  ȳ_r = y̲_r + c · A·B / (A + B),
///        A = Σ up (x − x_0),  B = Σ lo (x_{n−1} − x)
/// ```
///
/// where `x_0`, `x_{n−1}` are the first and last points with `up > 0`,
/// and the end is the midpoint of its two bounds, `y⁰`, `yᴺ` and each
/// bound clipped to `[x_0, x_{n−1}]` (the correction can reach past the
/// weighted points, and rounding can put a weighted mean an ulp outside;
/// PyIT2FLS does not clip). Where `A + B = 0` (all the
/// weight sits on one point) the correction is 0, not NaN (PyIT2FLS returns
/// NaN there). Where `Σ lo = 0` the bounds are undefined and the exact KM end
/// is returned instead.
#[inline]
pub fn wu_mendel<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> F {
    match bounds(side, x, lo, up) {
        Some(b) => b.midpoint(),
        None => km(side, x, lo, up),
    }
}

/// The Wu–Mendel inner and outer bounds of one end: `[y̲_l, ȳ_l]` for
/// [`Side::Left`], `[y̲_r, ȳ_r]` for [`Side::Right`]. The exact end lies
/// inside (Wu & Mendel 2002, Theorem 1). `None` when `Σ lo = 0`. Public as
/// [`super::wu_mendel_bounds`], which checks the slices first.
pub fn bounds<F: Float>(side: Side, x: &[F], lo: &[F], up: &[F]) -> Option<Interval<F>> {
    let n = x.len();
    let (mut s_lo, mut s_up, mut xl, mut xu, mut s_d) =
        (F::ZERO, F::ZERO, F::ZERO, F::ZERO, F::ZERO);
    for i in 0..n {
        s_lo += lo[i];
        s_up += up[i];
        xl += x[i] * lo[i];
        xu += x[i] * up[i];
        s_d += up[i] - lo[i];
    }
    if !(s_lo > F::ZERO && s_up > F::ZERO) {
        return None;
    }
    let y0 = xl / s_lo;
    let yn = xu / s_up;
    let c = s_d / (s_lo * s_up);
    // y¹ and yᴹ are the extreme points that carry weight: points with
    // up = 0 take no part (PyIT2FLS trims them too).
    let (mut i0, mut i1) = (0, n - 1);
    while i0 < i1 && !(up[i0] > F::ZERO) {
        i0 += 1;
    }
    while i1 > i0 && !(up[i1] > F::ZERO) {
        i1 -= 1;
    }
    let (first, last) = (x[i0], x[i1]);
    // The weighted means lie in [first, last]; rounding can put one an ulp
    // outside, and a bound clipped to the hull would then cross its other
    // bound (the left end above the right, by an ulp, with one point
    // weighted). Clipped into the hull, min(y⁰, yᴺ) ≤ max(y⁰, yᴺ) keeps
    // y_l ≤ y_r exactly.
    let clip = |y: F| {
        if y < first {
            first
        } else if y > last {
            last
        } else {
            y
        }
    };
    let (y0, yn) = (clip(y0), clip(yn));
    let (wa, wb) = match side {
        Side::Left => (lo, up),
        Side::Right => (up, lo),
    };
    let mut a = F::ZERO;
    let mut b = F::ZERO;
    for i in i0..=i1 {
        a += wa[i] * (x[i] - first);
        b += wb[i] * (last - x[i]);
    }
    let corr = if a + b > F::ZERO { c * (a * b) / (a + b) } else { F::ZERO };
    // The correction can reach past the weighted points, where no weighted
    // mean lies: the bounds are clipped to [first, last], which still holds
    // the exact end.
    Some(match side {
        Side::Left => {
            let outer = if y0 < yn { y0 } else { yn };
            let inner = outer - corr;
            Interval::new(if inner < first { first } else { inner }, outer)
        }
        Side::Right => {
            let inner = if y0 > yn { y0 } else { yn };
            let outer = inner + corr;
            Interval::new(inner, if outer > last { last } else { outer })
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_weighted_point_gives_that_point_at_both_ends() {
        // -0.958 · 0.07 / 0.07 and -0.958 · 0.21 / 0.21 both round to
        // -0.9580000000000001, an ulp below the only point. Unclipped, the
        // left end was the midpoint of -0.958 and that (-0.958) and the right
        // end that value itself: y_l > y_r by an ulp.
        let (x, lo, up) = ([-0.958f64], [0.07], [0.21]);
        let yl = wu_mendel(Side::Left, &x, &lo, &up);
        let yr = wu_mendel(Side::Right, &x, &lo, &up);
        assert_eq!((yl, yr), (-0.958, -0.958));
    }
}

//! The trapezoid `trap(a, b, c, d)` and the unit trapezoid that the triangle
//! shares.

use super::prelude::*;

/// Trapezoid: 0 outside `(a, d)`, rises on `[a, b]`, equals `h` on
/// `[b, c]`, falls on `[c, d]`. `a == b` / `c == d` are shoulders.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trap {
    /// Left foot.
    pub a: f64,
    /// Left end of the plateau.
    pub b: f64,
    /// Right end of the plateau.
    pub c: f64,
    /// Right foot.
    pub d: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Trap {
    const NAME: &'static str = "trap";
    const FLL: Option<&'static str> = Some("Trapezoid");
    const PIECEWISE_LINEAR: bool = true;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, slopes: [F; 2]) -> F {
        let l = F::lit;
        eval(x, l(self.a), l(self.b), l(self.c), l(self.d), l(self.h), slopes)
    }

    #[inline(always)]
    fn slopes(&self) -> [f64; 2] {
        slopes(self.a, self.b, self.c, self.d)
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some((self.a, self.d))
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.a, self.b, self.c, self.d], 4)
    }

    fn trapezoid(&self) -> Option<[f64; 4]> {
        Some([self.a, self.b, self.c, self.d])
    }

    fn peaks(&self) -> [f64; 2] {
        [self.b, self.c]
    }

    #[cfg(feature = "std")]
    fn fcl(&self) -> Option<Vec<(f64, f64)>> {
        let Trap { a, b, c, d, h } = *self;
        Some(vec![(a, 0.0), (b, h), (c, h), (d, 0.0)])
    }

    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        let Trap { a, b, c, d, .. } = *self;
        Some(Piece { lo: a, hi: d, lo_closed: a == b, hi_closed: c == d })
    }

    #[cfg(feature = "std")]
    fn scale_fou(&self, lower: &Mf, scale: f64, _: Universe) -> Option<It2Set> {
        scale_trapezoids((*self).into(), lower, scale)
    }
}

impl Callable for Trap {
    /// `a ≤ b ≤ c ≤ d`, all in the universe.
    const RULES: Rules = Rules {
        order: &[(0, 1), (1, 2), (2, 3)],
        located: &[0, 1, 2, 3],
        ..Rules::NONE
    };
    const WORDS: &'static str = "a trapezoid: feet `a`, `d`, plateau `b`..`c`";
}

/// The FOU scaling of a triangle or trapezoid UMF over a triangle or
/// trapezoid LMF (mixed allowed: a triangle is the trapezoid `(a, b, b,
/// c)`): the UMF is kept; every foot, peak, plateau end and the height of
/// the LMF move to `u + s·(l − u)`. Mixed pairs give a `trap` lower MF; two
/// triangles stay triangles. Above scale 1 the scale is clamped just before
/// the LMF would become invalid ([`crate::transform::fou::piecewise_valid`]).
#[cfg(feature = "std")]
pub(super) fn scale_trapezoids(upper: Mf, lower: &Mf, scale: f64) -> Option<It2Set> {
    use crate::transform::fou::piecewise_valid;
    let with_height = |m: &Mf| m.trapezoid().map(|[a, b, c, d]| [a, b, c, d, m.height()]);
    let (pu, pl) = (with_height(&upper)?, with_height(lower)?);
    if scale == 0.0 {
        return Some(It2Set::type1(upper));
    }
    let both_tri = matches!((upper, *lower), (Mf::Tri { .. }, Mf::Tri { .. }));
    let lower = |s: f64| {
        let p: [f64; 5] = std::array::from_fn(|i| lerp(pu[i], pl[i], s));
        if both_tri {
            Mf::Tri { a: p[0], b: p[1], c: p[3], h: p[4] }
        } else {
            Mf::Trap { a: p[0], b: p[1], c: p[2], d: p[3], h: p[4] }
        }
    };
    let valid = |s: f64| piecewise_valid(&upper, &lower(s));
    let s = clamp(scale, valid);
    if !valid(s) {
        // A convex combination of a valid pair inverted: the original pair
        // is not one this transform understands.
        return None;
    }
    Some(It2Set { upper, lower: lower(s) })
}

/// The unit trapezoid before its clamp to 1: the smaller of the rising and
/// the falling edge, at least 0, without branches on `x`. Each slope is a
/// multiplication by its reciprocal `inv_rise = 1 / (b − a)`,
/// `inv_fall = 1 / (d − c)` (see [`Mf::slopes`]): generated code folds
/// them at compile time and the interpreter computes them once at load time,
/// so evaluation costs no division and both get the same bits. A zero-width
/// edge (`a == b` or `c == d`) is a shoulder: full membership up to and
/// including the edge point (its infinite reciprocal is never used).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn unit_unclamped<F: Float>(x: F, a: F, b: F, c: F, d: F, inv_rise: F, inv_fall: F) -> F {
    let rise = if b > a {
        (x - a) * inv_rise
    } else if x >= a {
        F::ONE
    } else {
        F::ZERO
    };
    let fall = if d > c {
        (d - x) * inv_fall
    } else if x <= d {
        F::ONE
    } else {
        F::ZERO
    };
    let m = if rise < fall { rise } else { fall };
    if m > F::ZERO { m } else { F::ZERO }
}

/// `h` times the unit trapezoid on `(a, b, c, d)` (the edges' minimum
/// clamped to `[0, 1]`): how the triangle and the trapezoid evaluate (and
/// [`crate::core::Trapezoid::eval`], the interpreter's form of either).
///
/// Computed as `min(h · max(m, 0), h)`, which is `h · min(max(m, 0), 1)`
/// exactly (a product with `h ≥ 0` is monotone, rounding included) and, in
/// a vectorised batch, a multiplication and a minimum where the other
/// order compiles to a comparison and a masked multiplication.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn eval<F: Float>(x: F, a: F, b: F, c: F, d: F, h: F, [r, f]: [F; 2]) -> F {
    let y = h * unit_unclamped(x, a, b, c, d, r, f);
    if y < h { y } else { h }
}

/// `[1/(b − a), 1/(d − c)]`.
#[inline(always)]
pub(super) fn slopes<F: Float>(a: F, b: F, c: F, d: F) -> [F; 2] {
    [F::ONE / (b - a), F::ONE / (d - c)]
}

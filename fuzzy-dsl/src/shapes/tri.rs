//! The triangle `tri(a, b, c)`: the trapezoid with a one-point plateau.

use super::prelude::*;

/// Triangle: 0 outside `(a, c)`, rising linearly to `h` at `b`.
/// `a == b` or `b == c` is a shoulder (value `h` at the edge point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tri {
    /// Left foot.
    pub a: f64,
    /// Peak.
    pub b: f64,
    /// Right foot.
    pub c: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Tri {
    const NAME: &'static str = "tri";
    const FLL: Option<&'static str> = Some("Triangle");
    const PIECEWISE_LINEAR: bool = true;

    /// `h` times the unit trapezoid on `(a, b, b, c)`.
    #[inline(always)]
    fn eval<F: Float>(&self, x: F, slopes: [F; 2]) -> F {
        let (a, b, c, h) = (F::lit(self.a), F::lit(self.b), F::lit(self.c), F::lit(self.h));
        super::trap::eval(x, a, b, b, c, h, slopes)
    }

    /// `[1/(b − a), 1/(c − b)]`.
    #[inline(always)]
    fn slopes(&self) -> [f64; 2] {
        [1.0 / (self.b - self.a), 1.0 / (self.c - self.b)]
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some((self.a, self.c))
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.a, self.b, self.c, 0.0], 3)
    }

    fn trapezoid(&self) -> Option<[f64; 4]> {
        Some([self.a, self.b, self.b, self.c])
    }

    fn peaks(&self) -> [f64; 2] {
        [self.b, self.b]
    }

    #[cfg(feature = "std")]
    fn fcl(&self) -> Option<Vec<(f64, f64)>> {
        let Tri { a, b, c, h } = *self;
        Some(vec![(a, 0.0), (b, h), (c, 0.0)])
    }

    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        let Tri { a, b, c, .. } = *self;
        Some(Piece { lo: a, hi: c, lo_closed: a == b, hi_closed: b == c })
    }

    #[cfg(feature = "std")]
    fn scale_fou(&self, lower: &Mf, scale: f64, _: Universe) -> Option<It2Set> {
        super::trap::scale_trapezoids((*self).into(), lower, scale)
    }
}

impl Callable for Tri {
    /// `a ≤ b ≤ c`, all in the universe.
    const RULES: Rules =
        Rules { order: &[(0, 1), (1, 2)], located: &[0, 1, 2], ..Rules::NONE };
    const WORDS: &'static str = "a triangle: feet `a`, `c`, peak `b`";
}

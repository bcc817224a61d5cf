//! The rectangle `rectangle(start, end)` (FuzzyLite's `Rectangle`).

use super::prelude::*;

/// Rectangle: `h` on `[start, end]`, 0 elsewhere (FuzzyLite's `Rectangle`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectangle {
    /// Left edge.
    pub start: f64,
    /// Right edge.
    pub end: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Rectangle {
    const NAME: &'static str = "rectangle";
    const FLL: Option<&'static str> = Some("Rectangle");
    const PIECEWISE_LINEAR: bool = true;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.start), F::lit(self.end), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some((self.start, self.end))
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.start, self.end, 0.0, 0.0], 2)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.start, self.end]
    }

    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        Some(Piece { lo: self.start, hi: self.end, lo_closed: true, hi_closed: true })
    }

}

impl Callable for Rectangle {
    /// `start ≤ end`, both in the universe.
    const RULES: Rules = Rules { order: &[(0, 1)], located: &[0, 1], ..Rules::NONE };
    const WORDS: &'static str = "a rectangle over [`start`, `end`]";
}

/// `h` on `[start, end]`, 0 elsewhere.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if start <= x && x <= end { h } else { F::ZERO }
}

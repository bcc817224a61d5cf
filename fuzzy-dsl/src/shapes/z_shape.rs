//! The Z-shape `z_shape(start, end)` (FuzzyLite's `ZShape`, MATLAB's
//! `zmf`): a smooth step from `h` at `start` down to 0 at `end`.

use super::prelude::*;

/// Z-shape: a smooth step from `h` at `start` down to 0 at `end`
/// (FuzzyLite's `ZShape`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZShape {
    /// Where the MF leaves `h`.
    pub start: f64,
    /// Where it reaches 0 (> `start`).
    pub end: f64,
    /// Height.
    pub h: f64,
}

impl Shape for ZShape {
    const NAME: &'static str = "z_shape";
    const FLL: Option<&'static str> = Some("ZShape");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.start), F::lit(self.end), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some((f64::NEG_INFINITY, self.end))
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.start, (self.start + self.end) / 2.0, self.end, 0.0], 3)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.start, self.start]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        Some(Piece { lo: f64::NEG_INFINITY, hi: self.end, lo_closed: true, hi_closed: false })
    }

}

impl Callable for ZShape {
    /// `start < end`, both in the universe.
    const RULES: Rules = Rules { order: &[(0, 1)], strict: true, located: &[0, 1], ..Rules::NONE };
    const WORDS: &'static str = "a smooth Z-shaped step";
}

/// 1 up to `start`, `1 − 2((x − s)/(e − s))²` up to the midpoint,
/// `2((x − e)/(e − s))²` up to `end`, then 0; times `h`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if x <= start {
        h
    } else if x <= (start + end) / F::lit(2.0) {
        let t = (x - start) / (end - start);
        h * (F::ONE - F::lit(2.0) * t * t)
    } else if x < end {
        let t = (x - end) / (end - start);
        h * F::lit(2.0) * t * t
    } else {
        F::ZERO
    }
}

//! The S-shape `s_shape(start, end)` (FuzzyLite's `SShape`, MATLAB's
//! `smf`): a smooth step from 0 at `start` to `h` at `end`.

use super::prelude::*;

/// S-shape: a smooth (two-parabola) step from 0 at `start` to `h` at
/// `end` (FuzzyLite's `SShape`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SShape {
    /// Where the MF leaves 0.
    pub start: f64,
    /// Where it reaches `h` (> `start`).
    pub end: f64,
    /// Height.
    pub h: f64,
}

impl Shape for SShape {
    const NAME: &'static str = "s_shape";
    const FLL: Option<&'static str> = Some("SShape");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.start), F::lit(self.end), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some(if self.start <= self.end { (self.start, f64::INFINITY) } else { (f64::NEG_INFINITY, self.start) })
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.start, (self.start + self.end) / 2.0, self.end, 0.0], 3)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.end, self.end]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        super::ramp::rising_or_falling(self.start, self.end)
    }

}

impl Callable for SShape {
    /// `start < end`, both in the universe.
    const RULES: Rules = Rules { order: &[(0, 1)], strict: true, located: &[0, 1], ..Rules::NONE };
    const WORDS: &'static str = "a smooth S-shaped step";
}

/// 0 up to `start`, `2((x − s)/(e − s))²` up to the midpoint,
/// `1 − 2((x − e)/(e − s))²` up to `end`, then 1; times `h`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if x <= start {
        F::ZERO
    } else if x <= (start + end) / F::lit(2.0) {
        let t = (x - start) / (end - start);
        h * F::lit(2.0) * t * t
    } else if x < end {
        let t = (x - end) / (end - start);
        h * (F::ONE - F::lit(2.0) * t * t)
    } else {
        h
    }
}

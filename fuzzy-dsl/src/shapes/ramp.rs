//! The ramp `ramp(start, end)` (FuzzyLite's `Ramp`): 0 at `start`, `h` at
//! `end`, rising if `start < end` and falling if `start > end`.

use super::prelude::*;

/// Ramp: 0 at `start`, `h` at `end`, linear between, constant beyond;
/// rising if `start < end`, falling if `start > end` (FuzzyLite's `Ramp`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramp {
    /// Where the MF is 0.
    pub start: f64,
    /// Where it reaches `h`.
    pub end: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Ramp {
    const NAME: &'static str = "ramp";
    const FLL: Option<&'static str> = Some("Ramp");
    const PIECEWISE_LINEAR: bool = true;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.start), F::lit(self.end), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some(if self.start <= self.end { (self.start, f64::INFINITY) } else { (f64::NEG_INFINITY, self.start) })
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.start, self.end, 0.0, 0.0], 2)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.end, self.end]
    }

    #[cfg(feature = "std")]
    fn fcl(&self) -> Option<Vec<(f64, f64)>> {
        Some(vec![(self.start, 0.0), (self.end, self.h)])
    }

    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        rising_or_falling(self.start, self.end)
    }

}

impl Callable for Ramp {
    /// `start ≠ end`, both in the universe.
    const RULES: Rules = Rules { distinct: &[(0, 1)], located: &[0, 1], ..Rules::NONE };
    const WORDS: &'static str = "a linear ramp from 0 at `start` to the height at `end`";
}

/// Linear from 0 at `start` to `h` at `end`, constant beyond either.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, start: F, end: F, h: F) -> F {
    if start < end {
        if x <= start {
            F::ZERO
        } else if x >= end {
            h
        } else {
            h * (x - start) / (end - start)
        }
    } else if start > end {
        if x >= start {
            F::ZERO
        } else if x <= end {
            h
        } else {
            h * (start - x) / (start - end)
        }
    } else {
        F::ZERO
    }
}

/// Where a rising (`start ≤ end`: right of `start`) or falling (left of
/// `start`) edge from 0 at `start` is positive.
#[cfg(feature = "std")]
pub(super) fn rising_or_falling(start: f64, end: f64) -> Option<Piece> {
    Some(if start <= end {
        Piece { lo: start, hi: f64::INFINITY, lo_closed: false, hi_closed: true }
    } else {
        Piece { lo: f64::NEG_INFINITY, hi: start, lo_closed: true, hi_closed: false }
    })
}

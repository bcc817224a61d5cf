//! The crisp edge `binary(start, direction)` (FuzzyLite 6's `Binary`).

use super::prelude::*;

/// Binary edge: `h` from `start` on towards `direction` (right of `start`,
/// `start` included, if `direction > start`; left of it if `direction <
/// start`), 0 on the other side (FuzzyLite's `Binary`: only the side of
/// `start` that `direction` lies on matters, as FuzzyLite keeps only
/// `±∞`).
///
/// FuzzyLite compares `x` with `start` with its tolerance `macheps =
/// 1e-6` (`Op::isGE`, `Op::isLE`: an `x` less than 10⁻⁶ on the wrong side
/// of `start` still counts); here the comparison is exact, as for every
/// other shape. A `direction` equal to `start` is refused by validation
/// (FuzzyLite makes it NaN: the term is then 0 everywhere).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Binary {
    /// The edge.
    pub start: f64,
    /// A point on the side of `start` where the MF is `h` (≠ `start`).
    pub direction: f64,
    /// Height.
    pub h: f64,
}

impl Binary {
    /// Whether the MF is `h` right of `start` (`direction > start`).
    fn rising(&self) -> bool {
        self.direction > self.start
    }
}

impl Shape for Binary {
    const NAME: &'static str = "binary";
    /// FuzzyLite's `Binary start direction [height]`.
    const FLL: Option<&'static str> = Some("Binary");
    // Constant on both sides of its one jump, which the exact `LMF ≤ UMF`
    // check handles through its one-sided limits (as for `rectangle`).
    const PIECEWISE_LINEAR: bool = true;

    /// `h` if `direction > start` and `x ≥ start`, or `direction < start`
    /// and `x ≤ start`; else 0.
    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        let (start, direction) = (F::lit(self.start), F::lit(self.direction));
        if (direction > start && x >= start) || (direction < start && x <= start) {
            F::lit(self.h)
        } else {
            F::ZERO
        }
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some(if self.rising() {
            (self.start, f64::INFINITY)
        } else {
            (f64::NEG_INFINITY, self.start)
        })
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.start, 0.0, 0.0, 0.0], 1)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.start, self.start]
    }

    /// `[start, ∞)` or `(−∞, start]`: `start` itself has full membership.
    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        Some(if self.rising() {
            Piece { lo: self.start, hi: f64::INFINITY, lo_closed: true, hi_closed: true }
        } else {
            Piece { lo: f64::NEG_INFINITY, hi: self.start, lo_closed: true, hi_closed: true }
        })
    }
    // No FCL form (a vertical edge) and no FOU scaling (a crisp edge has
    // no width to scale): the defaults.
}

impl Callable for Binary {
    /// `direction ≠ start`; `start` in the universe (`direction` only
    /// names a side of `start`: it may lie outside, and FLL import reads
    /// FuzzyLite's `±inf` there).
    const RULES: Rules =
        Rules { distinct: &[(0, 1)], located: &[0], sides: &[(1, 0)], ..Rules::NONE };
    const WORDS: &'static str =
        "a crisp edge: the height from `start` on towards `direction`, 0 on the other side";
}

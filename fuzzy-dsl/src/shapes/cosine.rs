//! The raised cosine `cosine(center, width)` (FuzzyLite's `Cosine`).

use super::prelude::*;

/// Raised cosine `h (1 + cos(2π (x − center) / width)) / 2` on
/// `[center − width/2, center + width/2]` (FuzzyLite's `Cosine`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cosine {
    /// Centre.
    pub center: f64,
    /// Width of the support (> 0).
    pub width: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Cosine {
    const NAME: &'static str = "cosine";
    const FLL: Option<&'static str> = Some("Cosine");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.center), F::lit(self.width), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some((self.center - self.width / 2.0, self.center + self.width / 2.0))
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.center - self.width / 2.0, self.center, self.center + self.width / 2.0, 0.0], 3)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.center, self.center]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        Some(Piece {
            lo: self.center - self.width / 2.0,
            hi: self.center + self.width / 2.0,
            lo_closed: false,
            hi_closed: false,
        })
    }

}

impl Callable for Cosine {
    /// `width > 0`, `center` in the universe.
    const RULES: Rules = Rules { positive: &[1], located: &[0], ..Rules::NONE };
    const WORDS: &'static str = "a raised cosine";
}

/// `h · (1 + cos(2π (x − center) / width)) / 2` on
/// `[center − width/2, center + width/2]`, 0 outside: `h` at the centre,
/// `h/2` at `center ± width/4`.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, center: F, width: F, h: F) -> F {
    if x < center - width / F::lit(2.0) || x > center + width / F::lit(2.0) {
        F::ZERO
    } else {
        h * F::lit(0.5) * (F::ONE + F::cos(F::lit(2.0) / width * F::PI * (x - center)))
    }
}

//! The Π-shape `pi_shape(bottom_left, top_left, top_right, bottom_right)`
//! (FuzzyLite's `PiShape`, MATLAB's `pimf`): an S-shape up on
//! `[bottom_left, top_left]` times a Z-shape down on `[top_right, bottom_right]`.

use super::prelude::*;

/// Π-shape: S-shape up on `[bottom_left, top_left]` times Z-shape down on
/// `[top_right, bottom_right]` (FuzzyLite's `PiShape`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PiShape {
    /// Left foot.
    pub bottom_left: f64,
    /// Left end of the plateau.
    pub top_left: f64,
    /// Right end of the plateau.
    pub top_right: f64,
    /// Right foot.
    pub bottom_right: f64,
    /// Height.
    pub h: f64,
}

impl Shape for PiShape {
    const NAME: &'static str = "pi_shape";
    const FLL: Option<&'static str> = Some("PiShape");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, F::lit(self.bottom_left), F::lit(self.top_left), F::lit(self.top_right), F::lit(self.bottom_right), F::lit(self.h))
    }

    fn support(&self) -> Option<(f64, f64)> {
        Some((self.bottom_left, self.bottom_right))
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.bottom_left, self.top_left, self.top_right, self.bottom_right], 4)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.top_left, self.top_right]
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        Some(Piece {
            lo: self.bottom_left,
            hi: self.bottom_right,
            lo_closed: false,
            hi_closed: self.top_right == self.bottom_right,
        })
    }

}

impl Callable for PiShape {
    /// `bottom_left ≤ top_left ≤ top_right ≤ bottom_right`, the feet distinct, all in the universe.
    const RULES: Rules = Rules {
        order: &[(0, 1), (1, 2), (2, 3)],
        distinct: &[(0, 3)],
        located: &[0, 1, 2, 3],
        ..Rules::NONE
    };
    const WORDS: &'static str = "a smooth Π shape: an S rise and a Z fall";
}

/// `h · S(x; bl, tl) · Z(x; tr, br)` with the unit S- and Z-shapes.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, bl: F, tl: F, tr: F, br: F, h: F) -> F {
    h * super::s_shape::eval(x, bl, tl, F::ONE) * super::z_shape::eval(x, tr, br, F::ONE)
}

//! The Π-shape `pi_shape(bottom_left, top_left, top_right, bottom_right)`
//! (FuzzyLite's `PiShape`, MATLAB's `pimf`): an S-shape up on
//! `[bottom_left, top_left]` times a Z-shape down on `[top_right, bottom_right]`.

use crate::core::Float;

/// `h · S(x; bl, tl) · Z(x; tr, br)` with the unit S- and Z-shapes.
#[inline(always)]
pub(super) fn eval<F: Float>(x: F, bl: F, tl: F, tr: F, br: F, h: F) -> F {
    h * super::s_shape::eval(x, bl, tl, F::ONE) * super::z_shape::eval(x, tr, br, F::ONE)
}

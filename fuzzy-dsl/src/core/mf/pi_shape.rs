//! The Π-shape `pi_shape(bottom_left, top_left, top_right, bottom_right)`
//! (FuzzyLite's `PiShape`, MATLAB's `pimf`): an S-shape up on
//! `[bottom_left, top_left]` times a Z-shape down on `[top_right, bottom_right]`.

/// `h · S(x; bl, tl) · Z(x; tr, br)` with the unit S- and Z-shapes.
#[inline(always)]
pub(super) fn eval(x: f64, bl: f64, tl: f64, tr: f64, br: f64, h: f64) -> f64 {
    h * super::s_shape::eval(x, bl, tl, 1.0) * super::z_shape::eval(x, tr, br, 1.0)
}

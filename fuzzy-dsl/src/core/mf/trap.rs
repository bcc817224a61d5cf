//! The trapezoid `trap(a, b, c, d)` and the unit trapezoid that the triangle
//! shares.

use crate::core::Float;

/// The unit trapezoid: the smaller of the rising and the falling edge,
/// clamped to [0, 1], without branches on `x`. Each slope is a
/// multiplication by its reciprocal `inv_rise = 1 / (b − a)`,
/// `inv_fall = 1 / (d − c)` (see [`super::Mf::slopes`]): generated code folds
/// them at compile time and the interpreter computes them once at load time,
/// so evaluation costs no division and both get the same bits. A zero-width
/// edge (`a == b` or `c == d`) is a shoulder: full membership up to and
/// including the edge point (its infinite reciprocal is never used).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn unit<F: Float>(x: F, a: F, b: F, c: F, d: F, inv_rise: F, inv_fall: F) -> F {
    let rise = if b > a {
        (x - a) * inv_rise
    } else if x >= a {
        F::ONE
    } else {
        F::ZERO
    };
    let fall = if d > c {
        (d - x) * inv_fall
    } else if x <= d {
        F::ONE
    } else {
        F::ZERO
    };
    let m = if rise < fall { rise } else { fall };
    if m >= F::ONE {
        F::ONE
    } else if m > F::ZERO {
        m
    } else {
        F::ZERO
    }
}

/// `h` times the unit trapezoid on `(a, b, c, d)`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn eval<F: Float>(x: F, a: F, b: F, c: F, d: F, h: F, [r, f]: [F; 2]) -> F {
    h * unit(x, a, b, c, d, r, f)
}

/// `[1/(b − a), 1/(d − c)]`.
#[inline(always)]
pub(super) fn slopes<F: Float>(a: F, b: F, c: F, d: F) -> [F; 2] {
    [F::ONE / (b - a), F::ONE / (d - c)]
}

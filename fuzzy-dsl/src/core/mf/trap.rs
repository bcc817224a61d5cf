//! The trapezoid `trap(a, b, c, d)` and the unit trapezoid that the triangle
//! shares.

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
pub(super) fn unit(x: f64, a: f64, b: f64, c: f64, d: f64, inv_rise: f64, inv_fall: f64) -> f64 {
    let rise = if b > a {
        (x - a) * inv_rise
    } else if x >= a {
        1.0
    } else {
        0.0
    };
    let fall = if d > c {
        (d - x) * inv_fall
    } else if x <= d {
        1.0
    } else {
        0.0
    };
    let m = if rise < fall { rise } else { fall };
    if m >= 1.0 {
        1.0
    } else if m > 0.0 {
        m
    } else {
        0.0
    }
}

/// `h` times the unit trapezoid on `(a, b, c, d)`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn eval(x: f64, a: f64, b: f64, c: f64, d: f64, h: f64, [r, f]: [f64; 2]) -> f64 {
    h * unit(x, a, b, c, d, r, f)
}

/// `[1/(b − a), 1/(d − c)]`.
#[inline(always)]
pub(super) fn slopes(a: f64, b: f64, c: f64, d: f64) -> [f64; 2] {
    [1.0 / (b - a), 1.0 / (d - c)]
}

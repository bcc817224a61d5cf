//! `pi_shape(bottom_left, top_left, top_right, bottom_right)`: smooth
//! trapezoid (FuzzyLite's `PiShape`, MATLAB's `pimf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `bottom_left ≤ top_left ≤ top_right ≤ bottom_right`, the feet distinct, all in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "pi_shape",
    params: &["bottom_left", "top_left", "top_right", "bottom_right"],
    order: &[(0, 1), (1, 2), (2, 3)],
    strict: false,
    distinct: &[(0, 3)],
    positive: &[],
    located: &[0, 1, 2, 3],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [bottom_left, top_left, top_right, bottom_right] => {
            Some(It2Set::type1(Mf::PiShape { bottom_left, top_left, top_right, bottom_right, h }))
        }
        _ => None,
    }),
};

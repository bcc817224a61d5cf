//! `sigmoid_difference(left, rising, falling, right)`: the absolute
//! difference of two sigmoids (FuzzyLite's `SigmoidDifference`, MATLAB's
//! `dsigmf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `left ≤ right`, both in the universe; any finite slopes.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "sigmoid_difference",
    params: &["left", "rising", "falling", "right"],
    order: &[(0, 3)],
    strict: false,
    distinct: &[],
    positive: &[],
    located: &[0, 3],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [left, rising, falling, right] => {
            Some(It2Set::type1(Mf::SigmoidDifference { left, rising, falling, right, h }))
        }
        _ => None,
    }),
};

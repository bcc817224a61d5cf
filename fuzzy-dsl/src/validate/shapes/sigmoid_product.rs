//! `sigmoid_product(left, rising, falling, right)`: the product of two
//! sigmoids (FuzzyLite's `SigmoidProduct`, MATLAB's `psigmf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `left ≤ right`, both in the universe; any finite slopes.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "sigmoid_product",
    params: &["left", "rising", "falling", "right"],
    order: &[(0, 3)],
    strict: false,
    distinct: &[],
    positive: &[],
    located: &[0, 3],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [left, rising, falling, right] => {
            Some(It2Set::type1(Mf::SigmoidProduct { left, rising, falling, right, h }))
        }
        _ => None,
    }),
};

//! `sigmoid(inflection, slope)`: the logistic curve (FuzzyLite's `Sigmoid`,
//! MATLAB's `sigmf`); a negative slope falls.

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `inflection` in the universe; any finite slope.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "sigmoid",
    params: &["inflection", "slope"],
    order: &[],
    strict: false,
    distinct: &[],
    positive: &[],
    located: &[0],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [inflection, slope] => Some(It2Set::type1(Mf::Sigmoid { inflection, slope, h })),
        _ => None,
    }),
};

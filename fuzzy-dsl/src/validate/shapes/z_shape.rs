//! `z_shape(start, end)`: a smooth step down (FuzzyLite's `ZShape`, MATLAB's
//! `zmf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `start < end`, both in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "z_shape",
    params: &["start", "end"],
    order: &[(0, 1)],
    strict: true,
    distinct: &[],
    positive: &[],
    located: &[0, 1],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [start, end] => Some(It2Set::type1(Mf::ZShape { start, end, h })),
        _ => None,
    }),
};

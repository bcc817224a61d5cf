//! `s_shape(start, end)`: a smooth step up (FuzzyLite's `SShape`, MATLAB's
//! `smf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `start < end`, both in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "s_shape",
    params: &["start", "end"],
    order: &[(0, 1)],
    strict: true,
    distinct: &[],
    positive: &[],
    located: &[0, 1],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [start, end] => Some(It2Set::type1(Mf::SShape { start, end, h })),
        _ => None,
    }),
};

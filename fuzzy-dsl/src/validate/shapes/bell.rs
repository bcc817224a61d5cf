//! `bell(center, width, slope)`: the generalised bell (FuzzyLite's `Bell`,
//! MATLAB's `gbellmf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `width > 0`, `slope > 0`, `center` in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "bell",
    params: &["center", "width", "slope"],
    order: &[],
    strict: false,
    distinct: &[],
    positive: &[1, 2],
    located: &[0],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [center, width, slope] => Some(It2Set::type1(Mf::Bell { center, width, slope, h })),
        _ => None,
    }),
};

//! `spike(center, width)`: `exp(−|10 (x − center) / width|)` (FuzzyLite's
//! `Spike`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `width > 0`, `center` in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "spike",
    params: &["center", "width"],
    order: &[],
    strict: false,
    distinct: &[],
    positive: &[1],
    located: &[0],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [center, width] => Some(It2Set::type1(Mf::Spike { center, width, h })),
        _ => None,
    }),
};

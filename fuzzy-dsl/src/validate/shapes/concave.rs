//! `concave(inflection, end)`: a concave edge reaching full membership at
//! `end`, half at `inflection` (FuzzyLite's `Concave`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `inflection ≠ end`, both in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "concave",
    params: &["inflection", "end"],
    order: &[],
    strict: false,
    distinct: &[(0, 1)],
    positive: &[],
    located: &[0, 1],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [inflection, end] => Some(It2Set::type1(Mf::Concave { inflection, end, h })),
        _ => None,
    }),
};

//! `cosine(center, width)`: a raised cosine over `width` (FuzzyLite's
//! `Cosine`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `width > 0`, `center` in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "cosine",
    params: &["center", "width"],
    order: &[],
    strict: false,
    distinct: &[],
    positive: &[1],
    located: &[0],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [center, width] => Some(It2Set::type1(Mf::Cosine { center, width, h })),
        _ => None,
    }),
};

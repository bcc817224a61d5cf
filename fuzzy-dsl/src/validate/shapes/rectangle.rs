//! `rectangle(start, end)`: full on `[start, end]` (FuzzyLite's `Rectangle`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `start ≤ end`, both in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "rectangle",
    params: &["start", "end"],
    order: &[(0, 1)],
    strict: false,
    distinct: &[],
    positive: &[],
    located: &[0, 1],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [start, end] => Some(It2Set::type1(Mf::Rectangle { start, end, h })),
        _ => None,
    }),
};

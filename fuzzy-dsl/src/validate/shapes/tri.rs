//! `tri(a, b, c)`: a triangle with feet `a`, `c` and peak `b`.

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `a ≤ b ≤ c`, all in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "tri",
    params: &["a", "b", "c"],
    order: &[(0, 1), (1, 2)],
    strict: false,
    distinct: &[],
    positive: &[],
    located: &[0, 1, 2],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [a, b, c] => Some(It2Set::type1(Mf::Tri { a, b, c, h })),
        _ => None,
    }),
};

//! `trap(a, b, c, d)`: a trapezoid with feet `a`, `d` and plateau `[b, c]`.

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `a ≤ b ≤ c ≤ d`, all in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "trap",
    params: &["a", "b", "c", "d"],
    order: &[(0, 1), (1, 2), (2, 3)],
    strict: false,
    distinct: &[],
    positive: &[],
    located: &[0, 1, 2, 3],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [a, b, c, d] => Some(It2Set::type1(Mf::Trap { a, b, c, d, h })),
        _ => None,
    }),
};

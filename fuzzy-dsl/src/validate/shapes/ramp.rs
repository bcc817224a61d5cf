//! `ramp(start, end)`: 0 at `start`, full at `end`, rising or falling
//! (FuzzyLite's `Ramp`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `start ≠ end`, both in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "ramp",
    params: &["start", "end"],
    order: &[],
    strict: false,
    distinct: &[(0, 1)],
    positive: &[],
    located: &[0, 1],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [start, end] => Some(It2Set::type1(Mf::Ramp { start, end, h })),
        _ => None,
    }),
};

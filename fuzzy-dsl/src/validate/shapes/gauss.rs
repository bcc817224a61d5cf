//! `gauss(mean, sigma)`: a Gaussian.

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `sigma > 0`, `mean` in the universe.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "gauss",
    params: &["mean", "sigma"],
    order: &[],
    strict: false,
    distinct: &[],
    positive: &[1],
    located: &[0],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [mean, sigma] => Some(It2Set::type1(Mf::Gauss { mean, sigma, h })),
        _ => None,
    }),
};

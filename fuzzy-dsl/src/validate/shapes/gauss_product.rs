//! `gauss_product(mean_a, sigma_a, mean_b, sigma_b)`: two Gaussian sides
//! around a plateau (FuzzyLite's `GaussianProduct`, MATLAB's `gauss2mf`).

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// `mean_a ≤ mean_b`, both in the universe; the sigmas positive.
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "gauss_product",
    params: &["mean_a", "sigma_a", "mean_b", "sigma_b"],
    order: &[(0, 2)],
    strict: false,
    distinct: &[],
    positive: &[1, 3],
    located: &[0, 2],
    form: Form::Single,
    build: Build::Numbers(|v, h| match *v {
        [mean_a, sigma_a, mean_b, sigma_b] => {
            Some(It2Set::type1(Mf::GaussProduct { mean_a, sigma_a, mean_b, sigma_b, h }))
        }
        _ => None,
    }),
};

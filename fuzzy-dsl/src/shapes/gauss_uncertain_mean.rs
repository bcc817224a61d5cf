//! `gauss_uncertain_mean(m1, m2, sigma)`: the IT2 Gaussian whose mean is
//! uncertain in `[m1, m2]` (Mendel, *Uncertain Rule-Based Fuzzy Systems*,
//! 2nd ed., §6.3): a plateau upper MF and a valley lower MF.

use super::prelude::*;

/// The `.fzl` constructor (it has no parameters of its own: the call's
/// are the MFs').
#[derive(Debug, Clone, Copy)]
pub struct GaussUncertainMean;

impl Constructor for GaussUncertainMean {
    /// `m1 ≤ m2`, both in the universe; `sigma > 0`.
    const SPEC: ShapeSpec = ShapeSpec {
        keyword: "gauss_uncertain_mean",
        params: &["m1", "m2", "sigma"],
        order: &[(0, 1)],
        strict: false,
        distinct: &[],
        positive: &[2],
        located: &[0, 1],
        sides: &[],
        form: Form::Constructor,
        build: Build::Numbers(|v, h| match *v {
            [m1, m2, sigma] => Some(It2Set {
                upper: Mf::GaussPlateau { m1, m2, sigma, h },
                lower: Mf::GaussValley { m1, m2, sigma, h },
            }),
            _ => None,
        }),
        words: "an IT2 Gaussian with uncertain mean in [`m1`, `m2`] (upper and lower MF from one call)",
        fll: None,
    };
}

//! `gauss_uncertain_sigma(mean, s1, s2)`: the IT2 Gaussian whose standard
//! deviation is uncertain in `[s1, s2]` (Mendel, *Uncertain Rule-Based Fuzzy
//! Systems*, 2nd ed., §6.3): upper MF with `s2`, lower MF with `s1`.

use super::prelude::*;

/// The `.fzl` constructor (it has no parameters of its own: the call's
/// are the MFs').
#[derive(Debug, Clone, Copy)]
pub struct GaussUncertainSigma;

impl Constructor for GaussUncertainSigma {
    /// `0 < s1 < s2`, `mean` in the universe.
    const SPEC: ShapeSpec = ShapeSpec {
        keyword: "gauss_uncertain_sigma",
        params: &["mean", "s1", "s2"],
        order: &[(1, 2)],
        strict: true,
        distinct: &[],
        positive: &[1, 2],
        located: &[0],
        sides: &[],
        form: Form::Constructor,
        build: Build::Numbers(|v, h| match *v {
            [mean, s1, s2] => Some(It2Set {
                upper: Mf::Gauss { mean, sigma: s2, h },
                lower: Mf::Gauss { mean, sigma: s1, h },
            }),
            _ => None,
        }),
        words: "an IT2 Gaussian with uncertain width in [`s1`, `s2`] (upper and lower MF from one call)",
        fll: None,
    };
}

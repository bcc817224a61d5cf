//! Random specs using the rule-condition constructs and the new settings
//! (`random_specs.rs`): the checked-in ones are what the generator makes,
//! and on many more seeds the interpreter never panics and never returns
//! NaN or a value outside the output's universe.
#![allow(clippy::unwrap_used)]

#[path = "random_specs.rs"]
mod random_specs;

use std::path::PathBuf;

use fuzzy_dsl::Spec;
use proptest::prelude::*;

fn checked_in(seed: u64) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("specs/random/r{seed:02}.fzl"))
}

/// The checked-in specs are the generator's output (set
/// `FZL_REGENERATE=1` to rewrite them after changing the generator).
#[test]
fn checked_in_random_specs_are_up_to_date() {
    for seed in 0..random_specs::COUNT {
        let text = random_specs::spec(seed, &format!("r{seed:02}"));
        let path = checked_in(seed);
        if std::env::var_os("FZL_REGENERATE").is_some() {
            std::fs::write(&path, &text).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert_eq!(on_disk, text, "{} is stale: run with FZL_REGENERATE=1", path.display());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_specs_never_give_nan(seed in any::<u64>(), xs in prop::collection::vec(-5.0f64..5.0, 3), special in 0usize..4) {
        let text = random_specs::spec(seed, "r");
        let spec = Spec::from_source("r.fzl", &text).unwrap();
        let n = spec.model().inputs.len();
        let mut inputs: Vec<f64> = xs[..n].to_vec();
        inputs[0] = [inputs[0], f64::NAN, f64::INFINITY, -0.0][special];
        let y = spec.eval_interval(&inputs).unwrap();
        for (out, v) in y.iter().zip(&spec.model().outputs) {
            let u = v.universe;
            // A weighted mean of the samples can leave the universe by rounding only.
            let tol = 1e-12 * (u.hi - u.lo);
            prop_assert!(out.lo <= out.hi, "{text}\n{inputs:?}: {out:?}");
            prop_assert!(out.lo >= u.lo - tol && out.hi <= u.hi + tol, "{text}\n{inputs:?}: {out:?}");
        }
    }
}

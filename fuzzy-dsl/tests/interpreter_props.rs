//! The interpreter never panics and never returns NaN: any f64 inputs (NaN,
//! ±∞, subnormals, huge values) on the paper specs under every inference
//! configuration, and random valid specs made by perturbing the paper
//! specs' numbers.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::{TNorm, TrAlgorithm};
use fuzzy_dsl::model::TypeReduction;
use proptest::prelude::*;

fn paper(name: &str) -> Spec {
    Spec::from_file(format!("{}/../specs/{name}.fzl", env!("CARGO_MANIFEST_DIR")))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Every configuration of a spec: 2 t-norms × 2 methods × 5 algorithms.
fn configurations(base: &Spec) -> Vec<Spec> {
    let mut out = Vec::new();
    for t in [TNorm::Min, TNorm::Product] {
        for m in [TypeReduction::CentreOfSets, TypeReduction::Centroid] {
            for a in TrAlgorithm::ALL {
                let mut s = base.model().settings;
                s.t_norm = t;
                s.type_reduction = m;
                s.algorithm = a;
                s.resolution = 51;
                out.push(base.clone().with_settings(s));
            }
        }
    }
    out
}

fn any_input() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::MIN_POSITIVE / 2.0),
        1 => Just(-0.0),
        1 => any::<f64>(),
    ]
}

/// Outputs are finite and inside their universes; exact algorithms give
/// `y_l ≤ y_r` inside the universe too.
fn check_outputs(spec: &Spec, x: &[f64]) -> Result<(), TestCaseError> {
    let ys = spec.eval_interval(x).unwrap();
    for (y, v) in ys.iter().zip(&spec.model().outputs) {
        let u = v.universe;
        let c = y.midpoint();
        prop_assert!(c.is_finite(), "{}: {x:?} → {y:?}", spec.model().name);
        let exact = matches!(
            spec.model().settings.algorithm,
            TrAlgorithm::Km | TrAlgorithm::Ekm | TrAlgorithm::Eiasc | TrAlgorithm::Exhaustive
        );
        if exact {
            let eps = 1e-9 * (u.hi - u.lo);
            prop_assert!(y.lo <= y.hi + eps, "{x:?} → {y:?}");
            prop_assert!(y.lo >= u.lo - eps && y.hi <= u.hi + eps, "{x:?} → {y:?} outside {u:?}");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn paper_specs_any_inputs_every_configuration(a in any_input(), b in any_input()) {
        thread_local! {
            static SPECS: Vec<Spec> = {
                let mut v = configurations(&paper("flc_rt"));
                v.extend(configurations(&paper("flc_ro")));
                v
            };
        }
        SPECS.with(|specs| {
            for spec in specs {
                check_outputs(spec, &[a, b])?;
            }
            Ok::<(), TestCaseError>(())
        })?;
    }
}

/// Scale one or two numbers of the spec text (xorshift-driven, so the
/// run is reproducible); whatever still validates must evaluate, at any
/// input, without panicking and to a finite value. At least a tenth of the
/// variants must validate, or the test would prove nothing.
#[test]
fn perturbed_paper_specs() {
    let src =
        std::fs::read_to_string(format!("{}/../specs/flc_ro.fzl", env!("CARGO_MANIFEST_DIR")))
            .unwrap();
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let specials = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e300, 0.25, -1.0];
    let (mut valid, total) = (0, 400);
    for _ in 0..total {
        // Perturb one or two numbers by a factor in [0.8, 1.2).
        let n_numbers = src.split_inclusive(|c: char| !(c.is_ascii_digit() || c == '.')).count();
        let picks = [next() as usize % n_numbers, next() as usize % n_numbers];
        let mut out = String::with_capacity(src.len());
        for (i, tok) in src.split_inclusive(|c: char| !(c.is_ascii_digit() || c == '.')).enumerate()
        {
            let digits = tok.trim_end_matches(|c: char| !(c.is_ascii_digit() || c == '.'));
            match digits.parse::<f64>() {
                Ok(v) if picks.contains(&i) => {
                    let f = 0.8 + (next() % 400) as f64 / 1000.0;
                    out.push_str(&format!("{}", v * f));
                    out.push_str(&tok[digits.len()..]);
                }
                _ => out.push_str(tok),
            }
        }
        let Ok(spec) = Spec::from_source("perturbed.fzl", &out) else { continue };
        valid += 1;
        for s in configurations(&spec).iter().step_by(3) {
            for _ in 0..4 {
                let x = [specials[(next() % 8) as usize], (next() % 1000) as f64 / 100.0 - 5.0];
                check_outputs(s, &x).unwrap();
                check_outputs(s, &[x[1], x[0]]).unwrap();
            }
        }
    }
    eprintln!("{valid} of {total} perturbed specs validated");
    assert!(valid * 10 >= total, "only {valid} of {total} variants validated");
}

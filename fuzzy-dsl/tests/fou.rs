//! The FOU transform (`fuzzy_dsl::transform::fou`) against hand-computed
//! parameters for each supported MF kind, the scale-0 and scale-1 identities,
//! the clamp above 1 and the refused shapes.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::{It2Set, Mf, Universe};
use fuzzy_dsl::transform::fou::{FouError, scale_model, scale_set, scale_source, scale_spec};

const U: Universe = Universe { lo: 0.0, hi: 6.0 };

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn triangle_lower_feet_and_height_move_linearly() {
    // flc_rt's d_rt.M: upper tri(0.1, 0.6, 1.5), lower tri(0.2, 0.6, 1.3) h 0.8.
    let m = It2Set {
        upper: Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 1.0 },
        lower: Mf::Tri { a: 0.2, b: 0.6, c: 1.3, h: 0.8 },
    };
    // s = 0.25: a = 0.1 + 0.25·0.1 = 0.125, c = 1.5 − 0.25·0.2 = 1.45, h = 0.95.
    let Mf::Tri { a, b, c, h } = scale_set(&m, 0.25, U).unwrap().lower else { panic!() };
    assert!(close(a, 0.125) && close(b, 0.6) && close(c, 1.45) && close(h, 0.95));
    // s = 2: a = 0.3, c = 1.1, h = 0.6; the UMF is untouched.
    let s2 = scale_set(&m, 2.0, U).unwrap();
    assert_eq!(s2.upper, m.upper);
    let Mf::Tri { a, b, c, h } = s2.lower else { panic!() };
    assert!(close(a, 0.3) && close(b, 0.6) && close(c, 1.1) && close(h, 0.6));
}

#[test]
fn trapezoid_clamps_where_the_lower_foot_meets_the_plateau() {
    // d_rt.S: upper trap(0, 0, 0.05, 0.3), lower trap(0, 0, 0.05, 0.2) h 0.8.
    let m = It2Set {
        upper: Mf::Trap { a: 0.0, b: 0.0, c: 0.05, d: 0.3, h: 1.0 },
        lower: Mf::Trap { a: 0.0, b: 0.0, c: 0.05, d: 0.2, h: 0.8 },
    };
    // s = 2: d = 0.3 − 2·0.1 = 0.1, h = 0.6.
    let Mf::Trap { d, h, .. } = scale_set(&m, 2.0, U).unwrap().lower else { panic!() };
    assert!(close(d, 0.1) && close(h, 0.6));
    // d reaches c = 0.05 at s = 2.5 (h would reach 0 only at s = 5): s = 10
    // clamps there.
    let Mf::Trap { c, d, h, .. } = scale_set(&m, 10.0, U).unwrap().lower else { panic!() };
    assert!((d - 0.05).abs() < 1e-9 && c <= d, "d = {d}");
    assert!((h - 0.5).abs() < 1e-9, "h = {h} (1 − 2.5·0.2)");
    // A huge scale clamps at the same point.
    let Mf::Trap { d, .. } = scale_set(&m, 1e300, U).unwrap().lower else { panic!() };
    assert!((d - 0.05).abs() < 1e-9, "d = {d}");
}

#[test]
fn triangle_clamps_where_the_height_would_vanish() {
    // Feet far from meeting; height 0.8 → 0 at s = 5.
    let m = It2Set {
        upper: Mf::Tri { a: 0.0, b: 3.0, c: 6.0, h: 1.0 },
        lower: Mf::Tri { a: 0.1, b: 3.0, c: 5.9, h: 0.8 },
    };
    let Mf::Tri { a, h, .. } = scale_set(&m, 100.0, U).unwrap().lower else { panic!() };
    assert!(h > 0.0 && h < 1e-9, "h = {h}");
    assert!((a - 0.5).abs() < 1e-9, "a = {a}");
}

#[test]
fn mixed_tri_trap_pair_gives_a_trapezoid_lower() {
    let m = It2Set {
        upper: Mf::Tri { a: 0.0, b: 1.0, c: 2.0, h: 1.0 },
        lower: Mf::Trap { a: 0.4, b: 0.9, c: 1.1, d: 1.6, h: 0.8 },
    };
    // Upper as trap (0, 1, 1, 2); s = 0.5: (0.2, 0.95, 1.05, 1.8), h 0.9.
    let Mf::Trap { a, b, c, d, h } = scale_set(&m, 0.5, U).unwrap().lower else { panic!() };
    assert!(close(a, 0.2) && close(b, 0.95) && close(c, 1.05) && close(d, 1.8) && close(h, 0.9));
    assert!(scale_set(&m, 0.0, U).unwrap().is_type1());
}

#[test]
fn gaussian_sigma_spread_scales_the_lower_sigma_and_height() {
    let m = It2Set {
        upper: Mf::Gauss { mean: 2.0, sigma: 0.5, h: 1.0 },
        lower: Mf::Gauss { mean: 2.0, sigma: 0.3, h: 0.9 },
    };
    // s = 0.5: σ = 0.4, h = 0.95; s = 2: σ = 0.1, h = 0.8.
    let Mf::Gauss { mean, sigma, h } = scale_set(&m, 0.5, U).unwrap().lower else { panic!() };
    assert!(mean == 2.0 && close(sigma, 0.4) && close(h, 0.95));
    let Mf::Gauss { sigma, h, .. } = scale_set(&m, 2.0, U).unwrap().lower else { panic!() };
    assert!(close(sigma, 0.1) && close(h, 0.8));
    // σ reaches 0 at s = 2.5: s = 3 clamps just short of it.
    let Mf::Gauss { sigma, .. } = scale_set(&m, 3.0, U).unwrap().lower else { panic!() };
    assert!(sigma > 0.0 && sigma < 1e-9);
}

#[test]
fn gaussian_mean_spread_scales_about_the_centre() {
    let set = |m1, m2| It2Set {
        upper: Mf::GaussPlateau { m1, m2, sigma: 0.4, h: 1.0 },
        lower: Mf::GaussValley { m1, m2, sigma: 0.4, h: 1.0 },
    };
    // [2, 3] about 2.5: s = 0.5 → [2.25, 2.75], s = 2 → [1.5, 3.5].
    assert_eq!(scale_set(&set(2.0, 3.0), 0.5, U).unwrap(), set(2.25, 2.75));
    assert_eq!(scale_set(&set(2.0, 3.0), 2.0, U).unwrap(), set(1.5, 3.5));
    // The spread stops at the universe: centre 5.5, room 0.5 → [5, 6].
    assert_eq!(scale_set(&set(5.25, 5.75), 4.0, U).unwrap(), set(5.0, 6.0));
    let t1 = scale_set(&set(2.0, 3.0), 0.0, U).unwrap();
    assert_eq!(t1, It2Set::type1(Mf::Gauss { mean: 2.5, sigma: 0.4, h: 1.0 }));
}

const DEMO: &str = r#"controller demo {
    input e [-1, 1] {
        // comment kept
        N = tri(-1, -1, 0.5) lower tri(-1, -1, 0.2) height 0.6;
        Z = gauss_uncertain_sigma(0, 0.2, 0.4);
        P = gauss_uncertain_mean(0.4, 0.8, 0.2);
        Q = bell(0.5, 0.2, 2);
    }
    output u [-1, 1] {
        L = trap(-1, -1, -0.5, 0) lower trap(-1, -1, -0.6, -0.2) height 0.9;
        H = tri(0, 1, 1) lower tri(0.3, 1, 1) height 0.7;
    }
    rules {
        if e is N then u is H;
        if e is Z then u is L;
        if e is P then u is L;
        if e is Q then u is H;
    }
}
"#;

#[test]
fn scale_zero_is_type1_and_scale_one_is_identical() {
    let spec = Spec::from_source("demo.fzl", DEMO).unwrap();
    let t1 = scale_spec(&spec, 0.0).unwrap();
    let m = t1.model();
    assert!(m.inputs.iter().chain(&m.outputs).flat_map(|v| &v.terms).all(|t| t.set.is_type1()));
    let same = scale_spec(&spec, 1.0).unwrap();
    assert_eq!(same.model(), spec.model());
    for i in 0..=40 {
        let x = -1.0 + 0.05 * f64::from(i);
        let (a, b) = (spec.eval_interval(&[x]).unwrap(), same.eval_interval(&[x]).unwrap());
        assert_eq!((a[0].lo.to_bits(), a[0].hi.to_bits()), (b[0].lo.to_bits(), b[0].hi.to_bits()));
    }
    // The type-1 twin's interval collapses to a point everywhere.
    for x in [-0.9, -0.3, 0.1, 0.6] {
        let y = t1.eval_interval(&[x]).unwrap()[0];
        assert!((y.hi - y.lo).abs() < 1e-12, "x = {x}: {y:?}");
    }
}

#[test]
fn the_text_output_reads_back_as_the_scaled_model() {
    for s in [0.0, 0.25, 0.5, 2.0] {
        let text = scale_source("demo.fzl", DEMO, s).unwrap();
        assert!(text.contains("// comment kept"));
        let back = Spec::from_source("scaled.fzl", &text).unwrap();
        let model = scale_model(Spec::from_source("d", DEMO).unwrap().model(), s).unwrap();
        let sets = |m: &fuzzy_dsl::Model| {
            m.inputs
                .iter()
                .chain(&m.outputs)
                .flat_map(|v| v.terms.iter().map(|t| t.set))
                .collect::<Vec<_>>()
        };
        assert_eq!(sets(back.model()), sets(&model), "scale {s}");
    }
    // Hand-checked text at 0.5: N's lower is tri(-1, -1, 0.35) height 0.8.
    let half = scale_source("demo.fzl", DEMO, 0.5).unwrap();
    assert!(half.contains("tri(-1, -1, 0.35) height 0.8"), "{half}");
    // Scale 1 gives the text back (already canonical but for the layout).
    let one = scale_source("demo.fzl", DEMO, 1.0).unwrap();
    assert_eq!(one, fuzzy_dsl::format::format(DEMO).unwrap());
}

#[test]
fn unsupported_it2_shapes_are_refused_at_their_line() {
    let src = "controller b {
    input e [0, 1] { A = bell(0.5, 0.3, 2) lower bell(0.5, 0.2, 2) height 0.8; }
    output u [0, 1] { L = tri(0, 0, 1); }
    rules { if e is A then u is L; }
}";
    let spec = Spec::from_source("b.fzl", src).unwrap();
    let err = scale_spec(&spec, 0.5).unwrap_err();
    let FouError::Unsupported { ref term, location, .. } = err else { panic!("{err:?}") };
    assert_eq!((term.as_str(), location.line, location.col), ("A", 2, 22));
    assert!(err.to_string().starts_with("2:22: term `A` of `e`"), "{err}");
    // Scale 1 is always the spec itself.
    assert!(scale_spec(&spec, 1.0).is_ok());
    assert!(matches!(scale_spec(&spec, -1.0), Err(FouError::Scale(_))));
    assert!(matches!(scale_spec(&spec, f64::NAN), Err(FouError::Scale(_))));
}

#[test]
fn the_paper_specs_scale_at_every_study_scale() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../specs/");
    for f in ["flc_rt.fzl", "flc_ro.fzl"] {
        let spec = Spec::from_file(format!("{dir}{f}")).unwrap();
        for s in [0.0, 0.25, 0.5, 1.0, 2.0] {
            let m = scale_model(spec.model(), s).unwrap();
            for t in m.inputs.iter().chain(&m.outputs).flat_map(|v| &v.terms) {
                for k in 0..=200 {
                    let x = -4.0 + 0.05 * f64::from(k);
                    let mu = t.set.eval(x);
                    assert!(mu.lo <= mu.hi + 1e-12, "{f} {} at {x}, scale {s}", t.name);
                }
            }
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// Any scale (negative, huge, NaN, infinite) on the paper specs is a
    /// typed error or a spec whose lower MFs stay under the upper ones; the
    /// text form reads back. Never a panic.
    #[test]
    fn any_scale_is_an_error_or_a_valid_spec(
        s in proptest::prop_oneof![
            proptest::num::f64::ANY,
            0.0..10.0f64,
        ]
    ) {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../specs/flc_ro.fzl");
        let source = std::fs::read_to_string(path).unwrap();
        match scale_source("flc_ro.fzl", &source, s) {
            Ok(text) => {
                let spec = Spec::from_source("scaled.fzl", &text).unwrap();
                for t in spec.model().inputs.iter().chain(&spec.model().outputs).flat_map(|v| &v.terms) {
                    for k in 0..=100 {
                        let x = -4.0 + 0.08 * f64::from(k);
                        let mu = t.set.eval(x);
                        proptest::prop_assert!(mu.lo <= mu.hi + 1e-12);
                    }
                }
            }
            Err(e) => proptest::prop_assert!(!(s.is_finite() && s >= 0.0), "scale {s}: {e}"),
        }
    }

    /// Arbitrary text is an `Invalid` error, never a panic.
    #[test]
    fn arbitrary_text_does_not_panic(text in "\\PC{0,200}", s in 0.0..3.0f64) {
        let _ = scale_source("x.fzl", &text, s);
    }
}

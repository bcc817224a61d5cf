//! Unit tests of the generator on hand-built models (the front end is
//! exercised by the workspace tests).

#![allow(clippy::unwrap_used)]

use super::*;
use crate::core::{It2Set, Mf, Universe};
use crate::core::{TNorm, TrAlgorithm};
use crate::model::{Antecedent, Location, Rule, Settings, Term, Variable};
use crate::validate::settings::apply_text as apply_setting;

fn tri(a: f64, b: f64, c: f64) -> It2Set {
    It2Set {
        upper: Mf::Tri { a, b, c, h: 1.0 },
        lower: Mf::Tri { a: (a + b) / 2.0, b, c: (b + c) / 2.0, h: 0.8 },
    }
}

fn var(name: &str, lo: f64, hi: f64, terms: &[(&str, It2Set)]) -> Variable {
    Variable {
        name: name.into(),
        universe: Universe::new(lo, hi),
        unit: Some("m".into()),
        terms: terms
            .iter()
            .map(|(n, s)| Term {
                name: (*n).into(),
                set: *s,
                source: "tri(…)".into(),
                location: Location { line: 2, col: 3 },
            })
            .collect(),
        default: None,
        location: Location { line: 1, col: 1 },
    }
}

pub(crate) fn model() -> Model {
    let x = var("x", 0.0, 1.0, &[("A", tri(-1.0, 0.0, 1.0)), ("B", tri(0.0, 1.0, 2.0))]);
    let e = var("type", -1.0, 1.0, &[("N", tri(-2.0, -1.0, 1.0)), ("P", tri(-1.0, 1.0, 2.0))]);
    let y = var("y", 0.0, 1.0, &[("L", tri(-0.5, 0.0, 0.5)), ("H", tri(0.5, 1.0, 1.5))]);
    let rule = |a: Vec<(usize, usize)>, t: usize, w: f64| Rule {
        antecedent: Antecedent::all(&a).unwrap(),
        consequents: vec![(0, t)],
        weight: w,
        text: "if … then …".into(),
        location: Location { line: 9, col: 5 },
    };
    Model {
        name: "demo".into(),
        settings: Settings::default(),
        inputs: vec![x, e],
        outputs: vec![y],
        rules: vec![
            rule(vec![(0, 0), (1, 1)], 0, 1.0),
            rule(vec![(0, 1)], 1, 0.5),
            rule(vec![(1, 0), (0, 1)], 0, 1.0),
        ],
    }
}

#[test]
fn generates_parseable_documented_code() {
    let code = generate_pretty(&model(), &Options::new("Demo").spec_path("demo.fzl")).unwrap();
    assert!(code.contains("pub struct Demo;"), "{code}");
    assert!(code.contains("pub fn infer(x: f64, r#type: f64) -> DemoOutput"), "{code}");
    assert!(code.contains("pub fn infer_batch(x: &[f64], r#type: &[f64], out: &mut [DemoOutput])"));
    assert!(code.contains("/// Rule 2 (demo.fzl:9:5): if … then …"), "{code}");
    assert!(code.contains(".scale(0.5f64)"), "{code}");
    assert!(code.contains("fz::accumulate_sum(&mut acc[0], __f_3);"), "{code}");
}

#[test]
fn centroid_embeds_the_samples() {
    let mut m = model();
    apply_setting(&mut m.settings, "type_reduction", "centroid").unwrap();
    apply_setting(&mut m.settings, "resolution", "11").unwrap();
    let code = generate_pretty(&m, &Options::new("Demo")).unwrap();
    assert!(code.contains("static __Y: [f64; 11]"), "{code}");
    assert!(code.contains("fz::accumulate_max"), "{code}");
}

#[test]
fn rejects_reserved_and_bad_names() {
    let mut m = model();
    m.inputs[0].name = "__mu_0".into();
    let e = generate(&m, &Options::new("Demo")).unwrap_err();
    assert!(matches!(&e, CodegenError::BadName { name, .. } if name == "__mu_0"), "{e}");
    let mut m = model();
    m.outputs[0].name = "self".into();
    let e = generate(&m, &Options::new("Demo")).unwrap_err();
    assert_eq!(e.to_string(), "output `self` cannot be a Rust identifier");
    let e = generate(&model(), &Options::new("3D")).unwrap_err();
    assert!(matches!(&e, CodegenError::BadName { name, .. } if name == "3D"), "{e}");
    let mut m = model();
    m.rules[0].antecedent = Antecedent::is(5, 0);
    let e = generate(&m, &Options::new("Demo")).unwrap_err();
    assert!(matches!(e, CodegenError::BadReference { rule: 1 }), "{e}");
}

#[test]
fn overrides_are_checked() {
    use crate::validate::settings::SettingError;
    let mut s = Settings::default();
    assert!(apply_setting(&mut s, "and", "product").is_ok());
    assert_eq!(s.t_norm, TNorm::Product);
    assert!(apply_setting(&mut s, "algorithm", "wu_mendel").is_ok());
    assert_eq!(s.algorithm, TrAlgorithm::WuMendel);
    assert_eq!(
        apply_setting(&mut s, "resolution", "1"),
        Err(SettingError::Resolution { shown: "1".into() })
    );
    // The cap is the validator's, for overrides too.
    assert!(apply_setting(&mut s, "resolution", "1000000").is_ok());
    assert!(apply_setting(&mut s, "resolution", "1000001").is_err());
    assert_eq!(
        apply_setting(&mut s, "colour", "red"),
        Err(SettingError::UnknownSetting { name: "colour".into() })
    );
}

/// Every shape of the registry reaches generated code as its core variant.
#[test]
fn every_shape_generates() {
    let src = "controller c {
        input x [0, 4] {
            A = bell(2, 1, 2); B = ramp(0, 4); C = rectangle(0, 4); D = sigmoid(2, -3);
            E = spike(2, 1); F = cosine(2, 4); G = s_shape(0, 4); H = z_shape(0, 4);
            I = concave(1, 3); J = pi_shape(0, 1, 2, 4); K = gauss_product(1, 0.5, 3, 1);
            M = sigmoid_product(1, 4, -4, 3); N = sigmoid_difference(1, 4, 4, 3);
        }
        output y [0, 1] { L = tri(0, 0, 1); }
        rules { if x is A then y is L; if x is B then y is L; if x is C then y is L;
                if x is D then y is L; if x is E then y is L; if x is F then y is L;
                if x is G then y is L; if x is H then y is L; if x is I then y is L;
                if x is J then y is L; if x is K then y is L; if x is M then y is L;
                if x is N then y is L; }
    }";
    let model = crate::validate::check("c.fzl", src).unwrap().model;
    let code = generate_pretty(&model, &Options::new("C")).unwrap();
    let code = code.split_whitespace().collect::<Vec<_>>().join(" ");
    for variant in [
        "fz::Mf::Bell { center: 2.0f64, width: 1.0f64, slope: 2.0f64, h: 1.0f64, }",
        "fz::Mf::Ramp { start: 0.0f64, end: 4.0f64, h: 1.0f64, }",
        "fz::Mf::Rectangle { start: 0.0f64, end: 4.0f64, h: 1.0f64, }",
        "fz::Mf::Sigmoid { inflection: 2.0f64, slope: -3.0f64, h: 1.0f64, }",
        "fz::Mf::Spike { center: 2.0f64, width: 1.0f64, h: 1.0f64, }",
        "fz::Mf::Cosine { center: 2.0f64, width: 4.0f64, h: 1.0f64, }",
        "fz::Mf::SShape { start: 0.0f64, end: 4.0f64, h: 1.0f64, }",
        "fz::Mf::ZShape { start: 0.0f64, end: 4.0f64, h: 1.0f64, }",
        "fz::Mf::Concave { inflection: 1.0f64, end: 3.0f64, h: 1.0f64, }",
        "fz::Mf::PiShape { bottom_left: 0.0f64, top_left: 1.0f64, top_right: 2.0f64, bottom_right: 4.0f64, h: 1.0f64, }",
        "fz::Mf::GaussProduct { mean_a: 1.0f64, sigma_a: 0.5f64, mean_b: 3.0f64, sigma_b: 1.0f64, h: 1.0f64, }",
        "fz::Mf::SigmoidProduct { left: 1.0f64, rising: 4.0f64, falling: -4.0f64, right: 3.0f64, h: 1.0f64, }",
        "fz::Mf::SigmoidDifference { left: 1.0f64, rising: 4.0f64, falling: 4.0f64, right: 3.0f64, h: 1.0f64, }",
    ] {
        assert!(code.contains(variant), "{variant} missing from\n{code}");
    }
}

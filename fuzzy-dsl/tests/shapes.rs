//! The FuzzyLite shapes (`bell`, `ramp`, `rectangle`, `sigmoid`, `spike`,
//! `cosine`, `s_shape`, `z_shape`, `concave`, `pi_shape`, `gauss_product`,
//! `sigmoid_product`, `sigmoid_difference`): values at their characteristic points
//! (centre, inflection, feet, half-height points), computed by hand from
//! FuzzyLite's formulas, and their parameter checks.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::core::Mf;
use fuzzy_dsl::validate::check;

#[track_caller]
fn near(got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-15 * want.abs().max(1.0), "got {got}, want {want}");
}

/// `(x, μ(x))` pairs of one MF.
#[track_caller]
fn values(m: Mf, pairs: &[(f64, f64)]) {
    for &(x, want) in pairs {
        let got = m.eval(x);
        assert!(
            (got - want).abs() <= 1e-15 * want.abs().max(1.0),
            "{m:?} at {x}: got {got}, want {want}"
        );
    }
    assert_eq!(m.eval(f64::NAN), 0.0, "{m:?} at NaN");
}

#[test]
fn bell() {
    // 1 / (1 + |x/2|^6): 1 at the centre, 1/2 at ±width, 1/65 at 2·width.
    let m = Mf::Bell { center: 0.0, width: 2.0, slope: 3.0, h: 1.0 };
    values(m, &[(0.0, 1.0), (2.0, 0.5), (-2.0, 0.5), (4.0, 1.0 / 65.0), (-1.0, 64.0 / 65.0)]);
    values(Mf::Bell { center: 1.0, width: 1.0, slope: 1.0, h: 0.5 }, &[(1.0, 0.5), (2.0, 0.25)]);
}

#[test]
fn ramp() {
    let up = Mf::Ramp { start: 1.0, end: 3.0, h: 1.0 };
    values(up, &[(0.0, 0.0), (1.0, 0.0), (1.5, 0.25), (2.0, 0.5), (3.0, 1.0), (9.0, 1.0)]);
    let down = Mf::Ramp { start: 3.0, end: 1.0, h: 0.8 };
    values(down, &[(4.0, 0.0), (3.0, 0.0), (2.0, 0.4), (1.0, 0.8), (-9.0, 0.8)]);
}

#[test]
fn rectangle() {
    let m = Mf::Rectangle { start: 1.0, end: 2.0, h: 1.0 };
    values(m, &[(0.999, 0.0), (1.0, 1.0), (1.5, 1.0), (2.0, 1.0), (2.001, 0.0)]);
}

#[test]
fn sigmoid() {
    // 1 / (1 + e^{−2x}): 1/2 at the inflection; at x = ln(3)/2, e^{−2x} = 1/3.
    let x = 3f64.ln() / 2.0;
    values(Mf::Sigmoid { inflection: 0.0, slope: 2.0, h: 1.0 }, &[(0.0, 0.5), (x, 0.75)]);
    values(Mf::Sigmoid { inflection: 0.0, slope: -2.0, h: 1.0 }, &[(0.0, 0.5), (x, 0.25)]);
    values(Mf::Sigmoid { inflection: 1.0, slope: 4.0, h: 0.5 }, &[(1.0, 0.25)]);
}

#[test]
fn spike() {
    // exp(−|10 x / 2|) = exp(−5|x|).
    let m = Mf::Spike { center: 0.0, width: 2.0, h: 1.0 };
    values(
        m,
        &[(0.0, 1.0), (0.2, (-1.0f64).exp()), (-0.2, (-1.0f64).exp()), (1.0, (-5.0f64).exp())],
    );
}

#[test]
fn cosine() {
    // (1 + cos(πx/2)) / 2 on [−2, 2]: 1, 1/2 at ±1, 0 at the feet.
    let m = Mf::Cosine { center: 0.0, width: 4.0, h: 1.0 };
    values(m, &[(0.0, 1.0), (-2.5, 0.0), (2.5, 0.0)]);
    near(m.eval(1.0), 0.5);
    near(m.eval(-1.0), 0.5);
    assert!(m.eval(2.0).abs() < 1e-16 && m.eval(-2.0).abs() < 1e-16);
}

#[test]
fn s_and_z_shapes() {
    // On [0, 4]: 2(x/4)² up to 2, 1 − 2((x − 4)/4)² after.
    let s = Mf::SShape { start: 0.0, end: 4.0, h: 1.0 };
    values(
        s,
        &[(-1.0, 0.0), (0.0, 0.0), (1.0, 0.125), (2.0, 0.5), (3.0, 0.875), (4.0, 1.0), (5.0, 1.0)],
    );
    let z = Mf::ZShape { start: 0.0, end: 4.0, h: 1.0 };
    values(
        z,
        &[(-1.0, 1.0), (0.0, 1.0), (1.0, 0.875), (2.0, 0.5), (3.0, 0.125), (4.0, 0.0), (5.0, 0.0)],
    );
}

#[test]
fn concave() {
    // Increasing: 2 / (6 − x) left of 4; decreasing: 2 / x right of 2.
    let up = Mf::Concave { inflection: 2.0, end: 4.0, h: 1.0 };
    values(up, &[(0.0, 1.0 / 3.0), (2.0, 0.5), (3.0, 2.0 / 3.0), (4.0, 1.0), (9.0, 1.0)]);
    let down = Mf::Concave { inflection: 4.0, end: 2.0, h: 1.0 };
    values(down, &[(6.0, 1.0 / 3.0), (4.0, 0.5), (2.0, 1.0), (-9.0, 1.0)]);
}

#[test]
fn pi_shape() {
    // S up on [0, 2], plateau to 4, Z down on [4, 6].
    let m =
        Mf::PiShape { bottom_left: 0.0, top_left: 2.0, top_right: 4.0, bottom_right: 6.0, h: 1.0 };
    values(
        m,
        &[
            (-1.0, 0.0),
            (0.0, 0.0),
            (1.0, 0.5),
            (1.5, 0.875),
            (3.0, 1.0),
            (4.5, 0.875),
            (5.0, 0.5),
            (5.5, 0.125),
            (6.0, 0.0),
        ],
    );
}

#[test]
fn gauss_product() {
    // exp(−x²/2) left of 1 shifted, 1 on [1, 3], exp(−(x − 3)²/8) right of 3.
    let m = Mf::GaussProduct { mean_a: 1.0, sigma_a: 1.0, mean_b: 3.0, sigma_b: 2.0, h: 1.0 };
    let e = (-0.5f64).exp();
    values(m, &[(0.0, e), (1.0, 1.0), (2.0, 1.0), (3.0, 1.0), (5.0, e)]);
}

#[test]
fn sigmoid_product_and_difference() {
    let (e4, e8) = ((-4.0f64).exp(), (-8.0f64).exp());
    // (1 + e^{−2x})(1 + e^{2(x − 4)}) in the denominator.
    let p = Mf::SigmoidProduct { left: 0.0, rising: 2.0, falling: -2.0, right: 4.0, h: 1.0 };
    values(p, &[(0.0, 1.0 / (2.0 * (1.0 + e8))), (2.0, 1.0 / ((1.0 + e4) * (1.0 + e4)))]);
    // σ(2x) − σ(2(x − 4)): tanh(2) at the midpoint, 1/2 − 1/(1 + e⁸) at 0.
    let d = Mf::SigmoidDifference { left: 0.0, rising: 2.0, falling: 2.0, right: 4.0, h: 1.0 };
    near(d.eval(2.0), 2f64.tanh());
    near(d.eval(0.0), 0.5 - 1.0 / (1.0 + 8f64.exp()));
    near(d.eval(4.0), 0.5 - 1.0 / (1.0 + 8f64.exp()));
}

/// The spec's terms parse into the MFs above, under their FuzzyLite
/// parameter order.
#[test]
fn keywords_build_the_shapes() {
    let src = "controller c {
        input x [0, 4] {
            A = bell(2, 1, 2); B = ramp(0, 4); C = ramp(4, 0); D = rectangle(1, 3);
            E = sigmoid(2, -3) height 0.5; F = spike(2, 1); G = cosine(2, 4);
            H = s_shape(0, 4); I = z_shape(0, 4) lower z_shape(0, 3);
            J = concave(1, 3); K = pi_shape(0, 1, 2, 4); M = gauss_product(1, 0.5, 3, 1);
            N = sigmoid_product(1, 4, -4, 3); O = sigmoid_difference(1, 4, 4, 3);
        }
        output y [0, 1] { L = tri(0, 0, 1); }
        rules { if x is A then y is L; if x is B then y is L; if x is C then y is L;
                if x is D then y is L; if x is E then y is L; if x is F then y is L;
                if x is G then y is L; if x is H then y is L; if x is I then y is L;
                if x is J then y is L; if x is K then y is L; if x is M then y is L;
                if x is N then y is L; if x is O then y is L; }
    }";
    let model = check("c.fzl", src).unwrap().model;
    let sets: Vec<_> = model.inputs[0].terms.iter().map(|t| t.set).collect();
    let uppers: Vec<Mf> = sets.iter().map(|s| s.upper).collect();
    assert_eq!(
        uppers,
        [
            Mf::Bell { center: 2.0, width: 1.0, slope: 2.0, h: 1.0 },
            Mf::Ramp { start: 0.0, end: 4.0, h: 1.0 },
            Mf::Ramp { start: 4.0, end: 0.0, h: 1.0 },
            Mf::Rectangle { start: 1.0, end: 3.0, h: 1.0 },
            Mf::Sigmoid { inflection: 2.0, slope: -3.0, h: 0.5 },
            Mf::Spike { center: 2.0, width: 1.0, h: 1.0 },
            Mf::Cosine { center: 2.0, width: 4.0, h: 1.0 },
            Mf::SShape { start: 0.0, end: 4.0, h: 1.0 },
            Mf::ZShape { start: 0.0, end: 4.0, h: 1.0 },
            Mf::Concave { inflection: 1.0, end: 3.0, h: 1.0 },
            Mf::PiShape {
                bottom_left: 0.0,
                top_left: 1.0,
                top_right: 2.0,
                bottom_right: 4.0,
                h: 1.0
            },
            Mf::GaussProduct { mean_a: 1.0, sigma_a: 0.5, mean_b: 3.0, sigma_b: 1.0, h: 1.0 },
            Mf::SigmoidProduct { left: 1.0, rising: 4.0, falling: -4.0, right: 3.0, h: 1.0 },
            Mf::SigmoidDifference { left: 1.0, rising: 4.0, falling: 4.0, right: 3.0, h: 1.0 },
        ]
    );
    assert_eq!(sets[8].lower, Mf::ZShape { start: 0.0, end: 3.0, h: 1.0 });
}

/// The first error of a spec with input terms `terms` (over `[0, 4]`).
fn first_error(terms: &str) -> String {
    let src = format!(
        "controller c {{ input x [0, 4] {{ {terms} }} output y [0, 1] {{ L = tri(0, 0, 1); }}
         rules {{ if x is A then y is L; }} }}"
    );
    let diags = check("c.fzl", &src).unwrap_err();
    diags.items.first().unwrap().message.clone()
}

#[test]
fn parameter_checks() {
    assert_eq!(
        first_error("A = s_shape(3, 1);"),
        "parameters of `s_shape` out of order: start = 3 is not below end = 1"
    );
    assert_eq!(
        first_error("A = z_shape(2, 2);"),
        "parameters of `z_shape` out of order: start = 2 is not below end = 2"
    );
    assert_eq!(first_error("A = ramp(2, 2);"), "`start` and `end` of `ramp` must differ, found 2");
    assert_eq!(
        first_error("A = rectangle(3, 1);"),
        "parameters of `rectangle` out of order: start = 3 is above end = 1"
    );
    assert_eq!(first_error("A = bell(2, 1, 0);"), "`slope` of `bell` must be positive, found 0");
    assert_eq!(first_error("A = spike(2, -1);"), "`width` of `spike` must be positive, found -1");
    assert_eq!(first_error("A = cosine(2, 0);"), "`width` of `cosine` must be positive, found 0");
    assert_eq!(
        first_error("A = concave(2, 2);"),
        "`inflection` and `end` of `concave` must differ, found 2"
    );
    assert_eq!(
        first_error("A = pi_shape(0, 2, 1, 4);"),
        "parameters of `pi_shape` out of order: top_left = 2 is above top_right = 1"
    );
    assert_eq!(
        first_error("A = pi_shape(1, 1, 1, 1);"),
        "`bottom_left` and `bottom_right` of `pi_shape` must differ, found 1"
    );
    assert_eq!(
        first_error("A = gauss_product(3, 1, 1, 1);"),
        "parameters of `gauss_product` out of order: mean_a = 3 is above mean_b = 1"
    );
    assert_eq!(
        first_error("A = gauss_product(1, 0, 3, 1);"),
        "`sigma_a` of `gauss_product` must be positive, found 0"
    );
    assert_eq!(
        first_error("A = sigmoid_product(3, 1, -1, 1);"),
        "parameters of `sigmoid_product` out of order: left = 3 is above right = 1"
    );
    assert_eq!(
        first_error("A = sigmoid(5, 1);"),
        "parameter `inflection` = 5 of `sigmoid` is outside the universe [0, 4] of `x`"
    );
}

#[test]
fn misspelled_shape_names_get_a_suggestion() {
    let src =
        "controller c { input x [0, 4] { A = sigmod(2, 1); } output y [0, 1] { L = tri(0, 0, 1); }
         rules { if x is A then y is L; } }";
    let diags = check("c.fzl", src).unwrap_err();
    let d = diags.items.first().unwrap();
    assert_eq!(d.message, "unknown membership function `sigmod`");
    assert!(d.help.as_deref().unwrap().starts_with("did you mean `sigmoid`?"), "{:?}", d.help);
}

/// A lower MF above its upper one is found for the new (sampled) shapes too.
#[test]
fn lower_above_upper_is_found() {
    let e = first_error("A = s_shape(1, 3) lower s_shape(0, 3);");
    assert!(e.starts_with("lower MF of `A` exceeds its upper MF near x = "), "{e}");
}

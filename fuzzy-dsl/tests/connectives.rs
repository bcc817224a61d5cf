//! Hedges, s-norms and rule conditions: the core functions at hand-computed
//! points, and the interpreter on a small IT2 spec whose firing intervals
//! are worked out by hand below.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::{Hedge, Interval, SNorm, defuzz};

const EPS: f64 = 1e-15;

#[test]
fn hedges_at_characteristic_points() {
    // (hedge, μ, value): FuzzyLite's formulas evaluated by hand.
    let cases: [(Hedge, f64, f64); _] = [
        (Hedge::Not, 0.0, 1.0),
        (Hedge::Not, 0.3, 0.7),
        (Hedge::Very, 0.5, 0.25),
        (Hedge::Very, 1.0, 1.0),
        (Hedge::Somewhat, 0.25, 0.5),
        (Hedge::Somewhat, 0.0, 0.0),
        (Hedge::Extremely, 0.25, 0.125), // 2 · 0.25²
        (Hedge::Extremely, 0.5, 0.5),    // both branches meet
        (Hedge::Extremely, 0.75, 0.875), // 1 − 2 · 0.25²
        (Hedge::Seldom, 0.125, 0.25),    // √(0.125 / 2)
        (Hedge::Seldom, 0.5, 0.5),
        (Hedge::Seldom, 0.875, 0.75), // 1 − √(0.125 / 2)
        (Hedge::Seldom, 1.0, 1.0),
    ];
    for (h, x, want) in cases {
        assert!((h.apply(x) - want).abs() < EPS, "{h:?}({x}) = {} ≠ {want}", h.apply(x));
    }
}

#[test]
fn hedges_are_monotone_and_not_swaps_the_ends() {
    let m = Interval::new(0.2, 0.6);
    assert_eq!(Hedge::Not.apply_interval(m), Interval::new(1.0 - 0.6, 1.0 - 0.2));
    for h in [Hedge::Very, Hedge::Somewhat, Hedge::Extremely, Hedge::Seldom] {
        let mut prev = h.apply(0.0);
        for k in 1..=1000 {
            let y = h.apply(f64::from(k) / 1000.0);
            assert!(y >= prev && (0.0..=1.0).contains(&y), "{h:?} at {k}");
            prev = y;
        }
        let r = h.apply_interval(m);
        assert!(r.lo <= r.hi, "{h:?}");
    }
}

#[test]
fn s_norms() {
    assert_eq!(SNorm::Max.apply(0.25, 0.75), 0.75);
    assert_eq!(SNorm::Probabilistic.apply(0.25, 0.5), 0.625); // 0.75 − 0.125
    assert_eq!(SNorm::Bounded.apply(0.25, 0.5), 0.75);
    assert_eq!(SNorm::Bounded.apply(0.75, 0.5), 1.0);
    for s in SNorm::ALL {
        assert_eq!(s.apply(0.0, 0.375), 0.375, "{s:?}: 0 is the identity");
        assert_eq!(s.apply(1.0, 0.375), 1.0, "{s:?}: 1 absorbs");
    }
}

#[test]
fn defuzzifiers_on_a_plateau() {
    // A clipped triangle sampled at x = 0..=6: 0, .5, .5, .5, .25, 0, 0.
    let x: [f64; 7] = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    let mu = [0.0, 0.5, 0.5, 0.5, 0.25, 0.0, 0.0];
    assert_eq!(defuzz::smallest_of_maximum(&x, &mu), 1.0);
    assert_eq!(defuzz::largest_of_maximum(&x, &mu), 3.0);
    assert_eq!(defuzz::mean_of_maximum(&x, &mu), 2.0);
    // Bisector by FuzzyLite's walk (left while its area ≤ the right's):
    // left x0 (area 0), left x1 (.5), right x6 (0), x5 (0), x4 (.25),
    // x3 (.75), left x2 (1.0); then (1.0 · x3 + .75 · x2) / 1.75.
    assert!((defuzz::bisector(&x, &mu) - 4.5 / 1.75).abs() < EPS);
    // An empty set gives NaN (the caller's default).
    assert!(defuzz::bisector(&x, &[0.0; 7]).is_nan());
    assert!(defuzz::mean_of_maximum(&x, &[0.0; 7]).is_nan());
}

/// `x` in [0, 1] with A = 1 − x and B = x, B with a lower MF of height
/// 0.8; two rules with `or`, `not` and hedges; type-1 output terms, so
/// centre of sets reduces over two points `c_L < c_H`.
const SPEC: &str = "controller c {
    or = max;
    input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1) lower tri(0, 1, 1) height 0.8; }
    output y [0, 1] { L = tri(0, 0, 0.5); H = tri(0.5, 1, 1); }
    rules {
        if x is very A or x is not B then y is L;
        if x is somewhat B and x is not very A then y is H;
    }
}";

#[test]
fn interpreter_follows_the_hand_computed_firings() {
    let spec = Spec::from_source("c.fzl", SPEC).unwrap();
    let c = &spec.plan().outputs[0].centroids;
    let (cl, ch) = (c[0].lo, c[1].lo);
    assert!(cl < ch && c[0].lo == c[0].hi && c[1].lo == c[1].hi);
    // At x = 0.25: A = [.75, .75], B = [.2, .25].
    // Rule 1: very A = [.5625, .5625]; not B = [1 − .25, 1 − .2] = [.75, .8];
    //         max → f1 = [.75, .8].
    // Rule 2: somewhat B = [√.2, .5] = [.4472…, .5]; not very A = [.4375, .4375];
    //         min → f2 = [.4375, .4375].
    // KM over c_L < c_H: y_l weights L by f̄1 and H by f̲2; y_r weights L by
    // f̲1 and H by f̄2.
    let y = spec.eval_interval(&[0.25]).unwrap()[0];
    let yl = (0.8 * cl + 0.4375 * ch) / (0.8 + 0.4375);
    let yr = (0.75 * cl + 0.4375 * ch) / (0.75 + 0.4375);
    assert!((y.lo - yl).abs() < 1e-12 && (y.hi - yr).abs() < 1e-12, "{y:?} vs [{yl}, {yr}]");
    // With `or = probabilistic`: rule 1 is [.5625 + .75 − .5625·.75,
    // .5625 + .8 − .5625·.8] = [.890625, .9125].
    let mut s = spec.model().settings;
    s.s_norm = SNorm::Probabilistic;
    let y = spec.clone().with_settings(s).eval_interval(&[0.25]).unwrap()[0];
    let yl = (0.9125 * cl + 0.4375 * ch) / (0.9125 + 0.4375);
    let yr = (0.890625 * cl + 0.4375 * ch) / (0.890625 + 0.4375);
    assert!((y.lo - yl).abs() < 1e-12 && (y.hi - yr).abs() < 1e-12, "{y:?} vs [{yl}, {yr}]");
}

#[test]
fn and_binds_tighter_than_or() {
    // `x is B or x is A and x is not B` at x = .75 (B = .75, A = .25):
    // read as B or (A and not B) it is max(.75, min(.25, .25)) = .75;
    // read as (B or A) and not B it would be min(.75, .25) = .25.
    let src = |cond: &str| {
        format!(
            "controller c {{
    input x [0, 1] {{ A = tri(0, 0, 1); B = tri(0, 1, 1); }}
    output y [0, 1] {{ L = tri(0, 0, 0.5); H = tri(0.5, 1, 1); }}
    rules {{ if {cond} then y is H; if x is A then y is L; }} }}"
        )
    };
    let eval =
        |cond: &str| Spec::from_source("c.fzl", &src(cond)).unwrap().eval(&[0.75]).unwrap()[0];
    let implicit = eval("x is B or x is A and x is not B");
    let grouped_right = eval("x is B or (x is A and x is not B)");
    let grouped_left = eval("(x is B or x is A) and x is not B");
    assert_eq!(implicit.to_bits(), grouped_right.to_bits());
    assert_ne!(implicit, grouped_left);
    // Rule 2 fires L at A = .25; H fired at .75 pulls the output further
    // toward H than H fired at .25.
    assert!(implicit > grouped_left);
}

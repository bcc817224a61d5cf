//! A two-rule IT2 controller evaluated by hand, for every type-reduction
//! method and algorithm.
//!
//! Input x ∈ [0, 1] with two IT2 terms:
//!   A: UMF tri(0, 0, 1) = 1 − x, LMF tri(0, 0, 1) height 0.5 = 0.5 (1 − x)
//!   B: UMF tri(0, 1, 1) = x,     LMF tri(0, 1, 1) height 0.5 = 0.5 x
//! At x = 0.25: μ_A = [0.375, 0.75], μ_B = [0.125, 0.25].
//! Rules: if x is A then y is L; if x is B then y is H.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::Interval;

fn spec(settings: &str, outputs: &str) -> Spec {
    let src = format!(
        "controller hand {{
            {settings}
            input x [0, 1] {{
                A = tri(0, 0, 1) lower tri(0, 0, 1) height 0.5;
                B = tri(0, 1, 1) lower tri(0, 1, 1) height 0.5;
            }}
            output y [0, 1] {{ {outputs} }}
            rules {{ if x is A then y is L; if x is B then y is H; }}
        }}"
    );
    Spec::from_source("hand.fzl", &src).unwrap_or_else(|e| panic!("{e}"))
}

fn interval(s: &Spec, x: f64) -> Interval {
    s.eval_interval(&[x]).unwrap()[0]
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() < 1e-12, "{what}: got {got}, want {want}");
}

// Centre of sets. The outputs are type-1 triangles symmetric about 0.25 and
// 0.75; sampled on 101 symmetric points their centroids are 0.25 and 0.75.
// Points [0.25, 0.75], weights L = [0.375, 0.75], H = [0.125, 0.25]:
//   y_l = (0.25·0.75 + 0.75·0.125) / (0.75 + 0.125) = 0.28125/0.875 = 9/28
//   y_r = (0.25·0.375 + 0.75·0.25) / (0.375 + 0.25) = 0.28125/0.625 = 9/20
//   crisp = (9/28 + 9/20) / 2 = 27/70
const COS_OUTPUTS: &str = "L = tri(0, 0.25, 0.5); H = tri(0.5, 0.75, 1);";

#[test]
fn centre_of_sets_exact_algorithms() {
    for alg in ["km", "ekm", "eiasc", "exhaustive"] {
        let s = spec(&format!("algorithm = {alg};"), COS_OUTPUTS);
        let y = interval(&s, 0.25);
        assert_close(y.lo, 9.0 / 28.0, alg);
        assert_close(y.hi, 9.0 / 20.0, alg);
        assert_close(s.eval(&[0.25]).unwrap()[0], 27.0 / 70.0, alg);
    }
}

#[test]
fn centre_of_sets_wu_mendel() {
    // Σlo = 0.5, Σup = 1, y⁰ = yᴺ = 0.375, c = Σ(up − lo)/(Σlo·Σup) = 1.
    // Left: A = 0.125·0.5, B = 0.75·0.5, A·B/(A + B) = 3/56, bounds [9/28, 3/8] → 39/112.
    // Right: A = 0.25·0.5, B = 0.375·0.5, A·B/(A + B) = 0.075, bounds [3/8, 9/20] → 0.4125.
    let s = spec("algorithm = wu_mendel;", COS_OUTPUTS);
    let y = interval(&s, 0.25);
    assert_close(y.lo, 39.0 / 112.0, "y_l");
    assert_close(y.hi, 0.4125, "y_r");
}

#[test]
fn centre_of_sets_nie_tan() {
    // Σ c (lo + up) / Σ (lo + up) = (0.25·1.125 + 0.75·0.375) / 1.5 = 0.375 on both ends.
    let s = spec("algorithm = nie_tan;", COS_OUTPUTS);
    let y = interval(&s, 0.25);
    assert_close(y.lo, 0.375, "y_l");
    assert_close(y.hi, 0.375, "y_r");
}

// Centroid on 3 samples y = 0, 0.5, 1, with type-1 outputs
// L = tri(0, 0, 1) → [1, 0.5, 0] and H = tri(0, 1, 1) → [0, 0.5, 1].
// min implication, max aggregation:
//   U = [max(min(1,.75), 0), max(min(.5,.75), min(.5,.25)), max(0, min(1,.25))] = [0.75, 0.5, 0.25]
//   L = [0.375, max(.375, .125), 0.125] = [0.375, 0.375, 0.125]
//   y_l = min over switches: k=1 gives (0·.75 + .5·.375 + 1·.125)/(.75 + .375 + .125) = 0.3125/1.25 = 0.25
//         (k=0: 0.357…, k=2: 0.2727…, k=3: 0.333…)
//   y_r = max: k=1 gives (0·.375 + .5·.5 + 1·.25)/(.375 + .5 + .25) = 0.5/1.125 = 4/9
//         (k=0: 0.333…, k=2: 0.4375, k=3: 0.357…)
const CENTROID_OUTPUTS: &str = "L = tri(0, 0, 1); H = tri(0, 1, 1);";

#[test]
fn centroid_min_exact_algorithms() {
    for alg in ["km", "ekm", "eiasc", "exhaustive"] {
        let s = spec(
            &format!("type_reduction = centroid; resolution = 3; algorithm = {alg};"),
            CENTROID_OUTPUTS,
        );
        let y = interval(&s, 0.25);
        assert_close(y.lo, 0.25, alg);
        assert_close(y.hi, 4.0 / 9.0, alg);
        assert_close(s.eval(&[0.25]).unwrap()[0], 25.0 / 72.0, alg);
    }
}

#[test]
fn centroid_product() {
    // product implication: U = [0.75, max(.375, .125), 0.25], L = [0.375, max(.1875, .0625), 0.125].
    //   y_l: k=1 → (.5·.1875 + .125)/(.75 + .1875 + .125) = 0.21875/1.0625 = 7/34
    //   y_r: k=1 → (.5·.375 + .25)/(.375 + .375 + .25) = 0.4375/1 = 7/16
    let s = spec("and = product; type_reduction = centroid; resolution = 3;", CENTROID_OUTPUTS);
    let y = interval(&s, 0.25);
    assert_close(y.lo, 7.0 / 34.0, "y_l");
    assert_close(y.hi, 7.0 / 16.0, "y_r");
}

#[test]
fn centroid_nie_tan() {
    // Σ y (L + U) / Σ (L + U) = (0·1.125 + .5·.875 + 1·.375)/(1.125 + .875 + .375) = 0.8125/2.375 = 13/38
    let s =
        spec("type_reduction = centroid; resolution = 3; algorithm = nie_tan;", CENTROID_OUTPUTS);
    let y = interval(&s, 0.25);
    assert_close(y.lo, 13.0 / 38.0, "y_l");
    assert_close(y.hi, 13.0 / 38.0, "y_r");
}

#[test]
fn centroid_wu_mendel() {
    // x = [0, .5, 1], lo = [.375, .375, .125], up = [.75, .5, .25]
    // Σlo = .875, Σup = 1.5, y⁰ = .3125/.875 = 5/14, yᴺ = .5/1.5 = 1/3,
    // c = Σ(up − lo)/(Σlo·Σup) = .625/1.3125 = 10/21.
    // Left: outer = min(5/14, 1/3) = 1/3; A = Σ lo (x − 0) = .3125, B = Σ up (1 − x) = .75 + .25 = 1,
    //       corr = c·A·B/(A + B) = (10/21)(.3125/1.3125) = (10/21)(5/21) = 50/441,
    //       y_l = 1/3 − 25/441.
    // Right: inner = max(5/14, 1/3) = 5/14; A = Σ up x = .5, B = Σ lo (1 − x) = .375 + .1875 = .5625,
    //       corr = (10/21)(.5·.5625/1.0625) = (10/21)(9/34) = 90/714 = 15/119,
    //       y_r = 5/14 + 15/238.
    let s =
        spec("type_reduction = centroid; resolution = 3; algorithm = wu_mendel;", CENTROID_OUTPUTS);
    let y = interval(&s, 0.25);
    assert_close(y.lo, 1.0 / 3.0 - 25.0 / 441.0, "y_l");
    assert_close(y.hi, 5.0 / 14.0 + 15.0 / 238.0, "y_r");
}

#[test]
fn type1_spec_equals_direct_mamdani() {
    // With lower = upper every method is classic type-1 Mamdani. Direct
    // computation at x = 0.25: μ_A = 0.75, μ_B = 0.25 (UMFs only), on 3 samples:
    // aggregated μ = [max(min(1,.75),0), max(.5,.25), max(0,.25)] = [.75, .5, .25],
    // centroid = (0·.75 + .5·.5 + 1·.25)/1.5 = 1/3.
    let src = "controller t1 { type_reduction = centroid; resolution = 3;
        input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
        output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
        rules { if x is A then y is L; if x is B then y is H; } }";
    let s = Spec::from_source("t1.fzl", src).unwrap_or_else(|e| panic!("{e}"));
    let y = s.eval_interval(&[0.25]).unwrap()[0];
    assert_eq!(y.lo, y.hi, "type-1 gives a degenerate interval");
    assert_close(y.lo, 1.0 / 3.0, "centroid");
}

#[test]
fn out_of_range_nan_and_nothing_fired() {
    let s = spec("", COS_OUTPUTS);
    // Clamped: x = -5 is x = 0, x = +∞ is x = 1.
    assert_eq!(s.eval(&[-5.0]).unwrap(), s.eval(&[0.0]).unwrap());
    assert_eq!(s.eval(&[f64::INFINITY]).unwrap(), s.eval(&[1.0]).unwrap());
    // NaN fires nothing: the default, here the universe midpoint 0.5.
    assert_eq!(s.eval(&[f64::NAN]).unwrap(), vec![0.5]);
    // Wrong arity is an error, not a panic.
    assert!(s.eval(&[0.1, 0.2]).is_err());
}

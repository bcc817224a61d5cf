//! The `discrete` shape of the numeric core (FuzzyLite's `Discrete`):
//! values computed by hand at its points, between them, on flat segments
//! and beyond both ends (where FuzzyLite keeps the end values), and
//! properties of the interpolation on random point lists.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::core::Mf;
use proptest::prelude::*;

/// `(x, μ(x))` pairs of one MF, to 1e-15.
#[track_caller]
fn values(m: Mf, pairs: &[(f64, f64)]) {
    for &(x, want) in pairs {
        let got = m.eval(x);
        assert!((got - want).abs() <= 1e-15, "{m:?} at {x}: got {got}, want {want}");
    }
}

const RISE_FALL_FLAT: Mf =
    Mf::Discrete { points: &[(1.0, 0.0), (2.0, 1.0), (4.0, 0.5), (5.0, 0.5), (6.0, 0.2)], h: 1.0 };

#[test]
fn at_the_points() {
    values(RISE_FALL_FLAT, &[(1.0, 0.0), (2.0, 1.0), (4.0, 0.5), (5.0, 0.5), (6.0, 0.2)]);
}

#[test]
fn between_the_points() {
    values(
        RISE_FALL_FLAT,
        &[
            // 0 → 1 on [1, 2].
            (1.5, 0.5),
            (1.25, 0.25),
            // 1 → 0.5 on [2, 4]: slope −1/4.
            (3.0, 0.75),
            (3.5, 0.625),
            // Flat 0.5 on [4, 5].
            (4.5, 0.5),
            (4.999, 0.5),
            // 0.5 → 0.2 on [5, 6]: slope −0.3.
            (5.5, 0.35),
        ],
    );
}

#[test]
fn beyond_the_ends_the_end_values_stay() {
    // Left of the first point its y (here 0), right of the last its y (0.2),
    // out to ±∞: FuzzyLite's `Discrete::membership`, not a drop to 0.
    values(
        RISE_FALL_FLAT,
        &[(0.0, 0.0), (-1e300, 0.0), (f64::NEG_INFINITY, 0.0), (7.0, 0.2), (f64::INFINITY, 0.2)],
    );
    let shoulders = Mf::Discrete { points: &[(0.0, 0.3), (1.0, 0.9)], h: 1.0 };
    values(shoulders, &[(-5.0, 0.3), (0.0, 0.3), (0.5, 0.6), (1.0, 0.9), (5.0, 0.9)]);
}

#[test]
fn height_scales_every_value() {
    let m = Mf::Discrete { points: RISE_FALL_FLAT.points(), h: 0.8 };
    values(m, &[(0.0, 0.0), (2.0, 0.8), (3.0, 0.6), (5.5, 0.28), (9.0, 0.16)]);
    assert_eq!(m.height(), 0.8);
}

#[test]
fn degenerate_lists() {
    // All flat: the constant everywhere.
    let flat = Mf::Discrete { points: &[(0.0, 0.4), (1.0, 0.4), (2.0, 0.4)], h: 1.0 };
    values(flat, &[(-1.0, 0.4), (0.0, 0.4), (0.5, 0.4), (1.5, 0.4), (3.0, 0.4)]);
    // One point (validation refuses it; the core stays total): its value.
    let one = Mf::Discrete { points: &[(1.0, 0.5)], h: 1.0 };
    values(one, &[(0.0, 0.5), (1.0, 0.5), (2.0, 0.5)]);
    // No point at all: 0.
    values(Mf::Discrete { points: &[], h: 1.0 }, &[(0.0, 0.0), (1.0, 0.0)]);
    // Unsorted (refused by validation): no panic, no NaN.
    let unsorted =
        Mf::Discrete { points: &[(0.0, 0.0), (2.0, 1.0), (1.0, 0.5), (1.0, 0.2)], h: 1.0 };
    for x in [-1.0, 0.5, 1.0, 1.5, 2.0, 3.0] {
        assert!(!unsorted.eval(x).is_nan(), "{x}");
    }
}

#[test]
fn nan_gives_zero_like_every_shape() {
    // FuzzyLite returns NaN; the core's convention is 0 (no membership).
    assert_eq!(RISE_FALL_FLAT.eval(f64::NAN), 0.0);
    let high_ends = Mf::Discrete { points: &[(0.0, 1.0), (1.0, 1.0)], h: 1.0 };
    assert_eq!(high_ends.eval(f64::NAN), 0.0);
}

#[test]
fn shape_facts() {
    assert!(RISE_FALL_FLAT.is_piecewise_linear());
    assert_eq!(RISE_FALL_FLAT.breakpoints(), ([1.0, 6.0, 0.0, 0.0], 2));
    assert_eq!(RISE_FALL_FLAT.points().len(), 5);
    // 0 left of x = 1, 0.2 to +∞: positive on [1, ∞).
    assert_eq!(RISE_FALL_FLAT.support(), Some((1.0, f64::INFINITY)));
    let zero_ends = Mf::Discrete { points: &[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], h: 1.0 };
    assert_eq!(zero_ends.support(), Some((0.0, 2.0)));
    assert_eq!(Mf::Tri { a: 0.0, b: 1.0, c: 2.0, h: 1.0 }.points(), &[]);
}

/// Sorted points with strictly increasing `x` and `y ∈ [0, 1]`.
fn points() -> impl Strategy<Value = Vec<(f64, f64)>> {
    prop::collection::vec((1e-9..10.0f64, 0.0..=1.0f64), 2..12).prop_map(|steps| {
        let mut x = -5.0;
        steps
            .into_iter()
            .map(|(dx, y)| {
                x += dx;
                (x, y)
            })
            .collect()
    })
}

proptest! {
    #[test]
    fn interpolation_stays_on_its_segment(pts in points(), t in 0.0..=1.0f64, h in 1e-3..=1.0f64) {
        let pts: &'static [(f64, f64)] = Box::leak(pts.into_boxed_slice());
        let m = Mf::Discrete { points: pts, h };
        for w in pts.windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            let x = x0 + t * (x1 - x0);
            let mu = m.eval(x);
            // Never outside the segment's values (no overshoot by rounding).
            prop_assert!(mu >= h * y0.min(y1) && mu <= h * y0.max(y1), "{mu} at {x}");
            // Close to the exact linear interpolation.
            if x > x0 && x < x1 {
                let exact = h * (y0 + (y1 - y0) * (x - x0) / (x1 - x0));
                prop_assert!((mu - exact).abs() <= 1e-12, "{mu} vs {exact} at {x}");
            }
        }
        for &(x, y) in pts {
            prop_assert_eq!(m.eval(x), h * y);
        }
        let (first, last) = (pts[0], pts[pts.len() - 1]);
        prop_assert_eq!(m.eval(first.0 - 1.0), h * first.1);
        prop_assert_eq!(m.eval(last.0 + 1.0), h * last.1);
    }
}

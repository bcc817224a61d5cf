//! The type-reduction algorithms against hand-computed values and against
//! brute-force enumeration of every switch point.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::core::tr::{Side, TrAlgorithm, reduce, wu_mendel_bounds};
use proptest::prelude::*;

/// The exact end by brute force, independent of the library: every switch
/// point `k = 0..=n`, each sum computed from scratch (O(n²)), the ratio
/// divided out and compared.
fn brute_force(side: Side, x: &[f64], lo: &[f64], up: &[f64]) -> f64 {
    let mut best = f64::NAN;
    for k in 0..=x.len() {
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..x.len() {
            let upper = match side {
                Side::Left => i < k,
                Side::Right => i >= k,
            };
            let w = if upper { up[i] } else { lo[i] };
            num += x[i] * w;
            den += w;
        }
        if den > 0.0 {
            let y = num / den;
            let better = match side {
                Side::Left => !(best <= y),
                Side::Right => !(best >= y),
            };
            if better {
                best = y;
            }
        }
    }
    best
}

const EXACT: [TrAlgorithm; 4] =
    [TrAlgorithm::Km, TrAlgorithm::Ekm, TrAlgorithm::Eiasc, TrAlgorithm::Exhaustive];

/// Relative-or-absolute closeness for values in a bounded universe.
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

// Two points x = [0.25, 0.75] with weights [0.375, 0.75] and [0.125, 0.25]
// (a two-rule centre-of-sets case, see also tests/hand_computed.rs).
//   y_l: switch after the first point (up, lo):
//        (0.25·0.75 + 0.75·0.125) / (0.75 + 0.125) = 0.28125 / 0.875 = 9/28
//        (the alternatives, all-lo and all-up, both give 0.375)
//   y_r: (lo, up): (0.25·0.375 + 0.75·0.25) / (0.375 + 0.25) = 0.28125 / 0.625 = 0.45
const X: [f64; 2] = [0.25, 0.75];
const LO: [f64; 2] = [0.375, 0.125];
const UP: [f64; 2] = [0.75, 0.25];

#[test]
fn exact_algorithms_match_hand_computation() {
    for alg in EXACT {
        let yl = reduce(alg, Side::Left, &X, &LO, &UP);
        let yr = reduce(alg, Side::Right, &X, &LO, &UP);
        assert!(close(yl, 9.0 / 28.0, 1e-15), "{alg:?} y_l = {yl}");
        assert!(close(yr, 0.45, 1e-15), "{alg:?} y_r = {yr}");
    }
}

#[test]
fn wu_mendel_matches_hand_computation() {
    // Σlo = 0.5, Σup = 1, y⁰ = yᴺ = 0.375, c = Σ(up − lo)/(Σlo Σup) = 0.5/0.5 = 1.
    // Left:  A = Σ lo (x − x₀) = 0.125·0.5 = 0.0625, B = Σ up (x₁ − x) = 0.75·0.5 = 0.375,
    //        correction = A·B/(A + B) = 0.0234375/0.4375 = 3/56,
    //        bounds [0.375 − 3/56, 0.375] = [9/28, 3/8], midpoint 39/112.
    // Right: A = Σ up (x − x₀) = 0.25·0.5 = 0.125, B = Σ lo (x₁ − x) = 0.375·0.5 = 0.1875,
    //        correction = 0.0234375/0.3125 = 0.075, bounds [0.375, 0.45], midpoint 0.4125.
    let l = wu_mendel_bounds(Side::Left, &X, &LO, &UP).unwrap();
    let r = wu_mendel_bounds(Side::Right, &X, &LO, &UP).unwrap();
    assert!(close(l.lo, 9.0 / 28.0, 1e-15) && close(l.hi, 0.375, 1e-15), "{l:?}");
    assert!(close(r.lo, 0.375, 1e-15) && close(r.hi, 0.45, 1e-15), "{r:?}");
    let yl = reduce(TrAlgorithm::WuMendel, Side::Left, &X, &LO, &UP);
    let yr = reduce(TrAlgorithm::WuMendel, Side::Right, &X, &LO, &UP);
    assert!(close(yl, 39.0 / 112.0, 1e-15), "{yl}");
    assert!(close(yr, 0.4125, 1e-15), "{yr}");
}

#[test]
fn nie_tan_matches_hand_computation() {
    // Σ x (lo + up) / Σ (lo + up) = (0.25·1.125 + 0.75·0.375) / 1.5 = 0.5625/1.5 = 0.375.
    let y = reduce(TrAlgorithm::NieTan, Side::Left, &X, &LO, &UP);
    assert!(close(y, 0.375, 1e-15), "{y}");
}

#[test]
fn nothing_fired_gives_nan_for_every_algorithm() {
    for alg in TrAlgorithm::ALL {
        for side in [Side::Left, Side::Right] {
            assert!(reduce(alg, side, &X, &[0.0; 2], &[0.0; 2]).is_nan());
            assert!(reduce::<f64>(alg, side, &[], &[], &[]).is_nan());
        }
    }
}

#[test]
fn a_single_point_is_its_own_centroid() {
    for alg in TrAlgorithm::ALL {
        for side in [Side::Left, Side::Right] {
            assert_eq!(reduce(alg, side, &[0.3], &[0.0], &[0.7]), 0.3, "{alg:?} {side:?}");
        }
    }
}

/// Random type-reduction problems: ascending points with ties, weight
/// intervals with many zeros (sparse firing), Σ up > 0.
fn problem() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    (1usize..40)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(prop_oneof![Just(0.5), -10.0..10.0f64], n),
                prop::collection::vec(
                    (prop_oneof![2 => Just(0.0), 1 => Just(1.0), 5 => 0.0..1.0f64], 0.0..1.0f64),
                    n,
                ),
            )
        })
        .prop_filter_map("no weight", |(mut x, w)| {
            x.sort_by(f64::total_cmp);
            let up: Vec<f64> = w.iter().map(|&(a, _)| a).collect();
            let lo: Vec<f64> = w.iter().map(|&(a, f)| a * f).collect();
            (up.iter().sum::<f64>() > 0.0).then_some((x, lo, up))
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn exact_algorithms_equal_brute_force((x, lo, up) in problem()) {
        for side in [Side::Left, Side::Right] {
            let truth = brute_force(side, &x, &lo, &up);
            for alg in EXACT {
                let y = reduce(alg, side, &x, &lo, &up);
                prop_assert!(close(y, truth, 1e-12), "{alg:?} {side:?}: {y} vs {truth}");
            }
        }
    }

    #[test]
    fn wu_mendel_bounds_bracket_km((x, lo, up) in problem()) {
        for side in [Side::Left, Side::Right] {
            let exact = brute_force(side, &x, &lo, &up);
            if let Some(b) = wu_mendel_bounds(side, &x, &lo, &up) {
                let slack = 1e-12 * (1.0 + exact.abs());
                prop_assert!(b.lo - slack <= exact && exact <= b.hi + slack,
                    "{side:?}: {exact} not in {b:?}");
                let y = reduce(TrAlgorithm::WuMendel, side, &x, &lo, &up);
                prop_assert!(y >= b.lo - slack && y <= b.hi + slack);
            }
        }
    }

    #[test]
    fn ends_are_ordered_and_inside_the_points((x, lo, up) in problem()) {
        for alg in TrAlgorithm::ALL {
            let yl = reduce(alg, Side::Left, &x, &lo, &up);
            let yr = reduce(alg, Side::Right, &x, &lo, &up);
            let slack = 1e-12 * (1.0 + x[0].abs().max(x[x.len() - 1].abs()));
            prop_assert!(yl.is_finite() && yr.is_finite(), "{alg:?}: {yl} {yr}");
            if alg == TrAlgorithm::WuMendel {
                // Its bounds can be loose enough to leave [x_0, x_{n-1}]
                // when Σ lo is small; they still bracket the exact ends
                // (wu_mendel_bounds_bracket_km).
                continue;
            }
            prop_assert!(yl >= x[0] - slack && yr <= x[x.len() - 1] + slack, "{alg:?}: {yl} {yr}");
            if alg != TrAlgorithm::NieTan {
                prop_assert!(yl <= yr + slack, "{alg:?}: {yl} > {yr}");
            }
        }
    }

    #[test]
    fn type1_weights_give_the_weighted_mean_exactly(
        (x, _lo, up) in problem()
    ) {
        // lo = up: every algorithm must return the classic Σxw/Σw (KM bit for bit).
        let num: f64 = x.iter().zip(&up).map(|(a, w)| a * w).sum();
        let den: f64 = up.iter().sum();
        let mean = num / den;
        for side in [Side::Left, Side::Right] {
            prop_assert_eq!(reduce(TrAlgorithm::Km, side, &x, &up, &up), mean);
            for alg in TrAlgorithm::ALL {
                let y = reduce(alg, side, &x, &up, &up);
                prop_assert!(close(y, mean, 1e-12), "{alg:?}: {y} vs {mean}");
            }
        }
    }
}

/// A centroid whose EKM iterations subtract most of the denominator away:
/// before the sums were taken afresh after such a step, EKM's right end was
/// 2.0, outside the output universe [-0.06, 1.709]. Every exact algorithm
/// must give the exhaustive search's ends (every switch point evaluated
/// from scratch, no incremental sums).
#[test]
fn ekm_survives_cancellation_in_its_incremental_sums() {
    let spec = |alg: &str| {
        format!(
            "controller r {{ and = product; or = probabilistic; type_reduction = centroid;
  algorithm = {alg}; resolution = 10; sampling = midpoint; coverage = allow;
  activation_threshold = 0.01;
  input x0 [-0.793, 0.773] {{
    T0 = tri(-0.793, -0.793, 0.773) lower tri(-0.793, -0.793, 0.485) height 1;
    T1 = tri(-0.242, 0.773, 0.773) lower tri(0.187, 0.773, 0.773) height 0.819; }}
  output y0 [-0.06, 1.709] {{
    T0 = trap(-0.06, -0.06, 0.401, 1.709) lower trap(-0.06, -0.06, 0.401, 0.427) height 0.552;
    T1 = tri(0.543, 1.709, 1.709) lower tri(0.931, 1.709, 1.709) height 1; }}
  rules {{ if x0 is T0 and x0 is very T0 then y0 is T1 weight 0.5;
    if (x0 is extremely T0 and x0 is T0 and x0 is T1) or x0 is seldom not T1
      then y0 is T0 weight 0.5; }} }}"
        )
    };
    let exhaustive = fuzzy_dsl::Spec::from_source("r.fzl", &spec("exhaustive")).unwrap();
    let want = exhaustive.eval_interval(&[0.773]).unwrap()[0];
    assert!(want.hi <= 1.709 && (want.hi - 1.62055).abs() < 1e-9, "{want:?}");
    for alg in ["km", "ekm", "eiasc"] {
        let s = fuzzy_dsl::Spec::from_source("r.fzl", &spec(alg)).unwrap();
        let got = s.eval_interval(&[0.773]).unwrap()[0];
        assert!(close(got.lo, want.lo, 1e-12) && close(got.hi, want.hi, 1e-12), "{alg}: {got:?}");
    }
}

/// One or two points, each weightless, lower-weightless or weighted on
/// both, with weights `0` or `1` exactly or a random fraction, and ties.
fn few_points() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    let weight = || prop_oneof![3 => Just(0.0), 1 => Just(1.0), 4 => 0.0..1.0f64];
    (1usize..=2)
        .prop_flat_map(move |n| {
            (
                prop::collection::vec(prop_oneof![Just(0.25), -1.0..1.0f64], n),
                prop::collection::vec((weight(), weight()), n),
            )
        })
        .prop_map(|(mut x, w)| {
            x.sort_by(f64::total_cmp);
            let lo = w.iter().map(|&(a, b)| a.min(b)).collect();
            let up = w.iter().map(|&(a, b)| a.max(b)).collect();
            (x, lo, up)
        })
}

/// KM's end over the points with `up > 0` by the closed forms (Mendel,
/// *Uncertain Rule-Based Fuzzy Systems*, 2nd ed., §7.3), written out here:
/// one point `x u / u`, two `(x₁ u₁ + x₂ l₂) / (u₁ + l₂)` on the left and
/// `(x₁ l₁ + x₂ u₂) / (l₁ + u₂)` on the right, NaN for none.
fn closed_form(side: Side, x: &[f64], lo: &[f64], up: &[f64]) -> f64 {
    let kept: Vec<usize> = (0..x.len()).filter(|&i| up[i] > 0.0).collect();
    match (kept.as_slice(), side) {
        (&[i], _) => x[i] * up[i] / up[i],
        (&[i, j], Side::Left) => (x[i] * up[i] + x[j] * lo[j]) / (up[i] + lo[j]),
        (&[i, j], Side::Right) => (x[i] * lo[i] + x[j] * up[j]) / (lo[i] + up[j]),
        _ => f64::NAN,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20000))]

    /// KM over one or two points (a constant length in generated code) and
    /// over the same points between two weightless ones (reduced through
    /// the compaction into stack arrays) both give the closed forms' bits.
    #[test]
    fn km_over_one_or_two_weighted_points_is_the_closed_form((x, lo, up) in few_points()) {
        let n = x.len();
        let mut xp = vec![x[0] - 1.0];
        xp.extend(&x);
        xp.push(x[n - 1] + 1.0);
        let pad = |w: &[f64]| [&[0.0][..], w, &[0.0]].concat();
        let (lop, upp) = (pad(&lo), pad(&up));
        for side in [Side::Left, Side::Right] {
            let want = closed_form(side, &x, &lo, &up);
            let few = reduce(TrAlgorithm::Km, side, &x, &lo, &up);
            let padded = reduce(TrAlgorithm::Km, side, &xp, &lop, &upp);
            prop_assert_eq!(few.to_bits(), want.to_bits(), "{:?}: {} vs {}", side, few, want);
            prop_assert_eq!(padded.to_bits(), want.to_bits(), "{:?}: {} vs {}", side, padded, want);
        }
    }

    /// Both ends over one point each (`c_l ≤ c_r`, the same weights), which
    /// `reduce_interval` returns without its ordering test: the bits of the
    /// two ends reduced one by one and then put in order.
    #[test]
    fn one_point_ends_need_no_ordering(
        (c, dc, lo, up) in (-1.0..1.0f64, prop_oneof![Just(0.0), 0.0..1e-9f64, 0.0..1.0f64],
            prop_oneof![Just(0.0), 0.0..1.0f64], prop_oneof![Just(0.0), Just(1.0), 0.0..1.0f64])
    ) {
        let (xl, xr, lo) = ([c], [c + dc], [lo.min(up)]);
        let up = [up];
        let y = fuzzy_dsl::core::reduce_interval(TrAlgorithm::Km, &xl, &lo, &up, &xr, &lo, &up);
        let want = fuzzy_dsl::core::Interval::new(
            reduce(TrAlgorithm::Km, Side::Left, &xl, &lo, &up),
            reduce(TrAlgorithm::Km, Side::Right, &xr, &lo, &up),
        )
        .ordered();
        prop_assert_eq!((y.lo.to_bits(), y.hi.to_bits()), (want.lo.to_bits(), want.hi.to_bits()));
        if up[0] > 0.0 {
            prop_assert_eq!(y.lo, c * up[0] / up[0]);
            prop_assert_eq!(y.hi, (c + dc) * up[0] / up[0]);
        }
    }
}

/// Up to six points, sorted, with ties; each weightless (`lo = up = 0`,
/// as a term no live rule concludes) or weighted (`lo` possibly 0), with
/// weights `0`, `1` or a random fraction.
fn sparse_points() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    let weight = || prop_oneof![1 => Just(0.0), 1 => Just(1.0), 4 => 0.0..1.0f64];
    (1usize..=6)
        .prop_flat_map(move |n| {
            (
                prop::collection::vec(prop_oneof![Just(0.25), Just(-0.5), -1.0..1.0f64], n),
                prop::collection::vec((any::<bool>(), weight(), weight()), n),
            )
        })
        .prop_map(|(mut x, w)| {
            x.sort_by(f64::total_cmp);
            let lo = w.iter().map(|&(live, a, b)| if live { a.min(b) } else { 0.0 }).collect();
            let up = w.iter().map(|&(live, a, b)| if live { a.max(b) } else { 0.0 }).collect();
            (x, lo, up)
        })
}

/// The points with weight plus `first` (each end's first point), as
/// a sparse-firing arm passes them.
fn kept(x: &[f64], lo: &[f64], up: &[f64], first: usize) -> [Vec<f64>; 3] {
    let keep: Vec<usize> = (0..x.len()).filter(|&i| up[i] > 0.0 || i == first).collect();
    [x, lo, up].map(|v| keep.iter().map(|&i| v[i]).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20000))]

    /// `drops_weightless_points_but_first`: `exhaustive` over the weighted
    /// points and each end's first point gives the bits of `exhaustive`
    /// over all points.
    #[test]
    fn exhaustive_over_the_weighted_points_and_the_first_is_exhaustive_over_all(
        (x, lo, up) in sparse_points()
    ) {
        let ex = TrAlgorithm::Exhaustive;
        for (side, first) in [(Side::Left, 0), (Side::Right, x.len() - 1)] {
            let all = reduce(ex, side, &x, &lo, &up);
            let [xs, ls, us] = kept(&x, &lo, &up, first);
            let some = reduce(ex, side, &xs, &ls, &us);
            prop_assert_eq!(all.to_bits(), some.to_bits(), "{:?}: {} vs {}", side, all, some);
        }
    }
}

/// The first point is needed: over some problems, `exhaustive` over the
/// weighted points alone differs from it over all of them (the all-lower
/// configuration, evaluated by the full problem when its first point is
/// weightless, wins by rounding). Found by a deterministic scan.
#[test]
fn exhaustive_over_the_weighted_points_alone_can_differ() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let differs = (0..200_000).any(|_| {
        // A weightless first point, then one weighted point.
        let x = [0.0, next()];
        let (a, b) = (next(), next());
        let (lo, up) = ([0.0, a.min(b)], [0.0, a.max(b)]);
        let all = reduce(TrAlgorithm::Exhaustive, Side::Left, &x, &lo, &up);
        let alone = reduce(TrAlgorithm::Exhaustive, Side::Left, &x[1..], &lo[1..], &up[1..]);
        all.to_bits() != alone.to_bits()
    });
    assert!(differs);
}

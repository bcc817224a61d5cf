//! Every public numeric function of `fuzzy_dsl::core` is total: called with
//! arbitrary slices (empty, of different lengths) and arbitrary numbers (NaN,
//! ±∞, subnormals), it returns instead of panicking, and the documented
//! results for bad slices hold (NaN from the reductions, `None` from the
//! bounds).
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::core::tr::{Side, Sums, TrAlgorithm, reduce, reduce_both, wu_mendel_bounds};
use fuzzy_dsl::core::{
    Interval, It2Set, Mf, TNorm, Universe, accumulate_max, accumulate_sum, aggregate, finish,
    firing, reduce_interval,
};
use fuzzy_dsl::shapes::{Build, ShapeKind};
use proptest::prelude::*;

/// Any `f64`, with the special values well represented.
fn any_f64() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::MIN_POSITIVE / 4.0),
        1 => Just(f64::MAX),
        1 => any::<f64>(),
    ]
    .boxed()
}

fn slice() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(any_f64(), 0..24)
}

/// Any MF of any registered shape (the upper or the lower MF its `.fzl`
/// function builds, so the constructors' halves too) with any numbers, and
/// any point lists, unsorted and non-finite included (leaked: `Mf` borrows
/// them for 'static; a few bytes per case in a test). Point lists shorter
/// than the two validation requires are built directly.
fn mf() -> BoxedStrategy<Mf> {
    let f = any_f64;
    let registered = (
        prop::sample::select(ShapeKind::ALL.to_vec()),
        prop::collection::vec(f(), 8),
        prop::collection::vec((f(), f()), 2..6),
        f(),
        any::<bool>(),
    )
        .prop_map(|(kind, numbers, points, h, lower)| {
            let spec = kind.spec();
            let set = match spec.build {
                Build::Numbers(build) => build(&numbers[..spec.params.len()], h),
                Build::Points(build) => build(Box::leak(points.into_boxed_slice()), h),
            };
            let set = set.expect("the right arity");
            if lower { set.lower } else { set.upper }
        });
    let short = (prop::collection::vec((f(), f()), 0..2), f())
        .prop_map(|(points, h)| Mf::Discrete { points: Box::leak(points.into_boxed_slice()), h });
    prop_oneof![9 => registered, 1 => short].boxed()
}

fn interval() -> impl Strategy<Value = Interval> {
    (any_f64(), any_f64()).prop_map(|(lo, hi)| Interval::new(lo, hi))
}

fn algorithm() -> impl Strategy<Value = TrAlgorithm> {
    prop::sample::select(TrAlgorithm::ALL.to_vec())
}

fn side() -> impl Strategy<Value = Side> {
    prop::sample::select(vec![Side::Left, Side::Right])
}

fn t_norm() -> impl Strategy<Value = TNorm> {
    prop::sample::select(TNorm::ALL.to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn reductions_are_total(
        alg in algorithm(), side in side(), x in slice(), lo in slice(), up in slice()
    ) {
        let y = reduce(alg, side, &x, &lo, &up);
        let both = reduce_both(alg, &x, &lo, &up);
        let bounds = wu_mendel_bounds(side, &x, &lo, &up);
        let s = Sums::of(&x, &lo, &up);
        let _ = (s.x_lo, s.lo, s.x_up, s.up);
        let n = x.len();
        if n == 0 || lo.len() != n || up.len() != n {
            prop_assert!(y.is_nan());
            prop_assert!(both.lo.is_nan() && both.hi.is_nan());
            prop_assert!(bounds.is_none());
        }
        let iv = reduce_interval(alg, &x, &lo, &up, &up, &x, &lo);
        let _ = finish(iv, 0.5);
        prop_assert!(!finish(iv, 0.5).lo.is_nan());
    }

    /// Same lengths, but any numbers (NaN weights, unsorted points, negative
    /// weights): still no panic, and no hang (the loops are bounded).
    #[test]
    fn reductions_survive_equal_lengths(
        alg in algorithm(), side in side(),
        v in prop::collection::vec((any_f64(), any_f64(), any_f64()), 1..24)
    ) {
        let x: Vec<f64> = v.iter().map(|t| t.0).collect();
        let lo: Vec<f64> = v.iter().map(|t| t.1).collect();
        let up: Vec<f64> = v.iter().map(|t| t.2).collect();
        let _ = reduce(alg, side, &x, &lo, &up);
        let _ = reduce_both(alg, &x, &lo, &up);
        let _ = wu_mendel_bounds(side, &x, &lo, &up);
    }

    /// With a valid problem (sorted finite points, `0 ≤ lo ≤ up`, some
    /// `up > 0`), the exact algorithms and Nie–Tan (a weighted mean) give an
    /// end inside `[x_0, x_{n−1}]`. Wu–Mendel is left out: the midpoint of
    /// its bounds is an approximation that can fall outside.
    #[test]
    fn valid_reductions_are_inside_the_points(
        alg in algorithm(), side in side(),
        v in prop::collection::vec((-5.0..5.0f64, 0.0..1.0f64, 0.0..1.0f64), 1..24)
    ) {
        let mut x: Vec<f64> = v.iter().map(|t| t.0).collect();
        x.sort_by(f64::total_cmp);
        let lo: Vec<f64> = v.iter().map(|t| t.1.min(t.2)).collect();
        let up: Vec<f64> = v.iter().map(|t| t.1.max(t.2)).collect();
        prop_assume!(up.iter().sum::<f64>() > 1e-9 && alg != TrAlgorithm::WuMendel);
        let y = reduce(alg, side, &x, &lo, &up);
        let (first, last) = (x[0], x[x.len() - 1]);
        prop_assert!(y >= first - 1e-9 && y <= last + 1e-9, "{alg:?} {side:?}: {y} not in [{first}, {last}]");
    }

    #[test]
    fn mfs_are_total(m in mf(), l in mf(), x in any_f64()) {
        let _ = m.eval(x);
        let _ = m.eval_with_slopes(x, m.slopes());
        let _ = (m.height(), m.support(), m.breakpoints(), m.is_piecewise_linear());
        let set = It2Set { upper: m, lower: l };
        let _ = set.eval(x);
        let _ = set.eval_with_slopes(x, &set.slopes());
        let _ = (set.is_type1(), It2Set::type1(m).eval(x));
        prop_assert_eq!(m.eval(f64::NAN), 0.0);
    }

    #[test]
    fn inference_steps_are_total(
        t in t_norm(), a in interval(), b in interval(), d in any_f64(),
        lo in any_f64(), hi in any_f64(), k in any::<usize>(), n in any::<usize>(), x in any_f64()
    ) {
        let f = firing(t, a, b);
        let mut acc = a;
        accumulate_sum(&mut acc, f);
        accumulate_max(&mut acc, b);
        let _ = (finish(f, d), f.midpoint(), f.scale(d), Interval::point(d), t.apply(lo, hi));
        let u = Universe::new(lo, hi);
        let _ = (u.clamp(x), u.midpoint(), u.sample(k, n), u.sample(k % 8, n % 8));
    }

    #[test]
    fn aggregate_is_total(
        t in t_norm(),
        firings in prop::collection::vec(interval(), 0..6),
        lower in slice(), upper in slice(), n_lo in 0usize..12, n_up in 0usize..12,
        support in prop::collection::vec((0usize..16, 0usize..16), 0..6)
    ) {
        let (mut out_lo, mut out_up) = (vec![f64::NAN; n_lo], vec![f64::NAN; n_up]);
        aggregate(t, &firings, &lower, &upper, &support, &mut out_lo, &mut out_up);
    }
}

/// `aggregate` on a well-formed problem, against values computed by hand:
/// two terms sampled at 3 points, fired at [0.25, 0.5] and [0.5, 1].
#[test]
fn aggregate_by_hand() {
    let lower = [0.0, 0.8, 0.0, /* term 2 */ 0.0, 0.4, 0.6];
    let upper = [0.5, 1.0, 0.5, /* term 2 */ 0.2, 0.6, 0.9];
    let f = [Interval::new(0.25, 0.5), Interval::new(0.5, 1.0)];
    let (mut lo, mut up) = ([0.0; 3], [0.0; 3]);
    let hull = aggregate(TNorm::Min, &f, &lower, &upper, &[(0, 3), (0, 3)], &mut lo, &mut up);
    // L = max(min(LMF_1, 0.25), min(LMF_2, 0.5)); U likewise with 0.5 and 1.
    assert_eq!(lo, [0.0, 0.4, 0.5]);
    assert_eq!(up, [0.5, 0.6, 0.9]);
    assert_eq!(hull, 0..3);
    // Supports narrowed to where each term is non-zero change nothing; a
    // support that leaves out non-zero samples leaves them out (term 2 on
    // sample 2 only: L(1) = 0.25 from term 1, U(1) = 0.5).
    let (mut lo2, mut up2) = ([0.0; 3], [0.0; 3]);
    aggregate(TNorm::Min, &f, &lower, &upper, &[(0, 3), (1, 3)], &mut lo2, &mut up2);
    assert_eq!((lo2, up2), (lo, up));
    let (mut lo2, mut up2) = ([0.0; 3], [0.0; 3]);
    aggregate(TNorm::Min, &f, &lower, &upper, &[(0, 3), (2, 3)], &mut lo2, &mut up2);
    assert_eq!(lo2, [0.0, 0.25, 0.5]);
    assert_eq!(up2, [0.5, 0.5, 0.9]);
    // The hull of the fired terms' supports: term 1 unfired, term 2 on 1..3.
    let g = [Interval::ZERO, Interval::new(0.5, 1.0)];
    let (mut lo3, mut up3) = ([0.0; 3], [0.0; 3]);
    assert_eq!(
        aggregate(TNorm::Min, &g, &lower, &upper, &[(0, 1), (1, 3)], &mut lo3, &mut up3),
        1..3
    );
    assert_eq!((lo3, up3), ([0.0, 0.4, 0.5], [0.0, 0.6, 0.9]));
    // Nothing fired: an empty hull, the outputs untouched.
    let (mut lo3, mut up3) = ([0.0; 3], [0.0; 3]);
    let none = [Interval::ZERO; 2];
    assert_eq!(aggregate(TNorm::Min, &none, &lower, &upper, &[], &mut lo3, &mut up3), 0..0);
    assert_eq!((lo3, up3), ([0.0; 3], [0.0; 3]));
    // The outputs are raised, not overwritten: values above the terms'
    // stay. A table too short for the second term stops after the first.
    let (mut lo, mut up) = ([9.0, 0.0, 0.0], [0.0, 0.0, 9.0]);
    aggregate(TNorm::Min, &f, &lower[..4], &upper[..4], &[], &mut lo, &mut up);
    assert_eq!(lo, [9.0, 0.25, 0.0]);
    assert_eq!(up, [0.5, 0.5, 9.0]);
}

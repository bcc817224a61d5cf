//! Generated code vs the interpreter, bit for bit (`to_bits` on both ends of
//! every output interval): on a grid over each input universe, at every MF
//! breakpoint and its neighbouring floats, and at ≥ 100,000 random inputs per
//! paper spec mixing in-range values, out-of-range values, ±0, ±∞, NaN,
//! `f64::MAX` and subnormals. Also checks that `infer`, `infer_array` and
//! `infer_batch` agree with `infer_interval`.
//!
//! The rule-condition constructs (`or`, parentheses, `not`, hedges), the
//! settings that came with them (`or`, `sampling`, `activation_threshold`,
//! the type-1 defuzzifiers) and the `discrete` shape (input and output,
//! type-1 and IT2) are covered by `specs/examples/*.fzl` (every
//! construct, and the tipper under each defuzzifier), every shape by
//! `docs/shapes/shapes.fzl` (one input per shape), and by twelve random
//! specs (`specs/random/`, made by `random_specs.rs`; `language.rs` checks
//! that they are the generator's output).
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::Interval;
use fuzzy_dsl::core::lanes::{IntervalLanes, LANES, Lanes};
use integration_tests::{FlcRo, FlcRt, FlcRtCentroid, interpreter, interpreter_with};

// The same spec under the other algorithms (each compiled by the macro).
fuzzy_macros::controller!(RtEkm = "../specs/flc_rt.fzl", algorithm = ekm);
fuzzy_macros::controller!(RtEiasc = "../specs/flc_rt.fzl", algorithm = eiasc);
fuzzy_macros::controller!(RtWm = "../specs/flc_rt.fzl", algorithm = wu_mendel);
fuzzy_macros::controller!(RtNt = "../specs/flc_rt.fzl", algorithm = nie_tan);
fuzzy_macros::controller!(
    RoCentroidProduct = "../specs/flc_ro.fzl",
    type_reduction = centroid,
    and = product,
    algorithm = eiasc,
    resolution = 51
);

// Every rule-condition construct (IT2, centroid, midpoint sampling), also
// under centre of sets with the other s-norm and t-norm.
fuzzy_macros::controller!(Connectives = "../specs/examples/connectives_it2.fzl");
fuzzy_macros::controller!(
    ConnectivesCoset = "../specs/examples/connectives_it2.fzl",
    type_reduction = centre_of_sets,
    or = bounded,
    and = min,
    sampling = endpoints
);
// Every shape of the language, as upper and lower MF (the spec of the
// shape plots, one input per shape).
fuzzy_macros::controller!(Shapes = "../docs/shapes/shapes.fzl");
// The type-1 tipper under each defuzzifier.
fuzzy_macros::controller!(Tipper = "../specs/examples/tipper_t1.fzl");
fuzzy_macros::controller!(
    TipperBisector = "../specs/examples/tipper_t1.fzl",
    defuzzifier = bisector
);
fuzzy_macros::controller!(
    TipperMom = "../specs/examples/tipper_t1.fzl",
    defuzzifier = mean_of_maximum,
    or = probabilistic
);
fuzzy_macros::controller!(
    TipperSom = "../specs/examples/tipper_t1.fzl",
    defuzzifier = smallest_of_maximum,
    sampling = endpoints
);
fuzzy_macros::controller!(
    TipperLom = "../specs/examples/tipper_t1.fzl",
    defuzzifier = largest_of_maximum,
    activation_threshold = 0.0
);

/// The random specs: each compiled by `controller!` and compared with the
/// interpreter (`random` points each, besides the grid and the edges).
macro_rules! random_specs {
    ($($name:ident = $path:literal),* $(,)?) => {
        $(fuzzy_macros::controller!($name = $path);)*

        #[test]
        fn random_specs_match_the_interpreter_bit_for_bit() {
            $(compare(&interpreter(concat!("tests/", $path)), $name::infer_array, 2_000);)*
        }
    };
}

random_specs!(
    R00 = "specs/random/r00.fzl",
    R01 = "specs/random/r01.fzl",
    R02 = "specs/random/r02.fzl",
    R03 = "specs/random/r03.fzl",
    R04 = "specs/random/r04.fzl",
    R05 = "specs/random/r05.fzl",
    R06 = "specs/random/r06.fzl",
    R07 = "specs/random/r07.fzl",
    R08 = "specs/random/r08.fzl",
    R09 = "specs/random/r09.fzl",
    R10 = "specs/random/r10.fzl",
    R11 = "specs/random/r11.fzl",
);

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

const SPECIAL: [f64; 10] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    -1e300,
];

/// Interesting values of one input: universe ends, MF breakpoints and their
/// neighbouring floats.
fn edges(spec: &Spec, input: usize) -> Vec<f64> {
    let v = &spec.model().inputs[input];
    let mut xs = vec![v.universe.lo, v.universe.hi];
    for t in &v.terms {
        for mf in [t.set.upper, t.set.lower] {
            let (b, n) = mf.breakpoints();
            xs.extend_from_slice(&b[..n]);
            // Every point of a `discrete` term.
            xs.extend(mf.points().iter().map(|p| p.0));
        }
    }
    let mut out = Vec::new();
    for x in xs {
        out.extend([
            x,
            f64::from_bits(x.to_bits().wrapping_add(1)),
            f64::from_bits(x.to_bits().wrapping_sub(1)),
        ]);
    }
    out.retain(|x| !x.is_nan());
    out
}

/// One random value for `input`: 75 % in range, 10 % outside, 10 % an edge,
/// 5 % a special value.
fn sample(rng: &mut Rng, spec: &Spec, input: usize, edges: &[f64]) -> f64 {
    let u = spec.model().inputs[input].universe;
    let p = rng.unit();
    if p < 0.75 {
        u.lo + rng.unit() * (u.hi - u.lo)
    } else if p < 0.85 {
        let w = u.hi - u.lo;
        if rng.unit() < 0.5 { u.lo - rng.unit() * w } else { u.hi + rng.unit() * w }
    } else if p < 0.95 {
        edges[(rng.next() % edges.len() as u64) as usize]
    } else {
        SPECIAL[(rng.next() % SPECIAL.len() as u64) as usize]
    }
}

fn same(a: &[Interval], b: &[Interval]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.lo.to_bits() == y.lo.to_bits() && x.hi.to_bits() == y.hi.to_bits())
}

/// Compares `generated` with the interpreter at the grid, edge and random
/// points; returns the number of points checked.
fn compare<const N: usize, const M: usize>(
    spec: &Spec,
    generated: impl Fn([f64; N]) -> [Interval; M],
    random: usize,
) -> usize {
    assert_eq!(spec.model().inputs.len(), N);
    assert_eq!(spec.model().outputs.len(), M);
    let mut scratch = fuzzy_dsl::Scratch::default();
    let mut want = [Interval::ZERO; M];
    let mut checked = 0;
    let mut check = |x: [f64; N]| {
        spec.eval_with(&mut scratch, &x, &mut want).unwrap();
        let got = generated(x);
        assert!(same(&got, &want), "inputs {x:?}: generated {got:?} vs interpreter {want:?}");
        assert!(got.iter().all(|y| y.lo.is_finite() && y.hi.is_finite()), "{x:?}: {got:?}");
        checked += 1;
    };
    // Grid: 41 points per universe (ends included) plus specials, all
    // combinations (for N ≤ 2; wider specs get the edges and random points).
    let grid = if N <= 2 { 41 } else { 0 };
    let axes: Vec<Vec<f64>> = (0..N)
        .map(|i| {
            let u = spec.model().inputs[i].universe;
            let mut a: Vec<f64> = (0..grid).map(|k| u.sample(k, 41)).collect();
            a.extend_from_slice(&SPECIAL[..grid.min(SPECIAL.len())]);
            a
        })
        .collect();
    let mut idx = [0usize; N];
    loop {
        if grid == 0 {
            break;
        }
        let mut x = [0.0; N];
        for i in 0..N {
            x[i] = axes[i][idx[i]];
        }
        check(x);
        let mut i = 0;
        while i < N {
            idx[i] += 1;
            if idx[i] < axes[i].len() {
                break;
            }
            idx[i] = 0;
            i += 1;
        }
        if i == N {
            break;
        }
    }
    let edges: Vec<Vec<f64>> = (0..N).map(|i| edges(spec, i)).collect();
    // Every edge of each input against a random value of the others.
    let mut rng = Rng(0x5EED_0FF2_2026 ^ ((N as u64) << 40) ^ M as u64);
    for i in 0..N {
        for &e in &edges[i] {
            let mut x = [0.0; N];
            for (j, xj) in x.iter_mut().enumerate() {
                *xj = if j == i { e } else { sample(&mut rng, spec, j, &edges[j]) };
            }
            check(x);
        }
    }
    for _ in 0..random {
        let mut x = [0.0; N];
        for (j, xj) in x.iter_mut().enumerate() {
            *xj = sample(&mut rng, spec, j, &edges[j]);
        }
        check(x);
    }
    checked
}

#[test]
fn flc_rt_matches_the_interpreter_bit_for_bit() {
    let n = compare(&interpreter("specs/flc_rt.fzl"), FlcRt::infer_array, 100_000);
    assert!(n > 100_000);
}

#[test]
fn flc_ro_matches_the_interpreter_bit_for_bit() {
    let n = compare(&interpreter("specs/flc_ro.fzl"), FlcRo::infer_array, 100_000);
    assert!(n > 100_000);
}

#[test]
fn flc_rt_centroid_matches_the_interpreter_bit_for_bit() {
    let spec = interpreter_with("specs/flc_rt.fzl", &[("type_reduction", "centroid")]);
    compare(&spec, FlcRtCentroid::infer_array, 100_000);
}

#[test]
fn every_algorithm_matches_the_interpreter_bit_for_bit() {
    let rt = |alg| interpreter_with("specs/flc_rt.fzl", &[("algorithm", alg)]);
    compare(&rt("ekm"), RtEkm::infer_array, 20_000);
    compare(&rt("eiasc"), RtEiasc::infer_array, 20_000);
    compare(&rt("exhaustive"), integration_tests::FlcRtExhaustive::infer_array, 20_000);
    compare(&rt("wu_mendel"), RtWm::infer_array, 20_000);
    compare(&rt("nie_tan"), RtNt::infer_array, 20_000);
    let ro = interpreter_with(
        "specs/flc_ro.fzl",
        &[
            ("type_reduction", "centroid"),
            ("and", "product"),
            ("algorithm", "eiasc"),
            ("resolution", "51"),
        ],
    );
    compare(&ro, RoCentroidProduct::infer_array, 20_000);
}

#[test]
fn connectives_match_the_interpreter_bit_for_bit() {
    let spec = interpreter("specs/examples/connectives_it2.fzl");
    compare(&spec, Connectives::infer_array, 50_000);
    let coset = interpreter_with(
        "specs/examples/connectives_it2.fzl",
        &[
            ("type_reduction", "centre_of_sets"),
            ("or", "bounded"),
            ("and", "min"),
            ("sampling", "endpoints"),
        ],
    );
    compare(&coset, ConnectivesCoset::infer_array, 50_000);
}

#[test]
fn every_shape_matches_the_interpreter_bit_for_bit() {
    let n = compare(&interpreter("docs/shapes/shapes.fzl"), Shapes::infer_array, 20_000);
    assert!(n > 20_000);
}

#[test]
fn tipper_defuzzifiers_match_the_interpreter_bit_for_bit() {
    let tipper = |o: &[(&str, &str)]| interpreter_with("specs/examples/tipper_t1.fzl", o);
    compare(&tipper(&[]), Tipper::infer_array, 20_000);
    compare(&tipper(&[("defuzzifier", "bisector")]), TipperBisector::infer_array, 20_000);
    let mom = tipper(&[("defuzzifier", "mean_of_maximum"), ("or", "probabilistic")]);
    compare(&mom, TipperMom::infer_array, 20_000);
    let som = tipper(&[("defuzzifier", "smallest_of_maximum"), ("sampling", "endpoints")]);
    compare(&som, TipperSom::infer_array, 20_000);
    let lom = tipper(&[("defuzzifier", "largest_of_maximum"), ("activation_threshold", "0")]);
    compare(&lom, TipperLom::infer_array, 20_000);
}

/// `infer_lanes` of a two-input controller as a one-point function: the
/// point goes into lane `k mod LANES` of call `k`, the other lanes hold
/// fillers (in range, out of range, NaN), so that lanes are checked to be
/// independent of each other.
fn in_lanes<const M: usize>(
    f: fn(Lanes, Lanes) -> [IntervalLanes; M],
) -> impl Fn([f64; 2]) -> [Interval; M] {
    let calls = std::cell::Cell::new(0usize);
    move |x: [f64; 2]| {
        let l = calls.get() % LANES;
        calls.set(calls.get() + 1);
        let mut a = [0.2, 7.0, f64::NAN, 0.9, -1.0, 1.2, 3.0, 0.05];
        let mut b = [-0.3, 0.1, 2.0, f64::NAN, -9.0, 1.0, 0.6, -2.5];
        (a[l], b[l]) = (x[0], x[1]);
        f(a, b).map(|y| y.lane(l))
    }
}

#[test]
fn lanes_match_the_interpreter_bit_for_bit() {
    let rt = |alg| interpreter_with("specs/flc_rt.fzl", &[("algorithm", alg)]);
    compare(&interpreter("specs/flc_rt.fzl"), in_lanes(FlcRt::infer_lanes), 100_000);
    compare(&interpreter("specs/flc_ro.fzl"), in_lanes(FlcRo::infer_lanes), 20_000);
    let centroid = interpreter_with("specs/flc_rt.fzl", &[("type_reduction", "centroid")]);
    compare(&centroid, in_lanes(FlcRtCentroid::infer_lanes), 20_000);
    let exhaustive = integration_tests::FlcRtExhaustive::infer_lanes;
    compare(&rt("exhaustive"), in_lanes(exhaustive), 100_000);
    compare(&rt("nie_tan"), in_lanes(RtNt::infer_lanes), 20_000);
    compare(&rt("eiasc"), in_lanes(RtEiasc::infer_lanes), 20_000);
    let connectives = interpreter("specs/examples/connectives_it2.fzl");
    compare(&connectives, in_lanes(Connectives::infer_lanes), 20_000);
    let tipper = interpreter_with("specs/examples/tipper_t1.fzl", &[("defuzzifier", "bisector")]);
    compare(&tipper, in_lanes(TipperBisector::infer_lanes), 20_000);
}

#[test]
fn batch_simd_agrees_with_infer() {
    use integration_tests::{FlcRtExhaustive, FlcRtExhaustiveOutput, FlcRtOutput};
    // 2 chunks of LANES and a remainder, every special value somewhere.
    let mut rng = Rng(7);
    let n = 2 * LANES + 3;
    let d: Vec<f64> = (0..n)
        .map(|k| if k % 5 == 4 { SPECIAL[k % SPECIAL.len()] } else { rng.unit() * 7.0 - 0.5 })
        .collect();
    let th: Vec<f64> = (0..n)
        .map(|k| if k % 7 == 6 { SPECIAL[k % SPECIAL.len()] } else { rng.unit() * 8.0 - 4.0 })
        .collect();
    let sentinel = FlcRtOutput { v_r: -1.0, v_l: -1.0 };
    let mut out = vec![sentinel; n + 4];
    assert_eq!(FlcRt::infer_batch_simd(&d, &th, &mut out), n);
    let mut ex = vec![FlcRtExhaustiveOutput::default(); n];
    assert_eq!(FlcRtExhaustive::infer_batch_simd(&d, &th, &mut ex), n);
    for k in 0..n {
        let (want, want_ex) = (FlcRt::infer(d[k], th[k]), FlcRtExhaustive::infer(d[k], th[k]));
        assert_eq!(out[k].v_r.to_bits(), want.v_r.to_bits(), "{k}");
        assert_eq!(out[k].v_l.to_bits(), want.v_l.to_bits(), "{k}");
        assert_eq!(ex[k].v_r.to_bits(), want_ex.v_r.to_bits(), "{k}");
        assert_eq!(ex[k].v_l.to_bits(), want_ex.v_l.to_bits(), "{k}");
    }
    assert!(out[n..].iter().all(|o| *o == sentinel));
    // The common length: a shorter input slice bounds it.
    assert_eq!(FlcRt::infer_batch_simd(&d[..LANES + 1], &th, &mut out), LANES + 1);
    assert_eq!(FlcRt::infer_batch_simd(&[], &th, &mut out), 0);
}

#[test]
fn entry_points_agree() {
    let d = [0.0, 0.3, 1.0, 2.5, 7.0, f64::NAN, f64::INFINITY, -1.0];
    let th = [-3.0, -0.7, 0.0, 0.2, 1.6, 3.1, f64::NEG_INFINITY];
    let mut out = [integration_tests::FlcRtOutput::default(); 10];
    // Mismatched lengths: the common length (7) is processed, the rest untouched.
    let sentinel = integration_tests::FlcRtOutput { v_r: -1.0, v_l: -1.0 };
    out.fill(sentinel);
    assert_eq!(FlcRt::infer_batch(&d, &th, &mut out), 7);
    for k in 0..7 {
        let iv = FlcRt::infer_interval(d[k], th[k]);
        let y = FlcRt::infer(d[k], th[k]);
        assert_eq!(out[k], y);
        assert_eq!(y, iv.midpoint());
        assert_eq!(FlcRt::infer_array([d[k], th[k]]), iv.to_array());
        assert_eq!(y.to_array(), [iv.v_r.midpoint(), iv.v_l.midpoint()]);
    }
    assert!(out[7..].iter().all(|o| *o == sentinel));
    assert_eq!(FlcRt::infer_batch(&d, &th, &mut []), 0);
    assert_eq!(FlcRt::infer_batch(&[], &th, &mut out), 0);
}

#[test]
fn constants_describe_the_spec() {
    let spec = interpreter("specs/flc_rt.fzl");
    let m = spec.model();
    assert_eq!(FlcRt::NAME, m.name);
    assert_eq!(FlcRt::INPUTS, ["d_rt", "theta_rt"]);
    assert_eq!(FlcRt::OUTPUTS, ["v_r", "v_l"]);
    assert_eq!(FlcRt::RULES, m.rules.len());
    assert_eq!(FlcRt::INPUT_UNITS, [Some("m"), Some("rad")]);
    assert_eq!(FlcRt::OUTPUT_UNITS, [Some("m/s"), Some("m/s")]);
    for (u, v) in FlcRt::INPUT_UNIVERSES.iter().zip(&m.inputs) {
        assert_eq!(*u, v.universe);
    }
    for (u, v) in FlcRt::OUTPUT_UNIVERSES.iter().zip(&m.outputs) {
        assert_eq!(*u, v.universe);
    }
    assert_eq!(FlcRt::OUTPUT_DEFAULTS, [0.0, 0.0]);
    assert!(FlcRt::SPEC_PATH.ends_with("specs/flc_rt.fzl"), "{}", FlcRt::SPEC_PATH);
}

/// `infer_batch_sparse` (the batch sorted by sparse-firing arm, each arm in
/// lanes) equals `infer` per element bit for bit: random inputs of the
/// exhaustive spec (in and out of range, breakpoints and their neighbours,
/// ±0, ±∞, NaN, subnormals) in batches whose lengths are not multiples of
/// `LANES` and cross the sort's block of `fuzzy_dsl::core::arms::BLOCK`,
/// and batches all in one arm; only the common length is written.
#[test]
fn batch_sparse_agrees_with_infer() {
    use fuzzy_dsl::core::arms::BLOCK;
    use integration_tests::{FlcRtExhaustive, FlcRtExhaustiveOutput};
    let spec = interpreter_with("specs/flc_rt.fzl", &[("algorithm", "exhaustive")]);
    let edges: Vec<Vec<f64>> = (0..2).map(|i| edges(&spec, i)).collect();
    let mut rng = Rng(0x0BA7_C4E5_0A12);
    let sentinel = FlcRtExhaustiveOutput { v_r: -1.0, v_l: -1.0 };
    let check = |d: &[f64], th: &[f64]| {
        let n = d.len().min(th.len());
        let mut out = vec![sentinel; n + 3];
        assert_eq!(FlcRtExhaustive::infer_batch_sparse(d, th, &mut out), n);
        for k in 0..n {
            let want = FlcRtExhaustive::infer(d[k], th[k]);
            let (got, at) = (out[k], (d[k], th[k]));
            assert_eq!(got.v_r.to_bits(), want.v_r.to_bits(), "{k} of {n} at {at:?}");
            assert_eq!(got.v_l.to_bits(), want.v_l.to_bits(), "{k} of {n} at {at:?}");
        }
        assert!(out[n..].iter().all(|o| *o == sentinel));
    };
    let mut checked = 0;
    for len in
        [0, 1, 2, LANES - 1, LANES, LANES + 1, 100, BLOCK - 1, BLOCK, BLOCK + 1, 2 * BLOCK + 9]
    {
        for _ in 0..20 {
            let d: Vec<f64> = (0..len).map(|_| sample(&mut rng, &spec, 0, &edges[0])).collect();
            let th: Vec<f64> = (0..len).map(|_| sample(&mut rng, &spec, 1, &edges[1])).collect();
            check(&d, &th);
            checked += len;
        }
    }
    assert!(checked > 100_000, "{checked}");
    // All in one arm (d_rt is B, theta_rt is Z or P), and all NaN.
    let d: Vec<f64> = (0..BLOCK + 5).map(|k| 3.0 + (k % 17) as f64 * 0.1).collect();
    let th: Vec<f64> = (0..BLOCK + 5).map(|k| 0.01 + (k % 13) as f64 * 0.03).collect();
    check(&d, &th);
    check(&[f64::NAN; 19], &th);
    // The common length: a shorter input slice bounds it.
    check(&d[..LANES + 3], &th);
    check(&[], &th);
}

/// `precision = f32` in lanes (`LANES_F32 = 16` `f32` inputs side by side):
/// `infer_batch_simd` of the exhaustive controller (the dense body,
/// vectorised) and of the KM one (lane by lane) equal the `f32` `infer` per
/// element bit for bit, on random inputs (in and out of range, breakpoints
/// and their neighbouring `f32` values, ±0, ±∞, NaN, subnormals) in batches
/// whose lengths are not multiples of `LANES_F32`; only the common length
/// is written.
#[test]
fn batch_simd_f32_agrees_with_infer() {
    use fuzzy_dsl::core::lanes::LANES_F32;
    use integration_tests::{
        FlcRtExhaustiveF32, FlcRtExhaustiveF32Output, FlcRtF32, FlcRtF32Output,
    };
    const SPECIAL_F32: [f32; 8] =
        [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.0, -0.0, f32::MAX, f32::MIN_POSITIVE, 1e-45];
    let spec = interpreter_with("specs/flc_rt.fzl", &[("algorithm", "exhaustive")]);
    // Edges rounded to f32, and their f32 neighbours.
    let edges: Vec<Vec<f32>> = (0..2)
        .map(|i| {
            edges(&spec, i)
                .iter()
                .flat_map(|&x| {
                    let b = (x as f32).to_bits();
                    [b, b.wrapping_add(1), b.wrapping_sub(1)].map(f32::from_bits)
                })
                .filter(|x| !x.is_nan())
                .collect()
        })
        .collect();
    let mut rng = Rng(0xF32_1A4E5);
    let mut draw = |i: usize| {
        if rng.unit() < 0.1 {
            let e = &edges[i];
            e[(rng.next() % e.len() as u64) as usize]
        } else if rng.unit() < 0.05 {
            SPECIAL_F32[(rng.next() % SPECIAL_F32.len() as u64) as usize]
        } else {
            sample(&mut rng, &spec, i, &[0.0]) as f32
        }
    };
    let mut checked = 0;
    for len in [0, 1, LANES_F32 - 1, LANES_F32, LANES_F32 + 1, 3 * LANES_F32 + 5, 1000] {
        for _ in 0..if len >= 1000 { 100 } else { 20 } {
            let d: Vec<f32> = (0..len).map(|_| draw(0)).collect();
            let th: Vec<f32> = (0..len).map(|_| draw(1)).collect();
            let sentinel = FlcRtExhaustiveF32Output { v_r: -1.0, v_l: -1.0 };
            let mut ex = vec![sentinel; len + 3];
            assert_eq!(FlcRtExhaustiveF32::infer_batch_simd(&d, &th, &mut ex), len);
            let mut km = vec![FlcRtF32Output { v_r: -1.0, v_l: -1.0 }; len + 3];
            assert_eq!(FlcRtF32::infer_batch_simd(&d, &th, &mut km), len);
            for k in 0..len {
                let at = (d[k], th[k]);
                let (want, want_km) =
                    (FlcRtExhaustiveF32::infer(at.0, at.1), FlcRtF32::infer(at.0, at.1));
                assert_eq!(ex[k].v_r.to_bits(), want.v_r.to_bits(), "{k} of {len} at {at:?}");
                assert_eq!(ex[k].v_l.to_bits(), want.v_l.to_bits(), "{k} of {len} at {at:?}");
                assert_eq!(km[k].v_r.to_bits(), want_km.v_r.to_bits(), "{k} of {len} at {at:?}");
                assert_eq!(km[k].v_l.to_bits(), want_km.v_l.to_bits(), "{k} of {len} at {at:?}");
            }
            assert!(ex[len..].iter().all(|o| *o == sentinel));
            checked += len;
        }
    }
    assert!(checked > 100_000, "{checked}");
    // The common length: a shorter input slice bounds it.
    let mut out = vec![FlcRtExhaustiveF32Output::default(); 40];
    assert_eq!(FlcRtExhaustiveF32::infer_batch_simd(&[0.5; 40], &[0.1; 17], &mut out), 17);
}

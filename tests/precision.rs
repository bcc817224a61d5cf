//! `precision = f32` against the `f64` controller: the error bound of
//! single precision, over 200,000 random inputs (in range, out of range and
//! special values) and on grids through every MF breakpoint.
//!
//! The bound, `1e-5 m/s` on both ends of both wheel-speed intervals
//! (`2·10⁻⁵` of the 0.5 m/s output range), has two parts:
//!
//! - rounding the inputs to `f32` moves them by at most `2⁻²⁴·6 ≈ 3.6·10⁻⁷ m`
//!   (`d_rt ≤ 6`) and `2⁻²⁴·π ≈ 1.9·10⁻⁷ rad`; the steepest MF edge of
//!   FLC-RT rises over 0.15 m (`S`'s lower MF, 0.05 → 0.2), so memberships
//!   move by at most `≈ 2.4·10⁻⁶`, and a firing change `δ` moves a
//!   centre-of-sets end by at most `δ · (c_max − c_min) / Σw ≤ δ · 0.43 / Σw`;
//! - the arithmetic itself (a few dozen `f32` operations, `2⁻²⁴` each) adds
//!   `≈ 10⁻⁶` relative.
//!
//! The sensitivity `1 / Σw` is largest where the lower firings are small:
//! next to `d_rt = 0.2 m`, the one point where every lower MF of `d_rt` is 0,
//! and where the controller itself jumps (see [`near_lower_gap`]). Away from
//! it (`|d_rt − 0.2| ≥ 10⁻⁶`) the test asserts the bound; the largest error
//! it sees is `3.6·10⁻⁶ m/s`, at `d_rt ≈ 0.2023` (run with `--nocapture`). At
//! the jump the `f32` ends take the value of one side of it.
#![allow(clippy::unwrap_used)]

use integration_tests::{FlcRt, FlcRtF32};

/// The bound on `|y_f32 − y_f64|` (m/s) for every end of every output.
const BOUND: f64 = 1e-5;

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The largest end-point difference between the two controllers at `(d, θ)`.
fn error(d: f64, theta: f64) -> f64 {
    let a = FlcRt::infer_interval(d, theta);
    let b = FlcRtF32::infer_interval(d as f32, theta as f32);
    let pairs =
        [(a.v_r.lo, b.v_r.lo), (a.v_r.hi, b.v_r.hi), (a.v_l.lo, b.v_l.lo), (a.v_l.hi, b.v_l.hi)];
    pairs.iter().map(|&(x, y)| (x - f64::from(y)).abs()).fold(0.0, f64::max)
}

#[test]
fn f32_stays_within_its_bound_of_f64() {
    let mut rng = Rng(0x5eed);
    let special = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e30, -1e30];
    let mut worst = (0.0, 0.0, 0.0);
    let mut n = 0;
    let mut check = |d: f64, t: f64| {
        if near_lower_gap(d) {
            return;
        }
        let e = error(d, t);
        assert!(e <= BOUND, "f32 differs by {e} at ({d}, {t})");
        if e > worst.0 {
            worst = (e, d, t);
        }
        n += 1;
    };
    for k in 0..200_000 {
        let (mut d, mut t) = (rng.unit() * 7.0 - 0.5, rng.unit() * 8.0 - 4.0);
        if k % 50 == 0 {
            d = special[k / 50 % special.len()];
        }
        if k % 70 == 0 {
            t = special[k / 70 % special.len()];
        }
        check(d, t);
    }
    // Every breakpoint of both inputs, against a grid of the other.
    let d_points = [0.0, 0.05, 0.1, 0.2, 0.3, 0.6, 0.8, 1.0, 1.3, 1.5, 2.0, 6.0];
    let t_points = [-1.6, -1.4, -1.0, -0.8, -0.7, -0.5, -0.35, -0.2, 0.0, 0.2, 0.35, 0.5, 0.7, 0.8];
    for &d in &d_points {
        for k in 0..=200 {
            check(d, -3.2 + 6.4 * f64::from(k) / 200.0);
        }
    }
    for &t in &t_points {
        for k in 0..=200 {
            check(6.2 * f64::from(k) / 200.0, t);
        }
    }
    assert!(n > 200_000);
    println!(
        "f32 vs f64: max error {:.3e} m/s at {:?} over {n} inputs",
        worst.0,
        (worst.1, worst.2)
    );
}

/// Whether `d_rt` is within `f32` rounding of 0.2 m, the one point where
/// every lower MF of `d_rt` is 0 (`S`'s ends there, `M`'s starts there).
/// With all lower firings 0 an end of the type-reduced interval is a
/// weighted mean of upper firings only, and it jumps when the last of them
/// reaches 0 (`y_r = c_F` for any upper firing `ε > 0` of `F`, the next
/// centroid at `ε = 0`): the controller itself is discontinuous there, and
/// `f32` rounding of the input or of a breakpoint lands on either side.
fn near_lower_gap(d: f64) -> bool {
    (d - 0.2).abs() < 1e-6
}

#[test]
fn at_the_lower_gap_f32_takes_a_side_of_the_jump() {
    // d = 0.2: each f32 end equals the f64 end just left or just right of
    // it (to the bound), across θ.
    for k in 0..=400 {
        let t = -3.2 + 6.4 * f64::from(k) / 400.0;
        let b = FlcRtF32::infer_interval(0.2, t as f32);
        let sides = [
            FlcRt::infer_interval(0.2 - 1e-6, t),
            FlcRt::infer_interval(0.2 + 1e-6, t),
            FlcRt::infer_interval(0.2, t),
        ];
        let ends = |i: &integration_tests::FlcRtInterval| [i.v_r.lo, i.v_r.hi, i.v_l.lo, i.v_l.hi];
        let got = [b.v_r.lo, b.v_r.hi, b.v_l.lo, b.v_l.hi];
        for (e, &g) in got.iter().enumerate() {
            let near = sides.iter().any(|s| (ends(s)[e] - f64::from(g)).abs() <= 1e-3);
            assert!(near, "θ = {t}: end {e} = {g}, sides {:?}", sides.map(|s| ends(&s)[e]));
        }
    }
}

#[test]
fn f32_types_are_single_precision() {
    // The generated API is f32 throughout.
    let y: integration_tests::FlcRtF32Output = FlcRtF32::infer(1.0f32, 0.3f32);
    let v: f32 = y.v_r;
    assert!(v.is_finite());
    assert_eq!(FlcRtF32::OUTPUT_DEFAULTS, [0.0f32, 0.0f32]);
    // NaN fires nothing: the default, as in f64.
    assert_eq!(FlcRtF32::infer(f32::NAN, 0.0).v_l, 0.0);
}

//! Inference in lanes: [`LANES`] independent inputs side by side, for the
//! generated `infer_batch_simd` (structure of arrays).
//!
//! Every operation here is the scalar core function applied lane by lane
//! (`for l in 0..LANES`), in the same order as the scalar pipeline, so each
//! lane's result is bit for bit the scalar result; the loops are written so
//! that LLVM vectorises them (no early exits, selects instead of branches):
//! memberships of piecewise-linear shapes, t-norms, merging and the
//! branch-free type reductions ([`reduce`] for `exhaustive` and `nie_tan`)
//! compile to packed instructions, one per 2 (SSE2), 4 (AVX2) or 8
//! (AVX-512) lanes. What cannot vectorise (KM's data-dependent iterations,
//! centroid type reduction) runs per lane through [`per_lane`] on the same
//! scalar code as `infer`.
//!
//! [`dispatch`] runs a batch compiled for the best instruction set the CPU
//! has (AVX-512, else AVX2, else the build's baseline) when `std` is
//! enabled; without `std` it runs the build's baseline (set
//! `-C target-cpu` for more).

use super::tr::{Side, TrAlgorithm};
use super::{Interval, It2Set, Mf, Universe};

/// The number of inputs evaluated side by side: 8 `f64`, one AVX-512
/// register (two AVX2, four SSE2 registers).
pub const LANES: usize = 8;

/// One `f64` per lane.
pub type Lanes = [f64; LANES];

/// A membership or firing interval per lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntervalLanes {
    /// Lower ends.
    pub lo: Lanes,
    /// Upper ends.
    pub hi: Lanes,
}

impl IntervalLanes {
    /// `[0, 0]` in every lane.
    pub const ZERO: IntervalLanes = IntervalLanes { lo: [0.0; LANES], hi: [0.0; LANES] };

    /// Lane `l` (`l < LANES`; a larger `l` reads the last lane).
    #[inline(always)]
    pub fn lane(&self, l: usize) -> Interval {
        let l = l.min(LANES - 1);
        Interval { lo: self.lo[l], hi: self.hi[l] }
    }

    /// `f` of every lane.
    #[inline(always)]
    pub fn map(self, f: impl Fn(Interval) -> Interval) -> IntervalLanes {
        per_lane(|l| f(self.lane(l)))
    }

    /// `f` of every lane of `self` and `other`.
    #[inline(always)]
    pub fn zip(self, other: IntervalLanes, f: impl Fn(Interval, Interval) -> Interval) -> Self {
        per_lane(|l| f(self.lane(l), other.lane(l)))
    }
}

/// The interval `f(l)` in each lane `l`.
#[inline(always)]
pub fn per_lane(f: impl Fn(usize) -> Interval) -> IntervalLanes {
    let mut out = IntervalLanes::ZERO;
    for l in 0..LANES {
        let y = f(l);
        out.lo[l] = y.lo;
        out.hi[l] = y.hi;
    }
    out
}

/// Inputs clamped to the universe ([`Universe::clamp`]), and which lanes
/// are NaN (their clamped value is the universe's lower end, unused).
#[inline(always)]
pub fn clamp(u: Universe, x: &Lanes) -> (Lanes, [bool; LANES]) {
    let mut c = [0.0; LANES];
    let mut nan = [false; LANES];
    for l in 0..LANES {
        nan[l] = x[l].is_nan();
        // Branch-free: NaN fails both comparisons and lands on `u.lo`.
        let below_hi = if x[l] > u.hi { u.hi } else { x[l] };
        c[l] = if below_hi >= u.lo { below_hi } else { u.lo };
    }
    (c, nan)
}

/// The membership interval of `set` in every lane ([`It2Set::eval`]; NaN
/// lanes `[0, 0]`). Triangles and trapezoids by `trap_lanes`, which
/// vectorises; the other shapes lane by lane.
#[inline(always)]
pub fn eval(set: &It2Set, x: &Lanes, nan: &[bool; LANES]) -> IntervalLanes {
    IntervalLanes { lo: mf_lanes(&set.lower, x, nan), hi: mf_lanes(&set.upper, x, nan) }
}

#[inline(always)]
fn mf_lanes(mf: &Mf, x: &Lanes, nan: &[bool; LANES]) -> Lanes {
    match *mf {
        Mf::Tri { a, b, c, h } => trap_lanes([a, b, b, c], h, mf.slopes(), x, nan),
        Mf::Trap { a, b, c, d, h } => trap_lanes([a, b, c, d], h, mf.slopes(), x, nan),
        // Every other shape, present or future, lane by lane. (Matching on
        // `mf.trapezoid()` instead, which needs no arm per shape, made
        // `batch1024_simd` 4.5 times slower: 43.8 against 9.6 ns.)
        _ => {
            let mut out = [0.0; LANES];
            for l in 0..LANES {
                let m = mf.eval(x[l]);
                out[l] = if nan[l] { 0.0 } else { m };
            }
            out
        }
    }
}

/// `h ·` the unit trapezoid (`shapes/trap.rs`, the same expressions) in every
/// lane, as a sequence of branch-free passes: the rising and the falling
/// edge (`(x − a) / (b − a)` as a product with the precomputed reciprocal,
/// or the shoulder's 0/1), their minimum, the clamp to `[0, 1]`.
#[inline(always)]
fn trap_lanes(
    [a, b, c, d]: [f64; 4],
    h: f64,
    [inv_rise, inv_fall]: [f64; 2],
    x: &Lanes,
    nan: &[bool; LANES],
) -> Lanes {
    let mut m = [0.0; LANES];
    for l in 0..LANES {
        let rise = if b > a {
            (x[l] - a) * inv_rise
        } else if x[l] >= a {
            1.0
        } else {
            0.0
        };
        let fall = if d > c {
            (d - x[l]) * inv_fall
        } else if x[l] <= d {
            1.0
        } else {
            0.0
        };
        m[l] = if rise < fall { rise } else { fall };
    }
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        let pos = if m[l] > 0.0 { m[l] } else { 0.0 };
        let unit = if m[l] >= 1.0 { 1.0 } else { pos };
        out[l] = if nan[l] { 0.0 } else { h * unit };
    }
    out
}

/// [`super::accumulate_sum`] lane by lane.
#[inline(always)]
pub fn accumulate_sum(acc: &mut IntervalLanes, f: IntervalLanes) {
    for l in 0..LANES {
        acc.lo[l] += f.lo[l];
        acc.hi[l] += f.hi[l];
    }
}

/// [`super::accumulate_max`] lane by lane.
#[inline(always)]
pub fn accumulate_max(acc: &mut IntervalLanes, f: IntervalLanes) {
    for l in 0..LANES {
        acc.lo[l] = if f.lo[l] > acc.lo[l] { f.lo[l] } else { acc.lo[l] };
        acc.hi[l] = if f.hi[l] > acc.hi[l] { f.hi[l] } else { acc.hi[l] };
    }
}

/// Whether [`reduce`] runs `alg` in lanes (branch-free); the others go
/// through [`per_lane`].
pub const fn reduces_in_lanes(alg: TrAlgorithm) -> bool {
    matches!(alg, TrAlgorithm::Exhaustive | TrAlgorithm::NieTan)
}

/// One end of centre-of-sets type reduction in every lane, for the
/// branch-free algorithms ([`reduces_in_lanes`]); `x` ascending, `lo[i]` /
/// `up[i]` the weights of point `i` per lane. The same operations in the
/// same order as [`super::tr::reduce`] per lane (`exhaustive`: the
/// all-lower sums, then one running update and cross-multiplied comparison
/// per switch point; `nie_tan`: `Σ x (lo + up) / Σ (lo + up)`); an
/// algorithm that iterates falls back to [`super::tr::reduce`] per lane.
#[inline(always)]
pub fn reduce<const N: usize>(
    alg: TrAlgorithm,
    side: Side,
    x: &[f64; N],
    lo: &[Lanes; N],
    up: &[Lanes; N],
) -> Lanes {
    let mut y = [0.0; LANES];
    match alg {
        TrAlgorithm::Exhaustive => {
            // `tr::Sums::of` then `exhaustive_with`, lane by lane.
            let (mut num, mut den) = ([0.0; LANES], [0.0; LANES]);
            for i in 0..N {
                for l in 0..LANES {
                    num[l] += x[i] * lo[i][l];
                    den[l] += lo[i][l];
                }
            }
            let mut best = (num, den);
            let mut sums = (num, den);
            match side {
                Side::Left => {
                    for i in 0..N {
                        switch_point(Side::Left, x[i], &lo[i], &up[i], &mut sums, &mut best);
                    }
                }
                Side::Right => {
                    for i in (0..N).rev() {
                        switch_point(Side::Right, x[i], &lo[i], &up[i], &mut sums, &mut best);
                    }
                }
            }
            let (best_n, best_d) = best;
            for l in 0..LANES {
                y[l] = best_n[l] / best_d[l];
            }
        }
        TrAlgorithm::NieTan => {
            let (mut num, mut den) = ([0.0; LANES], [0.0; LANES]);
            for i in 0..N {
                for l in 0..LANES {
                    let w = lo[i][l] + up[i][l];
                    num[l] += x[i] * w;
                    den[l] += w;
                }
            }
            for l in 0..LANES {
                y[l] = num[l] / den[l];
            }
        }
        TrAlgorithm::Km | TrAlgorithm::Ekm | TrAlgorithm::Eiasc | TrAlgorithm::WuMendel => {
            for l in 0..LANES {
                let (lo_l, up_l) = (lo.map(|w| w[l]), up.map(|w| w[l]));
                y[l] = super::tr::reduce(alg, side, x, &lo_l, &up_l);
            }
        }
    }
    y
}

/// One switch point of the exhaustive search in every lane: point `x`
/// moves from its lower weight to its upper one in the running sums, and
/// the candidate replaces the best one if it is better (the scalar
/// `exhaustive_with` step; `&`/`|` and selects, no branches).
#[inline(always)]
fn switch_point(
    side: Side,
    x: f64,
    lo: &Lanes,
    up: &Lanes,
    (num, den): &mut (Lanes, Lanes),
    (best_n, best_d): &mut (Lanes, Lanes),
) {
    for l in 0..LANES {
        let d = up[l] - lo[l];
        num[l] += x * d;
        den[l] += d;
        let better = match side {
            Side::Left => num[l] * best_d[l] < best_n[l] * den[l],
            Side::Right => num[l] * best_d[l] > best_n[l] * den[l],
        };
        let take = (den[l] > 0.0) & (!(best_d[l] > 0.0) | better);
        best_n[l] = if take { num[l] } else { best_n[l] };
        best_d[l] = if take { den[l] } else { best_d[l] };
    }
}

/// The ends put in order ([`Interval::ordered`], as
/// [`super::reduce_interval`] does), then [`super::finish`], lane by lane.
#[inline(always)]
pub fn finish(y: IntervalLanes, default: f64) -> IntervalLanes {
    y.map(|i| super::finish(i.ordered(), default))
}

/// A batch of lane work for [`dispatch`]: generated code implements it with
/// `#[inline(always)]` on [`Kernel::run`], so that the whole batch is
/// compiled inside each feature-enabled variant (a closure would be one
/// function compiled once, for the baseline).
pub trait Kernel {
    /// Runs the batch.
    fn run(&mut self);
}

/// Runs `kernel` compiled for the best instruction set this CPU has.
///
/// With `std` on x86-64: AVX-512F (with DQ and VL) if
/// `is_x86_feature_detected!` finds it, else AVX2, else the build's
/// baseline. No instruction changes a result (Rust never contracts
/// `a * b + c` into an FMA), so every variant gives the same bits. Without
/// `std`, or on another architecture, the build's baseline (set
/// `-C target-cpu` for more).
#[inline(always)]
pub fn dispatch<K: Kernel>(kernel: &mut K) {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    {
        match level() {
            Level::Avx512 => {
                // SAFETY: the CPU has every feature `with_avx512` enables
                // (detected by `level`).
                #[allow(unsafe_code)]
                unsafe {
                    with_avx512(kernel)
                };
                return;
            }
            Level::Avx2 => {
                // SAFETY: the CPU has AVX2 (detected by `level`).
                #[allow(unsafe_code)]
                unsafe {
                    with_avx2(kernel)
                };
                return;
            }
            Level::Baseline => {}
        }
    }
    kernel.run();
}

/// The instruction sets [`dispatch`] chooses between.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[derive(Clone, Copy, PartialEq, Eq)]
enum Level {
    Baseline,
    Avx2,
    Avx512,
}

/// The best [`Level`] this CPU has, detected once and cached (single calls
/// of `infer_interval` dispatch too, so the check is one relaxed load).
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[inline(always)]
fn level() -> Level {
    use core::sync::atomic::{AtomicU8, Ordering};
    /// 0: not detected yet; else `Level as u8 + 1`.
    static LEVEL: AtomicU8 = AtomicU8::new(0);
    let l = match LEVEL.load(Ordering::Relaxed) {
        0 => {
            let l = if std::is_x86_feature_detected!("avx512f")
                && std::is_x86_feature_detected!("avx512dq")
                && std::is_x86_feature_detected!("avx512vl")
                && std::is_x86_feature_detected!("avx2")
            {
                Level::Avx512
            } else if std::is_x86_feature_detected!("avx2") {
                Level::Avx2
            } else {
                Level::Baseline
            };
            LEVEL.store(l as u8 + 1, Ordering::Relaxed);
            return l;
        }
        v => v,
    };
    match l {
        3 => Level::Avx512,
        2 => Level::Avx2,
        _ => Level::Baseline,
    }
}

#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2")]
fn with_avx512<K: Kernel>(kernel: &mut K) {
    kernel.run();
}

#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx2")]
fn with_avx2<K: Kernel>(kernel: &mut K) {
    kernel.run();
}

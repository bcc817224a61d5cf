//! Inference in lanes: [`LANES`] independent inputs side by side, for the
//! generated `infer_lanes` and `infer_batch_simd` (structure of arrays).
//!
//! `precision = f32` controllers run [`LANES_F32`] lanes of `f32` (the
//! same register width, twice the inputs).
//!
//! The generated `infer_lanes` is a loop over the lanes around the scalar
//! inference of one lane, so each lane's result is the scalar result by
//! construction. Where that scalar code is branch-free (centre of sets
//! reduced by `exhaustive` or `nie_tan` over triangles and trapezoids:
//! the branch-free type reductions compare and select, and the trapezoid's
//! `if`s are selects too), LLVM's loop vectoriser compiles the loop body
//! once for all lanes, one packed instruction per 2 (SSE2), 4 (AVX2) or 8
//! (AVX-512) lanes; elsewhere the lanes run one after the other.
//!
//! [`dispatch`] runs a batch compiled for the best instruction set the CPU
//! has (AVX-512, else AVX2, else the build's baseline) when `std` is
//! enabled; without `std` it runs the build's baseline (set
//! `-C target-cpu` for more).

/// The number of inputs evaluated side by side: 8 `f64`, one AVX-512
/// register (two AVX2, four SSE2 registers).
pub const LANES: usize = 8;

/// The number of `f32` inputs evaluated side by side (`precision = f32`):
/// 16, the same 64 bytes as [`LANES`] `f64` (one AVX-512 register).
pub const LANES_F32: usize = 16;

/// One `f64` per lane.
pub type Lanes = [f64; LANES];

/// One `f32` per lane (`precision = f32`).
pub type LanesF32 = [f32; LANES_F32];

/// A type-reduced interval per lane: `N` lanes of `F` ([`LANES`] of `f64`
/// by default; [`IntervalLanesF32`] for `precision = f32`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntervalLanes<F = f64, const N: usize = LANES> {
    /// Lower ends.
    pub lo: [F; N],
    /// Upper ends.
    pub hi: [F; N],
}

/// [`IntervalLanes`] of [`LANES_F32`] `f32` lanes.
pub type IntervalLanesF32 = IntervalLanes<f32, LANES_F32>;

impl<F: super::Float, const N: usize> IntervalLanes<F, N> {
    /// `[0, 0]` in every lane.
    pub const ZERO: IntervalLanes<F, N> = IntervalLanes { lo: [F::ZERO; N], hi: [F::ZERO; N] };

    /// Lane `l` (`l < N`; a larger `l` reads the last lane).
    #[inline(always)]
    pub fn lane(&self, l: usize) -> super::Interval<F> {
        let l = l.min(N.saturating_sub(1));
        super::Interval { lo: self.lo[l], hi: self.hi[l] }
    }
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

//! The floating-point types the core computes in: `f64` (the default, and
//! the interpreter's) and `f32` (`precision = f32`, for microcontrollers
//! with a single-precision FPU).
//!
//! Every core function is generic over [`Float`]; at `f64` it performs
//! exactly the operations it did before it was generic (the same `libm`
//! functions), so results do not depend on which type parameter spelled
//! them. Literals are written `F::lit(0.5)`: exact for `f64`, rounded to
//! nearest for `f32`.

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// `f32` or `f64`.
pub trait Float:
    Copy
    + PartialOrd
    + PartialEq
    + Debug
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// NaN.
    const NAN: Self;
    /// π.
    const PI: Self;
    /// `v` in this type (rounded to nearest for `f32`).
    fn lit(v: f64) -> Self;
    /// The value as `f64` (exact).
    fn to_f64(self) -> f64;
    /// `self != self`.
    fn is_nan(self) -> bool;
    /// `eˣ` (`libm`).
    fn exp(self) -> Self;
    /// `√x` (`libm`).
    fn sqrt(self) -> Self;
    /// `|x|` (`libm`).
    fn abs(self) -> Self;
    /// `cos x` (`libm`).
    fn cos(self) -> Self;
    /// `xʸ` (`libm`).
    fn pow(self, y: Self) -> Self;
    /// The larger of two numbers that are not NaN (IEEE `maxNum`, the
    /// other one if one is NaN; `+0` or `−0` when they are zeros of both
    /// signs). Packed, it is a `max` instruction, where a select stored
    /// back over its operand (`if a > *o { a } else { *o }`) becomes a
    /// masked store, slow on AMD cores.
    fn max(self, other: Self) -> Self;
}

impl Float for f64 {
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
    const NAN: f64 = f64::NAN;
    const PI: f64 = core::f64::consts::PI;
    #[inline(always)]
    fn lit(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline(always)]
    fn is_nan(self) -> bool {
        f64::is_nan(self)
    }
    #[inline(always)]
    fn exp(self) -> f64 {
        libm::exp(self)
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        libm::fabs(self)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        libm::cos(self)
    }
    #[inline(always)]
    fn max(self, other: f64) -> f64 {
        f64::max(self, other)
    }
    #[inline(always)]
    fn pow(self, y: f64) -> f64 {
        libm::pow(self, y)
    }
}

impl Float for f32 {
    const ZERO: f32 = 0.0;
    const ONE: f32 = 1.0;
    const NAN: f32 = f32::NAN;
    const PI: f32 = core::f32::consts::PI;
    #[inline(always)]
    fn lit(v: f64) -> f32 {
        v as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline(always)]
    fn is_nan(self) -> bool {
        f32::is_nan(self)
    }
    #[inline(always)]
    fn exp(self) -> f32 {
        libm::expf(self)
    }
    #[inline(always)]
    fn sqrt(self) -> f32 {
        libm::sqrtf(self)
    }
    #[inline(always)]
    fn abs(self) -> f32 {
        libm::fabsf(self)
    }
    #[inline(always)]
    fn cos(self) -> f32 {
        libm::cosf(self)
    }
    #[inline(always)]
    fn max(self, other: f32) -> f32 {
        f32::max(self, other)
    }
    #[inline(always)]
    fn pow(self, y: f32) -> f32 {
        libm::powf(self, y)
    }
}

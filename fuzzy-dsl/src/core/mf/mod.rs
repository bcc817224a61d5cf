//! Membership functions and interval type-2 fuzzy sets.
//!
//! An interval type-2 (IT2) set is described by its footprint of uncertainty
//! (FOU): an upper membership function (UMF) and a lower one (LMF) with
//! `0 ≤ LMF(x) ≤ UMF(x) ≤ 1`. A type-1 set is the special case LMF = UMF.

use super::{Float, Interval};

// The shapes, one file each, and the `Mf` enum their registry generates,
// live in `crate::shapes`; here are the dispatching methods the core calls.
pub use crate::shapes::Mf;
use crate::shapes::visitor;

visitor!(EvalWith<F: Float>(x: F, slopes: [F; 2]) -> F, |s| s.eval(x, slopes));
visitor!(Slopes() -> [f64; 2], |s| s.slopes());
visitor!(Support() -> Option<(f64, f64)>, |s| s.support());
visitor!(PiecewiseLinear() -> bool, |s| { let _ = s; S::PIECEWISE_LINEAR });
visitor!(Breakpoints() -> ([f64; 4], usize), |s| s.breakpoints());
visitor!(Points() -> &'static [(f64, f64)], |s| s.points());
visitor!(TrapezoidParams() -> Option<[f64; 4]>, |s| s.trapezoid());
visitor!(Peaks() -> [f64; 2], |s| s.peaks());
visitor!(Name() -> &'static str, |s| { let _ = s; S::NAME });

impl Mf {
    /// The membership degree of `x` (0 for NaN).
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        self.eval_as(x)
    }

    /// [`Mf::eval`] in the float type `F` (the shape's parameters rounded
    /// to it; `f64`: the same as [`Mf::eval`]).
    #[inline(always)]
    pub fn eval_as<F: Float>(&self, x: F) -> F {
        self.eval_with_slopes(x, self.slopes().map(F::lit))
    }

    /// The reciprocals of the rising and falling edges' widths of a
    /// triangle or trapezoid (`[1/(b − a), 1/(c − b)]` or
    /// `[1/(b − a), 1/(d − c)]`; infinite for a shoulder, unused), `[0, 0]`
    /// for the other shapes. Input-independent: computed ahead of time.
    #[inline(always)]
    pub fn slopes(&self) -> [f64; 2] {
        self.visit(Slopes())
    }

    /// [`Mf::eval`] with [`Mf::slopes`] precomputed (the interpreter keeps
    /// them with each term; generated code has them folded as constants).
    ///
    /// ```
    /// use fuzzy_dsl::core::Mf;
    /// let m = Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 1.0 };
    /// let s = m.slopes();
    /// assert_eq!(m.eval_with_slopes(0.3, s).to_bits(), m.eval(0.3).to_bits());
    /// ```
    #[inline(always)]
    pub fn eval_with_slopes<F: Float>(&self, x: F, slopes: [F; 2]) -> F {
        if x.is_nan() {
            return F::ZERO;
        }
        self.visit(EvalWith(x, slopes))
    }

    /// [`Mf::eval_as`] of a valid MF (a validated spec's: height in
    /// `(0, 1]`), the form the dense generated code calls: the same value,
    /// but a triangle or a trapezoid skips the NaN test, because its
    /// arithmetic is 0 at NaN already (the edges' minimum is NaN or 0, NaN
    /// fails `m > 0`, and `h · 0 < h`). One instruction fewer per term where
    /// a batch vectorises. Invalid parameters may give another value at NaN.
    ///
    /// ```
    /// use fuzzy_dsl::core::Mf;
    /// let m = Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 0.8 };
    /// assert_eq!(m.eval_valid(f64::NAN).to_bits(), 0.0f64.to_bits());
    /// assert_eq!(m.eval_valid(0.3f64).to_bits(), m.eval(0.3).to_bits());
    /// ```
    #[inline(always)]
    pub fn eval_valid<F: Float>(&self, x: F) -> F {
        match self {
            Mf::Tri { .. } | Mf::Trap { .. } => self.visit(EvalWith(x, self.slopes().map(F::lit))),
            _ => self.eval_as(x),
        }
    }

    /// The closed interval outside which the MF is 0, possibly unbounded
    /// on one side (`None`: positive everywhere, like a Gaussian).
    pub fn support(&self) -> Option<(f64, f64)> {
        self.visit(Support())
    }

    /// Whether the MF is piecewise linear (then `LMF ≤ UMF` can be checked
    /// exactly at its [`Mf::breakpoints`]).
    pub fn is_piecewise_linear(&self) -> bool {
        self.visit(PiecewiseLinear())
    }

    /// The points where the MF's formula changes (feet, peaks, plateau
    /// ends). Used by validation to check `LMF ≤ UMF` exactly on piecewise
    /// linear shapes. A [`Mf::Discrete`] has any number of them: here only
    /// its first and last `x`, all of them in [`Mf::points`].
    pub fn breakpoints(&self) -> ([f64; 4], usize) {
        self.visit(Breakpoints())
    }

    /// The `(x, y)` points of a [`Mf::Discrete`] (every `x` is a
    /// breakpoint); empty for the other shapes.
    pub fn points(&self) -> &'static [(f64, f64)] {
        self.visit(Points())
    }

    /// `[a, b, c, d]` of a triangle (`c = b`) or trapezoid; `None` for the
    /// other shapes.
    pub fn trapezoid(&self) -> Option<[f64; 4]> {
        self.visit(TrapezoidParams())
    }

    /// Where the MF peaks (a triangle's apex twice, a trapezoid's plateau
    /// ends, a Gaussian's mean twice): the rule grid of surface plots.
    pub fn peaks(&self) -> [f64; 2] {
        self.visit(Peaks())
    }

    /// The shape's name: its `.fzl` keyword, or for the MFs that only a
    /// constructor builds, a name in words (`gauss plateau`).
    pub fn name(&self) -> &'static str {
        self.visit(Name())
    }
}

/// A triangle or trapezoid MF as the parameters its evaluation takes: the
/// trapezoid `h · trap(a, b, c, d)` (a triangle `(a, b, c)` is `(a, b, b,
/// c)`) and its [`Mf::slopes`]. [`Trapezoid::eval`] is the same function
/// the shape's own evaluation calls, so the same bits, without the
/// dispatch over every shape: the interpreter's plan keeps its terms in
/// this form where it can (`fuzzy_dsl::plan::flat`).
///
/// ```
/// use fuzzy_dsl::core::Mf;
/// let m = Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 0.8 };
/// let t = m.as_trapezoid().unwrap();
/// assert_eq!((t.b, t.c), (0.6, 0.6));
/// assert_eq!(t.eval(0.3).to_bits(), m.eval(0.3).to_bits());
/// assert!(Mf::Gauss { mean: 0.0, sigma: 1.0, h: 1.0 }.as_trapezoid().is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trapezoid {
    /// Left foot.
    pub a: f64,
    /// Left end of the plateau.
    pub b: f64,
    /// Right end of the plateau.
    pub c: f64,
    /// Right foot.
    pub d: f64,
    /// Height.
    pub h: f64,
    /// The MF's [`Mf::slopes`].
    pub slopes: [f64; 2],
}

impl Trapezoid {
    /// The membership degree of `x`, which must not be NaN (the shape's
    /// evaluation after [`Mf::eval`]'s NaN test).
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        crate::shapes::trapezoid(x, self.a, self.b, self.c, self.d, self.h, self.slopes)
    }
}

impl Mf {
    /// The MF as a [`Trapezoid`], if its shape is one ([`Mf::trapezoid`]).
    pub fn as_trapezoid(&self) -> Option<Trapezoid> {
        let [a, b, c, d] = self.trapezoid()?;
        Some(Trapezoid { a, b, c, d, h: self.height(), slopes: self.slopes() })
    }
}

/// An interval type-2 fuzzy set: its upper and lower membership functions.
///
/// ```
/// use fuzzy_dsl::core::{It2Set, Mf, Interval};
/// // The PyIT2FLS reference's `M` term of D_RT.
/// let m = It2Set {
///     upper: Mf::Tri { a: 1.0, b: 2.5, c: 4.0, h: 1.0 },
///     lower: Mf::Tri { a: 1.5, b: 2.5, c: 3.5, h: 0.8 },
/// };
/// let mu = m.eval(2.0);
/// assert!((mu.hi - 2.0 / 3.0).abs() < 1e-15);
/// assert!((mu.lo - 0.4).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct It2Set {
    /// The upper membership function (UMF).
    pub upper: Mf,
    /// The lower membership function (LMF), `≤ upper` everywhere.
    pub lower: Mf,
}

impl It2Set {
    /// A type-1 set: lower = upper.
    pub const fn type1(mf: Mf) -> Self {
        It2Set { upper: mf, lower: mf }
    }

    /// The membership interval `[LMF(x), UMF(x)]` (`[0, 0]` for NaN).
    #[inline(always)]
    pub fn eval(&self, x: f64) -> Interval {
        self.eval_as(x)
    }

    /// [`It2Set::eval`] in the float type `F` (`precision = f32`).
    #[inline(always)]
    pub fn eval_as<F: Float>(&self, x: F) -> Interval<F> {
        Interval { lo: self.lower.eval_as(x), hi: self.upper.eval_as(x) }
    }

    /// [`It2Set::eval_as`] of a valid set by [`Mf::eval_valid`]: the dense
    /// generated code's form, on an input clamped by
    /// [`crate::core::Universe::clamp_nan`] (NaN gives `[0, 0]`).
    #[inline(always)]
    pub fn eval_valid<F: Float>(&self, x: F) -> Interval<F> {
        Interval { lo: self.lower.eval_valid(x), hi: self.upper.eval_valid(x) }
    }

    /// [`It2Set::eval`] with the slopes of the upper and lower MF
    /// precomputed ([`It2Set::slopes`]).
    #[inline(always)]
    pub fn eval_with_slopes<F: Float>(&self, x: F, slopes: &[[F; 2]; 2]) -> Interval<F> {
        Interval {
            lo: self.lower.eval_with_slopes(x, slopes[1]),
            hi: self.upper.eval_with_slopes(x, slopes[0]),
        }
    }

    /// `[upper.slopes(), lower.slopes()]`.
    pub fn slopes(&self) -> [[f64; 2]; 2] {
        [self.upper.slopes(), self.lower.slopes()]
    }

    /// The hull of the upper and the lower MF's [`Mf::support`]
    /// (`±∞` where either is unbounded): outside it the membership is
    /// exactly `[0, 0]`, which sparse firing (`fuzzy_dsl::plan::sparse`)
    /// relies on.
    ///
    /// ```
    /// use fuzzy_dsl::core::{It2Set, Mf};
    /// let m = It2Set {
    ///     upper: Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 1.0 },
    ///     lower: Mf::Tri { a: 0.2, b: 0.6, c: 1.3, h: 0.8 },
    /// };
    /// assert_eq!(m.support(), (0.1, 1.5));
    /// assert_eq!(m.eval(0.1), fuzzy_dsl::core::Interval::ZERO);
    /// ```
    pub fn support(&self) -> (f64, f64) {
        const ALL: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);
        let (a, b) = (self.upper.support().unwrap_or(ALL), self.lower.support().unwrap_or(ALL));
        (a.0.min(b.0), a.1.max(b.1))
    }

    /// Whether the set is type-1 (lower = upper).
    pub fn is_type1(&self) -> bool {
        self.upper == self.lower
    }
}

#[cfg(test)]
mod tests {
    use super::Mf;

    /// [`Trapezoid::eval`](super::Trapezoid::eval) gives the shape's own
    /// bits for triangles and trapezoids with and without shoulders, at
    /// their breakpoints, between them and outside, ±∞ included; only
    /// triangles and trapezoids are trapezoids.
    #[test]
    fn trapezoid_form_evaluates_as_the_shape() {
        let shapes = [
            Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 0.8 },
            Mf::Tri { a: 0.0, b: 0.0, c: 0.05, h: 1.0 },
            Mf::Tri { a: -0.5, b: 0.5, c: 0.5, h: 1.0 },
            Mf::Trap { a: 0.0, b: 0.0, c: 0.05, d: 0.3, h: 1.0 },
            Mf::Trap { a: 0.8, b: 2.0, c: 6.0, d: 6.0, h: 0.8 },
            Mf::Trap { a: -1.0, b: -0.3, c: 0.2, d: 1.7, h: 0.6 },
            Mf::Trap { a: 1.0, b: 1.0, c: 1.0, d: 1.0, h: 1.0 },
        ];
        for m in shapes {
            let t = m.as_trapezoid().expect("a triangle or trapezoid");
            let mut xs: Vec<f64> = (0..=400).map(|k| -2.0 + k as f64 * 0.02).collect();
            xs.extend([t.a, t.b, t.c, t.d, f64::INFINITY, f64::NEG_INFINITY]);
            for x in xs {
                assert_eq!(t.eval(x).to_bits(), m.eval(x).to_bits(), "{m:?} at {x}");
            }
        }
        let others = [
            Mf::Gauss { mean: 0.0, sigma: 1.0, h: 1.0 },
            Mf::Ramp { start: 0.0, end: 1.0, h: 1.0 },
            Mf::Rectangle { start: 0.0, end: 1.0, h: 1.0 },
        ];
        assert!(others.iter().all(|m| m.as_trapezoid().is_none()));
    }
}

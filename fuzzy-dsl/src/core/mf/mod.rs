//! Membership functions and interval type-2 fuzzy sets.
//!
//! An interval type-2 (IT2) set is described by its footprint of uncertainty
//! (FOU): an upper membership function (UMF) and a lower one (LMF) with
//! `0 ≤ LMF(x) ≤ UMF(x) ≤ 1`. A type-1 set is the special case LMF = UMF.

use super::Interval;

// One file per shape: its evaluation (and slopes where it has edges). A new
// shape is a new variant of [`Mf`] plus its file; every `match` below (and in
// validation and code generation) is exhaustive, so the compiler lists each
// place that must handle it.
mod gauss;
mod gauss_plateau;
mod gauss_valley;
mod trap;
mod tri;

/// One membership function (usable as an upper or a lower MF).
///
/// Every shape carries a height `h ∈ (0, 1]`: the value at its peak or plateau.
///
/// ```
/// use fuzzy_dsl::core::Mf;
/// let m = Mf::Tri { a: 0.0, b: 1.0, c: 2.0, h: 1.0 };
/// assert_eq!(m.eval(0.5), 0.5);
/// // a == b is a left shoulder: the edge point itself has full membership.
/// let s = Mf::Trap { a: 0.0, b: 0.0, c: 1.0, d: 2.0, h: 1.0 };
/// assert_eq!(s.eval(0.0), 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mf {
    /// Triangle: 0 outside `(a, c)`, rising linearly to `h` at `b`.
    /// `a == b` or `b == c` is a shoulder (value `h` at the edge point).
    Tri {
        /// Left foot.
        a: f64,
        /// Peak.
        b: f64,
        /// Right foot.
        c: f64,
        /// Height.
        h: f64,
    },
    /// Trapezoid: 0 outside `(a, d)`, rises on `[a, b]`, equals `h` on
    /// `[b, c]`, falls on `[c, d]`. `a == b` / `c == d` are shoulders.
    Trap {
        /// Left foot.
        a: f64,
        /// Left end of the plateau.
        b: f64,
        /// Right end of the plateau.
        c: f64,
        /// Right foot.
        d: f64,
        /// Height.
        h: f64,
    },
    /// Gaussian `h · exp(−(x − mean)² / (2σ²))`.
    Gauss {
        /// Centre.
        mean: f64,
        /// Standard deviation (> 0).
        sigma: f64,
        /// Height.
        h: f64,
    },
    /// The UMF of a Gaussian with uncertain mean `m ∈ [m1, m2]`: the left
    /// Gaussian below `m1`, `h` on `[m1, m2]`, the right Gaussian above `m2`.
    GaussPlateau {
        /// Smallest mean.
        m1: f64,
        /// Largest mean.
        m2: f64,
        /// Standard deviation (> 0).
        sigma: f64,
        /// Height.
        h: f64,
    },
    /// The LMF of a Gaussian with uncertain mean `m ∈ [m1, m2]`:
    /// `min(g(x; m1), g(x; m2))`, i.e. the Gaussian at `m2` left of the
    /// midpoint `(m1 + m2) / 2` and the one at `m1` right of it.
    GaussValley {
        /// Smallest mean.
        m1: f64,
        /// Largest mean.
        m2: f64,
        /// Standard deviation (> 0).
        sigma: f64,
        /// Height.
        h: f64,
    },
}

impl Mf {
    /// The membership degree of `x` (0 for NaN).
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        self.eval_with_slopes(x, self.slopes())
    }

    /// The reciprocals of the rising and falling edges' widths of a
    /// triangle or trapezoid (`[1/(b − a), 1/(c − b)]` or
    /// `[1/(b − a), 1/(d − c)]`; infinite for a shoulder, unused), `[0, 0]`
    /// for the other shapes. Input-independent: computed ahead of time.
    #[inline(always)]
    pub fn slopes(&self) -> [f64; 2] {
        match *self {
            Mf::Tri { a, b, c, .. } => tri::slopes(a, b, c),
            Mf::Trap { a, b, c, d, .. } => trap::slopes(a, b, c, d),
            Mf::Gauss { .. } | Mf::GaussPlateau { .. } | Mf::GaussValley { .. } => [0.0, 0.0],
        }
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
    pub fn eval_with_slopes(&self, x: f64, slopes: [f64; 2]) -> f64 {
        if x.is_nan() {
            return 0.0;
        }
        match *self {
            Mf::Tri { a, b, c, h } => tri::eval(x, a, b, c, h, slopes),
            Mf::Trap { a, b, c, d, h } => trap::eval(x, a, b, c, d, h, slopes),
            Mf::Gauss { mean, sigma, h } => gauss::eval(x, mean, sigma, h),
            Mf::GaussPlateau { m1, m2, sigma, h } => gauss_plateau::eval(x, m1, m2, sigma, h),
            Mf::GaussValley { m1, m2, sigma, h } => gauss_valley::eval(x, m1, m2, sigma, h),
        }
    }

    /// The height `h` of the shape.
    pub fn height(&self) -> f64 {
        match *self {
            Mf::Tri { h, .. }
            | Mf::Trap { h, .. }
            | Mf::Gauss { h, .. }
            | Mf::GaussPlateau { h, .. }
            | Mf::GaussValley { h, .. } => h,
        }
    }

    /// The closed interval outside which the MF is 0 (`None`: a Gaussian,
    /// positive everywhere).
    pub fn support(&self) -> Option<(f64, f64)> {
        match *self {
            Mf::Tri { a, c, .. } => Some((a, c)),
            Mf::Trap { a, d, .. } => Some((a, d)),
            Mf::Gauss { .. } | Mf::GaussPlateau { .. } | Mf::GaussValley { .. } => None,
        }
    }

    /// Whether the MF is piecewise linear (then `LMF ≤ UMF` can be checked
    /// exactly at its [`Mf::breakpoints`]).
    pub fn is_piecewise_linear(&self) -> bool {
        match self {
            Mf::Tri { .. } | Mf::Trap { .. } => true,
            Mf::Gauss { .. } | Mf::GaussPlateau { .. } | Mf::GaussValley { .. } => false,
        }
    }

    /// The points where the MF's formula changes (feet, peaks, plateau
    /// ends). Used by validation to check `LMF ≤ UMF` exactly on piecewise
    /// linear shapes.
    pub fn breakpoints(&self) -> ([f64; 4], usize) {
        match *self {
            Mf::Tri { a, b, c, .. } => ([a, b, c, 0.0], 3),
            Mf::Trap { a, b, c, d, .. } => ([a, b, c, d], 4),
            Mf::Gauss { mean, .. } => ([mean, 0.0, 0.0, 0.0], 1),
            Mf::GaussPlateau { m1, m2, .. } => ([m1, m2, 0.0, 0.0], 2),
            Mf::GaussValley { m1, m2, .. } => ([m1, (m1 + m2) / 2.0, m2, 0.0], 3),
        }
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
        Interval { lo: self.lower.eval(x), hi: self.upper.eval(x) }
    }

    /// [`It2Set::eval`] with the slopes of the upper and lower MF
    /// precomputed ([`It2Set::slopes`]).
    #[inline(always)]
    pub fn eval_with_slopes(&self, x: f64, slopes: &[[f64; 2]; 2]) -> Interval {
        Interval {
            lo: self.lower.eval_with_slopes(x, slopes[1]),
            hi: self.upper.eval_with_slopes(x, slopes[0]),
        }
    }

    /// `[upper.slopes(), lower.slopes()]`.
    pub fn slopes(&self) -> [[f64; 2]; 2] {
        [self.upper.slopes(), self.lower.slopes()]
    }

    /// Whether the set is type-1 (lower = upper).
    pub fn is_type1(&self) -> bool {
        self.upper == self.lower
    }
}

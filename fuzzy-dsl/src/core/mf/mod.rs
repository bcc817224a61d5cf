//! Membership functions and interval type-2 fuzzy sets.
//!
//! An interval type-2 (IT2) set is described by its footprint of uncertainty
//! (FOU): an upper membership function (UMF) and a lower one (LMF) with
//! `0 ≤ LMF(x) ≤ UMF(x) ≤ 1`. A type-1 set is the special case LMF = UMF.

use super::{Float, Interval};

// One file per shape: its evaluation (and slopes where it has edges). A new
// shape is a new variant of [`Mf`] plus its file; every `match` below (and in
// validation and code generation) is exhaustive, so the compiler lists each
// place that must handle it.
mod bell;
mod concave;
mod cosine;
mod discrete;
mod gauss;
mod gauss_plateau;
mod gauss_product;
mod gauss_valley;
mod pi_shape;
mod ramp;
mod rectangle;
mod s_shape;
mod sigmoid;
mod sigmoid_difference;
mod sigmoid_product;
mod spike;
mod trap;
mod tri;
mod z_shape;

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
    /// Generalised bell `h / (1 + |(x − center) / width|^(2·slope))`
    /// (FuzzyLite's `Bell`).
    Bell {
        /// Centre.
        center: f64,
        /// Half-width at half height (> 0).
        width: f64,
        /// Steepness (> 0).
        slope: f64,
        /// Height.
        h: f64,
    },
    /// Ramp: 0 at `start`, `h` at `end`, linear between, constant beyond;
    /// rising if `start < end`, falling if `start > end` (FuzzyLite's `Ramp`).
    Ramp {
        /// Where the MF is 0.
        start: f64,
        /// Where it reaches `h`.
        end: f64,
        /// Height.
        h: f64,
    },
    /// Rectangle: `h` on `[start, end]`, 0 elsewhere (FuzzyLite's `Rectangle`).
    Rectangle {
        /// Left edge.
        start: f64,
        /// Right edge.
        end: f64,
        /// Height.
        h: f64,
    },
    /// Sigmoid `h / (1 + exp(−slope (x − inflection)))` (FuzzyLite's `Sigmoid`).
    Sigmoid {
        /// Where the MF is `h/2`.
        inflection: f64,
        /// Steepness; negative falls.
        slope: f64,
        /// Height.
        h: f64,
    },
    /// Spike `h · exp(−|10 (x − center) / width|)` (FuzzyLite's `Spike`).
    Spike {
        /// Centre.
        center: f64,
        /// Width (> 0).
        width: f64,
        /// Height.
        h: f64,
    },
    /// Raised cosine `h (1 + cos(2π (x − center) / width)) / 2` on
    /// `[center − width/2, center + width/2]` (FuzzyLite's `Cosine`).
    Cosine {
        /// Centre.
        center: f64,
        /// Width of the support (> 0).
        width: f64,
        /// Height.
        h: f64,
    },
    /// S-shape: a smooth (two-parabola) step from 0 at `start` to `h` at
    /// `end` (FuzzyLite's `SShape`).
    SShape {
        /// Where the MF leaves 0.
        start: f64,
        /// Where it reaches `h` (> `start`).
        end: f64,
        /// Height.
        h: f64,
    },
    /// Z-shape: a smooth step from `h` at `start` down to 0 at `end`
    /// (FuzzyLite's `ZShape`).
    ZShape {
        /// Where the MF leaves `h`.
        start: f64,
        /// Where it reaches 0 (> `start`).
        end: f64,
        /// Height.
        h: f64,
    },
    /// Concave edge: `h/2` at `inflection`, `h` from `end` on (increasing if
    /// `inflection < end`, decreasing if `inflection > end`; FuzzyLite's
    /// `Concave`).
    Concave {
        /// Where the MF is `h/2`.
        inflection: f64,
        /// Where it reaches `h`.
        end: f64,
        /// Height.
        h: f64,
    },
    /// Π-shape: S-shape up on `[bottom_left, top_left]` times Z-shape down on
    /// `[top_right, bottom_right]` (FuzzyLite's `PiShape`).
    PiShape {
        /// Left foot.
        bottom_left: f64,
        /// Left end of the plateau.
        top_left: f64,
        /// Right end of the plateau.
        top_right: f64,
        /// Right foot.
        bottom_right: f64,
        /// Height.
        h: f64,
    },
    /// Two-sided Gaussian: the Gaussian at `mean_a` left of it, 1 between the
    /// means, the Gaussian at `mean_b` right of it (FuzzyLite's
    /// `GaussianProduct`).
    GaussProduct {
        /// Left mean.
        mean_a: f64,
        /// Left standard deviation (> 0).
        sigma_a: f64,
        /// Right mean.
        mean_b: f64,
        /// Right standard deviation (> 0).
        sigma_b: f64,
        /// Height.
        h: f64,
    },
    /// `h / ((1 + e^{−rising (x − left)}) (1 + e^{−falling (x − right)}))`
    /// (FuzzyLite's `SigmoidProduct`).
    SigmoidProduct {
        /// Inflection of the first sigmoid.
        left: f64,
        /// Slope of the first sigmoid.
        rising: f64,
        /// Slope of the second sigmoid.
        falling: f64,
        /// Inflection of the second sigmoid.
        right: f64,
        /// Height.
        h: f64,
    },
    /// `h |σ(rising (x − left)) − σ(falling (x − right))|` (FuzzyLite's
    /// `SigmoidDifference`).
    SigmoidDifference {
        /// Inflection of the first sigmoid.
        left: f64,
        /// Slope of the first sigmoid.
        rising: f64,
        /// Slope of the second sigmoid.
        falling: f64,
        /// Inflection of the second sigmoid.
        right: f64,
        /// Height.
        h: f64,
    },
    /// Piecewise linear through `points` (strictly increasing `x`, each
    /// `y ∈ [0, 1]`), times `h`; left of the first point the first `y`,
    /// right of the last the last `y` (FuzzyLite's `Discrete`). The points
    /// are borrowed for `'static` so that `Mf` stays `Copy`: generated code
    /// writes them as a constant slice, the interpreter interns them once
    /// per distinct list (`validate::shapes`).
    Discrete {
        /// The `(x, y)` points.
        points: &'static [(f64, f64)],
        /// Height.
        h: f64,
    },
}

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
        match *self {
            Mf::Tri { a, b, c, .. } => tri::slopes(a, b, c),
            Mf::Trap { a, b, c, d, .. } => trap::slopes(a, b, c, d),
            Mf::Gauss { .. } | Mf::GaussPlateau { .. } | Mf::GaussValley { .. } => [0.0, 0.0],
            Mf::Bell { .. }
            | Mf::Ramp { .. }
            | Mf::Rectangle { .. }
            | Mf::Sigmoid { .. }
            | Mf::Spike { .. }
            | Mf::Cosine { .. }
            | Mf::SShape { .. }
            | Mf::ZShape { .. } => [0.0, 0.0],
            Mf::Concave { .. }
            | Mf::PiShape { .. }
            | Mf::GaussProduct { .. }
            | Mf::SigmoidProduct { .. }
            | Mf::SigmoidDifference { .. }
            | Mf::Discrete { .. } => [0.0, 0.0],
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
    pub fn eval_with_slopes<F: Float>(&self, x: F, slopes: [F; 2]) -> F {
        if x.is_nan() {
            return F::ZERO;
        }
        match *self {
            Mf::Tri { a, b, c, h } => {
                tri::eval(x, F::lit(a), F::lit(b), F::lit(c), F::lit(h), slopes)
            }
            Mf::Trap { a, b, c, d, h } => {
                trap::eval(x, F::lit(a), F::lit(b), F::lit(c), F::lit(d), F::lit(h), slopes)
            }
            Mf::Gauss { mean, sigma, h } => gauss::eval(x, F::lit(mean), F::lit(sigma), F::lit(h)),
            Mf::GaussPlateau { m1, m2, sigma, h } => {
                gauss_plateau::eval(x, F::lit(m1), F::lit(m2), F::lit(sigma), F::lit(h))
            }
            Mf::GaussValley { m1, m2, sigma, h } => {
                gauss_valley::eval(x, F::lit(m1), F::lit(m2), F::lit(sigma), F::lit(h))
            }
            Mf::Bell { center, width, slope, h } => {
                bell::eval(x, F::lit(center), F::lit(width), F::lit(slope), F::lit(h))
            }
            Mf::Ramp { start, end, h } => ramp::eval(x, F::lit(start), F::lit(end), F::lit(h)),
            Mf::Rectangle { start, end, h } => {
                rectangle::eval(x, F::lit(start), F::lit(end), F::lit(h))
            }
            Mf::Sigmoid { inflection, slope, h } => {
                sigmoid::eval(x, F::lit(inflection), F::lit(slope), F::lit(h))
            }
            Mf::Spike { center, width, h } => {
                spike::eval(x, F::lit(center), F::lit(width), F::lit(h))
            }
            Mf::Cosine { center, width, h } => {
                cosine::eval(x, F::lit(center), F::lit(width), F::lit(h))
            }
            Mf::SShape { start, end, h } => s_shape::eval(x, F::lit(start), F::lit(end), F::lit(h)),
            Mf::ZShape { start, end, h } => z_shape::eval(x, F::lit(start), F::lit(end), F::lit(h)),
            Mf::Concave { inflection, end, h } => {
                concave::eval(x, F::lit(inflection), F::lit(end), F::lit(h))
            }
            Mf::PiShape { bottom_left, top_left, top_right, bottom_right, h } => pi_shape::eval(
                x,
                F::lit(bottom_left),
                F::lit(top_left),
                F::lit(top_right),
                F::lit(bottom_right),
                F::lit(h),
            ),
            Mf::GaussProduct { mean_a, sigma_a, mean_b, sigma_b, h } => gauss_product::eval(
                x,
                F::lit(mean_a),
                F::lit(sigma_a),
                F::lit(mean_b),
                F::lit(sigma_b),
                F::lit(h),
            ),
            Mf::SigmoidProduct { left, rising, falling, right, h } => sigmoid_product::eval(
                x,
                F::lit(left),
                F::lit(rising),
                F::lit(falling),
                F::lit(right),
                F::lit(h),
            ),
            Mf::SigmoidDifference { left, rising, falling, right, h } => sigmoid_difference::eval(
                x,
                F::lit(left),
                F::lit(rising),
                F::lit(falling),
                F::lit(right),
                F::lit(h),
            ),
            Mf::Discrete { points, h } => discrete::eval(x, points, F::lit(h)),
        }
    }

    /// The height `h` of the shape.
    pub fn height(&self) -> f64 {
        match *self {
            Mf::Tri { h, .. }
            | Mf::Trap { h, .. }
            | Mf::Gauss { h, .. }
            | Mf::GaussPlateau { h, .. }
            | Mf::GaussValley { h, .. }
            | Mf::Bell { h, .. }
            | Mf::Ramp { h, .. }
            | Mf::Rectangle { h, .. }
            | Mf::Sigmoid { h, .. }
            | Mf::Spike { h, .. }
            | Mf::Cosine { h, .. }
            | Mf::SShape { h, .. }
            | Mf::ZShape { h, .. }
            | Mf::Concave { h, .. }
            | Mf::PiShape { h, .. }
            | Mf::GaussProduct { h, .. }
            | Mf::SigmoidProduct { h, .. }
            | Mf::SigmoidDifference { h, .. }
            | Mf::Discrete { h, .. } => h,
        }
    }

    /// The closed interval outside which the MF is 0, possibly unbounded
    /// on one side (`None`: positive everywhere, like a Gaussian).
    pub fn support(&self) -> Option<(f64, f64)> {
        match *self {
            Mf::Tri { a, c, .. } => Some((a, c)),
            Mf::Trap { a, d, .. } => Some((a, d)),
            Mf::Gauss { .. } | Mf::GaussPlateau { .. } | Mf::GaussValley { .. } => None,
            Mf::Bell { .. } | Mf::Sigmoid { .. } | Mf::Spike { .. } => None,
            Mf::Ramp { start, end, .. } | Mf::SShape { start, end, .. } => {
                Some(if start <= end { (start, f64::INFINITY) } else { (f64::NEG_INFINITY, start) })
            }
            Mf::ZShape { end, .. } => Some((f64::NEG_INFINITY, end)),
            Mf::Rectangle { start, end, .. } => Some((start, end)),
            Mf::Cosine { center, width, .. } => Some((center - width / 2.0, center + width / 2.0)),
            Mf::PiShape { bottom_left, bottom_right, .. } => Some((bottom_left, bottom_right)),
            Mf::Concave { inflection, end, .. } if inflection == end => Some((end, f64::INFINITY)),
            Mf::Concave { .. } | Mf::GaussProduct { .. } => None,
            Mf::SigmoidProduct { .. } | Mf::SigmoidDifference { .. } => None,
            // Constant beyond its ends: zero outside the points only if
            // both end values are 0.
            Mf::Discrete { points, .. } => {
                let (&(x0, y0), &(xn, yn)) = (points.first()?, points.last()?);
                let lo = if y0 == 0.0 { x0 } else { f64::NEG_INFINITY };
                let hi = if yn == 0.0 { xn } else { f64::INFINITY };
                (lo > f64::NEG_INFINITY || hi < f64::INFINITY).then_some((lo, hi))
            }
        }
    }

    /// Whether the MF is piecewise linear (then `LMF ≤ UMF` can be checked
    /// exactly at its [`Mf::breakpoints`]).
    pub fn is_piecewise_linear(&self) -> bool {
        match self {
            Mf::Tri { .. } | Mf::Trap { .. } | Mf::Ramp { .. } | Mf::Rectangle { .. } => true,
            Mf::Discrete { .. } => true,
            Mf::Gauss { .. } | Mf::GaussPlateau { .. } | Mf::GaussValley { .. } => false,
            Mf::Bell { .. } | Mf::Sigmoid { .. } | Mf::Spike { .. } | Mf::Cosine { .. } => false,
            Mf::SShape { .. } | Mf::ZShape { .. } | Mf::Concave { .. } | Mf::PiShape { .. } => {
                false
            }
            Mf::GaussProduct { .. } | Mf::SigmoidProduct { .. } | Mf::SigmoidDifference { .. } => {
                false
            }
        }
    }

    /// The points where the MF's formula changes (feet, peaks, plateau
    /// ends). Used by validation to check `LMF ≤ UMF` exactly on piecewise
    /// linear shapes. A [`Mf::Discrete`] has any number of them: here only
    /// its first and last `x`, all of them in [`Mf::points`].
    pub fn breakpoints(&self) -> ([f64; 4], usize) {
        match *self {
            Mf::Tri { a, b, c, .. } => ([a, b, c, 0.0], 3),
            Mf::Trap { a, b, c, d, .. } => ([a, b, c, d], 4),
            Mf::Gauss { mean, .. } => ([mean, 0.0, 0.0, 0.0], 1),
            Mf::GaussPlateau { m1, m2, .. } => ([m1, m2, 0.0, 0.0], 2),
            Mf::GaussValley { m1, m2, .. } => ([m1, (m1 + m2) / 2.0, m2, 0.0], 3),
            Mf::Bell { center, .. } | Mf::Spike { center, .. } => ([center, 0.0, 0.0, 0.0], 1),
            Mf::Sigmoid { inflection, .. } => ([inflection, 0.0, 0.0, 0.0], 1),
            Mf::Ramp { start, end, .. } | Mf::Rectangle { start, end, .. } => {
                ([start, end, 0.0, 0.0], 2)
            }
            Mf::Cosine { center, width, .. } => {
                ([center - width / 2.0, center, center + width / 2.0, 0.0], 3)
            }
            Mf::SShape { start, end, .. } | Mf::ZShape { start, end, .. } => {
                ([start, (start + end) / 2.0, end, 0.0], 3)
            }
            Mf::Concave { inflection, end, .. } => ([inflection, end, 0.0, 0.0], 2),
            Mf::PiShape { bottom_left, top_left, top_right, bottom_right, .. } => {
                ([bottom_left, top_left, top_right, bottom_right], 4)
            }
            Mf::GaussProduct { mean_a, mean_b, .. } => ([mean_a, mean_b, 0.0, 0.0], 2),
            Mf::SigmoidProduct { left, right, .. } | Mf::SigmoidDifference { left, right, .. } => {
                ([left, right, 0.0, 0.0], 2)
            }
            Mf::Discrete { points, .. } => match (points.first(), points.last()) {
                (Some(&(x0, _)), Some(&(xn, _))) => ([x0, xn, 0.0, 0.0], 2),
                (None, _) | (_, None) => ([0.0; 4], 0),
            },
        }
    }

    /// The `(x, y)` points of a [`Mf::Discrete`] (every `x` is a
    /// breakpoint); empty for the other shapes.
    pub fn points(&self) -> &'static [(f64, f64)] {
        if let Mf::Discrete { points, .. } = *self { points } else { &[] }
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

//! Crisp inputs: universes of discourse and the handling of out-of-range,
//! infinite and NaN values.

use super::Float;

/// A universe of discourse `[lo, hi]` of an input or output variable.
///
/// ```
/// use fuzzy_dsl::core::Universe;
/// let u = Universe::new(0.0, 5.0);
/// assert_eq!(u.clamp(7.0), Some(5.0));
/// assert_eq!(u.clamp(f64::NEG_INFINITY), Some(0.0));
/// assert_eq!(u.clamp(f64::NAN), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Universe {
    /// Smallest value.
    pub lo: f64,
    /// Largest value.
    pub hi: f64,
}

impl Universe {
    /// `[lo, hi]`.
    pub const fn new(lo: f64, hi: f64) -> Self {
        Universe { lo, hi }
    }

    /// The input as the controller sees it: values outside the universe
    /// (±∞ included) are clamped to its nearest end; NaN gives `None`, which
    /// the inference treats as "no information": every membership of that
    /// input is `[0, 0]`, so the rules that use it do not fire.
    #[inline]
    pub fn clamp<F: Float>(self, x: F) -> Option<F> {
        let (lo, hi) = (F::lit(self.lo), F::lit(self.hi));
        if x.is_nan() {
            None
        } else if x < lo {
            Some(lo)
        } else if x > hi {
            Some(hi)
        } else {
            Some(x)
        }
    }

    /// [`Universe::clamp`] with NaN passed through instead of `None`: the
    /// membership functions give 0 at NaN ([`crate::core::Mf::eval`]), so
    /// the dense generated code evaluates them on this value with no test
    /// of its own (branch-free: a min and a max where a batch vectorises).
    #[inline]
    pub fn clamp_nan<F: Float>(self, x: F) -> F {
        let (lo, hi) = (F::lit(self.lo), F::lit(self.hi));
        let below_hi = if x > hi { hi } else { x };
        if below_hi < lo { lo } else { below_hi }
    }

    /// The midpoint of the universe (the default output when no rule fires,
    /// unless the spec gives one; MATLAB's convention).
    pub fn midpoint(self) -> f64 {
        (self.lo + self.hi) / 2.0
    }

    /// `N` evenly spaced points from `lo` to `hi`, both included
    /// (`numpy.linspace`): point `k` is `lo + k · (hi − lo) / (N − 1)`;
    /// `k ≥ N − 1` gives `hi`, `N ≤ 1` gives `lo`.
    #[inline]
    pub fn sample(self, k: usize, n: usize) -> f64 {
        if n <= 1 {
            return self.lo;
        }
        if k >= n - 1 {
            return self.hi;
        }
        let step = (self.hi - self.lo) / (n - 1) as f64;
        self.lo + k as f64 * step
    }

    /// The midpoint of interval `k` of `n` equal intervals of the universe:
    /// `lo + (k + ½) · (hi − lo) / n` (FuzzyLite's sampling); `n = 0` gives
    /// the universe's midpoint.
    #[inline]
    pub fn sample_midpoint(self, k: usize, n: usize) -> f64 {
        if n == 0 {
            return self.midpoint();
        }
        let dx = (self.hi - self.lo) / n as f64;
        self.lo + (k as f64 + 0.5) * dx
    }
}

/// The segment of a (clamped, not NaN) input between the cut points `cuts`
/// (ascending): the number of cuts strictly below `x`, so segment `k` is
/// `(cuts[k−1], cuts[k]]`. Branch-free: one comparison and one add per cut.
/// Sparse firing evaluates only the terms and rules that can be non-zero in
/// the segment (see `fuzzy_dsl::plan::sparse`).
///
/// ```
/// use fuzzy_dsl::core::segment;
/// let cuts = [0.1, 0.3, 0.8];
/// assert_eq!(segment(0.0, &cuts), 0);
/// assert_eq!(segment(0.1, &cuts), 0);
/// assert_eq!(segment(0.2, &cuts), 1);
/// assert_eq!(segment(5.0, &cuts), 3);
/// ```
#[inline(always)]
pub fn segment<F: Float>(x: F, cuts: &[F]) -> usize {
    let mut k = 0;
    for &c in cuts {
        k += (x > c) as usize;
    }
    k
}

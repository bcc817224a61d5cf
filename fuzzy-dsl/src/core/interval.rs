//! Closed intervals `[lo, hi]`: firing intervals `[f̲, f̄]` and type-reduced
//! outputs `[y_l, y_r]`.

/// A closed interval of reals.
///
/// For a rule's firing strength it is `[f̲, f̄]` (lower and upper firing);
/// for a type-reduced output it is `[y_l, y_r]`.
///
/// ```
/// use fuzzy_dsl::core::Interval;
/// let i = Interval::new(0.2, 0.6);
/// assert_eq!(i.midpoint(), 0.4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl Interval {
    /// The empty firing `[0, 0]`.
    pub const ZERO: Interval = Interval { lo: 0.0, hi: 0.0 };

    /// `[lo, hi]`.
    pub const fn new(lo: f64, hi: f64) -> Self {
        Interval { lo, hi }
    }

    /// The degenerate interval `[x, x]`.
    pub const fn point(x: f64) -> Self {
        Interval { lo: x, hi: x }
    }

    /// `(lo + hi) / 2`: the crisp output of an IT2 system.
    pub fn midpoint(self) -> f64 {
        (self.lo + self.hi) / 2.0
    }

    /// Both ends multiplied by `w` (a rule weight).
    pub fn scale(self, w: f64) -> Self {
        Interval { lo: self.lo * w, hi: self.hi * w }
    }
}

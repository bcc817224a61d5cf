//! T-norms: the fuzzy AND of antecedents and the implication of Mamdani rules.

use super::Float;

/// The t-norm used for AND and, in centroid type reduction, for implication
/// (the textbook definition that MATLAB and PyIT2FLS use).
///
/// ```
/// use fuzzy_dsl::core::TNorm;
/// assert_eq!(TNorm::Min.apply(0.3, 0.5), 0.3);
/// assert_eq!(TNorm::Product.apply(0.5, 0.5), 0.25);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TNorm {
    /// `min(a, b)` (Zadeh).
    Min,
    /// `a · b` (algebraic product).
    Product,
}

impl TNorm {
    /// `T(a, b)`.
    #[inline(always)]
    pub fn apply<F: Float>(self, a: F, b: F) -> F {
        match self {
            TNorm::Min => {
                if a < b {
                    a
                } else {
                    b
                }
            }
            TNorm::Product => a * b,
        }
    }

    /// Both t-norms, in documentation order.
    pub const ALL: [TNorm; 2] = [TNorm::Min, TNorm::Product];

    /// The spelling used in `.fzl` files (`min`, `product`).
    pub const fn keyword(self) -> &'static str {
        match self {
            TNorm::Min => "min",
            TNorm::Product => "product",
        }
    }
}

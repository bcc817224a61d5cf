//! The membership-function shapes of the language: one typed registry.
//!
//! [`ShapeKind`] lists every function a term may call (`tri(…)`,
//! `gauss_uncertain_mean(…)`, …). Each has its own file holding its
//! [`ShapeSpec`]: keyword, parameter names, order and sign constraints,
//! which parameters must lie in the universe, and how the checked values
//! build the core's [`Mf`](crate::core::Mf)s. Adding a shape is its file
//! plus one variant here; [`ShapeKind::spec`] and [`ShapeKind::index`] are
//! exhaustive matches, so the compiler asks for both, and [`ShapeKind::ALL`]
//! is checked against [`ShapeKind::index`] at compile time.

use crate::core::It2Set;

mod gauss;
mod gauss_uncertain_mean;
mod gauss_uncertain_sigma;
mod trap;
mod tri;

/// What a shape's call defines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// One membership function: a type-1 term, or either side of an IT2 term
    /// (`upper lower lower_mf`).
    Single,
    /// A whole IT2 set (upper and lower MF): the term's only MF, with no
    /// `lower` clause, and never a lower MF itself.
    Constructor,
}

/// The facts validation needs about one shape.
#[derive(Debug, Clone, Copy)]
pub struct ShapeSpec {
    /// The name written in `.fzl` files.
    pub keyword: &'static str,
    /// The parameter names, in call order (their number is the arity).
    pub params: &'static [&'static str],
    /// Pairs `(i, j)` of parameter indices with `v[i] ≤ v[j]` (or `<` when
    /// `strict`), in the order they chain (`a ≤ b ≤ c`).
    pub order: &'static [(usize, usize)],
    /// Whether `order` is strict.
    pub strict: bool,
    /// Parameters that must be positive.
    pub positive: &'static [usize],
    /// Parameters that must lie in the variable's universe.
    pub located: &'static [usize],
    /// Single MF or IT2 constructor.
    pub form: Form,
    /// The set built from checked parameters (as many as `params`) and the
    /// height; `None` only for a wrong number of parameters.
    pub build: fn(&[f64], f64) -> Option<It2Set>,
}

/// A membership-function shape of the language.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShapeKind {
    /// `tri(a, b, c)`.
    Tri,
    /// `trap(a, b, c, d)`.
    Trap,
    /// `gauss(mean, sigma)`.
    Gauss,
    /// `gauss_uncertain_mean(m1, m2, sigma)`: IT2 constructor.
    GaussUncertainMean,
    /// `gauss_uncertain_sigma(mean, s1, s2)`: IT2 constructor.
    GaussUncertainSigma,
}

impl ShapeKind {
    /// Every shape, in documentation order (`ALL[k.index()] == k`).
    pub const ALL: [ShapeKind; 5] = [
        ShapeKind::Tri,
        ShapeKind::Trap,
        ShapeKind::Gauss,
        ShapeKind::GaussUncertainMean,
        ShapeKind::GaussUncertainSigma,
    ];

    /// The shape's facts.
    pub const fn spec(self) -> &'static ShapeSpec {
        match self {
            ShapeKind::Tri => &tri::SPEC,
            ShapeKind::Trap => &trap::SPEC,
            ShapeKind::Gauss => &gauss::SPEC,
            ShapeKind::GaussUncertainMean => &gauss_uncertain_mean::SPEC,
            ShapeKind::GaussUncertainSigma => &gauss_uncertain_sigma::SPEC,
        }
    }

    /// The position of the shape in [`ShapeKind::ALL`].
    pub const fn index(self) -> usize {
        match self {
            ShapeKind::Tri => 0,
            ShapeKind::Trap => 1,
            ShapeKind::Gauss => 2,
            ShapeKind::GaussUncertainMean => 3,
            ShapeKind::GaussUncertainSigma => 4,
        }
    }

    /// The name written in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        self.spec().keyword
    }

    /// The shape called `keyword`, if any.
    pub fn from_keyword(keyword: &str) -> Option<ShapeKind> {
        ShapeKind::ALL.into_iter().find(|k| k.keyword() == keyword)
    }

    /// Every keyword, in [`ShapeKind::ALL`] order (for did-you-mean).
    pub fn keywords() -> [&'static str; ShapeKind::ALL.len()] {
        ShapeKind::ALL.map(ShapeKind::keyword)
    }
}

// `ALL` lists every variant exactly once, in `index` order: a variant missing
// from `ALL` has an index that no entry matches, or `ALL` is too short.
const _: () = {
    let mut i = 0;
    while i < ShapeKind::ALL.len() {
        assert!(ShapeKind::ALL[i].index() == i);
        i += 1;
    }
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_are_distinct_and_found() {
        for k in ShapeKind::ALL {
            assert_eq!(ShapeKind::from_keyword(k.keyword()), Some(k));
            let spec = k.spec();
            for &(i, j) in spec.order {
                assert!(i < spec.params.len() && j < spec.params.len(), "{}", spec.keyword);
            }
            for &i in spec.positive.iter().chain(spec.located) {
                assert!(i < spec.params.len(), "{}", spec.keyword);
            }
        }
        assert_eq!(ShapeKind::from_keyword("triangle"), None);
    }

    #[test]
    fn build_refuses_a_wrong_arity() {
        for k in ShapeKind::ALL {
            let spec = k.spec();
            let too_many = vec![0.5; spec.params.len() + 1];
            assert!((spec.build)(&too_many, 1.0).is_none(), "{}", spec.keyword);
        }
    }
}

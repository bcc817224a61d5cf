//! The membership-function shapes of the language: one typed registry.
//!
//! [`ShapeKind`] lists every function a term may call (`tri(…)`,
//! `gauss_uncertain_mean(…)`, …). Each has its own file holding its
//! [`ShapeSpec`]: keyword, parameter names, order and sign constraints,
//! which parameters must lie in the universe, and how the checked values
//! build the core's [`Mf`](crate::core::Mf)s from numbers or, for
//! `discrete`, from `(x, y)` points ([`Build`]). Adding a shape is its file
//! plus one variant here; [`ShapeKind::spec`] and [`ShapeKind::index`] are
//! exhaustive matches, so the compiler asks for both, and [`ShapeKind::ALL`]
//! is checked against [`ShapeKind::index`] at compile time.

use crate::core::It2Set;

mod bell;
mod concave;
mod cosine;
mod discrete;
mod gauss;
mod gauss_product;
mod gauss_uncertain_mean;
mod gauss_uncertain_sigma;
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

/// Builds a shape's set from checked numbers and the height.
pub type BuildNumbers = fn(&[f64], f64) -> Option<It2Set>;

/// Builds a shape's set from checked `(x, y)` points and the height.
pub type BuildPoints = fn(&[(f64, f64)], f64) -> Option<It2Set>;

/// How a shape's arguments are written, and how the checked values build
/// its set.
#[derive(Debug, Clone, Copy)]
pub enum Build {
    /// One number per parameter (`tri(a, b, c)`): the set from the checked
    /// values (as many as `params`) and the height; `None` only for a wrong
    /// number of values.
    Numbers(BuildNumbers),
    /// A list of `(x, y)` points (`discrete((0, 0), (1, 1))`), checked by
    /// validation: at least two, finite, `x` strictly increasing, `y` in
    /// `[0, 1]`, `x` in the universe when `located` holds 0. `params` names
    /// the two coordinates; `order`, `distinct` and `positive` are unused.
    /// `None` only for fewer than two points.
    Points(BuildPoints),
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
    /// Pairs `(i, j)` of parameters that must differ.
    pub distinct: &'static [(usize, usize)],
    /// Parameters that must be positive.
    pub positive: &'static [usize],
    /// Parameters that must lie in the variable's universe.
    pub located: &'static [usize],
    /// Single MF or IT2 constructor.
    pub form: Form,
    /// The arguments' form, and the set built from checked values.
    pub build: Build,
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
    /// `bell(center, width, slope)`.
    Bell,
    /// `ramp(start, end)`.
    Ramp,
    /// `rectangle(start, end)`.
    Rectangle,
    /// `sigmoid(inflection, slope)`.
    Sigmoid,
    /// `spike(center, width)`.
    Spike,
    /// `cosine(center, width)`.
    Cosine,
    /// `s_shape(start, end)`.
    SShape,
    /// `z_shape(start, end)`.
    ZShape,
    /// `concave(inflection, end)`.
    Concave,
    /// `pi_shape(bottom_left, top_left, top_right, bottom_right)`.
    PiShape,
    /// `gauss_product(mean_a, sigma_a, mean_b, sigma_b)`.
    GaussProduct,
    /// `sigmoid_product(left, rising, falling, right)`.
    SigmoidProduct,
    /// `sigmoid_difference(left, rising, falling, right)`.
    SigmoidDifference,
    /// `discrete((x1, y1), (x2, y2), …)`.
    Discrete,
}

impl ShapeKind {
    /// Every shape, in documentation order (`ALL[k.index()] == k`).
    pub const ALL: [ShapeKind; 19] = [
        ShapeKind::Tri,
        ShapeKind::Trap,
        ShapeKind::Gauss,
        ShapeKind::GaussUncertainMean,
        ShapeKind::GaussUncertainSigma,
        ShapeKind::Bell,
        ShapeKind::Ramp,
        ShapeKind::Rectangle,
        ShapeKind::Sigmoid,
        ShapeKind::Spike,
        ShapeKind::Cosine,
        ShapeKind::SShape,
        ShapeKind::ZShape,
        ShapeKind::Concave,
        ShapeKind::PiShape,
        ShapeKind::GaussProduct,
        ShapeKind::SigmoidProduct,
        ShapeKind::SigmoidDifference,
        ShapeKind::Discrete,
    ];

    /// The shape's facts.
    pub const fn spec(self) -> &'static ShapeSpec {
        match self {
            ShapeKind::Tri => &tri::SPEC,
            ShapeKind::Trap => &trap::SPEC,
            ShapeKind::Gauss => &gauss::SPEC,
            ShapeKind::GaussUncertainMean => &gauss_uncertain_mean::SPEC,
            ShapeKind::GaussUncertainSigma => &gauss_uncertain_sigma::SPEC,
            ShapeKind::Bell => &bell::SPEC,
            ShapeKind::Ramp => &ramp::SPEC,
            ShapeKind::Rectangle => &rectangle::SPEC,
            ShapeKind::Sigmoid => &sigmoid::SPEC,
            ShapeKind::Spike => &spike::SPEC,
            ShapeKind::Cosine => &cosine::SPEC,
            ShapeKind::SShape => &s_shape::SPEC,
            ShapeKind::ZShape => &z_shape::SPEC,
            ShapeKind::Concave => &concave::SPEC,
            ShapeKind::PiShape => &pi_shape::SPEC,
            ShapeKind::GaussProduct => &gauss_product::SPEC,
            ShapeKind::SigmoidProduct => &sigmoid_product::SPEC,
            ShapeKind::SigmoidDifference => &sigmoid_difference::SPEC,
            ShapeKind::Discrete => &discrete::SPEC,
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
            ShapeKind::Bell => 5,
            ShapeKind::Ramp => 6,
            ShapeKind::Rectangle => 7,
            ShapeKind::Sigmoid => 8,
            ShapeKind::Spike => 9,
            ShapeKind::Cosine => 10,
            ShapeKind::SShape => 11,
            ShapeKind::ZShape => 12,
            ShapeKind::Concave => 13,
            ShapeKind::PiShape => 14,
            ShapeKind::GaussProduct => 15,
            ShapeKind::SigmoidProduct => 16,
            ShapeKind::SigmoidDifference => 17,
            ShapeKind::Discrete => 18,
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
            for &(i, j) in spec.distinct {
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
            match spec.build {
                Build::Numbers(build) => {
                    let too_many = vec![0.5; spec.params.len() + 1];
                    assert!(build(&too_many, 1.0).is_none(), "{}", spec.keyword);
                }
                Build::Points(build) => {
                    assert!(build(&[(0.5, 0.5)], 1.0).is_none(), "{}", spec.keyword);
                    assert!(build(&[(0.0, 0.0), (1.0, 1.0)], 1.0).is_some(), "{}", spec.keyword);
                }
            }
        }
    }
}

//! The membership-function shapes: one file each, one registry line each.
//!
//! A shape's file holds everything about it: its parameters (a struct),
//! its evaluation (`no_std`, generic over [`Float`]), and the facts the
//! rest of the crate asks of it through the [`Shape`] trait: support,
//! breakpoints, grid peaks, coverage, FuzzyLite and FCL export, FOU
//! scaling, and, for a `.fzl` function ([`Callable`]), its validation
//! rules and words for the editor. The `shapes!` list below (macro in `registry.rs`)
//! generates from these the core's [`Mf`] enum (re-exported as
//! [`crate::core::Mf`]), the conversions between `Mf` and the structs, the
//! language's [`ShapeKind`] and each function's [`ShapeSpec`] (keyword,
//! parameter names and arity, argument form, builder). Adding a shape is
//! its file plus its line; the trait's required items are what the file
//! must say.
//!
//! Where the language and the core differ: `gauss_uncertain_mean` and
//! `gauss_uncertain_sigma` are IT2 constructors ([`Constructor`]), a whole
//! set from one call; the first builds two MFs that have no keyword of
//! their own (`half` entries: [`GaussPlateau`], [`GaussValley`]).

#[cfg(feature = "std")]
use crate::core::Universe;
use crate::core::{Float, It2Set};
#[cfg(feature = "std")]
use crate::validate::coverage::Piece;

mod prelude;
pub(crate) mod registry;

/// Defines a [`Visit`] that calls one [`Shape`] item.
macro_rules! visitor {
    ($(#[$doc:meta])* $name:ident $(<$F:ident: Float>)? ($($arg:ident: $ty:ty),*) -> $out:ty, |$s:ident| $body:expr) => {
        $(#[$doc])*
        struct $name $(<$F>)? ($($ty),*);
        impl $(<$F: $crate::core::Float>)? $crate::shapes::Visit for $name $(<$F>)? {
            type Out = $out;
            #[inline(always)]
            fn visit<S: $crate::shapes::Shape>(self, $s: S) -> $out {
                let $name($($arg),*) = self;
                $body
            }
        }
    };
}
pub(crate) use trap::eval as trapezoid;
pub(crate) use visitor;

registry::shapes! {
    Tri { a, b, c } = tri::Tri,
    Trap { a, b, c, d } = trap::Trap,
    Gauss { mean, sigma } = gauss::Gauss,
    it2 GaussUncertainMean = gauss_uncertain_mean::GaussUncertainMean,
    it2 GaussUncertainSigma = gauss_uncertain_sigma::GaussUncertainSigma,
    half GaussPlateau { m1, m2, sigma } = gauss_plateau::GaussPlateau,
    half GaussValley { m1, m2, sigma } = gauss_valley::GaussValley,
    Bell { center, width, slope } = bell::Bell,
    Ramp { start, end } = ramp::Ramp,
    Rectangle { start, end } = rectangle::Rectangle,
    Sigmoid { inflection, slope } = sigmoid::Sigmoid,
    Spike { center, width } = spike::Spike,
    Cosine { center, width } = cosine::Cosine,
    SShape { start, end } = s_shape::SShape,
    ZShape { start, end } = z_shape::ZShape,
    Concave { inflection, end } = concave::Concave,
    PiShape { bottom_left, top_left, top_right, bottom_right } = pi_shape::PiShape,
    GaussProduct { mean_a, sigma_a, mean_b, sigma_b } = gauss_product::GaussProduct,
    SigmoidProduct { left, rising, falling, right } = sigmoid_product::SigmoidProduct,
    SigmoidDifference { left, rising, falling, right } = sigmoid_difference::SigmoidDifference,
    Discrete { points: Points } = discrete::Discrete,
    Binary { start, direction } = binary::Binary,
}

/// A point list `(x, y), …` borrowed for `'static`, so that [`Mf`] stays
/// `Copy`: generated code writes it as a constant slice, the interpreter
/// interns it once per distinct list (`validate::point_pool`).
pub type Points = &'static [(f64, f64)];

/// The value of one field of a shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Param {
    /// A number.
    Number(f64),
    /// A point list.
    Points(Points),
}

/// A type a shape's field may have.
pub trait Field: Copy {
    /// The field's value.
    fn param(self) -> Param;
}

impl Field for f64 {
    fn param(self) -> Param {
        Param::Number(self)
    }
}

impl Field for Points {
    fn param(self) -> Param {
        Param::Points(self)
    }
}

/// A generic function over shapes ([`Mf::visit`]).
pub trait Visit {
    /// The result.
    type Out;
    /// Applies the function to one shape.
    fn visit<S: Shape>(self, shape: S) -> Self::Out;
}

/// Everything the crate knows about one membership-function shape.
///
/// `x` given to [`Shape::eval`] is never NaN (the caller returns 0 for it).
pub trait Shape: Copy + Into<Mf> {
    /// The `.fzl` keyword of a [`Callable`] shape; for a `half`, its name
    /// in words (in messages such as FOU errors).
    const NAME: &'static str;
    /// FuzzyLite's term with the same parameters, in the same order, and
    /// the same height (`None`: FuzzyLite has no such term). FLL export
    /// writes it ([`Shape::fll`]), FLL import reads it back.
    const FLL: Option<&'static str>;
    /// Whether the MF is piecewise linear (then `LMF ≤ UMF` is checked
    /// exactly at its breakpoints).
    const PIECEWISE_LINEAR: bool;

    /// The membership degree of `x` (not NaN), the parameters taken in `F`.
    fn eval<F: Float>(&self, x: F, slopes: [F; 2]) -> F;

    /// Input-independent values [`Shape::eval`] takes precomputed (the
    /// reciprocal edge widths of a triangle or trapezoid); `[0, 0]`.
    fn slopes(&self) -> [f64; 2] {
        [0.0, 0.0]
    }

    /// The closed interval outside which the MF is 0, possibly unbounded
    /// on one side (`None`: positive everywhere, like a Gaussian).
    fn support(&self) -> Option<(f64, f64)>;

    /// The points where the formula changes (feet, peaks, plateau ends),
    /// at most 4; a point list's are all in [`Shape::points`].
    fn breakpoints(&self) -> ([f64; 4], usize);

    /// The `(x, y)` points of a point-list shape; empty.
    fn points(&self) -> &'static [(f64, f64)] {
        &[]
    }

    /// `[a, b, c, d]` of a shape that is the trapezoid `h · trap(a, b, c,
    /// d)` (a triangle: `c = b`), for the tri/trap FOU scaling and tuners.
    /// Such a shape evaluates by `trap::eval` on these parameters with its
    /// [`Shape::slopes`], bit for bit: the interpreter evaluates it so
    /// ([`crate::core::Trapezoid`]; tested in `core::mf`).
    fn trapezoid(&self) -> Option<[f64; 4]> {
        None
    }

    /// Where the MF peaks, for the rule grid of surface plots (a
    /// triangle's apex twice, a trapezoid's plateau ends).
    fn peaks(&self) -> [f64; 2];

    /// FuzzyLite's term and its parameters (without the height), or the
    /// shape in words when FuzzyLite has none. Default: [`Shape::FLL`]
    /// with the fields in order, a point list flattened to `x1 y1 x2 y2 …`.
    #[cfg(feature = "std")]
    fn fll(&self) -> Result<(&'static str, Vec<f64>), &'static str> {
        let name = Self::FLL.ok_or(Self::NAME)?;
        let mut values = Vec::new();
        Into::<Mf>::into(*self).fields(|field, p| match p {
            Param::Number(_) if field == "h" => {}
            Param::Number(v) => values.push(v),
            Param::Points(points) => values.extend(points.iter().flat_map(|&(x, y)| [x, y])),
        });
        Ok((name, values))
    }

    /// The MF as an FCL point list (linear between points, constant
    /// beyond them, the height applied), repeated `x` allowed; `None` for
    /// a curved shape or one with vertical edges (the default).
    #[cfg(feature = "std")]
    fn fcl(&self) -> Option<Vec<(f64, f64)>> {
        None
    }

    /// Where the MF is positive (`None`: everywhere); for a shape whose
    /// positive set may have holes, the smallest piece holding it.
    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece>;

    /// Where the MF is positive, as pieces whose union is that set.
    #[cfg(feature = "std")]
    fn positive_pieces(&self) -> Vec<Option<Piece>> {
        vec![self.positive_set()]
    }

    /// The set with this upper MF and `lower` with its FOU scaled by
    /// `scale ≥ 0`, not 1 (`crate::transform::fou`); `None`: the pair has
    /// no FOU scaling (the default).
    #[cfg(feature = "std")]
    fn scale_fou(&self, lower: &Mf, scale: f64, universe: Universe) -> Option<It2Set> {
        let _ = (lower, scale, universe);
        None
    }
}

/// A shape that is a `.fzl` function of its own (`tri(a, b, c)`): its
/// parameters are its fields.
pub trait Callable: Shape {
    /// The checks on its parameters.
    const RULES: Rules;
    /// The shape in words (editor hovers and completion).
    const WORDS: &'static str;
}

/// A `.fzl` function that defines a whole IT2 set.
pub trait Constructor {
    /// Its facts ([`Form::Constructor`]).
    const SPEC: ShapeSpec;
}

/// The checks on a shape's parameters, by index in call order.
#[derive(Debug, Clone, Copy)]
pub struct Rules {
    /// Pairs `(i, j)` with `v[i] ≤ v[j]` (or `<` when `strict`), in the
    /// order they chain (`a ≤ b ≤ c`).
    pub order: &'static [(usize, usize)],
    /// Whether `order` is strict.
    pub strict: bool,
    /// Pairs `(i, j)` of parameters that must differ.
    pub distinct: &'static [(usize, usize)],
    /// Parameters that must be positive.
    pub positive: &'static [usize],
    /// Parameters that must lie in the variable's universe.
    pub located: &'static [usize],
    /// Pairs `(i, j)`: parameter `i` only matters by which side of
    /// parameter `j` it lies on (`binary`'s `direction` and `start`), so
    /// any value on that side means the same; FLL import writes a finite
    /// one for FuzzyLite's `±inf` there.
    pub sides: &'static [(usize, usize)],
}

impl Rules {
    /// No checks.
    pub const NONE: Rules =
        Rules { order: &[], strict: false, distinct: &[], positive: &[], located: &[], sides: &[] };
}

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

/// Builds a shape's set from checked, interned `(x, y)` points and the
/// height.
pub type BuildPoints = fn(Points, f64) -> Option<It2Set>;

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

/// The facts validation and the editor need about one `.fzl` function.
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
    /// Pairs `(i, j)`: parameter `i` only matters by which side of
    /// parameter `j` it lies on ([`Rules::sides`]).
    pub sides: &'static [(usize, usize)],
    /// Single MF or IT2 constructor.
    pub form: Form,
    /// The arguments' form, and the set built from checked values.
    pub build: Build,
    /// The shape in words.
    pub words: &'static str,
    /// FuzzyLite's term with the same parameters in the same order.
    pub fll: Option<&'static str>,
}

/// The spec of a [`Callable`] shape with these parameter names and builder
/// (the registry derives both from the shape's fields).
pub const fn callable_spec<S: Callable>(
    params: &'static [&'static str],
    build: Build,
) -> ShapeSpec {
    ShapeSpec {
        keyword: S::NAME,
        params,
        order: S::RULES.order,
        strict: S::RULES.strict,
        distinct: S::RULES.distinct,
        positive: S::RULES.positive,
        located: S::RULES.located,
        sides: S::RULES.sides,
        form: Form::Single,
        build,
        words: S::WORDS,
        fll: S::FLL,
    }
}

// What the front end asks of an `Mf`, through its shape.
#[cfg(feature = "std")]
mod facts {
    use super::*;
    visitor!(Fll() -> Result<(&'static str, Vec<f64>), &'static str>, |s| s.fll());
    visitor!(Fcl() -> Option<Vec<(f64, f64)>>, |s| s.fcl());
    visitor!(PositiveSet() -> Option<Piece>, |s| s.positive_set());
    visitor!(PositivePieces() -> Vec<Option<Piece>>, |s| s.positive_pieces());
    visitor!(ScaleFou(lower: Mf, scale: f64, universe: Universe) -> Option<It2Set>,
        |s| s.scale_fou(&lower, scale, universe));

    impl Mf {
        /// [`Shape::fll`] of the shape.
        pub fn fll(&self) -> Result<(&'static str, Vec<f64>), &'static str> {
            self.visit(Fll())
        }

        /// [`Shape::fcl`] of the shape.
        pub fn fcl(&self) -> Option<Vec<(f64, f64)>> {
            self.visit(Fcl())
        }

        /// [`Shape::positive_set`] of the shape.
        pub fn positive_set(&self) -> Option<Piece> {
            self.visit(PositiveSet())
        }

        /// [`Shape::positive_pieces`] of the shape.
        pub fn positive_pieces(&self) -> Vec<Option<Piece>> {
            self.visit(PositivePieces())
        }

        /// [`Shape::scale_fou`] with this MF as the upper one.
        pub fn scale_fou(&self, lower: &Mf, scale: f64, universe: Universe) -> Option<It2Set> {
            self.visit(ScaleFou(*lower, scale, universe))
        }
    }
}

impl ShapeKind {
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

    /// The shape whose FuzzyLite term is `fll`, if any.
    pub fn from_fll(fll: &str) -> Option<ShapeKind> {
        ShapeKind::ALL.into_iter().find(|k| k.spec().fll == Some(fll))
    }
}

// `ALL` lists every variant exactly once, in declaration order.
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
            for &(i, j) in spec.distinct.iter().chain(spec.sides) {
                assert!(i < spec.params.len() && j < spec.params.len(), "{}", spec.keyword);
            }
            for &(i, j) in spec.sides {
                // A side is of another parameter, which is itself a number
                // (not a side of a third: the import resolves one level).
                assert!(i != j && !spec.sides.iter().any(|s| s.0 == j), "{}", spec.keyword);
            }
            for &i in spec.positive.iter().chain(spec.located) {
                assert!(i < spec.params.len(), "{}", spec.keyword);
            }
            if let Some(fll) = spec.fll {
                assert_eq!(ShapeKind::from_fll(fll), Some(k), "two shapes export as {fll}");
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
                    let too_few = vec![0.5; spec.params.len() - 1];
                    assert!(build(&too_few, 1.0).is_none(), "{}", spec.keyword);
                }
                Build::Points(build) => {
                    assert!(build(&[(0.5, 0.5)], 1.0).is_none(), "{}", spec.keyword);
                    assert!(build(&[(0.0, 0.0), (1.0, 1.0)], 1.0).is_some(), "{}", spec.keyword);
                }
            }
        }
    }

    /// FLL import reads a term's numbers in the `.fzl` call order: every
    /// shape with an FLL name must export its parameters in that order,
    /// the height apart.
    #[test]
    fn fll_export_keeps_the_call_order() {
        for k in ShapeKind::ALL {
            let spec = k.spec();
            let (Some(fll), Build::Numbers(build)) = (spec.fll, spec.build) else { continue };
            let values: Vec<f64> = (1..=spec.params.len()).map(|i| i as f64 / 8.0).collect();
            let set = build(&values, 0.75).expect("the right arity");
            let exported = set.upper.fll();
            assert_eq!(exported, Ok((fll, values)), "{}", spec.keyword);
            assert_eq!(set.upper.height(), 0.75, "{}", spec.keyword);
        }
    }

    /// Every field name a [`Callable`] shape declares is a parameter name
    /// of its `.fzl` function, in order (numbers), and `h` is last.
    #[test]
    fn fields_are_the_parameters() {
        for k in ShapeKind::ALL {
            let spec = k.spec();
            let Build::Numbers(build) = spec.build else { continue };
            if spec.form == Form::Constructor {
                continue;
            }
            let set = build(&vec![0.5; spec.params.len()], 1.0).expect("the right arity");
            let mut names = Vec::new();
            set.upper.fields(|n, _| names.push(n));
            assert_eq!(names.pop(), Some("h"));
            assert_eq!(names, spec.params, "{}", spec.keyword);
        }
    }
}

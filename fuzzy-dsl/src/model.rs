//! The validated controller: what a `.fzl` spec means, with names resolved to
//! indices. The front end ([`crate::syntax`], [`crate::validate`]) produces
//! it; the interpreter's [`crate::plan`] and the code generator consume it.

use crate::core::{Hedge, It2Set, SNorm, TNorm, TrAlgorithm, Universe};

/// A position in a `.fzl` source: 1-based line and column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Location {
    /// 1-based line.
    pub line: u32,
    /// 1-based column (in characters).
    pub col: u32,
}

/// The type-reduction method (`type_reduction = …`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TypeReduction {
    /// Centre of sets: each rule's consequent is replaced by its centroid
    /// interval, computed once on the sampled output universe.
    CentreOfSets,
    /// Centroid of the aggregated output set, sampled on
    /// `linspace(lo, hi, resolution)`.
    Centroid,
}

impl TypeReduction {
    /// Both methods, in documentation order.
    pub const ALL: [TypeReduction; 2] = [TypeReduction::CentreOfSets, TypeReduction::Centroid];

    /// The spelling used in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            TypeReduction::CentreOfSets => "centre_of_sets",
            TypeReduction::Centroid => "centroid",
        }
    }
}

/// What an input gap (a point where no term's upper MF is positive) is
/// (`coverage = error | warn | allow`, default `warn`). Where nothing fires,
/// the outputs take their defaults.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Coverage {
    /// A gap is an error.
    Error,
    /// A gap is a warning.
    Warn,
    /// Gaps are not reported.
    Allow,
}

impl Coverage {
    /// Every level, in documentation order.
    pub const ALL: [Coverage; 3] = [Coverage::Error, Coverage::Warn, Coverage::Allow];

    /// The spelling used in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            Coverage::Error => "error",
            Coverage::Warn => "warn",
            Coverage::Allow => "allow",
        }
    }
}

/// Where the output universe is sampled (`sampling = endpoints | midpoint`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Sampling {
    /// `linspace(lo, hi, N)`: both ends included (PyIT2FLS, numpy).
    Endpoints,
    /// The midpoints of `N` equal intervals, `lo + (k + ½)(hi − lo)/N`
    /// (FuzzyLite's integral defuzzifiers).
    Midpoint,
}

impl Sampling {
    /// Both, in documentation order.
    pub const ALL: [Sampling; 2] = [Sampling::Endpoints, Sampling::Midpoint];

    /// The spelling used in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            Sampling::Endpoints => "endpoints",
            Sampling::Midpoint => "midpoint",
        }
    }

    /// Sample `k` of `n` on `u`.
    pub fn sample(self, u: Universe, k: usize, n: usize) -> f64 {
        match self {
            Sampling::Endpoints => u.sample(k, n),
            Sampling::Midpoint => u.sample_midpoint(k, n),
        }
    }
}

/// The floating-point type of generated code (`precision = f64 | f32`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Precision {
    /// `f64` (the interpreter always computes in `f64`).
    F64,
    /// `f32`: inputs, outputs and the whole numeric core in single
    /// precision, for microcontrollers with a single-precision FPU.
    F32,
}

impl Precision {
    /// Both, in documentation order.
    pub const ALL: [Precision; 2] = [Precision::F64, Precision::F32];

    /// The spelling used in `.fzl` files.
    pub const fn keyword(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }
}

/// Inference settings of a controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// AND and implication (`and = min | product`; default `min`).
    pub t_norm: TNorm,
    /// `type_reduction = centre_of_sets | centroid` (default `centre_of_sets`).
    pub type_reduction: TypeReduction,
    /// `algorithm = km | ekm | eiasc | exhaustive | wu_mendel | nie_tan`
    /// (default `km`; [`TrAlgorithm::ALL`] lists them).
    pub algorithm: TrAlgorithm,
    /// `resolution = N`: sample points of each output universe (default
    /// 101). Used for the centroid of the aggregated set and for the term
    /// centroids of centre-of-sets.
    pub resolution: usize,
    /// `or = max | probabilistic | bounded` (default `max`).
    pub s_norm: SNorm,
    /// `coverage = error | warn | allow` (default `warn`).
    pub coverage: Coverage,
    /// `sampling = endpoints | midpoint` (default `endpoints`).
    pub sampling: Sampling,
    /// `defuzzifier = centroid | bisector | mean_of_maximum |
    /// smallest_of_maximum | largest_of_maximum` (default `centroid`).
    pub defuzzifier: crate::core::Defuzzifier,
    /// `activation_threshold = t` (default 0): a rule whose weighted upper
    /// firing is below `t` does not fire ([`crate::core::activate`]).
    /// FuzzyLite's `General` activation is `t = 1e-6` (its `macheps`).
    pub activation_threshold: f64,
    /// `precision = f64 | f32` (default `f64`): the float type of generated
    /// code.
    pub precision: Precision,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            t_norm: TNorm::Min,
            type_reduction: TypeReduction::CentreOfSets,
            algorithm: TrAlgorithm::Km,
            resolution: 101,
            s_norm: SNorm::Max,
            coverage: Coverage::Warn,
            sampling: Sampling::Endpoints,
            defuzzifier: crate::core::Defuzzifier::Centroid,
            activation_threshold: 0.0,
            precision: Precision::F64,
        }
    }
}

/// A linguistic term: a name and its IT2 set.
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// The term's name (`S`, `NB`, …).
    pub name: String,
    /// Its membership functions.
    pub set: It2Set,
    /// The MF text as written in the spec (for comments and docs).
    pub source: String,
    /// Where the term is defined.
    pub location: Location,
}

/// An input or output variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// The variable's name (`d_rt`).
    pub name: String,
    /// Its universe of discourse.
    pub universe: Universe,
    /// The unit annotation, if any (`m`, `rad`, `m/s`).
    pub unit: Option<String>,
    /// Its terms, in declaration order.
    pub terms: Vec<Term>,
    /// Outputs only: the value when no rule fires (the spec's `default`, or
    /// the universe's midpoint). Inputs: `None`.
    pub default: Option<f64>,
    /// Where the variable is declared.
    pub location: Location,
}

/// A rule's condition: clauses joined by `and` (the t-norm) and `or` (the
/// s-norm). Inputs not named are "don't care".
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Antecedent {
    /// `input is [hedges] term`: the hedges as written, so the one next to
    /// the term applies first (`not very T` is `not (very T)`).
    Is {
        /// Input index.
        input: usize,
        /// Term index.
        term: usize,
        /// Hedges (and `not`), outermost first.
        hedges: Vec<Hedge>,
    },
    /// `a and b`: `[T(a̲, b̲), T(ā, b̄)]`.
    And(Box<Antecedent>, Box<Antecedent>),
    /// `a or b`: `[S(a̲, b̲), S(ā, b̄)]`.
    Or(Box<Antecedent>, Box<Antecedent>),
}

impl Antecedent {
    /// `input is term`, without hedges.
    pub fn is(input: usize, term: usize) -> Antecedent {
        Antecedent::Is { input, term, hedges: Vec::new() }
    }

    /// The conjunction of `(input, term)` clauses, folded left to right
    /// (a rule table's row and column); `None` for no clause.
    pub fn all(clauses: &[(usize, usize)]) -> Option<Antecedent> {
        let mut it = clauses.iter().map(|&(i, t)| Antecedent::is(i, t));
        let first = it.next()?;
        Some(it.fold(first, |a, b| Antecedent::And(Box::new(a), Box::new(b))))
    }

    /// The `(input, term)` pairs of its clauses, left to right.
    pub fn atoms(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        self.visit(&mut |a| {
            if let Antecedent::Is { input, term, .. } = a {
                out.push((*input, *term));
            }
        });
        out
    }

    /// Whether the condition is a conjunction of clauses without hedges (a
    /// rule-table condition; order does not matter).
    pub fn is_plain_conjunction(&self) -> bool {
        match self {
            Antecedent::Is { hedges, .. } => hedges.is_empty(),
            Antecedent::And(a, b) => a.is_plain_conjunction() && b.is_plain_conjunction(),
            Antecedent::Or(..) => false,
        }
    }

    /// Whether `or` occurs.
    pub fn uses_or(&self) -> bool {
        match self {
            Antecedent::Is { .. } => false,
            Antecedent::And(a, b) => a.uses_or() || b.uses_or(),
            Antecedent::Or(..) => true,
        }
    }

    /// Whether `and` occurs.
    pub fn uses_and(&self) -> bool {
        match self {
            Antecedent::Is { .. } => false,
            Antecedent::Or(a, b) => a.uses_and() || b.uses_and(),
            Antecedent::And(..) => true,
        }
    }

    /// Calls `f` on every node, parents before children, left to right.
    pub fn visit(&self, f: &mut impl FnMut(&Antecedent)) {
        f(self);
        match self {
            Antecedent::Is { .. } => {}
            Antecedent::And(a, b) | Antecedent::Or(a, b) => {
                a.visit(f);
                b.visit(f);
            }
        }
    }

    /// The condition as `.fzl` text (`a is X and (b is very Y or c is not Z)`),
    /// with the names of `inputs`; parentheses only where `or` is inside `and`.
    pub fn text(&self, inputs: &[Variable]) -> String {
        match self {
            Antecedent::Is { input, term, hedges } => {
                let var = &inputs[*input];
                let mut s = format!("{} is ", var.name);
                for h in hedges {
                    s.push_str(h.keyword());
                    s.push(' ');
                }
                s.push_str(&var.terms[*term].name);
                s
            }
            Antecedent::And(a, b) => {
                let part = |x: &Antecedent| match x {
                    Antecedent::Or(..) => format!("({})", x.text(inputs)),
                    Antecedent::Is { .. } | Antecedent::And(..) => x.text(inputs),
                };
                format!("{} and {}", part(a), part(b))
            }
            Antecedent::Or(a, b) => format!("{} or {}", a.text(inputs), b.text(inputs)),
        }
    }
}

/// One rule: `if <antecedent> then <consequents> [weight w]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    /// The condition.
    pub antecedent: Antecedent,
    /// `(output index, term index)` pairs: what the rule concludes.
    pub consequents: Vec<(usize, usize)>,
    /// The rule weight in `(0, 1]` (default 1): scales the firing interval.
    pub weight: f64,
    /// The rule in list form (`if d_rt is M and theta_rt is N then v_r is F,
    /// v_l is M`), for comments in generated code.
    pub text: String,
    /// Where the rule (or its table cell) is written.
    pub location: Location,
}

/// A validated controller.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// The controller's name (`flc_rt`).
    pub name: String,
    /// Inference settings.
    pub settings: Settings,
    /// Input variables, in declaration order.
    pub inputs: Vec<Variable>,
    /// Output variables, in declaration order.
    pub outputs: Vec<Variable>,
    /// Rules, in the order written (table cells row-major).
    pub rules: Vec<Rule>,
}

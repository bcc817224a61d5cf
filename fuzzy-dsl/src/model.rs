//! The validated controller: what a `.fzl` spec means, with names resolved to
//! indices. The front end ([`crate::syntax`], [`crate::validate`]) produces
//! it; the interpreter's [`crate::plan`] and the code generator consume it.

use crate::core::{It2Set, TNorm, TrAlgorithm, Universe};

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
    /// `resolution = N`: sample points of each output universe, both ends
    /// included (default 101). Used for the centroid of the aggregated set
    /// and for the term centroids of centre-of-sets.
    pub resolution: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            t_norm: TNorm::Min,
            type_reduction: TypeReduction::CentreOfSets,
            algorithm: TrAlgorithm::Km,
            resolution: 101,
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

/// One rule: `if <antecedents> then <consequents> [weight w]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    /// `(input index, term index)` pairs, joined by the t-norm, in the order
    /// written. Inputs not named are "don't care".
    pub antecedents: Vec<(usize, usize)>,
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

//! Exchange with other fuzzy-logic tools: export a validated [`Model`] to
//! FuzzyLite's FLL ([`fll`]) and to IEC 61131-7 FCL ([`fcl`]); import an FLL
//! engine as `.fzl` ([`fll_import`], the subset the language expresses).
//!
//! Both formats are type-1 Mamdani. What maps and what does not:
//!
//! - a type-1 spec (every lower MF equal to its upper MF) maps term by term;
//!   an IT2 spec exports its upper or its lower MFs ([`MfChoice`]), with a
//!   warning: the exported controller is a type-1 controller, not the IT2 one;
//! - `type_reduction = centroid` maps to the spec's defuzzifier over
//!   `resolution` points. FuzzyLite integrates by the midpoint rule over `N`
//!   intervals of the output's range, which is `sampling = midpoint`; for
//!   `sampling = endpoints` (`linspace(lo, hi, N)`) FLL export widens each
//!   output's range by half a sample step on each side, which makes
//!   FuzzyLite's midpoints the spec's samples exactly (see [`fll`]); FCL has
//!   no resolution, and keeps the universe;
//! - rules: `and`, `or` (the s-norm), parentheses and `not` map to both
//!   formats; the hedges `very`, `somewhat`, `extremely`, `seldom` to FLL
//!   only (FCL refuses them with the rule's location);
//! - `type_reduction = centre_of_sets` has no equivalent for Mamdani terms in
//!   either format (FuzzyLite's weighted average needs Takagi–Sugeno
//!   terms): refused unless [`ExportOptions::tr_as_centroid`] is set, which
//!   exports a centroid defuzzifier with a warning that the outputs differ;
//! - the type-reduction algorithm (`km`, `eiasc`, …) only matters for IT2
//!   sets and is dropped;
//! - shapes: triangles, trapezoids and Gaussians map to FLL terms (with their
//!   height); the Gaussian plateau (the UMF of a Gaussian with uncertain mean)
//!   to FLL's `GaussianProduct`; the Gaussian valley (its LMF) has no FLL
//!   term and is an error. FCL has piecewise-linear point lists only:
//!   triangles and trapezoids export, Gaussian shapes are an error.

pub mod fcl;
pub mod fll;
pub mod fll_import;

use std::fmt;

use crate::core::{Mf, TNorm};
use crate::model::{Location, Model, TypeReduction, Variable};

/// Which MF of each IT2 term to export.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MfChoice {
    /// The upper MF (UMF).
    Upper,
    /// The lower MF (LMF).
    Lower,
}

impl MfChoice {
    /// `upper` / `lower`.
    pub const fn keyword(self) -> &'static str {
        match self {
            MfChoice::Upper => "upper",
            MfChoice::Lower => "lower",
        }
    }
}

/// How to export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ExportOptions {
    /// For an IT2 spec: which MFs to export (`None`: an IT2 spec is refused).
    pub mfs: Option<MfChoice>,
    /// Export centre-of-sets type reduction as a centroid defuzzifier.
    pub tr_as_centroid: bool,
}

/// An exported controller: the text and what was not carried over.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// The file's text.
    pub text: String,
    /// Where the exported controller differs from the spec.
    pub warnings: Vec<ExportWarning>,
}

/// Where an exported controller differs from its spec.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExportWarning {
    /// An IT2 spec exported with one of its MFs per term.
    Type1Of(MfChoice),
    /// Centre-of-sets type reduction exported as a centroid defuzzifier.
    CentroidForCentreOfSets,
}

impl fmt::Display for ExportWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExportWarning::Type1Of(m) => write!(
                f,
                "the spec is interval type-2 and the format is type-1: each term is exported as \
                 its {} MF, so the exported controller is a type-1 approximation",
                m.keyword()
            ),
            ExportWarning::CentroidForCentreOfSets => f.write_str(
                "`type_reduction = centre_of_sets` is exported as a centroid defuzzifier: the \
                 exported controller's outputs differ from the spec's",
            ),
        }
    }
}

/// Why a spec cannot be exported.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExportError {
    /// An IT2 spec and no [`MfChoice`].
    #[error(
        "`{controller}` is interval type-2 and {format} is type-1: choose which MFs to export \
         (--mfs upper | lower)"
    )]
    It2NeedsChoice {
        /// The controller.
        controller: String,
        /// The format's name.
        format: &'static str,
    },
    /// Centre-of-sets type reduction without [`ExportOptions::tr_as_centroid`].
    #[error(
        "`type_reduction = centre_of_sets` has no {format} equivalent for Mamdani terms; export \
         it as a centroid defuzzifier (--tr-as-centroid) or set `type_reduction = centroid`"
    )]
    CentreOfSets {
        /// The format's name.
        format: &'static str,
    },
    /// A hedge the format cannot express (FCL has only `NOT`).
    #[error(
        "{line}:{col}: the hedge `{hedge}` has no {format} equivalent",
        line = location.line, col = location.col
    )]
    Hedge {
        /// The hedge's keyword.
        hedge: &'static str,
        /// The format's name.
        format: &'static str,
        /// Where the rule is written.
        location: Location,
    },
    /// A shape the format cannot express.
    #[error(
        "{line}:{col}: term `{term}` of `{variable}`: {shape} has no {format} equivalent",
        line = location.line, col = location.col
    )]
    Shape {
        /// The variable.
        variable: String,
        /// The term.
        term: String,
        /// The shape's description.
        shape: &'static str,
        /// The format's name.
        format: &'static str,
        /// Where the term is defined.
        location: Location,
    },
}

/// The exported MF of every term of `v` (`choice` picks for IT2 terms).
fn term_mfs(v: &Variable, choice: MfChoice) -> impl Iterator<Item = (&crate::model::Term, Mf)> {
    v.terms.iter().map(move |t| {
        let mf = match choice {
            MfChoice::Upper => t.set.upper,
            MfChoice::Lower => t.set.lower,
        };
        (t, mf)
    })
}

/// The checks shared by both formats: returns the MF choice to use and the
/// warnings.
fn prepare(
    model: &Model,
    options: ExportOptions,
    format: &'static str,
) -> Result<(MfChoice, Vec<ExportWarning>), ExportError> {
    let mut warnings = Vec::new();
    let type1 =
        model.inputs.iter().chain(&model.outputs).all(|v| v.terms.iter().all(|t| t.set.is_type1()));
    let choice = match (type1, options.mfs) {
        (true, choice) => choice.unwrap_or(MfChoice::Upper),
        (false, Some(choice)) => {
            warnings.push(ExportWarning::Type1Of(choice));
            choice
        }
        (false, None) => {
            return Err(ExportError::It2NeedsChoice { controller: model.name.clone(), format });
        }
    };
    match (model.settings.type_reduction, options.tr_as_centroid) {
        (TypeReduction::Centroid, _) => {}
        (TypeReduction::CentreOfSets, true) => {
            warnings.push(ExportWarning::CentroidForCentreOfSets)
        }
        (TypeReduction::CentreOfSets, false) => return Err(ExportError::CentreOfSets { format }),
    }
    Ok((choice, warnings))
}

/// A number as Rust prints it: the shortest text that reads back to the same
/// `f64` (so the export is lossless for every value).
fn num(x: f64) -> String {
    format!("{x}")
}

/// FuzzyLite's / FCL's name of a t-norm.
const fn tnorm_name(t: TNorm, format: Format) -> &'static str {
    match (t, format) {
        (TNorm::Min, Format::Fll) => "Minimum",
        (TNorm::Product, Format::Fll) => "AlgebraicProduct",
        (TNorm::Min, Format::Fcl) => "MIN",
        (TNorm::Product, Format::Fcl) => "PROD",
    }
}

/// The two formats (for the shared helpers).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Fll,
    Fcl,
}

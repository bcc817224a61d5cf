//! The Rust code generator behind `fuzzy_macros::controller!` (feature
//! `codegen`).
//!
//! [`generate`] turns a validated [`Model`] into items: a unit struct with
//! `infer`, `infer_interval`, `infer_array` and `infer_batch`, an output
//! struct and an interval struct named after the spec's outputs, and
//! constants describing the inputs and outputs. Everything that does not
//! depend on the inputs comes from [`Plan`] (term centroids, sort orders,
//! sampled output sets) and is embedded as literals that round-trip exactly.
//!
//! The generated code calls the numeric core ([`crate::core`], as
//! `::fuzzy_dsl::core`; its public types are spelled [`crate::Interval`] and
//! [`crate::Universe`]) in exactly the order the
//! interpreter's [`crate::Spec::eval_with`] does, so both give the same bits:
//!
//! 1. [`Universe::clamp`](crate::core::Universe::clamp) each input, then
//!    [`It2Set::eval`](crate::core::It2Set::eval) of each of its terms (NaN: all `[0, 0]`);
//! 2. per rule, its condition as one expression in the order of the
//!    interpreter's postfix program: hedges by
//!    [`Hedge::apply_interval`](crate::core::Hedge::apply_interval),
//!    `and` by [`firing`](crate::core::firing), `or` by
//!    [`disjunction`](crate::core::disjunction); then `scale(weight)`
//!    (omitted for weight 1, as in the interpreter);
//! 3. per output, [`accumulate_sum`](crate::core::accumulate_sum) (centre of
//!    sets) or [`accumulate_max`](crate::core::accumulate_max) (centroid) of
//!    the rules concluding each term, in rule order;
//! 4. centre of sets: the merged firings gathered into the precomputed
//!    centroid orders and [`reduce_interval`](crate::core::reduce_interval)
//!    over the sorted centroids; centroid: [`aggregate`](crate::core::aggregate)
//!    on the sampled universe then type reduction over the samples (or, for
//!    a type-1 controller with another defuzzifier,
//!    [`defuzzify`](crate::core::defuzzify));
//! 5. [`finish`](crate::core::finish) with the output's default.
//!
//! Only the rule firings are shared between outputs (the interpreter
//! recomputes them per output; the values are the same).
//!
//! Steps 1–3 use sparse firing ([`crate::plan::sparse`]) when the inputs'
//! segment combinations are few: each input is placed in its segment, and
//! one `match` arm per group of combinations evaluates only the terms and
//! rules that can be non-zero there (the others are exactly `[0, 0]`, and
//! skipping them changes no bit). With centre of sets and an algorithm for
//! which points without weight change no bit
//! ([`crate::core::tr::drops_weightless_points`]: `km` over ≤ 8 terms),
//! each arm also does step 4 itself, over the centroids of just the terms
//! its rules conclude ([`crate::plan::OutputPlan::points_where`], the
//! interpreter's choice of points too); with `exhaustive`, over those and
//! each end's first point
//! ([`crate::core::tr::drops_weightless_points_but_first`]; the interpreter
//! reduces over all terms, the same bits). When every output is reduced in
//! the arms, the arms are functions of their own (`infer_arm::<ARM>`, and
//! `segments` for step 1), which `infer_scalar`'s `match` calls and, where
//! they vectorise, `infer_batch_sparse` runs in lanes over a batch sorted
//! by segment combination ([`crate::core::arms`]); `infer_scalar`'s
//! `match` is on the combination's number, one jump table. `infer_lanes` /
//! `infer_batch_simd` run 8 `f64` (16 `f32`)
//! inputs side by side ([`crate::core::lanes`]) as a loop over the lanes
//! around the scalar code, the same bits per lane by construction: the dense
//! body where it is branch-free (centre of sets by `exhaustive` or
//! `nie_tan`), which LLVM vectorises across the lanes, else the body of
//! `infer_interval`. `infer_interval` itself runs through
//! [`crate::core::lanes::dispatch`] too, so that a build for the baseline
//! CPU still evaluates one inference with AVX2 or AVX-512 where the CPU has
//! them (the same bits). `precision = f32` emits the same code over
//! `f32` (the core's [`crate::core::Float`] instance), lanes included; the
//! sparse batch is `f64` only.
//!
//! ```
//! use fuzzy_dsl::{codegen, Spec};
//! let spec = Spec::from_source("demo.fzl", "controller demo {
//!     input e [-1, 1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
//!     output u [-1, 1] { N = tri(-1, -1, 0); P = tri(0, 1, 1); }
//!     rules { if e is N then u is P; if e is P then u is N; } }").unwrap();
//! let code = codegen::generate_pretty(spec.model(), &codegen::Options::new("Demo")).unwrap();
//! assert!(code.contains("pub fn infer(e: f64) -> DemoOutput"));
//! ```

mod docs;
mod inference;
mod items;
mod literals;

use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;

pub use literals::float_literal_text;

use crate::model::Model;
use crate::plan::Plan;

/// How to name and document the generated items.
#[derive(Debug, Clone)]
pub struct Options {
    /// The controller type's name (`FlcRt`); the output structs are
    /// `{name}Output` and `{name}Interval`.
    pub type_name: String,
    /// The visibility of every generated item (`pub`, `pub(crate)`, empty).
    pub vis: TokenStream,
    /// The spec's path as shown in rustdoc (`specs/flc_rt.fzl`).
    pub spec_path: String,
    /// If set, a `const _: &str = include_str!(path)` is emitted so that
    /// cargo rebuilds the crate when the spec changes (an absolute path).
    pub include_path: Option<String>,
    /// The path of the `fuzzy-dsl` crate in the generated code
    /// (default `::fuzzy_dsl`).
    pub krate: TokenStream,
}

impl Options {
    /// Public items named `type_name`, documented as coming from `spec.fzl`,
    /// no `include_str!`, crate path `::fuzzy_dsl`.
    pub fn new(type_name: impl Into<String>) -> Options {
        Options {
            type_name: type_name.into(),
            vis: quote!(pub),
            spec_path: "spec.fzl".to_string(),
            include_path: None,
            krate: quote!(::fuzzy_dsl),
        }
    }

    /// The same options with the documented spec path.
    pub fn spec_path(mut self, path: impl Into<String>) -> Options {
        self.spec_path = path.into();
        self
    }
}

/// Why code could not be generated for a model (a model that the
/// validator accepts always generates; these guard hand-built models).
#[derive(Debug, thiserror::Error)]
pub enum CodegenError {
    /// The model has no input or no output.
    #[error("a controller needs at least one input and one output")]
    NoVariables,
    /// A variable has no terms.
    #[error("variable `{variable}` has no terms")]
    NoTerms {
        /// The variable.
        variable: String,
    },
    /// A rule refers to a variable or term index that does not exist.
    #[error("rule {rule} refers to a variable or term that does not exist")]
    BadReference {
        /// The rule, 1-based.
        rule: usize,
    },
    /// A name cannot be a Rust identifier (`self`, `3D`, or a leading `__`,
    /// which the generated code reserves).
    #[error("{what} `{name}` {reason}")]
    BadName {
        /// What the name is of ("type name", "input", …).
        what: String,
        /// The name.
        name: String,
        /// Why not.
        reason: &'static str,
    },
    /// The generated tokens do not parse as a Rust file (a bug).
    #[error("generated code does not parse")]
    Unparsable(#[source] syn::Error),
}

/// The generated items of a controller.
pub fn generate(model: &Model, options: &Options) -> Result<TokenStream, CodegenError> {
    check_model(model)?;
    let names = items::Names::new(model, options)?;
    let plan = Plan::new(model);
    let body = inference::infer_body(model, &plan, &names)?;
    let lanes = inference::lanes_body(model, &plan, &names);
    let arms = inference::arm_items(model, &plan, &names);
    Ok(items::items(model, &plan, options, &names, body, lanes, arms))
}

/// [`generate`], parsed with syn and formatted with prettyplease: the
/// readable form used by the snapshot tests and `fzl` tooling.
pub fn generate_pretty(model: &Model, options: &Options) -> Result<String, CodegenError> {
    let tokens = generate(model, options)?;
    match syn::parse2::<syn::File>(tokens) {
        Ok(file) => Ok(prettyplease::unparse(&file)),
        Err(e) => Err(CodegenError::Unparsable(e)),
    }
}

/// The items emitted instead of a controller whose spec is invalid: the
/// type names exist (so that uses of them do not add "cannot find type"
/// errors to the real one), with no inference functions.
pub fn stub(options: &Options) -> TokenStream {
    items::stub(options)
}

/// A Rust identifier for a spec name: raw (`r#type`) for keywords, an error
/// for names that cannot be identifiers (`self`, `_`) or that the generated
/// code reserves (leading `__`).
pub(crate) fn ident(name: &str, what: &str) -> Result<Ident, CodegenError> {
    let bad = |reason| Err(CodegenError::BadName { what: what.into(), name: name.into(), reason });
    if name.starts_with("__") {
        return bad("starts with `__`, which the generated code reserves");
    }
    if syn::parse_str::<Ident>(name).is_ok() {
        return Ok(Ident::new(name, Span::call_site()));
    }
    match name {
        "self" | "Self" | "super" | "crate" | "_" | "" => bad("cannot be a Rust identifier"),
        _ if name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !name.starts_with(|c: char| c.is_ascii_digit()) =>
        {
            Ok(Ident::new_raw(name, Span::call_site()))
        }
        _ => bad("is not a Rust identifier"),
    }
}

/// Index and shape checks (a validated model passes them all).
fn check_model(m: &Model) -> Result<(), CodegenError> {
    if m.inputs.is_empty() || m.outputs.is_empty() {
        return Err(CodegenError::NoVariables);
    }
    for v in m.inputs.iter().chain(&m.outputs) {
        if v.terms.is_empty() {
            return Err(CodegenError::NoTerms { variable: v.name.clone() });
        }
    }
    for (i, r) in m.rules.iter().enumerate() {
        let ok_in = r
            .antecedent
            .atoms()
            .into_iter()
            .all(|(v, t)| m.inputs.get(v).is_some_and(|var| t < var.terms.len()));
        let ok_out = r
            .consequents
            .iter()
            .all(|&(v, t)| m.outputs.get(v).is_some_and(|var| t < var.terms.len()));
        if !ok_in || !ok_out {
            return Err(CodegenError::BadReference { rule: i + 1 });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;

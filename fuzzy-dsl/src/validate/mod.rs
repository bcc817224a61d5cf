//! Semantic checks of a parsed spec and its resolution into a [`Model`].
//!
//! [`check`] parses and validates a source, reporting every error it finds
//! (not just the first), each located at the offending token:
//!
//! - [`settings`]: unknown or repeated settings and values;
//! - [`mf_checks`]: MF functions (the registry of [`crate::shapes`]), argument counts, parameter order, heights,
//!   universes, lower MFs above their upper MF;
//! - [`coverage`]: input points where no term's upper MF is positive;
//! - [`rules`], [`tables`]: names in rules, table shapes, missing, duplicate and
//!   contradictory rules, unused terms (warnings), unconcluded outputs; what
//!   they share (resolved rules, name resolution) is in `resolved`.

pub mod coverage;
pub mod mf_checks;
pub mod names;
mod point_pool;
mod resolved;
pub mod rules;
pub mod settings;
pub mod tables;

use std::collections::HashMap;

use crate::core::{It2Set, Mf, Universe};
use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::model::{Model, Term, TypeReduction, Variable};
use crate::syntax::ast::{self, Item, Span, VarKind};
use crate::syntax::{LineIndex, parse};

/// A valid spec: its model and the warnings found on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Checked {
    /// The resolved controller.
    pub model: Model,
    /// Warnings (unused terms, …); no errors.
    pub warnings: Diagnostics,
}

/// Parses and validates `source` (named `source_name` in diagnostics).
///
/// Returns the model and its warnings, or every error (and warning) found.
///
/// ```
/// let bad = "controller c { input x [0, 1] { A = tri(0, 0, 1) } }";
/// let errors = fuzzy_dsl::validate::check("c.fzl", bad).unwrap_err();
/// assert!(errors.to_string().starts_with("c.fzl:1:50: error: expected `;`"));
/// ```
pub fn check(source_name: &str, source: &str) -> Result<Checked, Diagnostics> {
    let mut diags = Diagnostics::new(source_name, source);
    let ast = match parse(source) {
        Ok(ast) => ast,
        Err(e) => {
            diags.push(e);
            return Err(diags);
        }
    };
    let mut ctx = Ctx { index: LineIndex::new(source), diags: Vec::new() };
    let model = build(&mut ctx, &ast);
    diags.items = ctx.diags;
    diags.sort();
    if diags.has_errors() { Err(diags) } else { Ok(Checked { model, warnings: diags }) }
}

/// Collects diagnostics while the model is built.
pub(crate) struct Ctx<'s> {
    /// Span → location conversion.
    pub index: LineIndex<'s>,
    /// What was found so far.
    pub diags: Vec<Diagnostic>,
}

impl Ctx<'_> {
    /// Reports an error at `span`.
    pub fn error(&mut self, message: impl Into<String>, span: Span) {
        let d = self.index.error(message, span);
        self.diags.push(d);
    }

    /// Reports an error with a help line.
    pub fn error_help(&mut self, message: impl Into<String>, span: Span, help: impl Into<String>) {
        let d = self.index.error(message, span).with_help(help);
        self.diags.push(d);
    }

    /// Reports a warning with a help line.
    pub fn warning_help(
        &mut self,
        message: impl Into<String>,
        span: Span,
        help: impl Into<String>,
    ) {
        let d = self.index.warning(message, span).with_help(help);
        self.diags.push(d);
    }

    /// Reports a warning at `span`.
    pub fn warning(&mut self, message: impl Into<String>, span: Span) {
        let d = self.index.warning(message, span);
        self.diags.push(d);
    }

    /// `line:col` of a span, for "first defined at" messages.
    pub fn at(&self, span: Span) -> String {
        let l = self.index.location(span.start);
        format!("{}:{}", l.line, l.col)
    }
}

/// Formats a number for messages: at most 6 decimals, no trailing zeros;
/// in exponent form (the shortest that reads back) where decimals would
/// spell out hundreds of digits or round a non-zero value to 0.
pub(crate) fn num(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x != 0.0 && !(1e-6..1e15).contains(&x.abs()) {
        return format!("{x:e}");
    }
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".to_string() } else { s.to_string() }
}

fn build(ctx: &mut Ctx<'_>, c: &ast::Controller) -> Model {
    let settings = settings::resolve(ctx, &c.items);
    let mut inputs = Vec::new();
    let mut outputs = Vec::new();
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for item in &c.items {
        let Item::Variable(v) = item else { continue };
        if let Some(first) = seen.get(v.name.name.as_str()) {
            let at = ctx.at(*first);
            ctx.error(
                format!("variable `{}` is already declared at {at}", v.name.name),
                v.name.span,
            );
            continue;
        }
        seen.insert(&v.name.name, v.name.span);
        let (var, valid) = variable(ctx, v);
        match v.kind {
            VarKind::Input => {
                if valid {
                    coverage::check(ctx, v, &var, settings.coverage);
                }
                inputs.push(var);
            }
            VarKind::Output => outputs.push(var),
        }
    }
    let mut model =
        Model { name: c.name.name.clone(), settings, inputs, outputs, rules: Vec::new() };
    model.rules = rules::resolve(ctx, c, &model);
    defuzzifier(ctx, c, &model);
    model
}

/// A defuzzifier other than `centroid` needs a type-1 controller (every
/// term without a `lower` MF) and `type_reduction = centroid`: it works on
/// the aggregated output set, which only then is a type-1 set. (For an IT2
/// set, bisector and maxima have no standard interval meaning; centroid
/// type reduction is the IT2 centroid.)
fn defuzzifier(ctx: &mut Ctx<'_>, c: &ast::Controller, model: &Model) {
    let d = model.settings.defuzzifier;
    if d == crate::core::Defuzzifier::Centroid {
        return;
    }
    let span = c
        .items
        .iter()
        .find_map(|i| match i {
            Item::Setting(s) if s.name.name == "defuzzifier" => Some(s.name.span),
            _ => None,
        })
        .unwrap_or(c.name.span);
    let it2 = model
        .inputs
        .iter()
        .chain(&model.outputs)
        .flat_map(|v| v.terms.iter().map(move |t| (v, t)))
        .find(|(_, t)| !t.set.is_type1());
    if let Some((v, t)) = it2 {
        ctx.error_help(
            format!(
                "defuzzifier `{}` needs a type-1 controller, but term `{}` of `{}` has a `lower` MF",
                d.keyword(),
                t.name,
                v.name
            ),
            span,
            "IT2 controllers are defuzzified by type reduction: use `defuzzifier = centroid;`",
        );
    } else if model.settings.type_reduction != TypeReduction::Centroid {
        ctx.error_help(
            format!("defuzzifier `{}` needs `type_reduction = centroid;`", d.keyword()),
            span,
            "it works on the aggregated output set, which centre of sets does not build",
        );
    }
}

/// Resolves one variable declaration: universe, default, terms. The flag
/// tells whether its universe and all its terms are valid.
fn variable(ctx: &mut Ctx<'_>, v: &ast::VariableDecl) -> (Variable, bool) {
    let kind = if v.kind == VarKind::Input { "input" } else { "output" };
    let name = &v.name.name;
    let universe = universe(ctx, v);
    let default = match (v.kind, v.default) {
        (VarKind::Input, Some((kw, _))) => {
            ctx.error(format!("input `{name}` cannot have a `default`: only outputs do"), kw);
            None
        }
        (VarKind::Input, None) => None,
        (VarKind::Output, Some((_, d))) => {
            if let Some(u) = universe
                && !(d.value >= u.lo && d.value <= u.hi)
            {
                {
                    ctx.error(
                        format!(
                            "default {} of output `{name}` is outside its universe [{}, {}]",
                            num(d.value),
                            num(u.lo),
                            num(u.hi)
                        ),
                        d.span,
                    );
                }
            }
            Some(d.value)
        }
        (VarKind::Output, None) => Some(universe.map_or(0.0, Universe::midpoint)),
    };
    let mut terms: Vec<Term> = Vec::new();
    let mut valid = universe.is_some() && !v.terms.is_empty();
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for t in &v.terms {
        if let Some(first) = seen.get(t.name.name.as_str()) {
            let at = ctx.at(*first);
            ctx.error(
                format!("term `{}` of {kind} `{name}` is already defined at {at}", t.name.name),
                t.name.span,
            );
            continue;
        }
        seen.insert(&t.name.name, t.name.span);
        let set = mf_checks::term_set(ctx, t, name, universe).unwrap_or_else(|| {
            valid = false;
            It2Set::type1(Mf::Tri { a: 0.0, b: 0.5, c: 1.0, h: 1.0 })
        });
        terms.push(Term {
            name: t.name.name.clone(),
            set,
            source: t.source.clone(),
            location: ctx.index.location(t.name.span.start),
        });
    }
    if v.terms.is_empty() {
        ctx.error(format!("{kind} `{name}` has no terms"), v.name.span);
    }
    let var = Variable {
        name: name.clone(),
        universe: universe.unwrap_or(Universe::new(0.0, 1.0)),
        unit: v.unit.as_ref().map(|u| u.name.clone()),
        terms,
        default,
        location: ctx.index.location(v.name.span.start),
    };
    (var, valid)
}

/// The universe, or `None` (reported) when it is not a finite `lo < hi`.
fn universe(ctx: &mut Ctx<'_>, v: &ast::VariableDecl) -> Option<Universe> {
    let mut ok = true;
    for end in [v.lo, v.hi] {
        if !end.value.is_finite() {
            ctx.error(
                format!("universe bound of `{}` is not a finite number", v.name.name),
                end.span,
            );
            ok = false;
        }
    }
    if ok && v.lo.value >= v.hi.value {
        ctx.error_help(
            format!(
                "empty universe of `{}`: lower bound {} is not below upper bound {}",
                v.name.name,
                num(v.lo.value),
                num(v.hi.value)
            ),
            v.universe_span,
            "write the universe as `[lo, hi]` with lo < hi",
        );
        ok = false;
    }
    ok.then(|| Universe::new(v.lo.value, v.hi.value))
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn number_formatting() {
        assert_eq!(num(2.5), "2.5");
        assert_eq!(num(3.0), "3");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(0.000001), "0.000001");
        // Decimals would round these to 0 or print 301 digits.
        assert_eq!(num(-0.0000001), "-1e-7");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(123456789012345.0), "123456789012345");
        assert_eq!(num(1.5e15), "1.5e15");
        assert_eq!(num(1.0 / 3.0), "0.333333");
        assert_eq!(num(f64::INFINITY), "inf");
    }
}

//! What rule lists ([`super::rules`]) and rule tables ([`super::tables`])
//! share: resolved rules and their accumulator, name resolution of
//! variables and terms with did-you-mean, and the list form of a rule.

use std::collections::HashSet;

use super::{Ctx, names};
use crate::model::{Antecedent, Model, Rule, Variable};
use crate::syntax::ast::{Ident, Span};

/// A resolved rule and where it is written.
pub(crate) struct Built {
    /// The rule.
    pub rule: Rule,
    /// Its cell or its `if`.
    pub span: Span,
}

/// What the rule checks accumulate.
pub(crate) struct Acc {
    /// Resolved rules, in order.
    pub built: Vec<Built>,
    /// Rules written (resolved or not; `-` cells excluded).
    pub written: usize,
    /// Output names that some rule mentions.
    pub mentioned: HashSet<String>,
}

/// Index of the input named `id`, reporting it if unknown.
pub(crate) fn input(ctx: &mut Ctx<'_>, model: &Model, id: &Ident) -> Option<usize> {
    variable(ctx, &model.inputs, &model.outputs, id, "input", "output")
}

/// Index of the output named `id`, reporting it if unknown.
pub(crate) fn output(ctx: &mut Ctx<'_>, model: &Model, id: &Ident) -> Option<usize> {
    variable(ctx, &model.outputs, &model.inputs, id, "output", "input")
}

fn variable(
    ctx: &mut Ctx<'_>,
    vars: &[Variable],
    others: &[Variable],
    id: &Ident,
    kind: &str,
    other: &str,
) -> Option<usize> {
    if let Some(i) = vars.iter().position(|v| v.name == id.name) {
        return Some(i);
    }
    let candidates: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    let help = names::help(&id.name, &candidates, &format!("{kind}s"));
    let message = if others.iter().any(|v| v.name == id.name) {
        format!("`{}` is an {other}, not an {kind}", id.name)
    } else {
        format!("unknown {kind} `{}`", id.name)
    };
    ctx.error_help(message, id.span, help);
    None
}

/// Index of term `id` of `var` (an `kind`), reporting it if unknown.
pub(crate) fn term(ctx: &mut Ctx<'_>, var: &Variable, kind: &str, id: &Ident) -> Option<usize> {
    if let Some(i) = var.terms.iter().position(|t| t.name == id.name) {
        return Some(i);
    }
    let candidates: Vec<&str> = var.terms.iter().map(|t| t.name.as_str()).collect();
    let help = names::help(&id.name, &candidates, &format!("terms of `{}`", var.name));
    ctx.error_help(format!("unknown term `{}` of {kind} `{}`", id.name, var.name), id.span, help);
    None
}

/// `if a is X and (b is very Y or c is not Z) then u is Z, v is W[ weight w]`.
pub(crate) fn text(model: &Model, ante: &Antecedent, cons: &[(usize, usize)], w: f64) -> String {
    let part = |vars: &[Variable], &(v, t): &(usize, usize)| {
        let var = &vars[v];
        format!("{} is {}", var.name, var.terms[t].name)
    };
    let c: Vec<String> = cons.iter().map(|p| part(&model.outputs, p)).collect();
    let mut s = format!("if {} then {}", ante.text(&model.inputs), c.join(", "));
    if w != 1.0 {
        s.push_str(&format!(" weight {w}"));
    }
    s
}

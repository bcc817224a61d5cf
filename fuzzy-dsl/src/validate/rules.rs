//! Rules: name resolution, rule lists, duplicate and contradictory rules,
//! unused terms, outputs that no rule concludes. Rule tables are in
//! [`super::tables`].

use std::collections::{HashMap, HashSet};

use super::resolved::{Acc, Built, input, output, term, text};
use super::{Ctx, names, num, tables};
use crate::core::Hedge;
use crate::diagnostic::Severity;
use crate::model::{Antecedent, Model, Rule};
use crate::syntax::ast::{Condition, Controller, Item, ListRule, Span};

/// Resolves the rules of a controller and runs the rule-level checks.
pub(crate) fn resolve(ctx: &mut Ctx<'_>, c: &Controller, model: &Model) -> Vec<Rule> {
    let mut acc = Acc { built: Vec::new(), written: 0, mentioned: HashSet::new() };
    for item in &c.items {
        match item {
            Item::List(list) => {
                for r in &list.rules {
                    acc.written += 1;
                    acc.mentioned.extend(r.consequents.iter().map(|c| c.var.name.clone()));
                    if let Some(b) = list_rule(ctx, model, r) {
                        acc.built.push(b);
                    }
                }
            }
            Item::Table(t) => tables::resolve(ctx, model, t, &mut acc),
            _ => {}
        }
    }
    duplicates(ctx, &acc.built);
    if acc.written == 0 {
        ctx.error_help(
            format!("controller `{}` has no rules", c.name.name),
            c.name.span,
            "add a `rules { if … then …; }` list or a rule table",
        );
    }
    for (o, out) in model.outputs.iter().enumerate() {
        let concluded = acc.built.iter().any(|b| b.rule.consequents.iter().any(|&(k, _)| k == o));
        if !concluded && !acc.mentioned.contains(&out.name) && acc.written > 0 {
            let span = find_decl(c, &out.name);
            ctx.error(format!("output `{}` is not concluded by any rule", out.name), span);
        }
    }
    // Unused terms are only worth a warning in an otherwise valid spec.
    if !ctx.diags.iter().any(|d| d.severity == Severity::Error) {
        unused(ctx, c, model, &acc.built);
    }
    acc.built.into_iter().map(|b| b.rule).collect()
}

fn find_decl(c: &Controller, name: &str) -> Span {
    c.items
        .iter()
        .find_map(|i| match i {
            Item::Variable(v) if v.name.name == name => Some(v.name.span),
            _ => None,
        })
        .unwrap_or(c.name.span)
}

fn list_rule(ctx: &mut Ctx<'_>, model: &Model, r: &ListRule) -> Option<Built> {
    let mut ok = true;
    let mut cons = Vec::new();
    let mut seen: HashMap<&str, Span> = HashMap::new();
    // A variable twice is a mistake in a plain conjunction (`x is A and x is
    // B`), but meaningful with `or` or hedges (`x is A or x is B`).
    let plain = plain_conjunction(&r.condition);
    let clauses = r.condition.clauses();
    let antecedent = condition(ctx, model, &r.condition, &mut ok);
    for c in clauses.iter().copied().filter(|_| plain).chain(r.consequents.iter()) {
        if let Some(first) = seen.get(c.var.name.as_str()) {
            let at = ctx.at(*first);
            ctx.error(
                format!("`{}` appears twice in this rule (first at {at})", c.var.name),
                c.var.span,
            );
            ok = false;
            continue;
        }
        seen.insert(&c.var.name, c.var.span);
    }
    for c in &r.consequents {
        let Some(v) = output(ctx, model, &c.var) else {
            ok = false;
            continue;
        };
        match term(ctx, &model.outputs[v], "output", &c.term) {
            Some(t) => cons.push((v, t)),
            None => ok = false,
        }
    }
    let weight = match r.weight {
        None => 1.0,
        Some(w) if w.value > 0.0 && w.value <= 1.0 => w.value,
        Some(w) => {
            ctx.error(format!("rule weight {} is not in (0, 1]", num(w.value)), w.span);
            return None;
        }
    };
    let antecedent = antecedent?;
    if !ok {
        return None;
    }
    let text = text(model, &antecedent, &cons, weight);
    let location = ctx.index.location(r.span.start);
    Some(Built {
        rule: Rule { antecedent, consequents: cons, weight, text, location },
        span: r.span,
    })
}

fn plain_conjunction(c: &Condition) -> bool {
    match c {
        Condition::Is(clause) => clause.hedges.is_empty(),
        Condition::And(a, b) => plain_conjunction(a) && plain_conjunction(b),
        Condition::Or(..) => false,
    }
}

/// Resolves a condition: names of inputs, terms and hedges (all reported;
/// `ok` is cleared on any error).
fn condition(ctx: &mut Ctx<'_>, model: &Model, c: &Condition, ok: &mut bool) -> Option<Antecedent> {
    match c {
        Condition::Is(clause) => {
            let mut hedges = Vec::with_capacity(clause.hedges.len());
            for h in &clause.hedges {
                match Hedge::ALL.into_iter().find(|k| k.keyword() == h.name) {
                    Some(k) => hedges.push(k),
                    None => {
                        let candidates = Hedge::ALL.map(Hedge::keyword);
                        let help = names::help(&h.name, &candidates, "hedges");
                        ctx.error_help(format!("unknown hedge `{}`", h.name), h.span, help);
                        *ok = false;
                    }
                }
            }
            let v = input(ctx, model, &clause.var);
            let t = v.and_then(|v| term(ctx, &model.inputs[v], "input", &clause.term));
            match (v, t) {
                (Some(input), Some(term)) => Some(Antecedent::Is { input, term, hedges }),
                _ => {
                    *ok = false;
                    None
                }
            }
        }
        Condition::And(a, b) | Condition::Or(a, b) => {
            let a = condition(ctx, model, a, ok);
            let b = condition(ctx, model, b, ok);
            let (a, b) = (Box::new(a?), Box::new(b?));
            Some(match c {
                Condition::And(..) => Antecedent::And(a, b),
                Condition::Or(..) | Condition::Is(_) => Antecedent::Or(a, b),
            })
        }
    }
}

/// Same conditions and same conclusions: duplicate; same conditions and a
/// different term for some output: contradiction.
fn duplicates(ctx: &mut Ctx<'_>, built: &[Built]) {
    let mut by_key: HashMap<Key, Vec<usize>> = HashMap::new();
    for (j, b) in built.iter().enumerate() {
        let key = Key::of(&b.rule.antecedent);
        let earlier = by_key.entry(key).or_default();
        let mut cons = b.rule.consequents.clone();
        cons.sort_unstable();
        for &i in earlier.iter() {
            let other = &built[i];
            let mut ocons = other.rule.consequents.clone();
            ocons.sort_unstable();
            let at = ctx.at(other.span);
            if ocons == cons {
                ctx.error_help(
                    format!("duplicate rule: the rule at {at} says the same"),
                    b.span,
                    format!("`{}`", b.rule.text),
                );
                break;
            }
            let clash = cons.iter().find_map(|&(o, t)| {
                ocons.iter().find(|&&(o2, t2)| o2 == o && t2 != t).map(|&(_, t2)| (o, t, t2))
            });
            if let Some((o, _, _)) = clash {
                let this = concl(&b.rule, o);
                let that = concl(&other.rule, o);
                ctx.error_help(
                    format!("contradictory rule: the rule at {at} has the same conditions but concludes `{that}`"),
                    b.span,
                    format!("this rule concludes `{this}`: `{}`", b.rule.text),
                );
                break;
            }
        }
        earlier.push(j);
    }
}

/// When two conditions are the same: plain conjunctions in any order,
/// others as written.
#[derive(PartialEq, Eq, Hash)]
enum Key {
    Conjunction(Vec<(usize, usize)>),
    Written(Antecedent),
}

impl Key {
    fn of(a: &Antecedent) -> Key {
        if a.is_plain_conjunction() {
            let mut atoms = a.atoms();
            atoms.sort_unstable();
            Key::Conjunction(atoms)
        } else {
            Key::Written(a.clone())
        }
    }
}

/// The `out is T` part of a rule's text for output `o`.
fn concl(rule: &Rule, o: usize) -> String {
    let pos = rule.consequents.iter().position(|&(k, _)| k == o).unwrap_or(0);
    let then = rule.text.split(" then ").nth(1).unwrap_or("");
    let then = then.split(" weight ").next().unwrap_or("");
    then.split(", ").nth(pos).unwrap_or("").to_string()
}

/// Warns about terms that no rule uses.
fn unused(ctx: &mut Ctx<'_>, c: &Controller, model: &Model, built: &[Built]) {
    let used_in: HashSet<(usize, usize)> =
        built.iter().flat_map(|b| b.rule.antecedent.atoms()).collect();
    let used_out: HashSet<(usize, usize)> =
        built.iter().flat_map(|b| b.rule.consequents.iter().copied()).collect();
    for (vars, used, kind) in
        [(&model.inputs, &used_in, "input"), (&model.outputs, &used_out, "output")]
    {
        for (v, var) in vars.iter().enumerate() {
            for (t, term) in var.terms.iter().enumerate() {
                if !used.contains(&(v, t)) {
                    let span = term_span(c, &var.name, &term.name);
                    ctx.warning(
                        format!(
                            "term `{}` of {kind} `{}` is not used by any rule",
                            term.name, var.name
                        ),
                        span,
                    );
                }
            }
        }
    }
}

fn term_span(c: &Controller, var: &str, term: &str) -> Span {
    c.items
        .iter()
        .find_map(|i| match i {
            Item::Variable(v) if v.name.name == var => {
                v.terms.iter().find(|t| t.name.name == term).map(|t| t.name.span)
            }
            _ => None,
        })
        .unwrap_or(c.name.span)
}

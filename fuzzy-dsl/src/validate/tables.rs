//! Rule tables: the header, the rows, the cells, and the rules they make.

use std::collections::HashMap;

use super::Ctx;
use super::resolved::{Acc, Built, input, output, term, text};
use crate::model::{Antecedent, Model, Rule};
use crate::syntax::ast::{Ident, Span, Table};

/// Resolves a rule table into rules (row-major), reporting shape problems.
pub(crate) fn resolve(ctx: &mut Ctx<'_>, model: &Model, t: &Table, acc: &mut Acc) {
    acc.mentioned.extend(t.outputs.iter().map(|o| o.name.clone()));
    let outs: Vec<Option<usize>> = t.outputs.iter().map(|o| output(ctx, model, o)).collect();
    let mut seen_out: HashMap<&str, Span> = HashMap::new();
    for o in &t.outputs {
        if let Some(first) = seen_out.insert(&o.name, o.span) {
            let at = ctx.at(first);
            ctx.error(format!("output `{}` is listed twice (first at {at})", o.name), o.span);
        }
    }
    if t.inputs.len() != 2 {
        ctx.error_help(
            format!("a rule table needs exactly two inputs, found {}", t.inputs.len()),
            t.inputs_span,
            "rows are the terms of the first input, columns those of the second; \
             use a `rules { if … }` list for other shapes",
        );
        acc.written += t.rows.iter().map(|r| r.cells.len()).sum::<usize>();
        return;
    }
    let (Some(ri), Some(ci)) = (input(ctx, model, &t.inputs[0]), input(ctx, model, &t.inputs[1]))
    else {
        acc.written += t.rows.iter().map(|r| r.cells.len()).sum::<usize>();
        return;
    };
    if ri == ci {
        ctx.error(
            format!("input `{}` is both the rows and the columns", t.inputs[1].name),
            t.inputs[1].span,
        );
        return;
    }
    let (rows_var, cols_var) = (&model.inputs[ri], &model.inputs[ci]);
    if t.header.is_empty() {
        let msg = format!(
            "empty rule table: expected a header line with the terms of `{}`",
            cols_var.name
        );
        ctx.error(msg, t.close);
        acc.written += 1;
        return;
    }
    // Columns: `Some(term)` for a valid, first-seen header.
    let cols = headers(ctx, &t.header, cols_var, "column");
    for (k, term) in cols_var.terms.iter().enumerate() {
        if !cols.contains(&Some(k)) && t.header.iter().all(|h| h.name != term.name) {
            let span = Span::new(t.header[0].span.start, t.header[t.header.len() - 1].span.end);
            ctx.error(
                format!("missing column for term `{}` of input `{}`", term.name, cols_var.name),
                span,
            );
        }
    }
    let labels: Vec<Ident> = t.rows.iter().map(|r| r.label.clone()).collect();
    let rows = headers(ctx, &labels, rows_var, "row");
    for (k, term) in rows_var.terms.iter().enumerate() {
        if !rows.contains(&Some(k)) && labels.iter().all(|l| l.name != term.name) {
            ctx.error(
                format!("missing row for term `{}` of input `{}`", term.name, rows_var.name),
                t.keyword,
            );
        }
    }
    let names: Vec<&str> = t.outputs.iter().map(|o| o.name.as_str()).collect();
    for (r, row) in t.rows.iter().zip(&rows) {
        if r.cells.len() != t.header.len() {
            let (span, what) = if r.cells.len() < t.header.len() {
                let end = r.cells.last().map_or(r.label.span.end, |c| c.span.end);
                (Span::new(end, end + 1), "too few")
            } else {
                (r.cells[t.header.len()].span, "too many")
            };
            ctx.error(
                format!(
                    "row `{}` has {what} cells: {} for {} columns",
                    r.label.name,
                    r.cells.len(),
                    t.header.len()
                ),
                span,
            );
        }
        for (cell, col) in r.cells.iter().zip(&cols) {
            if cell.name == "-" {
                continue;
            }
            acc.written += 1;
            let parts = split(cell);
            if parts.len() != t.outputs.len() {
                ctx.error_help(
                    format!(
                        "cell `{}` has {} part{} but the table has {} output{}",
                        cell.name,
                        parts.len(),
                        if parts.len() == 1 { "" } else { "s" },
                        t.outputs.len(),
                        if t.outputs.len() == 1 { "" } else { "s" }
                    ),
                    cell.span,
                    format!("write one term (or `-`) per output: {}", names.join("/")),
                );
                continue;
            }
            let mut cons = Vec::new();
            let mut ok = true;
            for (part, out) in parts.iter().zip(&outs) {
                if part.name == "-" {
                    continue;
                }
                let Some(o) = *out else {
                    ok = false;
                    continue;
                };
                if !is_ident(&part.name) {
                    ctx.error(
                        format!("invalid cell part `{}`: expected a term or `-`", part.name),
                        part.span,
                    );
                    ok = false;
                    continue;
                }
                match term(ctx, &model.outputs[o], "output", part) {
                    Some(k) => cons.push((o, k)),
                    None => ok = false,
                }
            }
            let (Some(rt), Some(ct), true) = (*row, *col, ok) else {
                continue;
            };
            if cons.is_empty() {
                continue;
            }
            // A table cell means `row and column`.
            let antecedent =
                Antecedent::And(Box::new(Antecedent::is(ri, rt)), Box::new(Antecedent::is(ci, ct)));
            let text = text(model, &antecedent, &cons, 1.0);
            let location = ctx.index.location(cell.span.start);
            let rule = Rule { antecedent, consequents: cons, weight: 1.0, text, location };
            acc.built.push(Built { rule, span: cell.span });
        }
    }
}

/// Resolves header words (column headers or row labels) to terms of `var`:
/// `None` for unknown or repeated ones (reported).
fn headers(
    ctx: &mut Ctx<'_>,
    words: &[Ident],
    var: &crate::model::Variable,
    what: &str,
) -> Vec<Option<usize>> {
    let mut seen: HashMap<&str, Span> = HashMap::new();
    let mut out = Vec::new();
    for w in words {
        if let Some(first) = seen.get(w.name.as_str()) {
            let at = ctx.at(*first);
            ctx.error(format!("duplicate {what} `{}` (first at {at})", w.name), w.span);
            out.push(None);
            continue;
        }
        seen.insert(&w.name, w.span);
        if !is_ident(&w.name) {
            ctx.error(
                format!("invalid {what} header `{}`: expected a term of `{}`", w.name, var.name),
                w.span,
            );
            out.push(None);
            continue;
        }
        out.push(term(ctx, var, "input", w));
    }
    out
}

/// The `/`-separated parts of a cell, with their spans.
fn split(cell: &Ident) -> Vec<Ident> {
    let mut start = 0;
    let mut parts = Vec::new();
    for piece in cell.name.split('/') {
        let s = cell.span.start + start;
        parts.push(Ident { name: piece.to_string(), span: Span::new(s, s + piece.len()) });
        start += piece.len() + 1;
    }
    parts
}

fn is_ident(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

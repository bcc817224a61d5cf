//! Rule tables as the paper prints them (Hachani & Nechadi, Tables 1-2): the
//! first input's terms down, the second's across, each cell the consequents
//! `v_r/v_l`. Rules are grouped by the inputs they test: a group over exactly
//! two inputs is printed as a table whether it was written as a table or as a
//! list; any other group, and a group with `or` or hedges, is printed as a
//! list.

use std::collections::BTreeMap;
use std::fmt::Write;

use crate::model::{Model, Rule};

/// Output style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Aligned plain text.
    Text,
    /// GitHub-flavoured Markdown tables.
    Markdown,
}

/// Every rule group of `model`, each as a table or a list, separated by
/// blank lines.
///
/// ```
/// use fuzzy_dsl::{Spec, view::table::{render, Style}};
/// let spec = Spec::from_source("t.fzl", "controller t {
///     input a [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
///     input b [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
///     output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
///     rules { if a is S and b is S then y is L; if b is B and a is B then y is H; } }").unwrap();
/// assert_eq!(render(spec.model(), Style::Text), "\
/// t: rules (a, b) -> (y)
/// a \\ b  S  B
/// S      L  -
/// B      -  H
/// ");
/// ```
pub fn render(model: &Model, style: Style) -> String {
    let mut groups: Vec<(Vec<usize>, Vec<&Rule>)> = Vec::new();
    for r in &model.rules {
        let mut key: Vec<usize> = r.antecedent.atoms().iter().map(|&(i, _)| i).collect();
        key.sort_unstable();
        key.dedup();
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, rules)) => rules.push(r),
            None => groups.push((key, vec![r])),
        }
    }
    let mut out = String::new();
    for (k, (inputs, rules)) in groups.iter().enumerate() {
        if k > 0 {
            out.push('\n');
        }
        // A grid cell is a conjunction of one clause per input: rules with
        // `or`, hedges or an input tested twice are printed as a list.
        let grid_cells = rules.iter().all(|r| {
            r.antecedent.is_plain_conjunction() && r.antecedent.atoms().len() == inputs.len()
        });
        if inputs.len() == 2 && grid_cells {
            // The first rule's order decides rows and columns.
            let first = rules[0].antecedent.atoms()[0].0;
            let (row, col) =
                if first == inputs[0] { (inputs[0], inputs[1]) } else { (inputs[1], inputs[0]) };
            two_input_table(&mut out, model, row, col, rules, style);
        } else {
            list(&mut out, model, rules, style);
        }
    }
    out
}

fn two_input_table(
    out: &mut String,
    model: &Model,
    row: usize,
    col: usize,
    rules: &[&Rule],
    style: Style,
) {
    let mut outputs: Vec<usize> =
        rules.iter().flat_map(|r| r.consequents.iter().map(|c| c.0)).collect();
    outputs.sort_unstable();
    outputs.dedup();
    let (rv, cv) = (&model.inputs[row], &model.inputs[col]);
    // (row term, column term) → the cells' texts, in rule order.
    let mut cells: BTreeMap<(usize, usize), Vec<String>> = BTreeMap::new();
    for r in rules {
        let atoms = r.antecedent.atoms();
        let term_of = |v: usize| atoms.iter().find(|a| a.0 == v).map(|a| a.1);
        let (Some(rt), Some(ct)) = (term_of(row), term_of(col)) else { continue };
        let mut text = outputs
            .iter()
            .map(|&o| {
                r.consequents
                    .iter()
                    .find(|c| c.0 == o)
                    .map_or("-", |c| model.outputs[o].terms[c.1].name.as_str())
            })
            .collect::<Vec<_>>()
            .join("/");
        if r.weight != 1.0 {
            let _ = write!(text, " ({})", r.weight);
        }
        cells.entry((rt, ct)).or_default().push(text);
    }
    let names: Vec<&str> = outputs.iter().map(|&o| model.outputs[o].name.as_str()).collect();
    let title =
        format!("{}: rules ({}, {}) -> ({})", model.name, rv.name, cv.name, names.join(", "));
    let corner = format!("{} \\ {}", rv.name, cv.name);
    let mut grid: Vec<Vec<String>> = Vec::new();
    grid.push(std::iter::once(corner).chain(cv.terms.iter().map(|t| t.name.clone())).collect());
    for (i, t) in rv.terms.iter().enumerate() {
        let mut line = vec![t.name.clone()];
        for j in 0..cv.terms.len() {
            line.push(cells.get(&(i, j)).map_or_else(|| "-".to_string(), |c| c.join(", ")));
        }
        grid.push(line);
    }
    match style {
        Style::Text => {
            let _ = writeln!(out, "{title}");
            let widths: Vec<usize> = (0..grid[0].len())
                .map(|c| grid.iter().map(|l| l[c].chars().count()).max().unwrap_or(0))
                .collect();
            for line in &grid {
                let padded: Vec<String> =
                    line.iter().zip(&widths).map(|(s, w)| format!("{s:<w$}")).collect();
                let _ = writeln!(out, "{}", padded.join("  ").trim_end());
            }
        }
        Style::Markdown => {
            let _ = writeln!(out, "**{title}**\n");
            let esc = |s: &str| s.replace('|', "\\|");
            let _ = writeln!(
                out,
                "| {} |",
                grid[0].iter().map(|s| esc(s)).collect::<Vec<_>>().join(" | ")
            );
            let _ = writeln!(out, "|{}", "---|".repeat(grid[0].len()));
            for line in &grid[1..] {
                let mut cells = vec![format!("**{}**", esc(&line[0]))];
                cells.extend(line[1..].iter().map(|s| esc(s)));
                let _ = writeln!(out, "| {} |", cells.join(" | "));
            }
        }
    }
}

fn list(out: &mut String, model: &Model, rules: &[&Rule], style: Style) {
    let _ = writeln!(out, "{}: rules", model.name);
    // A rule's text already ends with its weight, if any.
    for r in rules {
        match style {
            Style::Text => {
                let _ = writeln!(out, "  {}", r.text);
            }
            Style::Markdown => {
                let _ = writeln!(out, "- `{}`", r.text);
            }
        }
    }
}

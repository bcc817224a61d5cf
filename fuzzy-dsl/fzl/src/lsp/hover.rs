//! Hovers: a term (its shapes in words, upper and lower MF, FOU, universe,
//! uses), a variable (universe, unit, terms), a setting (meaning, allowed
//! values), a shape, and a rule-table cell (its rule as `if … then …`).

use fuzzy_dsl::Model;
use fuzzy_dsl::model::Variable;
use fuzzy_dsl::shapes::ShapeKind;
use fuzzy_dsl::syntax::ast::{self, MfCall, Span, VarKind};
use fuzzy_dsl::validate::settings::SettingKey;

use super::document::Document;
use super::index::{Hit, Index, Occurrence, Target};
use super::language::{setting_allowed, setting_meaning, shape_signature, shape_words};

/// Sample points for the FOU figures of a term hover.
const FOU_SAMPLES: usize = 401;

/// The hover text (Markdown) at byte `offset` and the span it is about.
pub fn hover(doc: &Document, offset: usize) -> Option<(String, Span)> {
    let ix = doc.index.as_ref()?;
    match ix.at(offset)? {
        Hit::Name(o) => {
            let about = match &o.target {
                Target::Var(v) => variable(ix, doc.model.as_ref(), v, &doc.text)?,
                Target::Term { var, term: t } => term(ix, doc.model.as_ref(), var, t, &doc.text)?,
            };
            // A cell part: the cell's rule first.
            let text = match ix.cell_at(offset).and_then(|c| c.rule.as_ref()) {
                Some(rule) => format!("**rule** `{rule}`\n\n---\n\n{about}"),
                None => about,
            };
            Some((text, o.span))
        }
        Hit::Cell(c) => {
            let text = match &c.rule {
                Some(rule) => format!("**rule** `{rule}`"),
                None if doc.text.get(c.span.start..c.span.end) == Some("-") => {
                    "a `-` cell: no rule".to_string()
                }
                None => {
                    "no rule: the cell does not match the table's header or outputs".to_string()
                }
            };
            Some((text, c.span))
        }
        Hit::Setting(s, key) => Some((setting(key?), s.name.span)),
        Hit::Shape(k) => {
            let span = ix.shapes.iter().find(|(s, _)| s.start <= offset && offset <= s.end)?.0;
            Some((format!("`{}`\n\n{}", shape_signature(k), shape_words(k)), span))
        }
    }
}

fn setting(key: SettingKey) -> String {
    format!(
        "**setting** `{}`\n\n{}\n\nallowed values: {}",
        key.keyword(),
        setting_meaning(key),
        setting_allowed(key)
    )
}

fn kind_word(kind: VarKind) -> &'static str {
    match kind {
        VarKind::Input => "input",
        VarKind::Output => "output",
    }
}

/// `[-pi, pi] rad`, as written.
fn universe(v: &ast::VariableDecl, text: &str) -> String {
    let unit = v.unit.as_ref().map_or(String::new(), |u| format!(" {}", u.name));
    let written = text.get(v.universe_span.start..v.universe_span.end).unwrap_or("[…]");
    format!("{written}{unit}")
}

fn variable(ix: &Index, model: Option<&Model>, name: &str, text: &str) -> Option<String> {
    let v = ix.variable(name)?;
    let mut s = format!("**{} `{name}`** {}", kind_word(v.kind), universe(v, text));
    if let Some((_, d)) = v.default {
        s.push_str(&format!(", default {}", d.value));
    }
    s.push_str("\n\nterms:\n");
    for t in &v.terms {
        s.push_str(&format!("- `{}` = `{}`\n", t.name.name, t.source));
    }
    if model.is_none() {
        s.push_str("\n(the spec has errors: figures from the text as written)\n");
    }
    let uses = uses(ix, &Target::Var(name.to_string()), text);
    s.push_str(&uses);
    Some(s)
}

fn term(ix: &Index, model: Option<&Model>, var: &str, name: &str, text: &str) -> Option<String> {
    let v = ix.variable(var)?;
    let t = ix.term(var, name)?;
    let mut s = format!(
        "**term `{name}`** of {} `{var}`, universe {}\n\n",
        kind_word(v.kind),
        universe(v, text)
    );
    match &t.lower {
        Some((_, lower)) => {
            s.push_str(&format!("upper MF: {}\n\nlower MF: {}\n", call(&t.upper), call(lower)));
        }
        None => match ShapeKind::from_keyword(&t.upper.func.name).map(|k| k.spec().form) {
            Some(fuzzy_dsl::shapes::Form::Constructor) => {
                s.push_str(&format!("IT2 set: {}\n", call(&t.upper)));
            }
            _ => s.push_str(&format!("type-1 (upper = lower): {}\n", call(&t.upper))),
        },
    }
    if let Some(fou) = model.and_then(|m| find(m, var)).and_then(|v| fou(v, name)) {
        s.push_str(&format!("\n{fou}\n"));
    }
    s.push_str(&uses(ix, &Target::Term { var: var.to_string(), term: name.to_string() }, text));
    Some(s)
}

/// `tri(a = 0, b = 0.5, c = 1) height 0.8`: a triangle: …
fn call(c: &MfCall) -> String {
    let Some(kind) = ShapeKind::from_keyword(&c.func.name) else {
        return format!("`{}(…)` (unknown shape)", c.func.name);
    };
    let params = kind.spec().params;
    let args: Vec<String> = c
        .args
        .iter()
        .enumerate()
        .map(|(i, a)| match params.get(i) {
            Some(p) => format!("{p} = {}", a.value),
            None => format!("{}", a.value),
        })
        .chain(c.points.iter().map(|p| format!("({}, {})", p.x.value, p.y.value)))
        .collect();
    let height = c.height.map_or(String::new(), |(_, h)| format!(" height {}", h.value));
    format!("`{}({}){height}`: {}", c.func.name, args.join(", "), shape_words(kind))
}

fn find<'m>(m: &'m Model, var: &str) -> Option<&'m Variable> {
    m.inputs.iter().chain(&m.outputs).find(|v| v.name == var)
}

/// The footprint of uncertainty sampled on the universe: its area, the
/// upper MF's area, and its widest point.
fn fou(v: &Variable, term: &str) -> Option<String> {
    let t = v.terms.iter().find(|t| t.name == term)?;
    let (lo, hi) = (v.universe.lo, v.universe.hi);
    let dx = (hi - lo) / (FOU_SAMPLES - 1) as f64;
    let (mut area, mut upper, mut widest, mut at) = (0.0, 0.0, 0.0, lo);
    for k in 0..FOU_SAMPLES {
        let x = lo + dx * k as f64;
        let mu = t.set.eval(x);
        let w = if k == 0 || k == FOU_SAMPLES - 1 { 0.5 } else { 1.0 };
        area += w * (mu.hi - mu.lo) * dx;
        upper += w * mu.hi * dx;
        if mu.hi - mu.lo > widest {
            widest = mu.hi - mu.lo;
            at = x;
        }
    }
    Some(format!(
        "FOU: area {} of the upper MF's {} ({} %), widest {} at x = {} (sampled at {FOU_SAMPLES} points)",
        short(area),
        short(upper),
        short(if upper > 0.0 { (1000.0 * area / upper).round() / 10.0 } else { 0.0 }),
        short(widest),
        short(at)
    ))
}

fn short(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".to_string() } else { s.to_string() }
}

/// "used in N places:" and one line per use (line, and the rule).
fn uses(ix: &Index, target: &Target, text: &str) -> String {
    let lines = super::position::Lines::new(text);
    let used: Vec<&Occurrence> = ix.references(target).filter(|o| !o.is_def).collect();
    if used.is_empty() {
        return "\nnot used in any rule\n".to_string();
    }
    let mut s = format!("\nused {} time{}:\n", used.len(), if used.len() == 1 { "" } else { "s" });
    for o in used {
        let p = lines.position(o.span.start);
        let rule = o.rule.as_deref().unwrap_or("");
        s.push_str(&format!("- {}:{} `{rule}`\n", p.line + 1, p.character + 1));
    }
    s
}

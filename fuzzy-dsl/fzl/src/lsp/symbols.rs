//! Document symbols: the controller, its settings, inputs and outputs with
//! their terms, and its rule blocks.

use fuzzy_dsl::syntax::ast::{Item, Span, VarKind};
use lsp_types::{DocumentSymbol, SymbolKind};

use super::index::Index;
use super::position::Lines;

/// The outline of a parsed document.
pub fn symbols(ix: &Index, lines: &Lines<'_>, text: &str) -> Vec<DocumentSymbol> {
    let c = &ix.ast;
    let mut children = Vec::new();
    for item in &c.items {
        match item {
            Item::Setting(s) => {
                let end = match &s.value {
                    fuzzy_dsl::syntax::ast::SettingValue::Ident(i) => i.span.end,
                    fuzzy_dsl::syntax::ast::SettingValue::Number(n) => n.span.end,
                };
                let range = Span::new(s.name.span.start, end);
                let value = text
                    .get(s.name.span.end..end)
                    .map(|v| v.trim_start_matches([' ', '=']).to_string());
                children.push(symbol(
                    lines,
                    &s.name.name,
                    value,
                    SymbolKind::PROPERTY,
                    range,
                    s.name.span,
                    Vec::new(),
                ));
            }
            Item::Variable(v) => {
                let terms: Vec<DocumentSymbol> = v
                    .terms
                    .iter()
                    .map(|t| {
                        let end = t
                            .lower
                            .as_ref()
                            .map_or(t.upper.args_span.end, |(_, l)| l.args_span.end);
                        let range = Span::new(t.name.span.start, end.max(t.name.span.end));
                        symbol(
                            lines,
                            &t.name.name,
                            Some(t.source.clone()),
                            SymbolKind::ENUM_MEMBER,
                            range,
                            t.name.span,
                            Vec::new(),
                        )
                    })
                    .collect();
                let (kind, word) = match v.kind {
                    VarKind::Input => (SymbolKind::VARIABLE, "input"),
                    VarKind::Output => (SymbolKind::FIELD, "output"),
                };
                let end = terms.last().map_or(v.universe_span.end, |_| {
                    v.terms.last().map_or(v.universe_span.end, |t| {
                        t.lower.as_ref().map_or(t.upper.args_span.end, |(_, l)| l.args_span.end)
                    })
                });
                let range = Span::new(v.name.span.start, end.max(v.universe_span.end));
                let written = text.get(v.universe_span.start..v.universe_span.end).unwrap_or("[…]");
                let detail = format!("{word} {written}");
                children.push(symbol(
                    lines,
                    &v.name.name,
                    Some(detail),
                    kind,
                    range,
                    v.name.span,
                    terms,
                ));
            }
            Item::Table(t) => {
                let ins: Vec<&str> = t.inputs.iter().map(|i| i.name.as_str()).collect();
                let outs: Vec<&str> = t.outputs.iter().map(|o| o.name.as_str()).collect();
                let name = format!("rules ({}) -> ({})", ins.join(", "), outs.join(", "));
                let range = Span::new(t.keyword.start, t.close.end);
                let cells: usize = t.rows.iter().map(|r| r.cells.len()).sum();
                let detail = format!("table, {} rows, {cells} cells", t.rows.len());
                children.push(symbol(
                    lines,
                    &name,
                    Some(detail),
                    SymbolKind::NAMESPACE,
                    range,
                    t.keyword,
                    Vec::new(),
                ));
            }
            Item::List(l) => {
                let Some(first) = l.rules.first() else { continue };
                let last = l
                    .rules
                    .last()
                    .map_or(first.span, |r| r.consequents.last().map_or(r.span, |c| c.term.span));
                let range = Span::new(first.span.start, last.end);
                let detail = format!("{} rules", l.rules.len());
                children.push(symbol(
                    lines,
                    "rules { … }",
                    Some(detail),
                    SymbolKind::NAMESPACE,
                    range,
                    first.span,
                    Vec::new(),
                ));
            }
        }
    }
    let range = Span::new(0, text.len());
    vec![symbol(
        lines,
        &c.name.name,
        Some("controller".into()),
        SymbolKind::MODULE,
        range,
        c.name.span,
        children,
    )]
}

#[allow(deprecated)] // `DocumentSymbol::deprecated` has to be written out.
fn symbol(
    lines: &Lines<'_>,
    name: &str,
    detail: Option<String>,
    kind: SymbolKind,
    range: Span,
    selection: Span,
    children: Vec<DocumentSymbol>,
) -> DocumentSymbol {
    DocumentSymbol {
        name: name.to_string(),
        detail,
        kind,
        tags: None,
        deprecated: None,
        range: lines.range(range),
        selection_range: lines.range(selection),
        children: (!children.is_empty()).then_some(children),
    }
}

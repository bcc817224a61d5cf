//! Completion: what [`super::context::slot`] says may be written at the
//! cursor, filled with the names of the document (or of its last version
//! that parsed, while the current one does not).

use fuzzy_dsl::shapes::ShapeKind;
use fuzzy_dsl::syntax::ast::VarKind;
use fuzzy_dsl::validate::settings::SettingKey;
use lsp_types::{CompletionItem, CompletionItemKind, InsertTextFormat};

use super::context::{Slot, TablePlace, slot};
use super::document::Document;
use super::index::Index;
use super::language::{
    ANTECEDENT_CONNECTIVES, CONSEQUENT_FOLLOWERS, HEDGES, ITEM_KEYWORDS, SHAPE_FOLLOWERS,
    setting_meaning, setting_snippet, setting_values, shape_signature, shape_snippet, shape_words,
};

/// The completions at byte `offset`.
pub fn complete(doc: &Document, offset: usize) -> Vec<CompletionItem> {
    let names = doc.names();
    match slot(&doc.text, offset) {
        Slot::File => vec![keyword("controller")],
        Slot::Item => {
            let mut items: Vec<CompletionItem> = ITEM_KEYWORDS.into_iter().map(keyword).collect();
            items.extend(SettingKey::ALL.into_iter().map(|k| CompletionItem {
                label: k.keyword().to_string(),
                kind: Some(CompletionItemKind::PROPERTY),
                detail: Some(setting_meaning(k).to_string()),
                insert_text: Some(setting_snippet(k)),
                insert_text_format: Some(InsertTextFormat::SNIPPET),
                ..CompletionItem::default()
            }));
            items
        }
        Slot::SettingValue(key) => match SettingKey::parse(&key) {
            Ok(k) => setting_values(k)
                .into_iter()
                .map(|v| item(v, CompletionItemKind::ENUM_MEMBER, setting_meaning(k)))
                .collect(),
            Err(_) => Vec::new(),
        },
        Slot::Shape => ShapeKind::ALL
            .into_iter()
            .map(|k| CompletionItem {
                label: k.keyword().to_string(),
                kind: Some(CompletionItemKind::FUNCTION),
                detail: Some(shape_signature(k)),
                documentation: Some(lsp_types::Documentation::String(shape_words(k).to_string())),
                insert_text: Some(shape_snippet(k)),
                insert_text_format: Some(InsertTextFormat::SNIPPET),
                ..CompletionItem::default()
            })
            .collect(),
        Slot::Variable { output } => {
            let kind = if output { VarKind::Output } else { VarKind::Input };
            names.map_or_else(Vec::new, |ix| variables(ix, kind))
        }
        Slot::Term { var } => {
            let mut items = names.map_or_else(Vec::new, |ix| terms(ix, &var));
            // Hedges modify conditions only: not after an output's `is`.
            let output =
                names.is_some_and(|ix| ix.of_kind(VarKind::Output).any(|v| v.name.name == var));
            if !output {
                items.extend(HEDGES.iter().map(|h| keyword(h)));
            }
            items
        }
        Slot::AfterAntecedent => ANTECEDENT_CONNECTIVES.iter().map(|c| keyword(c)).collect(),
        Slot::AfterConsequent => CONSEQUENT_FOLLOWERS.iter().map(|c| keyword(c)).collect(),
        Slot::AfterShape => SHAPE_FOLLOWERS.iter().map(|c| keyword(c)).collect(),
        Slot::RuleStart => vec![keyword("if")],
        Slot::Table { inputs, outputs, place } => {
            let Some(ix) = names else { return Vec::new() };
            match place {
                TablePlace::Header => inputs.get(1).map_or_else(Vec::new, |v| terms(ix, v)),
                TablePlace::RowLabel => inputs.first().map_or_else(Vec::new, |v| terms(ix, v)),
                TablePlace::Cell { part } => match outputs.get(part) {
                    Some(out) => {
                        let mut items = terms(ix, out);
                        items.push(item(
                            "-",
                            CompletionItemKind::OPERATOR,
                            "no conclusion for this output",
                        ));
                        items
                    }
                    None => Vec::new(),
                },
            }
        }
        Slot::Nothing => Vec::new(),
    }
}

fn item(label: &str, kind: CompletionItemKind, detail: &str) -> CompletionItem {
    CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail: Some(detail.to_string()),
        ..CompletionItem::default()
    }
}

fn keyword(k: &str) -> CompletionItem {
    CompletionItem {
        label: k.to_string(),
        kind: Some(CompletionItemKind::KEYWORD),
        ..CompletionItem::default()
    }
}

fn variables(ix: &Index, kind: VarKind) -> Vec<CompletionItem> {
    let word = match kind {
        VarKind::Input => "input",
        VarKind::Output => "output",
    };
    ix.of_kind(kind)
        .map(|v| {
            let detail = format!("{word} [{}, {}]", v.lo.value, v.hi.value);
            item(&v.name.name, CompletionItemKind::VARIABLE, &detail)
        })
        .collect()
}

fn terms(ix: &Index, var: &str) -> Vec<CompletionItem> {
    ix.variable(var).map_or_else(Vec::new, |v| {
        v.terms
            .iter()
            .map(|t| {
                let detail = format!("term of `{var}`: {}", t.source);
                item(&t.name.name, CompletionItemKind::ENUM_MEMBER, &detail)
            })
            .collect()
    })
}

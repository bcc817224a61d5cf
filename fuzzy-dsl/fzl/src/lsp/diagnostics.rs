//! `fzl check`'s diagnostics as LSP diagnostics: the same set (errors and
//! warnings, with their help lines), exact ranges in UTF-16 columns, and the
//! places a message refers to ("already declared at 12:5") as related
//! information.

use fuzzy_dsl::diagnostic::{Diagnostic, Diagnostics, Severity};
use fuzzy_dsl::model::Location as SrcLocation;
use lsp_types::{DiagnosticRelatedInformation, DiagnosticSeverity, Location, Uri};

use super::position::Lines;

/// Converts every diagnostic of `text`.
pub fn convert(uri: &Uri, text: &str, diags: &Diagnostics) -> Vec<lsp_types::Diagnostic> {
    let lines = Lines::new(text);
    diags.iter().map(|d| one(uri, &lines, d)).collect()
}

fn one(uri: &Uri, lines: &Lines<'_>, d: &Diagnostic) -> lsp_types::Diagnostic {
    let severity = match d.severity {
        Severity::Error => DiagnosticSeverity::ERROR,
        Severity::Warning => DiagnosticSeverity::WARNING,
    };
    let mut message = d.message.clone();
    if let Some(help) = &d.help {
        message.push_str("\nhelp: ");
        message.push_str(help);
    }
    let related: Vec<DiagnosticRelatedInformation> = referenced(&d.message)
        .into_iter()
        .map(|loc| DiagnosticRelatedInformation {
            location: Location { uri: uri.clone(), range: lines.diagnostic_range(loc, 1) },
            message: format!("{}:{}, named in the message", loc.line, loc.col),
        })
        .collect();
    lsp_types::Diagnostic {
        range: lines.diagnostic_range(d.location, d.len),
        severity: Some(severity),
        code: None,
        code_description: None,
        source: Some("fzl".to_string()),
        message,
        related_information: (!related.is_empty()).then_some(related),
        tags: None,
        data: None,
    }
}

/// The `line:col` places a validation message names: the checks write them
/// as ` at L:C` ("already declared at 12:5", "(first at 3:9)").
fn referenced(message: &str) -> Vec<SrcLocation> {
    let mut out = Vec::new();
    for (k, _) in message.match_indices(" at ") {
        let rest = &message[k + 4..];
        let n = rest.find(|c: char| !(c.is_ascii_digit() || c == ':')).unwrap_or(rest.len());
        if let Some((l, c)) = rest[..n].split_once(':')
            && let (Ok(line), Ok(col)) = (l.parse(), c.parse())
        {
            out.push(SrcLocation { line, col });
        }
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn locations_named_in_messages() {
        let r = referenced("term `A` of input `x` is already defined at 12:5");
        assert_eq!(r, [SrcLocation { line: 12, col: 5 }]);
        assert!(referenced("a rule at the end").is_empty());
        assert!(referenced("at 3:x").is_empty());
    }
}

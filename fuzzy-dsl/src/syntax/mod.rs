//! The `.fzl` grammar and syntax tree.
//!
//! [`parse`] turns a source into an [`ast::Controller`] or one parse error;
//! [`crate::validate::check`] does the rest. [`LineIndex`] converts byte
//! offsets into the 1-based line/column [`Location`]s of diagnostics.

pub mod ast;
mod expr;
mod parser;

use pest::error::{Error, ErrorVariant, InputLocation};

pub use parser::{FzlParser, Rule, parse};

use crate::diagnostic::Diagnostic;
use crate::model::Location;

/// Byte offset → line/column conversion for one source.
#[derive(Debug, Clone)]
pub struct LineIndex<'s> {
    source: &'s str,
    line_starts: Vec<usize>,
}

impl<'s> LineIndex<'s> {
    /// Indexes the line starts of `source`.
    pub fn new(source: &'s str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(source.match_indices('\n').map(|(i, _)| i + 1));
        LineIndex { source, line_starts }
    }

    /// The 1-based line and character column of byte `offset` (clamped to
    /// the source, rounded down to a character boundary).
    pub fn location(&self, offset: usize) -> Location {
        let mut offset = offset.min(self.source.len());
        while !self.source.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.line_starts.partition_point(|&s| s <= offset).max(1);
        let start = self.line_starts.get(line - 1).copied().unwrap_or(0);
        let col = self.source[start..offset].chars().count() + 1;
        Location { line: to_u32(line), col: to_u32(col) }
    }

    /// The caret width of `span`: its characters up to the end of its first
    /// line (at least 1).
    pub fn width(&self, span: ast::Span) -> u32 {
        let start = span.start.min(self.source.len());
        let end = span.end.clamp(start, self.source.len());
        let text = self.source.get(start..end).unwrap_or("");
        let first = text.split('\n').next().unwrap_or("");
        to_u32(first.chars().count().max(1))
    }

    /// A diagnostic at `span`.
    pub fn error(&self, message: impl Into<String>, span: ast::Span) -> Diagnostic {
        Diagnostic::error(message, self.location(span.start), self.width(span))
    }

    /// A warning at `span`.
    pub fn warning(&self, message: impl Into<String>, span: ast::Span) -> Diagnostic {
        Diagnostic::warning(message, self.location(span.start), self.width(span))
    }
}

fn to_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

/// How a grammar rule is named in "expected …" messages (`None`: not shown).
fn describe(r: Rule) -> Option<&'static str> {
    Some(match r {
        Rule::ident | Rule::names => "a name",
        Rule::unit => "a unit",
        Rule::expr | Rule::product | Rule::unary | Rule::number | Rule::kw_pi | Rule::neg => {
            "a number"
        }
        Rule::setting_value => "a value",
        Rule::kw_controller => "`controller`",
        Rule::kw_input | Rule::var_kind | Rule::variable => "`input`",
        Rule::kw_output => "`output`",
        Rule::kw_rules | Rule::rules_list | Rule::rules_table => "`rules`",
        Rule::kw_lower | Rule::lower => "`lower`",
        Rule::kw_height | Rule::height => "`height`",
        Rule::kw_default | Rule::default => "`default`",
        Rule::kw_if | Rule::rule => "`if`",
        Rule::kw_is => "`is`",
        Rule::kw_and => "`and`",
        Rule::kw_or => "`or`",
        Rule::condition | Rule::conjunction => "a condition",
        Rule::hedge => "a hedge",
        Rule::kw_then => "`then`",
        Rule::kw_weight | Rule::weight => "`weight`",
        Rule::add_op | Rule::mul_op => "an operator",
        Rule::EOI => "end of file",
        Rule::setting => "a setting",
        Rule::mf => "a membership function",
        Rule::term_def => "a term",
        Rule::antecedent | Rule::consequent => "`<variable> is <term>`",
        _ => return None,
    })
}

/// Converts a pest error into a diagnostic: "expected `;` or `lower`, found
/// `tri`".
pub(crate) fn parse_error(e: &Error<Rule>, index: &LineIndex<'_>) -> Diagnostic {
    let source = index.source;
    let pos = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    let mut expected: Vec<String> = Vec::new();
    let mut add = |s: String| {
        if !expected.contains(&s) {
            expected.push(s);
        }
    };
    let mut custom = None;
    match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            for r in positives.iter().filter_map(|&r| describe(r)) {
                add(r.to_string());
            }
        }
        ErrorVariant::CustomError { message } => custom = Some(message.clone()),
    }
    if let Some(attempts) = e.parse_attempts() {
        for t in attempts.expected_tokens() {
            // `ParsingToken` is not exported: use its Display (the literal).
            let token = t.to_string();
            let keyword = token.len() > 1 && token.chars().all(|c| c.is_ascii_lowercase());
            let punct = token.len() <= 2 && token.chars().all(|c| c.is_ascii_punctuation());
            if (keyword || punct) && !matches!(token.as_str(), "-" | "+" | "." | "_" | "//" | "/*")
            {
                add(format!("`{token}`"));
            }
        }
    }
    expected.sort_by_key(|s| (!s.starts_with('`'), s.clone()));
    let (found, width) = found_at(source, pos);
    let message = match custom {
        Some(m) => m,
        None if expected.is_empty() => format!("unexpected {found}"),
        None => format!("expected {}, found {found}", or_list(&expected)),
    };
    let d = Diagnostic::error(message, index.location(pos), width);
    match connective_help(source, pos, &expected) {
        Some(help) => d.with_help(help),
        None => d,
    }
}

/// In a rule condition, a misspelled connective (`adn`, `OR`, `than`) reads
/// as a hedge or a term and the parse fails a little later: the help names
/// the nearest connective. Looks at the words of the rule up to the error
/// (back to its `if`) and the word at the error.
fn connective_help(source: &str, pos: usize, expected: &[String]) -> Option<String> {
    const CONNECTIVES: [&str; 3] = ["and", "or", "then"];
    let in_condition = ["`and`", "`or`", "`then`"].iter().any(|k| expected.iter().any(|e| e == k));
    if !in_condition {
        return None;
    }
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    let before = source.get(..pos)?;
    let here: String = source.get(pos..)?.chars().take_while(|&c| is_word(c)).collect();
    let mut words: Vec<&str> =
        before.split(|c: char| !is_word(c)).filter(|w| !w.is_empty()).collect();
    let start = words.iter().rposition(|&w| w == "if").map_or(0, |i| i + 1);
    words.drain(..start);
    words.push(&here);
    words.iter().find_map(|&w| {
        if CONNECTIVES.contains(&w) || (w.chars().count() < 3 && w.to_lowercase() == w) {
            return None;
        }
        let k = crate::validate::names::closest(w, &CONNECTIVES)?;
        Some(format!("`{w}` is not a connective: did you mean `{k}`?"))
    })
}

/// `a`, `a or b`, `a, b or c`.
pub(crate) fn or_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// A description of the token at `pos` and its width.
fn found_at(source: &str, pos: usize) -> (String, u32) {
    let rest = source.get(pos..).unwrap_or("");
    let Some(first) = rest.chars().next() else {
        return ("end of file".to_string(), 1);
    };
    let word: String = if first.is_alphanumeric() || first == '_' || first == '.' {
        rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '.').collect()
    } else {
        first.to_string()
    };
    if word.trim().is_empty() {
        let name = match first {
            '\n' | '\r' => "end of line".to_string(),
            c => format!("{c:?}"),
        };
        return (name, 1);
    }
    let width = to_u32(word.chars().count().min(40));
    let shown: String = word.chars().take(40).collect();
    (format!("`{shown}`"), width)
}

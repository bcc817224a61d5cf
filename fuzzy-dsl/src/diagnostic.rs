//! Located error and warning messages about a `.fzl` source, rendered the way
//! rustc renders its own:
//!
//! ```text
//! specs/flc_rt.fzl:12:37: error: unknown term `NX` of output `v_l`
//!    |
//! 12 |      M    F/UM  F/M   M/M   M/F   F/NX
//!    |                                     ^^
//!    = help: did you mean `M`? (terms of `v_l`: Z, UM, M, F)
//! ```

use std::fmt;

use crate::model::Location;

/// How bad a [`Diagnostic`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Severity {
    /// The spec is invalid.
    Error,
    /// The spec is valid but probably not what was meant.
    Warning,
}

impl Severity {
    /// `error` or `warning`.
    pub const fn label(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// One message about a place in a source.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong (one line, no trailing period).
    pub message: String,
    /// Where: the start of the offending token.
    pub location: Location,
    /// The caret width in characters (at least 1).
    pub len: u32,
    /// An optional hint (`did you mean …`).
    pub help: Option<String>,
}

impl Diagnostic {
    /// An error at `location`, `len` characters wide.
    pub fn error(message: impl Into<String>, location: Location, len: u32) -> Self {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            location,
            len: len.max(1),
            help: None,
        }
    }

    /// A warning at `location`, `len` characters wide.
    pub fn warning(message: impl Into<String>, location: Location, len: u32) -> Self {
        Diagnostic { severity: Severity::Warning, ..Diagnostic::error(message, location, len) }
    }

    /// The same diagnostic with a help line.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Renders this diagnostic against its source (see the module docs).
    pub fn render(&self, source_name: &str, source: &str) -> String {
        let Location { line, col } = self.location;
        let mut out =
            format!("{source_name}:{line}:{col}: {}: {}\n", self.severity.label(), self.message);
        let number = line.to_string();
        let pad = " ".repeat(number.len());
        let text = source.lines().nth(line.saturating_sub(1) as usize).unwrap_or("");
        let (shown, caret_at, caret_len) = display_line(text, col, self.len);
        out.push_str(&format!("{pad} |\n"));
        out.push_str(format!("{number} | {shown}").trim_end());
        out.push('\n');
        out.push_str(&format!("{pad} | {}{}", " ".repeat(caret_at), "^".repeat(caret_len)));
        if let Some(help) = &self.help {
            out.push_str(&format!("\n{pad} = help: {help}"));
        }
        out
    }
}

/// Spaces per tab in rendered source lines.
const TAB_WIDTH: usize = 4;

/// The source line with tabs expanded, the caret's display column (0-based)
/// and its display width.
fn display_line(text: &str, col: u32, len: u32) -> (String, usize, usize) {
    let start = col.saturating_sub(1) as usize;
    let end = start + len.max(1) as usize;
    let mut shown = String::new();
    let (mut caret_at, mut caret_end) = (None, None);
    for (i, c) in text.trim_end_matches(['\r', '\n']).chars().enumerate() {
        if i == start {
            caret_at = Some(shown.chars().count());
        }
        if i == end {
            caret_end = Some(shown.chars().count());
        }
        if c == '\t' {
            shown.push_str(&" ".repeat(TAB_WIDTH));
        } else {
            shown.push(c);
        }
    }
    let width = shown.chars().count();
    let at = caret_at.unwrap_or(width.max(start.min(width)));
    let stop = caret_end.unwrap_or(width).max(at + 1);
    (shown, at, stop - at)
}

/// Every diagnostic found in one source, with the source for rendering.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Diagnostics {
    /// The name printed before each location (usually the file path).
    pub source_name: String,
    /// The full source text.
    pub source: String,
    /// The diagnostics, sorted by location.
    pub items: Vec<Diagnostic>,
}

impl Diagnostics {
    /// An empty set of diagnostics for a source.
    pub fn new(source_name: impl Into<String>, source: impl Into<String>) -> Self {
        Diagnostics { source_name: source_name.into(), source: source.into(), items: Vec::new() }
    }

    /// Whether any item is an error.
    pub fn has_errors(&self) -> bool {
        self.items.iter().any(|d| d.severity == Severity::Error)
    }

    /// The errors.
    pub fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.items.iter().filter(|d| d.severity == Severity::Error)
    }

    /// The warnings.
    pub fn warnings(&self) -> impl Iterator<Item = &Diagnostic> {
        self.items.iter().filter(|d| d.severity == Severity::Warning)
    }

    /// Whether there are no items at all.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The number of items (errors and warnings).
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// All items, in order.
    pub fn iter(&self) -> std::slice::Iter<'_, Diagnostic> {
        self.items.iter()
    }

    /// Adds an item.
    pub fn push(&mut self, d: Diagnostic) {
        self.items.push(d);
    }

    /// Sorts the items by location (stable: same-place items keep their order).
    pub fn sort(&mut self) {
        self.items.sort_by_key(|d| (d.location.line, d.location.col));
    }
}

impl<'a> IntoIterator for &'a Diagnostics {
    type Item = &'a Diagnostic;
    type IntoIter = std::slice::Iter<'a, Diagnostic>;
    fn into_iter(self) -> Self::IntoIter {
        self.items.iter()
    }
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.items.iter().enumerate() {
            if i > 0 {
                f.write_str("\n\n")?;
            }
            f.write_str(&d.render(&self.source_name, &self.source))?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_rustc_like_with_tabs() {
        let src = "a\n\tx = 1;\n";
        let d = Diagnostic::error("bad", Location { line: 2, col: 2 }, 1).with_help("h");
        assert_eq!(
            d.render("f.fzl", src),
            "f.fzl:2:2: error: bad\n  |\n2 |     x = 1;\n  |     ^\n  = help: h"
        );
    }

    #[test]
    fn caret_past_end_of_line() {
        let d = Diagnostic::error("eof", Location { line: 1, col: 4 }, 3);
        assert_eq!(d.render("f", "abc"), "f:1:4: error: eof\n  |\n1 | abc\n  |    ^");
    }
}

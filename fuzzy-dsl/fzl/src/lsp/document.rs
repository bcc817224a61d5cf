//! One open document and what is known about it: the text, its index when
//! it parses (and the last one that did, for completion while typing), the
//! validated model when it is valid, and its diagnostics.

use fuzzy_dsl::Model;
use fuzzy_dsl::validate::check;
use lsp_types::Uri;

use super::diagnostics;
use super::index::Index;
use super::position::Lines;

/// An open `.fzl` document.
#[derive(Debug)]
pub struct Document {
    /// Its URI.
    pub uri: Uri,
    /// The full text.
    pub text: String,
    /// The index of this text (`None`: it does not parse).
    pub index: Option<Index>,
    /// The index of the last text that parsed: names for completion.
    pub last_good: Option<Index>,
    /// The model, when the text is a valid spec.
    pub model: Option<Model>,
    /// The diagnostics of this text.
    pub diagnostics: Vec<lsp_types::Diagnostic>,
}

impl Document {
    /// Analyses `text`.
    pub fn new(uri: Uri, text: String) -> Self {
        let mut d = Document {
            uri,
            text: String::new(),
            index: None,
            last_good: None,
            model: None,
            diagnostics: Vec::new(),
        };
        d.set_text(text);
        d
    }

    /// Replaces the text and re-analyses it.
    pub fn set_text(&mut self, text: String) {
        self.text = text;
        self.index = fuzzy_dsl::syntax::parse(&self.text).ok().map(Index::new);
        if self.index.is_some() {
            self.last_good.clone_from(&self.index);
        }
        let (model, diags) = match check(self.uri.as_str(), &self.text) {
            Ok(c) => (Some(c.model), c.warnings),
            Err(d) => (None, d),
        };
        self.model = model;
        self.diagnostics = diagnostics::convert(&self.uri, &self.text, &diags);
    }

    /// Line/column conversion for the current text.
    pub fn lines(&self) -> Lines<'_> {
        Lines::new(&self.text)
    }

    /// The index to take names from: the current one, or the last good.
    pub fn names(&self) -> Option<&Index> {
        self.index.as_ref().or(self.last_good.as_ref())
    }
}

//! The formatter's lexer: words, punctuation and comments with the
//! whitespace before them, and raw rule-table bodies. Unlike the pest
//! grammar, it keeps comments: the formatter puts each back in its place.

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    /// A name, keyword or number (`d_rt`, `lower`, `0.05`, `1e-3`).
    Word,
    /// `{ } [ ] ( ) , ; = + - * /` or `->`.
    Punct,
    /// `// …` (without the newline) or `/* … */`.
    Comment,
}

/// One token.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Tok<'s> {
    pub kind: Kind,
    pub text: &'s str,
    /// Byte offset of the token.
    pub start: usize,
    /// Newlines between the previous token and this one.
    pub newlines: usize,
    /// Whether any whitespace separates it from the previous token.
    pub spaced: bool,
}

/// A cursor over the source.
pub(super) struct Lexer<'s> {
    src: &'s str,
    pos: usize,
}

fn is_word(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || c == '.'
}

impl<'s> Lexer<'s> {
    pub fn new(src: &'s str) -> Self {
        Lexer { src, pos: 0 }
    }

    /// The byte offset of the cursor.
    pub fn pos(&self) -> usize {
        self.pos
    }

    /// The next token (comments included), or `None` at the end.
    pub fn next_token(&mut self) -> Option<Tok<'s>> {
        let rest = &self.src[self.pos..];
        let trimmed = rest.trim_start();
        let ws = &rest[..rest.len() - trimmed.len()];
        let newlines = ws.matches('\n').count();
        let spaced = !ws.is_empty();
        self.pos += ws.len();
        let start = self.pos;
        let mut chars = trimmed.chars();
        let c = chars.next()?;
        let (kind, len) = if trimmed.starts_with("//") {
            (Kind::Comment, trimmed.find('\n').unwrap_or(trimmed.len()))
        } else if trimmed.starts_with("/*") {
            (Kind::Comment, trimmed.find("*/").map_or(trimmed.len(), |e| e + 2))
        } else if trimmed.starts_with("->") {
            (Kind::Punct, 2)
        } else if is_word(c) {
            let mut len = trimmed.find(|c: char| !is_word(c)).unwrap_or(trimmed.len());
            // An exponent's sign: `1e-3` is one number.
            let word = &trimmed[..len];
            let numeric = word.starts_with(|c: char| c.is_ascii_digit() || c == '.');
            if numeric && (word.ends_with('e') || word.ends_with('E')) {
                let after = &trimmed[len..];
                if after.starts_with(['+', '-'])
                    && after[1..].starts_with(|c: char| c.is_ascii_digit())
                {
                    len += 1 + after[1..]
                        .find(|c: char| !c.is_ascii_digit())
                        .unwrap_or(after.len() - 1);
                }
            }
            (Kind::Word, len)
        } else {
            (Kind::Punct, c.len_utf8())
        };
        self.pos += len;
        Some(Tok { kind, text: &self.src[start..start + len], start, newlines, spaced })
    }

    /// A rule table's body: everything up to its closing `}` (comments may
    /// contain braces), which is left unread.
    pub fn table_body(&mut self) -> &'s str {
        let start = self.pos;
        let bytes = self.src.as_bytes();
        let mut i = start;
        while i < bytes.len() && bytes[i] != b'}' {
            if self.src[i..].starts_with("//") {
                i += self.src[i..].find('\n').unwrap_or(self.src.len() - i);
            } else if self.src[i..].starts_with("/*") {
                i += self.src[i..].find("*/").map_or(self.src.len() - i, |e| e + 2);
            } else {
                i += self.src[i..].chars().next().map_or(1, char::len_utf8);
            }
        }
        self.pos = i;
        &self.src[start..i]
    }
}

//! `fzl fmt`: the one canonical layout of a `.fzl` spec.
//!
//! - four spaces per level; one setting, term, rule or table row per line;
//! - settings in a fixed order ([`SettingKey::ALL`], unknown names after),
//!   gathered where the first one stands, each with its comments;
//! - rule tables with their columns aligned, two spaces apart; table outputs
//!   always in parentheses;
//! - numbers and expressions exactly as written (only the whitespace between
//!   their tokens is normalised to "none" or "one space");
//! - every comment kept: a comment on its own line stays on its own line
//!   before what followed it, a comment after code stays after that code;
//!   blank lines between items kept (runs collapsed to one).
//!
//! Formatting only moves whitespace and the settings, which are
//! order-independent, so the formatted spec means the same: it evaluates
//! bit-identically (tested in `fzl/tests/fmt.rs`).

mod lex;

use lex::{Kind, Lexer, Tok};

use crate::diagnostic::Diagnostic;
use crate::validate::settings::SettingKey;

/// Why a source cannot be formatted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FormatError {
    /// The source does not parse: the parser's located diagnostic.
    #[error("{}", .0.message)]
    Syntax(Box<Diagnostic>),
    /// The formatter met a token it did not expect (a source the parser
    /// accepts never gets here).
    #[error("unexpected `{found}` at byte {offset}: expected {expected}")]
    Unexpected {
        /// What was found (empty at the end of the source).
        found: String,
        /// Its byte offset.
        offset: usize,
        /// What the formatter expected.
        expected: &'static str,
    },
}

/// The canonical layout of `source`.
///
/// ```
/// let src = "controller t { input x [0,1] { A = tri(0, 0, 1); } // x\n resolution=201; and = min;
///   output y [0, 1] { L = tri(0,0,1); }
///   rules (x) -> y { A
///   A L } }";
/// let out = fuzzy_dsl::format::format(src).unwrap();
/// assert_eq!(out, "controller t {
///     input x [0, 1] {
///         A = tri(0, 0, 1);
///     } // x
///     and = min;
///     resolution = 201;
///
///     output y [0, 1] {
///         L = tri(0, 0, 1);
///     }
///     rules (x) -> (y) {
///            A
///         A  L
///     }
/// }
/// ");
/// assert_eq!(fuzzy_dsl::format::format(&out).unwrap(), out);
/// ```
pub fn format(source: &str) -> Result<String, FormatError> {
    crate::syntax::parse(source).map_err(|d| FormatError::Syntax(Box::new(d)))?;
    let mut f = Formatter {
        lex: Lexer::new(source),
        peeked: None,
        out: Vec::new(),
        cur: String::new(),
        depth: 0,
    };
    f.file()?;
    let mut text = f.out.join("\n");
    text.push('\n');
    Ok(text)
}

/// Where a line of output stands.
const INDENT: &str = "    ";

struct Formatter<'s> {
    lex: Lexer<'s>,
    peeked: Option<Tok<'s>>,
    /// Finished lines.
    out: Vec<String>,
    /// The line being built (without indentation).
    cur: String,
    depth: usize,
}

/// A comment with where it stood.
struct Comment<'s> {
    text: &'s str,
    own_line: bool,
    blank_before: bool,
}

impl<'s> Formatter<'s> {
    // ---- tokens ----

    /// The next non-comment token; comments before it are placed.
    fn peek(&mut self) -> Option<Tok<'s>> {
        if self.peeked.is_none() {
            loop {
                let t = self.lex.next_token()?;
                if t.kind == Kind::Comment {
                    self.comment(Comment {
                        text: t.text,
                        own_line: t.newlines > 0,
                        blank_before: t.newlines > 1,
                    });
                } else {
                    self.peeked = Some(t);
                    break;
                }
            }
        }
        self.peeked
    }

    fn bump(&mut self) -> Result<Tok<'s>, FormatError> {
        let t = self.peek();
        self.peeked = None;
        t.ok_or_else(|| self.unexpected(None, "more input"))
    }

    fn unexpected(&self, t: Option<Tok<'s>>, expected: &'static str) -> FormatError {
        FormatError::Unexpected {
            found: t.map(|t| t.text.to_string()).unwrap_or_default(),
            offset: t.map_or(self.lex.pos(), |t| t.start),
            expected,
        }
    }

    fn expect(&mut self, text: &'static str) -> Result<Tok<'s>, FormatError> {
        let t = self.bump()?;
        if t.text == text { Ok(t) } else { Err(self.unexpected(Some(t), text)) }
    }

    fn at(&mut self, text: &str) -> bool {
        self.peek().is_some_and(|t| t.text == text)
    }

    // ---- output ----

    fn push(&mut self, s: &str) {
        self.cur.push_str(s);
    }

    /// Ends the current line (if it has anything).
    fn end_line(&mut self) {
        if !self.cur.is_empty() {
            let line = format!("{}{}", INDENT.repeat(self.depth), self.cur);
            self.out.push(line);
            self.cur.clear();
        }
    }

    fn blank_line(&mut self) {
        let after_open = self.out.last().is_none_or(|l| l.ends_with('{') || l.trim().is_empty());
        if !after_open {
            self.out.push(String::new());
        }
    }

    fn comment(&mut self, c: Comment<'s>) {
        let line_comment = c.text.starts_with("//");
        if c.own_line || (self.cur.is_empty() && self.out.is_empty()) {
            self.end_line();
            if c.blank_before {
                self.blank_line();
            }
            self.out.push(format!("{}{}", INDENT.repeat(self.depth), c.text.trim_end()));
        } else if self.cur.is_empty() {
            // After code on a finished line.
            if let Some(last) = self.out.last_mut() {
                last.push(' ');
                last.push_str(c.text.trim_end());
            }
        } else {
            self.cur.push(' ');
            self.cur.push_str(c.text.trim_end());
            if line_comment {
                // The line must end here; the item continues below.
                self.end_line();
                self.cur.push_str(INDENT);
            }
        }
    }

    /// A blank line before the next token if the source had one.
    fn keep_blank(&mut self) {
        if self.peek().is_some_and(|t| t.newlines > 1) {
            self.blank_line();
        }
    }

    // ---- grammar ----

    fn file(&mut self) -> Result<(), FormatError> {
        self.expect("controller")?;
        let name = self.bump()?;
        self.push(&format!("controller {} {{", name.text));
        self.expect("{")?;
        self.end_line();
        self.depth = 1;
        self.items()?;
        self.depth = 0;
        self.expect("}")?;
        self.push("}");
        self.end_line();
        // Comments after the controller.
        while let Some(t) = self.lex.next_token() {
            if t.kind != Kind::Comment {
                return Err(self.unexpected(Some(t), "the end of the file"));
            }
            self.comment(Comment {
                text: t.text,
                own_line: t.newlines > 0,
                blank_before: t.newlines > 1,
            });
        }
        Ok(())
    }

    /// The controller's items: settings gathered and sorted where the first
    /// one stands.
    fn items(&mut self) -> Result<(), FormatError> {
        // (rank, first line) of each setting, and where the block starts.
        let mut settings: Vec<(usize, Vec<String>)> = Vec::new();
        let mut block_at: Option<usize> = None;
        while !self.at("}") {
            let Some(t) = self.peek() else { return Err(self.unexpected(None, "`}`")) };
            let is_setting =
                t.kind == Kind::Word && !matches!(t.text, "input" | "output" | "rules");
            if is_setting {
                let start = self.out.len();
                // Own-line comments before the setting are already out: they
                // move with it.
                let key_rank = SettingKey::ALL
                    .iter()
                    .position(|k| k.keyword() == t.text)
                    .unwrap_or(SettingKey::ALL.len());
                self.setting()?;
                let end = self.out.len();
                // A comment after the `;` joins the setting's line.
                self.peek();
                let first_comment = self.comment_start(start);
                let lines: Vec<String> = self.out.drain(first_comment..end).collect();
                block_at.get_or_insert(first_comment);
                settings.push((key_rank, lines));
            } else {
                self.keep_blank();
                match t.text {
                    "input" | "output" => self.variable()?,
                    _ => self.rules()?,
                }
                self.peek();
            }
        }
        if let Some(at) = block_at {
            settings.sort_by_key(|(rank, _)| *rank);
            let lines: Vec<String> = settings.into_iter().flat_map(|(_, l)| l).collect();
            let n = lines.len();
            self.out.splice(at..at, lines);
            // A blank line after the block when something follows it.
            if at + n < self.out.len() && !self.out[at + n].trim().is_empty() {
                self.out.insert(at + n, String::new());
            }
        }
        self.end_line();
        // Drop a blank line right before the closing brace.
        while self.out.last().is_some_and(|l| l.trim().is_empty()) {
            self.out.pop();
        }
        Ok(())
    }

    /// The first of the own-line comment lines directly above line `start`
    /// (they belong to the item that starts there).
    fn comment_start(&self, start: usize) -> usize {
        let mut s = start;
        while s > 0 {
            let l = self.out[s - 1].trim_start();
            if !(l.starts_with("//") || l.starts_with("/*")) || self.out[s - 1].ends_with('{') {
                break;
            }
            s -= 1;
        }
        s
    }

    /// An expression as written: its tokens, with one space where the
    /// source had whitespace, or an `(x, y)` point. Stops before
    /// `, ; ] ) {` at depth 0 and before `lower`.
    fn expr(&mut self) -> Result<String, FormatError> {
        let mut s = String::new();
        let mut depth = 0usize;
        loop {
            let Some(t) = self.peek() else { return Err(self.unexpected(None, "an expression")) };
            match t.text {
                "(" => depth += 1,
                ")" if depth > 0 => depth -= 1,
                "," | ";" | "]" | ")" | "{" | "lower" if depth == 0 => break,
                _ => {}
            }
            self.bump()?;
            // A comma inside parentheses separates a point's coordinates
            // (`(x, y)`): none before it, one space after.
            let spaced = t.spaced || s.ends_with(',');
            if spaced && !s.is_empty() && !s.ends_with('(') && t.text != ")" && t.text != "," {
                s.push(' ');
            }
            s.push_str(t.text);
        }
        if s.is_empty() { Err(self.unexpected(self.peeked, "an expression")) } else { Ok(s) }
    }

    fn setting(&mut self) -> Result<(), FormatError> {
        let name = self.bump()?;
        self.expect("=")?;
        let value = self.expr()?;
        self.expect(";")?;
        self.push(&format!("{} = {value};", name.text));
        self.end_line();
        Ok(())
    }

    fn variable(&mut self) -> Result<(), FormatError> {
        let kind = self.bump()?;
        let name = self.bump()?;
        self.expect("[")?;
        let lo = self.expr()?;
        self.expect(",")?;
        let hi = self.expr()?;
        self.expect("]")?;
        self.push(&format!("{} {} [{lo}, {hi}]", kind.text, name.text));
        // The unit: words and `/` up to `default` or `{`.
        let mut unit = String::new();
        while !self.at("{") && !self.at("default") {
            unit.push_str(self.bump()?.text);
        }
        if !unit.is_empty() {
            self.push(&format!(" {unit}"));
        }
        if self.at("default") {
            self.bump()?;
            let d = self.expr()?;
            self.push(&format!(" default {d}"));
        }
        self.expect("{")?;
        self.push(" {");
        self.end_line();
        self.depth += 1;
        while !self.at("}") {
            self.keep_blank();
            let term = self.bump()?;
            self.expect("=")?;
            let upper = self.mf()?;
            self.push(&format!("{} = {upper}", term.text));
            if self.at("lower") {
                self.bump()?;
                let lower = self.mf()?;
                self.push(&format!(" lower {lower}"));
            }
            self.expect(";")?;
            self.push(";");
            self.end_line();
        }
        self.depth -= 1;
        self.expect("}")?;
        self.push("}");
        self.end_line();
        Ok(())
    }

    /// `func(args) [height h]`.
    fn mf(&mut self) -> Result<String, FormatError> {
        let func = self.bump()?;
        self.expect("(")?;
        let mut args = Vec::new();
        while !self.at(")") {
            args.push(self.expr()?);
            if self.at(",") {
                self.bump()?;
            }
        }
        self.expect(")")?;
        let mut s = format!("{}({})", func.text, args.join(", "));
        if self.at("height") {
            self.bump()?;
            s.push_str(&format!(" height {}", self.expr()?));
        }
        Ok(s)
    }

    fn names(&mut self) -> Result<Vec<&'s str>, FormatError> {
        let mut names = vec![self.bump()?.text];
        while self.at(",") {
            self.bump()?;
            names.push(self.bump()?.text);
        }
        Ok(names)
    }

    fn rules(&mut self) -> Result<(), FormatError> {
        self.expect("rules")?;
        if self.at("(") {
            return self.table();
        }
        self.expect("{")?;
        self.push("rules {");
        self.end_line();
        self.depth += 1;
        while !self.at("}") {
            self.keep_blank();
            let mut words: Vec<String> = Vec::new();
            loop {
                let t = self.bump()?;
                match t.text {
                    ";" => break,
                    "," => {
                        if let Some(w) = words.last_mut() {
                            w.push(',');
                        }
                    }
                    "weight" => {
                        words.push("weight".into());
                        words.push(self.expr()?);
                    }
                    _ => words.push(t.text.to_string()),
                }
            }
            // Words one space apart; parentheses hug what they group:
            // `if (a is X or b is Y) and …`.
            let mut line = String::new();
            for w in &words {
                if !line.is_empty() && !line.ends_with('(') && !w.starts_with(')') {
                    line.push(' ');
                }
                line.push_str(w);
            }
            self.push(&format!("{line};"));
            self.end_line();
        }
        self.depth -= 1;
        self.expect("}")?;
        self.push("}");
        self.end_line();
        Ok(())
    }

    fn table(&mut self) -> Result<(), FormatError> {
        self.expect("(")?;
        let inputs = self.names()?;
        self.expect(")")?;
        self.expect("->")?;
        let paren = self.at("(");
        if paren {
            self.bump()?;
        }
        let outputs = self.names()?;
        if paren {
            self.expect(")")?;
        }
        if !self.at("{") {
            return Err(self.unexpected(self.peeked, "`{`"));
        }
        // The body is raw text: read it from the lexer directly.
        self.peeked = None;
        self.push(&format!("rules ({}) -> ({}) {{", inputs.join(", "), outputs.join(", ")));
        self.end_line();
        let body = self.lex.table_body();
        self.depth += 1;
        self.table_body(body);
        self.depth -= 1;
        self.expect("}")?;
        self.push("}");
        self.end_line();
        Ok(())
    }

    /// Rows aligned in columns; comment lines and trailing comments kept.
    fn table_body(&mut self, body: &str) {
        enum Line<'b> {
            Cells(Vec<&'b str>, Option<&'b str>),
            Comment(&'b str),
            Verbatim(&'b str),
            Blank,
        }
        let mut lines = Vec::new();
        for raw in body.lines() {
            let l = raw.trim();
            if l.is_empty() {
                lines.push(Line::Blank);
            } else if l.starts_with("//")
                || (l.starts_with("/*") && l.ends_with("*/") && !l[2..].contains("*/"))
            {
                lines.push(Line::Comment(l));
            } else if l.contains("/*") || l.contains("*/") {
                lines.push(Line::Verbatim(l));
            } else {
                let (cells, comment) = match l.find("//") {
                    Some(i) => (l[..i].trim_end(), Some(&l[i..])),
                    None => (l, None),
                };
                lines.push(Line::Cells(cells.split_whitespace().collect(), comment));
            }
        }
        // Column widths: the header (the first row) starts in column 1.
        let mut widths: Vec<usize> = Vec::new();
        let mut header = true;
        for l in &lines {
            if let Line::Cells(cells, _) = l {
                let offset = usize::from(header);
                header = false;
                for (k, c) in cells.iter().enumerate() {
                    let col = k + offset;
                    if widths.len() <= col {
                        widths.resize(col + 1, 0);
                    }
                    widths[col] = widths[col].max(c.chars().count());
                }
            }
        }
        let mut header = true;
        let mut blank = false;
        for l in lines {
            match l {
                Line::Blank => blank = true,
                Line::Comment(c) | Line::Verbatim(c) => {
                    if std::mem::take(&mut blank) {
                        self.blank_line();
                    }
                    self.push(c);
                    self.end_line();
                }
                Line::Cells(cells, comment) => {
                    if std::mem::take(&mut blank) {
                        self.blank_line();
                    }
                    let offset = usize::from(header);
                    let mut padded: Vec<String> = if header {
                        vec![" ".repeat(widths.first().copied().unwrap_or(0))]
                    } else {
                        vec![]
                    };
                    header = false;
                    for (k, c) in cells.iter().enumerate() {
                        let w = widths.get(k + offset).copied().unwrap_or(0);
                        padded.push(format!("{c:<w$}"));
                    }
                    let mut line = padded.join("  ").trim_end().to_string();
                    if let Some(c) = comment {
                        line.push(' ');
                        line.push_str(c.trim_end());
                    }
                    // The header line starts with spaces: keep them.
                    self.out.push(format!("{}{line}", INDENT.repeat(self.depth)));
                }
            }
        }
    }
}

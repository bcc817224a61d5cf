//! Where the cursor is, syntactically, for completion: read from the text
//! before the cursor with a small tokeniser and a block stack, so that it
//! works on half-written files that do not parse.

use super::language::{CONDITION_STARTS, HEDGES};

/// What may be written at the cursor.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Slot {
    /// Before `controller`.
    File,
    /// The start of a controller item: `input`, `output`, `rules`, settings.
    Item,
    /// The value of setting `key` (as written).
    SettingValue(String),
    /// A shape call (after `Name =` or `lower` in a variable block).
    Shape,
    /// A variable name: an input (`false`) or an output (`true`).
    Variable {
        /// Outputs rather than inputs.
        output: bool,
    },
    /// A term of variable `var` (after `var is`).
    Term {
        /// The variable.
        var: String,
    },
    /// After a complete antecedent clause: `and`, `or`, `then`.
    AfterAntecedent,
    /// After a complete consequent clause: `weight`.
    AfterConsequent,
    /// After a shape call in a variable block: `lower`, `height`.
    AfterShape,
    /// The start of a rule: `if`.
    RuleStart,
    /// In a rule table.
    Table {
        /// The table's inputs (rows, columns).
        inputs: Vec<String>,
        /// Its outputs.
        outputs: Vec<String>,
        /// Where in the table.
        place: TablePlace,
    },
    /// Nothing to offer (a number, a new name, …).
    Nothing,
}

/// Where in a rule table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TablePlace {
    /// The header line: terms of the second input.
    Header,
    /// The first word of a row: terms of the first input.
    RowLabel,
    /// Part `part` (0-based, `/`-separated) of a cell: terms of that output.
    Cell {
        /// Which output.
        part: usize,
    },
}

#[derive(Debug, Clone, PartialEq)]
enum Tok<'s> {
    Word(&'s str),
    Punct(&'s str),
}

#[derive(Debug)]
enum Block {
    Controller,
    Variable,
    RuleList,
    Other,
}

fn is_word(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || c == '.'
}

/// The byte where the word ending at `offset` starts (identifier characters).
pub fn word_start(text: &str, offset: usize) -> usize {
    let before = &text[..offset];
    before
        .char_indices()
        .rev()
        .take_while(|&(_, c)| c.is_ascii_alphanumeric() || c == '_')
        .last()
        .map_or(offset, |(i, _)| i)
}

/// The slot at byte `offset` of `text` (a character boundary).
pub fn slot(text: &str, offset: usize) -> Slot {
    let end = word_start(text, offset);
    let src = &text[..end];
    let mut stack: Vec<Block> = Vec::new();
    let mut stmt: Vec<Tok<'_>> = Vec::new();
    let mut i = 0;
    while i < src.len() {
        let rest = &src[i..];
        let Some(c) = rest.chars().next() else { break };
        if c.is_whitespace() {
            i += c.len_utf8();
        } else if rest.starts_with("//") {
            i += rest.find('\n').unwrap_or(rest.len());
        } else if rest.starts_with("/*") {
            match rest.strip_prefix("/*").and_then(|r| r.find("*/")) {
                Some(k) => i += k + 4,
                None => return Slot::Nothing,
            }
        } else if is_word(c) {
            let n = rest.find(|c: char| !is_word(c)).unwrap_or(rest.len());
            stmt.push(Tok::Word(&rest[..n]));
            i += n;
        } else if rest.starts_with("->") {
            stmt.push(Tok::Punct("->"));
            i += 2;
        } else if c == '{' {
            let block = match stmt.first() {
                Some(Tok::Word("controller")) => Block::Controller,
                Some(Tok::Word("input" | "output")) => Block::Variable,
                Some(Tok::Word("rules")) if stmt.contains(&Tok::Punct("->")) => {
                    let (inputs, outputs) = table_names(&stmt);
                    // The body runs to the first `}` outside comments.
                    let body_start = i + 1;
                    match body_end(&text[body_start..]) {
                        Some(k) if body_start + k < end => {
                            i = body_start + k + 1;
                            stmt.clear();
                            continue;
                        }
                        _ => {
                            let place = table_place(&text[body_start..offset]);
                            return Slot::Table { inputs, outputs, place };
                        }
                    }
                }
                Some(Tok::Word("rules")) => Block::RuleList,
                _ => Block::Other,
            };
            stack.push(block);
            stmt.clear();
            i += 1;
        } else if c == '}' {
            stack.pop();
            stmt.clear();
            i += 1;
        } else if c == ';' {
            stmt.clear();
            i += 1;
        } else {
            stmt.push(Tok::Punct(&rest[..c.len_utf8()]));
            i += c.len_utf8();
        }
    }
    let Some(block) = stack.last() else { return Slot::File };
    let last = stmt.last();
    match block {
        Block::Controller => match stmt.as_slice() {
            [] => Slot::Item,
            [Tok::Word(key), Tok::Punct("=")] => Slot::SettingValue((*key).to_string()),
            [Tok::Word("rules"), Tok::Punct("("), ..] if !stmt.contains(&Tok::Punct(")")) => {
                if matches!(last, Some(Tok::Punct("(" | ","))) {
                    Slot::Variable { output: false }
                } else {
                    Slot::Nothing
                }
            }
            [Tok::Word("rules"), ..] if matches!(last, Some(Tok::Punct("->" | "(" | ","))) => {
                Slot::Variable { output: stmt.contains(&Tok::Punct("->")) }
            }
            _ => Slot::Nothing,
        },
        Block::Variable => match last {
            Some(Tok::Punct("=")) if stmt.len() == 2 => Slot::Shape,
            Some(Tok::Word("lower")) => Slot::Shape,
            Some(Tok::Punct(")")) => Slot::AfterShape,
            _ => Slot::Nothing,
        },
        Block::RuleList => {
            let then = stmt.contains(&Tok::Word("then"));
            // After `var is` and any hedges: a term (or another hedge).
            let is = stmt.iter().rposition(|t| *t == Tok::Word("is"));
            if let Some(k) = is
                && stmt[k + 1..].iter().all(|t| matches!(t, Tok::Word(w) if HEDGES.contains(w)))
            {
                return match k.checked_sub(1).map(|v| &stmt[v]) {
                    Some(Tok::Word(var)) => Slot::Term { var: (*var).to_string() },
                    _ => Slot::Nothing,
                };
            }
            match last {
                None => Slot::RuleStart,
                Some(Tok::Word(w)) if !then && CONDITION_STARTS.contains(w) => {
                    Slot::Variable { output: false }
                }
                Some(Tok::Punct("(")) if !then => Slot::Variable { output: false },
                Some(Tok::Word("then")) | Some(Tok::Punct(",")) => Slot::Variable { output: true },
                // `var is [hedges] term`, or a closing parenthesis.
                Some(Tok::Punct(")")) if !then => Slot::AfterAntecedent,
                Some(Tok::Word(_))
                    if is.is_some_and(|k| {
                        k + 2 <= stmt.len()
                            && stmt[k + 1..stmt.len() - 1]
                                .iter()
                                .all(|t| matches!(t, Tok::Word(w) if HEDGES.contains(w)))
                    }) =>
                {
                    if then {
                        Slot::AfterConsequent
                    } else {
                        Slot::AfterAntecedent
                    }
                }
                Some(_) => Slot::Nothing,
            }
        }
        Block::Other => Slot::Nothing,
    }
}

/// The names of `rules (a, b) -> (c, d)` / `rules (a, b) -> c`.
fn table_names(stmt: &[Tok<'_>]) -> (Vec<String>, Vec<String>) {
    let mut inputs = Vec::new();
    let mut outputs = Vec::new();
    let mut after_arrow = false;
    for t in stmt.iter().skip(1) {
        match t {
            Tok::Punct("->") => after_arrow = true,
            Tok::Word(w) if after_arrow => outputs.push((*w).to_string()),
            Tok::Word(w) => inputs.push((*w).to_string()),
            Tok::Punct(_) => {}
        }
    }
    (inputs, outputs)
}

/// The byte of the `}` closing a table body (comments skipped).
fn body_end(body: &str) -> Option<usize> {
    let mut i = 0;
    while i < body.len() {
        let rest = &body[i..];
        if rest.starts_with("//") {
            i += rest.find('\n').unwrap_or(rest.len());
        } else if rest.starts_with("/*") {
            i += rest.strip_prefix("/*").and_then(|r| r.find("*/")).map_or(rest.len(), |k| k + 4);
        } else if rest.starts_with('}') {
            return Some(i);
        } else {
            i += rest.chars().next().map_or(1, char::len_utf8);
        }
    }
    None
}

/// Where in a table body the cursor is, from the body text before it.
fn table_place(before: &str) -> TablePlace {
    let strip = |line: &str| -> String {
        let line = line.find("//").map_or(line, |k| &line[..k]);
        let mut out = String::new();
        let mut rest = line;
        while let Some(k) = rest.find("/*") {
            out.push_str(&rest[..k]);
            out.push(' ');
            rest = rest[k + 2..].find("*/").map_or("", |e| &rest[k + 2 + e + 2..]);
        }
        out.push_str(rest);
        out
    };
    let mut lines: Vec<String> = before.split('\n').map(strip).collect();
    let current = lines.pop().unwrap_or_default();
    if lines.iter().all(|l| l.trim().is_empty()) {
        return TablePlace::Header;
    }
    let ends_in_space = current.ends_with(|c: char| c.is_whitespace()) || current.is_empty();
    let words: Vec<&str> = current.split_whitespace().collect();
    let done = if ends_in_space { words.len() } else { words.len().saturating_sub(1) };
    if done == 0 {
        return TablePlace::RowLabel;
    }
    let typing = if ends_in_space { "" } else { words.last().copied().unwrap_or("") };
    TablePlace::Cell { part: typing.matches('/').count() }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn at(text: &str) -> Slot {
        let k = text.find('|').unwrap();
        let text = text.replace('|', "");
        slot(&text, k)
    }

    #[test]
    fn slots_in_blocks() {
        assert_eq!(at("contr|"), Slot::File);
        assert_eq!(at("controller c { |"), Slot::Item);
        assert_eq!(at("controller c { and = m|"), Slot::SettingValue("and".into()));
        assert_eq!(at("controller c { input x [0, 1] { A = t|"), Slot::Shape);
        assert_eq!(at("controller c { input x [0, 1] { A = tri(0, 0, 1) lower |"), Slot::Shape);
        assert_eq!(at("controller c { input x [0, 1] { A = tri(0, |"), Slot::Nothing);
        assert_eq!(at("controller c { rules { if x is A and |"), Slot::Variable { output: false });
        assert_eq!(
            at("controller c { rules { if x is A then y is B, |"),
            Slot::Variable { output: true }
        );
        assert_eq!(
            at("controller c { rules { if x is A then y is |"),
            Slot::Term { var: "y".into() }
        );
        assert_eq!(at("controller c { rules { if x is A |"), Slot::AfterAntecedent);
        assert_eq!(at("controller c { rules { if x is not very A |"), Slot::AfterAntecedent);
        assert_eq!(at("controller c { rules { if (x is A or x is B) |"), Slot::AfterAntecedent);
        assert_eq!(at("controller c { rules { if x is A or |"), Slot::Variable { output: false });
        assert_eq!(at("controller c { rules { if x is very |"), Slot::Term { var: "x".into() });
        assert_eq!(at("controller c { rules { if x is A then y is B |"), Slot::AfterConsequent);
        assert_eq!(at("controller c { input x [0, 1] { A = tri(0, 0, 1) |"), Slot::AfterShape);
        assert_eq!(at("controller c { rules { if x is A then y is B; |"), Slot::RuleStart);
        assert_eq!(at("controller c { rules (x, |"), Slot::Variable { output: false });
        assert_eq!(at("controller c { rules (x, y) -> (|"), Slot::Variable { output: true });
    }

    #[test]
    fn slots_in_tables() {
        let table = |place| Slot::Table {
            inputs: vec!["a".into(), "b".into()],
            outputs: vec!["y".into(), "z".into()],
            place,
        };
        let head = "controller c { rules (a, b) -> (y, z) {\n";
        assert_eq!(at(&format!("{head}   L |")), table(TablePlace::Header));
        assert_eq!(at(&format!("{head}   L H\n  // c\n  |")), table(TablePlace::RowLabel));
        assert_eq!(at(&format!("{head}   L H\n  L Lo/|")), table(TablePlace::Cell { part: 1 }));
        assert_eq!(
            at(&format!("{head}   L H\n  L Lo/Hi H|i")),
            table(TablePlace::Cell { part: 0 })
        );
        // After the table: an item again.
        assert_eq!(at(&format!("{head} L\n L Lo/Hi\n }}\n |")), Slot::Item);
    }
}

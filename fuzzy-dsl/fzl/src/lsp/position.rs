//! Byte offsets ↔ LSP positions: 0-based lines and UTF-16 code-unit columns
//! (the protocol's default encoding), clamped so that any position a client
//! sends maps to a valid character boundary.

use fuzzy_dsl::model::Location;
use fuzzy_dsl::syntax::ast::Span;
use lsp_types::{Position, Range};

/// The line starts of one text.
#[derive(Debug, Clone)]
pub struct Lines<'s> {
    text: &'s str,
    starts: Vec<usize>,
}

impl<'s> Lines<'s> {
    /// Indexes the line starts of `text`.
    pub fn new(text: &'s str) -> Self {
        let mut starts = vec![0];
        starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Lines { text, starts }
    }

    /// The text of line `line` (0-based) without its `\n`, and its start.
    fn line(&self, line: usize) -> (usize, &'s str) {
        let line = line.min(self.starts.len() - 1);
        let start = self.starts[line];
        let end = self.starts.get(line + 1).map_or(self.text.len(), |&s| s - 1);
        (start, &self.text[start..end])
    }

    /// The position of byte `offset` (clamped to the text, rounded down to a
    /// character boundary).
    pub fn position(&self, offset: usize) -> Position {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let start = self.starts[line];
        let col: usize = self.text[start..offset].chars().map(char::len_utf16).sum();
        Position::new(to_u32(line), to_u32(col))
    }

    /// The byte offset of `pos`: a line past the end is the end of the text,
    /// a column past the end of its line is the line's end, and a column
    /// inside a surrogate pair is the start of its character.
    pub fn offset(&self, pos: Position) -> usize {
        let line = pos.line as usize;
        if line >= self.starts.len() {
            return self.text.len();
        }
        let (start, text) = self.line(line);
        let mut units = 0usize;
        for (i, c) in text.char_indices() {
            units += c.len_utf16();
            if units > pos.character as usize {
                return start + i;
            }
        }
        start + text.len()
    }

    /// The range of `span`.
    pub fn range(&self, span: Span) -> Range {
        Range::new(self.position(span.start), self.position(span.end.max(span.start)))
    }

    /// The range of a diagnostic at `location` (1-based line, 1-based
    /// character column), `len` characters wide on that line.
    pub fn diagnostic_range(&self, location: Location, len: u32) -> Range {
        let line = (location.line.max(1) - 1) as usize;
        if line >= self.starts.len() {
            let end = self.position(self.text.len());
            return Range::new(end, end);
        }
        let (start, text) = self.line(line);
        let byte_of =
            |chars: usize| text.char_indices().nth(chars).map_or(text.len(), |(i, _)| i) + start;
        let first = (location.col.max(1) - 1) as usize;
        let a = byte_of(first);
        let b = byte_of(first + len.max(1) as usize);
        Range::new(self.position(a), self.position(b))
    }

    /// The range of the whole text.
    pub fn full(&self) -> Range {
        Range::new(Position::new(0, 0), self.position(self.text.len()))
    }
}

fn to_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn utf16_columns_count_surrogate_pairs_twice() {
        // `θ` is 2 bytes and 1 UTF-16 unit; `𝜃` is 4 bytes and 2 units.
        let text = "ab\nθ𝜃x\n";
        let l = Lines::new(text);
        let x = text.find('x').unwrap();
        assert_eq!(l.position(x), Position::new(1, 3));
        assert_eq!(l.offset(Position::new(1, 3)), x);
        // Inside the surrogate pair: the start of `𝜃`.
        assert_eq!(l.offset(Position::new(1, 2)), text.find('𝜃').unwrap());
        // Past the line end: the line end; past the last line: the end.
        assert_eq!(l.offset(Position::new(0, 99)), 2);
        assert_eq!(l.offset(Position::new(9, 0)), text.len());
        // A byte inside `θ` rounds down.
        assert_eq!(l.position(4), Position::new(1, 0));
    }

    #[test]
    fn diagnostic_columns_are_characters() {
        let text = "// θθ\n  θ bad\n";
        let l = Lines::new(text);
        // `bad` is character column 5 (1-based) of line 2, 3 characters wide.
        let loc = Location { line: 2, col: 5 };
        assert_eq!(
            l.diagnostic_range(loc, 3),
            Range::new(Position::new(1, 4), Position::new(1, 7))
        );
        // Past the last line: an empty range at the end.
        let far = Location { line: 9, col: 1 };
        assert_eq!(l.diagnostic_range(far, 1).start, Position::new(2, 0));
    }
}

//! From a [`KeyPath`] to `line:col` in the scenario text: the text is
//! parsed again into toml's spanned document ([`toml::de::DeTable`]) and
//! the path followed as far as it exists. A key left at its default points
//! at the table it would belong to (or the file's start).

use super::validate::{Key, KeyPath};
use toml::de::{DeTable, DeValue};

/// 1-based line and column of byte offset `pos` in `src`.
pub(crate) fn line_col(src: &str, pos: usize) -> (usize, usize) {
    let mut pos = pos.min(src.len());
    while !src.is_char_boundary(pos) {
        pos -= 1;
    }
    let before = &src[..pos];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// Byte offset of the value at `key` in `src`, or of its deepest ancestor
/// that is written out (0 when none is).
pub(crate) fn offset(src: &str, key: &KeyPath) -> usize {
    let Ok(doc) = DeTable::parse(src) else {
        return 0;
    };
    let mut pos = 0;
    let root = DeValue::Table(doc.into_inner());
    let mut cur = &root;
    for k in &key.0 {
        let next = match *k {
            Key::Field(name) => cur.get(name),
            Key::Index(i) => cur.get(i),
        };
        match next {
            Some(v) => {
                pos = v.span().start;
                cur = v.get_ref();
            }
            None => break,
        }
    }
    pos
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_values_and_falls_back_to_ancestors() {
        let src = "dt = 0.3\nstart = { x = nan, y = 0 }\n\n[[obstacles]]\nvertices = [[0, 0], [1, 0]]\n\n[[obstacles]]\nvertices = [[5, 5], [6, 5], [6, 7]]\n[sonar]\ncone_deg = 30\n";
        let at = |k: Vec<Key>| line_col(src, offset(src, &KeyPath(k)));
        // `nan` is on line 2, after "start = { x = " (14 characters).
        assert_eq!(at(vec![Key::Field("start"), Key::Field("x")]), (2, 15));
        // The second obstacle's third vertex `[6, 7]`: line 8, column 29.
        assert_eq!(
            at(vec![Key::Field("obstacles"), Key::Index(1), Key::Field("vertices"), Key::Index(2)]),
            (8, 29)
        );
        // `sonar.dropout` is not written: the `[sonar]` header, line 9.
        assert_eq!(at(vec![Key::Field("sonar"), Key::Field("dropout")]).0, 9);
        // Nothing of `robot` is written: the file's start.
        assert_eq!(at(vec![Key::Field("robot"), Key::Field("width")]), (1, 1));
    }
}

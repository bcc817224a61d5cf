//! Go to definition and find references for variables and terms, including
//! their uses in table headers, row labels and cells.

use fuzzy_dsl::syntax::ast::Span;

use super::index::{Hit, Index};

/// The declaration of the name at byte `offset`.
pub fn definition(ix: &Index, offset: usize) -> Option<Span> {
    match ix.at(offset)? {
        Hit::Name(o) => ix.definition(&o.target),
        Hit::Setting(..) | Hit::Shape(_) | Hit::Cell(_) => None,
    }
}

/// Every occurrence of the name at byte `offset` (its declaration too when
/// `declaration`).
pub fn references(ix: &Index, offset: usize, declaration: bool) -> Vec<Span> {
    match ix.at(offset) {
        Some(Hit::Name(o)) => {
            ix.references(&o.target).filter(|r| declaration || !r.is_def).map(|r| r.span).collect()
        }
        _ => Vec::new(),
    }
}

// The spec has an error: one compile error, spanned on the path, showing
// the spec's file:line:col, its source line and a caret.
fuzzy_macros::controller!(pub Bad = "specs/unknown_hedge.fzl");

fn main() {}

// A `discrete` term with unsorted points: one compile error, with the
// spec's file:line:col and a caret under the offending point.
fuzzy_macros::controller!(pub Bad = "specs/discrete_out_of_order.fzl");

fn main() {}

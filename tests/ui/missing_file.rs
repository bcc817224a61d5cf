// A spec that does not exist: the error names the resolved path.
fuzzy_macros::controller!(pub Missing = "specs/does_not_exist.fzl");

fn main() {}

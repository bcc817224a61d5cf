// Absolute paths are rejected: specs are found relative to this file.
fuzzy_macros::controller!(pub Abs = "/specs/flc_rt.fzl");

fn main() {}

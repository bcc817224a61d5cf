// Setting overrides are checked: an unknown key and an unknown value.
fuzzy_macros::controller!(pub A = "specs/ok.fzl", colour = red);
fuzzy_macros::controller!(pub B = "specs/ok.fzl", algorithm = fastest);

fn main() {}

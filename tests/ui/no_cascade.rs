// A bad spec still defines the controller's types, so code that names them
// gets the spec's error only, not "cannot find type" errors as well.
fuzzy_macros::controller!(pub Bad = "specs/unknown_term.fzl");

fn use_it(_: Bad, _: Option<BadOutput>, _: Option<BadInterval>) {}

fn main() {
    use_it(Bad, None, None);
}

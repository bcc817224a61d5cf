// The macro's input is not `[pub] Name = "path.fzl"`: the error says what
// it expects, with an example.
fuzzy_macros::controller!("specs/ok.fzl");

fn main() {}

//! Compile-fail tests of `controller!` (trybuild): each bad spec in
//! `ui/specs/` must give one error whose text pins the spec's
//! `path:line:col`, source line and caret (`ui/*.stderr`). Update the
//! expectations with `TRYBUILD=overwrite cargo test -p integration-tests --test ui`
//! and read the diff.

#[test]
fn bad_specs_are_compile_errors() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*.rs");
    t.pass("ui/pass/*.rs");
}

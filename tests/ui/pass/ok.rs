// A valid spec compiles and runs; the output struct is named after the spec.
fuzzy_macros::controller!(pub Ok = "../specs/ok.fzl");

fn main() {
    let y = Ok::infer(0.0, -1.0);
    // Rule S·N → Z: the output sits low in [0, 1].
    assert!(y.v < 0.5, "{y:?}");
    let iv = Ok::infer_interval(f64::NAN, 0.0);
    assert_eq!(iv.v.lo, 0.5); // nothing fires: the default (midpoint)
}

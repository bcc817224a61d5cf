//! A `#![no_std]` library that expands both paper controllers: it builds
//! only if the generated code needs nothing but `core` and `fuzzy-dsl`'s
//! numeric core (the dependency has `default-features = false`, so the
//! parser, interpreter and `std` are not even compiled). Part of
//! `cargo test --workspace`, which builds every member.
#![no_std]

fuzzy_macros::controller!(pub FlcRt = "../../../specs/flc_rt.fzl");
fuzzy_macros::controller!(pub FlcRo = "../../../specs/flc_ro.fzl");
fuzzy_macros::controller!(
    pub FlcRtCentroid = "../../../specs/flc_rt.fzl",
    type_reduction = centroid
);
// The sparse batch (its sort's scratch on the stack, `core` only).
fuzzy_macros::controller!(
    pub FlcRtExhaustive = "../../../specs/flc_rt.fzl",
    algorithm = exhaustive
);
// Every rule construct and the other shapes (`discrete` point lists
// included: constant slices, no allocation).
fuzzy_macros::controller!(pub Connectives = "../../../specs/examples/connectives_it2.fzl");

/// Both controllers on one input pair, in a `no_std` context.
pub fn demo(d: f64, theta: f64) -> [f64; 4] {
    let a = FlcRt::infer(d, theta);
    let b = FlcRo::infer(d, theta);
    [a.v_r, a.v_l, b.v_r, b.v_l]
}

/// The exhaustive controller's sparse batch on a few inputs, in a `no_std`
/// context.
pub fn demo_batch(d: &[f64; 4], theta: &[f64; 4]) -> [FlcRtExhaustiveOutput; 4] {
    let mut out = [FlcRtExhaustiveOutput::default(); 4];
    FlcRtExhaustive::infer_batch_sparse(d, theta, &mut out);
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn runs() {
        assert!(super::demo(1.0, 0.2).iter().all(|v| v.is_finite()));
        assert!(super::FlcRtCentroid::infer(f64::NAN, 0.0).v_r == 0.0);
        assert!(super::Connectives::infer(0.1, 0.3).u.is_finite());
        let (d, theta) = ([0.2, 3.0, f64::NAN, 1.0], [0.1, -2.0, 0.0, f64::INFINITY]);
        let y = super::demo_batch(&d, &theta);
        for k in 0..4 {
            let want = super::FlcRtExhaustive::infer(d[k], theta[k]);
            assert_eq!(y[k].v_r.to_bits(), want.v_r.to_bits());
            assert_eq!(y[k].v_l.to_bits(), want.v_l.to_bits());
        }
    }
}

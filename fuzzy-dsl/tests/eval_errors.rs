//! The interpreter's errors: typed, naming what was wrong, with the cause
//! chained as `source`.
#![allow(clippy::unwrap_used)]

use std::error::Error as _;

use fuzzy_dsl::core::Interval;
use fuzzy_dsl::{EvalError, LoadError, Scratch, Spec};

const SPEC: &str = "controller c {
    input a [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    input b [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    output u [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    output v [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    output w [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    rules { if a is L and b is H then u is H, v is L, w is H; if a is H then u is L, v is H, w is L; }
}";

#[test]
fn wrong_input_count_reports_inputs() {
    let spec = Spec::from_source("c.fzl", SPEC).unwrap();
    let e = spec.eval(&[0.5]).unwrap_err();
    assert_eq!(
        e,
        EvalError::InputCount { controller: "c".into(), expected: 2, names: "a, b".into(), got: 1 }
    );
}

#[test]
fn wrong_output_buffer_reports_outputs() {
    let spec = Spec::from_source("c.fzl", SPEC).unwrap();
    let mut out = [Interval::ZERO; 2];
    let e = spec.eval_with(&mut Scratch::default(), &[0.5, 0.5], &mut out).unwrap_err();
    assert_eq!(
        e,
        EvalError::OutputCount {
            controller: "c".into(),
            expected: 3,
            names: "u, v, w".into(),
            got: 2
        }
    );
    assert_eq!(e.to_string(), "controller `c` has 3 outputs (u, v, w), got a buffer of 2");
}

#[test]
fn unreadable_file_chains_the_io_error() {
    let e = Spec::from_file("/nonexistent/dir/x.fzl").unwrap_err();
    assert!(matches!(e, LoadError::Io { .. }));
    let source = e.source().unwrap();
    assert!(source.downcast_ref::<std::io::Error>().is_some());
}

//! `fzl fou`: the written spec loads and has the scaled footprints; bad
//! scales and unsupported shapes are located errors with exit code 1.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::Spec;
use std::process::Command;

fn fzl(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fzl")).args(args).output().unwrap()
}

const RT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs/flc_rt.fzl");

#[test]
fn scale_zero_writes_the_type1_twin_and_half_moves_the_lower_feet() {
    let dir = std::env::temp_dir().join(format!("fzl-fou-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("t1.fzl");
    let o = fzl(&["fou", RT, "--scale", "0", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let t1 = Spec::from_file(&out).unwrap();
    let m = t1.model();
    assert!(m.inputs.iter().chain(&m.outputs).flat_map(|v| &v.terms).all(|t| t.set.is_type1()));
    // To stdout at 0.5: d_rt.M's lower tri(0.2, 0.6, 1.3) height 0.8 becomes
    // (0.15, 0.6, 1.4) height 0.9 (0.1 + 0.5·0.1 prints as 0.15000000000000002).
    let o = fzl(&["fou", RT, "--scale", "0.5"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains(
            "M = tri(0.1, 0.6, 1.5) lower tri(0.15000000000000002, 0.6, 1.4) height 0.9;"
        ),
        "{text}"
    );
    assert!(text.contains("NB = trap(-pi, -pi, -1.6, -0.8) lower"), "upper spelling kept");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_scales_and_shapes_are_errors() {
    let o = fzl(&["fou", RT, "--scale", "-1"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("FOU scale must be finite and ≥ 0, got -1")
    );
    let dir = std::env::temp_dir().join(format!("fzl-fou-bell-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bell = dir.join("bell.fzl");
    std::fs::write(
        &bell,
        "controller b {\n    input e [0, 1] { A = bell(0.5, 0.3, 2) lower bell(0.5, 0.2, 2) height 0.8; }\n    \
         output u [0, 1] { L = tri(0, 0, 1); }\n    rules { if e is A then u is L; }\n}\n",
    )
    .unwrap();
    let o = fzl(&["fou", bell.to_str().unwrap(), "--scale", "2"]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("bell.fzl:2:22: term `A` of `e`"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

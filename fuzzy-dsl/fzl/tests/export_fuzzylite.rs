//! `fzl export --to fll` checked by FuzzyLite itself: the type-1 twin of
//! `specs/flc_rt.fzl` (centroid type reduction, 20,000 points) is exported,
//! FuzzyLite's own `fuzzylite` binary (Debian package `fuzzylite`) evaluates
//! it on 1,000 random inputs, and its outputs must equal `fzl eval --csv`'s
//! to 1e-6.
//!
//! The test skips, saying so on stderr, when the binary is absent (CI
//! installs it: `apt-get install -y fuzzylite`).
#![allow(clippy::unwrap_used)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const FUZZYLITE: &str = "/usr/bin/fuzzylite";
const RESOLUTION: usize = 20_000;
const SAMPLES: usize = 1_000;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("fzl-fuzzylite-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(cmd: &str, args: &[&str], stdin: &str) -> String {
    let mut child = Command::new(cmd)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(stdin.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{cmd} {args:?} failed: {stderr}");
    String::from_utf8(out.stdout).unwrap()
}

/// The type-1 FLC-RT with centroid type reduction at `RESOLUTION` points.
fn type1_centroid_spec(dir: &Path) -> PathBuf {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs/variants/type1/flc_rt.fzl");
    let text = std::fs::read_to_string(path).unwrap();
    let tr = "type_reduction = centre_of_sets;";
    let res = "resolution = 101;";
    assert!(text.contains(tr) && text.contains(res), "the type-1 twin's settings changed");
    let text = text
        .replace(tr, "type_reduction = centroid;")
        .replace(res, &format!("resolution = {RESOLUTION};"));
    let spec = dir.join("flc_rt_type1_centroid.fzl");
    std::fs::write(&spec, text).unwrap();
    spec
}

/// SplitMix64: deterministic random inputs without a dependency.
fn uniform(state: &mut u64, lo: f64, hi: f64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
}

/// `(d_rt, theta_rt)` pairs: the universes' corners and `SAMPLES - 4`
/// random points.
fn inputs() -> Vec<(f64, f64)> {
    let pi = std::f64::consts::PI;
    let mut xs = vec![(0.0, -pi), (6.0, pi), (0.0, 0.0), (6.0, 0.0)];
    let mut state = 11;
    while xs.len() < SAMPLES {
        let d = uniform(&mut state, 0.0, 6.0);
        xs.push((d, uniform(&mut state, -pi, pi)));
    }
    xs
}

/// FuzzyLite's outputs `(v_r, v_l)` for `fll` on `xs`.
fn fuzzylite(fll: &Path, xs: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let fld = fll.with_extension("fld");
    let mut data = String::from("d_rt theta_rt\n");
    for (d, t) in xs {
        data.push_str(&format!("{d} {t}\n"));
    }
    std::fs::write(&fld, data).unwrap();
    let fll = fll.to_str().unwrap();
    let out = run(
        FUZZYLITE,
        &["-i", fll, "-of", "fld", "-d", fld.to_str().unwrap(), "-decimals", "12"],
        "",
    );
    let mut lines = out.lines();
    assert_eq!(
        lines.next().map(str::split_whitespace).map(Iterator::collect::<Vec<_>>),
        Some(vec!["d_rt", "theta_rt", "v_r", "v_l"])
    );
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let f: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            assert_eq!(f.len(), 4, "{l}");
            (f[2], f[3])
        })
        .collect();
    assert_eq!(rows.len(), xs.len());
    rows
}

fn max_difference(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    a.iter().zip(b).map(|(p, q)| (p.0 - q.0).abs().max((p.1 - q.1).abs())).fold(0.0, f64::max)
}

#[test]
fn fuzzylite_evaluates_the_exported_type1_flc_rt_as_fzl_does() {
    if !Path::new(FUZZYLITE).exists() {
        eprintln!(
            "SKIPPED: {FUZZYLITE} not found; install FuzzyLite's binary with \
             `apt-get install -y fuzzylite` to run this test"
        );
        return;
    }
    let dir = dir();
    let spec = type1_centroid_spec(&dir);
    let fll = dir.join("flc_rt_type1.fll");
    let fzl = env!("CARGO_BIN_EXE_fzl");
    let out = Command::new(fzl)
        .args(["export", spec.to_str().unwrap(), "--to", "fll", "--out", fll.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // A type-1 spec with centroid type reduction exports without warnings.
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");

    let xs = inputs();
    let mut csv = String::from("d_rt,theta_rt\n");
    for (d, t) in &xs {
        csv.push_str(&format!("{d},{t}\n"));
    }
    let ours: Vec<(f64, f64)> = run(fzl, &["eval", spec.to_str().unwrap(), "--csv"], &csv)
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (f[2], f[3])
        })
        .collect();
    assert_eq!(ours.len(), xs.len());

    let theirs = fuzzylite(&fll, &xs);
    let exact = max_difference(&ours, &theirs);
    eprintln!("max |fzl - fuzzylite| over {} inputs, widened output range: {exact:e}", xs.len());
    assert!(exact < 1e-6, "fzl and FuzzyLite differ by {exact}");

    // The same engine with each output's range the plain universe [0, 0.5]:
    // FuzzyLite's midpoint rule and our end-point samples then differ by
    // O(h), more than the tolerance: the widening is what makes them agree.
    let text = std::fs::read_to_string(&fll).unwrap();
    let widened = text.lines().filter(|l| l.starts_with("  range: -0.0000125")).count();
    assert_eq!(widened, 2, "both outputs' ranges are widened by half a step");
    let plain: String = text
        .lines()
        .map(|l| if l.starts_with("  range: -0.0000125") { "  range: 0 0.5" } else { l })
        .collect::<Vec<_>>()
        .join("\n");
    let plain_fll = dir.join("flc_rt_type1_plain.fll");
    std::fs::write(&plain_fll, plain + "\n").unwrap();
    let midpoint = max_difference(&ours, &fuzzylite(&plain_fll, &xs));
    eprintln!("max |fzl - fuzzylite| with the plain universe as range: {midpoint:e}");
    assert!(midpoint > 1e-6 && midpoint < 1e-4, "plain-range difference {midpoint}");
}

//! The `fzl` binary: `check`, `eval` (name=value, `--csv`, `--interval`) and `plot`.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// A type-1 spec simple enough to evaluate by hand.
///
/// Output centroids: `L = tri(0, 0.25, 0.5)` sampled on 101 points of
/// [0, 1] is symmetric about 0.25, so its centroid is 0.25; `H` likewise
/// 0.75. Type-1 sets make every interval degenerate, so centre-of-sets is
/// the weighted mean of the centroids by the firing strengths
/// `N(e) = (1 - e) / 2`, `P(e) = (1 + e) / 2`:
///
/// - e = 0.5: N = 0.25, P = 0.75 → u = 0.25·0.25 + 0.75·0.75 = 0.625;
/// - e = -1: N = 1, P = 0 → u = 0.25;
/// - e = 0: N = P = 0.5 → u = 0.5.
const TINY: &str = "controller tiny {
    input e [-1, 1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
    output u [0, 1] { L = tri(0, 0.25, 0.5); H = tri(0.5, 0.75, 1); }
    rules { if e is N then u is L; if e is P then u is H; }
}
";

/// An IT2 spec with two inputs and two outputs.
const IT2: &str = "controller two {
    input a [0, 1] { S = tri(0, 0, 1) lower tri(0, 0, 0.8) height 0.7; B = tri(0, 1, 1) lower tri(0.2, 1, 1) height 0.7; }
    input b [0, 1] { S = trap(0, 0, 0.2, 1); B = trap(0, 0.8, 1, 1); }
    output x [0, 1] { L = tri(0, 0, 0.6) lower tri(0, 0, 0.4); H = tri(0.4, 1, 1) lower tri(0.6, 1, 1); }
    output y [0, 1] { L = tri(0, 0, 0.6); H = tri(0.4, 1, 1); }
    rules (a, b) -> (x, y) {
           S    B
        S  L/L  L/H
        B  H/L  H/H
    }
}
";

fn write(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fzl-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write spec");
    path
}

fn fzl(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fzl"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run fzl");
    child.stdin.take().expect("stdin").write_all(stdin.as_bytes()).expect("write stdin");
    child.wait_with_output().expect("fzl output")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// `name=value` lines → values.
fn values(stdout: &str) -> Vec<(String, f64)> {
    stdout
        .lines()
        .map(|l| {
            let (n, v) = l.split_once('=').expect("name=value");
            (n.to_string(), v.parse().expect("number"))
        })
        .collect()
}

#[test]
fn check_good_and_bad_files() {
    let good = write("good.fzl", TINY);
    let out = fzl(&["check", good.to_str().expect("path")], "");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("good.fzl: ok"));

    let bad = write("bad.fzl", &TINY.replace("u is H", "u is HH"));
    let out = fzl(&["check", good.to_str().expect("path"), bad.to_str().expect("path")], "");
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains("bad.fzl:4:56: error: unknown term `HH` of output `u`"), "{err}");
    assert!(err.contains("= help: did you mean `H`? (terms of `u`: L, H)"), "{err}");
    assert!(err.contains("is invalid: 1 error"), "{err}");
}

#[test]
fn check_warnings_go_to_stderr_and_still_succeed() {
    let path = write("warn.fzl", &TINY.replace("H = tri", "M = tri(0, 0.5, 1); H = tri"));
    let out = fzl(&["check", path.to_str().expect("path")], "");
    assert_eq!(out.status.code(), Some(0));
    assert!(text(&out.stderr).contains("warning: term `M` of output `u` is not used"));
}

#[test]
fn unreadable_files_and_usage_errors() {
    let out = fzl(&["check", "/nonexistent/x.fzl"], "");
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("cannot read `/nonexistent/x.fzl`"));
    assert_eq!(fzl(&[], "").status.code(), Some(2));
    assert_eq!(fzl(&["frobnicate"], "").status.code(), Some(2));
    assert_eq!(fzl(&["check"], "").status.code(), Some(2));
    let out = fzl(&["eval", "/nonexistent/x.fzl", "e=1"], "");
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn eval_name_value_matches_hand_computed() {
    let path = write("tiny.fzl", TINY);
    let p = path.to_str().expect("path");
    for (e, expected) in [("0.5", 0.625), ("-1", 0.25), ("0", 0.5)] {
        let out = fzl(&["eval", p, &format!("e={e}")], "");
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let v = values(&text(&out.stdout));
        assert_eq!(v.len(), 1);
        assert_eq!(v[0].0, "u");
        assert!((v[0].1 - expected).abs() < 1e-12, "e={e}: {} != {expected}", v[0].1);
    }
}

#[test]
fn eval_rejects_unknown_and_missing_inputs() {
    let path = write("tiny2.fzl", TINY);
    let p = path.to_str().expect("path");
    let out = fzl(&["eval", p, "x=1"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("unknown input `x` (inputs: e)"));
    let out = fzl(&["eval", p], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("missing value for input `e`"));
    let out = fzl(&["eval", p, "e=abc"], "");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn eval_interval_prints_both_ends() {
    let path = write("it2.fzl", IT2);
    let p = path.to_str().expect("path");
    let out = fzl(&["eval", p, "--interval", "b=0.3", "a=0.6"], "");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v = values(&text(&out.stdout));
    let names: Vec<&str> = v.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["x", "y", "x_yl", "x_yr", "y_yl", "y_yr"]);
    let (x, yl, yr) = (v[0].1, v[2].1, v[3].1);
    assert!(yl < yr, "an IT2 output has a proper interval: [{yl}, {yr}]");
    assert!((x - (yl + yr) / 2.0).abs() < 1e-12);
}

#[test]
fn eval_csv_round_trip() {
    let path = write("csv.fzl", IT2);
    let p = path.to_str().expect("path");
    // Columns in a different order than declared.
    let input = "b,a\n0.3,0.6\n1,0\n\n0,1\n";
    let out = fzl(&["eval", p, "--csv", "--interval"], input);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let mut lines = stdout.lines();
    assert_eq!(lines.next(), Some("b,a,x,y,x_yl,x_yr,y_yl,y_yr"));
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|f| f.parse().expect("number")).collect()).collect();
    assert_eq!(rows.len(), 3);
    for (row, (b, a)) in rows.iter().zip([("0.3", "0.6"), ("1", "0"), ("0", "1")]) {
        assert_eq!((row[0], row[1]), (b.parse().expect("b"), a.parse().expect("a")));
        // The same numbers as the name=value form, to the last bit.
        let single = fzl(&["eval", p, "--interval", &format!("a={a}"), &format!("b={b}")], "");
        let v: Vec<f64> = values(&text(&single.stdout)).into_iter().map(|(_, x)| x).collect();
        assert_eq!(&row[2..], &v[..]);
    }
    let out = fzl(&["eval", p, "--csv"], "a,c\n1,2\n");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("unknown input `c`"));
}

#[test]
fn plot_writes_one_svg_per_variable() {
    let spec = write("plot_two.fzl", IT2);
    let out = std::env::temp_dir().join(format!("fzl-plot-{}", std::process::id()));
    let o = fzl(
        &["plot", spec.to_str().expect("utf-8 path"), "--out", out.to_str().expect("utf-8")],
        "",
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let listed: Vec<String> = text(&o.stdout).lines().map(str::to_string).collect();
    assert_eq!(listed.len(), 4, "{listed:?}"); // inputs a, b and outputs x, y
    for (name, terms) in [("two_a", ["S", "B"]), ("two_x", ["L", "H"])] {
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).expect("svg written");
        assert!(svg.starts_with("<svg"), "{name}: not an SVG");
        for t in terms {
            // The legend gives each term's definition as written.
            assert!(svg.contains(&format!("{t} = ")), "{name}: no legend entry for {t}");
        }
    }
    // A bad spec is reported, not plotted.
    let bad = write("plot_bad.fzl", "controller x { input a [0, 1] { S = tri(0, 2, 1); } }");
    let o = fzl(&["plot", bad.to_str().expect("utf-8")], "");
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("plot_bad.fzl:1:"), "{}", text(&o.stderr));
}

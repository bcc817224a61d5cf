//! `fzl export --to fll` checked by FuzzyLite itself: the type-1 twin of
//! `specs/flc_rt.fzl` (centroid type reduction, 20,000 points, both
//! samplings) and variants of the tipper `specs/examples/tipper_t1.fzl`
//! (`or`, hedges, `not`, every s-norm and defuzzifier, a threshold) are
//! exported, FuzzyLite's own `fuzzylite` binary (Debian package `fuzzylite`)
//! evaluates them on random inputs, and its outputs must equal
//! `fzl eval --csv`'s to 1e-6.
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

/// FuzzyLite's outputs for `fll` on `rows` of inputs named `names`.
fn fuzzylite_rows(fll: &Path, names: &[&str], rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let fld = fll.with_extension("fld");
    let mut data = names.join(" ") + "\n";
    for r in rows {
        data.push_str(&r.iter().map(f64::to_string).collect::<Vec<_>>().join(" "));
        data.push('\n');
    }
    std::fs::write(&fld, data).unwrap();
    let out = run(
        FUZZYLITE,
        &[
            "-i",
            fll.to_str().unwrap(),
            "-of",
            "fld",
            "-d",
            fld.to_str().unwrap(),
            "-decimals",
            "12",
        ],
        "",
    );
    let rows: Vec<Vec<f64>> = out
        .lines()
        .skip(1)
        .map(|l| l.split_whitespace().skip(names.len()).map(|x| x.parse().unwrap()).collect())
        .collect();
    rows
}

/// `fzl eval --csv`'s outputs for `spec` on `rows` of inputs named `names`.
fn fzl_rows(spec: &Path, names: &[&str], rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut csv = names.join(",") + "\n";
    for r in rows {
        csv.push_str(&r.iter().map(f64::to_string).collect::<Vec<_>>().join(","));
        csv.push('\n');
    }
    run(env!("CARGO_BIN_EXE_fzl"), &["eval", spec.to_str().unwrap(), "--csv"], &csv)
        .lines()
        .skip(1)
        .map(|l| l.split(',').skip(names.len()).map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// `spec` exported to FLL next to it (no warnings expected).
fn export_fll(spec: &Path) -> PathBuf {
    let fll = spec.with_extension("fll");
    let out = Command::new(env!("CARGO_BIN_EXE_fzl"))
        .args(["export", spec.to_str().unwrap(), "--to", "fll", "--out", fll.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "", "{}", spec.display());
    fll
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

    // With `sampling = midpoint` the spec samples as FuzzyLite does: the
    // export keeps the universe as the range, and the two agree.
    let text = std::fs::read_to_string(&spec).unwrap();
    let mid = dir.join("flc_rt_type1_midpoint.fzl");
    std::fs::write(
        &mid,
        text.replace(
            "type_reduction = centroid;",
            "type_reduction = centroid;\n    sampling = midpoint;",
        ),
    )
    .unwrap();
    let mid_fll = export_fll(&mid);
    let mid_text = std::fs::read_to_string(&mid_fll).unwrap();
    assert_eq!(mid_text.matches("  range: 0 0.5\n").count(), 2, "{mid_text}");
    let names = ["d_rt", "theta_rt"];
    let rows: Vec<Vec<f64>> = xs.iter().map(|&(d, t)| vec![d, t]).collect();
    let (ours, theirs) = (fzl_rows(&mid, &names, &rows), fuzzylite_rows(&mid_fll, &names, &rows));
    let diff = ours
        .iter()
        .flatten()
        .zip(theirs.iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!("max |fzl - fuzzylite| with sampling = midpoint: {diff:e}");
    assert_eq!(ours.len(), theirs.len());
    assert!(diff < 1e-6, "sampling = midpoint: fzl and FuzzyLite differ by {diff}");
}

#[test]
fn fuzzylite_evaluates_exported_or_not_hedges_snorms_and_defuzzifiers_as_fzl_does() {
    if !Path::new(FUZZYLITE).exists() {
        eprintln!("SKIPPED: {FUZZYLITE} not found (`apt-get install -y fuzzylite`)");
        return;
    }
    let dir = dir();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs/examples/tipper_t1.fzl");
    let base = std::fs::read_to_string(path).unwrap();
    let rule = "if service is good then tip is average;";
    assert!(base.contains(rule) && base.contains("or = max;"), "the tipper changed");
    let names = ["service", "food"];
    let mut state = 5;
    let rows: Vec<Vec<f64>> = (0..300)
        .map(|_| vec![uniform(&mut state, 0.0, 10.0), uniform(&mut state, 0.0, 10.0)])
        .collect();
    let variants = [
        (
            "max",
            "centroid",
            "1e-6",
            "if service is very good and food is not somewhat rancid then tip is average;",
        ),
        (
            "probabilistic",
            "bisector",
            "0.2",
            "if (service is extremely good or food is seldom delicious) and service is not poor then tip is average;",
        ),
        (
            "bounded",
            "mean_of_maximum",
            "1e-6",
            "if service is not very good or food is rancid then tip is average;",
        ),
        ("max", "smallest_of_maximum", "0.1", rule),
        (
            "probabilistic",
            "largest_of_maximum",
            "1e-6",
            "if service is seldom good then tip is average;",
        ),
    ];
    for (k, (or, defuzzifier, threshold, rule_text)) in variants.iter().enumerate() {
        let text = base
            .replace("or = max;", &format!("or = {or};"))
            .replace("defuzzifier = centroid;", &format!("defuzzifier = {defuzzifier};"))
            .replace(
                "activation_threshold = 1e-6;",
                &format!("activation_threshold = {threshold};"),
            )
            .replace(rule, rule_text);
        let spec = dir.join(format!("tipper_{k}.fzl"));
        std::fs::write(&spec, text).unwrap();
        let fll = export_fll(&spec);
        let (ours, theirs) = (fzl_rows(&spec, &names, &rows), fuzzylite_rows(&fll, &names, &rows));
        assert_eq!(ours.len(), rows.len());
        assert_eq!(theirs.len(), rows.len());
        let diff = ours
            .iter()
            .flatten()
            .zip(theirs.iter().flatten())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "{or}, {defuzzifier}, threshold {threshold}, `{rule_text}`: max difference {diff:e}"
        );
        assert!(diff < 1e-6, "variant {k}: fzl and FuzzyLite differ by {diff}");
    }
}

#[test]
fn fuzzylite_evaluates_exported_discrete_terms_as_fzl_does() {
    if !Path::new(FUZZYLITE).exists() {
        eprintln!("SKIPPED: {FUZZYLITE} not found (`apt-get install -y fuzzylite`)");
        return;
    }
    let dir = dir();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs/examples/tipper_t1.fzl");
    let base = std::fs::read_to_string(path).unwrap();
    // Discrete terms on both inputs and the output. `rancid` and
    // `delicious` rely on FuzzyLite's constant extension beyond the first
    // and last point (1 on [0, 1) and on (9, 10]); `average` has a height.
    let replacements = [
        ("good = gauss(5, 1.5);", "good = discrete((2, 0), (4, 0.7), (5, 1), (6, 0.7), (8, 0));"),
        ("rancid = trap(0, 0, 1, 3);", "rancid = discrete((1, 1), (3, 0));"),
        ("delicious = trap(7, 9, 10, 10);", "delicious = discrete((7, 0), (8, 0.6), (9, 1));"),
        (
            "average = tri(10, 15, 20);",
            "average = discrete((10, 0), (12, 0.5), (15, 1), (17.5, 0.25), (20, 0)) height 0.8;",
        ),
    ];
    let mut text = base.clone();
    for (old, new) in replacements {
        assert!(text.contains(old), "the tipper changed: `{old}`");
        text = text.replace(old, new);
    }
    let spec = dir.join("tipper_discrete.fzl");
    std::fs::write(&spec, text).unwrap();
    let fll = export_fll(&spec);
    let fll_text = std::fs::read_to_string(&fll).unwrap();
    for term in [
        "term: rancid Discrete 1 1 3 0\n",
        "term: average Discrete 10 0 12 0.5 15 1 17.5 0.25 20 0 0.8\n",
    ] {
        assert!(fll_text.contains(term), "`{term}` not in\n{fll_text}");
    }
    let names = ["service", "food"];
    let mut state = 17;
    // The points themselves, both ends and beyond the end points, and
    // random inputs.
    let mut rows: Vec<Vec<f64>> = [0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 7.0, 8.0, 9.0, 9.5, 10.0]
        .iter()
        .flat_map(|&a| [vec![a, 5.0], vec![5.0, a], vec![a, a]])
        .collect();
    rows.extend(
        (0..300).map(|_| vec![uniform(&mut state, 0.0, 10.0), uniform(&mut state, 0.0, 10.0)]),
    );
    let (ours, theirs) = (fzl_rows(&spec, &names, &rows), fuzzylite_rows(&fll, &names, &rows));
    assert_eq!(ours.len(), rows.len());
    assert_eq!(theirs.len(), rows.len());
    let diff = ours
        .iter()
        .flatten()
        .zip(theirs.iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!("discrete terms: max |fzl - fuzzylite| over {} inputs: {diff:e}", rows.len());
    assert!(diff < 1e-6, "fzl and FuzzyLite differ by {diff}");
}

#[test]
fn fuzzylite_evaluates_exported_binary_terms_as_fzl_does() {
    if !Path::new(FUZZYLITE).exists() {
        eprintln!("SKIPPED: {FUZZYLITE} not found (`apt-get install -y fuzzylite`)");
        return;
    }
    let dir = dir();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../specs/examples/tipper_t1.fzl");
    let base = std::fs::read_to_string(path).unwrap();
    // A falling edge (1 for food ≤ 2) and a rising one with a height (0.9
    // for food ≥ 7.5), its direction far beyond the range: only its side
    // of `start` matters.
    let replacements = [
        ("rancid = trap(0, 0, 1, 3);", "rancid = binary(2, 0);"),
        ("delicious = trap(7, 9, 10, 10);", "delicious = binary(7.5, 100) height 0.9;"),
    ];
    let mut text = base.clone();
    for (old, new) in replacements {
        assert!(text.contains(old), "the tipper changed: `{old}`");
        text = text.replace(old, new);
    }
    let spec = dir.join("tipper_binary.fzl");
    std::fs::write(&spec, text).unwrap();
    let fll = export_fll(&spec);
    let fll_text = std::fs::read_to_string(&fll).unwrap();
    for term in ["term: rancid Binary 2 0\n", "term: delicious Binary 7.5 100 0.9\n"] {
        assert!(fll_text.contains(term), "`{term}` not in\n{fll_text}");
    }
    let names = ["service", "food"];
    let mut state = 23;
    // The edges themselves and 10⁻³ to either side (FuzzyLite's tolerance
    // is 10⁻⁶: it and the exact comparison agree there), and random inputs.
    let mut rows: Vec<Vec<f64>> = [0.0, 1.999, 2.0, 2.001, 5.0, 7.499, 7.5, 7.501, 10.0]
        .iter()
        .flat_map(|&a| [vec![5.0, a], vec![2.0, a], vec![8.0, a]])
        .collect();
    rows.extend(
        (0..300).map(|_| vec![uniform(&mut state, 0.0, 10.0), uniform(&mut state, 0.0, 10.0)]),
    );
    let (ours, theirs) = (fzl_rows(&spec, &names, &rows), fuzzylite_rows(&fll, &names, &rows));
    assert_eq!(ours.len(), rows.len());
    assert_eq!(theirs.len(), rows.len());
    let diff = ours
        .iter()
        .flatten()
        .zip(theirs.iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!("binary terms: max |fzl - fuzzylite| over {} inputs: {diff:e}", rows.len());
    assert!(diff < 1e-6, "fzl and FuzzyLite differ by {diff}");
    // The edges matter: without them the outputs differ at the edge inputs.
    let plain = fzl_rows(Path::new(path), &names, &rows);
    let moved = plain
        .iter()
        .flatten()
        .zip(ours.iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved > 1e-3, "the binary terms changed nothing ({moved})");
}

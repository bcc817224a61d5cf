//! `fzl fmt`: idempotence and comment preservation as properties over the
//! repo's specs and whitespace variations of them, bit-identical evaluation
//! of the formatted spec, the layout rules on a hand-written case, and
//! `--check`.
#![allow(clippy::unwrap_used)]

use std::path::PathBuf;
use std::process::Command;

use fuzzy_dsl::Spec;
use fuzzy_dsl::format::format;
use proptest::prelude::*;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// Every `.fzl` in the repo's `specs/` (with `specs/examples/`),
/// `examples/specs/` and `docs/shapes/`, and the test data here.
fn repo_specs() -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    let mut dirs = vec![
        PathBuf::from(ROOT).join("specs"),
        PathBuf::from(ROOT).join("examples/specs"),
        PathBuf::from(ROOT).join("docs/shapes"),
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data"),
    ];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "fzl") {
                let text = std::fs::read_to_string(&p).unwrap();
                out.push((p, text));
            }
        }
    }
    out.sort();
    assert!(out.len() >= 8, "found {} specs", out.len());
    out
}

/// The comments of a source, in order, by an independent scan (the
/// language has no strings, so `//` and `/*` always start a comment).
fn comments(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = src;
    while let Some(i) = rest.find(['/']) {
        let tail = &rest[i..];
        if tail.starts_with("//") {
            let end = tail.find('\n').unwrap_or(tail.len());
            out.push(tail[..end].trim_end().to_string());
            rest = &tail[end..];
        } else if tail.starts_with("/*") {
            let end = tail.find("*/").map_or(tail.len(), |e| e + 2);
            out.push(tail[..end].to_string());
            rest = &tail[end..];
        } else {
            rest = &tail[1..];
        }
    }
    out
}

/// Evaluations of both specs agree bit for bit on the universes' corners,
/// centres and a deterministic spread of points.
fn assert_same_eval(a: &Spec, b: &Spec, what: &str) {
    let unis: Vec<(f64, f64)> =
        a.model().inputs.iter().map(|v| (v.universe.lo, v.universe.hi)).collect();
    for k in 0..300u64 {
        let x: Vec<f64> = unis
            .iter()
            .enumerate()
            .map(|(i, (lo, hi))| {
                let t = ((k * 7919 + i as u64 * 104_729) % 1000) as f64 / 999.0;
                if k < 3 { [*lo, *hi, (lo + hi) / 2.0][k as usize] } else { lo + (hi - lo) * t }
            })
            .collect();
        let (ya, yb) = (a.eval_interval(&x).unwrap(), b.eval_interval(&x).unwrap());
        for (p, q) in ya.iter().zip(&yb) {
            assert_eq!(
                (p.lo.to_bits(), p.hi.to_bits()),
                (q.lo.to_bits(), q.hi.to_bits()),
                "{what} at {x:?}"
            );
        }
    }
}

#[test]
fn repo_specs_format_idempotently_keep_comments_and_evaluate_the_same() {
    for (path, src) in repo_specs() {
        let what = path.display().to_string();
        let once = format(&src).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(format(&once).unwrap(), once, "{what}: not idempotent");
        assert_eq!(comments(&once), comments(&src), "{what}: comments changed");
        let a = Spec::from_source(&what, &src).unwrap();
        let b = Spec::from_source(&what, &once).unwrap();
        assert_same_eval(&a, &b, &what);
    }
}

/// A whitespace variation of `src`: each whitespace run outside comments
/// replaced by another of the same kind (a run with a newline by one to three
/// newlines and some indentation, others by spaces and tabs).
fn vary(src: &str, choices: &[u8]) -> String {
    let mut out = String::new();
    let mut k = 0;
    let mut chars = src.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        if src[i..].starts_with("//") {
            let end = src[i..].find('\n').map_or(src.len(), |e| i + e);
            out.push_str(&src[i..end]);
            while chars.peek().is_some_and(|&(j, _)| j < end) {
                chars.next();
            }
        } else if c.is_whitespace() {
            let mut newline = c == '\n';
            while let Some(&(_, d)) = chars.peek().filter(|(_, d)| d.is_whitespace()) {
                newline |= d == '\n';
                chars.next();
            }
            let r = choices[k % choices.len()];
            k += 1;
            if newline {
                out.push_str(&"\n".repeat(1 + (r % 3) as usize));
                out.push_str(&" ".repeat((r / 3 % 9) as usize));
            } else {
                out.push_str(["  ", "\t", " ", "   "][(r % 4) as usize]);
            }
        } else {
            out.push(c);
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn variations_format_idempotently_and_evaluate_the_same(
        which in 0usize..64,
        choices in proptest::collection::vec(any::<u8>(), 1..64),
    ) {
        let specs = repo_specs();
        let (path, src) = &specs[which % specs.len()];
        let varied = vary(src, &choices);
        let what = path.display().to_string();
        let once = format(&varied).unwrap();
        prop_assert_eq!(format(&once).unwrap(), once.clone());
        prop_assert_eq!(comments(&once), comments(src));
        let a = Spec::from_source(&what, src).unwrap();
        let b = Spec::from_source(&what, &once).unwrap();
        assert_same_eval(&a, &b, &what);
    }
}

#[test]
fn conditions_keep_or_not_hedges_and_hug_parentheses() {
    let src = "controller c { or = probabilistic; and = product;
        input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
        output y [0, 1] { L = tri(0, 0, 1); }
        rules { if ( x is not very A  or x is\tsomewhat B ) and x is seldom extremely A then y is L; } }";
    let once = format(src).unwrap();
    assert_eq!(
        once,
        "controller c {
    and = product;
    or = probabilistic;

    input x [0, 1] {
        A = tri(0, 0, 1);
        B = tri(0, 1, 1);
    }
    output y [0, 1] {
        L = tri(0, 0, 1);
    }
    rules {
        if (x is not very A or x is somewhat B) and x is seldom extremely A then y is L;
    }
}
"
    );
    assert_eq!(format(&once).unwrap(), once);
}

#[test]
fn layout_rules_on_a_hand_written_spec() {
    let src = "// header
controller c { resolution = 201; // fine
  // the t-norm
  and=product;
  input x [0,1]{A=tri(0,0,1)lower tri(0,0,0.8)height 0.5;B = tri(0, 1, 1);}


  output y [-pi/2, pi / 2] m/s default 0 { L = trap(-pi/2,-pi/2,-1,0); H = trap(0, 1, pi/2, pi/2); }
  rules (x) -> y {
      A   B    // columns
    A L   H
   /* no row B */
  }
  rules { if x is A then y is L   weight 0.5 ; }
} // end
";
    let expected = "// header
controller c {
    // the t-norm
    and = product;
    resolution = 201; // fine

    input x [0, 1] {
        A = tri(0, 0, 1) lower tri(0, 0, 0.8) height 0.5;
        B = tri(0, 1, 1);
    }

    output y [-pi/2, pi / 2] m/s default 0 {
        L = trap(-pi/2, -pi/2, -1, 0);
        H = trap(0, 1, pi/2, pi/2);
    }
    rules (x) -> (y) {
           A  B // columns
        A  L  H
        /* no row B */
    }
    rules {
        if x is A then y is L weight 0.5;
    }
} // end
";
    assert_eq!(format(src).unwrap(), expected);
    assert_eq!(format(expected).unwrap(), expected);
}

#[test]
fn check_prints_a_diff_and_exits_1_and_fmt_rewrites() {
    let dir = std::env::temp_dir().join(format!("fzl-fmt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("t.fzl");
    let src = "controller t { input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
  output y [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
  rules { if x is A then y is L; if x is B then y is H; } }
";
    std::fs::write(&file, src).unwrap();
    let fzl = env!("CARGO_BIN_EXE_fzl");
    let out = Command::new(fzl).args(["fmt", "--check", file.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let diff = String::from_utf8_lossy(&out.stdout);
    assert!(diff.contains("-controller t { input x [0, 1] {"), "{diff}");
    assert!(diff.contains("+        A = tri(0, 0, 1);"), "{diff}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("1 file not formatted"));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), src, "--check changes nothing");
    let out = Command::new(fzl).args(["fmt", file.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), format(src).unwrap());
    let out = Command::new(fzl).args(["fmt", "--check", file.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stdout));
    // A spec that does not parse: a located error, exit 1, file untouched.
    std::fs::write(&file, "controller t { input x [0 1] { } }").unwrap();
    let out = Command::new(fzl).args(["fmt", file.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("t.fzl:1:"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Never a panic: repo specs with a random slice cut out and random text
    /// put in (some still parse and are formatted, the rest are errors).
    #[test]
    fn format_survives_mangled_specs(
        which in 0usize..64,
        at in 0usize..10_000,
        cut in 0usize..40,
        insert in "[ a-z0-9(){};,=/*\\n-]{0,8}",
    ) {
        let specs = repo_specs();
        let src = &specs[which % specs.len()].1;
        let mut at = at % (src.len() + 1);
        while !src.is_char_boundary(at) { at -= 1; }
        let mut end = (at + cut).min(src.len());
        while !src.is_char_boundary(end) { end -= 1; }
        let mangled = format!("{}{insert}{}", &src[..at], &src[end..]);
        if let Ok(once) = format(&mangled) {
            prop_assert_eq!(format(&once).unwrap(), once);
        }
    }
}

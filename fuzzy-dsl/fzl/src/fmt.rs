//! `fzl fmt`: rewrite specs in the canonical layout (`fuzzy_dsl::format`),
//! or with `--check` print a diff for each one that is not and exit 1.

use fuzzy_dsl::format::{FormatError, format};

use crate::cli::FmtArgs;
use crate::{Fail, bad};

/// `fzl fmt`.
pub fn run(args: &FmtArgs) -> Result<(), Fail> {
    let mut unformatted = 0;
    let mut failed = 0;
    for file in &args.files {
        let name = file.display().to_string();
        let source = match std::fs::read_to_string(file) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: cannot read `{name}`: {e}");
                failed += 1;
                continue;
            }
        };
        let formatted = match format(&source) {
            Ok(f) => f,
            Err(FormatError::Syntax(d)) => {
                eprintln!(
                    "{}\n\nerror: `{name}` does not parse: not formatted",
                    d.render(&name, &source)
                );
                failed += 1;
                continue;
            }
            Err(e) => {
                eprintln!("error: {name}: {e}");
                failed += 1;
                continue;
            }
        };
        if formatted == source {
            continue;
        }
        if args.check {
            unformatted += 1;
            print!("{}", diff(&name, &source, &formatted));
        } else {
            std::fs::write(file, &formatted)
                .map_err(|e| bad(format!("cannot write `{name}`: {e}")))?;
            println!("formatted {name}");
        }
    }
    if failed > 0 {
        return Err(Fail(String::new(), 1));
    }
    if unformatted > 0 {
        let s = if unformatted == 1 { "" } else { "s" };
        return Err(Fail(format!("error: {unformatted} file{s} not formatted (run `fzl fmt`)"), 1));
    }
    Ok(())
}

/// A unified-style line diff (`-` old, `+` new, 2 lines of context) by the
/// longest common subsequence of lines.
pub fn diff(name: &str, old: &str, new: &str) -> String {
    let a: Vec<&str> = old.lines().collect();
    let b: Vec<&str> = new.lines().collect();
    // lcs[i][j]: LCS length of a[i..] and b[j..].
    let mut lcs = vec![vec![0u32; b.len() + 1]; a.len() + 1];
    for i in (0..a.len()).rev() {
        for j in (0..b.len()).rev() {
            lcs[i][j] =
                if a[i] == b[j] { lcs[i + 1][j + 1] + 1 } else { lcs[i + 1][j].max(lcs[i][j + 1]) };
        }
    }
    // (tag, line): ' ' same, '-' removed, '+' added.
    let mut ops: Vec<(char, &str)> = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        if i < a.len() && j < b.len() && a[i] == b[j] {
            ops.push((' ', a[i]));
            i += 1;
            j += 1;
        } else if j < b.len() && (i == a.len() || lcs[i][j + 1] >= lcs[i + 1][j]) {
            ops.push(('+', b[j]));
            j += 1;
        } else {
            ops.push(('-', a[i]));
            i += 1;
        }
    }
    let mut out = format!("--- {name}\n+++ {name} (formatted)\n");
    let changed: Vec<usize> = (0..ops.len()).filter(|&k| ops[k].0 != ' ').collect();
    let near = |k: usize| changed.iter().any(|&c| c.abs_diff(k) <= 2);
    let mut gap = false;
    for (k, (tag, line)) in ops.iter().enumerate() {
        if near(k) {
            if gap {
                out.push_str("@@\n");
                gap = false;
            }
            out.push_str(&format!("{tag}{line}\n"));
        } else {
            gap = true;
        }
    }
    out
}

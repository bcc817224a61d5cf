//! `fzl`: check and evaluate `.fzl` interval type-2 fuzzy controller specs.
//!
//! ```text
//! fzl check FILE...                                  validate specs
//! fzl eval FILE [--interval] NAME=VALUE...           evaluate once
//! fzl eval FILE [--interval] --csv < in.csv > out.csv evaluate a CSV
//! fzl plot FILE... [--out DIR]                       SVG of every variable's terms
//! ```
//!
//! Exit codes: 0 success, 1 invalid or unreadable spec (or bad data), 2
//! usage errors (unknown command, unknown or missing input names).

use std::io::{BufRead, Write};
use std::process::ExitCode;

use fuzzy_dsl::{LoadError, Spec, validate};

mod plot;

const USAGE: &str = "usage:
  fzl check FILE...
  fzl eval FILE [--interval] NAME=VALUE...
  fzl eval FILE [--interval] --csv   (CSV with a header of input names on stdin)
  fzl plot FILE... [--out DIR]       (one SVG per variable, default DIR: out/)";

/// A failure: message and exit code.
struct Fail(String, u8);

fn usage(msg: impl Into<String>) -> Fail {
    Fail(format!("error: {}\n{USAGE}", msg.into()), 2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("check") => check(&args[1..]),
        Some("eval") => eval(&args[1..]),
        Some("plot") => plot_cmd(&args[1..]),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(usage(format!("unknown command `{other}`"))),
        None => Err(usage("missing command")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Fail(msg, code)) => {
            if !msg.is_empty() {
                eprintln!("{msg}");
            }
            ExitCode::from(code)
        }
    }
}

fn plot_cmd(args: &[String]) -> Result<(), Fail> {
    let mut dir = std::path::PathBuf::from("out");
    let mut files = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--out" {
            dir = it.next().ok_or_else(|| usage("`--out` needs a directory"))?.into();
        } else {
            files.push(a);
        }
    }
    if files.is_empty() {
        return Err(usage("`fzl plot` needs at least one file"));
    }
    for file in files {
        let spec = load(file)?;
        for path in plot::write_all(&spec, &dir).map_err(|e| Fail(format!("error: {e}"), 1))? {
            println!("{path}");
        }
    }
    Ok(())
}

fn check(files: &[String]) -> Result<(), Fail> {
    if files.is_empty() {
        return Err(usage("`fzl check` needs at least one file"));
    }
    let mut failed = 0;
    for file in files {
        let source = match std::fs::read_to_string(file) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: cannot read `{file}`: {e}");
                failed += 1;
                continue;
            }
        };
        match validate::check(file, &source) {
            Ok(checked) => {
                if !checked.warnings.is_empty() {
                    eprintln!("{}\n", checked.warnings);
                }
                println!("{file}: ok ({} warnings)", checked.warnings.len());
            }
            Err(diags) => {
                let n = diags.errors().count();
                eprintln!("{diags}\n");
                eprintln!("error: `{file}` is invalid: {n} error{}", if n == 1 { "" } else { "s" });
                failed += 1;
            }
        }
    }
    if failed > 0 { Err(Fail(String::new(), 1)) } else { Ok(()) }
}

fn load(file: &str) -> Result<Spec, Fail> {
    match Spec::from_file(file) {
        Ok(spec) => {
            if !spec.warnings().is_empty() {
                eprintln!("{}\n", spec.warnings());
            }
            Ok(spec)
        }
        Err(e @ LoadError::Io { .. }) => Err(Fail(format!("error: {e}"), 1)),
        Err(e) => Err(Fail(format!("{e}\n\nerror: `{file}` is invalid"), 1)),
    }
}

fn eval(args: &[String]) -> Result<(), Fail> {
    let Some(file) = args.first() else {
        return Err(usage("`fzl eval` needs a file"));
    };
    let mut interval = false;
    let mut csv = false;
    let mut pairs = Vec::new();
    for a in &args[1..] {
        match a.as_str() {
            "--interval" => interval = true,
            "--csv" => csv = true,
            s if s.starts_with("--") => return Err(usage(format!("unknown option `{s}`"))),
            s => pairs.push(s),
        }
    }
    if csv && !pairs.is_empty() {
        return Err(usage("`--csv` reads the inputs from stdin: give no NAME=VALUE"));
    }
    let spec = load(file)?;
    let names: Vec<&str> = spec.model().inputs.iter().map(|v| v.name.as_str()).collect();
    if csv {
        return eval_csv(&spec, &names, interval);
    }
    let mut values: Vec<Option<f64>> = vec![None; names.len()];
    for p in pairs {
        let Some((name, value)) = p.split_once('=') else {
            return Err(usage(format!("expected NAME=VALUE, found `{p}`")));
        };
        let i = input_index(&names, name.trim())?;
        if values[i].is_some() {
            return Err(usage(format!("input `{name}` is given twice")));
        }
        let v = value.trim().parse::<f64>();
        values[i] =
            Some(v.map_err(|_| usage(format!("`{value}` is not a number (input `{name}`)")))?);
    }
    let missing: Vec<&str> =
        names.iter().zip(&values).filter(|(_, v)| v.is_none()).map(|(n, _)| *n).collect();
    if !missing.is_empty() {
        return Err(usage(format!("missing value for input {}", quoted(&missing))));
    }
    let x: Vec<f64> = values.into_iter().flatten().collect();
    let mut out = String::new();
    for (name, value) in row(&spec, &x, interval)? {
        out.push_str(&format!("{name}={value}\n"));
    }
    print!("{out}");
    Ok(())
}

fn quoted(names: &[&str]) -> String {
    names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
}

fn input_index(names: &[&str], name: &str) -> Result<usize, Fail> {
    names
        .iter()
        .position(|n| *n == name)
        .ok_or_else(|| usage(format!("unknown input `{name}` (inputs: {})", names.join(", "))))
}

/// The output columns for one evaluation: outputs, then `_yl`/`_yr` pairs.
fn row(spec: &Spec, x: &[f64], interval: bool) -> Result<Vec<(String, f64)>, Fail> {
    let outputs = &spec.model().outputs;
    let err = |e: fuzzy_dsl::EvalError| Fail(format!("error: {e}"), 1);
    let y = spec.eval(x).map_err(err)?;
    let mut cols: Vec<(String, f64)> =
        outputs.iter().zip(&y).map(|(o, v)| (o.name.clone(), *v)).collect();
    if interval {
        let iv = spec.eval_interval(x).map_err(err)?;
        for (o, i) in outputs.iter().zip(&iv) {
            cols.push((format!("{}_yl", o.name), i.lo));
            cols.push((format!("{}_yr", o.name), i.hi));
        }
    }
    Ok(cols)
}

fn eval_csv(spec: &Spec, names: &[&str], interval: bool) -> Result<(), Fail> {
    let stdin = std::io::stdin();
    let mut lines = stdin.lock().lines().enumerate();
    let io = |e: std::io::Error| Fail(format!("error: cannot read stdin: {e}"), 1);
    let header = loop {
        match lines.next() {
            Some((_, line)) => {
                let line = line.map_err(io)?;
                if !line.trim().is_empty() {
                    break line;
                }
            }
            None => return Err(usage("empty CSV: expected a header of input names")),
        }
    };
    let columns: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut index = Vec::new();
    for c in &columns {
        let i = input_index(names, c)?;
        if index.contains(&i) {
            return Err(usage(format!("column `{c}` is given twice")));
        }
        index.push(i);
    }
    let missing: Vec<&str> =
        names.iter().enumerate().filter(|(i, _)| !index.contains(i)).map(|(_, n)| *n).collect();
    if !missing.is_empty() {
        return Err(usage(format!("missing CSV column for input {}", quoted(&missing))));
    }
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let mut header_out: Vec<String> = columns.iter().map(|c| c.to_string()).collect();
    let probe = row(spec, &vec![f64::NAN; names.len()], interval)?;
    header_out.extend(probe.into_iter().map(|(n, _)| n));
    let write_err = |e: std::io::Error| Fail(format!("error: cannot write stdout: {e}"), 1);
    writeln!(out, "{}", header_out.join(",")).map_err(write_err)?;
    for (k, line) in lines {
        let line = line.map_err(io)?;
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != columns.len() {
            let msg = format!(
                "error: CSV line {}: {} fields for {} columns",
                k + 1,
                fields.len(),
                columns.len()
            );
            return Err(Fail(msg, 1));
        }
        let mut x = vec![0.0; names.len()];
        for (f, &i) in fields.iter().zip(&index) {
            x[i] = f.parse().map_err(|_| {
                Fail(format!("error: CSV line {}: `{f}` is not a number", k + 1), 1)
            })?;
        }
        let mut cells: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
        cells.extend(row(spec, &x, interval)?.into_iter().map(|(_, v)| v.to_string()));
        writeln!(out, "{}", cells.join(",")).map_err(write_err)?;
    }
    out.flush().map_err(write_err)
}

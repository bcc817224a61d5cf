//! One function per subcommand: parse what clap could not, call the library,
//! print.

use std::io::{BufRead, Write};

use fuzzy_dsl::interop::{self, ExportOptions, MfChoice};
use fuzzy_dsl::{Spec, validate, view};

use crate::cli::{CheckArgs, EvalArgs, ExportArgs, Format, ImportArgs, Mfs, PlotArgs, TableArgs};
use crate::{Fail, bad, load, usage};

/// `fzl check`.
pub fn check(args: &CheckArgs) -> Result<(), Fail> {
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
        match validate::check(&name, &source) {
            Ok(checked) => {
                if !checked.warnings.is_empty() {
                    eprintln!("{}\n", checked.warnings);
                }
                println!("{name}: ok ({} warnings)", checked.warnings.len());
            }
            Err(diags) => {
                let n = diags.errors().count();
                eprintln!("{diags}\n");
                eprintln!("error: `{name}` is invalid: {n} error{}", if n == 1 { "" } else { "s" });
                failed += 1;
            }
        }
    }
    if failed > 0 { Err(Fail(String::new(), 1)) } else { Ok(()) }
}

/// `fzl eval`.
pub fn eval(args: &EvalArgs) -> Result<(), Fail> {
    let spec = load(&args.file)?;
    let names: Vec<&str> = spec.model().inputs.iter().map(|v| v.name.as_str()).collect();
    if args.csv {
        return eval_csv(&spec, &names, args.interval);
    }
    let x = assign(&names, &args.values, true)?;
    let x: Vec<f64> = x.into_iter().flatten().collect();
    let cols = row(&spec, &x, args.interval)?;
    if args.json {
        println!("{}", json(&spec, &cols, args.interval));
        return Ok(());
    }
    let mut out = String::new();
    for (name, value) in cols {
        out.push_str(&format!("{name}={value}\n"));
    }
    print!("{out}");
    Ok(())
}

/// `NAME=VALUE` pairs → one value per input (all required if `all`).
pub fn assign(names: &[&str], pairs: &[String], all: bool) -> Result<Vec<Option<f64>>, Fail> {
    let mut values: Vec<Option<f64>> = vec![None; names.len()];
    for p in pairs {
        let Some((name, value)) = p.split_once('=') else {
            return Err(usage(format!("expected NAME=VALUE, found `{p}`")));
        };
        let i = input_index(names, name.trim())?;
        if values[i].is_some() {
            return Err(usage(format!("input `{name}` is given twice")));
        }
        let v = value.trim().parse::<f64>();
        values[i] =
            Some(v.map_err(|_| usage(format!("`{value}` is not a number (input `{name}`)")))?);
    }
    let missing: Vec<&str> =
        names.iter().zip(&values).filter(|(_, v)| v.is_none()).map(|(n, _)| *n).collect();
    if all && !missing.is_empty() {
        return Err(usage(format!("missing value for input {}", quoted(&missing))));
    }
    Ok(values)
}

/// `{"outputs": {name: y}, "intervals": {name: [yl, yr]}}` (intervals only
/// with `--interval`).
fn json(spec: &Spec, cols: &[(String, f64)], interval: bool) -> String {
    let n = spec.model().outputs.len();
    let mut outputs = serde_json::Map::new();
    for (name, y) in &cols[..n] {
        outputs.insert(name.clone(), number(*y));
    }
    let mut obj = serde_json::Map::new();
    obj.insert("outputs".into(), outputs.into());
    if interval {
        let mut intervals = serde_json::Map::new();
        for (o, pair) in spec.model().outputs.iter().zip(cols[n..].chunks(2)) {
            let ends = pair.iter().map(|(_, v)| number(*v)).collect::<Vec<_>>();
            intervals.insert(o.name.clone(), ends.into());
        }
        obj.insert("intervals".into(), intervals.into());
    }
    serde_json::Value::Object(obj).to_string()
}

/// A finite number (outputs are never NaN or infinite: see `Spec`).
fn number(x: f64) -> serde_json::Value {
    serde_json::Number::from_f64(x).map_or(serde_json::Value::Null, serde_json::Value::Number)
}

fn quoted(names: &[&str]) -> String {
    names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
}

/// The index of an input, or a usage error listing the inputs.
pub fn input_index(names: &[&str], name: &str) -> Result<usize, Fail> {
    names
        .iter()
        .position(|n| *n == name)
        .ok_or_else(|| usage(format!("unknown input `{name}` (inputs: {})", names.join(", "))))
}

/// The output columns for one evaluation: outputs, then `_yl`/`_yr` pairs.
fn row(spec: &Spec, x: &[f64], interval: bool) -> Result<Vec<(String, f64)>, Fail> {
    let outputs = &spec.model().outputs;
    let iv = spec.eval_interval(x).map_err(bad)?;
    let mut cols: Vec<(String, f64)> =
        outputs.iter().zip(&iv).map(|(o, v)| (o.name.clone(), v.midpoint())).collect();
    if interval {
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
    let io = |e: std::io::Error| bad(format!("cannot read stdin: {e}"));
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
    let write_err = |e: std::io::Error| bad(format!("cannot write stdout: {e}"));
    writeln!(out, "{}", header_out.join(",")).map_err(write_err)?;
    for (k, line) in lines {
        let line = line.map_err(io)?;
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != columns.len() {
            return Err(bad(format!(
                "CSV line {}: {} fields for {} columns",
                k + 1,
                fields.len(),
                columns.len()
            )));
        }
        let mut x = vec![0.0; names.len()];
        for (f, &i) in fields.iter().zip(&index) {
            x[i] =
                f.parse().map_err(|_| bad(format!("CSV line {}: `{f}` is not a number", k + 1)))?;
        }
        let mut cells: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
        cells.extend(row(spec, &x, interval)?.into_iter().map(|(_, v)| v.to_string()));
        writeln!(out, "{}", cells.join(",")).map_err(write_err)?;
    }
    out.flush().map_err(write_err)
}

/// `fzl plot`.
pub fn plot(args: &PlotArgs) -> Result<(), Fail> {
    for file in &args.files {
        let spec = load(file)?;
        let written = if args.surface {
            crate::surface::write_all(&spec, args)?
        } else {
            crate::plot::write_all(&spec, &args.out).map_err(bad)?
        };
        for path in written {
            println!("{path}");
        }
    }
    Ok(())
}

/// `fzl export`.
pub fn export(args: &ExportArgs) -> Result<(), Fail> {
    let spec = load(&args.file)?;
    let options = ExportOptions {
        mfs: args.mfs.map(|m| match m {
            Mfs::Upper => MfChoice::Upper,
            Mfs::Lower => MfChoice::Lower,
        }),
        tr_as_centroid: args.tr_as_centroid,
    };
    let exported = match args.to {
        Format::Fll => interop::fll::export(spec.model(), options),
        Format::Fcl => interop::fcl::export(spec.model(), options),
    };
    let exported = exported.map_err(|e| bad(format!("{}: {e}", args.file.display())))?;
    for w in &exported.warnings {
        eprintln!("warning: {}: {w}", args.file.display());
    }
    match &args.out {
        Some(path) => std::fs::write(path, &exported.text)
            .map_err(|e| bad(format!("cannot write `{}`: {e}", path.display()))),
        None => {
            print!("{}", exported.text);
            Ok(())
        }
    }
}

/// `fzl table`.
pub fn table(args: &TableArgs) -> Result<(), Fail> {
    let spec = load(&args.file)?;
    let style = if args.markdown { view::table::Style::Markdown } else { view::table::Style::Text };
    print!("{}", view::table::render(spec.model(), style));
    Ok(())
}

/// `fzl import`.
pub fn import(args: &ImportArgs) -> Result<(), Fail> {
    let name = args.file.display().to_string();
    let fll = std::fs::read_to_string(&args.file)
        .map_err(|e| bad(format!("cannot read `{name}`: {e}")))?;
    let imported = match interop::fll_import::import(&fll) {
        Ok(i) => i,
        Err(interop::fll_import::ImportError::Invalid(d)) => {
            return Err(Fail(format!("{d}\n\nerror: `{name}` converts to an invalid spec"), 1));
        }
        Err(e) => return Err(bad(format!("{name}:{e}"))),
    };
    for w in &imported.warnings {
        eprintln!("warning: {name}: {w}");
    }
    match &args.out {
        Some(path) => std::fs::write(path, &imported.fzl)
            .map_err(|e| bad(format!("cannot write `{}`: {e}", path.display()))),
        None => {
            print!("{}", imported.fzl);
            Ok(())
        }
    }
}

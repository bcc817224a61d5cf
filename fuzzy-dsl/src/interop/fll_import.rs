//! Import of a FuzzyLite (FLL) engine as a type-1 `.fzl` spec, for the part
//! of FLL the language expresses today:
//!
//! - `InputVariable` / `OutputVariable` with `range`, and terms
//!   `Triangle a b c`, `Trapezoid a b c d`, `Gaussian mean sigma`, each with
//!   FuzzyLite's optional trailing height;
//! - one `RuleBlock` whose rules join antecedents with `and` and
//!   consequents with `and`, with an optional `with w` weight;
//!   `conjunction` and `implication` `Minimum` or `AlgebraicProduct` (the
//!   same one: `.fzl` has one t-norm for both; `conjunction: none` takes the
//!   implication's), `activation: General`, `aggregation: Maximum`;
//! - `defuzzifier: Centroid N`, imported as `type_reduction = centroid` with
//!   `resolution = N + 1`: the same step over the same range, sampled at the
//!   `N + 1` interval ends where FuzzyLite takes the `N` midpoints. The two
//!   differ by O(1/N) where an output's aggregated set is non-zero at an end
//!   of its range (the import warns), until the language has
//!   `sampling = midpoint`;
//! - `default: x` as the output's default; `default: nan` becomes the
//!   midpoint of the range, with a warning (a `.fzl` output is always a
//!   number).
//!
//! Everything else is an error located at its FLL line and column: `or`,
//! `not` and hedges in rules, other term kinds (`Bell`, `Sigmoid`, …,
//! Takagi–Sugeno `Constant` / `Linear` / `Function`), other defuzzifiers,
//! activation methods and aggregations, `lock-previous: true`, disabled
//! variables or rule blocks, several rule blocks. The converted text is
//! formatted ([`crate::format`]) and validated; a spec the validator rejects
//! (for example an input range its terms leave partly uncovered) is an
//! [`ImportError::Invalid`] with the diagnostics on the converted text.

use std::fmt::Write;

use crate::diagnostic::Diagnostics;

/// An imported engine.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The `.fzl` text (formatted).
    pub fzl: String,
    /// Where the spec may compute something else than FuzzyLite.
    pub warnings: Vec<String>,
}

/// Why an FLL engine cannot be imported.
#[derive(Debug, Clone, thiserror::Error)]
pub enum ImportError {
    /// A construct the language cannot express (yet).
    #[error("{line}:{col}: {what} is not supported")]
    Unsupported {
        /// 1-based FLL line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// What was found.
        what: String,
    },
    /// Malformed FLL.
    #[error("{line}:{col}: expected {expected}, found `{found}`")]
    Syntax {
        /// 1-based FLL line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// What was expected.
        expected: &'static str,
        /// What was found.
        found: String,
    },
    /// The converted spec does not validate.
    #[error("the converted spec is invalid:\n{0}")]
    Invalid(Diagnostics),
}

#[derive(Default)]
struct Var {
    /// The FLL line declaring it.
    line: usize,
    name: String,
    output: bool,
    range: Option<(String, String)>,
    terms: Vec<String>,
    default: Option<String>,
    resolution: Option<usize>,
}

/// A word of an FLL line with its 1-based column.
fn words(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut rest = line;
    let mut col = 1;
    while let Some(i) = rest.find(|c: char| !c.is_whitespace()) {
        col += rest[..i].chars().count();
        rest = &rest[i..];
        let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
        out.push((col, &rest[..end]));
        col += rest[..end].chars().count();
        rest = &rest[end..];
    }
    out
}

fn is_name(s: &str) -> bool {
    const KEYWORDS: [&str; 13] = [
        "controller",
        "input",
        "output",
        "rules",
        "lower",
        "height",
        "default",
        "if",
        "is",
        "and",
        "then",
        "weight",
        "pi",
    ];
    s.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !KEYWORDS.contains(&s)
}

/// An FLL engine as `.fzl`.
///
/// ```
/// use fuzzy_dsl::interop::fll_import::import;
/// let fll = "Engine: e
/// InputVariable: x
///   range: 0 1
///   term: A Trapezoid 0 0 0.2 1
///   term: B Trapezoid 0 0.8 1 1
/// OutputVariable: y
///   range: 0 1
///   aggregation: Maximum
///   defuzzifier: Centroid 100
///   default: 0.5
///   term: L Triangle 0 0 1
///   term: H Triangle 0 1 1
/// RuleBlock:
///   conjunction: Minimum
///   implication: Minimum
///   activation: General
///   rule: if x is A then y is L
///   rule: if x is B then y is H
/// ";
/// let spec = import(fll).unwrap();
/// assert!(spec.fzl.contains("resolution = 101;"));
/// assert!(spec.fzl.contains("if x is B then y is H;"));
/// let bell = fll.replace("Triangle 0 1 1", "Bell 1 0.2 2");
/// let err = import(&bell).unwrap_err().to_string();
/// assert_eq!(err, "12:11: FLL term kind `Bell` is not supported");
/// ```
pub fn import(fll: &str) -> Result<Imported, ImportError> {
    let mut engine = String::from("imported");
    let mut vars: Vec<Var> = Vec::new();
    let mut rules: Vec<String> = Vec::new();
    let mut conjunction: Option<&str> = None;
    let mut implication: Option<&str> = None;
    let mut blocks = 0;
    let mut in_block = false;
    let mut warnings = Vec::new();
    for (ln, raw) in fll.lines().enumerate() {
        let line = ln + 1;
        let text = raw.split('#').next().unwrap_or("");
        let w = words(text);
        let Some(&(col, key)) = w.first() else { continue };
        let unsupported = |col: usize, what: String| ImportError::Unsupported { line, col, what };
        let syntax = |col: usize, expected: &'static str, found: &str| ImportError::Syntax {
            line,
            col,
            expected,
            found: found.to_string(),
        };
        let arg = |k: usize| w.get(k).copied();
        let number = |k: usize| -> Result<String, ImportError> {
            match arg(k) {
                Some((c, s)) => match s.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(s.to_string()),
                    _ => Err(syntax(c, "a finite number", s)),
                },
                None => Err(syntax(col, "a number", "")),
            }
        };
        let var = vars.last_mut();
        match key {
            "Engine:" => {
                if let Some((c, n)) = arg(1) {
                    if !is_name(n) {
                        return Err(syntax(c, "an engine name usable in .fzl", n));
                    }
                    engine = n.to_string();
                }
            }
            "description:" => {}
            "InputVariable:" | "OutputVariable:" => {
                in_block = false;
                let Some((c, n)) = arg(1) else { return Err(syntax(col, "a variable name", "")) };
                if !is_name(n) {
                    return Err(syntax(c, "a variable name usable in .fzl", n));
                }
                vars.push(Var {
                    name: n.into(),
                    output: key == "OutputVariable:",
                    ..Var::default()
                });
            }
            "RuleBlock:" => {
                blocks += 1;
                if blocks > 1 {
                    return Err(unsupported(col, "a second rule block".into()));
                }
                in_block = true;
            }
            "enabled:" => {
                if arg(1).map(|a| a.1) != Some("true") {
                    return Err(unsupported(col, "a disabled variable or rule block".into()));
                }
            }
            "range:" => {
                let Some(v) = var.filter(|_| !in_block) else {
                    return Err(syntax(col, "`range:` inside a variable", key));
                };
                v.range = Some((number(1)?, number(2)?));
            }
            "lock-range:" => {}
            "lock-previous:" => {
                if arg(1).map(|a| a.1) == Some("true") {
                    return Err(unsupported(
                        col,
                        "`lock-previous: true` (a stateful output)".into(),
                    ));
                }
            }
            "aggregation:" => {
                if let Some((c, a)) = arg(1).filter(|a| a.1 != "Maximum") {
                    return Err(unsupported(c, format!("aggregation `{a}` (only Maximum)")));
                }
            }
            "defuzzifier:" => {
                let Some(v) = var.filter(|v| v.output && !in_block) else {
                    return Err(syntax(col, "`defuzzifier:` inside an output variable", key));
                };
                match arg(1) {
                    Some((_, "Centroid")) => {
                        let n = arg(2).map_or(Ok(100), |(c, s)| match s.parse::<usize>() {
                            Ok(n) if n >= 1 => Ok(n),
                            _ => Err(ImportError::Syntax {
                                line,
                                col: c,
                                expected: "a resolution",
                                found: s.into(),
                            }),
                        })?;
                        v.resolution = Some(n);
                    }
                    Some((c, d)) => {
                        return Err(unsupported(c, format!("defuzzifier `{d}` (only Centroid)")));
                    }
                    None => return Err(syntax(col, "a defuzzifier", "")),
                }
            }
            "default:" => {
                let Some(v) = var.filter(|v| v.output && !in_block) else {
                    return Err(syntax(col, "`default:` inside an output variable", key));
                };
                match arg(1) {
                    Some((_, "nan")) => {
                        warnings.push(format!(
                            "line {line}: `default: nan` of `{}` becomes its range's midpoint",
                            v.name
                        ));
                    }
                    _ => v.default = Some(number(1)?),
                }
            }
            "term:" => {
                let Some(v) = var.filter(|_| !in_block) else {
                    return Err(syntax(col, "`term:` inside a variable", key));
                };
                let Some((c, name)) = arg(1) else { return Err(syntax(col, "a term name", "")) };
                if !is_name(name) {
                    return Err(syntax(c, "a term name usable in .fzl", name));
                }
                let Some((kc, kind)) = arg(2) else { return Err(syntax(col, "a term kind", "")) };
                let (func, n) = match kind {
                    "Triangle" => ("tri", 3),
                    "Trapezoid" => ("trap", 4),
                    "Gaussian" => ("gauss", 2),
                    other => return Err(unsupported(kc, format!("FLL term kind `{other}`"))),
                };
                let params: Vec<String> = (3..3 + n).map(number).collect::<Result<_, _>>()?;
                let mut t = format!("{name} = {func}({})", params.join(", "));
                if w.len() == 3 + n + 1 {
                    t.push_str(&format!(" height {}", number(3 + n)?));
                } else if let Some((c, s)) = arg(3 + n + 1) {
                    return Err(syntax(c, "the end of the term", s));
                }
                v.terms.push(t);
            }
            "conjunction:" | "implication:" => {
                let t = match arg(1) {
                    Some((_, "Minimum")) => "min",
                    Some((_, "AlgebraicProduct")) => "product",
                    Some((_, "none")) if key == "conjunction:" => continue,
                    Some((c, other)) => {
                        return Err(unsupported(
                            c,
                            format!("t-norm `{other}` (Minimum or AlgebraicProduct)"),
                        ));
                    }
                    None => return Err(syntax(col, "a t-norm", "")),
                };
                if key == "conjunction:" {
                    conjunction = Some(t)
                } else {
                    implication = Some(t)
                }
                if let (Some(a), Some(b)) = (conjunction, implication)
                    && a != b
                {
                    return Err(unsupported(
                        col,
                        "a conjunction different from the implication (.fzl has one t-norm)".into(),
                    ));
                }
            }
            "disjunction:" => {}
            "activation:" => {
                if let Some((c, a)) = arg(1).filter(|a| a.1 != "General") {
                    return Err(unsupported(c, format!("activation `{a}` (only General)")));
                }
            }
            "rule:" => rules.push(rule(&w[1..], line)?),
            other => return Err(syntax(col, "an FLL key", other)),
        }
    }
    let t_norm = implication.or(conjunction).unwrap_or("min");
    let resolution = vars.iter().filter_map(|v| v.resolution).max().unwrap_or(100);
    if vars.iter().any(|v| v.output && v.resolution.is_some_and(|r| r != resolution)) {
        warnings.push(format!(
            "outputs have different centroid resolutions: all use {resolution} (a .fzl spec has one)"
        ));
    }
    warnings.push(format!(
        "FuzzyLite's centroid takes the midpoints of {resolution} intervals, the spec samples their \
         {} ends: outputs differ by O(1/{resolution}) where an output set is non-zero at an end of \
         its range",
        resolution + 1
    ));
    let mut s = String::new();
    let _ = writeln!(s, "// Imported from FuzzyLite (FLL) by `fzl import`.");
    let _ = writeln!(s, "controller {engine} {{");
    let _ = writeln!(
        s,
        "and = {t_norm};\ntype_reduction = centroid;\nresolution = {};",
        resolution + 1
    );
    for v in &vars {
        let Some((lo, hi)) = &v.range else {
            return Err(ImportError::Syntax {
                line: v.line,
                col: 1,
                expected: "a `range:`",
                found: format!("variable `{}` without one", v.name),
            });
        };
        let kind = if v.output { "output" } else { "input" };
        let default = v.default.as_ref().map(|d| format!(" default {d}")).unwrap_or_default();
        let _ = writeln!(s, "{kind} {} [{lo}, {hi}]{default} {{", v.name);
        for t in &v.terms {
            let _ = writeln!(s, "{t};");
        }
        let _ = writeln!(s, "}}");
    }
    let _ = writeln!(s, "rules {{");
    for r in &rules {
        let _ = writeln!(s, "{r};");
    }
    let _ = writeln!(s, "}}\n}}");
    let fzl = crate::format::format(&s).unwrap_or(s);
    crate::validate::check("imported.fzl", &fzl).map_err(ImportError::Invalid)?;
    Ok(Imported { fzl, warnings })
}

/// One FLL rule (`if … then … [with w]`, the words after `rule:`) as a
/// `.fzl` rule.
fn rule(w: &[(usize, &str)], line: usize) -> Result<String, ImportError> {
    let unsupported = |col: usize, what: String| ImportError::Unsupported { line, col, what };
    let syntax = |col: usize, expected: &'static str, found: &str| ImportError::Syntax {
        line,
        col,
        expected,
        found: found.to_string(),
    };
    let mut out = String::new();
    let mut k = 0;
    let word = |k: &mut usize, expected: &'static str| -> Result<(usize, &str), ImportError> {
        let r =
            w.get(*k).copied().ok_or_else(|| syntax(w.last().map_or(1, |l| l.0), expected, ""))?;
        *k += 1;
        Ok(r)
    };
    let (c, first) = word(&mut k, "`if`")?;
    if first != "if" {
        return Err(syntax(c, "`if`", first));
    }
    out.push_str("if");
    let mut then = false;
    loop {
        let (c, var) = word(&mut k, "a variable")?;
        if var == "(" || var.starts_with('(') {
            return Err(unsupported(c, "a parenthesised antecedent".into()));
        }
        if !is_name(var) {
            return Err(syntax(c, "a variable", var));
        }
        let (c, is) = word(&mut k, "`is`")?;
        if is != "is" {
            return Err(syntax(c, "`is`", is));
        }
        let (c, term) = word(&mut k, "a term")?;
        if matches!(term, "not" | "very" | "somewhat" | "extremely" | "seldom" | "any") {
            return Err(unsupported(c, format!("`{term}` (hedges and `not`)")));
        }
        if !is_name(term) {
            return Err(syntax(c, "a term", term));
        }
        let _ = write!(out, " {var} is {term}");
        match w.get(k).copied() {
            None if then => return Ok(out),
            None => return Err(syntax(c, "`and` or `then`", "")),
            Some((_, "and")) => {
                k += 1;
                out.push_str(if then { "," } else { " and" });
            }
            Some((_, "then")) if !then => {
                k += 1;
                then = true;
                out.push_str(" then");
            }
            Some((c, "with")) if then => {
                k += 1;
                let (wc, weight) = word(&mut k, "a weight")?;
                if weight.parse::<f64>().is_err() {
                    return Err(syntax(wc, "a weight", weight));
                }
                if let Some(&(c, extra)) = w.get(k) {
                    return Err(syntax(c, "the end of the rule", extra));
                }
                let _ = c;
                let _ = write!(out, " weight {weight}");
                return Ok(out);
            }
            Some((c, "or")) => return Err(unsupported(c, "`or`".into())),
            Some((c, other)) => return Err(syntax(c, "`and`, `then` or `with`", other)),
        }
    }
}

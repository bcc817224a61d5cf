//! Import of a FuzzyLite (FLL) engine as a type-1 `.fzl` spec, for the part
//! of FLL the language expresses:
//!
//! - `InputVariable` / `OutputVariable` with `range`, and the terms
//!   `Triangle`, `Trapezoid`, `Gaussian`, `Bell`, `Ramp`, `Rectangle`,
//!   `Sigmoid`, `Spike`, `Cosine`, `SShape`, `ZShape`, `Concave`, `PiShape`,
//!   `GaussianProduct`, `SigmoidProduct`, `SigmoidDifference`, with
//!   FuzzyLite's parameter order (the `.fzl` shapes take the same) and its
//!   optional trailing height, and `Discrete x1 y1 x2 y2 … [height]` as
//!   `discrete((x1, y1), (x2, y2), …)` (its points must be sorted by
//!   strictly increasing `x`: FuzzyLite does not sort them either), and
//!   `Binary start direction [height]`, whose `direction` only matters by
//!   its side of `start` ([`crate::shapes::ShapeSpec::sides`]): FuzzyLite
//!   writes the `inf` or `-inf` it keeps there, imported as `start + 1` or
//!   `start - 1` (`binary(4, 5)` for `Binary 4 inf`: independent of the
//!   range, which may end at `start`; `+inf` and `infinity` read as `inf`),
//!   and NaN there, or `±inf` in any other parameter, is an error at its
//!   column;
//! - one `RuleBlock` whose rules join antecedents with `and` / `or`, group
//!   them with parentheses and modify them with `not`, `very`, `somewhat`,
//!   `extremely`, `seldom`; consequents joined with `and`, an optional
//!   `with w` weight; `conjunction` and `implication` `Minimum` or
//!   `AlgebraicProduct` (the same one: `.fzl` has one t-norm for both;
//!   `conjunction: none` takes the implication's), `disjunction` `Maximum`,
//!   `AlgebraicSum` or `BoundedSum` (`or =`), `aggregation: Maximum`;
//!   `activation: General` as `activation_threshold = 1e-6` (FuzzyLite fires
//!   a rule whose activation exceeds its macheps), `activation: Threshold
//!   >= t` as `activation_threshold = t`;
//! - the integral defuzzifiers `Centroid`, `Bisector`, `MeanOfMaximum`,
//!   `SmallestOfMaximum`, `LargestOfMaximum` with `N`, imported as
//!   `type_reduction = centroid`, `defuzzifier = …`, `resolution = N` and
//!   `sampling = midpoint`: FuzzyLite's midpoints of `N` intervals, so the
//!   spec computes what FuzzyLite computes, to rounding;
//! - `default: x` as the output's default; `default: nan` becomes the
//!   midpoint of the range, with a warning (a `.fzl` output is always a
//!   number).
//!
//! Everything else is an error located at its FLL line and column: the
//! hedge `any`, hedges in consequents, Takagi–Sugeno terms (`Constant`,
//! `Linear`, `Function`), weighted defuzzifiers, other
//! activation methods and aggregations, `lock-previous: true`, disabled
//! variables or rule blocks, several rule blocks, outputs with different
//! defuzzifiers. The converted text is formatted ([`crate::format`]) and
//! validated; a spec the validator rejects is an [`ImportError::Invalid`]
//! with the diagnostics on the converted text, and its warnings (for
//! example an input range its terms leave partly uncovered) are the
//! import's warnings.

use std::fmt::Write;

use crate::diagnostic::Diagnostics;
use crate::shapes::{Build, ShapeKind};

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
    /// The `.fzl` defuzzifier keyword and where the FLL names it.
    defuzzifier: Option<(&'static str, usize, usize)>,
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
    const KEYWORDS: [&str; 14] = [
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
        "or",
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
/// assert!(spec.fzl.contains("resolution = 100;\n    sampling = midpoint;"));
/// assert!(spec.fzl.contains("if x is B then y is H;"));
/// let discrete = fll.replace("Triangle 0 1 1", "Discrete 0 0 0.5 0.2 1 1 0.9");
/// let spec = import(&discrete).unwrap();
/// assert!(spec.fzl.contains("H = discrete((0, 0), (0.5, 0.2), (1, 1)) height 0.9;"));
/// let constant = fll.replace("Triangle 0 1 1", "Constant 1");
/// let err = import(&constant).unwrap_err().to_string();
/// assert_eq!(err, "12:11: FLL term kind `Constant` is not supported");
/// ```
pub fn import(fll: &str) -> Result<Imported, ImportError> {
    let mut engine = String::from("imported");
    let mut vars: Vec<Var> = Vec::new();
    let mut rules: Vec<String> = Vec::new();
    let mut conjunction: Option<&str> = None;
    let mut implication: Option<&str> = None;
    let mut s_norm: Option<&str> = None;
    let mut threshold = String::from("0.000001");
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
                    line,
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
                let Some((c, d)) = arg(1) else { return Err(syntax(col, "a defuzzifier", "")) };
                let keyword = match d {
                    "Centroid" => "centroid",
                    "Bisector" => "bisector",
                    "MeanOfMaximum" => "mean_of_maximum",
                    "SmallestOfMaximum" => "smallest_of_maximum",
                    "LargestOfMaximum" => "largest_of_maximum",
                    other => {
                        return Err(unsupported(
                            c,
                            format!(
                                "defuzzifier `{other}` (Centroid, Bisector, MeanOfMaximum, \
                                 SmallestOfMaximum or LargestOfMaximum)"
                            ),
                        ));
                    }
                };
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
                v.defuzzifier = Some((keyword, line, c));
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
                // The shape whose FuzzyLite term this is (its parameters
                // in the same order).
                let Some(shape) = ShapeKind::from_fll(kind) else {
                    return Err(unsupported(kc, format!("FLL term kind `{kind}`")));
                };
                let spec = shape.spec();
                let func = spec.keyword;
                // `Discrete x1 y1 x2 y2 … [height]`: an odd count ends with
                // the height (FuzzyLite's `Discrete::configure`).
                if let Build::Points(_) = spec.build {
                    let values: Vec<String> = (3..w.len()).map(number).collect::<Result<_, _>>()?;
                    let (pairs, height) = values.split_at(values.len() - values.len() % 2);
                    let points: Vec<String> =
                        pairs.chunks(2).map(|xy| format!("({})", xy.join(", "))).collect();
                    let mut t = format!("{name} = {func}({})", points.join(", "));
                    if let Some(h) = height.first() {
                        t.push_str(&format!(" height {h}"));
                    }
                    v.terms.push(t);
                    continue;
                }
                let n = spec.params.len();
                let mut params = Vec::with_capacity(n);
                for k in 0..n {
                    // A parameter that only names a side of another
                    // (`binary`'s `direction`) may be FuzzyLite's `±inf`:
                    // a finite point on that side means the same.
                    let of = spec.sides.iter().find(|s| s.0 == k).map(|s| s.1);
                    let infinite = match (of, arg(3 + k)) {
                        (Some(of), Some((c, s))) => match s.parse::<f64>() {
                            Ok(v) if v.is_finite() => None,
                            Ok(v) if v.is_infinite() => Some((of, c, s, v > 0.0)),
                            _ => return Err(syntax(c, "a finite number, `inf` or `-inf`", s)),
                        },
                        _ => None,
                    };
                    let Some((of, c, s, right)) = infinite else {
                        params.push(number(3 + k)?);
                        continue;
                    };
                    let reference: f64 = number(3 + of)?.parse().unwrap_or(f64::NAN);
                    let point = side_point(reference, right)
                        .ok_or_else(|| syntax(c, "a side with a finite point on it", s))?;
                    params.push(super::num(point));
                }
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
            "disjunction:" => {
                s_norm = match arg(1) {
                    Some((_, "Maximum" | "none")) => None,
                    Some((_, "AlgebraicSum")) => Some("probabilistic"),
                    Some((_, "BoundedSum")) => Some("bounded"),
                    Some((c, other)) => {
                        return Err(unsupported(
                            c,
                            format!("s-norm `{other}` (Maximum, AlgebraicSum or BoundedSum)"),
                        ));
                    }
                    None => return Err(syntax(col, "an s-norm", "")),
                };
            }
            "activation:" => match (arg(1), arg(2)) {
                (Some((_, "General")), _) | (None, _) => threshold = "0.000001".into(),
                (Some((_, "Threshold")), Some((_, ">="))) => threshold = number(3)?,
                (Some((c, a)), _) => {
                    return Err(unsupported(
                        c,
                        format!("activation `{a}` (only General and Threshold >=)"),
                    ));
                }
            },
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
    let mut defuzzifiers = vars.iter().filter_map(|v| v.defuzzifier);
    let defuzzifier = defuzzifiers.next();
    if let (Some((first, ..)), Some((_, line, col))) =
        (defuzzifier, defuzzifiers.find(|d| Some(d.0) != defuzzifier.map(|d| d.0)))
    {
        return Err(ImportError::Unsupported {
            line,
            col,
            what: format!(
                "a defuzzifier other than the first output's `{first}` (a .fzl spec has one)"
            ),
        });
    }
    let mut s = String::new();
    let _ = writeln!(s, "// Imported from FuzzyLite (FLL) by `fzl import`.");
    let _ = writeln!(s, "controller {engine} {{");
    let _ = writeln!(s, "and = {t_norm};");
    if let Some(or) = s_norm {
        let _ = writeln!(s, "or = {or};");
    }
    let _ =
        writeln!(s, "type_reduction = centroid;\nresolution = {resolution};\nsampling = midpoint;");
    if let Some((d, ..)) = defuzzifier.filter(|d| d.0 != "centroid") {
        let _ = writeln!(s, "defuzzifier = {d};");
    }
    let _ = writeln!(s, "activation_threshold = {threshold};");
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
    let checked = crate::validate::check("imported.fzl", &fzl).map_err(ImportError::Invalid)?;
    // The validator's warnings on the converted text (an input gap, an
    // unused term, …): FuzzyLite does not check them.
    for d in checked.warnings.warnings() {
        warnings
            .push(format!("imported.fzl:{}:{}: {}", d.location.line, d.location.col, d.message));
    }
    Ok(Imported { fzl, warnings })
}

/// A finite point right of `reference` (`right`) or left of it, for a
/// parameter that only matters by its side of `reference`
/// ([`crate::shapes::ShapeSpec::sides`]): `reference ± 1`, the next `f64`
/// where `± 1` rounds back to `reference` (`|reference| ≥ 2⁵³`); `None` when
/// there is none (`reference` is `±f64::MAX` on its outer side, or NaN).
fn side_point(reference: f64, right: bool) -> Option<f64> {
    let step = if right { reference + 1.0 } else { reference - 1.0 };
    let point = if step != reference {
        step
    } else if right {
        reference.next_up()
    } else {
        reference.next_down()
    };
    (point.is_finite() && point != reference).then_some(point)
}

/// The words of a rule with parentheses split off as words of their own,
/// each with its 1-based column.
fn rule_words<'a>(w: &[(usize, &'a str)]) -> Vec<(usize, &'a str)> {
    let mut out = Vec::new();
    for &(col, word) in w {
        let mut at = 0;
        for (i, c) in word.char_indices() {
            if c == '(' || c == ')' {
                if at < i {
                    out.push((col + word[..at].chars().count(), &word[at..i]));
                }
                out.push((col + word[..i].chars().count(), &word[i..i + 1]));
                at = i + 1;
            }
        }
        if at < word.len() {
            out.push((col + word[..at].chars().count(), &word[at..]));
        }
    }
    out
}

/// One FLL rule (`if … then … [with w]`, the words after `rule:`) as a
/// `.fzl` rule: the condition's words as they are (FLL and `.fzl` spell
/// `and`, `or`, parentheses and hedges alike), checked clause by clause.
fn rule(w: &[(usize, &str)], line: usize) -> Result<String, ImportError> {
    const HEDGES: [&str; 5] = ["not", "very", "somewhat", "extremely", "seldom"];
    let w = rule_words(w);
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
    let mut depth = 0usize;
    loop {
        // Opening parentheses (conditions only).
        let (mut c, mut var) = word(&mut k, "a variable")?;
        while var == "(" && !then {
            depth += 1;
            out.push_str(" (");
            (c, var) = word(&mut k, "a variable")?;
        }
        if !is_name(var) {
            return Err(syntax(c, "a variable", var));
        }
        let (c, is) = word(&mut k, "`is`")?;
        if is != "is" {
            return Err(syntax(c, "`is`", is));
        }
        let _ = write!(out, " {var} is");
        let (mut c, mut term) = word(&mut k, "a term")?;
        while HEDGES.contains(&term) || term == "any" {
            if term == "any" {
                return Err(unsupported(c, "the hedge `any`".into()));
            }
            if then {
                return Err(unsupported(c, format!("`{term}` in a consequent")));
            }
            let _ = write!(out, " {term}");
            (c, term) = word(&mut k, "a term")?;
        }
        if !is_name(term) {
            return Err(syntax(c, "a term", term));
        }
        let _ = write!(out, " {term}");
        // Closing parentheses.
        while let Some(&(c, ")")) = w.get(k) {
            if then || depth == 0 {
                return Err(syntax(c, "`and`, `or`, `then` or `with`", ")"));
            }
            depth -= 1;
            k += 1;
            out.push(')');
        }
        match w.get(k).copied() {
            None if then => return Ok(out.replace("( ", "(")),
            None => return Err(syntax(c, "`and`, `or` or `then`", "")),
            Some((_, "and")) => {
                k += 1;
                out.push_str(if then { "," } else { " and" });
            }
            Some((_, "or")) if !then => {
                k += 1;
                out.push_str(" or");
            }
            Some((c, "then")) if !then => {
                if depth > 0 {
                    return Err(syntax(c, "`)`", "then"));
                }
                k += 1;
                then = true;
                out.push_str(" then");
            }
            Some((_, "with")) if then => {
                k += 1;
                let (wc, weight) = word(&mut k, "a weight")?;
                if weight.parse::<f64>().is_err() {
                    return Err(syntax(wc, "a weight", weight));
                }
                if let Some(&(c, extra)) = w.get(k) {
                    return Err(syntax(c, "the end of the rule", extra));
                }
                let _ = write!(out, " weight {weight}");
                return Ok(out.replace("( ", "("));
            }
            Some((c, other)) => return Err(syntax(c, "`and`, `or`, `then` or `with`", other)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An engine whose input `x` on `[0, 10]` has the terms `terms`.
    fn engine(terms: &str) -> String {
        format!(
            "Engine: e
InputVariable: x
  range: 0 10
{terms}
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0.5
  term: L Triangle 0 0 1
RuleBlock: rb
  conjunction: Minimum
  implication: Minimum
  activation: General
  rule: if x is A then y is L
  rule: if x is B then y is L
"
        )
    }

    fn fzl(terms: &str) -> String {
        import(&engine(terms)).unwrap_or_else(|e| panic!("{terms}: {e}")).fzl
    }

    fn error(terms: &str) -> String {
        import(&engine(terms)).map(|i| i.fzl).expect_err(terms).to_string()
    }

    /// `Binary`'s direction only matters by its side of `start`
    /// (`ShapeSpec::sides`): FuzzyLite's `inf` / `-inf` (as its exporter
    /// writes them, `4.000` included) become `start ± 1`, whatever the range.
    #[test]
    fn an_infinite_binary_direction_becomes_start_plus_or_minus_one() {
        let out = fzl("  term: A Binary 4.000 inf\n  term: B Binary 4.000 -inf 0.500");
        assert!(out.contains("A = binary(4.000, 5);"), "{out}");
        assert!(out.contains("B = binary(4.000, 3) height 0.500;"), "{out}");
        // The other spellings Rust reads as infinities (FuzzyLite 6 itself
        // reads only `inf` and `-inf`).
        let out = fzl("  term: A Binary 2.5 +inf\n  term: B Binary 7.5 -infinity");
        assert!(out.contains("A = binary(2.5, 3.5);"), "{out}");
        assert!(out.contains("B = binary(7.5, 6.5);"), "{out}");
        let out = fzl("  term: A Binary 0 Infinity\n  term: B Binary 10 inf");
        assert!(out.contains("A = binary(0, 1);"), "{out}");
        // At the range's end: `start + 1` lies outside it, as `direction` may.
        assert!(out.contains("B = binary(10, 11);"), "{out}");
        // A finite direction is kept as written.
        let out = fzl("  term: A Binary 4 1e9\n  term: B Binary 4 -7");
        assert!(out.contains("A = binary(4, 1e9);"), "{out}");
        assert!(out.contains("B = binary(4, -7);"), "{out}");
    }

    #[test]
    fn the_side_point_is_finite_and_on_its_side() {
        assert_eq!(side_point(4.0, true), Some(5.0));
        assert_eq!(side_point(4.0, false), Some(3.0));
        assert_eq!(side_point(-0.5, true), Some(0.5));
        // Where `± 1` rounds back: the next `f64` that way.
        let big = 2f64.powi(60);
        assert_eq!(side_point(big, true), Some(big + 256.0));
        assert_eq!(side_point(-big, false), Some(-big - 256.0));
        // Below a power of two the spacing halves.
        assert_eq!(side_point(big, false), Some(big - 128.0));
        assert_eq!(side_point(f64::MAX, true), None);
        assert_eq!(side_point(f64::MIN, false), None);
        assert_eq!(side_point(f64::MAX, false), Some(f64::MAX.next_down()));
        assert_eq!(side_point(f64::NAN, true), None);
    }

    /// NaN in `direction`, `±inf` anywhere else: located errors.
    #[test]
    fn other_non_finite_parameters_are_located_errors() {
        let cases = [
            (
                "  term: A Binary 4 nan",
                "4:20: expected a finite number, `inf` or `-inf`, found `nan`",
            ),
            ("  term: A Binary inf 5", "4:18: expected a finite number, found `inf`"),
            ("  term: A Binary -inf inf", "4:18: expected a finite number, found `-inf`"),
            ("  term: A Binary nan inf", "4:18: expected a finite number, found `nan`"),
            ("  term: A Binary 4 inf inf", "4:24: expected a finite number, found `inf`"),
            ("  term: A Binary 4 inf nan", "4:24: expected a finite number, found `nan`"),
            ("  term: A Triangle 0 inf 10", "4:22: expected a finite number, found `inf`"),
            ("  term: A Gaussian 5 -inf", "4:22: expected a finite number, found `-inf`"),
            ("  term: A Ramp nan 10", "4:16: expected a finite number, found `nan`"),
            (
                "  term: A Binary 1.7976931348623157e308 inf",
                "4:41: expected a side with a finite point on it, found `inf`",
            ),
        ];
        for (terms, want) in cases {
            let terms = format!("{terms}\n  term: B Binary 5 -inf");
            assert_eq!(error(&terms), want, "{terms}");
        }
    }
}

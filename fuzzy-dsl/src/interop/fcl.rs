//! Export to the Fuzzy Control Language of IEC 61131-7: one
//! `FUNCTION_BLOCK` with a `FUZZIFY` block per input, a `DEFUZZIFY` block per
//! output (the defuzzifier, the spec's default and range) and one `RULEBLOCK`
//! (`AND` and `ACT` the spec's t-norm, `OR` its s-norm, `ACCU : MAX`; rules
//! with `AND`, `OR`, parentheses and `IS NOT`; other hedges are an error). Terms are the standard's
//! point lists, so only piecewise-linear shapes export. See the module
//! [`crate::interop`] for what maps.

use std::fmt::Write;

use super::{
    ExportError, ExportOptions, Exported, Format, MfChoice, num, prepare, term_mfs, tnorm_name,
};
use crate::core::{Defuzzifier, Hedge, Mf, SNorm};
use crate::model::{Antecedent, Location, Model, Variable};

const FORMAT: &str = "FCL";

/// The model as an FCL function block.
///
/// ```
/// use fuzzy_dsl::{Spec, interop::{fcl, ExportOptions}};
/// let spec = Spec::from_source("t.fzl", "controller t {
///     type_reduction = centroid;
///     input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
///     output y [0, 1] { L = tri(0, 0, 0.5); H = tri(0.5, 1, 1); }
///     rules { if x is A then y is L; if x is B then y is H; } }").unwrap();
/// let fcl = fcl::export(spec.model(), ExportOptions::default()).unwrap();
/// assert!(fcl.text.contains("    TERM A := (0, 1) (1, 0);\n"));
/// assert!(fcl.text.contains("    RULE 2 : IF x IS B THEN y IS H;\n"));
/// ```
pub fn export(model: &Model, options: ExportOptions) -> Result<Exported, ExportError> {
    let (choice, warnings) = prepare(model, options, FORMAT)?;
    let method = defuzzifier_fcl(model.settings.defuzzifier);
    let mut s = String::new();
    // `write!` to a String cannot fail.
    let _ = writeln!(s, "FUNCTION_BLOCK {}\n", model.name);
    for (block, vars) in [("VAR_INPUT", &model.inputs), ("VAR_OUTPUT", &model.outputs)] {
        let _ = writeln!(s, "{block}");
        for v in vars {
            let _ = writeln!(s, "    {} : REAL;", v.name);
        }
        let _ = writeln!(s, "END_VAR\n");
    }
    for v in &model.inputs {
        let _ = writeln!(s, "FUZZIFY {}", v.name);
        terms(&mut s, v, choice)?;
        let _ = writeln!(s, "    RANGE := ({} .. {});", num(v.universe.lo), num(v.universe.hi));
        let _ = writeln!(s, "END_FUZZIFY\n");
    }
    for v in &model.outputs {
        let _ = writeln!(s, "DEFUZZIFY {}", v.name);
        terms(&mut s, v, choice)?;
        let _ = writeln!(s, "    METHOD : {method};");
        let default = v.default.unwrap_or(v.universe.midpoint());
        let _ = writeln!(s, "    DEFAULT := {};", num(default));
        let _ = writeln!(s, "    RANGE := ({} .. {});", num(v.universe.lo), num(v.universe.hi));
        let _ = writeln!(s, "END_DEFUZZIFY\n");
    }
    let t = tnorm_name(model.settings.t_norm, Format::Fcl);
    let _ = writeln!(s, "RULEBLOCK rules");
    let _ = writeln!(s, "    AND : {t};");
    // `OR` only where a rule uses it (the standard's block stays minimal).
    if model.rules.iter().any(|r| r.antecedent.uses_or()) {
        let _ = writeln!(s, "    OR : {};", snorm_fcl(model.settings.s_norm));
    }
    let _ = writeln!(s, "    ACT : {t};");
    let _ = writeln!(s, "    ACCU : MAX;");
    for (k, r) in model.rules.iter().enumerate() {
        let clause = |vars: &[Variable], &(v, t): &(usize, usize)| {
            format!("{} IS {}", vars[v].name, vars[v].terms[t].name)
        };
        let ants = condition(&model.inputs, &r.antecedent, r.location)?;
        let cons: Vec<String> = r.consequents.iter().map(|c| clause(&model.outputs, c)).collect();
        let _ = write!(s, "    RULE {} : IF {ants} THEN {}", k + 1, cons.join(", "));
        if r.weight != 1.0 {
            let _ = write!(s, " WITH {}", num(r.weight));
        }
        s.push_str(";\n");
    }
    let _ = writeln!(s, "END_RULEBLOCK\n");
    let _ = writeln!(s, "END_FUNCTION_BLOCK");
    Ok(Exported { text: s, warnings })
}

/// FCL's name of an s-norm (IEC 61131-7 `MAX`, `ASUM`, `BSUM`).
const fn snorm_fcl(s: SNorm) -> &'static str {
    match s {
        SNorm::Max => "MAX",
        SNorm::Probabilistic => "ASUM",
        SNorm::Bounded => "BSUM",
    }
}

/// FCL's defuzzification method: IEC 61131-7 `COG`, `COA` (the bisector),
/// `LM` and `RM` (left and right most maximum); the mean of maximum is
/// jFuzzyLogic's `MM`.
const fn defuzzifier_fcl(d: Defuzzifier) -> &'static str {
    match d {
        Defuzzifier::Centroid => "COG",
        Defuzzifier::Bisector => "COA",
        Defuzzifier::MeanOfMaximum => "MM",
        Defuzzifier::SmallestOfMaximum => "LM",
        Defuzzifier::LargestOfMaximum => "RM",
    }
}

/// A rule's condition in FCL: `AND`, `OR`, parentheses where `or` is
/// inside `and`, and `x IS NOT T` for `not` (an odd number of them). FCL has
/// no other hedge: one is an error located at the rule.
fn condition(inputs: &[Variable], a: &Antecedent, at: Location) -> Result<String, ExportError> {
    Ok(match a {
        Antecedent::Is { input, term, hedges } => {
            if let Some(h) = hedges.iter().find(|h| **h != Hedge::Not) {
                return Err(ExportError::Hedge {
                    hedge: h.keyword(),
                    format: FORMAT,
                    location: at,
                });
            }
            let var = &inputs[*input];
            let not = if hedges.len() % 2 == 1 { "NOT " } else { "" };
            format!("{} IS {not}{}", var.name, var.terms[*term].name)
        }
        Antecedent::And(x, y) => {
            let part = |p: &Antecedent| -> Result<String, ExportError> {
                let text = condition(inputs, p, at)?;
                Ok(if matches!(p, Antecedent::Or(..)) { format!("({text})") } else { text })
            };
            format!("{} AND {}", part(x)?, part(y)?)
        }
        Antecedent::Or(x, y) => {
            format!("{} OR {}", condition(inputs, x, at)?, condition(inputs, y, at)?)
        }
    })
}

/// The points of a piecewise-linear MF, repeated x values dropped (a
/// shoulder is its plateau's first point: FCL extends the first and last
/// point's value beyond them).
fn points(mf: Mf) -> Option<Vec<(f64, f64)>> {
    let raw = mf.fcl()?;
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(raw.len());
    for (x, y) in raw {
        match out.last_mut() {
            // A zero-width edge: the shoulder keeps the higher value.
            Some(last) if last.0 == x => last.1 = last.1.max(y),
            _ => out.push((x, y)),
        }
    }
    Some(out)
}

fn terms(s: &mut String, v: &Variable, choice: MfChoice) -> Result<(), ExportError> {
    for (t, mf) in term_mfs(v, choice) {
        let pts = points(mf).ok_or_else(|| ExportError::Shape {
            variable: v.name.clone(),
            term: t.name.clone(),
            shape: "a curved or discontinuous shape (FCL terms are piecewise-linear point lists)",
            format: FORMAT,
            location: t.location,
        })?;
        let list: Vec<String> =
            pts.iter().map(|(x, y)| format!("({}, {})", num(*x), num(*y))).collect();
        let _ = writeln!(s, "    TERM {} := {};", t.name, list.join(" "));
    }
    Ok(())
}

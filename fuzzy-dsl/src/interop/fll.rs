//! Export to the FuzzyLite Language (FLL) of FuzzyLite 6: one `Engine` with
//! an `InputVariable` per input, an `OutputVariable` per output (maximum
//! aggregation, centroid defuzzifier, the spec's default) and one
//! `RuleBlock` (conjunction and implication the spec's t-norm). See the
//! module [`crate::interop`] for what maps.
//!
//! Two details make FuzzyLite compute what the interpreter computes:
//!
//! - inputs get `lock-range: true`: FuzzyLite then clamps an input to its
//!   range, as [`crate::Spec`] clamps to the universe;
//! - FuzzyLite's integral defuzzifiers sample the midpoints of `N` intervals
//!   of the output's range: `sampling = midpoint` exports the universe as the
//!   range. With `sampling = endpoints` the range is the universe `[lo, hi]`
//!   widened by half a sample step `h = (hi − lo) / (N − 1)` on each side:
//!   the midpoints of `N` intervals of `[lo − h/2, hi + h/2]` are exactly
//!   the samples `linspace(lo, hi, N)` (see `fzl/tests/export_fuzzylite.rs`);
//! - `or` is the rule block's `disjunction` (`Maximum`, `AlgebraicSum`,
//!   `BoundedSum`), hedges keep their names (`very`, `somewhat`,
//!   `extremely`, `seldom`, `not`), the defuzzifier its FuzzyLite name;
//!   `activation_threshold = t` is `activation: Threshold >= t`, and
//!   `General` when `t` is at most FuzzyLite's macheps (1e-6).

use std::fmt::Write;

use super::{ExportError, ExportOptions, Exported, Format, num, prepare, term_mfs, tnorm_name};
use crate::core::defuzz::MACHEPS;
use crate::core::{Defuzzifier, SNorm};
use crate::model::{Model, Sampling, Variable};

const FORMAT: &str = "FLL";

/// The model as an FLL engine.
///
/// ```
/// use fuzzy_dsl::{Spec, interop::{fll, ExportOptions}};
/// let spec = Spec::from_source("t.fzl", "controller t {
///     type_reduction = centroid;
///     input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
///     output y [0, 1] { L = tri(0, 0, 0.5); H = tri(0.5, 1, 1); }
///     rules { if x is A then y is L; if x is B then y is H; } }").unwrap();
/// let fll = fll::export(spec.model(), ExportOptions::default()).unwrap();
/// assert!(fll.text.contains("  term: A Triangle 0 0 1\n"));
/// assert!(fll.text.contains("  rule: if x is B then y is H\n"));
/// ```
pub fn export(model: &Model, options: ExportOptions) -> Result<Exported, ExportError> {
    let (choice, warnings) = prepare(model, options, FORMAT)?;
    let mut s = String::new();
    // `write!` to a String cannot fail.
    let _ = writeln!(s, "Engine: {}", model.name);
    let _ = writeln!(s, "description: exported by fzl from the .fzl controller `{}`", model.name);
    for v in &model.inputs {
        let _ = writeln!(s, "InputVariable: {}", v.name);
        let _ = writeln!(s, "  enabled: true");
        let _ = writeln!(s, "  range: {} {}", num(v.universe.lo), num(v.universe.hi));
        let _ = writeln!(s, "  lock-range: true");
        terms(&mut s, v, choice)?;
    }
    let resolution = model.settings.resolution;
    let defuzzifier = defuzzifier_name(model.settings.defuzzifier);
    for v in &model.outputs {
        let _ = writeln!(s, "OutputVariable: {}", v.name);
        let (lo, hi) = (v.universe.lo, v.universe.hi);
        // Midpoint sampling is FuzzyLite's; endpoint sampling becomes it on
        // the universe widened by half a step (see the module doc).
        let half_step = match model.settings.sampling {
            Sampling::Midpoint => 0.0,
            Sampling::Endpoints => (hi - lo) / (resolution.max(2) - 1) as f64 / 2.0,
        };
        let _ = writeln!(s, "  enabled: true");
        let _ = writeln!(s, "  range: {} {}", num(lo - half_step), num(hi + half_step));
        let _ = writeln!(s, "  lock-range: false");
        let _ = writeln!(s, "  aggregation: Maximum");
        let _ = writeln!(s, "  defuzzifier: {defuzzifier} {resolution}");
        let default = v.default.unwrap_or(v.universe.midpoint());
        let _ = writeln!(s, "  default: {}", num(default));
        let _ = writeln!(s, "  lock-previous: false");
        terms(&mut s, v, choice)?;
    }
    let t = tnorm_name(model.settings.t_norm, Format::Fll);
    let _ = writeln!(s, "RuleBlock: rules");
    let _ = writeln!(s, "  enabled: true");
    let _ = writeln!(s, "  conjunction: {t}");
    let _ = writeln!(s, "  disjunction: {}", snorm_name(model.settings.s_norm));
    let _ = writeln!(s, "  implication: {t}");
    // `General` fires a rule whose activation exceeds FuzzyLite's macheps;
    // a larger threshold is its `Threshold` activation.
    let threshold = model.settings.activation_threshold;
    if threshold <= MACHEPS {
        let _ = writeln!(s, "  activation: General");
    } else {
        let _ = writeln!(s, "  activation: Threshold >= {}", num(threshold));
    }
    for r in &model.rules {
        let clause = |vars: &[Variable], &(v, t): &(usize, usize)| {
            format!("{} is {}", vars[v].name, vars[v].terms[t].name)
        };
        // FLL spells conditions as `.fzl` does: `and`, `or`, parentheses and
        // the hedges `not`, `very`, `somewhat`, `extremely`, `seldom`.
        let ants = r.antecedent.text(&model.inputs);
        let cons: Vec<String> = r.consequents.iter().map(|c| clause(&model.outputs, c)).collect();
        let _ = write!(s, "  rule: if {ants} then {}", cons.join(" and "));
        if r.weight != 1.0 {
            let _ = write!(s, " with {}", num(r.weight));
        }
        s.push('\n');
    }
    Ok(Exported { text: s, warnings })
}

/// FuzzyLite's name of an s-norm.
pub(crate) const fn snorm_name(s: SNorm) -> &'static str {
    match s {
        SNorm::Max => "Maximum",
        SNorm::Probabilistic => "AlgebraicSum",
        SNorm::Bounded => "BoundedSum",
    }
}

/// FuzzyLite's name of a defuzzifier (all integral: `name resolution`).
pub(crate) const fn defuzzifier_name(d: Defuzzifier) -> &'static str {
    match d {
        Defuzzifier::Centroid => "Centroid",
        Defuzzifier::Bisector => "Bisector",
        Defuzzifier::MeanOfMaximum => "MeanOfMaximum",
        Defuzzifier::SmallestOfMaximum => "SmallestOfMaximum",
        Defuzzifier::LargestOfMaximum => "LargestOfMaximum",
    }
}

fn terms(s: &mut String, v: &Variable, choice: super::MfChoice) -> Result<(), ExportError> {
    for (t, mf) in term_mfs(v, choice) {
        let (kind, params) = mf.fll().map_err(|shape| ExportError::Shape {
            variable: v.name.clone(),
            term: t.name.clone(),
            shape,
            format: FORMAT,
            location: t.location,
        })?;
        let h = mf.height();
        let mut line = format!("  term: {} {kind}", t.name);
        for p in params {
            line.push(' ');
            line.push_str(&num(p));
        }
        if h != 1.0 {
            line.push(' ');
            line.push_str(&num(h));
        }
        s.push_str(&line);
        s.push('\n');
    }
    Ok(())
}

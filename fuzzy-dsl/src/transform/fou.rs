//! The footprint of uncertainty (FOU) as a parameter: [`scale_model`] moves
//! every IT2 term's lower MF toward (scale < 1) or away from (scale > 1) its
//! upper MF, so that one spec gives a family of controllers from its type-1
//! twin (scale 0, lower = upper) through itself (scale 1) to wider FOUs.
//!
//! What scale `s` does, per pair of (upper, lower) shapes; `u` is an upper
//! parameter, `l` the lower one, and `l' = u + s·(l − u)`:
//!
//! - **`tri` / `trap`** (either side, mixed allowed: a triangle is the
//!   trapezoid `(a, b, b, c)`): the UMF is kept; every foot, peak, plateau
//!   end and the height of the LMF become `l'`. Mixed pairs give a `trap`
//!   lower MF; two triangles stay triangles.
//! - **`gauss` / `gauss`** with the same mean (`gauss_uncertain_sigma`, or
//!   `gauss(m, σ₂) lower gauss(m, σ₁) height h`): the UMF is kept, the lower
//!   σ and height become `l'` (Mendel 2017, §6.3: the FOU of an uncertain
//!   standard deviation).
//! - **`gauss_uncertain_mean(m1, m2, σ)`** (plateau UMF, valley LMF): the
//!   mean interval is scaled about its centre `c = (m1 + m2)/2`:
//!   `m1' = c − s(c − m1)`, `m2' = c + s(m2 − c)`, σ and the height kept.
//!   Both MFs change (a wider mean spread widens the UMF's plateau too); at
//!   scale 0 both become `gauss(c, σ)`.
//! - **Type-1 terms** (lower = upper, any shape) are left alone at every
//!   scale.
//! - **Every other IT2 pair** (bell, sigmoid, cosine, the S/Z/Π shapes,
//!   concave, Gaussian products, sigmoid products/differences, discrete point
//!   lists, and any pair
//!   of different kinds other than tri/trap) has no single agreed "FOU
//!   width": [`scale_model`] refuses it with [`FouError::Unsupported`] at
//!   the term's line and column, unless the scale is exactly 1.
//!
//! Scale 1 returns each set unchanged (bit for bit), scale 0 gives
//! `lower == upper` ([`It2Set::is_type1`]). Above 1 the LMF shrinks further
//! (tri/trap/Gaussian) until it would vanish (height or σ reaching 0, or
//! its feet crossing its peak or plateau) or cross the UMF; the scale is
//! clamped per term just short of that point (bisection between 1 and `s`
//! to a relative 10⁻¹², whatever the size of `s`). For `gauss_uncertain_mean` the spread is
//! clamped so that both means stay in the universe.

use crate::core::{It2Set, Mf, Universe};
use crate::model::{Location, Model, Variable};
use crate::shapes::{Param, ShapeKind};
use crate::{Diagnostics, Spec};

/// Why a spec's FOU cannot be scaled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FouError {
    /// The scale is negative, infinite or NaN.
    #[error("FOU scale must be finite and ≥ 0, got {0}")]
    Scale(f64),
    /// A term's pair of shapes has no FOU scaling (see the module docs).
    #[error(
        "{}:{}: term `{term}` of `{variable}`: FOU scaling supports tri/trap, gauss with one mean \
         and gauss_uncertain_mean, not the pair {pair}",
        location.line,
        location.col
    )]
    Unsupported {
        /// The variable.
        variable: String,
        /// The term.
        term: String,
        /// Where the term is defined.
        location: Location,
        /// The (upper, lower) shapes, e.g. `bell / bell`.
        pair: String,
    },
}

/// `model` with every term's FOU scaled by `scale` (module docs).
pub fn scale_model(model: &Model, scale: f64) -> Result<Model, FouError> {
    if !(scale.is_finite() && scale >= 0.0) {
        return Err(FouError::Scale(scale));
    }
    let mut out = model.clone();
    for v in out.inputs.iter_mut().chain(out.outputs.iter_mut()) {
        scale_variable(v, scale)?;
    }
    Ok(out)
}

/// [`scale_model`] on a loaded spec, as an interpreter (no file written).
/// The spec's warnings are kept.
pub fn scale_spec(spec: &Spec, scale: f64) -> Result<Spec, FouError> {
    Ok(Spec::from_model(scale_model(spec.model(), scale)?, spec.warnings().clone()))
}

fn scale_variable(v: &mut Variable, scale: f64) -> Result<(), FouError> {
    let universe = v.universe;
    for t in &mut v.terms {
        t.set = scale_set(&t.set, scale, universe).ok_or_else(|| FouError::Unsupported {
            variable: v.name.clone(),
            term: t.name.clone(),
            location: t.location,
            pair: format!("{} / {}", t.set.upper.name(), t.set.lower.name()),
        })?;
    }
    Ok(())
}

/// One set with its FOU scaled by `scale ≥ 0` (module docs); `universe`
/// bounds the means of `gauss_uncertain_mean`. `None`: the pair of shapes
/// is not supported.
///
/// ```
/// use fuzzy_dsl::core::{It2Set, Mf, Universe};
/// use fuzzy_dsl::transform::fou::scale_set;
/// let m = It2Set {
///     upper: Mf::Tri { a: 0.1, b: 0.6, c: 1.5, h: 1.0 },
///     lower: Mf::Tri { a: 0.2, b: 0.6, c: 1.3, h: 0.8 },
/// };
/// let u = Universe { lo: 0.0, hi: 6.0 };
/// let half = scale_set(&m, 0.5, u).unwrap();
/// let Mf::Tri { a, b, c, h } = half.lower else { unreachable!() };
/// // Halfway between the feet 0.1 → 0.2 and 1.5 → 1.3, the heights 1 → 0.8.
/// assert!((a - 0.15).abs() < 1e-15 && b == 0.6 && (c - 1.4).abs() < 1e-15);
/// assert!((h - 0.9).abs() < 1e-15);
/// assert!(scale_set(&m, 0.0, u).unwrap().is_type1());
/// ```
pub fn scale_set(set: &It2Set, scale: f64, universe: Universe) -> Option<It2Set> {
    if scale == 1.0 || set.is_type1() {
        return Some(*set);
    }
    // The upper MF's shape knows which lower MFs it scales against.
    set.upper.scale_fou(&set.lower, scale, universe)
}

/// `u + s·(l − u)`: exactly `u` at 0 and `l` at 1.
pub(crate) fn lerp(u: f64, l: f64, s: f64) -> f64 {
    if s == 1.0 { l } else { u + s * (l - u) }
}

/// `scale` if `valid(scale)`, else the largest valid scale in `[1, scale)`
/// found by bisection (scale 1 is the validated spec itself).
pub(crate) fn clamp(scale: f64, valid: impl Fn(f64) -> bool) -> f64 {
    if scale <= 1.0 || valid(scale) {
        return scale;
    }
    // Halving from any finite `scale` reaches the limit to 2⁻⁴⁰ (relative)
    // in at most ~1100 steps (1e308 is 2¹⁰²⁴).
    let (mut ok, mut bad) = (1.0f64, scale);
    for _ in 0..1100 {
        if bad - ok <= 1e-12 * ok {
            break;
        }
        let mid = 0.5 * (ok + bad);
        if valid(mid) { ok = mid } else { bad = mid }
    }
    ok
}

/// Whether a triangle/trapezoid LMF is ordered, has a positive height and a
/// non-empty support, and lies under the triangle/trapezoid UMF at every
/// breakpoint of both (exact for piecewise-linear MFs). Tuners that move
/// the MFs check their candidates with it.
pub fn piecewise_valid(upper: &Mf, lower: &Mf) -> bool {
    let Some([a, b, c, d]) = lower.trapezoid() else { return false };
    let h = lower.height();
    let ordered = a <= b && b <= c && c <= d && a < d;
    if !(ordered && h > 0.0 && h <= upper.height()) {
        return false;
    }
    let (pu, nu) = upper.breakpoints();
    let (pl, nl) = lower.breakpoints();
    pu[..nu].iter().chain(&pl[..nl]).all(|&x| lower.eval(x) <= upper.eval(x) + 1e-12)
}

/// Why [`scale_source`] failed.
#[derive(Debug, thiserror::Error)]
pub enum FouSourceError {
    /// The input spec is invalid.
    #[error("the spec is invalid")]
    Invalid(Diagnostics),
    /// The FOU cannot be scaled.
    #[error(transparent)]
    Fou(#[from] FouError),
    /// The rewritten text did not format (a bug).
    #[error("the rewritten spec does not format")]
    Format(#[source] crate::format::FormatError),
    /// The rewritten text reads back as other sets than the scaled model's
    /// (a bug).
    #[error("the rewritten spec does not read back as the scaled sets")]
    Mismatch,
    /// The rewritten text did not validate (a bug).
    #[error("the rewritten spec is invalid:\n{0}")]
    Rewritten(Diagnostics),
}

/// `.fzl` text of `source` with its FOU scaled by `scale`: each changed
/// term's MFs are rewritten in place (comments, rules and every unchanged
/// term kept as written), then formatted by [`crate::format::format`]. The
/// result is checked to load and to give exactly [`scale_model`]'s sets.
pub fn scale_source(name: &str, source: &str, scale: f64) -> Result<String, FouSourceError> {
    let checked = crate::validate::check(name, source).map_err(FouSourceError::Invalid)?;
    let scaled = scale_model(&checked.model, scale)?;
    rewrite_sets(name, source, &checked.model, &scaled)
}

/// `.fzl` text of `source` (whose model is `old`) with each term's sets
/// replaced by `new`'s (same variables and terms in the same order, e.g.
/// from [`scale_model`] or a tuner): each changed term's MF text is
/// rewritten in place, an unchanged upper MF keeps its spelling, the rest
/// of the file (comments, rules) is kept, and the result is formatted by
/// [`crate::format::format`] and checked to read back as `new`'s sets.
/// Tri, trap and Gaussian sets can be written; a changed set of another
/// shape is [`FouSourceError::Mismatch`].
pub fn rewrite_sets(
    name: &str,
    source: &str,
    old: &Model,
    new: &Model,
) -> Result<String, FouSourceError> {
    let mut edits: Vec<(usize, usize, String)> = Vec::new();
    let vars = |m: &Model| m.inputs.iter().chain(&m.outputs).cloned().collect::<Vec<_>>();
    for (v0, v1) in vars(old).iter().zip(vars(new)) {
        for (t0, t1) in v0.terms.iter().zip(&v1.terms) {
            if t0.set != t1.set
                && let Some((start, end)) = mf_span(source, t0.location)
            {
                let written = &source[start..end];
                let text = match upper_text(written) {
                    Some(up) if t0.set.upper == t1.set.upper && t1.set.is_type1() => up.to_string(),
                    Some(up) if t0.set.upper == t1.set.upper => {
                        format!("{up} lower {}", mf_text(&t1.set.lower))
                    }
                    _ => set_text(&t1.set),
                };
                edits.push((start, end, text));
            }
        }
    }
    let mut text = source.to_string();
    edits.sort_by_key(|e| std::cmp::Reverse(e.0));
    for (start, end, mf) in edits {
        text.replace_range(start..end, &format!(" {mf}"));
    }
    let text = crate::format::format(&text).map_err(FouSourceError::Format)?;
    let again = crate::validate::check(name, &text).map_err(FouSourceError::Rewritten)?;
    if vars(&again.model)
        .iter()
        .zip(vars(new))
        .any(|(a, b)| a.terms.iter().zip(&b.terms).any(|(x, y)| x.set != y.set))
    {
        return Err(FouSourceError::Mismatch);
    }
    Ok(text)
}

/// The byte range between a term's `=` and its `;`, for the term whose
/// name starts at `at`.
fn mf_span(source: &str, at: Location) -> Option<(usize, usize)> {
    let line_start: usize =
        source.split_inclusive('\n').take((at.line as usize).saturating_sub(1)).map(str::len).sum();
    let line = &source[line_start..];
    let name = line_start + line.char_indices().nth((at.col as usize).saturating_sub(1))?.0;
    let eq = name + source[name..].find('=')? + 1;
    let semi = eq + source[eq..].find(';')?;
    Some((eq, semi))
}

/// The upper MF's text of a term's MF text (`tri(…) lower tri(…)` →
/// `tri(…)`), trimmed: an unchanged UMF keeps its spelling (`-pi`).
/// `None` without a `lower` clause (a constructor such as
/// `gauss_uncertain_sigma(…)` is rewritten whole).
fn upper_text(written: &str) -> Option<&str> {
    let bytes = written.as_bytes();
    let at = written.match_indices("lower").map(|(i, _)| i).find(|&i| {
        let before = i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        let j = i + "lower".len();
        let after = j >= bytes.len() || !(bytes[j].is_ascii_alphanumeric() || bytes[j] == b'_');
        before && after
    });
    Some(written[..at?].trim()).filter(|t| !t.is_empty())
}

/// A set as `.fzl` MF text (`tri(…) lower tri(…) height h`), numbers in
/// Rust's shortest round-trip form so that they read back bit for bit.
fn set_text(set: &It2Set) -> String {
    if let (Mf::GaussPlateau { m1, m2, sigma, h }, Mf::GaussValley { .. }) = (set.upper, set.lower)
    {
        return format!("gauss_uncertain_mean({m1}, {m2}, {sigma}){}", height(h));
    }
    if set.is_type1() {
        return mf_text(&set.upper);
    }
    format!("{} lower {}", mf_text(&set.upper), mf_text(&set.lower))
}

fn height(h: f64) -> String {
    if h == 1.0 { String::new() } else { format!(" height {h}") }
}

/// One MF as its `.fzl` call (`tri(…) height h`), numbers in Rust's
/// shortest round-trip form; empty for the MFs only a constructor writes
/// (`set_text` writes those as their constructor).
fn mf_text(m: &Mf) -> String {
    let Some(kind) = ShapeKind::from_keyword(m.name()) else { return String::new() };
    let mut args = Vec::new();
    m.fields(|field, value| match value {
        Param::Number(_) if field == "h" => {}
        Param::Number(v) => args.push(format!("{v}")),
        Param::Points(points) => args.extend(points.iter().map(|(x, y)| format!("({x}, {y})"))),
    });
    format!("{}({}){}", kind.keyword(), args.join(", "), height(m.height()))
}

//! Membership functions: known functions, argument counts, parameter order,
//! finiteness, universes, heights, and the lower MF staying below the upper.

use super::point_pool::intern;
use super::{Ctx, names, num};
use crate::core::{It2Set, Universe};
use crate::shapes::{Build, BuildNumbers, BuildPoints, Form, ShapeKind, ShapeSpec};
use crate::syntax::ast::{MfCall, Span, TermDecl};

/// Sample points of the dense `LMF ≤ UMF` check for Gaussian shapes.
pub const SAMPLES: usize = 2001;

/// Tolerance of the `LMF ≤ UMF` check.
pub const TOLERANCE: f64 = 1e-12;

/// Builds the IT2 set of a term, reporting every problem (`None` if any).
pub(crate) fn term_set(
    ctx: &mut Ctx<'_>,
    t: &TermDecl,
    var: &str,
    universe: Option<Universe>,
) -> Option<It2Set> {
    let upper = call(ctx, &t.upper, var, universe);
    let constructor = form(&t.upper) == Some(Form::Constructor);
    let lower = match &t.lower {
        None => None,
        Some((kw, _)) if constructor => {
            ctx.error_help(
                format!("`lower` is not allowed after `{}`", t.upper.func.name),
                *kw,
                "this constructor defines both the upper and the lower MF",
            );
            None
        }
        Some((_, mf)) if form(mf) == Some(Form::Constructor) => {
            ctx.error_help(
                format!("`{}` cannot be a lower MF", mf.func.name),
                mf.func.span,
                "it defines a whole IT2 set; use it as the term's only MF",
            );
            None
        }
        Some((_, mf)) => Some(call(ctx, mf, var, universe)),
    };
    let upper = upper?;
    let set = match (upper, lower) {
        (set, None) => set,
        (_, Some(None)) => return None,
        (up, Some(Some(low))) => It2Set { upper: up.upper, lower: low.upper },
    };
    if let (Some(u), Some((_, low)), false) = (universe, &t.lower, constructor) {
        let span = Span::new(low.func.span.start, low.args_span.end);
        if !lower_below_upper(ctx, &set, u, &t.name.name, span) {
            return None;
        }
    }
    Some(set)
}

/// The form of a call's shape (`None`: an unknown function).
fn form(mf: &MfCall) -> Option<Form> {
    ShapeKind::from_keyword(&mf.func.name).map(|k| k.spec().form)
}

/// Evaluates one call: `Some(set)` (type-1 for plain shapes, IT2 for the
/// constructors) if it is valid.
fn call(ctx: &mut Ctx<'_>, mf: &MfCall, var: &str, universe: Option<Universe>) -> Option<It2Set> {
    let fname = mf.func.name.as_str();
    let Some(kind) = ShapeKind::from_keyword(fname) else {
        let help = names::help(fname, &ShapeKind::keywords(), "membership functions");
        ctx.error_help(format!("unknown membership function `{fname}`"), mf.func.span, help);
        return None;
    };
    let shape = kind.spec();
    match shape.build {
        Build::Numbers(build) => numbers(ctx, mf, var, universe, shape, build),
        Build::Points(build) => points(ctx, mf, var, universe, shape, build),
    }
}

/// The height of a call (1 without `height`), and whether it is in (0, 1].
fn height(ctx: &mut Ctx<'_>, mf: &MfCall) -> (f64, bool) {
    match mf.height {
        None => (1.0, true),
        Some((_, h)) => {
            let ok = h.value > 0.0 && h.value <= 1.0;
            if !ok {
                ctx.error(format!("height {} is not in (0, 1]", num(h.value)), h.span);
            }
            (h.value, ok)
        }
    }
}

/// A call of a shape with number parameters ([`Build::Numbers`]).
fn numbers(
    ctx: &mut Ctx<'_>,
    mf: &MfCall,
    var: &str,
    universe: Option<Universe>,
    shape: &ShapeSpec,
    build: BuildNumbers,
) -> Option<It2Set> {
    let fname = mf.func.name.as_str();
    let params = shape.params;
    if let Some(p) = mf.points.first() {
        ctx.error_help(
            format!("`{fname}` takes numbers, not `(x, y)` points"),
            p.span,
            format!("write `{fname}({})`", params.join(", ")),
        );
        return None;
    }
    if mf.args.len() != params.len() {
        ctx.error_help(
            format!("`{fname}` takes {} arguments, found {}", params.len(), mf.args.len()),
            mf.args_span,
            format!("write `{fname}({})`", params.join(", ")),
        );
        return None;
    }
    let mut ok = true;
    for (arg, p) in mf.args.iter().zip(params.iter()) {
        if !arg.value.is_finite() {
            ctx.error(format!("parameter `{p}` of `{fname}` is not a finite number"), arg.span);
            ok = false;
        }
    }
    let (h, height_ok) = height(ctx, mf);
    if !(ok && height_ok) {
        return None;
    }
    let v: Vec<f64> = mf.args.iter().map(|a| a.value).collect();
    let (order, strict) = (shape.order, shape.strict);
    let (positive, located) = (shape.positive, shape.located);
    for &i in positive {
        if v[i] <= 0.0 {
            let msg = format!("`{}` of `{fname}` must be positive, found {}", params[i], num(v[i]));
            ctx.error(msg, mf.args[i].span);
            ok = false;
        }
    }
    for &(i, j) in shape.distinct {
        if v[i] == v[j] {
            let msg = format!(
                "`{}` and `{}` of `{fname}` must differ, found {}",
                params[i],
                params[j],
                num(v[i])
            );
            ctx.error(msg, mf.args[j].span);
            ok = false;
        }
    }
    for &(i, j) in order {
        if v[i] > v[j] || (strict && v[i] == v[j]) {
            let op = if strict { "<" } else { "<=" };
            ctx.error_help(
                format!(
                    "parameters of `{fname}` out of order: {} = {} is {} {} = {}",
                    params[i],
                    num(v[i]),
                    if strict { "not below" } else { "above" },
                    params[j],
                    num(v[j])
                ),
                mf.args[j].span,
                format!("`{fname}` needs {}", chain(params, order, op)),
            );
            ok = false;
        }
    }
    if let Some(u) = universe {
        for &i in located {
            if v[i] < u.lo || v[i] > u.hi {
                ctx.error(
                    format!(
                        "parameter `{}` = {} of `{fname}` is outside the universe [{}, {}] of `{var}`",
                        params[i],
                        num(v[i]),
                        num(u.lo),
                        num(u.hi)
                    ),
                    mf.args[i].span,
                );
                ok = false;
            }
        }
    }
    if !ok {
        return None;
    }
    build(&v, h)
}

/// A call of a shape with `(x, y)` point arguments ([`Build::Points`]):
/// at least two points, finite, `x` strictly increasing (reported at the
/// first point that is not right of its predecessor), `y` in `[0, 1]`, `x`
/// in the universe when the shape locates it.
fn points(
    ctx: &mut Ctx<'_>,
    mf: &MfCall,
    var: &str,
    universe: Option<Universe>,
    shape: &ShapeSpec,
    build: BuildPoints,
) -> Option<It2Set> {
    let fname = mf.func.name.as_str();
    let (px, py) = match *shape.params {
        [x, y] => (x, y),
        _ => ("x", "y"),
    };
    let form = format!("write `{fname}(({px}1, {py}1), ({px}2, {py}2), …)`");
    if let Some(a) = mf.args.first() {
        ctx.error_help(format!("`{fname}` takes `({px}, {py})` points, not numbers"), a.span, form);
        return None;
    }
    if mf.points.len() < 2 {
        ctx.error_help(
            format!("`{fname}` needs at least 2 points, found {}", mf.points.len()),
            mf.args_span,
            form,
        );
        return None;
    }
    let mut ok = true;
    for (k, p) in mf.points.iter().enumerate() {
        for (c, name) in [(p.x, px), (p.y, py)] {
            if !c.value.is_finite() {
                let msg =
                    format!("`{name}` of point {} of `{fname}` is not a finite number", k + 1);
                ctx.error(msg, c.span);
                ok = false;
            }
        }
    }
    let (h, height_ok) = height(ctx, mf);
    if !(ok && height_ok) {
        return None;
    }
    for (k, w) in mf.points.windows(2).enumerate() {
        let (prev, p) = (w[0], w[1]);
        if !(p.x.value > prev.x.value) {
            ctx.error_help(
                format!(
                    "points of `{fname}` out of order: point {} has {px} = {}, not above point {}'s {px} = {}",
                    k + 2,
                    num(p.x.value),
                    k + 1,
                    num(prev.x.value)
                ),
                p.span,
                format!("`{fname}` needs strictly increasing {px}: {px}1 < {px}2 < …"),
            );
            ok = false;
        }
    }
    for (k, p) in mf.points.iter().enumerate() {
        if !(0.0..=1.0).contains(&p.y.value) {
            ctx.error(
                format!(
                    "`{py}` = {} of point {} of `{fname}` is not in [0, 1]",
                    num(p.y.value),
                    k + 1
                ),
                p.y.span,
            );
            ok = false;
        }
    }
    if let Some(u) = universe.filter(|_| shape.located.contains(&0)) {
        for (k, p) in mf.points.iter().enumerate() {
            if p.x.value < u.lo || p.x.value > u.hi {
                ctx.error(
                    format!(
                        "`{px}` = {} of point {} of `{fname}` is outside the universe [{}, {}] of `{var}`",
                        num(p.x.value),
                        k + 1,
                        num(u.lo),
                        num(u.hi)
                    ),
                    p.x.span,
                );
                ok = false;
            }
        }
    }
    if !ok {
        return None;
    }
    let v: Vec<(f64, f64)> = mf.points.iter().map(|p| (p.x.value, p.y.value)).collect();
    build(intern(&v), h)
}

/// `a <= b <= c` from the ordered pairs.
fn chain(params: &[&str], order: &[(usize, usize)], op: &str) -> String {
    let mut s = String::new();
    for (k, &(i, j)) in order.iter().enumerate() {
        if k == 0 {
            s.push_str(params[i]);
        }
        s.push_str(&format!(" {op} {}", params[j]));
    }
    s
}

/// Reports the first point of the universe where the lower MF exceeds the
/// upper one. Exact for two piecewise-linear MFs (`tri`, `trap`, `ramp`,
/// `rectangle`, `discrete`, in any pairing): their difference is linear
/// between consecutive points of the union of both MFs' breakpoints (every
/// `x` of a `discrete` term included), so it is checked at those points
/// and at both one-sided limits of every piece. Other shapes are also
/// sampled densely. Returns whether the set is valid.
fn lower_below_upper(ctx: &mut Ctx<'_>, set: &It2Set, u: Universe, term: &str, span: Span) -> bool {
    let diff = |x: f64| set.lower.eval(x) - set.upper.eval(x);
    let linear = set.upper.is_piecewise_linear() && set.lower.is_piecewise_linear();
    let mut points = vec![u.lo, u.hi];
    for mf in [set.upper, set.lower] {
        let (bp, n) = mf.breakpoints();
        let xs = bp[..n].iter().copied().chain(mf.points().iter().map(|p| p.0));
        points.extend(xs.filter(|x| *x >= u.lo && *x <= u.hi));
    }
    points.sort_by(f64::total_cmp);
    points.dedup();
    // The leftmost violation found.
    let mut worst: Option<(f64, f64)> = None;
    let mut consider = |x: f64, d: f64| {
        if d > TOLERANCE && worst.is_none_or(|(wx, _)| x < wx) {
            worst = Some((x, d));
        }
    };
    for w in points.windows(2) {
        let (p, q) = (w[0], w[1]);
        consider(p, diff(p));
        if linear {
            // One-sided limits of the linear piece, extrapolated from 1/3, 2/3.
            let (x1, x2) = (p + (q - p) / 3.0, p + 2.0 * (q - p) / 3.0);
            let (d1, d2) = (diff(x1), diff(x2));
            consider(p, 2.0 * d1 - d2);
            consider(q, 2.0 * d2 - d1);
        }
    }
    if let Some(&last) = points.last() {
        consider(last, diff(last));
    }
    if !(linear) {
        for k in 0..SAMPLES {
            let x = u.sample(k, SAMPLES);
            consider(x, diff(x));
        }
    }
    if let Some((x, _)) = worst {
        let (lo, up) = (set.lower.eval(x), set.upper.eval(x));
        let help = if lo - up > TOLERANCE {
            format!("at x = {}: lower {} > upper {}", num(x), num(lo), num(up))
        } else {
            format!("just beside x = {}, where one of the MFs jumps", num(x))
        };
        let msg = format!("lower MF of `{term}` exceeds its upper MF near x = {}", num(x));
        ctx.error_help(msg, span, help);
        return false;
    }
    true
}

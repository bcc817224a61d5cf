//! The body of the generated `infer_interval`: the interpreter's
//! `Spec::eval_with`, unrolled for one model.

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use super::CodegenError;
use super::items::Names;
use super::literals::{
    algorithm, defuzzifier, float_array_in, float_in, hedge, index, it2_set, s_norm, t_norm,
    universe,
};
use crate::core::Defuzzifier;
use crate::model::{Antecedent, Model, TypeReduction};
use crate::plan::{OutputPlan, Plan};

fn mu_ident(input: usize) -> Ident {
    format_ident!("__mu_{}", input)
}

fn firing_ident(rule: usize) -> Ident {
    format_ident!("__f_{}", rule + 1)
}

/// Statements computing every output's `Interval`, ending in the
/// `{name}Interval { … }` expression.
pub(super) fn infer_body(
    model: &Model,
    plan: &Plan,
    names: &Names,
) -> Result<TokenStream, CodegenError> {
    Ok(scalar_body(model, plan, names, sparse_arms(model, plan).is_some()))
}

/// [`infer_body`] with sparse firing (`sparse`: the spec has segments worth
/// it, [`sparse_arms`]) or dense (every term and rule evaluated).
fn scalar_body(model: &Model, plan: &Plan, names: &Names, sparse: bool) -> TokenStream {
    let ftp = &names.ftp;
    let in_arms = reduced_in_arms(plan, sparse);
    if sparse && in_arms.iter().all(|&b| b) {
        return arm_dispatch_body(model, plan, names);
    }
    let (memberships, rules) = if sparse {
        (sparse_firing(model, plan, names, &in_arms), TokenStream::new())
    } else {
        (memberships(model, names), rule_firings(model, names))
    };
    let mut outputs = Vec::with_capacity(model.outputs.len());
    for (o, op) in plan.outputs.iter().enumerate() {
        let name = &names.outputs[o];
        let mode = if sparse { Mode::Sparse } else { Mode::Dense };
        let value = if in_arms[o] {
            let (tr, default) = (tr_ident(o), float_in(op.default, names.precision));
            quote!(fz::finish(#tr, #default))
        } else {
            output(model, plan, o, op, mode)
        };
        let doc = format!(
            " Output `{}`: {} rule(s), {} term(s).",
            model.outputs[o].name,
            model.rules.iter().filter(|r| r.consequents.iter().any(|c| c.0 == o)).count(),
            op.n_terms
        );
        outputs.push(quote! {
            #[doc = #doc]
            let #name: fz::Interval #ftp = #value;
        });
    }
    let interval = &names.interval;
    let fields = &names.outputs;
    let krate = &names.krate;
    let (t, s) = norm_consts(model, plan);
    quote! {
        use #krate::core as fz;
        #t
        #s
        #memberships
        #rules
        #(#outputs)*
        #interval { #(#fields),* }
    }
}

/// The most segment combinations for which sparse firing is generated (a
/// `match` arm per group of combinations with the same live rules); beyond
/// it, dense code evaluates every term and rule.
const MAX_SPARSE_COMBINATIONS: usize = 256;

/// Per output, whether each arm of sparse firing type-reduces it itself,
/// over the points of the terms its live rules conclude: centre of sets
/// with an algorithm that gives the same bits over those points as over
/// all terms ([`crate::core::tr::drops_weightless_points`], as the
/// interpreter does per segment combination; `exhaustive` with each end's
/// first point added, [`crate::core::tr::drops_weightless_points_but_first`]).
fn reduced_in_arms(plan: &Plan, sparse: bool) -> Vec<bool> {
    plan.outputs
        .iter()
        .map(|op| {
            sparse
                && plan.type_reduction == TypeReduction::CentreOfSets
                && (crate::core::tr::drops_weightless_points(plan.algorithm, op.n_terms)
                    || crate::core::tr::drops_weightless_points_but_first(plan.algorithm))
        })
        .collect()
}

/// `__tr_{o}`: output `o`'s type-reduced interval, from the arm of sparse
/// firing that ran (NaN when nothing fired).
fn tr_ident(output: usize) -> Ident {
    format_ident!("__tr_{}", output)
}

/// The inputs that some rule uses.
fn used_inputs(model: &Model) -> Vec<usize> {
    (0..model.inputs.len())
        .filter(|&i| model.rules.iter().any(|r| r.antecedent.atoms().iter().any(|a| a.0 == i)))
        .collect()
}

/// One `match` arm of sparse firing: the segment combinations (one segment
/// per used input) where exactly `rules` can fire, which need the terms
/// `terms` (`(input, term)`, ascending) evaluated.
struct Arm {
    combinations: Vec<Vec<usize>>,
    terms: Vec<(usize, usize)>,
    rules: Vec<usize>,
}

/// The arms of sparse firing, the largest group last (it becomes the `_`
/// arm); `None` when the segments do not pay (every input has a single
/// segment) or are too many ([`MAX_SPARSE_COMBINATIONS`]).
fn sparse_arms(model: &Model, plan: &Plan) -> Option<Vec<Arm>> {
    let used = used_inputs(model);
    let segs: Vec<&crate::plan::sparse::InputSegments> =
        used.iter().map(|&i| &plan.segments[i]).collect();
    let combinations = segs.iter().try_fold(1usize, |n, s| n.checked_mul(s.len()))?;
    if used.is_empty()
        || combinations > MAX_SPARSE_COMBINATIONS
        || segs.iter().all(|s| s.cuts.is_empty())
    {
        return None;
    }
    let mut arms: Vec<Arm> = Vec::new();
    let mut combo = vec![0usize; used.len()];
    loop {
        let live = |i: usize, t: usize| {
            used.iter().position(|&u| u == i).is_some_and(|k| segs[k].is_live(combo[k], t))
        };
        let rules: Vec<usize> = (0..model.rules.len())
            .filter(|&r| crate::plan::sparse::may_fire(&model.rules[r].antecedent, &live))
            .collect();
        let mut terms: Vec<(usize, usize)> = rules
            .iter()
            .flat_map(|&r| model.rules[r].antecedent.atoms())
            .filter(|&(i, t)| live(i, t))
            .collect();
        terms.sort_unstable();
        terms.dedup();
        match arms.iter_mut().find(|a| a.rules == rules && a.terms == terms) {
            Some(a) => a.combinations.push(combo.clone()),
            None => arms.push(Arm { combinations: vec![combo.clone()], terms, rules }),
        }
        // The next combination (the last input varies fastest).
        let mut k = used.len();
        loop {
            if k == 0 {
                let last = (0..arms.len()).max_by_key(|&a| (arms[a].combinations.len(), a))?;
                let biggest = arms.remove(last);
                arms.push(biggest);
                return Some(arms);
            }
            k -= 1;
            combo[k] += 1;
            if combo[k] < segs[k].len() {
                break;
            }
            combo[k] = 0;
        }
    }
}

/// Steps 1–3 with sparse firing: each used input clamped and placed in its
/// segment ([`crate::plan::sparse`]), then one `match` over the segments
/// whose arms evaluate only the live terms and rules and merge the firings
/// into `__acc_{output}` (per term in rule order, as the dense code does).
fn sparse_firing(model: &Model, plan: &Plan, names: &Names, in_arms: &[bool]) -> TokenStream {
    let mut out = TokenStream::new();
    for i in 0..model.inputs.len() {
        out.extend(term_consts(model, names, i));
        out.extend(placement(model, plan, names, i));
    }
    out.extend(acc_decls(model, plan, names));
    let Some(arms) = sparse_arms(model, plan) else {
        return out;
    };
    let scrutinee = segments_scrutinee(model);
    let n_arms = arms.len();
    let arms = arms.iter().enumerate().map(|(a, arm)| {
        let pattern = arm_pattern(arm, a + 1 == n_arms);
        let body = arm_body(model, plan, names, arm, in_arms);
        let live_doc = live_comment(model, arm);
        quote! {
            #[doc = #live_doc]
            #pattern => { #body }
        }
    });
    let reduced: Vec<Ident> =
        (0..plan.outputs.len()).filter(|&o| in_arms[o]).map(tr_ident).collect();
    if reduced.is_empty() {
        let doc = SPARSE_DOC;
        out.extend(quote! {
            #[doc = #doc]
            match #scrutinee {
                #(#arms)*
            }
        });
    } else {
        let (ftp, n) = (&names.ftp, index(reduced.len()));
        let doc = reduced_doc(model, in_arms);
        out.extend(quote! {
            #[doc = #doc]
            let [#(#reduced),*]: [fz::Interval #ftp; #n] = match #scrutinee {
                #(#arms)*
            };
        });
    }
    out
}

const SPARSE_DOC: &str = " Only the terms and rules that can be non-zero in the inputs' segments \
                          are evaluated; the others are exactly `[0, 0]` and merging them would \
                          change no bit.";

/// [`SPARSE_DOC`], and which outputs each arm type-reduces.
fn reduced_doc(model: &Model, in_arms: &[bool]) -> String {
    format!(
        "{SPARSE_DOC} Each arm then type-reduces {} over the terms its rules conclude.",
        (0..model.outputs.len())
            .filter(|&o| in_arms[o])
            .map(|o| format!("`{}`", model.outputs[o].name))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// `__S_{i}_{k}`: the `It2Set` constants of input `i`'s terms (none for an
/// input no rule uses).
fn term_consts(model: &Model, names: &Names, i: usize) -> TokenStream {
    let var = &model.inputs[i];
    if !used_inputs(model).contains(&i) {
        return TokenStream::new();
    }
    let consts = var.terms.iter().enumerate().map(|(k, t)| {
        let c = format_ident!("__S_{}_{}", i, k);
        let set = it2_set(&t.set);
        let doc = format!(
            " `{}` is `{}` = {} ({}:{}:{})",
            var.name, t.name, t.source, names.spec_path, t.location.line, t.location.col
        );
        quote! {
            #[doc = #doc]
            const #c: fz::It2Set = #set;
        }
    });
    quote!(#(#consts)*)
}

/// `let (__x_{i}, __seg_{i}) = …`: input `i` clamped to its universe and
/// placed in its segment (`let _ = x;` for an input no rule uses).
fn placement(model: &Model, plan: &Plan, names: &Names, i: usize) -> TokenStream {
    let (var, x) = (&model.inputs[i], &names.inputs[i]);
    if !used_inputs(model).contains(&i) {
        let doc = format!(" Input `{}` is used by no rule.", var.name);
        return quote! { #[doc = #doc] let _ = #x; };
    }
    let segs = &plan.segments[i];
    let u = universe(var.universe);
    let (xi, seg) = (format_ident!("__x_{}", i), format_ident!("__seg_{}", i));
    let cuts = float_array_in(&segs.cuts, names.precision);
    let ft = &names.ft;
    let n_cuts = index(segs.cuts.len());
    let nan = index(segs.nan());
    let doc = format!(
        " `{}` clamped to its universe, and its segment: the number of its terms' support \
         bounds below it ({}: NaN, where no term is live).",
        var.name,
        segs.nan()
    );
    let some = if segs.cuts.is_empty() {
        quote!((x, 0))
    } else {
        quote! {{
            const __CUTS: [#ft; #n_cuts] = #cuts;
            (x, fz::segment(x, &__CUTS))
        }}
    };
    quote! {
        #[doc = #doc]
        let (#xi, #seg): (#ft, usize) = match #u.clamp(#x) {
            ::core::option::Option::Some(x) => #some,
            ::core::option::Option::None => (0.0, #nan),
        };
    }
}

/// `let mut __acc_{o} = [Interval::ZERO; n]` for every output.
fn acc_decls(model: &Model, plan: &Plan, names: &Names) -> TokenStream {
    let mut out = TokenStream::new();
    for (o, op) in plan.outputs.iter().enumerate() {
        let acc = acc_ident(o);
        let n = index(op.n_terms);
        let var = &model.outputs[o];
        let doc = match plan.type_reduction {
            TypeReduction::CentreOfSets => format!(
                " The merged firing of each term of `{}` ({}), whose centroids `[c_l, c_r]` \
                 are {}.",
                var.name,
                var.terms.iter().map(|t| t.name.as_str()).collect::<Vec<_>>().join(", "),
                op.centroids
                    .iter()
                    .map(|c| format!("[{:?}, {:?}]", c.lo, c.hi))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            TypeReduction::Centroid => {
                format!(" The merged firing of each term of `{}`.", var.name)
            }
        };
        let ftp = &names.ftp;
        out.extend(quote! {
            #[doc = #doc]
            let mut #acc: [fz::Interval #ftp; #n] = [fz::Interval::ZERO; #n];
        });
    }
    out
}

/// The scrutinee of the `match` on segments: the used input's segment, or
/// the tuple of them.
fn segments_scrutinee(model: &Model) -> TokenStream {
    let segs_of: Vec<Ident> =
        used_inputs(model).iter().map(|&i| format_ident!("__seg_{}", i)).collect();
    match segs_of.as_slice() {
        [one] => quote!(#one),
        more => quote!((#(#more),*)),
    }
}

/// The pattern of an arm: its segment combinations, or `_` for the last.
fn arm_pattern(arm: &Arm, last: bool) -> TokenStream {
    if last {
        return quote!(_);
    }
    let pats = arm.combinations.iter().map(|c| {
        let c = c.iter().map(|&s| index(s));
        quote!((#(#c),*))
    });
    quote!(#(#pats)|*)
}

/// The body of an arm: its live terms evaluated, its rules fired and merged
/// into `__acc_{o}`, then (`in_arms`) the outputs type-reduced in the arm,
/// the block's value `[__tr_{o}, …]`.
fn arm_body(model: &Model, plan: &Plan, names: &Names, arm: &Arm, in_arms: &[bool]) -> TokenStream {
    let acc_fn = match plan.type_reduction {
        TypeReduction::CentreOfSets => quote!(fz::accumulate_sum),
        TypeReduction::Centroid => quote!(fz::accumulate_max),
    };
    let mut body = TokenStream::new();
    for &(i, t) in &arm.terms {
        let (mu, c, xi) =
            (mu_term_ident(i, t), format_ident!("__S_{}_{}", i, t), format_ident!("__x_{}", i));
        let ftp = &names.ftp;
        // The input is never NaN here (NaN has a segment of its own, where
        // no term is live): `eval_valid` skips the NaN test.
        body.extend(quote!(let #mu: fz::Interval #ftp = #c.eval_valid(#xi);));
    }
    for &r in &arm.rules {
        let rule = &model.rules[r];
        let f = firing_ident(r);
        let live = |i: usize, t: usize| arm.terms.contains(&(i, t));
        let expr = rule_expr(model, names, rule, &|i, t| {
            if live(i, t) {
                let mu = mu_term_ident(i, t);
                quote!(#mu)
            } else {
                quote!(fz::Interval::ZERO)
            }
        });
        let doc = rule_doc(names, r, rule);
        let ftp = &names.ftp;
        let merges = rule.consequents.iter().map(|&(o, term)| {
            let (acc, term) = (acc_ident(o), index(term));
            quote!(#acc_fn(&mut #acc[#term], #f);)
        });
        body.extend(quote! {
            #[doc = #doc]
            let #f: fz::Interval #ftp = #expr;
            #(#merges)*
        });
    }
    let reduced: Vec<Ident> = (0..plan.outputs.len())
        .filter(|&o| in_arms[o])
        .map(|o| {
            body.extend(arm_reduction(model, plan, names, arm, o));
            tr_ident(o)
        })
        .collect();
    if !reduced.is_empty() {
        body.extend(quote!([#(#reduced),*]));
    }
    body
}

/// Centre-of-sets type reduction of output `o` in a sparse-firing arm: KM
/// over the points of the terms that the arm's rules conclude, in each
/// end's centroid order (every other term fires exactly `[0, 0]`, and KM
/// drops such points first: the same bits as over all terms). With no
/// such term, nothing can fire: NaN, which becomes the default.
fn arm_reduction(model: &Model, plan: &Plan, names: &Names, arm: &Arm, o: usize) -> TokenStream {
    let concluded =
        |t: usize| arm.rules.iter().any(|&r| model.rules[r].consequents.contains(&(o, t)));
    let (op, var) = (&plan.outputs[o], &model.outputs[o]);
    let [left, right] = op.points_where(concluded);
    let (tr, ft, ftp) = (tr_ident(o), &names.ft, &names.ftp);
    let nothing_concluded = left.is_empty();
    // `exhaustive` also needs each end's first point, weightless or not
    // (`drops_weightless_points_but_first`).
    let [left, right] = if crate::core::tr::drops_weightless_points_but_first(plan.algorithm) {
        let (first_l, first_r) = (op.order_l.first().copied(), op.order_r.last().copied());
        let [left, _] = op.points_where(|t| concluded(t) || Some(t) == first_l);
        let [_, right] = op.points_where(|t| concluded(t) || Some(t) == first_r);
        [left, right]
    } else {
        [left, right]
    };
    if nothing_concluded {
        let doc = format!(" No rule here concludes `{}`: nothing fired.", var.name);
        return quote! {
            #[doc = #doc]
            let #tr: fz::Interval #ftp = fz::Interval::new(#ft::NAN, #ft::NAN);
        };
    }
    let acc = acc_ident(o);
    let end = |points: &[(usize, f64)]| {
        let x: Vec<f64> = points.iter().map(|p| p.1).collect();
        let x = float_array_in(&x, names.precision);
        let t = points.iter().map(|p| index(p.0));
        let (t2, t3) = (t.clone(), t);
        (x, quote!([#(#acc[#t2].lo),*]), quote!([#(#acc[#t3].hi),*]))
    };
    let ((xl, lo_l, up_l), (xr, lo_r, up_r)) = (end(&left), end(&right));
    let alg = algorithm(plan.algorithm);
    let names_of =
        |points: &[(usize, f64)]| term_list(var, &points.iter().map(|p| p.0).collect::<Vec<_>>());
    let doc = if crate::core::tr::drops_weightless_points_but_first(plan.algorithm) {
        format!(
            " `{}` over the terms concluded here and each end's first (left {}, right {}; \
             the others fire `[0, 0]`), `c_l` and `c_r` ascending.",
            var.name,
            names_of(&left),
            names_of(&right)
        )
    } else {
        format!(
            " `{}` over the terms concluded here ({}; the others fire `[0, 0]`), \
             `c_l` and `c_r` ascending.",
            var.name,
            names_of(&left)
        )
    };
    quote! {
        #[doc = #doc]
        let #tr: fz::Interval #ftp =
            fz::reduce_interval(#alg, &#xl, &#lo_l, &#up_l, &#xr, &#lo_r, &#up_r);
    }
}

/// ` Live: rules 2, 7 (d_rt is S, M; theta_rt is N, Z).` for an arm.
fn live_comment(model: &Model, arm: &Arm) -> String {
    if arm.rules.is_empty() {
        return " No rule can fire.".to_string();
    }
    let rules = arm.rules.iter().map(|r| (r + 1).to_string()).collect::<Vec<_>>().join(", ");
    let mut by_input: Vec<String> = Vec::new();
    for (i, var) in model.inputs.iter().enumerate() {
        let terms: Vec<&str> = arm
            .terms
            .iter()
            .filter(|p| p.0 == i)
            .map(|&(_, t)| var.terms[t].name.as_str())
            .collect();
        if !terms.is_empty() {
            by_input.push(format!("{} is {}", var.name, terms.join(", ")));
        }
    }
    let s = if arm.rules.len() == 1 { "" } else { "s" };
    format!(" Rule{s} {rules} ({}).", by_input.join("; "))
}

fn mu_term_ident(input: usize, term: usize) -> Ident {
    format_ident!("__mu_{}_{}", input, term)
}

fn acc_ident(output: usize) -> Ident {
    format_ident!("__acc_{}", output)
}

/// ` Rule 7 (spec.fzl:12:5): if … then …`.
fn rule_doc(names: &Names, r: usize, rule: &crate::model::Rule) -> String {
    format!(
        " Rule {} ({}:{}:{}): {}",
        r + 1,
        names.spec_path,
        rule.location.line,
        rule.location.col,
        rule.text
    )
}

/// A rule's (weighted, thresholded) firing expression, with `atom(input,
/// term)` for each clause's membership.
fn rule_expr(
    model: &Model,
    names: &Names,
    rule: &crate::model::Rule,
    atom: &dyn Fn(usize, usize) -> TokenStream,
) -> TokenStream {
    let mut expr = condition_with(&rule.antecedent, atom);
    if rule.weight != 1.0 {
        let w = float_in(rule.weight, names.precision);
        expr = quote!(#expr.scale(#w));
    }
    let t = model.settings.activation_threshold;
    if t > 0.0 {
        let t = float_in(t, names.precision);
        expr = quote!(fz::activate(#expr, #t));
    }
    expr
}

/// Step 1: clamp each used input and evaluate its terms.
fn memberships(model: &Model, names: &Names) -> TokenStream {
    let ftp = &names.ftp;
    let mut out = TokenStream::new();
    for (i, var) in model.inputs.iter().enumerate() {
        let x = &names.inputs[i];
        let used = model.rules.iter().any(|r| r.antecedent.atoms().iter().any(|a| a.0 == i));
        if !used {
            let doc = format!(" Input `{}` is used by no rule.", var.name);
            out.extend(quote! { #[doc = #doc] let _ = #x; });
            continue;
        }
        let mu = mu_ident(i);
        let n = index(var.terms.len());
        let u = universe(var.universe);
        let consts = term_consts(model, names, i);
        let sets = (0..var.terms.len()).map(|k| {
            let c = format_ident!("__S_{}_{}", i, k);
            quote!(#c.eval_valid(x))
        });
        let doc = format!(
            " Memberships of `{}` in its terms {} (NaN: all `[0, 0]`).",
            var.name,
            var.terms.iter().map(|t| t.name.as_str()).collect::<Vec<_>>().join(", ")
        );
        out.extend(quote! {
            #consts
            #[doc = #doc]
            let #mu: [fz::Interval #ftp; #n] = {
                let x = #u.clamp_nan(#x);
                [#(#sets),*]
            };
        });
    }
    out
}

/// Step 2: each rule's (weighted) firing interval, once for all outputs.
fn rule_firings(model: &Model, names: &Names) -> TokenStream {
    let ftp = &names.ftp;
    let mut out = TokenStream::new();
    for (r, rule) in model.rules.iter().enumerate() {
        let f = firing_ident(r);
        let expr = rule_expr(model, names, rule, &|i, t| {
            let (mu, t) = (mu_ident(i), index(t));
            quote!(#mu[#t])
        });
        let doc = rule_doc(names, r, rule);
        out.extend(quote! {
            #[doc = #doc]
            let #f: fz::Interval #ftp = #expr;
        });
    }
    out
}

/// A rule condition as one expression, evaluated in the order of the
/// interpreter's postfix program (`plan::Op`): left operand, right
/// operand, connective; a clause's hedges innermost first.
fn condition_with(a: &Antecedent, atom: &dyn Fn(usize, usize) -> TokenStream) -> TokenStream {
    match a {
        Antecedent::Is { input, term, hedges } => {
            let mut e = atom(*input, *term);
            for &h in hedges.iter().rev() {
                let h = hedge(h);
                e = quote!(#h.apply_interval(#e));
            }
            e
        }
        Antecedent::And(x, y) => {
            let (x, y) = (condition_with(x, atom), condition_with(y, atom));
            quote!(fz::firing(__T, #x, #y))
        }
        Antecedent::Or(x, y) => {
            let (x, y) = (condition_with(x, atom), condition_with(y, atom));
            quote!(fz::disjunction(__S, #x, #y))
        }
    }
}

/// How the firings reach an output's type reduction.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Every rule's `__f_{r}` exists; merge them here.
    Dense,
    /// Sparse firing already merged them into `__acc_{o}`.
    Sparse,
}

/// Steps 3–5 for output `o`.
fn output(model: &Model, plan: &Plan, o: usize, op: &OutputPlan, mode: Mode) -> TokenStream {
    let n_terms = index(op.n_terms);
    let acc_fn = match (plan.type_reduction, mode) {
        (TypeReduction::CentreOfSets, _) => quote!(fz::accumulate_sum),
        (TypeReduction::Centroid, _) => quote!(fz::accumulate_max),
    };
    let accumulate = model.rules.iter().enumerate().filter_map(|(r, rule)| {
        let &(_, term) = rule.consequents.iter().find(|c| c.0 == o)?;
        let (f, term) = (firing_ident(r), index(term));
        Some(quote!(#acc_fn(&mut acc[#term], #f);))
    });
    let alg = algorithm(plan.algorithm);
    let p = model.settings.precision;
    let ft = match p {
        crate::model::Precision::F64 => quote!(f64),
        crate::model::Precision::F32 => quote!(f32),
    };
    let default = float_in(op.default, p);
    let reduce = match plan.type_reduction {
        TypeReduction::CentreOfSets => {
            let cl = float_array_in(&op.cl_sorted, p);
            let cr = float_array_in(&op.cr_sorted, p);
            let (lo_l, up_l) = (gather(&op.order_l, false), gather(&op.order_l, true));
            let (lo_r, up_r) = (gather(&op.order_r, false), gather(&op.order_r, true));
            let doc_c = format!(
                " The left centroids `c_l`, ascending (terms {}); the centroids `[c_l, c_r]` \
                 in declaration order: {}.",
                term_list(&model.outputs[o], &op.order_l),
                op.centroids
                    .iter()
                    .map(|c| format!("[{:?}, {:?}]", c.lo, c.hi))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            let doc_r = format!(
                " The right centroids `c_r`, ascending (terms {}).",
                term_list(&model.outputs[o], &op.order_r)
            );
            quote! {
                #[doc = #doc_c]
                const __CL: [#ft; #n_terms] = #cl;
                #[doc = #doc_r]
                const __CR: [#ft; #n_terms] = #cr;
                let lo_l = #lo_l;
                let up_l = #up_l;
                let lo_r = #lo_r;
                let up_r = #up_r;
                fz::finish(
                    fz::reduce_interval(#alg, &__CL, &lo_l, &up_l, &__CR, &lo_r, &up_r),
                    #default,
                )
            }
        }
        TypeReduction::Centroid => {
            let n = index(op.samples.len());
            let nt = index(op.samples.len() * op.n_terms);
            let samples = float_array_in(&op.samples, p);
            let support = op.support.iter().map(|&(s, e)| {
                let (s, e) = (index(s), index(e));
                quote!((#s, #e))
            });
            let lower = float_array_in(&op.lower, p);
            let upper = float_array_in(&op.upper, p);
            let doc = match model.settings.sampling {
                crate::model::Sampling::Endpoints => format!(
                    " `linspace({:?}, {:?}, {})`.",
                    op.universe.lo,
                    op.universe.hi,
                    op.samples.len()
                ),
                crate::model::Sampling::Midpoint => format!(
                    " The midpoints of {} equal intervals of `[{:?}, {:?}]`.",
                    op.samples.len(),
                    op.universe.lo,
                    op.universe.hi
                ),
            };
            let reduced = match plan.defuzzifier {
                Defuzzifier::Centroid => quote! {
                    /// The samples the fired terms can weigh (the hull of their supports).
                    let __hull = fz::aggregate(__T, &acc, &__LOWER, &__UPPER, &__SUPPORT, &mut lo, &mut up);
                    fz::finish(fz::reduce_centroid(#alg, &__Y, &lo, &up, __hull), #default)
                },
                d => {
                    let d = defuzzifier(d);
                    quote! {
                        fz::aggregate(__T, &acc, &__LOWER, &__UPPER, &__SUPPORT, &mut lo, &mut up);
                        // A type-1 controller: the aggregated set is `up` (= `lo`).
                        fz::finish(fz::defuzzify(#d, #alg, &__Y, &up), #default)
                    }
                }
            };
            quote! {
                #[doc = #doc]
                static __Y: [#ft; #n] = #samples;
                /// `LMF_t(y_k)` at `t * N + k`.
                static __LOWER: [#ft; #nt] = #lower;
                /// `UMF_t(y_k)` at `t * N + k`.
                static __UPPER: [#ft; #nt] = #upper;
                /// Per term, the samples `[start, end)` where it is not 0.
                static __SUPPORT: [(usize, usize); #n_terms] = [#(#support),*];
                let mut lo: [#ft; #n] = [0.0; #n];
                let mut up: [#ft; #n] = [0.0; #n];
                #reduced
            }
        }
    };
    let accumulate: Vec<TokenStream> = accumulate.collect();
    let (zero, ty) = match p {
        crate::model::Precision::F64 => (quote!(fz::Interval::ZERO), quote!(fz::Interval)),
        crate::model::Precision::F32 => (quote!(fz::Interval::ZERO), quote!(fz::Interval<f32>)),
    };
    let acc = if mode == Mode::Sparse {
        let a = acc_ident(o);
        quote!(let acc = #a;)
    } else if accumulate.is_empty() {
        quote!(let acc: [#ty; #n_terms] = [#zero; #n_terms];)
    } else {
        quote!(let mut acc: [#ty; #n_terms] = [#zero; #n_terms];)
    };
    let accumulate = if mode == Mode::Sparse { Vec::new() } else { accumulate };
    quote! {{
        #acc
        #(#accumulate)*
        #reduce
    }}
}

/// The body of the generated `infer_lanes`: a loop over the
/// [`crate::core::lanes::LANES`] lanes around the scalar inference of one
/// lane, so that every lane runs the scalar code itself, bit for bit
/// `infer_interval` by construction.
///
/// Where every step is branch-free ([`vectorises`]) the loop holds the
/// dense body (every term and rule, no `match` on segments), and LLVM's
/// loop vectoriser compiles the whole body once for all lanes: its
/// comparisons become selects and each operation one packed instruction
/// for 8 lanes (AVX-512) or 4 (AVX2). Elsewhere (KM's data-dependent
/// iterations, centroid type reduction, shapes or hedges that call libm)
/// nothing would vectorise, and the loop calls `infer_scalar`, the body of
/// `infer_interval` (sparse firing where it pays): the fastest scalar code.
pub(super) fn lanes_body(model: &Model, plan: &Plan, names: &Names) -> TokenStream {
    let (ty, inputs, interval) = (&names.ty, &names.inputs, &names.interval);
    let lane = if vectorises(model, plan) {
        let body = scalar_body(model, plan, names, false);
        quote! {
            /// The dense scalar inference of lane `__l` (branch-free: the
            /// loop vectorises).
            let __y: #interval = { #body };
        }
    } else {
        quote! {
            /// Lane `__l` by the code of `infer_interval` (not branch-free:
            /// the lanes run one after the other).
            let __y: #interval = #ty::infer_scalar(#(#inputs),*);
        }
    };
    let n_out = index(model.outputs.len());
    let (ft, super::items::LaneTypes { count, intervals, .. }) = (&names.ft, names.lane_types());
    let store = names.outputs.iter().enumerate().map(|(o, f)| {
        let o = index(o);
        quote! {
            __out[#o].lo[__l] = __y.#f.lo;
            __out[#o].hi[__l] = __y.#f.hi;
        }
    });
    quote! {
        let mut __out = [#intervals::ZERO; #n_out];
        for __l in 0..#count {
            #(let #inputs: #ft = #inputs[__l];)*
            #lane
            #(#store)*
        }
        __out
    }
}

/// Whether the dense scalar body is branch-free, so that a loop of it over
/// lanes vectorises: centre-of-sets type reduction by a branch-free
/// algorithm (`exhaustive`, `nie_tan`), every term of a used input a
/// triangle or a trapezoid (the other shapes call libm or search tables),
/// and no hedge but `not` and `very` (the others take square roots).
pub(super) fn vectorises(model: &Model, plan: &Plan) -> bool {
    use crate::core::{Hedge, Mf, TrAlgorithm};
    let linear = |m: &Mf| matches!(m, Mf::Tri { .. } | Mf::Trap { .. });
    let arithmetic_hedges = |a: &Antecedent| {
        let mut plain = true;
        a.visit(&mut |c| {
            if let Antecedent::Is { hedges, .. } = c {
                plain &= hedges.iter().all(|h| matches!(h, Hedge::Not | Hedge::Very));
            }
        });
        plain
    };
    plan.type_reduction == TypeReduction::CentreOfSets
        && matches!(plan.algorithm, TrAlgorithm::Exhaustive | TrAlgorithm::NieTan)
        && used_inputs(model).iter().all(|&i| {
            model.inputs[i].terms.iter().all(|t| linear(&t.set.upper) && linear(&t.set.lower))
        })
        && model.rules.iter().all(|r| arithmetic_hedges(&r.antecedent))
}

/// Term names in the given order: `Z, UM, M, F`.
/// `[acc[t].lo, …]` (or `.hi`) for the terms `order`: one end of each
/// consequent's accumulated firing, in the order of its sorted centroids.
fn gather(order: &[usize], hi: bool) -> TokenStream {
    let items = order.iter().map(|&t| {
        let t = index(t);
        if hi { quote!(acc[#t].hi) } else { quote!(acc[#t].lo) }
    });
    quote!([#(#items),*])
}

fn term_list(v: &crate::model::Variable, order: &[usize]) -> String {
    order.iter().map(|&t| v.terms[t].name.as_str()).collect::<Vec<_>>().join(", ")
}

/// The `__T` (t-norm) and `__S` (s-norm) constants of a body, each only
/// when something uses it: `and` or centroid aggregation, `or`.
fn norm_consts(model: &Model, plan: &Plan) -> (TokenStream, TokenStream) {
    let t_used = plan.type_reduction == TypeReduction::Centroid
        || model.rules.iter().any(|r| r.antecedent.uses_and());
    let t = if t_used {
        let t = t_norm(plan.t_norm);
        quote!(const __T: fz::TNorm = #t;)
    } else {
        TokenStream::new()
    };
    let s = if model.rules.iter().any(|r| r.antecedent.uses_or()) {
        let s = s_norm(plan.s_norm);
        quote!(const __S: fz::SNorm = #s;)
    } else {
        TokenStream::new()
    };
    (t, s)
}

/// The arms of sparse firing as functions of their own, when every output
/// is type-reduced in the arms ([`reduced_in_arms`]): `segments` (the used
/// inputs clamped and placed in their segments) and `infer_arm::<ARM>`
/// (one arm, numbered in `match` order); `infer_scalar` is then the `match`
/// on the segments calling `infer_arm`, and a sparse batch
/// ([`crate::core::arms`]) runs the same `infer_arm` in lanes.
pub(super) struct ArmItems {
    /// The `segments` and `infer_arm` functions.
    pub items: TokenStream,
    /// The number of arms.
    pub count: usize,
    /// Per combination of the used inputs' segments (the last input
    /// fastest), its arm.
    pub arm_of: Vec<usize>,
    /// The used inputs (the arguments of `infer_arm`).
    pub used: Vec<usize>,
}

/// [`ArmItems`] for a spec whose arms type-reduce every output, else `None`.
pub(super) fn arm_items(model: &Model, plan: &Plan, names: &Names) -> Option<ArmItems> {
    let arms = sparse_arms(model, plan)?;
    let in_arms = reduced_in_arms(plan, true);
    if !in_arms.iter().all(|&b| b) {
        return None;
    }
    let (krate, ft, ftp, interval) = (&names.krate, &names.ft, &names.ftp, &names.interval);
    let used = used_inputs(model);
    let inputs = &names.inputs;
    let xs: Vec<Ident> = used.iter().map(|&i| format_ident!("__x_{}", i)).collect();
    let segs: Vec<Ident> = used.iter().map(|&i| format_ident!("__seg_{}", i)).collect();
    let n_used = index(used.len());
    let placements = (0..model.inputs.len()).map(|i| placement(model, plan, names, i));
    let consts = (0..model.inputs.len()).map(|i| term_consts(model, names, i));
    let accs = acc_decls(model, plan, names);
    let (t, s) = norm_consts(model, plan);
    let count = arms.len();
    let bodies = arms.iter().enumerate().map(|(a, arm)| {
        let pattern = if a + 1 == count {
            quote!(_)
        } else {
            let a = index(a);
            quote!(#a)
        };
        let body = arm_body(model, plan, names, arm, &in_arms);
        let live_doc = live_comment(model, arm);
        quote! {
            #[doc = #live_doc]
            #pattern => { #body }
        }
    });
    let reduced: Vec<Ident> = (0..plan.outputs.len()).map(tr_ident).collect();
    let n_out = index(reduced.len());
    let reduced_doc = reduced_doc(model, &in_arms);
    let outputs = plan.outputs.iter().enumerate().map(|(o, op)| {
        let (name, tr, default) =
            (&names.outputs[o], tr_ident(o), float_in(op.default, names.precision));
        let doc = format!(
            " Output `{}`: {} rule(s), {} term(s).",
            model.outputs[o].name,
            model.rules.iter().filter(|r| r.consequents.iter().any(|c| c.0 == o)).count(),
            op.n_terms
        );
        quote! {
            #[doc = #doc]
            let #name: fz::Interval #ftp = fz::finish(#tr, #default);
        }
    });
    let fields = &names.outputs;
    let items = quote! {
        /// The inputs that rules use, clamped to their universes, and the
        /// segments they fall in (steps 1 of `infer_scalar` and of the
        /// sparse batch).
        #[inline(always)]
        #[allow(unused_doc_comments)]
        fn segments(#(#inputs: #ft),*) -> ([#ft; #n_used], [usize; #n_used]) {
            use #krate::core as fz;
            #(#placements)*
            ([#(#xs),*], [#(#segs),*])
        }

        /// Arm `ARM` of sparse firing (numbered as in `infer_scalar`'s
        /// `match`) on inputs clamped by [`Self::segments`]: only its live
        /// terms and rules, and the type reduction over the terms they
        /// conclude.
        #[inline(always)]
        #[allow(unused_doc_comments)]
        fn infer_arm<const ARM: usize>(#(#xs: #ft),*) -> #interval {
            use #krate::core as fz;
            #t
            #s
            #(#consts)*
            #accs
            #[doc = #reduced_doc]
            let [#(#reduced),*]: [fz::Interval #ftp; #n_out] = match ARM {
                #(#bodies)*
            };
            #(#outputs)*
            #interval { #(#fields),* }
        }
    };
    let strides: Vec<usize> = {
        let lens: Vec<usize> = used.iter().map(|&i| plan.segments[i].len()).collect();
        (0..lens.len()).map(|k| lens[k + 1..].iter().product()).collect()
    };
    let total: usize = used.iter().map(|&i| plan.segments[i].len()).product();
    let mut arm_of = vec![0usize; total];
    for (a, arm) in arms.iter().enumerate() {
        for c in &arm.combinations {
            let flat: usize = c.iter().zip(&strides).map(|(s, k)| s * k).sum();
            arm_of[flat] = a;
        }
    }
    Some(ArmItems { items, count, arm_of, used })
}

/// `infer_scalar`'s body in the [`ArmItems`] form: the segments, then the
/// `match` on them calling each combination's `infer_arm`.
fn arm_dispatch_body(model: &Model, plan: &Plan, names: &Names) -> TokenStream {
    let Some(arms) = sparse_arms(model, plan) else {
        return TokenStream::new();
    };
    let (ty, inputs) = (&names.ty, &names.inputs);
    let used = used_inputs(model);
    let xs: Vec<Ident> = used.iter().map(|&i| format_ident!("__x_{}", i)).collect();
    let segs: Vec<Ident> = used.iter().map(|&i| format_ident!("__seg_{}", i)).collect();
    // One `match` on the flat number of the combination (the last input
    // fastest), which LLVM compiles to one jump table, instead of a tuple
    // `match` (a jump table per input).
    let strides: Vec<usize> = {
        let lens: Vec<usize> = used.iter().map(|&i| plan.segments[i].len()).collect();
        (0..lens.len()).map(|k| lens[k + 1..].iter().product()).collect()
    };
    let scrutinee = segs.iter().zip(&strides).map(|(s, &k)| {
        if k == 1 {
            quote!(#s)
        } else {
            let k = index(k);
            quote!(#s * #k)
        }
    });
    let n_arms = arms.len();
    let calls = arms.iter().enumerate().map(|(a, arm)| {
        let last = a + 1 == n_arms;
        let pattern = if last {
            quote!(_)
        } else {
            let flat = arm
                .combinations
                .iter()
                .map(|c| index(c.iter().zip(&strides).map(|(s, k)| s * k).sum::<usize>()));
            quote!(#(#flat)|*)
        };
        let segments = if last {
            " Every other combination.".to_string()
        } else {
            let c: Vec<String> = arm
                .combinations
                .iter()
                .map(|c| {
                    let c: Vec<String> = c.iter().map(usize::to_string).collect();
                    format!("({})", c.join(", "))
                })
                .collect();
            format!(" Segments {}.", c.join(", "))
        };
        let live_doc = live_comment(model, arm);
        let a = index(a);
        quote! {
            #[doc = #segments]
            #[doc = #live_doc]
            #pattern => #ty::infer_arm::<#a>(#(#xs),*),
        }
    });
    let segments_of =
        used.iter().map(|&i| format!("`{}`", model.inputs[i].name)).collect::<Vec<_>>().join(", ");
    let doc = format!(
        "{SPARSE_DOC} Each segment combination runs its arm (`infer_arm`), which also \
         type-reduces the outputs over the terms its rules conclude. The `match` is on \
         the combination's number (the segments of {segments_of}, the last fastest), \
         so that it compiles to a single jump table."
    );
    quote! {
        let ([#(#xs),*], [#(#segs),*]) = #ty::segments(#(#inputs),*);
        #[doc = #doc]
        match #(#scrutinee)+* {
            #(#calls)*
        }
    }
}

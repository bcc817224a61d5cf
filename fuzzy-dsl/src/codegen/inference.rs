//! The body of the generated `infer_interval`: the interpreter's
//! `Spec::eval_with`, unrolled for one model.

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use super::CodegenError;
use super::items::Names;
use super::literals::{
    algorithm, defuzzifier, float, float_array, hedge, index, it2_set, s_norm, t_norm, universe,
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
    let t = t_norm(plan.t_norm);
    let memberships = memberships(model, names);
    let rules = rule_firings(model, names);
    let mut outputs = Vec::with_capacity(model.outputs.len());
    for (o, op) in plan.outputs.iter().enumerate() {
        let name = &names.outputs[o];
        let value = output(model, plan, o, op);
        let doc = format!(
            " Output `{}`: {} rule(s), {} term(s).",
            model.outputs[o].name,
            model.rules.iter().filter(|r| r.consequents.iter().any(|c| c.0 == o)).count(),
            op.n_terms
        );
        outputs.push(quote! {
            #[doc = #doc]
            let #name: fz::Interval = #value;
        });
    }
    let interval = &names.interval;
    let fields = &names.outputs;
    let krate = &names.krate;
    // The t-norm constant, if anything uses it.
    let t_used = plan.type_reduction == TypeReduction::Centroid
        || model.rules.iter().any(|r| r.antecedent.uses_and());
    let t = if t_used { quote!(const __T: fz::TNorm = #t;) } else { TokenStream::new() };
    let s = s_norm(plan.s_norm);
    let s = if model.rules.iter().any(|r| r.antecedent.uses_or()) {
        quote!(const __S: fz::SNorm = #s;)
    } else {
        TokenStream::new()
    };
    Ok(quote! {
        use #krate::core as fz;
        #t
        #s
        #memberships
        #rules
        #(#outputs)*
        #interval { #(#fields),* }
    })
}

/// Step 1: clamp each used input and evaluate its terms.
fn memberships(model: &Model, names: &Names) -> TokenStream {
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
        let sets = (0..var.terms.len()).map(|k| {
            let c = format_ident!("__S_{}_{}", i, k);
            quote!(#c.eval(x))
        });
        let doc = format!(
            " Memberships of `{}` in its terms {} (NaN: all `[0, 0]`).",
            var.name,
            var.terms.iter().map(|t| t.name.as_str()).collect::<Vec<_>>().join(", ")
        );
        out.extend(quote! {
            #(#consts)*
            #[doc = #doc]
            let #mu: [fz::Interval; #n] = match #u.clamp(#x) {
                ::core::option::Option::Some(x) => [#(#sets),*],
                ::core::option::Option::None => [fz::Interval::ZERO; #n],
            };
        });
    }
    out
}

/// Step 2: each rule's (weighted) firing interval, once for all outputs.
fn rule_firings(model: &Model, names: &Names) -> TokenStream {
    let mut out = TokenStream::new();
    for (r, rule) in model.rules.iter().enumerate() {
        let f = firing_ident(r);
        let mut expr = condition(&rule.antecedent);
        if rule.weight != 1.0 {
            let w = float(rule.weight);
            expr = quote!(#expr.scale(#w));
        }
        let t = model.settings.activation_threshold;
        if t > 0.0 {
            let t = float(t);
            expr = quote!(fz::activate(#expr, #t));
        }
        let doc = format!(
            " Rule {} ({}:{}:{}): {}",
            r + 1,
            names.spec_path,
            rule.location.line,
            rule.location.col,
            rule.text
        );
        out.extend(quote! {
            #[doc = #doc]
            let #f: fz::Interval = #expr;
        });
    }
    out
}

/// A rule condition as one expression, evaluated in the order of the
/// interpreter's postfix program (`plan::Op`): left operand, right
/// operand, connective; a clause's hedges innermost first.
fn condition(a: &Antecedent) -> TokenStream {
    match a {
        Antecedent::Is { input, term, hedges } => {
            let mu = mu_ident(*input);
            let t = index(*term);
            let mut e = quote!(#mu[#t]);
            for &h in hedges.iter().rev() {
                let h = hedge(h);
                e = quote!(#h.apply_interval(#e));
            }
            e
        }
        Antecedent::And(x, y) => {
            let (x, y) = (condition(x), condition(y));
            quote!(fz::firing(__T, #x, #y))
        }
        Antecedent::Or(x, y) => {
            let (x, y) = (condition(x), condition(y));
            quote!(fz::disjunction(__S, #x, #y))
        }
    }
}

/// Steps 3–5 for output `o`.
fn output(model: &Model, plan: &Plan, o: usize, op: &OutputPlan) -> TokenStream {
    let n_terms = index(op.n_terms);
    let acc_fn = match plan.type_reduction {
        TypeReduction::CentreOfSets => quote!(fz::accumulate_sum),
        TypeReduction::Centroid => quote!(fz::accumulate_max),
    };
    let accumulate = model.rules.iter().enumerate().filter_map(|(r, rule)| {
        let &(_, term) = rule.consequents.iter().find(|c| c.0 == o)?;
        let (f, term) = (firing_ident(r), index(term));
        Some(quote!(#acc_fn(&mut acc[#term], #f);))
    });
    let alg = algorithm(plan.algorithm);
    let default = float(op.default);
    let reduce = match plan.type_reduction {
        TypeReduction::CentreOfSets => {
            let cl = float_array(&op.cl_sorted);
            let cr = float_array(&op.cr_sorted);
            let gather = |order: &[usize], hi: bool| {
                let items = order.iter().map(|&t| {
                    let t = index(t);
                    if hi { quote!(acc[#t].hi) } else { quote!(acc[#t].lo) }
                });
                quote!([#(#items),*])
            };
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
                const __CL: [f64; #n_terms] = #cl;
                #[doc = #doc_r]
                const __CR: [f64; #n_terms] = #cr;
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
            let samples = float_array(&op.samples);
            let lower = float_array(&op.lower);
            let upper = float_array(&op.upper);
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
                Defuzzifier::Centroid => {
                    quote!(fz::finish(fz::tr::reduce_both(#alg, &__Y, &lo, &up), #default))
                }
                d => {
                    let d = defuzzifier(d);
                    quote! {
                        // A type-1 controller: the aggregated set is `up` (= `lo`).
                        fz::finish(fz::defuzzify(#d, #alg, &__Y, &up), #default)
                    }
                }
            };
            quote! {
                #[doc = #doc]
                static __Y: [f64; #n] = #samples;
                /// `LMF_t(y_k)` at `t * N + k`.
                static __LOWER: [f64; #nt] = #lower;
                /// `UMF_t(y_k)` at `t * N + k`.
                static __UPPER: [f64; #nt] = #upper;
                let mut lo = [0.0f64; #n];
                let mut up = [0.0f64; #n];
                fz::aggregate(__T, &acc, &__LOWER, &__UPPER, &mut lo, &mut up);
                #reduced
            }
        }
    };
    let accumulate: Vec<TokenStream> = accumulate.collect();
    let acc = if accumulate.is_empty() {
        quote!(let acc = [fz::Interval::ZERO; #n_terms];)
    } else {
        quote!(let mut acc = [fz::Interval::ZERO; #n_terms];)
    };
    quote! {{
        #acc
        #(#accumulate)*
        #reduce
    }}
}

/// Term names in the given order: `Z, UM, M, F`.
fn term_list(v: &crate::model::Variable, order: &[usize]) -> String {
    order.iter().map(|&t| v.terms[t].name.as_str()).collect::<Vec<_>>().join(", ")
}

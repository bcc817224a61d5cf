//! The interpreter: a `.fzl` spec loaded and evaluated at run time.

use std::path::{Path, PathBuf};

use crate::core::tr::drops_weightless_points;
use crate::core::{
    Defuzzifier, Interval, TrAlgorithm, accumulate_max, accumulate_sum, activate, aggregate,
    defuzzify, disjunction, finish, firing, reduce_interval, segment,
};
use crate::diagnostic::Diagnostics;
use crate::model::{Model, TypeReduction};
use crate::plan::flat::{FlatPlan, Point};
use crate::plan::{Op, Plan};

/// Why a spec could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("cannot read `{}`: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The spec has errors; the diagnostics render with file:line:col.
    #[error("{0}")]
    Invalid(Diagnostics),
}

/// Why an evaluation was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EvalError {
    /// The number of inputs does not match the spec.
    #[error("controller `{controller}` takes {expected} inputs ({names}), got {got}")]
    InputCount {
        /// The controller's name.
        controller: String,
        /// How many inputs it declares.
        expected: usize,
        /// Their names, comma-separated.
        names: String,
        /// How many were given.
        got: usize,
    },
    /// The output buffer of [`Spec::eval_with`] does not have one interval
    /// per output.
    #[error("controller `{controller}` has {expected} outputs ({names}), got a buffer of {got}")]
    OutputCount {
        /// The controller's name.
        controller: String,
        /// How many outputs it declares.
        expected: usize,
        /// Their names, comma-separated.
        names: String,
        /// The length of the buffer given.
        got: usize,
    },
}

/// A validated spec with its evaluation plan: an interval type-2 Mamdani
/// controller evaluated at run time.
///
/// Inputs outside their universe (±∞ included) are clamped to it. A NaN input
/// has no membership in any term (`[0, 0]`; `x is not T` is then `[1, 1]`),
/// so the rules that use it without `not` do not fire; an output none of whose rules fires takes its default (`default x`
/// in the spec, else the midpoint of its universe). The result is never NaN.
///
/// ```
/// use fuzzy_dsl::Spec;
/// let spec = Spec::from_source("demo.fzl", "controller demo {
///     input e [-1, 1] { N = tri(-1, -1, 1); P = tri(-1, 1, 1); }
///     output u [-1, 1] default 0 { N = tri(-1, -1, 0); P = tri(0, 1, 1); }
///     rules { if e is N then u is P; if e is P then u is N; } }").unwrap();
/// // At e = 0 both rules fire equally: the output is 0 by symmetry.
/// assert!(spec.eval(&[0.0]).unwrap()[0].abs() < 1e-12);
/// // NaN fires nothing: the default.
/// assert_eq!(spec.eval(&[f64::NAN]).unwrap()[0], 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct Spec {
    model: Model,
    plan: Plan,
    warnings: Diagnostics,
    /// The plan's flat tables.
    flat: FlatPlan,
}

/// Reusable buffers for [`Spec::eval_with`]: evaluation without allocation.
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    memberships: Vec<Interval>,
    stack: Vec<Interval>,
    /// The live rules (bit `r` of word `r / 64`), without a combination
    /// table.
    mask: Vec<u64>,
    /// The live rules' indices, from `mask`.
    live_rules: Vec<usize>,
    term_firing: Vec<Interval>,
    lo_l: Vec<f64>,
    up_l: Vec<f64>,
    lo_r: Vec<f64>,
    up_r: Vec<f64>,
}

impl Spec {
    /// Read, parse and validate a `.fzl` file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Spec, LoadError> {
        let path = path.as_ref();
        let source = std::fs::read_to_string(path)
            .map_err(|source| LoadError::Io { path: path.to_path_buf(), source })?;
        Spec::from_source(&path.display().to_string(), &source)
    }

    /// Parse and validate `.fzl` text; `name` is used in diagnostics.
    pub fn from_source(name: &str, source: &str) -> Result<Spec, LoadError> {
        let checked = crate::validate::check(name, source).map_err(LoadError::Invalid)?;
        Ok(Spec::from_model(checked.model, checked.warnings))
    }

    /// Build the interpreter for an already validated model.
    pub fn from_model(model: Model, warnings: Diagnostics) -> Spec {
        let plan = Plan::new(&model);
        let flat = FlatPlan::new(&model, &plan);
        Spec { model, plan, warnings, flat }
    }

    /// The same controller with other inference settings (t-norm, type
    /// reduction, algorithm, resolution); the plan is recomputed.
    ///
    /// ```
    /// use fuzzy_dsl::{Spec, core::TrAlgorithm};
    /// let spec = Spec::from_source("t.fzl", "controller t {
    ///     input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
    ///     output y [0, 1] { L = tri(0, 0, 0.5); H = tri(0.5, 1, 1); }
    ///     rules { if x is A then y is L; if x is B then y is H; } }").unwrap();
    /// let mut s = spec.model().settings;
    /// s.algorithm = TrAlgorithm::Eiasc;
    /// let eiasc = spec.clone().with_settings(s);
    /// let (a, b) = (spec.eval(&[0.3]).unwrap()[0], eiasc.eval(&[0.3]).unwrap()[0]);
    /// assert!((a - b).abs() < 1e-12);
    /// ```
    pub fn with_settings(mut self, settings: crate::model::Settings) -> Spec {
        self.model.settings = settings;
        self.plan = Plan::new(&self.model);
        self.flat = FlatPlan::new(&self.model, &self.plan);
        self
    }

    /// The validated model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The precomputed plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// Warnings found while validating (e.g. unused terms).
    pub fn warnings(&self) -> &Diagnostics {
        &self.warnings
    }

    /// Crisp outputs, in declaration order, for `inputs` in declaration order.
    pub fn eval(&self, inputs: &[f64]) -> Result<Vec<f64>, EvalError> {
        Ok(self.eval_interval(inputs)?.into_iter().map(Interval::midpoint).collect())
    }

    /// Type-reduced intervals `[y_l, y_r]` per output.
    pub fn eval_interval(&self, inputs: &[f64]) -> Result<Vec<Interval>, EvalError> {
        let mut out = vec![Interval::ZERO; self.model.outputs.len()];
        self.eval_with(&mut Scratch::default(), inputs, &mut out)?;
        Ok(out)
    }

    /// [`Spec::eval_interval`] into `out` (one per output), reusing `scratch`:
    /// after the first call with a given scratch, nothing allocates.
    pub fn eval_with(
        &self,
        scratch: &mut Scratch,
        inputs: &[f64],
        out: &mut [Interval],
    ) -> Result<(), EvalError> {
        let m = &self.model;
        let names = |vars: &[crate::model::Variable]| {
            vars.iter().map(|v| v.name.as_str()).collect::<Vec<_>>().join(", ")
        };
        if inputs.len() != m.inputs.len() {
            return Err(EvalError::InputCount {
                controller: m.name.clone(),
                expected: m.inputs.len(),
                names: names(&m.inputs),
                got: inputs.len(),
            });
        }
        if out.len() != m.outputs.len() {
            return Err(EvalError::OutputCount {
                controller: m.name.clone(),
                expected: m.outputs.len(),
                names: names(&m.outputs),
                got: out.len(),
            });
        }
        let Scratch {
            memberships: mu,
            stack,
            mask,
            live_rules,
            term_firing: acc,
            lo_l,
            up_l,
            lo_r,
            up_r,
        } = scratch;
        let (plan, fp) = (&self.plan, &self.flat);
        // Only live terms are written and, in conjunctions, read: the table
        // is cleared only when a program may read the others.
        if mu.len() != fp.n_memberships {
            mu.clear();
            mu.resize(fp.n_memberships, Interval::ZERO);
        } else if fp.reads_dead_terms {
            mu.fill(Interval::ZERO);
        }
        if let Some(one) = mu.get_mut(fp.one) {
            *one = Interval::new(1.0, 1.0);
        }
        let table = fp.combinations.as_ref();
        if table.is_none() {
            refill(mask, fp.words, !0);
        }
        // 1. Each input clamped and placed in its sparse-firing segment;
        //    only that segment's live terms are evaluated (the others are
        //    exactly [0, 0]); the segments give the combination whose
        //    rules can fire (or, without a table, the mask of those rules).
        let mut combination = 0usize;
        for (((v, segs), &x), input) in
            m.inputs.iter().zip(&plan.segments).zip(inputs).zip(&fp.inputs)
        {
            let (x, s) = match v.universe.clamp(x) {
                Some(x) => (x, segment(x, &segs.cuts)),
                None => (0.0, segs.nan()),
            };
            let g = input.segments + s;
            let live = fp.live_start.get(g..g + 2).unwrap_or(&[0, 0]);
            for term in fp.live_terms.get(live[0]..live[1]).unwrap_or(&[]) {
                if let Some(slot) = mu.get_mut(term.slot) {
                    *slot = term.eval.eval(x);
                }
            }
            if table.is_some() {
                combination = combination.wrapping_add(s.wrapping_mul(input.stride));
            } else {
                let own = input.masks + s * fp.words;
                let words = fp.rule_masks.get(own..own + fp.words).unwrap_or(&[]);
                for (w, &bits) in mask.iter_mut().zip(words) {
                    *w &= bits;
                }
            }
        }
        // 2–3. Each live rule's firing interval (a rule-table conjunction
        //    folded by the t-norm in clause order, else its postfix
        //    program), times its weight (not applied when 1, as in generated
        //    code), after the activation threshold; merged into its
        //    consequent terms in rule order.
        refill(acc, fp.n_output_terms, Interval::ZERO);
        let t = plan.activation_threshold;
        let centre_of_sets = plan.type_reduction == TypeReduction::CentreOfSets;
        let (nc, no) = (fp.clauses_per_rule, fp.consequents_per_rule);
        let live: &[usize] = match table {
            Some(table) => {
                let c = combination;
                let range = table.start.get(c..c.wrapping_add(2)).unwrap_or(&[0, 0]);
                table.rules.get(range[0]..range[1]).unwrap_or(&[])
            }
            None => {
                live_rules.clear();
                live_rules.reserve(fp.rules.len());
                for (w, &word) in mask.iter().enumerate() {
                    let mut bits = word;
                    while bits != 0 {
                        live_rules.push(w * 64 + bits.trailing_zeros() as usize);
                        bits &= bits - 1;
                    }
                }
                live_rules
            }
        };
        for &r in live {
            let Some(rule) = fp.rules.get(r) else { break };
            let mu_at = |k: usize| mu.get(k).copied().unwrap_or_default();
            let f = if rule.program {
                self.run_program(stack, mu, r)
            } else {
                match *fp.clauses.get(r * nc..(r + 1) * nc).unwrap_or(&[]) {
                    // A rule table's cell over two inputs.
                    [a, b] => firing(plan.t_norm, mu_at(a), mu_at(b)),
                    ref clauses => {
                        let mut it = clauses.iter().map(|&k| mu_at(k));
                        let first = it.next().unwrap_or_default();
                        it.fold(first, |a, b| firing(plan.t_norm, a, b))
                    }
                }
            };
            let f = if rule.weight == 1.0 { f } else { f.scale(rule.weight) };
            let f = if t > 0.0 { activate(f, t) } else { f };
            for &c in fp.consequents.get(r * no..(r + 1) * no).unwrap_or(&[]) {
                if let Some(a) = acc.get_mut(c) {
                    if centre_of_sets {
                        accumulate_sum(a, f);
                    } else {
                        accumulate_max(a, f);
                    }
                }
            }
        }
        let all = &acc[..];
        for (o, ((op, y), &off)) in
            plan.outputs.iter().zip(out.iter_mut()).zip(&fp.output_offset).enumerate()
        {
            let acc = all.get(off..off + op.n_terms).unwrap_or(&[]);
            // 4. Type reduction.
            let alg = plan.algorithm;
            let r = match plan.type_reduction {
                TypeReduction::CentreOfSets => {
                    let points = table.filter(|_| drops_weightless_points(alg, op.n_terms));
                    match points.and_then(|t| t.points(combination, plan.outputs.len(), o)) {
                        Some((left, right)) => reduce_points(left, right, all),
                        None => reduce_centre_of_sets(alg, op, acc, [lo_l, up_l, lo_r, up_r]),
                    }
                }
                TypeReduction::Centroid => reduce_centroid(plan, op, acc, lo_l, up_l),
            };
            // 5. Default when nothing fired.
            *y = finish(r, op.default);
        }
        Ok(())
    }

    /// A rule condition's postfix program on the memberships `mu`: hedges,
    /// `and` by the t-norm, `or` by the s-norm.
    fn run_program(&self, stack: &mut Vec<Interval>, mu: &[Interval], rule: usize) -> Interval {
        let Some(r) = self.plan.rules.get(rule) else { return Interval::ZERO };
        stack.clear();
        stack.reserve(self.plan.stack_depth);
        for op in self.plan.ops.get(r.start..r.end).unwrap_or(&[]) {
            match *op {
                Op::Load(k) => stack.push(mu.get(k).copied().unwrap_or(Interval::ZERO)),
                Op::Hedge(h) => {
                    if let Some(top) = stack.last_mut() {
                        *top = h.apply_interval(*top);
                    }
                }
                Op::And | Op::Or => {
                    let (Some(b), Some(a)) = (stack.pop(), stack.pop()) else { break };
                    stack.push(match op {
                        Op::And => firing(self.plan.t_norm, a, b),
                        Op::Or | Op::Load(_) | Op::Hedge(_) => disjunction(self.plan.s_norm, a, b),
                    });
                }
            }
        }
        stack.pop().unwrap_or(Interval::ZERO)
    }
}

/// Centre-of-sets type reduction of one output from its terms' merged
/// firings `acc`. KM (the default) over at most 8 terms runs on arrays
/// ([`reduce_terms`]) with the algorithm a constant, so that only its code
/// is on the path; the rest gathers into the scratch buffers.
#[inline(always)]
fn reduce_centre_of_sets(
    alg: TrAlgorithm,
    op: &crate::plan::OutputPlan,
    acc: &[Interval],
    [lo_l, up_l, lo_r, up_r]: [&mut Vec<f64>; 4],
) -> Interval {
    const KM: TrAlgorithm = TrAlgorithm::Km;
    match (alg, op.n_terms) {
        (KM, 1) => reduce_terms::<1>(KM, op, acc),
        (KM, 2) => reduce_terms::<2>(KM, op, acc),
        (KM, 3) => reduce_terms::<3>(KM, op, acc),
        (KM, 4) => reduce_terms::<4>(KM, op, acc),
        (KM, 5) => reduce_terms::<5>(KM, op, acc),
        (KM, 6) => reduce_terms::<6>(KM, op, acc),
        (KM, 7) => reduce_terms::<7>(KM, op, acc),
        (KM, 8) => reduce_terms::<8>(KM, op, acc),
        _ => reduce_gathered(alg, op, acc, [lo_l, up_l, lo_r, up_r]),
    }
}

/// [`reduce_centre_of_sets`] for any algorithm and number of terms: the
/// firings gathered into the centroid orders in `bufs`.
#[inline(never)]
fn reduce_gathered(
    alg: TrAlgorithm,
    op: &crate::plan::OutputPlan,
    acc: &[Interval],
    [lo_l, up_l, lo_r, up_r]: [&mut Vec<f64>; 4],
) -> Interval {
    gather(lo_l, up_l, acc, &op.order_l);
    gather(lo_r, up_r, acc, &op.order_r);
    reduce_interval(alg, &op.cl_sorted, lo_l, up_l, &op.cr_sorted, lo_r, up_r)
}

/// Centroid type reduction of one output: the fired consequents aggregated
/// on the sampled universe (into `lo`, `up`), then reduced. Not inlined:
/// it keeps the centre-of-sets path of [`Spec::eval_with`] compact.
#[inline(never)]
fn reduce_centroid(
    plan: &Plan,
    op: &crate::plan::OutputPlan,
    acc: &[Interval],
    lo: &mut Vec<f64>,
    up: &mut Vec<f64>,
) -> Interval {
    let n = op.samples.len();
    lo.clear();
    lo.resize(n, 0.0);
    up.clear();
    up.resize(n, 0.0);
    let hull = aggregate(plan.t_norm, acc, &op.lower, &op.upper, &op.support, lo, up);
    match plan.defuzzifier {
        Defuzzifier::Centroid => {
            crate::core::reduce_centroid(plan.algorithm, &op.samples, lo, up, hull)
        }
        // Type-1 only (validated): lower = upper.
        d => defuzzify(d, plan.algorithm, &op.samples, up),
    }
}

/// Centre-of-sets KM of one output over the points that can carry weight
/// ([`crate::plan::flat::Combinations::points`]: the same bits as over all
/// its terms), with the merged firings `acc` of all output terms.
#[inline(always)]
fn reduce_points(left: &[Point], right: &[Point], acc: &[Interval]) -> Interval {
    match left.len() {
        0 => Interval::new(f64::NAN, f64::NAN),
        1 => reduce_few::<1>(left, right, acc),
        2 => reduce_few::<2>(left, right, acc),
        3 => reduce_few::<3>(left, right, acc),
        4 => reduce_few::<4>(left, right, acc),
        5 => reduce_few::<5>(left, right, acc),
        6 => reduce_few::<6>(left, right, acc),
        7 => reduce_few::<7>(left, right, acc),
        _ => reduce_few::<8>(left, right, acc),
    }
}

/// [`reduce_points`] over `N` points, on arrays of that length.
#[inline(never)]
fn reduce_few<const N: usize>(left: &[Point], right: &[Point], acc: &[Interval]) -> Interval {
    let (Ok(l), Ok(r)) = (<&[Point; N]>::try_from(left), <&[Point; N]>::try_from(right)) else {
        return Interval::new(f64::NAN, f64::NAN);
    };
    let at = |p: &Point| acc.get(p.term).copied().unwrap_or_default();
    let (xl, lo_l, up_l) = (l.map(|p| p.x), l.map(|p| at(&p).lo), l.map(|p| at(&p).hi));
    let xr = r.map(|p| p.x);
    if l.iter().zip(r).all(|(a, b)| a.term == b.term) {
        // The usual case (`c_l` and `c_r` in the same order): both ends on
        // the same weight arrays, as in generated code.
        return reduce_interval(TrAlgorithm::Km, &xl, &lo_l, &up_l, &xr, &lo_l, &up_l);
    }
    let (lo_r, up_r) = (r.map(|p| at(&p).lo), r.map(|p| at(&p).hi));
    reduce_interval(TrAlgorithm::Km, &xl, &lo_l, &up_l, &xr, &lo_r, &up_r)
}

/// Centre-of-sets type reduction of an output with `N` terms (its merged
/// firings `acc`), on arrays of that length, as generated code calls it: the
/// same [`reduce_interval`], with the lengths known to the compiler so that
/// the few-point compaction and closed forms unroll. One function per
/// length, not inlined: [`Spec::eval_with`] stays compact.
#[inline(never)]
fn reduce_terms<const N: usize>(
    alg: TrAlgorithm,
    op: &crate::plan::OutputPlan,
    acc: &[Interval],
) -> Interval {
    let (Ok(cl), Ok(cr), Ok(ol), Ok(or)) = (
        <&[f64; N]>::try_from(op.cl_sorted.as_slice()),
        <&[f64; N]>::try_from(op.cr_sorted.as_slice()),
        <&[usize; N]>::try_from(op.order_l.as_slice()),
        <&[usize; N]>::try_from(op.order_r.as_slice()),
    ) else {
        return Interval::new(f64::NAN, f64::NAN);
    };
    let at = |t: usize| acc.get(t).copied().unwrap_or_default();
    let (lo_l, up_l) = (ol.map(|t| at(t).lo), ol.map(|t| at(t).hi));
    if ol == or {
        // The usual case (the terms' `c_l` and `c_r` in the same order):
        // both ends see the same weight arrays, as in generated code, so
        // what the two ends compute from the weights alone is shared.
        return reduce_interval(alg, cl, &lo_l, &up_l, cr, &lo_l, &up_l);
    }
    let (lo_r, up_r) = (or.map(|t| at(t).lo), or.map(|t| at(t).hi));
    reduce_interval(alg, cl, &lo_l, &up_l, cr, &lo_r, &up_r)
}

/// `v` as `n` copies of `value`, allocating only when its length changes.
fn refill<T: Copy>(v: &mut Vec<T>, n: usize, value: T) {
    if v.len() == n {
        v.fill(value);
    } else {
        v.clear();
        v.resize(n, value);
    }
}

/// The merged firing intervals permuted into a centroid order.
fn gather(lo: &mut Vec<f64>, up: &mut Vec<f64>, f: &[Interval], order: &[usize]) {
    lo.clear();
    up.clear();
    lo.extend(order.iter().map(|&t| f[t].lo));
    up.extend(order.iter().map(|&t| f[t].hi));
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::{Scratch, Spec};
    use crate::core::{Interval, TrAlgorithm};
    use crate::model::TypeReduction;

    /// The specs of the repository the tables are checked on, by path from
    /// the crate.
    const SPECS: [&str; 5] = [
        "../specs/flc_rt.fzl",
        "../specs/flc_ro.fzl",
        "../specs/route_turn.fzl",
        "../specs/examples/connectives_it2.fzl",
        "../specs/examples/tipper_t1.fzl",
    ];

    /// Inputs spread over each universe, its ends, beyond them, ±∞ and NaN.
    fn inputs(spec: &Spec) -> Vec<Vec<f64>> {
        let per_input: Vec<Vec<f64>> = spec
            .model()
            .inputs
            .iter()
            .map(|v| {
                let (lo, hi) = (v.universe.lo, v.universe.hi);
                let mut xs: Vec<f64> = (0..=40).map(|k| lo + (hi - lo) * k as f64 / 40.0).collect();
                xs.extend([lo - 1.0, hi + 1.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN]);
                xs
            })
            .collect();
        // Every input at every value, the others cycling through theirs.
        (0..per_input.iter().map(Vec::len).max().unwrap_or(0) * 7)
            .map(|k| {
                per_input
                    .iter()
                    .enumerate()
                    .map(|(i, xs)| xs[(k * (2 * i + 1)) % xs.len()])
                    .collect()
            })
            .collect()
    }

    fn eval(spec: &Spec, x: &[f64]) -> Vec<(u64, u64)> {
        let mut out = vec![Interval::ZERO; spec.model().outputs.len()];
        spec.eval_with(&mut Scratch::default(), x, &mut out).unwrap();
        out.iter().map(|y| (y.lo.to_bits(), y.hi.to_bits())).collect()
    }

    /// The interpreter's shortcuts change no bit: the same results with the
    /// combination table's type-reduction points dropped (KM over every
    /// term of the output), and with the whole table dropped (the AND of
    /// the segments' rule masks walked, as for specs whose table would be
    /// too large), for the repository's specs under centre of sets (KM and
    /// EKM) and centroid. The table path itself is checked against the
    /// generated code by `tests/differential.rs`.
    #[test]
    fn combination_table_and_its_points_change_no_bit() {
        for path in SPECS {
            let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
            let loaded = Spec::from_file(&file).unwrap();
            let variants = [
                (TypeReduction::CentreOfSets, TrAlgorithm::Km),
                (TypeReduction::CentreOfSets, TrAlgorithm::Ekm),
                (TypeReduction::Centroid, TrAlgorithm::Km),
            ];
            for (type_reduction, algorithm) in variants {
                let mut s = loaded.model().settings;
                (s.type_reduction, s.algorithm) = (type_reduction, algorithm);
                if s.defuzzifier != crate::core::Defuzzifier::Centroid {
                    continue;
                }
                let spec = loaded.clone().with_settings(s);
                let table = spec.flat.combinations.clone().unwrap();
                assert_eq!(
                    table.points.is_empty(),
                    type_reduction != TypeReduction::CentreOfSets,
                    "{path}"
                );
                let mut no_points = spec.clone();
                if let Some(t) = no_points.flat.combinations.as_mut() {
                    t.points_start.clear();
                }
                let mut no_table = spec.clone();
                no_table.flat.combinations = None;
                for x in inputs(&spec) {
                    let want = eval(&spec, &x);
                    assert_eq!(eval(&no_points, &x), want, "{path} {s:?} at {x:?}");
                    assert_eq!(eval(&no_table, &x), want, "{path} {s:?} at {x:?}");
                }
            }
        }
    }

    /// FLC-RT's table, counted by hand from its rule table and MFs: 5
    /// segments of `d_rt` (cuts 0.1, 0.3, 0.8, 1.5) and 8 of `theta_rt`
    /// (cuts −1.6, −0.8, −0.5, 0, 0.5, 0.8, 1.6), each with its NaN segment:
    /// 6 · 9 = 54 combinations; at most 2 live terms per input segment, so
    /// at most 4 of the 15 rules per combination.
    #[test]
    fn flc_rt_table_has_54_combinations_of_at_most_4_rules() {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../specs/flc_rt.fzl");
        let spec = Spec::from_file(file).unwrap();
        let table = spec.flat.combinations.as_ref().unwrap();
        assert_eq!(table.start.len(), 54 + 1);
        let most = table.start.windows(2).map(|w| w[1] - w[0]).max();
        assert_eq!(most, Some(4));
        // d_rt in (0.1, 0.3] (S, M) and theta_rt in (−0.5, 0] (N, Z):
        // rules S/N, S/Z, M/N, M/Z = 2, 3, 7, 8 (1-based), segment 1 + 3 · 6.
        let c = 1 + 3 * 6;
        assert_eq!(&table.rules[table.start[c]..table.start[c + 1]], &[1, 2, 6, 7]);
    }
}

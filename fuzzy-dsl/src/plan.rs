//! The evaluation plan: everything about a [`Model`] that does not depend on
//! the inputs, computed once at load time (the interpreter) or at compile
//! time (the code generator, which embeds it as constants).
//!
//! - centre of sets: each output term's centroid interval `[c_l, c_r]` (by
//!   the spec's type-reduction algorithm on the sampled universe, as
//!   PyIT2FLS does), and the term orders that sort `c_l` and `c_r`;
//! - centroid: the output samples (`linspace(lo, hi, N)` or the midpoints
//!   of `N` intervals, by `sampling`) and every term's LMF/UMF on them;
//! - each rule's condition as a flat postfix program ([`Op`]);
//! - each input's sparse-firing segments ([`sparse`]).

pub mod flat;
pub mod sparse;

use crate::core::{Defuzzifier, Hedge, Interval, SNorm, TNorm, TrAlgorithm, Universe};
use crate::model::{Antecedent, Model, TypeReduction};

/// One instruction of a rule condition's postfix program, run on a stack
/// of membership intervals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    /// Push the membership at this index of the flat table (all terms of
    /// input 0, then input 1, …).
    Load(usize),
    /// Replace the top by the hedge (or `not`) of it.
    Hedge(Hedge),
    /// Pop `b`, pop `a`, push `firing(t, a, b)`.
    And,
    /// Pop `b`, pop `a`, push `disjunction(s, a, b)`.
    Or,
}

/// A rule's program: `ops[start..end]` of [`Plan::ops`], and its weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RulePlan {
    /// First instruction.
    pub start: usize,
    /// One past the last.
    pub end: usize,
    /// The rule weight (1: not applied).
    pub weight: f64,
}

/// The precomputed data of one output variable.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputPlan {
    /// The output's universe.
    pub universe: Universe,
    /// The value when no rule fires.
    pub default: f64,
    /// Number of terms.
    pub n_terms: usize,
    /// Centroid interval `[c_l, c_r]` of each term's IT2 set (centre of sets).
    pub centroids: Vec<Interval>,
    /// Term indices sorted by `c_l` ascending (ties: declaration order).
    pub order_l: Vec<usize>,
    /// Term indices sorted by `c_r` ascending (ties: declaration order).
    pub order_r: Vec<usize>,
    /// `c_l` in `order_l` order.
    pub cl_sorted: Vec<f64>,
    /// `c_r` in `order_r` order.
    pub cr_sorted: Vec<f64>,
    /// `linspace(lo, hi, resolution)`.
    pub samples: Vec<f64>,
    /// `LMF_t(y_k)` at `t * resolution + k`.
    pub lower: Vec<f64>,
    /// `UMF_t(y_k)` at `t * resolution + k`.
    pub upper: Vec<f64>,
    /// Per term, the samples `[start, end)` outside which its sampled LMF
    /// and UMF are both exactly 0 (aggregation skips the rest).
    pub support: Vec<(usize, usize)>,
}

impl OutputPlan {
    /// The centre-of-sets points of the terms for which `concluded` holds,
    /// as `(term, centroid end)` in each end's order: `c_l` ascending for
    /// the left end, `c_r` ascending for the right. Where only those terms
    /// can fire, they are the only points type reduction can weight
    /// ([`crate::core::tr::drops_weightless_points`]).
    pub fn points_where(&self, concluded: impl Fn(usize) -> bool) -> [Vec<(usize, f64)>; 2] {
        let end = |order: &[usize], xs: &[f64]| -> Vec<(usize, f64)> {
            order.iter().zip(xs).filter(|&(&t, _)| concluded(t)).map(|(&t, &x)| (t, x)).collect()
        };
        [end(&self.order_l, &self.cl_sorted), end(&self.order_r, &self.cr_sorted)]
    }
}

/// The precomputed data of a whole controller.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// AND / implication.
    pub t_norm: TNorm,
    /// Type-reduction method.
    pub type_reduction: TypeReduction,
    /// Type-reduction algorithm.
    pub algorithm: TrAlgorithm,
    /// OR.
    pub s_norm: SNorm,
    /// The type-1 defuzzifier (centroid: type reduction).
    pub defuzzifier: Defuzzifier,
    /// Per output, in declaration order.
    pub outputs: Vec<OutputPlan>,
    /// The postfix programs of all rule conditions, back to back.
    pub ops: Vec<Op>,
    /// Per rule, in order: its program.
    pub rules: Vec<RulePlan>,
    /// The deepest stack any program needs.
    pub stack_depth: usize,
    /// Firings whose upper end is below it are dropped (0: none).
    pub activation_threshold: f64,
    /// Per input, its sparse-firing segments.
    pub segments: Vec<sparse::InputSegments>,
}

impl Plan {
    /// Precompute the plan of a validated model.
    ///
    /// ```
    /// use fuzzy_dsl::{plan::Plan, Spec};
    /// let spec = Spec::from_source("t.fzl", "controller t {
    ///     input x [0, 1] { A = tri(0, 0, 1); B = tri(0, 1, 1); }
    ///     output y [0, 1] { L = tri(0, 0, 0.5); H = tri(0.5, 1, 1); }
    ///     rules { if x is A then y is L; if x is B then y is H; } }").unwrap();
    /// let plan = Plan::new(spec.model());
    /// // The centroid of the type-1 triangle (0, 0, 0.5) sampled at 101
    /// // points y = k/100: μ = 1 − k/50 for k ≤ 50, so
    /// // Σ y μ / Σ μ = (1275 − 42925/50)/100 / (51 − 1275/50) = 4.165/25.5 = 49/300
    /// // (the continuous centroid would be 1/6).
    /// let c = plan.outputs[0].centroids[0];
    /// assert!((c.lo - 49.0 / 300.0).abs() < 1e-12 && c.lo == c.hi);
    /// ```
    pub fn new(model: &Model) -> Plan {
        let s = model.settings;
        let n = s.resolution.max(2);
        let outputs = model
            .outputs
            .iter()
            .map(|out| {
                let u = out.universe;
                let samples: Vec<f64> = (0..n).map(|k| s.sampling.sample(u, k, n)).collect();
                let mut lower = Vec::with_capacity(n * out.terms.len());
                let mut upper = Vec::with_capacity(n * out.terms.len());
                let mut centroids = Vec::with_capacity(out.terms.len());
                for term in &out.terms {
                    let lo: Vec<f64> = samples.iter().map(|&y| term.set.lower.eval(y)).collect();
                    let up: Vec<f64> = samples.iter().map(|&y| term.set.upper.eval(y)).collect();
                    let c = crate::core::tr::reduce_both(s.algorithm, &samples, &lo, &up);
                    // A term whose sampled UMF is 0 everywhere cannot occur
                    // in a validated spec; fall back to the universe midpoint.
                    centroids.push(crate::core::finish(c, u.midpoint()));
                    lower.extend_from_slice(&lo);
                    upper.extend_from_slice(&up);
                }
                let support = (0..out.terms.len())
                    .map(|t| {
                        let row = |v: &[f64]| v[t * n..(t + 1) * n].to_vec();
                        let (lo, up) = (row(&lower), row(&upper));
                        let live = |k: &usize| lo[*k] != 0.0 || up[*k] != 0.0;
                        let start = (0..n).find(live).unwrap_or(0);
                        let end = (0..n).rev().find(live).map_or(start, |k| k + 1);
                        (start, end)
                    })
                    .collect();
                let order_l = sorted_order(&centroids, |c| c.lo);
                let order_r = sorted_order(&centroids, |c| c.hi);
                OutputPlan {
                    universe: u,
                    default: out.default.unwrap_or_else(|| u.midpoint()),
                    n_terms: out.terms.len(),
                    cl_sorted: order_l.iter().map(|&t| centroids[t].lo).collect(),
                    cr_sorted: order_r.iter().map(|&t| centroids[t].hi).collect(),
                    centroids,
                    order_l,
                    order_r,
                    samples,
                    lower,
                    upper,
                    support,
                }
            })
            .collect();
        let mut offsets = Vec::with_capacity(model.inputs.len());
        let mut off = 0;
        for v in &model.inputs {
            offsets.push(off);
            off += v.terms.len();
        }
        let mut ops = Vec::new();
        let mut rules = Vec::with_capacity(model.rules.len());
        let mut stack_depth = 0;
        for r in &model.rules {
            let start = ops.len();
            let depth = postfix(&r.antecedent, &offsets, &mut ops);
            stack_depth = stack_depth.max(depth);
            rules.push(RulePlan { start, end: ops.len(), weight: r.weight });
        }
        Plan {
            t_norm: s.t_norm,
            type_reduction: s.type_reduction,
            algorithm: s.algorithm,
            s_norm: s.s_norm,
            defuzzifier: s.defuzzifier,
            outputs,
            ops,
            rules,
            stack_depth,
            activation_threshold: s.activation_threshold,
            segments: (0..model.inputs.len()).map(|i| sparse::input_segments(model, i)).collect(),
        }
    }
}

/// Appends the postfix program of `a` to `ops` (children left to right,
/// then the connective; a clause's hedges innermost first) and returns the
/// stack depth it needs.
fn postfix(a: &Antecedent, offsets: &[usize], ops: &mut Vec<Op>) -> usize {
    match a {
        Antecedent::Is { input, term, hedges } => {
            ops.push(Op::Load(offsets.get(*input).copied().unwrap_or(0) + term));
            ops.extend(hedges.iter().rev().map(|&h| Op::Hedge(h)));
            1
        }
        Antecedent::And(x, y) | Antecedent::Or(x, y) => {
            let dx = postfix(x, offsets, ops);
            let dy = postfix(y, offsets, ops);
            ops.push(match a {
                Antecedent::And(..) => Op::And,
                Antecedent::Or(..) | Antecedent::Is { .. } => Op::Or,
            });
            dx.max(dy + 1)
        }
    }
}

/// Indices sorted by `key` ascending; a stable sort, so ties keep
/// declaration order.
fn sorted_order(c: &[Interval], key: impl Fn(&Interval) -> f64) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..c.len()).collect();
    idx.sort_by(|&a, &b| key(&c[a]).total_cmp(&key(&c[b])));
    idx
}

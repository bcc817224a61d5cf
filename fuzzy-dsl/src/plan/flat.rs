//! The interpreter's load-time layout of a [`Plan`]: flat arrays indexed by
//! input segment, so that an evaluation touches only the live terms and
//! rules of sparse firing ([`super::sparse`]) and needs no per-rule stack
//! machine for rule-table conditions.
//!
//! - memberships live in one table, input after input (`term_offset`),
//!   then a slot that holds `[1, 1]` ([`FlatPlan::one`]);
//! - per input segment (NaN segment included): its live terms, each with
//!   its evaluation ([`TermEval`]: triangles and trapezoids by their
//!   parameters, without the dispatch over every shape), and a bit mask of
//!   the rules that input does not force to `[0, 0]`;
//! - per combination of the inputs' segments (when there are not too many,
//!   [`Combinations`]): the rules that no input's segment forces to
//!   `[0, 0]`, in rule order, and for centre of sets the output terms they
//!   conclude, the only points KM can weight; otherwise the AND of the
//!   segments' masks is walked and KM runs over every term;
//! - a rule whose condition is a left fold of `and` over plain clauses
//!   (every rule of a rule table) is a list of membership indices, folded
//!   with [`crate::core::firing`] in that order (the order of its postfix
//!   program, so the same bits), padded with the `[1, 1]` slot
//!   (`T(μ, 1) = μ` exactly for `min` and the product on `[0, 1]`); any
//!   other condition runs its postfix program ([`super::Op`]);
//! - each rule's consequents as indices into the flat table of output
//!   terms, padded with a spare accumulator after them (for rules that do
//!   not conclude every output).

use super::Plan;
use super::sparse::may_fire;
use crate::core::{Interval, It2Set, Trapezoid};
use crate::model::{Antecedent, Model};

/// How a term's membership interval is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TermEval {
    /// Both MFs are triangles or trapezoids (`[upper, lower]`): evaluated
    /// by [`Trapezoid::eval`], without the dispatch over every shape.
    Trapezoids([Trapezoid; 2]),
    /// Any other pair: the set and its [`It2Set::slopes`] (computed once
    /// here, folded as constants in generated code: the same bits).
    General(It2Set, [[f64; 2]; 2]),
}

impl TermEval {
    /// The form of `set`.
    pub fn new(set: &It2Set) -> TermEval {
        match (set.upper.as_trapezoid(), set.lower.as_trapezoid()) {
            (Some(u), Some(l)) => TermEval::Trapezoids([u, l]),
            _ => TermEval::General(*set, set.slopes()),
        }
    }

    /// `[LMF(x), UMF(x)]` for a clamped, not NaN, `x`: the bits of
    /// [`It2Set::eval`].
    #[inline(always)]
    pub fn eval(&self, x: f64) -> Interval {
        match self {
            TermEval::Trapezoids([u, l]) => Interval { lo: l.eval(x), hi: u.eval(x) },
            TermEval::General(set, slopes) => set.eval_with_slopes(x, slopes),
        }
    }
}

/// A term live in a segment: its index in the membership table and how to
/// evaluate it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveTerm {
    /// Membership-table index.
    pub slot: usize,
    /// Its evaluation.
    pub eval: TermEval,
}

/// One rule as the interpreter evaluates it. Its clauses are
/// `FlatPlan::clauses[r * c..(r + 1) * c]` (`c` =
/// [`FlatPlan::clauses_per_rule`]), its consequents
/// `FlatPlan::consequents[r * o..(r + 1) * o]` (`o` =
/// [`FlatPlan::consequents_per_rule`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatRule {
    /// Whether the condition is not a conjunction of clauses and runs its
    /// postfix program ([`Plan::rules`]).
    pub program: bool,
    /// Its weight (1: not applied).
    pub weight: f64,
}

/// Where an input's segments are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FlatInput {
    /// Index of its first segment in `FlatPlan::live_start`.
    pub segments: usize,
    /// Index of its first segment's mask in `FlatPlan::rule_masks`.
    pub masks: usize,
    /// Its segment's weight in the combination index.
    pub stride: usize,
}

/// Per combination of the inputs' segments (index `Σ segment_i ·
/// stride_i`), the rules that can fire.
#[derive(Debug, Clone, PartialEq)]
pub struct Combinations {
    /// Per combination and one past the end: where its rules start in
    /// `rules`.
    pub start: Vec<usize>,
    /// Rule indices, ascending per combination.
    pub rules: Vec<usize>,
    /// Per combination, output and end (`(c · n_outputs + o) · 2`, `+ 1`
    /// for the right end), and one past the end: where the points that can
    /// carry weight start in `points` (centre of sets; otherwise empty).
    pub points_start: Vec<usize>,
    /// The points of centre-of-sets type reduction that can carry weight:
    /// the output terms some rule of the combination concludes, in the
    /// order of the end's centroids (`c_l` ascending for the left end,
    /// `c_r` for the right). Every other term fires exactly `[0, 0]`, and
    /// KM drops weightless points before it reduces (`core::tr`'s few-point
    /// KM), so KM over these points gives the same bits as over all.
    pub points: Vec<Point>,
}

impl Combinations {
    /// The points of output `o` (of `n_outputs`) that can carry weight in
    /// combination `c`, for the left and the right end; `None` when the
    /// table has none (not centre of sets).
    #[inline(always)]
    pub fn points(&self, c: usize, n_outputs: usize, o: usize) -> Option<(&[Point], &[Point])> {
        let at = c.checked_mul(n_outputs)?.checked_add(o)?.checked_mul(2)?;
        let range = self.points_start.get(at..at.checked_add(3)?)?;
        Some((self.points.get(range[0]..range[1])?, self.points.get(range[1]..range[2])?))
    }
}

/// A point of centre-of-sets type reduction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The term, as an index into the output-term table.
    pub term: usize,
    /// Its centroid end (`c_l` or `c_r`).
    pub x: f64,
}

/// The largest combination table built (entries); beyond it the rule
/// masks are walked.
const MAX_COMBINATION_ENTRIES: usize = 1 << 16;

/// The flat evaluation tables of a controller.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatPlan {
    /// Per input, the index of its first term in the membership table.
    pub term_offset: Vec<usize>,
    /// The membership table's length: all terms of all inputs, then
    /// [`FlatPlan::one`].
    pub n_memberships: usize,
    /// The membership slot that holds `[1, 1]`.
    pub one: usize,
    /// Per input, where its segments are.
    pub inputs: Vec<FlatInput>,
    /// Per segment (all inputs, back to back) and one past the end: where
    /// its live terms start in `live_terms`.
    pub live_start: Vec<usize>,
    /// Live terms, segment after segment.
    pub live_terms: Vec<LiveTerm>,
    /// `u64` words per rule mask.
    pub words: usize,
    /// Per segment, `words` words: bit `r` set if rule `r` can fire as far
    /// as this input is concerned.
    pub rule_masks: Vec<u64>,
    /// The rules that can fire per combination of segments, if the table
    /// has at most `MAX_COMBINATION_ENTRIES` entries.
    pub combinations: Option<Combinations>,
    /// Per rule, in order.
    pub rules: Vec<FlatRule>,
    /// Whether some rule runs a postfix program, which may read the
    /// memberships of terms that are not live (then exactly `[0, 0]`): the
    /// membership table is cleared before each evaluation only then.
    pub reads_dead_terms: bool,
    /// Clause entries per rule (the most clauses of any conjunction).
    pub clauses_per_rule: usize,
    /// The membership indices of the conjunctions, `clauses_per_rule` per
    /// rule.
    pub clauses: Vec<usize>,
    /// Consequent entries per rule (the most outputs any rule concludes).
    pub consequents_per_rule: usize,
    /// Consequents as indices into the table of output terms (output after
    /// output, `output_offset`), `consequents_per_rule` per rule.
    pub consequents: Vec<usize>,
    /// Per output, the index of its first term in the output-term table.
    pub output_offset: Vec<usize>,
    /// The output-term table's length: all terms of all outputs, then the
    /// spare accumulator the consequents' padding adds to.
    pub n_output_terms: usize,
}

/// The clauses of a left fold of `and` over hedge-free clauses, in order.
fn left_fold(a: &Antecedent, out: &mut Vec<(usize, usize)>) -> bool {
    match a {
        Antecedent::Is { input, term, hedges } if hedges.is_empty() => {
            out.push((*input, *term));
            true
        }
        Antecedent::And(x, y) => {
            matches!(**y, Antecedent::Is { .. }) && left_fold(x, out) && left_fold(y, out)
        }
        Antecedent::Is { .. } | Antecedent::Or(..) => false,
    }
}

impl FlatPlan {
    /// The tables of `model` with its `plan`.
    pub fn new(model: &Model, plan: &Plan) -> FlatPlan {
        let mut term_offset = Vec::with_capacity(model.inputs.len());
        let mut n_terms = 0;
        for v in &model.inputs {
            term_offset.push(n_terms);
            n_terms += v.terms.len();
        }
        let one = n_terms;
        let n_rules = model.rules.len();
        let words = n_rules.div_ceil(64).max(1);
        let (mut inputs, mut live_start, mut live_terms, mut rule_masks) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut stride = 1;
        for (i, segs) in plan.segments.iter().enumerate() {
            inputs.push(FlatInput { segments: live_start.len(), masks: rule_masks.len(), stride });
            stride = stride.saturating_mul(segs.len());
            for s in 0..segs.len() {
                live_start.push(live_terms.len());
                let live = segs.live.get(s).map(Vec::as_slice).unwrap_or(&[]);
                let var = &model.inputs[i];
                let terms = live.iter().filter_map(|&t| {
                    let set = &var.terms.get(t)?.set;
                    Some(LiveTerm { slot: term_offset[i] + t, eval: TermEval::new(set) })
                });
                live_terms.extend(terms);
                let only_this = |inp: usize, t: usize| inp != i || segs.is_live(s, t);
                let mut mask = vec![0u64; words];
                for (r, rule) in model.rules.iter().enumerate() {
                    if may_fire(&rule.antecedent, &only_this) {
                        mask[r / 64] |= 1 << (r % 64);
                    }
                }
                rule_masks.extend(mask);
            }
        }
        live_start.push(live_terms.len());
        let combinations = combinations(&inputs, stride, words, &rule_masks, n_rules);
        let mut output_offset = Vec::with_capacity(model.outputs.len());
        let mut n_output_terms = 0;
        for v in &model.outputs {
            output_offset.push(n_output_terms);
            n_output_terms += v.terms.len();
        }
        let spare_acc = n_output_terms;
        let folds: Vec<Option<Vec<usize>>> = model
            .rules
            .iter()
            .map(|rule| {
                let mut fold = Vec::new();
                left_fold(&rule.antecedent, &mut fold)
                    .then(|| fold.iter().map(|&(i, t)| term_offset[i] + t).collect())
            })
            .collect();
        // The first consequent on each output (as the code generator).
        let heads: Vec<Vec<usize>> = model
            .rules
            .iter()
            .map(|rule| {
                let firsts = rule
                    .consequents
                    .iter()
                    .enumerate()
                    .filter(|&(k, &(o, _))| !rule.consequents[..k].iter().any(|c| c.0 == o));
                firsts.map(|(_, &(o, t))| output_offset[o] + t).collect()
            })
            .collect();
        let clauses_per_rule = folds.iter().flatten().map(Vec::len).max().unwrap_or(0);
        let consequents_per_rule = heads.iter().map(Vec::len).max().unwrap_or(0);
        let padded = |v: &[usize], n: usize, pad: usize| {
            v.iter().copied().chain(std::iter::repeat(pad)).take(n).collect::<Vec<_>>()
        };
        let mut rules = Vec::with_capacity(n_rules);
        let (mut clauses, mut consequents) = (Vec::new(), Vec::new());
        for ((rule, fold), head) in model.rules.iter().zip(&folds).zip(&heads) {
            rules.push(FlatRule { program: fold.is_none(), weight: rule.weight });
            clauses.extend(padded(fold.as_deref().unwrap_or(&[]), clauses_per_rule, one));
            consequents.extend(padded(head, consequents_per_rule, spare_acc));
        }
        let reads_dead_terms = rules.iter().any(|r| r.program);
        let combinations = combinations.map(|mut table| {
            if plan.type_reduction == crate::model::TypeReduction::CentreOfSets {
                let per_rule = |r: usize| {
                    consequents.get(r * consequents_per_rule..(r + 1) * consequents_per_rule)
                };
                add_points(&mut table, plan, &output_offset, per_rule);
            }
            table
        });
        FlatPlan {
            term_offset,
            n_memberships: n_terms + 1,
            one,
            inputs,
            live_start,
            live_terms,
            words,
            rule_masks,
            combinations,
            rules,
            reads_dead_terms,
            clauses_per_rule,
            clauses,
            consequents_per_rule,
            consequents,
            output_offset,
            n_output_terms: n_output_terms + 1,
        }
    }
}

/// The rules that can fire per combination of segments (`n` combinations,
/// the AND of each input's segment mask), if the table is small enough.
fn combinations(
    inputs: &[FlatInput],
    n: usize,
    words: usize,
    masks: &[u64],
    n_rules: usize,
) -> Option<Combinations> {
    if n > MAX_COMBINATION_ENTRIES {
        return None;
    }
    let live = |combo: usize| -> Vec<usize> {
        let mut mask = vec![!0u64; words];
        for (k, input) in inputs.iter().enumerate() {
            let count = inputs.get(k + 1).map_or(n, |next| next.stride) / input.stride;
            let s = combo / input.stride % count;
            let own = masks.get(input.masks + s * words..).unwrap_or(&[]);
            for (w, &bits) in mask.iter_mut().zip(own) {
                *w &= bits;
            }
        }
        (0..n_rules).filter(|&r| mask[r / 64] & (1 << (r % 64)) != 0).collect()
    };
    let (mut start, mut rules) = (Vec::with_capacity(n + 1), Vec::new());
    for combo in 0..n {
        start.push(rules.len());
        rules.extend(live(combo));
        if rules.len() > MAX_COMBINATION_ENTRIES {
            return None;
        }
    }
    start.push(rules.len());
    Some(Combinations { start, rules, points_start: Vec::new(), points: Vec::new() })
}

/// Fills [`Combinations::points`]: per combination and output, the terms
/// its rules conclude (`consequents(r)`: rule `r`'s output-term indices),
/// in each end's centroid order.
fn add_points<'a>(
    table: &mut Combinations,
    plan: &Plan,
    output_offset: &[usize],
    consequents: impl Fn(usize) -> Option<&'a [usize]>,
) {
    let n = table.start.len().saturating_sub(1);
    for c in 0..n {
        let rules = table.rules.get(table.start[c]..table.start[c + 1]).unwrap_or(&[]);
        let concluded: Vec<usize> =
            rules.iter().flat_map(|&r| consequents(r).unwrap_or(&[]).iter().copied()).collect();
        for (op, &off) in plan.outputs.iter().zip(output_offset) {
            for end in op.points_where(|t| concluded.contains(&(off + t))) {
                table.points_start.push(table.points.len());
                table.points.extend(end.into_iter().map(|(t, x)| Point { term: off + t, x }));
            }
        }
    }
    table.points_start.push(table.points.len());
}

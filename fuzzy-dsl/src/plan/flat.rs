//! The interpreter's load-time layout of a [`Plan`]: flat arrays indexed by
//! input segment, so that an evaluation touches only the live terms and
//! rules of sparse firing ([`super::sparse`]) and needs no per-rule stack
//! machine for rule-table conditions.
//!
//! - memberships live in one table, input after input (`term_offset`);
//! - per input segment (NaN segment included): its live terms, and a bit
//!   mask of the rules that input does not force to `[0, 0]`; the rules
//!   evaluated are the AND of the masks of every input's segment;
//! - a rule whose condition is a left fold of `and` over plain clauses
//!   (every rule of a rule table) is a list of membership indices, folded
//!   with [`crate::core::firing`] in that order (the order of its postfix
//!   program, so the same bits); any other condition runs its postfix
//!   program ([`super::Op`]);
//! - each rule's consequents as indices into the flat table of output terms.

use super::Plan;
use super::sparse::may_fire;
use crate::core::It2Set;
use crate::model::{Antecedent, Model};

/// How a rule's condition is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Condition {
    /// `T(…T(T(μ_a, μ_b), μ_c)…)` over `FlatPlan::clauses[start..end]`.
    Conjunction {
        /// First membership index.
        start: usize,
        /// One past the last.
        end: usize,
    },
    /// The rule's postfix program ([`Plan::rules`]).
    Program,
}

/// The flat evaluation tables of a controller.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatPlan {
    /// Every input term's set and its MF slopes ([`It2Set::slopes`],
    /// computed once here, folded as constants in generated code: the same
    /// bits either way), in membership-table order.
    pub sets: Vec<(It2Set, [[f64; 2]; 2])>,
    /// Per input, the index of its first term in the membership table.
    pub term_offset: Vec<usize>,
    /// The membership table's length (all terms of all inputs).
    pub n_memberships: usize,
    /// Per input, the index of its first segment in `live_start` / masks.
    pub segment_base: Vec<usize>,
    /// Per segment (all inputs, back to back) and one past the end: where
    /// its live terms start in `live_terms`.
    pub live_start: Vec<usize>,
    /// Live terms, as membership-table indices.
    pub live_terms: Vec<usize>,
    /// `u64` words per rule mask.
    pub words: usize,
    /// Per segment, `words` words: bit `r` set if rule `r` can fire as far
    /// as this input is concerned.
    pub rule_masks: Vec<u64>,
    /// Per rule, its condition.
    pub conditions: Vec<Condition>,
    /// The membership indices of the conjunctions.
    pub clauses: Vec<usize>,
    /// Per rule and one past the end: where its consequents start in
    /// `consequents`.
    pub consequent_start: Vec<usize>,
    /// Consequents as indices into the table of output terms (output after
    /// output, `output_offset`).
    pub consequents: Vec<usize>,
    /// Per output, the index of its first term in the output-term table.
    pub output_offset: Vec<usize>,
    /// The output-term table's length.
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
        let mut n_memberships = 0;
        for v in &model.inputs {
            term_offset.push(n_memberships);
            n_memberships += v.terms.len();
        }
        let sets = model
            .inputs
            .iter()
            .flat_map(|v| v.terms.iter().map(|t| (t.set, t.set.slopes())))
            .collect();
        let n_rules = model.rules.len();
        let words = n_rules.div_ceil(64).max(1);
        let (mut segment_base, mut live_start, mut live_terms, mut rule_masks) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (i, segs) in plan.segments.iter().enumerate() {
            segment_base.push(live_start.len());
            for s in 0..segs.len() {
                live_start.push(live_terms.len());
                let live = segs.live.get(s).map(Vec::as_slice).unwrap_or(&[]);
                live_terms.extend(live.iter().map(|t| term_offset[i] + t));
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
        let (mut conditions, mut clauses) = (Vec::with_capacity(n_rules), Vec::new());
        for rule in &model.rules {
            let mut fold = Vec::new();
            conditions.push(if left_fold(&rule.antecedent, &mut fold) {
                let start = clauses.len();
                clauses.extend(fold.iter().map(|&(i, t)| term_offset[i] + t));
                Condition::Conjunction { start, end: clauses.len() }
            } else {
                Condition::Program
            });
        }
        let mut output_offset = Vec::with_capacity(model.outputs.len());
        let mut n_output_terms = 0;
        for v in &model.outputs {
            output_offset.push(n_output_terms);
            n_output_terms += v.terms.len();
        }
        let (mut consequent_start, mut consequents) = (Vec::new(), Vec::new());
        for rule in &model.rules {
            consequent_start.push(consequents.len());
            // The first consequent on each output (as the code generator).
            for (k, &(o, t)) in rule.consequents.iter().enumerate() {
                if !rule.consequents[..k].iter().any(|c| c.0 == o) {
                    consequents.push(output_offset[o] + t);
                }
            }
        }
        consequent_start.push(consequents.len());
        FlatPlan {
            sets,
            term_offset,
            n_memberships,
            segment_base,
            live_start,
            live_terms,
            words,
            rule_masks,
            conditions,
            clauses,
            consequent_start,
            consequents,
            output_offset,
            n_output_terms,
        }
    }
}

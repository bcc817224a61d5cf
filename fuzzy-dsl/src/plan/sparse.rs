//! Sparse firing: each input universe cut at its terms' support bounds into
//! segments, with the terms that can be non-zero in each.
//!
//! A term whose [`It2Set::support`](crate::core::It2Set::support) misses a
//! segment has membership exactly `[0, 0]` there, and a rule whose condition
//! is then forced to `[0, 0]` (a conjunction with such a term, a
//! disjunction of two, any hedge but `not` of one, see [`may_fire`]) fires
//! exactly `[0, 0]`. Skipping them changes no bit of the result: merging
//! adds `+0.0` (centre of sets) or takes the maximum with `+0.0` (centroid),
//! both identities on the non-negative firings, and the order of the
//! remaining additions is kept (rule order per consequent term). For the
//! paper's specs at most 2 terms per input, and at most 4 of FLC-RT's 15
//! rules, are live in any segment.
//!
//! The interpreter ([`crate::Spec`]) and the generated code use the same
//! segments; the segment of an input is [`crate::core::segment`] of its
//! clamped value, and a NaN input has its own segment ([`InputSegments::nan`])
//! where no term is live.

use crate::core::Hedge;
use crate::model::{Antecedent, Model};

/// The segments of one input.
#[derive(Debug, Clone, PartialEq)]
pub struct InputSegments {
    /// Cut points strictly inside the universe, ascending: segment `k` is
    /// `(cuts[k−1], cuts[k]]` (the first and last reach the universe ends).
    pub cuts: Vec<f64>,
    /// Per segment (`cuts.len() + 1` of them, then the NaN segment), the
    /// terms that can be non-zero there, ascending.
    pub live: Vec<Vec<usize>>,
}

impl InputSegments {
    /// The index of the NaN segment (no live term).
    pub fn nan(&self) -> usize {
        self.cuts.len() + 1
    }

    /// The number of segments, the NaN segment included.
    pub fn len(&self) -> usize {
        self.live.len()
    }

    /// Never: there is always a segment and the NaN segment.
    pub fn is_empty(&self) -> bool {
        self.live.is_empty()
    }

    /// Whether term `t` can be non-zero in segment `s`.
    pub fn is_live(&self, s: usize, t: usize) -> bool {
        self.live.get(s).is_some_and(|l| l.contains(&t))
    }

    /// `(lo, hi)` of segment `s` (not the NaN one) for comments: the
    /// universe ends for the outer segments.
    pub fn bounds(&self, s: usize, universe: crate::core::Universe) -> (f64, f64) {
        let lo =
            if s == 0 { universe.lo } else { self.cuts.get(s - 1).copied().unwrap_or(universe.hi) };
        let hi = self.cuts.get(s).copied().unwrap_or(universe.hi);
        (lo, hi)
    }
}

/// The segments of input `i` of `model`.
pub fn input_segments(model: &Model, i: usize) -> InputSegments {
    let Some(var) = model.inputs.get(i) else {
        return InputSegments { cuts: Vec::new(), live: vec![Vec::new(), Vec::new()] };
    };
    let u = var.universe;
    let supports: Vec<(f64, f64)> = var.terms.iter().map(|t| t.set.support()).collect();
    let mut cuts: Vec<f64> =
        supports.iter().flat_map(|&(a, b)| [a, b]).filter(|&c| c > u.lo && c < u.hi).collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    // Whether a term is exactly [0, 0] at its support's lower bound too (a
    // triangle's foot, not a shoulder): then it is 0 on all of (−∞, a].
    let zero_at_lo: Vec<bool> = var
        .terms
        .iter()
        .zip(&supports)
        .map(|(t, &(a, _))| a.is_finite() && t.set.eval(a) == crate::core::Interval::ZERO)
        .collect();
    // Segment k = (lo_k, hi_k]; the first is [u.lo, hi_0]. A term with
    // support [a, b] is live there iff a ≤ hi_k (a < hi_k when it is 0 at a)
    // and b > lo_k (b ≥ u.lo for the first): elsewhere x < a or x > b (or
    // x = a where it is 0), where it is exactly 0.
    let live_in = |k: usize| -> Vec<usize> {
        let hi = cuts.get(k).copied().unwrap_or(u.hi);
        let lo = if k == 0 { None } else { cuts.get(k - 1).copied() };
        (0..supports.len())
            .filter(|&t| {
                let (a, b) = supports[t];
                let below = if zero_at_lo[t] { a < hi } else { a <= hi };
                below && lo.map_or(b >= u.lo, |lo| b > lo)
            })
            .collect()
    };
    let mut live: Vec<Vec<usize>> = (0..=cuts.len()).map(live_in).collect();
    // Neighbouring segments with the same live terms are one segment.
    let mut k = 0;
    while k + 1 < live.len() {
        if live[k] == live[k + 1] {
            live.remove(k + 1);
            cuts.remove(k);
        } else {
            k += 1;
        }
    }
    live.push(Vec::new());
    InputSegments { cuts, live }
}

/// Whether a condition can be non-zero when only the `(input, term)` pairs
/// for which `live` holds can be: `false` means it is exactly `[0, 0]`.
///
/// `x is T` with a `not` among its hedges can be non-zero whatever `T` is
/// (`not` maps 0 to 1; the other hedges keep 0 at 0); `a and b` is zero if
/// either side is (`min(0, y) = 0`, `0 · y = 0` for memberships in
/// `[0, 1]`); `a or b` if both are (every s-norm has `S(0, 0) = 0`).
pub fn may_fire(a: &Antecedent, live: &impl Fn(usize, usize) -> bool) -> bool {
    match a {
        Antecedent::Is { input, term, hedges } => {
            hedges.contains(&Hedge::Not) || live(*input, *term)
        }
        Antecedent::And(x, y) => may_fire(x, live) && may_fire(y, live),
        Antecedent::Or(x, y) => may_fire(x, live) || may_fire(y, live),
    }
}

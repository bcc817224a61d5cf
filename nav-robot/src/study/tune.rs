//! The fair tuning protocol: the IT2 specs and their type-1 twins (FOU
//! scale 0) each get the same budget of the same optimiser on the same
//! `dev` episodes, before anything is compared on `test` seeds.
//!
//! **Parameters.** Every triangle/trapezoid term of both controllers
//! (inputs and outputs) has two: a shift `δ` (in units of the term's upper
//! support width) and a log width factor `w`; the term's points (upper and
//! lower alike) map by `x ↦ c + e^w (x − c) + δ·width` about the upper
//! support's centre `c`, clamped to the universe; heights are kept. The map
//! is the same for both MFs, so a type-1 term stays type-1 and an IT2 term
//! keeps its FOU's shape; candidates whose LMF leaves the UMF after
//! clamping, or that would not validate as a `.fzl` spec (an input no
//! longer covered), are redrawn.
//!
//! **Optimiser.** Local random search (a (1 + 1) strategy with a fixed
//! step, the simplest of the random-search family; not CMA-ES): candidate 0
//! is the spec itself, candidate `k` adds `N(0, σ²)` (σ = 0.1) to
//! [`MOVED`] parameters of the best so far, chosen at random, and replaces
//! it if it scores higher. Moving every one of the ~60 parameters at once
//! made almost every candidate much worse than the start (measured: 19 of
//! 19 with σ = 0.15). The draws come from one seeded stream, the same for
//! both arms.
//!
//! **Score.** On the dev episodes: success rate + 0.25 · mean SPL (success
//! first, path efficiency breaks ties). Dev episode `i` is episode `i` of
//! family `Family::tuned()[i mod 5]` at level `LEVELS[(i / 5) mod 5]`, so every
//! tuned family meets every level (the held-out families never enter).

use super::LEVELS;
use super::arms::{Arm, ArmsError, SpecPair};
use super::runner::run_arm;
use crate::families::split::Split;
use crate::families::{Family, GenError, GeneratedScene, generate};
use crate::sweep::Outcome;
use fuzzy_dsl::Spec;
use fuzzy_dsl::core::{It2Set, Mf, Universe};
use fuzzy_dsl::model::Model;
use fuzzy_dsl::transform::fou::piecewise_valid;
use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use rayon::prelude::*;

/// The step of the random search (per moved parameter).
pub const SIGMA: f64 = 0.1;

/// Parameters moved per candidate.
pub const MOVED: usize = 6;

/// Redraws of an invalid candidate before it is skipped.
const REDRAWS: usize = 20;

/// The tuning budget.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// Candidates evaluated, the start included.
    pub candidates: usize,
    /// Dev episodes per candidate.
    pub episodes: u64,
    /// Base seed (episodes and perturbations).
    pub seed: u64,
}

/// What tuning found.
#[derive(Debug, Clone)]
pub struct Tuned {
    /// The best specs.
    pub pair: SpecPair,
    /// Their score.
    pub score: f64,
    /// The start's score.
    pub start_score: f64,
    /// Each candidate's score, in order (`None`: no valid draw).
    pub history: Vec<Option<f64>>,
}

/// The dev episodes of `budget` (scene, level).
pub fn dev_episodes(budget: &Budget) -> Result<Vec<(GeneratedScene, f64)>, GenError> {
    let families = Family::tuned();
    (0..budget.episodes)
        .into_par_iter()
        .map(|i| {
            let family = families[(i % 5) as usize];
            let level = LEVELS[((i / 5) % 5) as usize];
            let seed = super::seed_of(budget.seed, family, Split::Dev, i);
            Ok((generate(family, seed)?, level))
        })
        .collect()
}

/// The score of `arm` on `episodes` (module docs).
pub fn score(arm: &Arm, episodes: &[(GeneratedScene, f64)]) -> f64 {
    let runs: Vec<_> = episodes.par_iter().map(|(sc, l)| run_arm(arm, sc, *l)).collect();
    let n = runs.len().max(1) as f64;
    let ok = runs.iter().filter(|r| r.outcome == Outcome::Success).count() as f64;
    ok / n + 0.25 * runs.iter().map(|r| r.spl).sum::<f64>() / n
}

/// The number of parameters of a spec pair.
pub fn dimension(pair: &SpecPair) -> usize {
    2 * [pair.rt.model(), pair.ro.model()].iter().map(|m| tunable_terms(m)).sum::<usize>()
}

fn tunable_terms(m: &Model) -> usize {
    m.inputs
        .iter()
        .chain(&m.outputs)
        .flat_map(|v| &v.terms)
        .filter(|t| points(&t.set.upper).is_some() && points(&t.set.lower).is_some())
        .count()
}

/// Tunes `start` with `budget` (module docs). `accept` has the last word
/// on a candidate (the command checks that it writes as a valid `.fzl`
/// spec: input coverage and the other whole-spec checks the interpreter
/// does not repeat); a rejected one is redrawn.
pub fn tune(
    start: &SpecPair,
    budget: &Budget,
    episodes: &[(GeneratedScene, f64)],
    accept: impl Fn(&SpecPair) -> bool,
    mut report: impl FnMut(usize, Option<f64>, f64),
) -> Result<Tuned, ArmsError> {
    let dim = dimension(start);
    let mut rng = ChaCha8Rng::seed_from_u64(budget.seed ^ 0x7475_6e65);
    let mut best_theta = vec![0.0; dim];
    let mut best = start.clone();
    let start_score = score(&Arm::exact(start, 1.0)?, episodes);
    let mut best_score = start_score;
    let mut history = vec![Some(start_score)];
    report(0, Some(start_score), best_score);
    for k in 1..budget.candidates {
        let mut found = None;
        for _ in 0..REDRAWS {
            let mut theta = best_theta.clone();
            for _ in 0..MOVED.min(dim) {
                let i = rng.random_range(0..dim);
                theta[i] += SIGMA * rng.sample::<f64, _>(StandardNormal);
            }
            if let Some(pair) = apply(start, &theta).filter(|p| accept(p)) {
                found = Some((theta, pair));
                break;
            }
        }
        let s = match found {
            Some((theta, pair)) => {
                let s = score(&Arm::exact(&pair, 1.0)?, episodes);
                if s > best_score {
                    (best_score, best_theta, best) = (s, theta, pair);
                }
                Some(s)
            }
            None => None,
        };
        history.push(s);
        report(k, s, best_score);
    }
    Ok(Tuned { pair: best, score: best_score, start_score, history })
}

/// `start` with parameters `theta` applied; `None` if a term became invalid.
pub fn apply(start: &SpecPair, theta: &[f64]) -> Option<SpecPair> {
    let mut it = theta.chunks_exact(2);
    let mut go = |spec: &Spec| -> Option<Spec> {
        let mut m = spec.model().clone();
        for v in m.inputs.iter_mut().chain(m.outputs.iter_mut()) {
            let u = v.universe;
            for t in &mut v.terms {
                let (Some(pu), Some(_)) = (points(&t.set.upper), points(&t.set.lower)) else {
                    continue;
                };
                let p = it.next()?;
                let (c, width) = (0.5 * (pu[0] + pu[3]), pu[3] - pu[0]);
                let map = |x: f64| (c + p[1].exp() * (x - c) + p[0] * width).clamp(u.lo, u.hi);
                let set =
                    It2Set { upper: moved(&t.set.upper, map), lower: moved(&t.set.lower, map) };
                if !valid(&set, u) {
                    return None;
                }
                t.set = set;
            }
        }
        Some(Spec::from_model(m, spec.warnings().clone()))
    };
    let rt = go(&start.rt)?;
    let ro = go(&start.ro)?;
    Some(SpecPair { rt, ro, dir: start.dir.clone() })
}

fn valid(set: &It2Set, u: Universe) -> bool {
    let inside = |m: &Mf| points(m).is_some_and(|p| p.iter().all(|&x| x >= u.lo && x <= u.hi));
    inside(&set.upper)
        && (set.is_type1() || piecewise_valid(&set.upper, &set.lower))
        && points(&set.upper).is_some_and(|p| p[0] < p[3])
}

/// `[a, b, c, d]` of a triangle (`c = b`) or trapezoid ([`Mf::trapezoid`]).
fn points(m: &Mf) -> Option<[f64; 4]> {
    m.trapezoid()
}

/// `m` with every point mapped by `f` (height kept).
fn moved(m: &Mf, f: impl Fn(f64) -> f64) -> Mf {
    match *m {
        Mf::Tri { a, b, c, h } => Mf::Tri { a: f(a), b: f(b), c: f(c), h },
        Mf::Trap { a, b, c, d, h } => Mf::Trap { a: f(a), b: f(b), c: f(c), d: f(d), h },
        other => other,
    }
}

//! Input coverage: a point of an input's universe where no term's upper MF
//! is positive is a gap: no rule on that input's terms (without `not`) can
//! fire there, and the outputs take their defaults. `coverage = error |
//! warn | allow` (default `warn`) says what a gap is.

use super::{Ctx, num};
use crate::core::{Mf, Universe};
use crate::model::{Coverage, Variable};
use crate::syntax::ast::VariableDecl;

/// An interval with open or closed ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Left end.
    pub lo: f64,
    /// Right end.
    pub hi: f64,
    /// Whether `lo` belongs to the interval.
    pub lo_closed: bool,
    /// Whether `hi` belongs to the interval.
    pub hi_closed: bool,
}

impl Piece {
    /// `(2.5, 3)`, `[0, 1)`, or `2` for a single point.
    pub fn describe(&self) -> String {
        if self.lo == self.hi {
            return num(self.lo);
        }
        format!(
            "{}{}, {}{}",
            if self.lo_closed { '[' } else { '(' },
            num(self.lo),
            num(self.hi),
            if self.hi_closed { ']' } else { ')' }
        )
    }
}

/// Where an upper MF is positive (`None`: everywhere). For a `discrete`
/// term, whose positive set may have holes, the smallest piece holding it
/// ([`positive_pieces`] gives the holes).
pub fn positive_set(mf: &Mf) -> Option<Piece> {
    mf.positive_set()
}

/// Where an upper MF is positive, as pieces whose union is that set (`None`:
/// everywhere): [`positive_set`] for every shape but `discrete`, whose
/// positive set may have holes (at a point with `y = 0` between two
/// segments, or a flat run of zeros).
pub fn positive_pieces(mf: &Mf) -> Vec<Option<Piece>> {
    mf.positive_pieces()
}

/// The parts of `u` covered by none of `pieces` (`None` in `pieces`: a
/// piece covering everything).
pub fn gaps(u: Universe, pieces: &[Option<Piece>]) -> Vec<Piece> {
    if pieces.iter().any(Option::is_none) {
        return Vec::new();
    }
    let mut sorted: Vec<Piece> = pieces.iter().flatten().copied().collect();
    sorted.sort_by(|p, q| p.lo.total_cmp(&q.lo).then(q.lo_closed.cmp(&p.lo_closed)));
    let mut out = Vec::new();
    // [u.lo, reach) is covered, and `reach` itself iff `reach_closed`.
    let (mut reach, mut reach_closed) = (u.lo, false);
    for p in sorted {
        if p.hi < u.lo || p.lo > u.hi {
            continue;
        }
        let starts_after = p.lo > reach || (p.lo == reach && !reach_closed && !p.lo_closed);
        if starts_after {
            out.push(Piece {
                lo: reach,
                hi: p.lo,
                lo_closed: !reach_closed,
                hi_closed: !p.lo_closed,
            });
        }
        if p.hi > reach {
            (reach, reach_closed) = (p.hi, p.hi_closed);
        } else if p.hi == reach {
            reach_closed |= p.hi_closed;
        }
    }
    if reach < u.hi || (reach == u.hi && !reach_closed) {
        out.push(Piece { lo: reach, hi: u.hi, lo_closed: !reach_closed, hi_closed: true });
    }
    out
}

/// Reports the coverage gaps of an input (whose terms are all valid) at
/// `level`.
pub(crate) fn check(ctx: &mut Ctx<'_>, decl: &VariableDecl, var: &Variable, level: Coverage) {
    if level == Coverage::Allow {
        return;
    }
    let pieces: Vec<Option<Piece>> =
        var.terms.iter().flat_map(|t| positive_pieces(&t.set.upper)).collect();
    for gap in gaps(var.universe, &pieces).iter().take(5) {
        let place = if gap.lo == gap.hi {
            format!("at {}", gap.describe())
        } else {
            format!("on {}", gap.describe())
        };
        let message = format!(
            "input `{}` is not covered {place}: no term's upper MF is positive there",
            var.name
        );
        let help = "add a term there or widen a neighbouring one; where no rule fires the \
                    outputs take their defaults (`coverage = allow;` silences this)";
        match level {
            Coverage::Error => ctx.error_help(message, decl.name.span, help),
            Coverage::Warn | Coverage::Allow => ctx.warning_help(message, decl.name.span, help),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(a: f64, b: f64, c: f64) -> Option<Piece> {
        positive_set(&Mf::Tri { a, b, c, h: 1.0 })
    }

    #[test]
    fn shoulders_cover_their_edge() {
        let u = Universe::new(0.0, 2.0);
        assert!(gaps(u, &[tri(0.0, 0.0, 1.0), tri(0.5, 2.0, 2.0)]).is_empty());
        let g = gaps(u, &[tri(0.0, 1.0, 2.0)]);
        assert_eq!(g.iter().map(Piece::describe).collect::<Vec<_>>(), ["0", "2"]);
    }

    #[test]
    fn open_gap_between_triangles() {
        let u = Universe::new(0.0, 5.0);
        let g = gaps(u, &[tri(0.0, 0.0, 2.5), tri(3.0, 5.0, 5.0)]);
        assert_eq!(g.iter().map(Piece::describe).collect::<Vec<_>>(), ["[2.5, 3]"]);
        let g = gaps(u, &[tri(0.0, 0.0, 2.0), tri(2.0, 5.0, 5.0)]);
        assert_eq!(g.iter().map(Piece::describe).collect::<Vec<_>>(), ["2"]);
        let g = gaps(u, &[tri(0.0, 0.0, 3.0), tri(2.0, 3.0, 4.0)]);
        assert_eq!(g.iter().map(Piece::describe).collect::<Vec<_>>(), ["[4, 5]"]);
    }

    #[test]
    fn discrete_terms_have_holes() {
        let u = Universe::new(0.0, 4.0);
        // Positive on [0, 2) ∪ (2, 3): a hole at 2 and [3, 4] (a run of 0s).
        static PTS: [(f64, f64); 5] = [(0.0, 1.0), (1.0, 0.5), (2.0, 0.0), (3.0, 0.0), (3.5, 0.0)];
        let hole = Mf::Discrete { points: &[(0.0, 1.0), (2.0, 0.0), (3.0, 1.0)], h: 1.0 };
        assert!(gaps(u, &positive_pieces(&hole)).iter().map(Piece::describe).eq(["2"]));
        let runs = positive_pieces(&Mf::Discrete { points: &PTS, h: 1.0 });
        let g = gaps(u, &runs);
        assert_eq!(g.iter().map(Piece::describe).collect::<Vec<_>>(), ["[2, 4]"]);
        let hull = positive_set(&Mf::Discrete { points: &PTS, h: 1.0 });
        assert_eq!(hull.map(|p| p.describe()), Some("[-inf, 2)".to_string()));
        // Positive at both ends: extends to ±∞ (no gap anywhere).
        let both = Mf::Discrete { points: &[(1.0, 0.2), (2.0, 0.0), (3.0, 0.4)], h: 1.0 };
        assert!(gaps(u, &positive_pieces(&both)).iter().map(Piece::describe).eq(["2"]));
        assert_eq!(positive_set(&both), None);
    }

    #[test]
    fn gaussians_cover_everything() {
        let g = positive_set(&Mf::Gauss { mean: 0.0, sigma: 1.0, h: 1.0 });
        assert!(gaps(Universe::new(-9.0, 9.0), &[g, tri(0.0, 1.0, 2.0)]).is_empty());
    }
}

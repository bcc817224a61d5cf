//! The piecewise-linear `discrete((x₁, y₁), …, (xₙ, yₙ))` (FuzzyLite's
//! `Discrete`).

use super::prelude::*;

/// Piecewise linear through `points` (strictly increasing `x`, each
/// `y ∈ [0, 1]`), times `h`; left of the first point the first `y`,
/// right of the last the last `y` (FuzzyLite's `Discrete`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discrete {
    /// The `(x, y)` points.
    pub points: Points,
    /// Height.
    pub h: f64,
}

impl Shape for Discrete {
    const NAME: &'static str = "discrete";
    /// `Discrete x1 y1 x2 y2 …`: the same interpolation and the same
    /// constant extension beyond the first and last points.
    const FLL: Option<&'static str> = Some("Discrete");
    const PIECEWISE_LINEAR: bool = true;

    #[inline]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        eval(x, self.points, F::lit(self.h))
    }

    /// Constant beyond its ends: zero outside the points only if both end
    /// values are 0.
    fn support(&self) -> Option<(f64, f64)> {
        let (&(x0, y0), &(xn, yn)) = (self.points.first()?, self.points.last()?);
        let lo = if y0 == 0.0 { x0 } else { f64::NEG_INFINITY };
        let hi = if yn == 0.0 { xn } else { f64::INFINITY };
        (lo > f64::NEG_INFINITY || hi < f64::INFINITY).then_some((lo, hi))
    }

    /// Its first and last `x` (all of them are in [`Shape::points`]).
    fn breakpoints(&self) -> ([f64; 4], usize) {
        match (self.points.first(), self.points.last()) {
            (Some(&(x0, _)), Some(&(xn, _))) => ([x0, xn, 0.0, 0.0], 2),
            (None, _) | (_, None) => ([0.0; 4], 0),
        }
    }

    fn points(&self) -> &'static [(f64, f64)] {
        self.points
    }

    /// The first and last point of highest `y`.
    fn peaks(&self) -> [f64; 2] {
        let top = self.points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let mut at = self.points.iter().filter(|p| p.1 == top).map(|p| p.0);
        let first = at.next().unwrap_or(0.0);
        [first, at.next_back().unwrap_or(first)]
    }

    /// The same semantics: linear between points, constant beyond them.
    #[cfg(feature = "std")]
    fn fcl(&self) -> Option<Vec<(f64, f64)>> {
        Some(self.points.iter().map(|&(x, y)| (x, self.h * y)).collect())
    }

    /// The hull of [`Shape::positive_pieces`].
    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        let pieces = pieces(self.points);
        let lo = pieces.first()?;
        let hi = pieces.iter().max_by(|p, q| p.hi.total_cmp(&q.hi))?;
        let hull = Piece { lo: lo.lo, hi: hi.hi, lo_closed: lo.lo_closed, hi_closed: hi.hi_closed };
        (hull.lo > f64::NEG_INFINITY || hull.hi < f64::INFINITY).then_some(hull)
    }

    /// The positive set may have holes (at a point with `y = 0` between
    /// two segments, or a flat run of zeros).
    #[cfg(feature = "std")]
    fn positive_pieces(&self) -> Vec<Option<Piece>> {
        pieces(self.points).into_iter().map(Some).collect()
    }

}

impl Callable for Discrete {
    /// Two or more points, `x` strictly increasing and in the universe, `y`
    /// in `[0, 1]` (the point checks of `validate::mf_checks`): `x` (the
    /// first coordinate) lies in the universe.
    const RULES: Rules = Rules { located: &[0], ..Rules::NONE };
    const WORDS: &'static str =
        "piecewise linear through `(x, y)` points, constant beyond the first and last";
}

/// The positive set of a piecewise-linear point list (constant beyond its
/// ends), as closed single points and open segments, sorted by `lo`.
#[cfg(feature = "std")]
fn pieces(points: &[(f64, f64)]) -> Vec<Piece> {
    let mut out = Vec::new();
    let open = |lo: f64, hi: f64| Piece { lo, hi, lo_closed: false, hi_closed: false };
    if let Some(&(x0, y0)) = points.first()
        && y0 > 0.0
    {
        out.push(Piece { lo: f64::NEG_INFINITY, hi: x0, lo_closed: true, hi_closed: false });
    }
    for (k, &(x, y)) in points.iter().enumerate() {
        if y > 0.0 {
            out.push(Piece { lo: x, hi: x, lo_closed: true, hi_closed: true });
        }
        match points.get(k + 1) {
            // Linear between the points: positive inside unless both are 0.
            Some(&(x1, y1)) if y > 0.0 || y1 > 0.0 => out.push(open(x, x1)),
            Some(_) => {}
            None if y > 0.0 => {
                out.push(Piece { lo: x, hi: f64::INFINITY, lo_closed: false, hi_closed: true })
            }
            None => {}
        }
    }
    out
}

/// `h` times the piecewise-linear interpolation of `points` (sorted by
/// strictly increasing `x`, as validation ensures) at `x`, as FuzzyLite's
/// `Discrete::membership` computes it:
///
/// - at or left of the first point: `h · y₁`; at or right of the last:
///   `h · yₙ` (the end values extend to ±∞, they do not drop to 0);
/// - at a point: `h · yᵢ`;
/// - strictly between `xᵢ < x < xᵢ₊₁`:
///   `h · ((yᵢ₊₁ − yᵢ) / (xᵢ₊₁ − xᵢ) · (x − xᵢ) + yᵢ)`, FuzzyLite's
///   `Op::scale` with its operation order, clamped to `[min(yᵢ, yᵢ₊₁),
///   max(yᵢ, yᵢ₊₁)]` so that rounding never leaves the segment.
///
/// FuzzyLite compares with its tolerance `macheps = 1e-6` (an `x` within
/// 10⁻⁶ below a point takes that point's value); this function compares
/// exactly, as the other shapes of the core do, so it stays continuous. The
/// two differ by at most the segment's slope times 10⁻⁶.
///
/// NaN gives 0 like every other shape (FuzzyLite returns NaN); an empty
/// slice gives 0. The search is a binary search: O(log n), no allocation.
#[inline]
pub(super) fn eval<F: Float>(x: F, points: &[(f64, f64)], h: F) -> F {
    h * unit(x, points)
}

/// The interpolation itself (`h = 1`), the points taken in `F`.
#[inline]
fn unit<F: Float>(x: F, points: &[(f64, f64)]) -> F {
    let (Some(&(x_first, y_first)), Some(&(x_last, y_last))) = (points.first(), points.last())
    else {
        return F::ZERO;
    };
    if x.is_nan() {
        return F::ZERO;
    }
    if x <= F::lit(x_first) {
        return F::lit(y_first);
    }
    if x >= F::lit(x_last) {
        return F::lit(y_last);
    }
    // The first point with `xᵢ ≥ x`: index ≥ 1 because `x > x_first`.
    let i = points.partition_point(|&(px, _)| F::lit(px) < x);
    let (Some(&(x0, y0)), Some(&(x1, y1))) = (points.get(i.wrapping_sub(1)), points.get(i)) else {
        return F::ZERO;
    };
    let (x0, y0, x1, y1) = (F::lit(x0), F::lit(y0), F::lit(x1), F::lit(y1));
    if x1 == x {
        return y1;
    }
    let y = (y1 - y0) / (x1 - x0) * (x - x0) + y0;
    let (lo, hi) = if y0 <= y1 { (y0, y1) } else { (y1, y0) };
    // `!(y >= lo)` also maps a NaN (only possible for unsorted points built
    // by hand, which validation refuses) to a finite value.
    if !(y >= lo) {
        lo
    } else if y > hi {
        hi
    } else {
        y
    }
}

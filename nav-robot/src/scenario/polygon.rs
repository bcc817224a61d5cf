//! Is a vertex loop a valid obstacle? At least three vertices, no vertex
//! repeated, simple, and a non-zero area. Simple: no two edges meet except adjacent
//! edges at their shared vertex (so no crossing, no touching, and no edge
//! folding back onto its neighbour).
//!
//! The ray casts, the even–odd containment test and parry's polyline
//! queries are exact only for simple polygons; a bow-tie or a repeated
//! vertex would give a zero-length edge (a NaN normal) or an inside that
//! depends on the test.

use super::validate::Violation;
use crate::geometry::Vec2;

/// Relative area below which a polygon counts as degenerate: `|area|` at
/// most this times the squared diagonal of its bounding box. Collinear
/// vertices give an area of a few ulps; a real 1 cm × 10 m wall gives 10⁻³.
const ZERO_AREA_REL: f64 = 1e-12;

/// Checks a vertex loop (coordinates already known to be finite). On
/// failure returns the violation and, where one vertex is to blame, its
/// index.
pub(crate) fn check(vs: &[Vec2]) -> Result<(), (Violation, Option<usize>)> {
    let n = vs.len();
    if n < 3 {
        return Err((Violation::TooFewVertices { count: n }, None));
    }
    for j in 1..n {
        if let Some(i) = vs[..j].iter().position(|v| *v == vs[j]) {
            return Err((Violation::RepeatedVertex { first: i, index: j }, Some(j)));
        }
    }
    let edge = |i: usize| (vs[i], vs[(i + 1) % n]);
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = edge(i);
            let (c, d) = edge(j);
            let meet = if j == i + 1 {
                // Shared vertex b == c: they overlap only if d folds back along a→b.
                folds_back(a, b, d)
            } else if i == 0 && j == n - 1 {
                // Shared vertex a == d (the loop's closing edge).
                folds_back(b, a, c)
            } else {
                segments_meet(a, b, c, d)
            };
            if meet {
                return Err((Violation::SelfIntersecting { a: i, b: j }, Some(j)));
            }
        }
    }
    let twice_area: f64 = (0..n)
        .map(|i| {
            let (a, b) = (vs[i], vs[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum();
    let (lo, hi) = vs.iter().fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(lo, hi), v| {
        ([lo[0].min(v[0]), lo[1].min(v[1])], [hi[0].max(v[0]), hi[1].max(v[1])])
    });
    let diag2 = (hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2);
    if !(0.5 * twice_area.abs() > ZERO_AREA_REL * diag2) {
        return Err((Violation::ZeroArea, None));
    }
    Ok(())
}

/// Twice the signed area of the triangle `a b c` (> 0: counter-clockwise).
fn orient(a: Vec2, b: Vec2, c: Vec2) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Edges `p→s` and `s→q` share `s`; do they overlap beyond it? Only when
/// `q` lies on the line through `p` and `s`, on `p`'s side of `s`.
fn folds_back(p: Vec2, s: Vec2, q: Vec2) -> bool {
    orient(p, s, q) == 0.0 && (p[0] - s[0]) * (q[0] - s[0]) + (p[1] - s[1]) * (q[1] - s[1]) > 0.0
}

/// `c` on the segment `ab`, given the three are collinear.
fn on_segment(a: Vec2, b: Vec2, c: Vec2) -> bool {
    c[0] >= a[0].min(b[0])
        && c[0] <= a[0].max(b[0])
        && c[1] >= a[1].min(b[1])
        && c[1] <= a[1].max(b[1])
}

/// Do the closed segments `ab` and `cd` have a point in common?
fn segments_meet(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(vs: &[Vec2]) -> Option<Violation> {
        check(vs).err().map(|(v, _)| v)
    }

    #[test]
    fn valid_polygons() {
        // Square, both orientations; the paper-2 U (non-convex, 8 vertices);
        // a triangle with a collinear extra vertex on one edge (still simple).
        assert_eq!(err(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), None);
        assert_eq!(err(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]), None);
        let u = [
            [2.5, 1.4],
            [4.7, 1.4],
            [4.7, -1.4],
            [2.5, -1.4],
            [2.5, -1.2],
            [4.5, -1.2],
            [4.5, 1.2],
            [2.5, 1.2],
        ];
        assert_eq!(err(&u), None);
        assert_eq!(err(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]]), None);
    }

    #[test]
    fn invalid_polygons() {
        assert_eq!(err(&[[0.0, 0.0], [1.0, 1.0]]), Some(Violation::TooFewVertices { count: 2 }));
        // Vertex 3 repeats vertex 1.
        assert_eq!(
            err(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]),
            Some(Violation::RepeatedVertex { first: 1, index: 3 })
        );
        // Three collinear vertices: the closing edge (2,2)→(0,0) runs back over edge 0.
        assert_eq!(
            err(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]),
            Some(Violation::SelfIntersecting { a: 0, b: 2 })
        );
        // A sliver: area 10⁻¹³ m² against a squared diagonal of 4 m² (ratio
        // 2.5·10⁻¹⁴ < 10⁻¹²): zero area. Ten times thicker than 10⁻¹² · 4 passes.
        assert_eq!(err(&[[0.0, 0.0], [1.0, 1e-13], [2.0, 0.0]]), Some(Violation::ZeroArea));
        assert_eq!(err(&[[0.0, 0.0], [1.0, 4e-11], [2.0, 0.0]]), None);
        // Bow-tie: edge 0 (0,0)→(1,1) crosses edge 2 (1,0)→(0,1) at (0.5, 0.5).
        assert_eq!(
            err(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]),
            Some(Violation::SelfIntersecting { a: 0, b: 2 })
        );
        // Vertex 4 (1, 0) touches edge 0 (0,0)→(2,0) at its middle: edges 0 and 3 meet.
        assert_eq!(
            err(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 2.0], [1.0, 0.0], [0.0, 1.0]]),
            Some(Violation::SelfIntersecting { a: 0, b: 3 })
        );
        // A spike: (0,0)→(2,0)→(1,0) folds edge 1 back onto edge 0.
        assert_eq!(
            err(&[[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]]),
            Some(Violation::SelfIntersecting { a: 0, b: 1 })
        );
        // The closing edge (0,1)→(0,0) runs back down edge 0's line: vertex 3
        // (0, 1) lies on edge 0, which edge 2 (1,2)→(0,1) reaches first.
        assert_eq!(
            err(&[[0.0, 0.0], [0.0, 2.0], [1.0, 2.0], [0.0, 1.0]]),
            Some(Violation::SelfIntersecting { a: 0, b: 2 })
        );
    }
}

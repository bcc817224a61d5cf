//! Obstacle shapes for the generators: random convex and star-shaped
//! (non-convex) polygons, U and V cul-de-sacs, and wall slabs; rigid motions
//! of vertex lists.

use crate::geometry::Vec2;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::{PI, TAU};

/// Rotates `v` by `angle` about the origin, then translates by `at`.
pub fn place(v: &[Vec2], angle: f64, at: Vec2) -> Vec<Vec2> {
    let (s, c) = angle.sin_cos();
    v.iter().map(|p| [at[0] + c * p[0] - s * p[1], at[1] + s * p[0] + c * p[1]]).collect()
}

/// Centre of the bounding box of `v`.
pub fn bbox_centre(v: &[Vec2]) -> Vec2 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in v {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])]
}

/// Moves `v` so that its bounding-box centre is at the origin.
pub fn centred(v: Vec<Vec2>) -> Vec<Vec2> {
    let c = bbox_centre(&v);
    v.into_iter().map(|p| [p[0] - c[0], p[1] - c[1]]).collect()
}

/// Sorted random angles: `n` increments drawn from U(0.5, 1.5) and scaled
/// to a full turn, from a random start. No gap exceeds 3/(n/2 + 1) of a
/// turn, so the polygons have no slivers.
fn angles(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    let inc: Vec<f64> = (0..n).map(|_| rng.random_range(0.5..1.5)).collect();
    let total: f64 = inc.iter().sum();
    let mut a = rng.random_range(0.0..TAU);
    inc.iter()
        .map(|d| {
            let out = a;
            a += d / total * TAU;
            out
        })
        .collect()
}

/// A random convex polygon about the origin, inside the circle of radius
/// `r`: 3–7 vertices on that circle at random angles, then squashed along
/// a random axis by U(0.5, 1) (an affine map keeps it convex).
pub fn random_convex(rng: &mut ChaCha8Rng, r: f64) -> Vec<Vec2> {
    let n = rng.random_range(3..=7);
    let squash = rng.random_range(0.5..1.0);
    let axis = rng.random_range(0.0..PI);
    let pts: Vec<Vec2> =
        angles(rng, n).into_iter().map(|a| [r * a.cos(), squash * r * a.sin()]).collect();
    place(&pts, axis, [0.0, 0.0])
}

/// A random star-shaped, non-convex polygon about the origin, inside the
/// circle of radius `r`: 5–9 vertices at increasing angles, radii
/// alternating between U(0.8, 1)·r and U(0.3, 0.6)·r. Star-shaped about the
/// origin with increasing angles, so it is simple.
pub fn random_star(rng: &mut ChaCha8Rng, r: f64) -> Vec<Vec2> {
    let n = rng.random_range(5..=9);
    angles(rng, n)
        .into_iter()
        .enumerate()
        .map(|(i, a)| {
            let rr =
                if i % 2 == 0 { rng.random_range(0.8..1.0) } else { rng.random_range(0.3..0.6) };
            [r * rr * a.cos(), r * rr * a.sin()]
        })
        .collect()
}

/// A U-shaped cul-de-sac (one non-convex polygon, as paper-2's), opening
/// toward −x: the mouth on x = 0, the inside `depth` deep and `width`
/// wide, walls `t` thick.
pub fn u_trap(depth: f64, width: f64, t: f64) -> Vec<Vec2> {
    let (h, o) = (0.5 * width, 0.5 * width + t);
    vec![
        [0.0, o],
        [depth + t, o],
        [depth + t, -o],
        [0.0, -o],
        [0.0, -h],
        [depth, -h],
        [depth, h],
        [0.0, h],
    ]
}

/// A V-shaped cul-de-sac (a chevron), opening toward −x: the inner apex at
/// the origin, two arms of length `arm` at `half_angle` either side of the
/// −x axis, walls `t` thick.
pub fn v_trap(arm: f64, half_angle: f64, t: f64) -> Vec<Vec2> {
    let (s, c) = half_angle.sin_cos();
    let up = [-arm * c, arm * s];
    let down = [-arm * c, -arm * s];
    // Outward normals of the arms: (sin α, ±cos α).
    vec![
        up,
        [0.0, 0.0],
        down,
        [down[0] + t * s, down[1] - t * c],
        [t / s, 0.0],
        [up[0] + t * s, up[1] + t * c],
    ]
}

/// An axis-aligned rectangle `[x0, x1] × [y0, y1]`.
pub fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<Vec2> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

/// Largest distance of a vertex from the origin.
pub fn circumradius(v: &[Vec2]) -> f64 {
    v.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::geometry::Polygon;

    #[test]
    fn traps_have_the_requested_inside() {
        // U 2 deep and 1.5 wide, walls 0.2: the mouth's centre (0.1, 0) is
        // free, (1, 0) is inside the cavity (free), (2.1, 0) is in the back
        // wall, (1, 0.85) in the upper arm.
        let u = Polygon::new(u_trap(2.0, 1.5, 0.2)).unwrap();
        assert!(!u.contains([0.1, 0.0]) && !u.contains([1.0, 0.0]));
        assert!(u.contains([2.1, 0.0]) && u.contains([1.0, 0.85]));
        // V with 1 m arms at 30°: the arm's midpoint (−0.433, 0.25) is on the
        // inner face; 0.05 m along the outward normal (sin 30°, cos 30°) it is
        // inside the 0.1 m wall, 0.05 m inward it is not.
        let v = Polygon::new(v_trap(1.0, PI / 6.0, 0.1)).unwrap();
        let (s, c) = (0.5, 3f64.sqrt() / 2.0);
        assert!(v.contains([-0.433 + 0.05 * s, 0.25 + 0.05 * c]));
        assert!(!v.contains([-0.433 - 0.05 * s, 0.25 - 0.05 * c]));
        assert!(!v.contains([-0.3, 0.0]));
    }

    #[test]
    fn place_rotates_then_translates() {
        let p = place(&[[1.0, 0.0]], PI / 2.0, [2.0, 3.0]);
        assert!((p[0][0] - 2.0).abs() < 1e-12 && (p[0][1] - 4.0).abs() < 1e-12);
    }
}

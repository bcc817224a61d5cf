//! Planar geometry helpers: angle wrapping, polygons with their edges and
//! bounding boxes, and the ray casts the sonar model needs.
//!
//! Ray casting is written here against the polygon edges (a slab test on the
//! parry [`Aabb`] first, then an exact ray/segment test on each edge) because
//! the sonar fires about forty rays per step and the simulator aims at a few
//! hundred thousand steps per second; footprint collision and clearance use
//! parry's shape queries (see [`crate::world`]).

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Point;
use std::f64::consts::PI;

/// Wraps an angle into `(−π, π]`.
///
/// ```
/// use nav_robot::geometry::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
/// assert_eq!(wrap_angle(PI), PI);
/// assert_eq!(wrap_angle(-PI), PI);
/// ```
pub fn wrap_angle(a: f64) -> f64 {
    let mut w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w -= 2.0 * PI;
    }
    w
}

/// A 2-D vector or point as a plain pair (cheap to copy, no dependency on
/// nalgebra in the hot loops).
pub type Vec2 = [f64; 2];

/// The hit of a ray on a polygon edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// Distance along the (unit) ray.
    pub t: f64,
    /// Unit normal of the edge that was hit, pointing towards the ray origin.
    pub normal: Vec2,
}

/// A simple polygon (convex or not) stored as its closed edge loop.
///
/// Non-convex polygons (the U-trap) need no decomposition: rays are cast
/// against the boundary, and the footprint is tested against the boundary
/// polyline plus a point-in-polygon test, which is exact for simple
/// polygons.
#[derive(Debug, Clone)]
pub struct Polygon {
    /// Vertices in order (either orientation), not repeated at the end.
    pub vertices: Vec<Vec2>,
    /// Axis-aligned bounding box.
    pub aabb: Aabb,
}

impl Polygon {
    /// Builds a polygon from at least three vertices.
    ///
    /// Returns `None` for fewer than three vertices or non-finite values.
    ///
    /// ```
    /// use nav_robot::geometry::Polygon;
    /// let sq = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// assert!(sq.contains([0.5, 0.5]));
    /// assert!(!sq.contains([1.5, 0.5]));
    /// ```
    pub fn new(vertices: Vec<Vec2>) -> Option<Polygon> {
        if vertices.len() < 3 || vertices.iter().any(|v| !v[0].is_finite() || !v[1].is_finite()) {
            return None;
        }
        let aabb = aabb_of(&vertices);
        Some(Polygon { vertices, aabb })
    }

    /// Iterates over the edges `(a, b)`, closing the loop.
    pub fn edges(&self) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
        let n = self.vertices.len();
        (0..n).map(move |i| (self.vertices[i], self.vertices[(i + 1) % n]))
    }

    /// Even–odd point-in-polygon test.
    pub fn contains(&self, p: Vec2) -> bool {
        let mut inside = false;
        for (a, b) in self.edges() {
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// The nearest hit of the ray `origin + t·dir` (`dir` a unit vector) with
    /// `t` in `[0, t_max)`, or `None`. `offset` translates the polygon (used
    /// for moving obstacles).
    pub fn cast_ray(&self, origin: Vec2, dir: Vec2, t_max: f64, offset: Vec2) -> Option<RayHit> {
        let o = [origin[0] - offset[0], origin[1] - offset[1]];
        if !ray_hits_aabb(&self.aabb, o, dir, t_max) {
            return None;
        }
        let mut best: Option<RayHit> = None;
        let mut t_best = t_max;
        for (a, b) in self.edges() {
            if let Some(t) = ray_segment(o, dir, a, b)
                && t < t_best
            {
                {
                    t_best = t;
                    let e = [b[0] - a[0], b[1] - a[1]];
                    let len = (e[0] * e[0] + e[1] * e[1]).sqrt();
                    let mut n = [-e[1] / len, e[0] / len];
                    if n[0] * dir[0] + n[1] * dir[1] > 0.0 {
                        n = [-n[0], -n[1]];
                    }
                    best = Some(RayHit { t, normal: n });
                }
            }
        }
        best
    }

    /// Distance from a point to the polygon boundary.
    pub fn boundary_distance(&self, p: Vec2) -> f64 {
        self.edges().map(|(a, b)| point_segment_distance(p, a, b)).fold(f64::INFINITY, f64::min)
    }
}

/// The bounding box of a point set.
pub fn aabb_of(points: &[Vec2]) -> Aabb {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in points {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    Aabb::new(Point::new(lo[0], lo[1]), Point::new(hi[0], hi[1]))
}

/// Slab test: does the ray `o + t·d`, `t ∈ [0, t_max]`, meet the box?
pub fn ray_hits_aabb(b: &Aabb, o: Vec2, d: Vec2, t_max: f64) -> bool {
    let mut t0 = 0.0_f64;
    let mut t1 = t_max;
    for k in 0..2 {
        let (lo, hi) = (b.mins[k], b.maxs[k]);
        if d[k].abs() < 1e-15 {
            if o[k] < lo || o[k] > hi {
                return false;
            }
        } else {
            let inv = 1.0 / d[k];
            let mut ta = (lo - o[k]) * inv;
            let mut tb = (hi - o[k]) * inv;
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            t0 = t0.max(ta);
            t1 = t1.min(tb);
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// Intersection parameter `t ≥ 0` of the ray `o + t·d` with segment `ab`.
pub fn ray_segment(o: Vec2, d: Vec2, a: Vec2, b: Vec2) -> Option<f64> {
    let e = [b[0] - a[0], b[1] - a[1]];
    let denom = d[0] * e[1] - d[1] * e[0];
    if denom.abs() < 1e-15 {
        return None; // parallel: a grazing ray returns no echo anyway
    }
    let w = [a[0] - o[0], a[1] - o[1]];
    let t = (w[0] * e[1] - w[1] * e[0]) / denom;
    let s = (w[0] * d[1] - w[1] * d[0]) / denom;
    if t >= 0.0 && (0.0..=1.0).contains(&s) { Some(t) } else { None }
}

/// Distance from point `p` to segment `ab`.
pub fn point_segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let e = [b[0] - a[0], b[1] - a[1]];
    let w = [p[0] - a[0], p[1] - a[1]];
    let l2 = e[0] * e[0] + e[1] * e[1];
    let s = if l2 > 0.0 { ((w[0] * e[0] + w[1] * e[1]) / l2).clamp(0.0, 1.0) } else { 0.0 };
    let q = [a[0] + s * e[0] - p[0], a[1] + s * e[1] - p[1]];
    (q[0] * q[0] + q[1] * q[1]).sqrt()
}

/// Distance from point `p` to the infinite line through `a` and `b`
/// (signed: positive on the left of `a → b`).
pub fn signed_line_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let e = [b[0] - a[0], b[1] - a[1]];
    let l = (e[0] * e[0] + e[1] * e[1]).sqrt();
    if l == 0.0 {
        return 0.0;
    }
    (e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])) / l
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn ray_hits_wall_at_known_range() {
        // Wall x = 2 from y = -1 to 1; ray from the origin along +x hits at t = 2.
        let wall = Polygon::new(vec![[2.0, -1.0], [2.1, -1.0], [2.1, 1.0], [2.0, 1.0]]).unwrap();
        let h = wall.cast_ray([0.0, 0.0], [1.0, 0.0], 5.0, [0.0, 0.0]).unwrap();
        assert!((h.t - 2.0).abs() < 1e-12);
        assert!((h.normal[0] + 1.0).abs() < 1e-12 && h.normal[1].abs() < 1e-12);
        // At 45°: the ray (cos45, sin45) meets x = 2 at t = 2/cos45 = 2√2 ≈ 2.828, y = 2 > 1: miss.
        let d = std::f64::consts::FRAC_1_SQRT_2;
        assert!(wall.cast_ray([0.0, 0.0], [d, d], 5.0, [0.0, 0.0]).is_none());
        // Beyond t_max: miss.
        assert!(wall.cast_ray([0.0, 0.0], [1.0, 0.0], 1.9, [0.0, 0.0]).is_none());
        // Offset by (-1, 0): the wall is at x = 1.
        let h = wall.cast_ray([0.0, 0.0], [1.0, 0.0], 5.0, [-1.0, 0.0]).unwrap();
        assert!((h.t - 1.0).abs() < 1e-12);
    }

    #[test]
    fn wrap_and_line_distance() {
        assert!((wrap_angle(2.0 * PI + 0.1) - 0.1).abs() < 1e-12);
        assert!((signed_line_distance([0.0, 1.0], [0.0, 0.0], [1.0, 0.0]) - 1.0).abs() < 1e-12);
        assert!(
            (point_segment_distance([2.0, 1.0], [0.0, 0.0], [1.0, 0.0]) - 2f64.sqrt()).abs()
                < 1e-12
        );
    }
}

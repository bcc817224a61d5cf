//! The world: static polygon obstacles (convex or not), moving obstacles that
//! follow waypoints, optional rectangular bounds, and the queries the
//! simulator needs (sonar rays, footprint collision, clearance).

use crate::geometry::{Polygon, RayHit, Vec2, aabb_of};
use crate::robot::{Pose, RobotParams};
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::{Isometry, Point, Vector};
use parry2d_f64::query;
use parry2d_f64::shape::{Cuboid, Polyline};
use serde::{Deserialize, Serialize};

/// How a moving obstacle runs through its waypoints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum PathMode {
    /// Back and forth along the waypoints.
    #[default]
    PingPong,
    /// Round the closed loop last → first.
    Loop,
}

/// An obstacle with its boundary as a parry polyline (for footprint
/// queries) and as a [`Polygon`] (for rays and containment).
#[derive(Debug, Clone)]
pub struct Obstacle {
    /// The polygon, in the obstacle's own frame (world frame for statics).
    pub polygon: Polygon,
    polyline: Polyline,
}

impl Obstacle {
    /// Wraps a polygon.
    pub fn new(polygon: Polygon) -> Obstacle {
        let pts: Vec<Point<f64>> =
            polygon.vertices.iter().map(|v| Point::new(v[0], v[1])).collect();
        let n = pts.len() as u32;
        let idx: Vec<[u32; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
        let polyline = Polyline::new(pts, Some(idx));
        Obstacle { polygon, polyline }
    }
}

/// A moving obstacle: a polygon (vertices relative to its reference point)
/// whose reference point runs along waypoints at constant speed.
#[derive(Debug, Clone)]
pub struct MovingObstacle {
    /// Shape, relative to the reference point.
    pub shape: Obstacle,
    /// Waypoints of the reference point, world frame.
    pub waypoints: Vec<Vec2>,
    /// Speed along the path, m/s.
    pub speed: f64,
    /// Loop or ping-pong.
    pub mode: PathMode,
    /// Start offset along the path, seconds: at `t` the obstacle is where a
    /// phase-0 one would be at `t + phase` (0 = at the first waypoint).
    pub phase: f64,
}

impl MovingObstacle {
    /// Position of the reference point at time `t` (seconds).
    ///
    /// ```
    /// use nav_robot::geometry::Polygon;
    /// use nav_robot::world::{MovingObstacle, Obstacle, PathMode};
    /// let sq = Polygon::new(vec![[-0.1, -0.1], [0.1, -0.1], [0.1, 0.1], [-0.1, 0.1]]).unwrap();
    /// let m = MovingObstacle { shape: Obstacle::new(sq), waypoints: vec![[0.0, 0.0], [2.0, 0.0]],
    ///     speed: 0.5, mode: PathMode::PingPong, phase: 0.0 };
    /// assert_eq!(m.position(2.0), [1.0, 0.0]);
    /// assert_eq!(m.position(6.0), [1.0, 0.0]); // on the way back
    /// ```
    pub fn position(&self, t: f64) -> Vec2 {
        let w = &self.waypoints;
        if w.len() < 2 || self.speed <= 0.0 {
            return w.first().copied().unwrap_or([0.0, 0.0]);
        }
        let seg =
            |i: usize, j: usize| ((w[j][0] - w[i][0]).powi(2) + (w[j][1] - w[i][1]).powi(2)).sqrt();
        let open: f64 = (0..w.len() - 1).map(|i| seg(i, i + 1)).sum();
        let mut s = self.speed * (t + self.phase);
        let n = w.len();
        let (path_len, closed) = match self.mode {
            PathMode::Loop => (open + seg(n - 1, 0), true),
            PathMode::PingPong => (2.0 * open, false),
        };
        if path_len <= 0.0 {
            return w[0];
        }
        s = s.rem_euclid(path_len);
        if !closed && s > open {
            s = path_len - s;
        }
        let count = if closed { n } else { n - 1 };
        for i in 0..count {
            let j = (i + 1) % n;
            let l = seg(i, j);
            if s <= l || i == count - 1 {
                let f = if l > 0.0 { (s / l).min(1.0) } else { 0.0 };
                return [w[i][0] + f * (w[j][0] - w[i][0]), w[i][1] + f * (w[j][1] - w[i][1])];
            }
            s -= l;
        }
        w[0]
    }
}

/// Static and moving obstacles.
#[derive(Debug, Clone)]
pub struct World {
    /// Static obstacles (bounds included as four walls).
    pub statics: Vec<Obstacle>,
    /// Moving obstacles.
    pub movers: Vec<MovingObstacle>,
    offsets: Vec<Vec2>,
}

/// Thickness of the walls that stand for the bounds, metres.
pub const BOUND_WALL: f64 = 0.05;

impl World {
    /// Builds a world; `bounds = [x_min, y_min, x_max, y_max]` adds four thin
    /// walls just outside the rectangle.
    pub fn new(
        statics: Vec<Polygon>,
        movers: Vec<MovingObstacle>,
        bounds: Option<[f64; 4]>,
    ) -> World {
        let mut st: Vec<Obstacle> = statics.into_iter().map(Obstacle::new).collect();
        if let Some([x0, y0, x1, y1]) = bounds {
            let w = BOUND_WALL;
            let rects = [
                [x0 - w, y0 - w, x1 + w, y0],
                [x0 - w, y1, x1 + w, y1 + w],
                [x0 - w, y0, x0, y1],
                [x1, y0, x1 + w, y1],
            ];
            for [a, b, c, d] in rects {
                if let Some(p) = Polygon::new(vec![[a, b], [c, b], [c, d], [a, d]]) {
                    st.push(Obstacle::new(p));
                }
            }
        }
        let offsets = movers.iter().map(|m| m.position(0.0)).collect();
        World { statics: st, movers, offsets }
    }

    /// Moves the moving obstacles to their positions at time `t`.
    pub fn set_time(&mut self, t: f64) {
        for (o, m) in self.offsets.iter_mut().zip(&self.movers) {
            *o = m.position(t);
        }
    }

    /// Current reference-point positions of the moving obstacles.
    pub fn mover_offsets(&self) -> &[Vec2] {
        &self.offsets
    }

    /// Nearest hit of a unit ray over all obstacles, `t < t_max`.
    pub fn cast_ray(&self, origin: Vec2, dir: Vec2, t_max: f64) -> Option<RayHit> {
        let mut best: Option<RayHit> = None;
        let mut t_best = t_max;
        for (o, off) in self.shapes() {
            if let Some(h) = o.polygon.cast_ray(origin, dir, t_best, off) {
                t_best = h.t;
                best = Some(h);
            }
        }
        best
    }

    /// Corner echo: the distance to the nearest polygon vertex that lies
    /// inside the beam (angle to `axis` at most `acos(cos_half)`), nearer
    /// than `t_max` and in line of sight from `origin`. Vertices diffract
    /// sound back whatever the incidence (Kuc & Siegel), which is how a real
    /// sonar sees a corner pointing at it when both faces are specular.
    pub fn corner_echo(&self, origin: Vec2, axis: Vec2, cos_half: f64, t_max: f64) -> Option<f64> {
        let mut best = t_max;
        let mut found = false;
        for (o, off) in self.shapes() {
            let b = &o.polygon.aabb;
            let dx = (b.mins.x + off[0] - origin[0]).max(origin[0] - b.maxs.x - off[0]).max(0.0);
            let dy = (b.mins.y + off[1] - origin[1]).max(origin[1] - b.maxs.y - off[1]).max(0.0);
            if dx * dx + dy * dy >= best * best {
                continue;
            }
            for v in &o.polygon.vertices {
                let rel = [v[0] + off[0] - origin[0], v[1] + off[1] - origin[1]];
                let d2 = rel[0] * rel[0] + rel[1] * rel[1];
                if d2 >= best * best || d2 == 0.0 {
                    continue;
                }
                let d = d2.sqrt();
                if (rel[0] * axis[0] + rel[1] * axis[1]) < cos_half * d {
                    continue;
                }
                let dir = [rel[0] / d, rel[1] / d];
                if self.cast_ray(origin, dir, d * (1.0 - 1e-9) - 1e-9).is_none() {
                    best = d;
                    found = true;
                }
            }
        }
        found.then_some(best)
    }

    fn shapes(&self) -> impl Iterator<Item = (&Obstacle, Vec2)> + '_ {
        self.statics
            .iter()
            .map(|o| (o, [0.0, 0.0]))
            .chain(self.movers.iter().zip(&self.offsets).map(|(m, off)| (&m.shape, *off)))
    }

    /// Does the robot's rectangular footprint at `pose` touch or overlap an
    /// obstacle? (parry cuboid–polyline test, plus containment of the
    /// centre so that a footprint wholly inside a polygon also counts.)
    pub fn footprint_collides(&self, robot: &RobotParams, pose: Pose) -> bool {
        let fp = footprint_aabb(robot, pose);
        let [hx, hy] = robot.half_extents();
        let cub = Cuboid::new(Vector::new(hx, hy));
        let iso = Isometry::new(Vector::new(pose.x, pose.y), pose.theta);
        self.shapes().any(|(o, off)| {
            if aabb_gap(&fp, &o.polygon.aabb, off) > 0.0 {
                return false;
            }
            let oiso = Isometry::translation(off[0], off[1]);
            let hit = query::intersection_test(&iso, &cub, &oiso, &o.polyline).unwrap_or(false);
            hit || o.polygon.contains([pose.x - off[0], pose.y - off[1]])
        })
    }

    /// Distance from the footprint to the nearest obstacle, but at most
    /// `upper` (obstacles whose bounding boxes are farther than `upper` are
    /// skipped, which keeps the query cheap). 0 on contact.
    pub fn clearance(&self, robot: &RobotParams, pose: Pose, upper: f64) -> f64 {
        let fp = footprint_aabb(robot, pose);
        let [hx, hy] = robot.half_extents();
        let cub = Cuboid::new(Vector::new(hx, hy));
        let iso = Isometry::new(Vector::new(pose.x, pose.y), pose.theta);
        let mut best = upper;
        for (o, off) in self.shapes() {
            if aabb_gap(&fp, &o.polygon.aabb, off) >= best {
                continue;
            }
            if o.polygon.contains([pose.x - off[0], pose.y - off[1]]) {
                return 0.0;
            }
            let oiso = Isometry::translation(off[0], off[1]);
            if let Ok(d) = query::distance(&iso, &cub, &oiso, &o.polyline) {
                best = best.min(d);
            }
        }
        best
    }
}

fn footprint_aabb(robot: &RobotParams, pose: Pose) -> Aabb {
    aabb_of(&robot.corners(pose))
}

/// Gap between box `a` and box `b` translated by `off` (0 if they overlap;
/// the Euclidean gap otherwise).
fn aabb_gap(a: &Aabb, b: &Aabb, off: Vec2) -> f64 {
    let dx = (b.mins.x + off[0] - a.maxs.x).max(a.mins.x - b.maxs.x - off[0]).max(0.0);
    let dy = (b.mins.y + off[1] - a.maxs.y).max(a.mins.y - b.maxs.y - off[1]).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn square(cx: f64, cy: f64, h: f64) -> Polygon {
        Polygon::new(vec![[cx - h, cy - h], [cx + h, cy - h], [cx + h, cy + h], [cx - h, cy + h]])
            .unwrap()
    }

    #[test]
    fn footprint_collision_and_clearance() {
        // Box with its left face at x = 1.0; footprint half-length 0.255.
        let w = World::new(vec![square(1.5, 0.0, 0.5)], vec![], None);
        let r = RobotParams::default();
        // Robot at x = 0.7, heading +x: front at 0.955, 0.045 m from the box.
        let p = Pose { x: 0.7, y: 0.0, theta: 0.0 };
        assert!(!w.footprint_collides(&r, p));
        assert!((w.clearance(&r, p, 10.0) - 0.045).abs() < 1e-9);
        // At x = 0.75 the front (1.005) is inside the box.
        assert!(w.footprint_collides(&r, Pose { x: 0.75, ..p }));
        // Turned 90°, the half-width 0.215 faces the box: x = 0.79 leaves 1.0 − 1.005 < 0, collides;
        // x = 0.78 leaves 0.005 m.
        let q = Pose { x: 0.78, y: 0.0, theta: std::f64::consts::FRAC_PI_2 };
        assert!(!w.footprint_collides(&r, q));
        assert!((w.clearance(&r, q, 10.0) - 0.005).abs() < 1e-9);
        assert!(w.footprint_collides(&r, Pose { x: 0.79, ..q }));
        // Wholly inside counts as a collision.
        assert!(w.footprint_collides(&r, Pose { x: 1.5, ..p }));
    }

    #[test]
    fn bounds_and_movers() {
        let m = MovingObstacle {
            shape: Obstacle::new(square(0.0, 0.0, 0.1)),
            waypoints: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]],
            speed: 1.0,
            mode: PathMode::Loop,
            phase: 0.0,
        };
        // Loop length 1 + 1 + √2; at t = 1.5 it is half-way up the second leg.
        assert_eq!(m.position(1.5), [1.0, 0.5]);
        let mut w = World::new(vec![], vec![m], Some([-2.0, -2.0, 2.0, 2.0]));
        assert_eq!(w.statics.len(), 4);
        w.set_time(1.5);
        // A ray from (1, -1) up hits the mover's bottom face at y = 0.4.
        let h = w.cast_ray([1.0, -1.0], [0.0, 1.0], 5.0).unwrap();
        assert!((h.t - 1.4).abs() < 1e-12);
        // A ray to the left hits the bound wall at x = -2.
        let h = w.cast_ray([0.0, -1.0], [-1.0, 0.0], 5.0).unwrap();
        assert!((h.t - 2.0).abs() < 1e-12);
    }
}

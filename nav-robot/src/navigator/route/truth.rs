//! Perfect sensing, a diagnostic (`oracle_map`, `oracle_guard` in
//! [`RouteConfig`](super::RouteConfig)): `fuzzy-route` with its echo map
//! holding the scene's true static obstacles, or with its guard sweeping
//! against their true outlines. It is not a navigator (it reads the scene,
//! which no robot can); it splits a family's failures into those the sonar
//! ring's picture of the world causes and those of the rest: the route
//! costs, the tracking and the non-holonomic body. Movers are not in it.

use super::echo_map::EchoMap;
use crate::families::shapes::circumradius;
use crate::geometry::Vec2;
use crate::robot::Pose;
use crate::scenario::Scenario;
use crate::world::{MovingObstacle, World};

/// Spacing of the outline samples, metres: under half the guard's margin
/// (2.2 cm), so that no face or tip lies between two samples unseen, and
/// under a tenth of the echo map's cell.
pub const SAMPLE: f64 = 0.01;

/// Half the front ring's field, degrees: its ±90° sonars' cones reach 15°
/// beyond their axes.
pub const FRONT_FIELD_DEG: f64 = 105.0;

/// The scene as the simulator builds it ([`Scenario::world`]: the bounds
/// as its walls), as points along the obstacles' outlines.
#[derive(Debug, Clone)]
pub struct Truth {
    /// The static obstacles' outlines, world frame.
    outline: Vec<Vec2>,
    /// Each mover and its outline relative to its reference point.
    movers: Vec<(MovingObstacle, Vec<Vec2>)>,
    /// The [`NEAR_CELL`] cells a static outline crosses.
    near: std::collections::HashSet<(i64, i64)>,
    /// The simulator's world, for lines of sight ([`Truth::see`]).
    world: World,
    /// Which outline points have been seen ([`Truth::see`]).
    seen: Vec<bool>,
}

/// Cell size of [`Truth::near_static`], metres.
pub const NEAR_CELL: f64 = 0.1;

fn near_cell(p: Vec2) -> (i64, i64) {
    ((p[0] / NEAR_CELL).floor() as i64, (p[1] / NEAR_CELL).floor() as i64)
}

/// `vertices`' closed outline sampled every [`SAMPLE`] metres, each edge's
/// first vertex included.
fn sampled(vertices: &[Vec2]) -> Vec<Vec2> {
    let mut out = Vec::new();
    for (k, &a) in vertices.iter().enumerate() {
        let b = vertices[(k + 1) % vertices.len()];
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = (len / SAMPLE).ceil().clamp(1.0, 1e7) as usize;
        out.extend((0..n).map(|i| {
            let t = i as f64 / n as f64;
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        }));
    }
    out
}

impl Truth {
    /// The outlines of `scenario`'s obstacles, static and moving.
    pub fn of(scenario: &Scenario) -> Truth {
        let world = scenario.world();
        let outline: Vec<Vec2> =
            world.statics.iter().flat_map(|o| sampled(&o.polygon.vertices)).collect();
        let movers =
            world.movers.iter().map(|m| (m.clone(), sampled(&m.shape.polygon.vertices))).collect();
        let near = outline.iter().map(|&p| near_cell(p)).collect();
        let seen = vec![false; outline.len()];
        Truth { outline, movers, near, world, seen }
    }

    /// Marks in `map` (occupied and firm) the static outline points that
    /// the robot at `pose` sees at time `t`: within `range` of its centre,
    /// within `half_fov` of its heading, and in line of sight (no obstacle,
    /// movers included, nearer along the ray): a perfect range sensor.
    /// Points once seen are remembered. Returns how many were new.
    pub fn see(
        &mut self,
        map: &mut EchoMap,
        pose: Pose,
        t: f64,
        range: f64,
        half_fov: f64,
    ) -> usize {
        let world = &mut self.world;
        world.set_time(t);
        let mut new = 0;
        for (p, seen) in self.outline.iter().zip(&mut self.seen) {
            if *seen {
                continue;
            }
            let (dx, dy) = (p[0] - pose.x, p[1] - pose.y);
            let d = dx.hypot(dy);
            if d > range || d == 0.0 {
                continue;
            }
            let bearing = crate::geometry::wrap_angle(dy.atan2(dx) - pose.theta);
            if bearing.abs() > half_fov {
                continue;
            }
            let blocked = world.cast_ray([pose.x, pose.y], [dx / d, dy / d], d - 0.02).is_some();
            if !blocked {
                *seen = true;
                new += 1;
                map.add(*p, u8::MAX, 0.0);
            }
        }
        new
    }

    /// Marks the points seen so far again (on a map that was forgotten or
    /// grown).
    pub fn stamp_seen(&self, map: &mut EchoMap) {
        for (p, _) in self.outline.iter().zip(&self.seen).filter(|(_, s)| **s) {
            map.add(*p, u8::MAX, 0.0);
        }
    }

    /// Is `p` in a [`NEAR_CELL`] cell that a static outline crosses?
    pub fn near_static(&self, p: Vec2) -> bool {
        self.near.contains(&near_cell(p))
    }

    /// Marks every cell of `map` that a static outline crosses occupied and
    /// firm, as if seen from close by (movers are left out: the map is of
    /// what stays).
    pub fn stamp(&self, map: &mut EchoMap) {
        for &p in &self.outline {
            map.add(p, u8::MAX, 0.0);
        }
    }

    /// The outline points within `range` of the robot's centre, the movers'
    /// where they are at time `t`.
    pub fn near(&self, pose: Pose, range: f64, t: f64) -> impl Iterator<Item = Vec2> + '_ {
        let r2 = range * range;
        let movers = self.movers.iter().flat_map(move |(m, shape)| {
            let [x, y] = m.position(t);
            shape.iter().map(move |p| [p[0] + x, p[1] + y])
        });
        self.outline
            .iter()
            .copied()
            .chain(movers)
            .filter(move |p| (p[0] - pose.x).powi(2) + (p[1] - pose.y).powi(2) <= r2)
    }
}

/// Every this many outline samples of a mover go to the forecast (3 cm
/// apart, under the give-way margin).
const FORECAST_THIN: usize = 3;

/// Perfect prediction (`oracle_movers`): the movers where their true paths
/// take them.
impl super::give_way::Forecast for Truth {
    fn movers_at(&self, t: f64, centre: Vec2, range: f64, out: &mut Vec<Vec2>) {
        for (m, shape) in &self.movers {
            let [x, y] = m.position(t);
            let reach = range
                + m.shape.polygon.vertices.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
            if (x - centre[0]).hypot(y - centre[1]) > reach {
                continue;
            }
            out.extend(shape.iter().step_by(FORECAST_THIN).map(|p| [p[0] + x, p[1] + y]));
        }
    }
}

/// Perfect tracking (`oracle_tracks`): each mover where it is at `now`,
/// moving on at the velocity it has then (the best a tracker of position
/// and velocity could forecast; the turns of its path are not known).
#[derive(Debug, Clone, Copy)]
pub struct Tracked<'a> {
    /// The scene.
    pub truth: &'a Truth,
    /// When the movers were seen, seconds.
    pub now: f64,
    /// Where the robot was then.
    pub from: crate::robot::Pose,
    /// Only movers within this bearing of the heading, radians.
    pub fov: f64,
    /// … and this distance, metres.
    pub range: f64,
    /// Which part of the velocity is forecast.
    pub velocity: super::config::TrackVelocity,
}

impl super::give_way::Forecast for Tracked<'_> {
    fn movers_at(&self, t: f64, centre: Vec2, range: f64, out: &mut Vec<Vec2>) {
        // Velocity by a central difference over 10 ms (exact on a leg).
        const H: f64 = 0.005;
        for (m, shape) in &self.truth.movers {
            let [x0, y0] = m.position(self.now);
            let (dx, dy) = (x0 - self.from.x, y0 - self.from.y);
            let bearing = crate::geometry::wrap_angle(dy.atan2(dx) - self.from.theta);
            if bearing.abs() > self.fov || dx.hypot(dy) > self.range {
                continue;
            }
            let ([xa, ya], [xb, yb]) = (m.position(self.now - H), m.position(self.now + H));
            let (vx, vy) = ((xb - xa) / (2.0 * H), (yb - ya) / (2.0 * H));
            let (vx, vy) = match self.velocity {
                super::config::TrackVelocity::Full => (vx, vy),
                super::config::TrackVelocity::Zero => (0.0, 0.0),
                super::config::TrackVelocity::Radial => {
                    let d = dx.hypot(dy).max(1e-9);
                    let (ux, uy) = (dx / d, dy / d);
                    let along = vx * ux + vy * uy;
                    (along * ux, along * uy)
                }
            };
            let dt = t - self.now;
            let [x, y] = [x0 + vx * dt, y0 + vy * dt];
            let reach = range + circumradius(&m.shape.polygon.vertices);
            if (x - centre[0]).hypot(y - centre[1]) > reach {
                continue;
            }
            out.extend(shape.iter().step_by(FORECAST_THIN).map(|p| [p[0] + x, p[1] + y]));
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn outlines_are_sampled_every_centimetre_and_stamped_firm() {
        // A 0.4 m square, a 0.2 m square moving along y = -0.6 at 0.5 m/s,
        // and bounds, whose walls (`world::BOUND_WALL` = 5 cm thick) stand
        // just outside them.
        let toml = "time_limit = 10\ntolerance = 0.1\nstart = { x = 0, y = 0 }\n\
                    target = [3, 0]\nbounds = [-1.03, -0.97, 3.97, 1.03]\n\
                    [[obstacles]]\n\
                    vertices = [[1.03, -0.17], [1.43, -0.17], [1.43, 0.23], [1.03, 0.23]]\n\
                    [[moving]]\nvertices = [[-0.1, -0.1], [0.1, -0.1], [0.1, 0.1], [-0.1, 0.1]]\n\
                    waypoints = [[0, -0.6], [2, -0.6]]\nspeed = 0.5\n";
        let sc = Scenario::from_str_at(toml, "t.toml".as_ref()).unwrap();
        let t = Truth::of(&sc);
        // Perimeters: the square 1.6 m; the walls 2 × (5.1 + 0.05) and
        // 2 × (2 + 0.05), 28.8 m; at 1 cm 160 + 2880 points, give or take
        // one per edge where a length's division rounds up. The mover: 80.
        assert!((3040..=3060).contains(&t.outline.len()), "{}", t.outline.len());
        assert_eq!(t.movers[0].1.len(), 80);
        // From (1.23, 0.53) the square's top face y = 0.23 is within
        // 0.31 m where |x − 1.23| ≤ √(0.31² − 0.3²) = 0.078: the samples
        // 1.16 … 1.30, 15 of them; every other face and wall is farther,
        // and so is the mover (at x = 1 at t = 2 s, its top face 1.03 m
        // below).
        let above = Pose { x: 1.23, y: 0.53, theta: 0.0 };
        assert_eq!(t.near(above, 0.31, 2.0).count(), 15);
        // From the start, at t = 0 the mover is at (0, -0.6): its top face
        // y = -0.5 is 0.5 m away, nothing else within 0.97 m. Within
        // 0.55 m: the top face's 20 samples (|x| ≤ 0.1 < √(0.55² − 0.5²) =
        // 0.229), and on its sides the samples with 0.1² + y² ≤ 0.55², i.e.
        // y ≥ -0.54: -0.51 … -0.54 on the right (its top corner belongs to
        // the top face), -0.5 … -0.54 on the left: 29.
        let at = Pose { x: 0.0, y: 0.0, theta: 0.0 };
        assert_eq!(t.near(at, 0.45, 0.0).count(), 0);
        assert_eq!(t.near(at, 0.55, 0.0).count(), 29);
        // At t = 2 s it is at (1, -0.6), out of reach.
        assert_eq!(t.near(at, 0.55, 2.0).count(), 0);
        let mut map = EchoMap::new([-1.5, -1.5], [4.5, 1.5], 0.1, 0.26, 0.5);
        t.stamp(&mut map);
        let cell = |p: Vec2| map.cell_of(p).unwrap();
        assert!(map.firm(cell([1.08, 0.05])), "on the square's left face");
        assert!(!map.occupied(cell([1.25, 0.05])), "inside it, no outline");
        assert!(map.firm(cell([3.95, 0.35])), "on the right wall");
        assert!(!map.occupied(cell([0.05, -0.55])), "the mover is not mapped");
        assert!(!map.occupied(cell([0.5, 0.5])), "open floor");
    }

    #[test]
    fn perfect_tracking_runs_on_at_the_present_velocity() {
        use crate::navigator::route::give_way::Forecast;
        // A 0.2 m square shuttling along y = -0.6 between x = 0 and 2 at
        // 0.5 m/s (at x = 0 at t = 0, at x = 2 at t = 4 s, back at 8 s).
        let toml = "time_limit = 10\ntolerance = 0.1\nstart = { x = 0, y = 0 }\n\
                    target = [3, 0]\n\
                    [[moving]]\nvertices = [[-0.1, -0.1], [0.1, -0.1], [0.1, 0.1], [-0.1, 0.1]]\n\
                    waypoints = [[0, -0.6], [2, -0.6]]\nspeed = 0.5\n";
        let sc = Scenario::from_str_at(toml, "t.toml".as_ref()).unwrap();
        let t = Truth::of(&sc);
        let centre = |f: &dyn Forecast, at: f64| {
            let mut out = Vec::new();
            f.movers_at(at, [0.0, 0.0], 100.0, &mut out);
            let n = out.len() as f64;
            let (x, y) = out.iter().fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
            [x / n, y / n]
        };
        let near = |a: Vec2, b: Vec2| (a[0] - b[0]).abs() < 0.01 && (a[1] - b[1]).abs() < 0.01;
        use crate::navigator::route::config::TrackVelocity::{Full, Radial, Zero};
        let origin = |theta| crate::robot::Pose { x: 0.0, y: 0.0, theta };
        let seen = |now, from, fov, range, velocity| Tracked {
            truth: &t,
            now,
            from,
            fov,
            range,
            velocity,
        };
        // Seen at 1 s (x = 0.5, +0.5 m/s): at 2 s x = 1, as the truth.
        let k = seen(1.0, origin(0.0), 4.0, 1e3, Full);
        assert!(near(centre(&k, 2.0), [1.0, -0.6]) && near(centre(&t, 2.0), [1.0, -0.6]));
        // Seen at 3.5 s (x = 1.75): at 5 s it runs on to x = 2.5, where
        // the true path has turned back to x = 1.5. (The outline samples
        // are a square's, every third: their mean is within 1 cm of the
        // centre.)
        let k = seen(3.5, origin(0.0), 4.0, 1e3, Full);
        assert!(near(centre(&k, 5.0), [2.5, -0.6]), "{:?}", centre(&k, 5.0));
        assert!(near(centre(&t, 5.0), [1.5, -0.6]), "{:?}", centre(&t, 5.0));
        // Seen at 1 s from the origin: the mover at (0.5, -0.6), 0.781 m
        // away along u = (0.640, -0.768). Its radial velocity is
        // (0.5 · 0.640) u = (0.2049, -0.2459) m/s, so a second on it is at
        // (0.705, -0.846); with no velocity it stays at (0.5, -0.6).
        let radial = seen(1.0, origin(0.0), 4.0, 1e3, Radial);
        assert!(near(centre(&radial, 2.0), [0.705, -0.846]), "{:?}", centre(&radial, 2.0));
        let zero = seen(1.0, origin(0.0), 4.0, 1e3, Zero);
        assert!(near(centre(&zero, 2.0), [0.5, -0.6]), "{:?}", centre(&zero, 2.0));
        // Facing +y the mover is 140° off the heading: outside a 105° field
        // of view (inside 145°); 0.781 m away: beyond a 0.75 m range.
        let count = |f: &dyn Forecast| {
            let mut out = Vec::new();
            f.movers_at(2.0, [0.0, 0.0], 100.0, &mut out);
            out.len()
        };
        let up = std::f64::consts::FRAC_PI_2;
        assert_eq!(count(&seen(1.0, origin(up), 105f64.to_radians(), 1e3, Full)), 0);
        assert!(count(&seen(1.0, origin(up), 145f64.to_radians(), 1e3, Full)) > 0);
        assert_eq!(count(&seen(1.0, origin(0.0), 4.0, 0.75, Full)), 0);
        assert!(count(&seen(1.0, origin(0.0), 4.0, 0.8, Full)) > 0);
    }

    #[test]
    fn a_perfect_range_sensor_sees_what_is_in_sight_and_remembers_it() {
        // A wall across the view 1 m ahead, a square hidden behind it.
        let toml = "time_limit = 10\ntolerance = 0.1\nstart = { x = 0, y = 0 }\n\
                    target = [3, 0]\n\
                    [[obstacles]]\nvertices = [[1, -0.5], [1.05, -0.5], [1.05, 0.5], [1, 0.5]]\n\
                    [[obstacles]]\nvertices = [[2, -0.1], [2.2, -0.1], [2.2, 0.1], [2, 0.1]]\n";
        let sc = Scenario::from_str_at(toml, "t.toml".as_ref()).unwrap();
        let mut t = Truth::of(&sc);
        let mut map = EchoMap::new([-0.55, -1.55], [3.45, 1.45], 0.1, 0.26, 0.5);
        let cell = |m: &EchoMap, p: Vec2| m.firm(m.cell_of(p).unwrap());
        let at = Pose { x: 0.0, y: 0.0, theta: 0.0 };
        let (range, fov) = (3.0, FRONT_FIELD_DEG.to_radians());
        assert!(t.see(&mut map, at, 0.0, range, fov) > 0);
        assert!(cell(&map, [1.0, 0.0]) && cell(&map, [1.0, 0.45]), "the wall's face");
        assert!(!cell(&map, [2.1, 0.1]) && !cell(&map, [2.0, 0.0]), "behind the wall");
        // Nothing new from the same pose; out of range, nothing either.
        assert_eq!(t.see(&mut map, at, 0.3, range, fov), 0);
        // Above the square looking down (−y), 0.9 m from its top face.
        let above = Pose { x: 2.1, y: 1.0, theta: -std::f64::consts::FRAC_PI_2 };
        assert!(t.see(&mut map, above, 0.6, 0.5, fov) == 0, "beyond 0.5 m");
        assert!(t.see(&mut map, above, 0.9, range, fov) > 0);
        assert!(cell(&map, [2.1, 0.1]), "its top face");
        // A forgotten map gets what was seen back.
        let mut fresh = EchoMap::new([-0.55, -1.55], [3.45, 1.45], 0.1, 0.26, 0.5);
        t.stamp_seen(&mut fresh);
        assert!(cell(&fresh, [2.1, 0.1]) && cell(&fresh, [1.0, 0.0]));
        assert!(!cell(&fresh, [2.0, -0.1]), "its bottom face was never in sight");
    }
}

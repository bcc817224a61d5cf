//! A drawn scene before it becomes a [`Scenario`]: the geometry, a random
//! rotation/mirror of the whole scene, the solvability check and the time
//! limit.

use super::split::{Source, stream_seed};
use crate::geometry::{Polygon, Vec2};
use crate::planner::{FreeSpace, Plan, robot_radius};
use crate::robot::RobotParams;
use crate::scenario::{MovingSpec, ObstacleSpec, Scenario, Start};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// Free space required around the start and the target beyond the
/// footprint's circumscribed radius, metres (corridors use less: their
/// start and target are in a corridor's middle).
pub const START_MARGIN: f64 = 0.3;

/// Control period of generated scenes, seconds (the paper's T).
pub const DT: f64 = 0.3;

/// Arrival tolerance of generated scenes, metres (the paper scenes').
pub const TOLERANCE: f64 = 0.25;

/// The time limit of a generated scene with shortest path `l` metres:
/// `60 s + l / (0.125 m/s)`, rounded up to a whole second. A fixed minute
/// for turning and hesitating, plus the path at 0.125 m/s, about a third of
/// the navigator's cruising speed (FLC-RT's fast cells are 0.3–0.45 m/s),
/// which leaves room for one wall-following detour (the follower gives up
/// after 50 s). paper-1's ℓ ≈ 4 m would get 92 s, paper-2's ≈ 8.7 m 130 s.
///
/// ```
/// use nav_robot::families::draft::time_limit;
/// assert_eq!(time_limit(4.0), 92.0);
/// assert_eq!(time_limit(8.61), 129.0); // 60 + 68.88, rounded up
/// ```
pub fn time_limit(l: f64) -> f64 {
    (60.0 + l / 0.125).ceil()
}

/// A scene as drawn: static obstacles, bounds, start, target, movers.
#[derive(Debug, Clone, PartialEq)]
pub struct Draft {
    /// Static obstacles' vertex lists.
    pub obstacles: Vec<Vec<Vec2>>,
    /// Optional bounds `[x_min, y_min, x_max, y_max]`.
    pub bounds: Option<[f64; 4]>,
    /// Start position.
    pub start: Vec2,
    /// Target position.
    pub target: Vec2,
    /// Moving obstacles.
    pub moving: Vec<MovingSpec>,
}

/// `x` rounded to the millimetre (or to 0.001 of its unit).
pub fn mm(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

fn map_pt(p: Vec2, quarter_turns: u32, mirror: bool) -> Vec2 {
    let mut q = if mirror { [p[0], -p[1]] } else { p };
    for _ in 0..quarter_turns % 4 {
        q = [-q[1], q[0]];
    }
    q
}

impl Draft {
    /// The free space of the static part for the robot's disc.
    pub fn free_space(&self, radius: f64) -> FreeSpace {
        let polys = self.obstacles.iter().filter_map(|v| Polygon::new(v.clone())).collect();
        FreeSpace::new(polys, self.bounds, radius)
    }

    /// Mirrors the whole scene in the x axis (if `mirror`), then turns it
    /// by `quarter_turns` × 90° (bounds stay axis-aligned).
    pub fn transform(&mut self, quarter_turns: u32, mirror: bool) {
        let m = |p: Vec2| map_pt(p, quarter_turns, mirror);
        for o in &mut self.obstacles {
            for p in o.iter_mut() {
                *p = m(*p);
            }
        }
        for mv in &mut self.moving {
            for p in mv.vertices.iter_mut().chain(mv.waypoints.iter_mut()) {
                *p = m(*p);
            }
        }
        self.start = m(self.start);
        self.target = m(self.target);
        if let Some([x0, y0, x1, y1]) = self.bounds {
            let (a, b) = (m([x0, y0]), m([x1, y1]));
            self.bounds = Some([a[0].min(b[0]), a[1].min(b[1]), a[0].max(b[0]), a[1].max(b[1])]);
        }
    }

    /// What every procedural family does last: one of the eight
    /// symmetries of the square, uniformly, so that no direction and no
    /// handedness (the follower keeps walls on its right) is favoured; then
    /// every coordinate rounded to the millimetre (readable files; the
    /// solvability check runs on the rounded scene).
    pub fn finish(&mut self, rng: &mut ChaCha8Rng) {
        let q = rng.random_range(0..4u32);
        let mirror = rng.random_bool(0.5);
        self.transform(q, mirror);
        let r = |p: &mut Vec2| *p = [mm(p[0]), mm(p[1])];
        self.obstacles.iter_mut().flatten().for_each(r);
        r(&mut self.start);
        r(&mut self.target);
        if let Some(b) = &mut self.bounds {
            b.iter_mut().for_each(|x| *x = mm(*x));
        }
    }

    /// A walled grid scene (`corridor`, `maze`): the start and the target at
    /// the centres of grid cells `(i, j)` of pitch `pitch`, no bounds (the
    /// walls enclose it), finished ([`Draft::finish`]) and solved with the
    /// default robot and `margin`.
    pub fn on_grid(
        obstacles: Vec<Vec<Vec2>>,
        pitch: f64,
        start: (usize, usize),
        target: (usize, usize),
        margin: f64,
        rng: &mut ChaCha8Rng,
    ) -> Option<(Draft, Plan)> {
        let centre = |(i, j): (usize, usize)| [(i as f64 + 0.5) * pitch, (j as f64 + 0.5) * pitch];
        let mut d = Draft {
            obstacles,
            bounds: None,
            start: centre(start),
            target: centre(target),
            moving: vec![],
        };
        d.finish(rng);
        let plan = d.solve(&RobotParams::default(), margin)?;
        Some((d, plan))
    }

    /// The shortest path of the static part, if the start and the target
    /// are clear by `margin` beyond the disc and a path exists.
    pub fn solve(&self, robot: &RobotParams, margin: f64) -> Option<Plan> {
        let r = robot_radius(robot);
        let margin = self.free_space(r + margin);
        if !margin.point_free(self.start) || !margin.point_free(self.target) {
            return None;
        }
        self.free_space(r).shortest_path(self.start, self.target)
    }

    /// The scenario: default robot, sonar and navigator, the sonar seed
    /// from the episode's own stream, the start heading toward the plan's
    /// first leg turned by U(−60°, 60°) (to 0.1°), and the time limit of
    /// [`time_limit`].
    pub fn into_scenario(
        self,
        name: String,
        description: String,
        episode_seed: u64,
        plan: &Plan,
        rng: &mut ChaCha8Rng,
    ) -> Scenario {
        let next = plan.waypoints.get(1).copied().unwrap_or(self.target);
        let bearing = (next[1] - self.start[1]).atan2(next[0] - self.start[0]).to_degrees();
        let heading = ((bearing + rng.random_range(-60.0..60.0)) * 10.0).round() / 10.0;
        Scenario {
            name,
            description,
            dt: DT,
            time_limit: time_limit(plan.length_m),
            seed: stream_seed(episode_seed, Source::Sonar),
            tolerance: TOLERANCE,
            start: Start { x: self.start[0], y: self.start[1], heading_deg: heading },
            target: self.target,
            bounds: self.bounds,
            obstacles: self
                .obstacles
                .into_iter()
                .map(|vertices| ObstacleSpec { name: None, vertices })
                .collect(),
            moving: self.moving,
            sonar: Default::default(),
            robot: Default::default(),
            navigator: Default::default(),
            uncertainty: Default::default(),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turn_and_mirror() {
        assert_eq!(map_pt([1.0, 2.0], 1, false), [-2.0, 1.0]);
        assert_eq!(map_pt([1.0, 2.0], 0, true), [1.0, -2.0]);
        let mut d = Draft {
            obstacles: vec![],
            bounds: Some([0.0, 0.0, 4.0, 2.0]),
            start: [1.0, 1.0],
            target: [3.0, 1.0],
            moving: vec![],
        };
        d.transform(1, false);
        assert_eq!(d.bounds, Some([-2.0, 0.0, 0.0, 4.0]));
        assert_eq!(d.target, [-1.0, 3.0]);
    }
}

//! `dynamic`: a `clutter`, `trap` or `corridor` scene (uniformly) plus 1–4
//! moving obstacles.
//!
//! Parameters (all uniform unless stated):
//! - mover shape: a random convex polygon of circumradius `[0.15, 0.3]` m
//!   about its reference point;
//! - speed `[0.1, 0.4]` m/s; path `ping-pong` or `loop` (probability ½
//!   each); phase (start offset along the path) `[0, period)`, the period
//!   being the path's length over the speed (twice the length for
//!   ping-pong);
//! - the first mover, and each further one with probability ½, **crosses
//!   the robot's way**: its path is centred on a point at `[0.2, 0.8]` of
//!   the planner's shortest path, across it: a ping-pong segment of
//!   half-length `h ∈ [0.8, 2]` m perpendicular to the path there, or a
//!   loop: the rectangle `h` across and `a ∈ [0.3, 1]` m along the path
//!   around that point. The others run through 2–4 (ping-pong) or 3–4
//!   (loop) points drawn in the scene's bounding box;
//! - every leg of a mover's path keeps the mover's disc plus 0.05 m clear
//!   of the static obstacles (a crossing path is shrunk by 0.7 up to five
//!   times until it fits; a mover that does not fit is left out), and its
//!   whole sweep stays [`SWEEP_MARGIN`] beyond the robot's disc away from
//!   the start (so nothing can hit the robot before it moves);
//! - solvability is that of the static part; the time limit is the static
//!   shortest path's. A mover may still block a narrow corridor for a
//!   while: that is the test.

use super::draft::{Draft, mm};
use super::shapes::{circumradius, random_convex};
use super::{Family, FamilyEntry, Generator};
use super::{clutter, corridor, trap};
use crate::geometry::{Vec2, point_segment_distance};
use crate::planner::{Plan, robot_radius};
use crate::robot::RobotParams;
use crate::scenario::MovingSpec;
use crate::world::PathMode;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The `dynamic` family's registry entry.
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "dynamic",
    tag: 4,
    summary: "Clutter, trap or corridor plus 1–4 moving obstacles",
    held_out: false,
    generator: Generator::Draw(draw),
});

/// Distance kept between a mover's swept disc and the robot's disc at the
/// start, metres.
pub const SWEEP_MARGIN: f64 = 0.3;

/// The point at fraction `f` of the plan's length and the unit direction
/// of the plan there.
fn along(plan: &Plan, f: f64) -> (Vec2, Vec2) {
    let mut s = f * plan.length_m;
    let w = &plan.waypoints;
    for k in 0..w.len().saturating_sub(1) {
        let (a, b) = (w[k], w[k + 1]);
        let l = (b[0] - a[0]).hypot(b[1] - a[1]);
        if l <= 0.0 {
            continue;
        }
        let u = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
        if s <= l || k + 2 == w.len() {
            let t = s.min(l);
            return ([a[0] + t * u[0], a[1] + t * u[1]], u);
        }
        s -= l;
    }
    (w[0], [1.0, 0.0])
}

fn legs(points: &[Vec2], mode: PathMode) -> Vec<(Vec2, Vec2)> {
    let mut v: Vec<(Vec2, Vec2)> = points.windows(2).map(|p| (p[0], p[1])).collect();
    if mode == PathMode::Loop && points.len() > 2 {
        v.push((points[points.len() - 1], points[0]));
    }
    v
}

fn path_length(points: &[Vec2], mode: PathMode) -> f64 {
    let open: f64 = legs(points, PathMode::PingPong)
        .iter()
        .map(|(a, b)| (b[0] - a[0]).hypot(b[1] - a[1]))
        .sum();
    match mode {
        PathMode::PingPong => 2.0 * open,
        PathMode::Loop => {
            legs(points, mode).iter().map(|(a, b)| (b[0] - a[0]).hypot(b[1] - a[1])).sum()
        }
    }
}

/// A crossing path around the point at fraction `f` of the plan: `h`
/// to each side across it, and (loop) `a` back and forth along it.
fn crossing(plan: &Plan, f: f64, h: f64, a: f64, mode: PathMode) -> Vec<Vec2> {
    let (p, u) = along(plan, f);
    let n = [-u[1], u[0]];
    let at = |x: f64, y: f64| [p[0] + x * u[0] + y * n[0], p[1] + x * u[1] + y * n[1]];
    match mode {
        PathMode::PingPong => vec![at(0.0, -h), at(0.0, h)],
        PathMode::Loop => vec![at(-a, -h), at(a, -h), at(a, h), at(-a, h)],
    }
}

/// One draw (turned by a random symmetry and rounded by the base family;
/// mover coordinates to the millimetre, speeds to mm/s, phases to 0.01 s)
/// and its plan, or `None` if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let (mut d, plan) = match rng.random_range(0..3) {
        0 => clutter::draw(rng),
        1 => trap::draw(rng),
        _ => corridor::draw(rng),
    }?;
    let r = robot_radius(&RobotParams::default());
    let all: Vec<Vec2> = d.obstacles.iter().flatten().copied().chain([d.start, d.target]).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &all {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    if let Some([x0, y0, x1, y1]) = d.bounds {
        (lo, hi) = ([x0, y0], [x1, y1]);
    }
    let count = rng.random_range(1..=4);
    for m in 0..count {
        let rad = rng.random_range(0.15..0.3);
        let shape: Vec<Vec2> =
            random_convex(rng, rad).into_iter().map(|p| [mm(p[0]), mm(p[1])]).collect();
        let rad = circumradius(&shape);
        let speed = mm(rng.random_range(0.1..0.4));
        let mode = if rng.random_bool(0.5) { PathMode::PingPong } else { PathMode::Loop };
        let crosses = m == 0 || rng.random_bool(0.5);
        let free = d.free_space(rad + 0.05);
        let fits = |pts: &[Vec2]| {
            legs(pts, mode).iter().all(|&(a, b)| free.segment_free(a, b))
                && legs(pts, mode)
                    .iter()
                    .all(|&(a, b)| point_segment_distance(d.start, a, b) >= r + rad + SWEEP_MARGIN)
        };
        let waypoints = if crosses {
            let f = rng.random_range(0.2..0.8);
            let mut h = rng.random_range(0.8..2.0);
            let mut a = rng.random_range(0.3..1.0);
            let mut found = None;
            for _ in 0..6 {
                let pts: Vec<Vec2> = crossing(&plan, f, h, a, mode)
                    .into_iter()
                    .map(|p| [mm(p[0]), mm(p[1])])
                    .collect();
                if fits(&pts) {
                    found = Some(pts);
                    break;
                }
                h *= 0.7;
                a *= 0.7;
            }
            found
        } else {
            let n = match mode {
                PathMode::PingPong => rng.random_range(2..=4),
                PathMode::Loop => rng.random_range(3..=4),
            };
            let pts: Vec<Vec2> = (0..n)
                .map(|_| [mm(rng.random_range(lo[0]..hi[0])), mm(rng.random_range(lo[1]..hi[1]))])
                .collect();
            fits(&pts).then_some(pts)
        };
        // Draw the phase whether or not the mover fits, so the stream's use
        // does not depend on the geometry test.
        let phase_u = rng.random_range(0.0..1.0);
        if let Some(waypoints) = waypoints {
            let period = path_length(&waypoints, mode) / speed;
            d.moving.push(MovingSpec {
                name: Some(format!("mover {}", m + 1)),
                vertices: shape,
                waypoints,
                speed,
                mode,
                phase: (phase_u * period * 100.0).round() / 100.0,
            });
        }
    }
    if d.moving.is_empty() {
        return None;
    }
    Some((d, plan))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn point_along_a_plan() {
        // An L: (0,0) → (2,0) → (2,2), length 4. Half-way is the corner,
        // 3/4 is (2, 1) heading +y.
        let plan = Plan { length_m: 4.0, waypoints: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]] };
        let (p, u) = along(&plan, 0.75);
        assert!((p[0] - 2.0).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12);
        assert!(u[0].abs() < 1e-12 && (u[1] - 1.0).abs() < 1e-12);
        // A ping-pong across it there: (2 − h, 1) to (2 + h, 1)... n = (−1, 0).
        let c = crossing(&plan, 0.75, 0.5, 0.0, PathMode::PingPong);
        assert!((c[0][0] - 2.5).abs() < 1e-12 && (c[1][0] - 1.5).abs() < 1e-12);
        // Lengths: ping-pong twice the open path, loop the closed one.
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(path_length(&sq, PathMode::PingPong), 6.0);
        assert_eq!(path_length(&sq, PathMode::Loop), 4.0);
    }
}

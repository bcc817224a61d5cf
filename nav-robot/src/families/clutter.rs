//! `clutter`: random polygons in a bounded field, the start and the target
//! at opposite ends (the idea of BARN, Perille et al. 2020, *Benchmarking
//! Metric Ground Navigation*).
//!
//! Parameters (all uniform):
//! - field `W × H` with `W ∈ [8, 12]` m, `H ∈ [6, 9]` m, walled (`bounds`);
//! - start at `x ∈ [0.6, 1.2]` m from the left wall, target at the same
//!   distance from the right wall, both at `y ∈ [0.6, H − 0.6]`: at least
//!   5.6 m apart;
//! - `n ∈ [5, 40]` obstacles, each convex (probability 0.6; 3–7 vertices,
//!   squashed by up to ½) or star-shaped non-convex (0.4; 5–9 vertices,
//!   inner radii 0.3–0.6 of the outer), of circumradius
//!   `R ∈ [0.5, 1]·R_max`, `R_max = clamp(√(0.3·W·H/(π n)), 0.3, 0.8)` m (so
//!   the bounding circles cover at most about 30 % of the field);
//! - minimum gap [`MIN_GAP`] = 0.15 m between bounding circles (so
//!   obstacles never touch; gaps narrower than the robot are allowed, they
//!   make walls), and each circle at least `R + r + 0.3` m from the start and
//!   the target (r the robot's circumscribed radius);
//! - a centre is drawn up to 50 times; an obstacle that does not fit is left
//!   out.

use super::draft::{Draft, START_MARGIN};
use super::shapes::{place, random_convex, random_star};
use super::{Family, FamilyEntry, Generator};
use crate::planner::{Plan, robot_radius};
use crate::robot::RobotParams;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// The `clutter` family's registry entry.
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "clutter",
    tag: 1,
    summary: "5–40 random convex and star-shaped polygons in a bounded field",
    held_out: false,
    generator: Generator::Draw(draw),
});

/// Smallest gap between two obstacles' bounding circles, metres.
pub const MIN_GAP: f64 = 0.15;

/// One draw (already turned by a random symmetry) and its plan, or `None`
/// if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let robot = RobotParams::default();
    let r = robot_radius(&robot);
    let w = rng.random_range(8.0..12.0);
    let h = rng.random_range(6.0..9.0);
    let start = [rng.random_range(0.6..1.2), rng.random_range(0.6..h - 0.6)];
    let target = [w - rng.random_range(0.6..1.2), rng.random_range(0.6..h - 0.6)];
    let n = rng.random_range(5..=40usize);
    let r_max = (0.3 * w * h / (PI * n as f64)).sqrt().clamp(0.3, 0.8);
    let mut circles: Vec<([f64; 2], f64)> = Vec::new();
    let mut obstacles = Vec::new();
    for _ in 0..n {
        let rad = rng.random_range(0.5..1.0) * r_max;
        let convex = rng.random_bool(0.6);
        let shape = if convex { random_convex(rng, rad) } else { random_star(rng, rad) };
        for _ in 0..50 {
            let c = [rng.random_range(rad..w - rad), rng.random_range(rad..h - rad)];
            let far = |p: [f64; 2], d: f64| (c[0] - p[0]).hypot(c[1] - p[1]) >= d;
            let clear_ends =
                far(start, rad + r + START_MARGIN) && far(target, rad + r + START_MARGIN);
            if clear_ends && circles.iter().all(|&(p, q)| far(p, rad + q + MIN_GAP)) {
                circles.push((c, rad));
                obstacles.push(place(&shape, 0.0, c));
                break;
            }
        }
    }
    let mut d = Draft { obstacles, bounds: Some([0.0, 0.0, w, h]), start, target, moving: vec![] };
    d.finish(rng);
    let plan = d.solve(&robot, START_MARGIN)?;
    Some((d, plan))
}

//! `trap`: U- and V-shaped cul-de-sacs between the start and the target,
//! the local minimum of reactive navigation (paper-2's U, generalised).
//!
//! Parameters (all uniform unless stated):
//! - start at the origin, target at `(L, 0)`: one trap (probability 0.7)
//!   with `L ∈ [6, 10]` m, centred at `x ∈ [0.4, 0.6]·L`; or two in a row
//!   (0.3) with `L ∈ [10, 14]` m, at `0.3 L` and `0.68 L`; each centre
//!   shifted by `y ∈ [−0.5, 0.5]` m off the line;
//! - each trap is a U (probability 0.6: inside depth `[1.2, 3]` m, width
//!   `[1, 3]` m) or a V (0.4: arms `[1.5, 3.2]` m at a half-angle of
//!   `[20°, 40°]`), walls `[0.15, 0.3]` m thick, one non-convex polygon;
//! - orientation: the mouth faces the start, turned by `[−75°, 75°]`;
//! - nested (probability 0.25 per trap, U only, inside width ≥ 2.2 m and depth ≥ 1.9 m): a
//!   second, smaller U (inside width 0.8–1.1 m, depth 0.8 m up to 1 m less
//!   than the outer's) in the cavity, mouth the same way, its back 0.05–0.3 m
//!   in front of the outer's back wall;
//! - walled field: the bounding box of everything, grown by `[1.5, 2.5]` m.

use super::draft::{Draft, START_MARGIN};
use super::shapes::{bbox_centre, centred, place, rect, u_trap, v_trap};
use super::{Family, FamilyEntry, Generator};
use crate::geometry::Vec2;
use crate::planner::Plan;
use crate::robot::RobotParams;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The `trap` family's registry entry.
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "trap",
    tag: 2,
    summary: "U- and V-shaped cul-de-sacs between the start and the target",
    held_out: false,
    generator: Generator::Draw(draw),
});

/// One trap (and its nested inner trap, if any) in its local frame,
/// mouth toward −x, centred on its bounding box.
fn local_trap(rng: &mut ChaCha8Rng) -> Vec<Vec<Vec2>> {
    let t = rng.random_range(0.15..0.3);
    if rng.random_bool(0.6) {
        let depth = rng.random_range(1.2..3.0);
        let width = rng.random_range(1.0..3.0);
        let outer = u_trap(depth, width, t);
        let mut parts = vec![outer];
        if width >= 2.2 && depth >= 1.9 && rng.random_bool(0.25) {
            let w_in = rng.random_range(0.8..1.1);
            let d_in = rng.random_range(0.8..depth - 1.0);
            let gap = rng.random_range(0.05..0.3);
            // Back outer face of the inner U at x = depth − gap.
            let x0 = depth - gap - (d_in + t);
            parts.push(place(&u_trap(d_in, w_in, t), 0.0, [x0, 0.0]));
        }
        let c = bbox_centre(&parts[0]);
        parts.into_iter().map(|p| place(&p, 0.0, [-c[0], -c[1]])).collect()
    } else {
        let arm = rng.random_range(1.5..3.2);
        let half = rng.random_range(20f64..40.0).to_radians();
        vec![centred(v_trap(arm, half, t))]
    }
}

/// One draw (already turned by a random symmetry) and its plan, or `None`
/// if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let two = rng.random_bool(0.3);
    let (l, xs) = if two {
        let l = rng.random_range(10.0..14.0);
        (l, vec![0.3 * l, 0.68 * l])
    } else {
        let l = rng.random_range(6.0..10.0);
        (l, vec![rng.random_range(0.4..0.6) * l])
    };
    let mut obstacles = Vec::new();
    for x in xs {
        let parts = local_trap(rng);
        let at = [x, rng.random_range(-0.5..0.5)];
        // Mouth toward −x faces the start; turn by up to ±75°.
        let angle = rng.random_range(-75f64..75.0).to_radians();
        obstacles.extend(parts.iter().map(|p| place(p, angle, at)));
    }
    let (start, target) = ([0.0, 0.0], [l, 0.0]);
    let grow = rng.random_range(1.5..2.5);
    let all: Vec<Vec2> = obstacles.iter().flatten().copied().chain([start, target]).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &all {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    let b = rect(lo[0] - grow, lo[1] - grow, hi[0] + grow, hi[1] + grow);
    let mut d = Draft {
        obstacles,
        bounds: Some([b[0][0], b[0][1], b[2][0], b[2][1]]),
        start,
        target,
        moving: vec![],
    };
    d.finish(rng);
    let plan = d.solve(&RobotParams::default(), START_MARGIN)?;
    Some((d, plan))
}

//! `office` (**held out**, [`super::registry`]): rooms off a straight
//! hallway, one door each, furniture boxes in the rooms; the start in one
//! room, the target in another.
//!
//! The layout is the commonest office floor plan, a double-loaded corridor
//! (rooms on both sides of one hallway), as in the indoor floor plans of
//! HouseExpo (T. Li et al., *HouseExpo: A Large-scale 2D Indoor Layout
//! Dataset for Learning-based Algorithms on Mobile Robots*, IROS 2020),
//! made procedural and planner-checked the way BARN makes its obstacle
//! fields (D. Perille et al., *Benchmarking Metric Ground Navigation*, SSRR
//! 2020). Door gaps start at 0.8 m, about the 32 in (0.815 m) minimum clear
//! width of an accessible door (2010 ADA Standards, §404.2.3). Nothing here
//! was designed from a failure of this crate's navigators.
//!
//! Parameters (all uniform unless stated):
//! - hallway along x, clear width `H ∈ [1.2, 2.0]` m, closed at both ends;
//! - rooms on both sides, `k ∈ {2, 3, 4}` per side; on each side room
//!   widths (partition to partition) `U(2.5, 4)` m, then the shorter side's
//!   widths scaled up so both sides have the length of the longer; room
//!   depth (hallway wall to outer wall) `[2.5, 4]` m per side;
//! - walls `t ∈ [0.1, 0.2]` m thick, centred on their lines; the outer
//!   walls close the building, so no `bounds`;
//! - one door per room, in its hallway wall: a gap of clear width
//!   `[0.8, 1.2]` m whose centre leaves at least [`JAMB`] = 0.15 m of wall
//!   to each partition's face;
//! - start and target: two distinct rooms (uniformly among ordered pairs),
//!   each a uniform point of its room at least the robot's disc plus
//!   [`START_MARGIN`] from the room's walls;
//! - furniture: `0–4` boxes per room, each `[0.4, 1.6] × [0.4, 0.8]` m
//!   (desks, cabinets), axis-aligned with the long side along x or y (a fair
//!   coin), at a uniform place inside the room 0.05 m or more from its
//!   walls, kept if it is at least [`BOX_GAP`] = 0.1 m from the other boxes,
//!   [`DOOR_CLEAR`] = 0.8 m from its door's centre and the disc plus
//!   [`START_MARGIN`] from the start and the target (up to 30 places per
//!   box; a box that does not fit is left out). A box may still cut a room
//!   off; the planner then throws the draw away.
//!
//! Then, as every procedural family: one of the eight symmetries, the
//! millimetre rounding, the planner's check, the start heading and the
//! time limit of [`super::draft`].

use super::draft::{Draft, START_MARGIN};
use super::shapes::rect;
use super::{Family, FamilyEntry, Generator};
use crate::geometry::Vec2;
use crate::planner::{Plan, robot_radius};
use crate::robot::RobotParams;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The `office` family's registry entry (held out).
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "office",
    tag: 7,
    summary: "Rooms off a hallway (doors 0.8–1.2 m, furniture boxes), start and target in two rooms",
    held_out: true,
    generator: Generator::Draw(draw),
});

/// Wall left between a door gap and a partition's face, metres.
pub const JAMB: f64 = 0.15;

/// Smallest gap between two furniture boxes, metres.
pub const BOX_GAP: f64 = 0.1;

/// Smallest distance from a box to its room's door centre, metres.
pub const DOOR_CLEAR: f64 = 0.8;

/// An axis-aligned box `[x0, y0, x1, y1]`.
pub(super) type Aabb = [f64; 4];

/// Distance from `p` to the box `b` (0 inside).
pub(super) fn box_distance(b: Aabb, p: Vec2) -> f64 {
    let dx = (b[0] - p[0]).max(p[0] - b[2]).max(0.0);
    let dy = (b[1] - p[1]).max(p[1] - b[3]).max(0.0);
    dx.hypot(dy)
}

/// Distance between two boxes (0 if they overlap).
fn box_gap(a: Aabb, b: Aabb) -> f64 {
    let dx = (a[0] - b[2]).max(b[0] - a[2]).max(0.0);
    let dy = (a[1] - b[3]).max(b[1] - a[3]).max(0.0);
    dx.hypot(dy)
}

/// One room: its clear inside and its door's centre on the hallway wall.
#[derive(Debug, Clone, Copy)]
struct Room {
    inside: Aabb,
    door: Vec2,
}

/// The walls along one hallway line `y`, from `x = 0` to `x = length`,
/// interrupted by the door gaps `(centre, width)` (sorted by centre).
fn wall_with_doors(y: f64, length: f64, t: f64, doors: &[(f64, f64)]) -> Vec<Vec<Vec2>> {
    let h = 0.5 * t;
    let mut out = Vec::new();
    let mut x = -h;
    for &(c, w) in doors {
        out.push(rect(x, y - h, c - 0.5 * w, y + h));
        x = c + 0.5 * w;
    }
    out.push(rect(x, y - h, length + h, y + h));
    out
}

/// Furniture for the room whose clear inside is `inside`: `0–4` boxes,
/// each `[0.4, 1.6] × [0.4, 0.8]` m, long side along x or y, at a uniform
/// place 0.05 m or more from the walls, kept if it is [`BOX_GAP`] from the
/// other boxes, [`DOOR_CLEAR`] from every door centre in `doors` and `m`
/// from every point of `clear` (30 tries per box).
pub(super) fn furnish(
    rng: &mut ChaCha8Rng,
    inside: Aabb,
    doors: &[Vec2],
    clear: &[Vec2],
    m: f64,
) -> Vec<Vec<Vec2>> {
    let [x0, y0, x1, y1] = inside;
    let mut placed: Vec<Aabb> = Vec::new();
    for _ in 0..rng.random_range(0..=4) {
        let long = rng.random_range(0.4..1.6);
        let short = rng.random_range(0.4..0.8);
        let (bw, bh) = if rng.random_bool(0.5) { (long, short) } else { (short, long) };
        let (fx0, fx1) = (x0 + 0.05, x1 - 0.05 - bw);
        let (fy0, fy1) = (y0 + 0.05, y1 - 0.05 - bh);
        if fx1 <= fx0 || fy1 <= fy0 {
            continue;
        }
        for _ in 0..30 {
            let (bx, by) = (rng.random_range(fx0..fx1), rng.random_range(fy0..fy1));
            let bb = [bx, by, bx + bw, by + bh];
            let ok = doors.iter().all(|&d| box_distance(bb, d) >= DOOR_CLEAR)
                && clear.iter().all(|&p| box_distance(bb, p) >= m)
                && placed.iter().all(|&o| box_gap(o, bb) >= BOX_GAP);
            if ok {
                placed.push(bb);
                break;
            }
        }
    }
    placed.into_iter().map(|b| rect(b[0], b[1], b[2], b[3])).collect()
}

/// Room widths of both sides, the shorter side's scaled to the longer's
/// length.
fn room_widths(rng: &mut ChaCha8Rng) -> ([Vec<f64>; 2], f64) {
    let mut sides = [0, 1].map(|_| {
        let k = rng.random_range(2..=4usize);
        (0..k).map(|_| rng.random_range(2.5..4.0)).collect::<Vec<f64>>()
    });
    let sum = |v: &Vec<f64>| v.iter().sum::<f64>();
    let length = sum(&sides[0]).max(sum(&sides[1]));
    for side in &mut sides {
        let f = length / sum(side);
        side.iter_mut().for_each(|w| *w *= f);
    }
    (sides, length)
}

/// One draw (already turned by a random symmetry) and its plan, or `None`
/// if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let robot = RobotParams::default();
    let r = robot_radius(&robot);
    let hall = rng.random_range(1.2..2.0);
    let t = rng.random_range(0.1..0.2);
    let h = 0.5 * t;
    let (widths, length) = room_widths(rng);
    // Side 0 below the hallway (y < 0), side 1 above it (y > hall).
    let depths = [rng.random_range(2.5..4.0), rng.random_range(2.5..4.0)];
    let (y_lo, y_hi) = (-depths[0], hall + depths[1]);
    let mut obstacles = Vec::new();
    let mut rooms = Vec::new();
    for (side, ws) in widths.iter().enumerate() {
        let wall_y = if side == 0 { 0.0 } else { hall };
        let (in_y0, in_y1) = if side == 0 { (y_lo + h, -h) } else { (hall + h, y_hi - h) };
        let mut doors = Vec::new();
        let mut x = 0.0;
        for (k, &w) in ws.iter().enumerate() {
            let (xa, xb) = (x, x + w);
            let gap = rng.random_range(0.8..1.2);
            let lo = xa + h + JAMB + 0.5 * gap;
            let hi = xb - h - JAMB - 0.5 * gap;
            let c = rng.random_range(lo..hi);
            doors.push((c, gap));
            rooms.push(Room { inside: [xa + h, in_y0, xb - h, in_y1], door: [c, wall_y] });
            if k + 1 < ws.len() {
                // Partition between this room and the next.
                let (p0, p1) = if side == 0 { (y_lo, 0.0) } else { (hall, y_hi) };
                obstacles.push(rect(xb - h, p0, xb + h, p1));
            }
            x = xb;
        }
        obstacles.extend(wall_with_doors(wall_y, length, t, &doors));
    }
    // Outer walls: the two long ones and the two ends.
    obstacles.push(rect(-h, y_lo - h, length + h, y_lo + h));
    obstacles.push(rect(-h, y_hi - h, length + h, y_hi + h));
    obstacles.push(rect(-h, y_lo - h, h, y_hi + h));
    obstacles.push(rect(length - h, y_lo - h, length + h, y_hi + h));
    // Start and target rooms, and a point in each.
    let n = rooms.len();
    let a = rng.random_range(0..n);
    let b = (a + rng.random_range(1..n)) % n;
    let m = r + START_MARGIN;
    let point_in = |rng: &mut ChaCha8Rng, room: &Room| {
        let [x0, y0, x1, y1] = room.inside;
        [rng.random_range(x0 + m..x1 - m), rng.random_range(y0 + m..y1 - m)]
    };
    let start = point_in(rng, &rooms[a]);
    let target = point_in(rng, &rooms[b]);
    // Furniture.
    for room in &rooms {
        obstacles.extend(furnish(rng, room.inside, &[room.door], &[start, target], m));
    }
    let mut d = Draft { obstacles, bounds: None, start, target, moving: vec![] };
    d.finish(rng);
    let plan = d.solve(&robot, START_MARGIN)?;
    Some((d, plan))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn box_distances_by_hand() {
        let b = [0.0, 0.0, 2.0, 1.0];
        assert_eq!(box_distance(b, [1.0, 0.5]), 0.0);
        assert!((box_distance(b, [5.0, 5.0]) - 5.0).abs() < 1e-12); // (3, 4) off the corner
        assert_eq!(box_distance(b, [1.0, -0.5]), 0.5);
        assert_eq!(box_gap(b, [2.5, 0.0, 3.0, 1.0]), 0.5);
        assert_eq!(box_gap(b, [1.0, 0.5, 3.0, 2.0]), 0.0);
    }

    #[test]
    fn doors_are_gaps_of_their_width() {
        // A 6 m wall at y = 0, 0.2 thick, doors of 1 m at x = 1.5 and 4:
        // three slabs, the gaps exactly [1, 2] and [3.5, 4.5].
        let w = wall_with_doors(0.0, 6.0, 0.2, &[(1.5, 1.0), (4.0, 1.0)]);
        assert_eq!(
            w,
            vec![rect(-0.1, -0.1, 1.0, 0.1), rect(2.0, -0.1, 3.5, 0.1), rect(4.5, -0.1, 6.1, 0.1)]
        );
    }
}

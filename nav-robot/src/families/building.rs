//! `building` (**held out**, [`super::registry`]): a grid of rooms opening
//! into each other through doors, furnished, with people walking in some
//! of them; the start in one room, the target in another.
//!
//! Where `office` hangs every room off one hallway, here the rooms are the
//! circulation (an enfilade, or a flat's rooms): the way from one room to
//! another goes through others, and where the doors form loops there are
//! several ways of different length. The room graph's doors are a uniform
//! random spanning tree plus extra doors, the construction of braided
//! mazes (W. D. Pullen, *Maze Classification*, "braid"), on rooms of
//! office size (HouseExpo's rooms, T. Li et al., IROS 2020). Door gaps
//! start at 0.8 m, the accessible-door minimum (2010 ADA Standards,
//! §404.2.3). Nothing here was designed from a failure of this crate's
//! navigators.
//!
//! Parameters (all uniform unless stated):
//! - `R ∈ {2, 3}` rows by `C ∈ {2, 3, 4}` columns of rooms; column widths
//!   and row depths (wall line to wall line) `[2.5, 4]` m each;
//! - walls `t ∈ [0.1, 0.2]` m thick, centred on their lines; the outer
//!   walls close the building, so no `bounds`;
//! - doors: each wall between two neighbouring rooms holds one door if it
//!   is on the spanning tree (Kruskal's on the walls in a uniformly
//!   shuffled order), else with probability [`EXTRA_DOOR`]; a door is a gap
//!   of clear width `[0.8, 1.2]` m whose centre leaves at least
//!   [`JAMB`] of wall to each crossing wall's face;
//! - start and target: two distinct rooms (uniformly among ordered pairs),
//!   each a uniform point of its room at least the robot's disc plus
//!   [`START_MARGIN`] from its walls;
//! - furniture: as in `office` (its `furnish`), kept
//!   [`DOOR_CLEAR`](super::office::DOOR_CLEAR) from each of the room's
//!   doors;
//! - people: `0–2` movers, each in a uniform room: a random convex polygon
//!   of circumradius `[0.15, 0.25]` m walking back and forth (ping-pong)
//!   between two uniform points of the room at `[0.1, 0.4]` m/s, phase
//!   uniform in its period; the two points are drawn again (up to
//!   [`PERSON_TRIES`] times, then the person is left out) until its path
//!   leaves its disc plus 0.05 m clear of every wall and box and its sweep
//!   stays [`SWEEP_MARGIN`] beyond the
//!   robot's disc from the start. Solvability is that of the
//!   static part, as in `dynamic`.
//!
//! Then, as every procedural family: one of the eight symmetries, the
//! millimetre rounding, the planner's check, the start heading and the
//! time limit of [`super::draft`].

use super::draft::{Draft, START_MARGIN, mm};
use super::dynamic::SWEEP_MARGIN;
use super::office::{Aabb, JAMB, furnish};
use super::shapes::{circumradius, random_convex, rect};
use super::{Family, FamilyEntry, Generator};
use crate::geometry::{Vec2, point_segment_distance};
use crate::planner::{Plan, robot_radius};
use crate::robot::RobotParams;
use crate::scenario::MovingSpec;
use crate::world::PathMode;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The `building` family's registry entry (held out).
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "building",
    tag: 8,
    summary: "A grid of rooms opening into each other (doors 0.8–1.2 m, loops), furniture, 0–2 people walking",
    held_out: true,
    generator: Generator::Draw(draw),
});

/// Probability of a door in a wall between two rooms off the spanning
/// tree (the braiding: loops in the room graph).
pub const EXTRA_DOOR: f64 = 0.3;

/// Tries at a person's two ends before the person is left out.
pub const PERSON_TRIES: usize = 20;

/// Union–find root of `i`, halving the path.
fn root(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// The walls between neighbouring rooms of an `rows × cols` grid (room
/// `(i, j)` numbered `i · cols + j`) as pairs of rooms, and which of them
/// hold a door: a uniform shuffle, Kruskal's spanning tree, and each other
/// wall with probability [`EXTRA_DOOR`]. Every room is reachable.
fn doors(rng: &mut ChaCha8Rng, rows: usize, cols: usize) -> Vec<((usize, usize), bool)> {
    let mut walls = Vec::new();
    for i in 0..rows {
        for j in 0..cols {
            let a = i * cols + j;
            if j + 1 < cols {
                walls.push((a, a + 1));
            }
            if i + 1 < rows {
                walls.push((a, a + cols));
            }
        }
    }
    // Fisher–Yates.
    for k in (1..walls.len()).rev() {
        let m = rng.random_range(0..=k);
        walls.swap(k, m);
    }
    let mut parent: Vec<usize> = (0..rows * cols).collect();
    let mut out = Vec::with_capacity(walls.len());
    for (a, b) in walls {
        let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
        let tree = ra != rb;
        if tree {
            parent[ra] = rb;
        }
        let extra = rng.random_bool(EXTRA_DOOR);
        out.push(((a, b), tree || extra));
    }
    out
}

/// One draw (already turned by a random symmetry) and its plan, or `None`
/// if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let robot = RobotParams::default();
    let r = robot_radius(&robot);
    let rows = rng.random_range(2..=3usize);
    let cols = rng.random_range(2..=4usize);
    let t = rng.random_range(0.1..0.2);
    let h = 0.5 * t;
    // Wall lines: xs[0] = 0 … xs[cols], ys[0] = 0 … ys[rows].
    let lines = |rng: &mut ChaCha8Rng, n: usize| {
        let mut v = vec![0.0];
        for _ in 0..n {
            let last = v[v.len() - 1];
            v.push(last + rng.random_range(2.5..4.0));
        }
        v
    };
    let xs = lines(rng, cols);
    let ys = lines(rng, rows);
    let (w, d) = (xs[cols], ys[rows]);
    let inside = |k: usize| -> Aabb {
        [xs[k % cols] + h, ys[k / cols] + h, xs[k % cols + 1] - h, ys[k / cols + 1] - h]
    };
    let mut obstacles = vec![
        rect(-h, -h, w + h, h),
        rect(-h, d - h, w + h, d + h),
        rect(-h, -h, h, d + h),
        rect(w - h, -h, w + h, d + h),
    ];
    let mut room_doors: Vec<Vec<Vec2>> = vec![Vec::new(); rows * cols];
    for ((a, b), open) in doors(rng, rows, cols) {
        let gap = rng.random_range(0.8..1.2);
        let u = rng.random_range(0.0..1.0);
        // The wall between rooms a and b: vertical at x = xs[j + 1] when b
        // is a's right neighbour, horizontal at y = ys[i + 1] when above.
        let (i, j) = (a / cols, a % cols);
        let vertical = b == a + 1;
        let (s0, s1) = if vertical { (ys[i], ys[i + 1]) } else { (xs[j], xs[j + 1]) };
        let at = if vertical { xs[j + 1] } else { ys[i + 1] };
        let piece = |p: f64, q: f64| {
            if vertical { rect(at - h, p, at + h, q) } else { rect(p, at - h, q, at + h) }
        };
        if !open {
            obstacles.push(piece(s0 - h, s1 + h));
            continue;
        }
        let lo = s0 + h + JAMB + 0.5 * gap;
        let hi = s1 - h - JAMB - 0.5 * gap;
        let c = lo + u * (hi - lo);
        obstacles.push(piece(s0 - h, c - 0.5 * gap));
        obstacles.push(piece(c + 0.5 * gap, s1 + h));
        let centre = if vertical { [at, c] } else { [c, at] };
        room_doors[a].push(centre);
        room_doors[b].push(centre);
    }
    let n = rows * cols;
    let a = rng.random_range(0..n);
    let b = (a + rng.random_range(1..n)) % n;
    let m = r + START_MARGIN;
    let point_in = |rng: &mut ChaCha8Rng, k: usize, m: f64| {
        let [x0, y0, x1, y1] = inside(k);
        [rng.random_range(x0 + m..x1 - m), rng.random_range(y0 + m..y1 - m)]
    };
    let start = point_in(rng, a, m);
    let target = point_in(rng, b, m);
    for (k, doors) in room_doors.iter().enumerate() {
        obstacles.extend(furnish(rng, inside(k), doors, &[start, target], m));
    }
    let mut draft = Draft { obstacles, bounds: None, start, target, moving: vec![] };
    for p in 0..rng.random_range(0..=2) {
        let size = rng.random_range(0.15..0.25);
        let shape: Vec<Vec2> =
            random_convex(rng, size).into_iter().map(|q| [mm(q[0]), mm(q[1])]).collect();
        let rad = circumradius(&shape);
        let room = rng.random_range(0..n);
        let speed = mm(rng.random_range(0.1..0.4));
        let phase_u = rng.random_range(0.0..1.0);
        let free = draft.free_space(rad + 0.05);
        let mut found = None;
        for _ in 0..PERSON_TRIES {
            let ends = [point_in(rng, room, rad + 0.05), point_in(rng, room, rad + 0.05)];
            let ends = ends.map(|q| [mm(q[0]), mm(q[1])]);
            let fits = free.segment_free(ends[0], ends[1])
                && point_segment_distance(start, ends[0], ends[1]) >= r + rad + SWEEP_MARGIN;
            let length = (ends[1][0] - ends[0][0]).hypot(ends[1][1] - ends[0][1]);
            if fits && length > 0.0 {
                found = Some((ends, length));
                break;
            }
        }
        if let Some((ends, length)) = found {
            let period = 2.0 * length / speed;
            draft.moving.push(MovingSpec {
                name: Some(format!("person {}", p + 1)),
                vertices: shape,
                waypoints: ends.to_vec(),
                speed,
                mode: PathMode::PingPong,
                phase: (phase_u * period * 100.0).round() / 100.0,
            });
        }
    }
    draft.finish(rng);
    let plan = draft.solve(&robot, START_MARGIN)?;
    Some((draft, plan))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn the_doors_connect_every_room_and_the_tree_has_one_fewer_than_the_rooms() {
        for seed in 0..200 {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let (rows, cols) = (2 + (seed % 2) as usize, 2 + (seed % 3) as usize);
            let ds = doors(&mut rng, rows, cols);
            // Walls of a rows × cols grid: rows (cols − 1) + cols (rows − 1).
            assert_eq!(ds.len(), rows * (cols - 1) + cols * (rows - 1));
            let mut parent: Vec<usize> = (0..rows * cols).collect();
            let mut joined = 0;
            for &((a, b), open) in &ds {
                let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                if open && ra != rb {
                    parent[ra] = rb;
                    joined += 1;
                }
            }
            assert_eq!(joined, rows * cols - 1, "seed {seed}: not every room reached");
        }
    }
}

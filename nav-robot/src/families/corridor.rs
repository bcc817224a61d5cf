//! `corridor`: corridors on a grid, with bends, doorways and dead-end side
//! branches.
//!
//! Parameters (all uniform unless stated):
//! - clear width `w ∈ [0.9, 2]` m; walls [`WALL`] = 0.1 m thick on the
//!   lines of a grid of pitch `s = w + 0.1` m, `nx = round(U(9, 14)/s)`
//!   clamped to 4–12 columns, `ny = round(U(6, 10)/s)` clamped to 3–8 rows;
//! - the main corridor runs from the centre of a cell in column 0 (the
//!   start) to a cell in the last column (the target): straight runs of
//!   1–3 cells along x, each followed (always, except possibly after the
//!   last) by a run along y to a uniformly drawn row (a bend pair unless it
//!   is the same row); it never revisits a cell;
//! - 1–3 dead-end branches of 1–3 cells off a random cell of the main
//!   corridor, in a random direction, that never touch another corridor
//!   cell (so they are true dead ends);
//! - 0–3 doorways across straight cells of the main corridor: a jamb
//!   [`JAMB`] = 0.15 m thick across the corridor on each side of a gap of
//!   width `[0.8, min(1.2, w − 0.1)]` m at a random position (none when
//!   `w < 0.95` m);
//! - walls are merged into maximal straight slabs (one rectangle each);
//!   no outer bounds (the walls enclose the corridors);
//! - the start and target are at cell centres, clear of the walls by the
//!   disc plus [`END_MARGIN`].

use super::draft::Draft;
use super::shapes::rect;
use super::{Family, FamilyEntry, Generator};
use crate::geometry::Vec2;
use crate::planner::Plan;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The `corridor` family's registry entry.
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "corridor",
    tag: 3,
    summary: "Corridors with bends, doorways and dead-end branches",
    held_out: false,
    generator: Generator::Draw(draw),
});

/// Wall thickness, metres.
pub const WALL: f64 = 0.1;

/// Doorway jamb thickness along the corridor, metres.
pub const JAMB: f64 = 0.15;

/// Clearance of the start and the target beyond the robot's disc, metres.
pub const END_MARGIN: f64 = 0.05;

type Cell = (usize, usize);

struct Grid {
    nx: usize,
    ny: usize,
    free: Vec<bool>,
}

impl Grid {
    fn is_free(&self, i: isize, j: isize) -> bool {
        i >= 0
            && j >= 0
            && (i as usize) < self.nx
            && (j as usize) < self.ny
            && self.free[i as usize * self.ny + j as usize]
    }

    fn set(&mut self, (i, j): Cell) {
        self.free[i * self.ny + j] = true;
    }
}

const DIRS: [(isize, isize); 4] = [(1, 0), (-1, 0), (0, 1), (0, -1)];

/// The main corridor's cells, in order.
fn main_path(rng: &mut ChaCha8Rng, nx: usize, ny: usize) -> Vec<Cell> {
    let mut j = rng.random_range(0..ny);
    let mut i = 0;
    let mut path = vec![(i, j)];
    while i < nx - 1 {
        let run = rng.random_range(1..=3usize).min(nx - 1 - i);
        for _ in 0..run {
            i += 1;
            path.push((i, j));
        }
        if i < nx - 1 || rng.random_bool(0.5) {
            let j2 = rng.random_range(0..ny);
            while j != j2 {
                j = if j2 > j { j + 1 } else { j - 1 };
                path.push((i, j));
            }
        }
    }
    path
}

/// Wall slabs between free and non-free cells, merged along each grid line.
fn walls(g: &Grid, s: f64) -> Vec<Vec<Vec2>> {
    let h = 0.5 * WALL;
    let mut out = Vec::new();
    // Horizontal walls on the line y = j·s, cells (i, j−1) and (i, j).
    for j in 0..=g.ny as isize {
        let mut run: Option<usize> = None;
        for i in 0..=g.nx {
            let wall = i < g.nx && g.is_free(i as isize, j - 1) != g.is_free(i as isize, j);
            match (wall, run) {
                (true, None) => run = Some(i),
                (false, Some(i0)) => {
                    let y = j as f64 * s;
                    out.push(rect(i0 as f64 * s - h, y - h, i as f64 * s + h, y + h));
                    run = None;
                }
                _ => {}
            }
        }
    }
    // Vertical walls on the line x = i·s, cells (i−1, j) and (i, j).
    for i in 0..=g.nx as isize {
        let mut run: Option<usize> = None;
        for j in 0..=g.ny {
            let wall = j < g.ny && g.is_free(i - 1, j as isize) != g.is_free(i, j as isize);
            match (wall, run) {
                (true, None) => run = Some(j),
                (false, Some(j0)) => {
                    let x = i as f64 * s;
                    out.push(rect(x - h, j0 as f64 * s - h, x + h, j as f64 * s + h));
                    run = None;
                }
                _ => {}
            }
        }
    }
    out
}

/// One draw (already turned by a random symmetry) and its plan, or `None`
/// if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let w = rng.random_range(0.9..2.0);
    let s = w + WALL;
    let nx = ((rng.random_range(9.0..14.0) / s).round() as usize).clamp(4, 12);
    let ny = ((rng.random_range(6.0..10.0) / s).round() as usize).clamp(3, 8);
    let path = main_path(rng, nx, ny);
    let mut g = Grid { nx, ny, free: vec![false; nx * ny] };
    for &c in &path {
        g.set(c);
    }
    // Dead-end branches.
    for _ in 0..rng.random_range(1..=3) {
        let (mut i, mut j) = path[rng.random_range(1..path.len() - 1)];
        let (di, dj) = DIRS[rng.random_range(0..4)];
        for _ in 0..rng.random_range(1..=3) {
            let (ni, nj) = (i as isize + di, j as isize + dj);
            if ni < 0 || nj < 0 || ni as usize >= nx || nj as usize >= ny || g.is_free(ni, nj) {
                break;
            }
            // The new cell may touch only the cell it grows from.
            let touches = DIRS
                .iter()
                .filter(|&&(a, b)| (ni + a, nj + b) != (i as isize, j as isize))
                .any(|&(a, b)| g.is_free(ni + a, nj + b));
            if touches {
                break;
            }
            (i, j) = (ni as usize, nj as usize);
            g.set((i, j));
        }
    }
    let mut obstacles = walls(&g, s);
    // Doorways across straight cells of the main corridor.
    if w >= 0.95 {
        for _ in 0..rng.random_range(0..=3) {
            let (i, j) = path[rng.random_range(1..path.len() - 1)];
            let (ii, jj) = (i as isize, j as isize);
            let along_x = g.is_free(ii - 1, jj)
                && g.is_free(ii + 1, jj)
                && !g.is_free(ii, jj - 1)
                && !g.is_free(ii, jj + 1);
            let along_y = g.is_free(ii, jj - 1)
                && g.is_free(ii, jj + 1)
                && !g.is_free(ii - 1, jj)
                && !g.is_free(ii + 1, jj);
            if !(along_x || along_y) {
                continue;
            }
            let door = rng.random_range(0.8..(w - 0.1).min(1.2));
            // Gap centre across the corridor, measured from the cell's low side.
            let lo = 0.5 * WALL + 0.5 * door;
            let c = rng.random_range(lo..s - lo);
            let (x0, y0) = (i as f64 * s, j as f64 * s);
            let mid = 0.5 * s;
            let jambs = [(0.0, c - 0.5 * door), (c + 0.5 * door, s)];
            for (a, b) in jambs {
                if b - a < 0.5 * WALL + 0.05 {
                    continue; // the gap reaches the wall: no jamb on this side
                }
                obstacles.push(if along_x {
                    rect(x0 + mid - 0.5 * JAMB, y0 + a, x0 + mid + 0.5 * JAMB, y0 + b)
                } else {
                    rect(x0 + a, y0 + mid - 0.5 * JAMB, x0 + b, y0 + mid + 0.5 * JAMB)
                });
            }
        }
    }
    Draft::on_grid(obstacles, s, path[0], path[path.len() - 1], END_MARGIN, rng)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn walls_of_one_straight_corridor() {
        // Three free cells in a row (nx = 3, ny = 1): two long walls (top and
        // bottom, each 3 cells) and two end caps.
        let g = Grid { nx: 3, ny: 1, free: vec![true; 3] };
        let w = walls(&g, 1.0);
        assert_eq!(w.len(), 4);
        // The bottom wall spans x from −0.05 to 3.05 at y = 0 ± 0.05.
        assert!(w.contains(&rect(-0.05, -0.05, 3.05, 0.05)));
        assert!(w.contains(&rect(2.95, -0.05, 3.05, 1.05)));
    }
}

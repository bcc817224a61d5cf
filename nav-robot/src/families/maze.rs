//! `maze` (**held out**, [`super::registry`]): a grid maze carved from a
//! uniformly random spanning tree of the cells, lightly braided.
//!
//! The maze is the classic "perfect maze" (every cell reachable by exactly
//! one path) of the maze-generation literature (J. Buck, *Mazes for
//! Programmers*, 2015): the open walls are the edges of a spanning tree of
//! the grid graph, drawn **uniformly** among all spanning trees by Wilson's
//! algorithm (loop-erased random walks; D. B. Wilson, *Generating random
//! spanning trees more quickly than the cover time*, STOC 1996), so no
//! generator bias (the recursive backtracker's long corridors, Kruskal's
//! short dead ends) is built in. Then each remaining inner wall is removed
//! with a small probability (a *braid*: a few loops, Buck ch. 9). Mazes are
//! one of the generators on which navigation policies trained on open
//! layouts are known to fail (Jestel et al., *Beyond Specialization: Robust
//! Reinforcement Learning Navigation via Procedural Map Generators*, 2026);
//! they were not designed from any failure of this crate's navigators.
//!
//! Parameters (all uniform unless stated):
//! - `nx ∈ {4, …, 9}` columns × `ny ∈ {3, …, 7}` rows of square cells;
//! - clear cell width (wall face to wall face) `w ∈ [1.0, 1.8]` m, wall
//!   thickness `t ∈ [0.1, 0.2]` m, walls centred on the lines of a grid of
//!   pitch `s = w + t`;
//! - the spanning tree by Wilson's algorithm: cells in row-major order, the
//!   first one the root, each walk starting at the next cell not yet in the
//!   tree and stepping to a uniformly drawn neighbour;
//! - braid: every inner wall left standing is removed with probability
//!   [`BRAID`] = 0.05, independently;
//! - the start and the target at the centres of two cells farthest apart
//!   through the braided maze (its diameter in steps, by breadth-first
//!   search from every cell; ties to the first pair in row-major order),
//!   which one is the start by a fair coin;
//! - the outer wall is closed; walls are merged into maximal straight
//!   slabs (one rectangle each, `t` beyond each end so that corners close);
//!   no `bounds` (the walls enclose the maze);
//! - the start and the target are clear of the walls by the disc plus
//!   [`super::corridor::END_MARGIN`] (true for any `w ≥ 1` m).
//!
//! Then, as every procedural family: one of the eight symmetries, the
//! millimetre rounding, the planner's check, the start heading and the
//! time limit of [`super::draft`].

use super::corridor::END_MARGIN;
use super::draft::Draft;
use super::shapes::rect;
use super::{Family, FamilyEntry, Generator};
use crate::geometry::Vec2;
use crate::planner::Plan;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::collections::VecDeque;

/// The `maze` family's registry entry (held out).
pub const FAMILY: Family = Family::new(&FamilyEntry {
    name: "maze",
    tag: 6,
    summary: "Grid mazes (4–9 × 3–7 cells) from a uniform random spanning tree, lightly braided",
    held_out: true,
    generator: Generator::Draw(draw),
});

/// Probability that an inner wall left by the spanning tree is removed.
pub const BRAID: f64 = 0.05;

/// A maze's walls: `east[i][j]` is the wall between cell `(i, j)` and
/// `(i + 1, j)`, `north[i][j]` the one between `(i, j)` and `(i, j + 1)`
/// (inner walls only; the outer wall is always closed).
#[derive(Debug, Clone, PartialEq)]
pub struct Walls {
    /// Columns.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// `nx − 1` × `ny` walls between columns.
    pub east: Vec<Vec<bool>>,
    /// `nx` × `ny − 1` walls between rows.
    pub north: Vec<Vec<bool>>,
}

type Cell = (usize, usize);

impl Walls {
    fn closed(nx: usize, ny: usize) -> Walls {
        Walls {
            nx,
            ny,
            east: vec![vec![true; ny]; nx.saturating_sub(1)],
            north: vec![vec![true; ny.saturating_sub(1)]; nx],
        }
    }

    /// The grid neighbours of `c` (E, W, N, S order).
    fn neighbours(&self, (i, j): Cell) -> Vec<Cell> {
        let mut v = Vec::with_capacity(4);
        if i + 1 < self.nx {
            v.push((i + 1, j));
        }
        if i > 0 {
            v.push((i - 1, j));
        }
        if j + 1 < self.ny {
            v.push((i, j + 1));
        }
        if j > 0 {
            v.push((i, j - 1));
        }
        v
    }

    /// The wall between neighbours `a` and `b`.
    fn wall(&mut self, a: Cell, b: Cell) -> &mut bool {
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        if lo.0 != hi.0 { &mut self.east[lo.0][lo.1] } else { &mut self.north[lo.0][lo.1] }
    }

    /// Whether the wall between neighbours `a` and `b` stands.
    fn is_closed(&self, a: Cell, b: Cell) -> bool {
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        if lo.0 != hi.0 { self.east[lo.0][lo.1] } else { self.north[lo.0][lo.1] }
    }

    /// The neighbours of `c` reachable through an open wall.
    pub fn open_neighbours(&self, c: Cell) -> Vec<Cell> {
        self.neighbours(c).into_iter().filter(|&n| !self.is_closed(c, n)).collect()
    }

    /// Breadth-first distances (in cells) from `from`; `usize::MAX` if
    /// unreachable. Indexed `i * ny + j`.
    pub fn distances(&self, from: Cell) -> Vec<usize> {
        let mut d = vec![usize::MAX; self.nx * self.ny];
        let mut q = VecDeque::from([from]);
        d[from.0 * self.ny + from.1] = 0;
        while let Some(c) = q.pop_front() {
            let dc = d[c.0 * self.ny + c.1];
            for n in self.open_neighbours(c) {
                let k = n.0 * self.ny + n.1;
                if d[k] == usize::MAX {
                    d[k] = dc + 1;
                    q.push_back(n);
                }
            }
        }
        d
    }

    /// Two cells farthest apart through the open walls (breadth-first
    /// search from every cell; the first such pair in row-major order of
    /// the first cell, then of the second) and their distance in steps.
    pub fn diameter(&self) -> (Cell, Cell, usize) {
        let cells: Vec<Cell> =
            (0..self.ny).flat_map(|j| (0..self.nx).map(move |i| (i, j))).collect();
        let mut best = ((0, 0), (0, 0), 0);
        for &a in &cells {
            let d = self.distances(a);
            for &b in &cells {
                let k = d[b.0 * self.ny + b.1];
                if k != usize::MAX && k > best.2 {
                    best = (a, b, k);
                }
            }
        }
        best
    }
}

/// A uniformly random spanning tree of the `nx × ny` grid by Wilson's
/// algorithm, as the walls it leaves standing.
pub fn wilson(rng: &mut ChaCha8Rng, nx: usize, ny: usize) -> Walls {
    let mut walls = Walls::closed(nx, ny);
    let idx = |(i, j): Cell| i * ny + j;
    let mut in_tree = vec![false; nx * ny];
    in_tree[0] = true;
    // The walk's last exit from each cell (loop erasure by overwriting).
    let mut next: Vec<Cell> = vec![(0, 0); nx * ny];
    for j in 0..ny {
        for i in 0..nx {
            if in_tree[idx((i, j))] {
                continue;
            }
            let mut c = (i, j);
            while !in_tree[idx(c)] {
                let n = walls.neighbours(c);
                let step = n[rng.random_range(0..n.len())];
                next[idx(c)] = step;
                c = step;
            }
            let mut c = (i, j);
            while !in_tree[idx(c)] {
                in_tree[idx(c)] = true;
                let n = next[idx(c)];
                *walls.wall(c, n) = false;
                c = n;
            }
        }
    }
    walls
}

/// Wall slabs of `walls` on a grid of pitch `s`, thickness `t`: every grid
/// line's closed walls merged into maximal runs.
fn slabs(walls: &Walls, s: f64, t: f64) -> Vec<Vec<Vec2>> {
    let (nx, ny, h) = (walls.nx, walls.ny, 0.5 * t);
    let mut out = Vec::new();
    let mut emit = |run: &mut Option<usize>, k: usize, line: usize, along_x: bool| {
        if let Some(k0) = run.take() {
            let (a, b, c) = (k0 as f64 * s - h, k as f64 * s + h, line as f64 * s);
            out.push(if along_x { rect(a, c - h, b, c + h) } else { rect(c - h, a, c + h, b) });
        }
    };
    // Horizontal lines y = j·s: closed below cell (i, j) for j = 0 and j = ny.
    for j in 0..=ny {
        let mut run = None;
        for i in 0..=nx {
            let closed = i < nx && (j == 0 || j == ny || walls.north[i][j - 1]);
            if closed && run.is_none() {
                run = Some(i);
            } else if !closed {
                emit(&mut run, i, j, true);
            }
        }
    }
    // Vertical lines x = i·s.
    for i in 0..=nx {
        let mut run = None;
        for j in 0..=ny {
            let closed = j < ny && (i == 0 || i == nx || walls.east[i - 1][j]);
            if closed && run.is_none() {
                run = Some(j);
            } else if !closed {
                emit(&mut run, j, i, false);
            }
        }
    }
    out
}

/// One draw (already turned by a random symmetry) and its plan, or `None`
/// if it is not solvable.
pub fn draw(rng: &mut ChaCha8Rng) -> Option<(Draft, Plan)> {
    let nx = rng.random_range(4..=9usize);
    let ny = rng.random_range(3..=7usize);
    let w = rng.random_range(1.0..1.8);
    let t = rng.random_range(0.1..0.2);
    let s = w + t;
    let mut walls = wilson(rng, nx, ny);
    for col in walls.east.iter_mut().chain(walls.north.iter_mut()) {
        for wall in col.iter_mut() {
            // Draw for every inner wall, open or not, so the stream's use
            // does not depend on the tree.
            let braid = rng.random_bool(BRAID);
            *wall &= !braid;
        }
    }
    let (a, b, _) = walls.diameter();
    let (start, target) = if rng.random_bool(0.5) { (a, b) } else { (b, a) };
    Draft::on_grid(slabs(&walls, s, t), s, start, target, END_MARGIN, rng)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use std::collections::HashMap;

    fn open_count(w: &Walls) -> usize {
        w.east.iter().chain(&w.north).flatten().filter(|&&c| !c).count()
    }

    #[test]
    fn wilson_gives_a_spanning_tree() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for (nx, ny) in [(4, 3), (9, 7), (6, 5), (1, 4)] {
            let w = wilson(&mut rng, nx, ny);
            // A tree on n cells has n − 1 edges and reaches every cell.
            assert_eq!(open_count(&w), nx * ny - 1, "{nx} × {ny}");
            assert!(w.distances((0, 0)).iter().all(|&d| d != usize::MAX));
        }
    }

    /// Uniformity: the 2 × 2 grid has 4 cells, 4 edges (a cycle) and so
    /// exactly 4 spanning trees, each leaving one wall closed. Wilson's
    /// algorithm must draw each with probability ¼: 8000 draws, each count
    /// within 4.5 standard deviations (σ = √(8000·¼·¾) ≈ 38.7) of 2000.
    #[test]
    fn wilson_is_uniform_on_the_square() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut counts: HashMap<Vec<bool>, usize> = HashMap::new();
        for _ in 0..8000 {
            let w = wilson(&mut rng, 2, 2);
            let key: Vec<bool> = w.east.iter().chain(&w.north).flatten().copied().collect();
            *counts.entry(key).or_default() += 1;
        }
        assert_eq!(counts.len(), 4, "{counts:?}");
        for (k, &c) in &counts {
            assert_eq!(k.iter().filter(|&&x| x).count(), 1);
            assert!((c as f64 - 2000.0).abs() < 4.5 * 38.73, "{k:?}: {c}");
        }
    }

    #[test]
    fn diameter_of_a_hand_made_tree() {
        // 3 × 2 grid, open walls: (0,0)-(1,0), (1,0)-(2,0), (1,0)-(1,1),
        // (0,0)-(0,1), (2,0)-(2,1). Longest path: (0,1)-(0,0)-(1,0)-(2,0)-(2,1),
        // 4 steps.
        let mut w = Walls::closed(3, 2);
        for (a, b) in [((0, 0), (1, 0)), ((1, 0), (2, 0)), ((1, 0), (1, 1)), ((0, 0), (0, 1))] {
            *w.wall(a, b) = false;
        }
        *w.wall((2, 0), (2, 1)) = false;
        let (a, b, k) = w.diameter();
        let mut ends = [a, b];
        ends.sort();
        assert_eq!((ends, k), ([(0, 1), (2, 1)], 4));
        assert_eq!(w.distances(a)[b.0 * 2 + b.1], 4);
        // Opening (0,1)-(1,1) and (1,1)-(2,1) (the top row) makes loops:
        // the farthest pairs are 3 apart, the first from (0,0) being (2,1)
        // (via (1,0), (2,0) or via (0,1), (1,1)).
        *w.wall((0, 1), (1, 1)) = false;
        *w.wall((1, 1), (2, 1)) = false;
        assert_eq!(w.diameter(), ((0, 0), (2, 1), 3));
    }

    #[test]
    fn slabs_of_a_closed_two_cell_maze() {
        // 2 × 1 cells, the inner wall closed, pitch 1, thickness 0.2: two
        // horizontal slabs (bottom, top) and three vertical ones.
        let w = Walls::closed(2, 1);
        let s = slabs(&w, 1.0, 0.2);
        assert_eq!(s.len(), 5);
        assert!(s.contains(&rect(-0.1, -0.1, 2.1, 0.1)));
        assert!(s.contains(&rect(0.9, -0.1, 1.1, 1.1)));
        // Opened: the middle slab goes.
        let mut o = w.clone();
        *o.wall((0, 0), (1, 0)) = false;
        assert_eq!(slabs(&o, 1.0, 0.2).len(), 4);
    }
}

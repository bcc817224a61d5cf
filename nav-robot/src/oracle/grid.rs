//! A bitset occupancy grid for the feasibility oracle: one bit per square
//! cell, rows of `u64` words, and the three operations the reachable-set
//! sweep needs: intersection, dilation by a disc of whole cells, and the
//! marking of every cell whose centre lies within a distance of a polygon.

use crate::geometry::Vec2;

/// A rectangle of `nx × ny` square cells of side `cell` with its lower left
/// corner at `origin`; cell `(i, j)` has its centre at
/// `origin + ((i + ½)·cell, (j + ½)·cell)`. Bit `i` of row `j` is the cell.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BitGrid {
    nx: usize,
    ny: usize,
    words: usize,
    bits: Vec<u64>,
}

/// Where the cells are in the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Lower left corner of cell (0, 0), metres.
    pub origin: Vec2,
    /// Cell side, metres.
    pub cell: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
}

impl Frame {
    /// The centre of cell `(i, j)`.
    pub fn centre(&self, i: usize, j: usize) -> Vec2 {
        [
            self.origin[0] + (i as f64 + 0.5) * self.cell,
            self.origin[1] + (j as f64 + 0.5) * self.cell,
        ]
    }

    /// An empty grid of this frame's size.
    pub fn empty(&self) -> BitGrid {
        BitGrid::new(self.nx, self.ny)
    }

    /// The cells (as a grid) whose centres `c` satisfy `|c − p| < radius`
    /// (`strict`) or `≤ radius`.
    pub fn disc(&self, p: Vec2, radius: f64, strict: bool) -> BitGrid {
        let mut g = self.empty();
        for j in 0..self.ny {
            for i in 0..self.nx {
                let c = self.centre(i, j);
                let d = (c[0] - p[0]).hypot(c[1] - p[1]);
                if d < radius || (!strict && d == radius) {
                    g.set(i, j);
                }
            }
        }
        g
    }

    /// The cell whose centre is nearest to `p`, clamped into the grid.
    pub fn nearest(&self, p: Vec2) -> (usize, usize) {
        let f = |x: f64, o: f64, n: usize| {
            let k = ((x - o) / self.cell - 0.5).round();
            if k <= 0.0 { 0 } else { (k as usize).min(n - 1) }
        };
        (f(p[0], self.origin[0], self.nx), f(p[1], self.origin[1], self.ny))
    }

    /// Sets every cell of `grid` whose centre is within `radius` (closed)
    /// of the simple polygon `vertices` translated by `offset`: inside it,
    /// or at most `radius` from an edge. Exact per row: the set of points
    /// within `radius` of an edge (a capsule) meets a row's centre line in
    /// one interval, found in closed form, and the interior in the
    /// even–odd spans between the edges' crossings, so the polygon need not
    /// be convex.
    pub fn mark_near_polygon(
        &self,
        grid: &mut BitGrid,
        vertices: &[Vec2],
        offset: Vec2,
        radius: f64,
    ) {
        let n = vertices.len();
        if n < 3 {
            return;
        }
        let pts: Vec<Vec2> =
            vertices.iter().map(|v| [v[0] + offset[0], v[1] + offset[1]]).collect();
        let (mut ylo, mut yhi) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in &pts {
            ylo = ylo.min(p[1]);
            yhi = yhi.max(p[1]);
        }
        let Some((j0, j1)) = self.row_range(ylo - radius, yhi + radius) else {
            return;
        };
        let mut crossings: Vec<f64> = Vec::with_capacity(n);
        for j in j0..=j1 {
            let y = self.origin[1] + (j as f64 + 0.5) * self.cell;
            crossings.clear();
            for k in 0..n {
                let (a, b) = (pts[k], pts[(k + 1) % n]);
                if let Some((lo, hi)) = capsule_row(a, b, radius, y) {
                    self.fill_row(grid, j, lo, hi);
                }
                // Even–odd crossings of the centre line (half-open in y, as
                // in `Polygon::contains`).
                if (a[1] > y) != (b[1] > y) {
                    crossings.push(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
                }
            }
            crossings.sort_by(f64::total_cmp);
            for pair in crossings.chunks_exact(2) {
                self.fill_row(grid, j, pair[0], pair[1]);
            }
        }
    }

    /// Rows whose centre `y` lies in `[lo, hi]`.
    fn row_range(&self, lo: f64, hi: f64) -> Option<(usize, usize)> {
        index_range(lo, hi, self.origin[1], self.cell, self.ny)
    }

    /// Sets the cells of row `j` whose centre `x` lies in `[lo, hi]`.
    fn fill_row(&self, grid: &mut BitGrid, j: usize, lo: f64, hi: f64) {
        if let Some((i0, i1)) = index_range(lo, hi, self.origin[0], self.cell, self.nx) {
            grid.set_span(j, i0, i1);
        }
    }
}

/// Indices `k < n` with `o + (k + ½)·cell ∈ [lo, hi]`.
fn index_range(lo: f64, hi: f64, o: f64, cell: f64, n: usize) -> Option<(usize, usize)> {
    let a = ((lo - o) / cell - 0.5).ceil();
    let b = ((hi - o) / cell - 0.5).floor();
    if !(a <= b) || b < 0.0 || a > (n as f64 - 1.0) {
        return None;
    }
    let a = if a <= 0.0 { 0 } else { a as usize };
    let b = (b as usize).min(n - 1);
    (a <= b).then_some((a, b))
}

/// The interval of `x` with `dist((x, y), segment ab) ≤ r`, if any. The
/// capsule is convex, so its trace on the line is the hull of the traces
/// of its three parts: the two end discs and the band of points that
/// project inside the segment within `r` of it.
fn capsule_row(a: Vec2, b: Vec2, r: f64, y: f64) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for p in [a, b] {
        let dy = y - p[1];
        if dy.abs() <= r {
            let w = (r * r - dy * dy).max(0.0).sqrt();
            lo = lo.min(p[0] - w);
            hi = hi.max(p[0] + w);
        }
    }
    let e = [b[0] - a[0], b[1] - a[1]];
    let l2 = e[0] * e[0] + e[1] * e[1];
    if l2 > 0.0 {
        let l = l2.sqrt();
        // With x = a.x + u: projection s(u) = (u·e.x + dy·e.y)/l² ∈ [0, 1],
        // signed distance q(u) = (u·e.y − dy·e.x)/l ∈ [−r, r]; both linear in u.
        let dy = y - a[1];
        let band = |c0: f64, c1: f64, lo: f64, hi: f64| -> Option<(f64, f64)> {
            // c0 + c1·u ∈ [lo, hi]
            if c1.abs() < 1e-15 {
                return (lo <= c0 && c0 <= hi).then_some((f64::NEG_INFINITY, f64::INFINITY));
            }
            let (u0, u1) = ((lo - c0) / c1, (hi - c0) / c1);
            Some((u0.min(u1), u0.max(u1)))
        };
        let s = band(dy * e[1] / l2, e[0] / l2, 0.0, 1.0);
        let q = band(-dy * e[0] / l, e[1] / l, -r, r);
        if let (Some(s), Some(q)) = (s, q) {
            let (u0, u1) = (s.0.max(q.0), s.1.min(q.1));
            if u0 <= u1 && u0.is_finite() && u1.is_finite() {
                lo = lo.min(a[0] + u0);
                hi = hi.max(a[0] + u1);
            }
        }
    }
    (lo <= hi).then_some((lo, hi))
}

impl BitGrid {
    /// An empty grid of `nx × ny` cells.
    pub fn new(nx: usize, ny: usize) -> BitGrid {
        let words = nx.div_ceil(64).max(1);
        BitGrid { nx, ny, words, bits: vec![0; words * ny] }
    }

    /// Cells along x and y.
    pub fn size(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// Is cell `(i, j)` set?
    pub fn get(&self, i: usize, j: usize) -> bool {
        i < self.nx && j < self.ny && self.bits[j * self.words + i / 64] >> (i % 64) & 1 == 1
    }

    /// Sets cell `(i, j)` (ignored outside the grid).
    pub fn set(&mut self, i: usize, j: usize) {
        if i < self.nx && j < self.ny {
            self.bits[j * self.words + i / 64] |= 1 << (i % 64);
        }
    }

    /// Sets cells `i0..=i1` of row `j` (`i1 < nx`).
    fn set_span(&mut self, j: usize, i0: usize, i1: usize) {
        let row = &mut self.bits[j * self.words..(j + 1) * self.words];
        let (w0, w1) = (i0 / 64, i1 / 64);
        for (w, word) in row.iter_mut().enumerate().take(w1 + 1).skip(w0) {
            let lo = if w == w0 { i0 % 64 } else { 0 };
            let hi = if w == w1 { i1 % 64 } else { 63 };
            let mask = (u64::MAX >> (63 - hi)) & (u64::MAX << lo);
            *word |= mask;
        }
    }

    /// Clears every cell.
    pub fn clear(&mut self) {
        self.bits.fill(0);
    }

    /// Number of set cells.
    pub fn count(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// No cell set?
    pub fn is_empty(&self) -> bool {
        self.bits.iter().all(|&w| w == 0)
    }

    /// Do `self` and `other` share a set cell?
    pub fn intersects(&self, other: &BitGrid) -> bool {
        self.bits.iter().zip(&other.bits).any(|(a, b)| a & b != 0)
    }

    /// `self ← self ∧ other`.
    pub fn and_assign(&mut self, other: &BitGrid) {
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a &= b;
        }
    }

    /// `self ← self ∧ ¬other`.
    pub fn and_not_assign(&mut self, other: &BitGrid) {
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a &= !b;
        }
    }

    /// `self ← ¬self` (inside the grid).
    pub fn invert(&mut self) {
        for w in &mut self.bits {
            *w = !*w;
        }
        self.mask_tail();
    }

    fn mask_tail(&mut self) {
        let rem = self.nx % 64;
        if rem != 0 {
            let m = u64::MAX >> (64 - rem);
            for j in 0..self.ny {
                self.bits[j * self.words + self.words - 1] &= m;
            }
        }
    }

    /// Rows holding a set cell: `(first, last)`.
    fn row_span(&self) -> Option<(usize, usize)> {
        let nonzero =
            |j: &usize| self.bits[j * self.words..(j + 1) * self.words].iter().any(|&w| w != 0);
        let first = (0..self.ny).find(nonzero)?;
        let last = (0..self.ny).rev().find(nonzero)?;
        Some((first, last))
    }

    /// The dilation of `self` by the disc of radius `radius` cells: every
    /// cell `(i + dx, j + dy)` with `dx² + dy² ≤ radius²` for a set
    /// `(i, j)`. Row by row: the row dilated by `w` cells sideways (for
    /// each `w` up to `⌊radius⌋`, by repeated one-cell shifts), OR-ed into
    /// the rows `dy` away with `w = ⌊√(radius² − dy²)⌋`.
    pub fn dilate_disc(&self, radius: f64) -> BitGrid {
        let mut out = BitGrid::new(self.nx, self.ny);
        let Some((first, last)) = self.row_span() else {
            return out;
        };
        let r2 = radius * radius;
        let wmax = radius.max(0.0).floor() as usize;
        // half[dy] = the largest w with w² + dy² ≤ r².
        let half: Vec<usize> = (0..=wmax)
            .map(|dy| {
                let mut w = wmax;
                while w > 0 && (w * w + dy * dy) as f64 > r2 {
                    w -= 1;
                }
                w
            })
            .collect();
        let nw = self.words;
        let rows = last - first + 1;
        // sideways[w] holds rows first..=last dilated by w cells.
        let mut sideways: Vec<Vec<u64>> = Vec::with_capacity(wmax + 1);
        sideways.push(self.bits[first * nw..(last + 1) * nw].to_vec());
        for w in 1..=wmax {
            let prev = &sideways[w - 1];
            let mut next = prev.clone();
            for r in 0..rows {
                let row = &prev[r * nw..(r + 1) * nw];
                for k in 0..nw {
                    let left = (row[k] << 1) | if k > 0 { row[k - 1] >> 63 } else { 0 };
                    let right = (row[k] >> 1) | if k + 1 < nw { row[k + 1] << 63 } else { 0 };
                    next[r * nw + k] |= left | right;
                }
            }
            sideways.push(next);
        }
        for r in 0..rows {
            let j = first + r;
            for (dy, &w) in half.iter().enumerate() {
                let src = &sideways[w][r * nw..(r + 1) * nw];
                for target in [j.checked_sub(dy), (dy > 0).then_some(j + dy)] {
                    if let Some(t) = target.filter(|&t| t < self.ny) {
                        for (o, s) in out.bits[t * nw..(t + 1) * nw].iter_mut().zip(src) {
                            *o |= s;
                        }
                    }
                }
            }
        }
        out.mask_tail();
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::geometry::Polygon;
    use crate::planner::FreeSpace;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn dilation_is_the_disc_of_offsets() {
        // One cell at (70, 5) of a 130 × 12 grid (three words a row):
        // the dilation by 2.5 cells is every (dx, dy) with dx² + dy² ≤ 6.25,
        // i.e. 21 cells (5 + 5 + 5 + 3 + 3), counted by hand.
        let mut g = BitGrid::new(130, 12);
        g.set(70, 5);
        let d = g.dilate_disc(2.5);
        assert_eq!(d.count(), 21);
        for j in 0..12i64 {
            for i in 0..130i64 {
                let (dx, dy) = (i - 70, j - 5);
                assert_eq!(d.get(i as usize, j as usize), dx * dx + dy * dy <= 6, "({i}, {j})");
            }
        }
        // Across a word boundary and clipped at the edges.
        let mut g = BitGrid::new(130, 12);
        g.set(63, 0);
        g.set(129, 11);
        let d = g.dilate_disc(1.0);
        assert!(d.get(64, 0) && d.get(62, 0) && d.get(63, 1) && !d.get(64, 1));
        assert!(d.get(128, 11) && d.get(129, 10));
        assert_eq!(d.count(), 4 + 3);
    }

    #[test]
    fn polygon_marking_agrees_with_the_planners_clearance() {
        // Random simple polygons (star-shaped about their centre, so convex
        // or not) against FreeSpace::point_clearance, an independent test:
        // a cell is marked exactly when its centre is inside or within r.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let frame = Frame { origin: [-1.0, -1.0], cell: 0.05, nx: 40, ny: 40 };
        for _ in 0..40 {
            let n = rng.random_range(3..9);
            let c = [rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3)];
            let mut angles: Vec<f64> =
                (0..n).map(|_| rng.random_range(0.0..std::f64::consts::TAU)).collect();
            angles.sort_by(f64::total_cmp);
            let verts: Vec<Vec2> = angles
                .iter()
                .map(|a| {
                    let rad = rng.random_range(0.1..0.6);
                    [c[0] + rad * a.cos(), c[1] + rad * a.sin()]
                })
                .collect();
            let r = rng.random_range(0.05..0.4);
            let off = [rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2)];
            let mut g = frame.empty();
            frame.mark_near_polygon(&mut g, &verts, off, r);
            let moved: Vec<Vec2> = verts.iter().map(|v| [v[0] + off[0], v[1] + off[1]]).collect();
            let free = FreeSpace::new(vec![Polygon::new(moved).unwrap()], None, r);
            for j in 0..40 {
                for i in 0..40 {
                    let p = frame.centre(i, j);
                    let d = free.point_clearance(p);
                    // Leave out centres within 1e-9 of the boundary of the set.
                    if (d - r).abs() < 1e-9 {
                        continue;
                    }
                    assert_eq!(
                        g.get(i, j),
                        d < r,
                        "cell ({i}, {j}) at {p:?}: clearance {d}, r {r}"
                    );
                }
            }
        }
    }

    #[test]
    fn discs_and_nearest_cells() {
        let f = Frame { origin: [0.0, 0.0], cell: 0.1, nx: 10, ny: 10 };
        assert_eq!(f.centre(0, 0), [0.05, 0.05]);
        assert_eq!(f.nearest([0.31, 0.99]), (3, 9));
        assert_eq!(f.nearest([-5.0, 0.12]), (0, 1));
        // Centres within 0.1 of (0.5, 0.5): the four around it are 0.0707
        // away, the next ring (0.158) is out.
        assert_eq!(f.disc([0.5, 0.5], 0.1, true).count(), 4);
    }
}

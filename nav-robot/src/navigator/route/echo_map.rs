//! The navigator's memory of where echoes came from: a grid of evidence
//! scores in the world frame. An echo at range `r` along a sonar's axis adds
//! evidence to the cell it falls in; a reading that passes through a cell
//! well short of its echo removes some (that is how a mover's trace fades).
//! Walls seen head-on again and again keep high scores; a wall lost to
//! specular reflection at grazing incidence loses evidence slowly, one point
//! per pass-through.
//!
//! An echo's evidence goes only to the points of its arc that the free
//! space does not explain away ([`EchoMap::explained`]): a doorway's jamb
//! seen by an oblique sonar smears its arc across the gap, and a sonar
//! that looks through the gap in the same scan says that part of the arc
//! is empty.
//!
//! Each cell also counts the occupied cells within the inflation radius, so
//! that "is this cell too close to an echo for the robot's centre?" is one
//! lookup. Counts are updated when a cell changes state, never rebuilt.

use crate::geometry::Vec2;

/// Evidence added by one echo.
const HIT: u8 = 2;
/// Evidence at and above which a cell is occupied: two echoes, so that a
/// single reading smeared off a corner by the 30° cone does not close a gap.
const OCCUPIED: u8 = 4;
/// Cap on a cell's evidence.
const MAX_SCORE: u8 = 12;
/// Cells per side at most (16.8 M cells, about 200 MB of grids).
pub const MAX_CELLS: usize = 4096;

/// Which points of an echo's arc get its evidence. With `claim`, when
/// some points lie on occupied cells, those alone: the echo came from the
/// reflector already mapped, not from the rest of the cone (a jamb's echo
/// read obliquely does not smear into the door once the jamb is mapped).
/// Otherwise the points that the free space does not explain away
/// ([`EchoMap::explained`]), or all of them when it explains every one.
///
/// ```
/// use nav_robot::navigator::route::echo_map::arc_evidence;
/// let (t, f) = (true, false);
/// // The middle point explained away by a ray of this scan: the others.
/// assert_eq!(arc_evidence([f, f, t, f, f], [f; 5], true), [t, t, f, t, t]);
/// // Every point explained: all of them (the echo came from somewhere).
/// assert_eq!(arc_evidence([t; 5], [f; 5], true), [t; 5]);
/// // The first point on a mapped jamb: it alone, explained or not ...
/// assert_eq!(arc_evidence([t, f, f, f, f], [t, f, f, f, f], true), [t, f, f, f, f]);
/// // ... unless claiming is off.
/// assert_eq!(arc_evidence([t, f, f, f, f], [t, f, f, f, f], false), [f, t, t, t, t]);
/// ```
pub fn arc_evidence<const N: usize>(
    explained: [bool; N],
    occupied: [bool; N],
    claim: bool,
) -> [bool; N] {
    if claim && occupied.iter().any(|&o| o) {
        return occupied;
    }
    let all = explained.iter().all(|&e| e);
    explained.map(|e| all || !e)
}

/// A fixed grid over the region the episode can use.
#[derive(Debug, Clone)]
pub struct EchoMap {
    origin: Vec2,
    cell: f64,
    w: usize,
    h: usize,
    score: Vec<u8>,
    /// The scan that last crossed each cell with a ray short of its echo
    /// (0: none yet).
    crossed: Vec<u32>,
    /// Free-space evidence: rays that crossed the cell short of their echo.
    free: Vec<u8>,
    /// The current scan's number, from 1 ([`EchoMap::begin_scan`]).
    scan: u32,
    /// Occupied cells within `inflate` cells (Chebyshev disk clipped to a
    /// circle) of each cell.
    near: Vec<u16>,
    /// Offsets of the inflation disk.
    disk: Vec<(i32, i32)>,
    /// Occupied cells within the caution radius of each cell.
    near_soft: Vec<u16>,
    /// Offsets of the caution disk.
    soft_disk: Vec<(i32, i32)>,
    /// Occupied cells within the tight radius of each cell.
    near_tight: Vec<u16>,
    /// Offsets of the tight disk (empty unless [`EchoMap::with_tight`]).
    tight_disk: Vec<(i32, i32)>,
    /// Extra cost per metre through a cell within the tight radius.
    tight_cost: f64,
    /// The nearest range an echo that put evidence on each cell was read
    /// at, centimetres ([`NEVER`]: none since the cell last held none).
    nearest: Vec<u8>,
    /// Echoes read nearer than this (centimetres) make their cells firm.
    firm_cm: u8,
    /// Firm occupied cells within `inflate` cells of each cell.
    near_firm: Vec<u16>,
    /// Cells within `probe.1` metres of `probe.0` are blocked only by firm
    /// cells ([`EchoMap::with_probe`]).
    probe: (Vec2, f64),
}

/// [`EchoMap::nearest`] of a cell no echo has put evidence on.
const NEVER: u8 = u8::MAX;

/// The cell offsets within `radius_m` of a cell.
fn disk(radius_m: f64, cell: f64) -> Vec<(i32, i32)> {
    let k = (radius_m / cell).ceil() as i32;
    let r2 = (radius_m / cell).powi(2);
    let mut d = Vec::new();
    for dy in -k..=k {
        for dx in -k..=k {
            if f64::from(dx * dx + dy * dy) <= r2 {
                d.push((dx, dy));
            }
        }
    }
    d
}

impl EchoMap {
    /// A grid of `cell`-metre cells covering the box `lo..hi`, with an
    /// inflation radius of `inflate_m` metres (blocked) and a caution radius
    /// of `caution_m` (passable at a cost). A box wider than
    /// [`MAX_CELLS`] cells gets coarser cells, so that the grid still covers
    /// it (a target 1 km away is inside the map, at 0.25 m cells).
    pub fn new(lo: Vec2, hi: Vec2, cell: f64, inflate_m: f64, caution_m: f64) -> EchoMap {
        let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let cell = cell.max(extent / MAX_CELLS as f64);
        let w = (((hi[0] - lo[0]) / cell).ceil().max(1.0) as usize).min(MAX_CELLS);
        let h = (((hi[1] - lo[1]) / cell).ceil().max(1.0) as usize).min(MAX_CELLS);
        EchoMap {
            origin: lo,
            cell,
            w,
            h,
            score: vec![0; w * h],
            crossed: vec![0; w * h],
            scan: 0,
            free: vec![0; w * h],
            near: vec![0; w * h],
            disk: disk(inflate_m, cell),
            near_soft: vec![0; w * h],
            soft_disk: disk(caution_m, cell),
            near_tight: vec![0; w * h],
            tight_disk: Vec::new(),
            tight_cost: 0.0,
            nearest: vec![NEVER; w * h],
            firm_cm: NEVER,
            near_firm: vec![0; w * h],
            probe: ([0.0, 0.0], 0.0),
        }
    }

    /// This map over the box `lo..hi` grown outward to whole cells: the
    /// same cell size, evidence and settings, the new cells empty. `None`
    /// when the box already lies within this map, or when the grown map
    /// would be wider than [`MAX_CELLS`] cells (then the map stays as it
    /// is: growing never coarsens the cells).
    pub fn grown(&self, lo: Vec2, hi: Vec2) -> Option<EchoMap> {
        let cells = |d: f64| {
            let k = (d / self.cell).ceil();
            if k.is_finite() && k > 0.0 { k.min(MAX_CELLS as f64) as usize } else { 0 }
        };
        let left = cells(self.origin[0] - lo[0]);
        let down = cells(self.origin[1] - lo[1]);
        let right = cells(hi[0] - (self.origin[0] + self.w as f64 * self.cell));
        let up = cells(hi[1] - (self.origin[1] + self.h as f64 * self.cell));
        let (w, h) = (self.w + left + right, self.h + down + up);
        if left + right + down + up == 0 || w > MAX_CELLS || h > MAX_CELLS {
            return None;
        }
        let origin =
            [self.origin[0] - left as f64 * self.cell, self.origin[1] - down as f64 * self.cell];
        let mut m = EchoMap {
            origin,
            cell: self.cell,
            w,
            h,
            score: vec![0; w * h],
            crossed: vec![0; w * h],
            free: vec![0; w * h],
            scan: self.scan,
            near: vec![0; w * h],
            disk: self.disk.clone(),
            near_soft: vec![0; w * h],
            soft_disk: self.soft_disk.clone(),
            near_tight: vec![0; w * h],
            tight_disk: self.tight_disk.clone(),
            tight_cost: self.tight_cost,
            nearest: vec![NEVER; w * h],
            firm_cm: self.firm_cm,
            near_firm: vec![0; w * h],
            probe: self.probe,
        };
        for y in 0..self.h {
            for x in 0..self.w {
                let (i, c) = (self.index((x, y)), (x + left, y + down));
                let j = m.index(c);
                m.crossed[j] = self.crossed[i];
                m.free[j] = self.free[i];
                // `update` from an empty cell counts the cell into its
                // neighbourhoods as `EchoMap::add` did.
                m.update(c, self.score[i], self.nearest[i]);
            }
        }
        Some(m)
    }

    /// The box the map covers, `(lo, hi)`, metres.
    pub fn bounds(&self) -> (Vec2, Vec2) {
        let o = self.origin;
        (o, [o[0] + self.w as f64 * self.cell, o[1] + self.h as f64 * self.cell])
    }

    /// The map with echoes read nearer than `firm_m` metres making their
    /// cells *firm*: an occupied cell is firm once an echo read from nearer
    /// than that has put evidence on it since it last held none. Within the
    /// probe radius ([`EchoMap::set_probe`]) only firm cells block. Call it
    /// on a new map, before any evidence.
    pub fn with_firm_range(mut self, firm_m: f64) -> EchoMap {
        self.firm_cm = (100.0 * firm_m).round().clamp(0.0, f64::from(NEVER)) as u8;
        self
    }

    /// Cells within `radius` metres of `centre` are blocked only by firm
    /// occupied cells (see [`EchoMap::with_firm_range`]); 0: every occupied
    /// cell blocks everywhere. A gap that only echoes read from afar close
    /// (a jamb's arc smeared across a doorway seen head-on) stays open to
    /// the route until the robot is near enough to see it from close by.
    pub fn set_probe(&mut self, centre: Vec2, radius: f64) {
        self.probe = (centre, radius);
    }

    /// The map with a tight radius of `tight_m` metres, through whose
    /// cells a route costs `extra` more per metre (see
    /// [`EchoMap::tight_cost`]). Call it on a new map, before any evidence.
    pub fn with_tight(mut self, tight_m: f64, extra: f64) -> EchoMap {
        self.tight_disk = disk(tight_m, self.cell);
        self.tight_cost = extra;
        self
    }

    /// The extra cost per metre of a route through the cell: the tight
    /// cost when an occupied cell lies within the tight radius, else 0.
    pub fn tight_cost(&self, c: (usize, usize)) -> f64 {
        let tight = self.near_tight.get(self.index(c)).is_some_and(|&n| n > 0);
        if tight { self.tight_cost } else { 0.0 }
    }

    /// True when an occupied cell lies within the caution radius.
    pub fn cautious(&self, c: (usize, usize)) -> bool {
        self.near_soft.get(self.index(c)).is_some_and(|&n| n > 0)
    }

    /// Grid width and height in cells.
    pub fn size(&self) -> (usize, usize) {
        (self.w, self.h)
    }

    /// Cell size, metres.
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// The cell containing `p`, if inside the grid.
    pub fn cell_of(&self, p: Vec2) -> Option<(usize, usize)> {
        let fx = (p[0] - self.origin[0]) / self.cell;
        let fy = (p[1] - self.origin[1]) / self.cell;
        if !(fx >= 0.0 && fy >= 0.0) {
            return None;
        }
        let (x, y) = (fx as usize, fy as usize);
        (x < self.w && y < self.h).then_some((x, y))
    }

    /// The centre of cell `(x, y)`.
    pub fn centre(&self, (x, y): (usize, usize)) -> Vec2 {
        [
            self.origin[0] + (x as f64 + 0.5) * self.cell,
            self.origin[1] + (y as f64 + 0.5) * self.cell,
        ]
    }

    /// Linear index of a cell.
    pub fn index(&self, (x, y): (usize, usize)) -> usize {
        y * self.w + x
    }

    /// True when an occupied cell lies within the inflation radius (within
    /// the probe radius: a firm occupied cell, see [`EchoMap::set_probe`]).
    pub fn blocked(&self, c: (usize, usize)) -> bool {
        let i = self.index(c);
        if self.near.get(i).is_none_or(|&n| n == 0) {
            return false;
        }
        let (centre, radius) = self.probe;
        let p = self.centre(c);
        let probed = radius > 0.0
            && (p[0] - centre[0]).powi(2) + (p[1] - centre[1]).powi(2) <= radius * radius;
        !probed || self.near_firm[i] > 0
    }

    /// True when the cell is occupied and firm (see
    /// [`EchoMap::with_firm_range`]).
    pub fn firm(&self, c: (usize, usize)) -> bool {
        let i = self.index(c);
        self.is_firm(i)
    }

    fn is_firm(&self, i: usize) -> bool {
        self.score.get(i).is_some_and(|&s| s >= OCCUPIED) && self.nearest[i] < self.firm_cm
    }

    /// True when the cell containing `p` is occupied ([`EchoMap::occupied`];
    /// false outside the grid).
    pub fn occupied_at(&self, p: Vec2) -> bool {
        self.cell_of(p).is_some_and(|c| self.occupied(c))
    }

    /// True when the cell itself holds enough evidence.
    pub fn occupied(&self, c: (usize, usize)) -> bool {
        self.score.get(self.index(c)).is_some_and(|&s| s >= OCCUPIED)
    }

    /// Starts a new scan: `EchoMap::crossed` forgets the rays of the last.
    pub fn begin_scan(&mut self) {
        self.scan = self.scan.wrapping_add(1).max(1);
    }

    /// True when an echo's evidence on its arc should not go to the cell
    /// containing `p`: a ray of this scan crossed the cell short of its
    /// echo (nothing that echoes is there now), or rays have crossed it
    /// more often than echoes put evidence on it and it is not occupied
    /// (see [`EchoMap::pass_through`]). The echo came from some other point
    /// of its arc (after Elfes 1987: the occupied evidence goes to the
    /// arc's cells that are not known to be empty).
    pub fn explained(&self, p: Vec2) -> bool {
        self.cell_of(p).is_some_and(|c| {
            let i = self.index(c);
            self.crossed[i] == self.scan
                || (self.score[i] < OCCUPIED && self.free[i] > self.score[i])
        })
    }

    /// True when the cell containing `p` is not occupied and a ray short
    /// of its echo crossed it in this scan or one of the `scans` before
    /// it: nothing stood there a moment ago.
    pub fn crossed_within(&self, p: Vec2, scans: u32) -> bool {
        self.cell_of(p).is_some_and(|c| {
            let i = self.index(c);
            let k = self.crossed[i];
            k != 0 && self.scan.wrapping_sub(k) <= scans && self.score[i] < OCCUPIED
        })
    }

    fn set(&mut self, c: (usize, usize), s: u8) {
        let i = self.index(c);
        let Some(&near) = self.nearest.get(i) else { return };
        self.update(c, s, near);
    }

    /// Sets a cell's score and nearest range, keeping the neighbourhood
    /// counts.
    fn update(&mut self, c: (usize, usize), s: u8, nearest: u8) {
        let i = self.index(c);
        let Some(old) = self.score.get(i).copied() else { return };
        let (was, firm_was) = (old >= OCCUPIED, self.is_firm(i));
        self.score[i] = s;
        self.nearest[i] = if s == 0 { NEVER } else { nearest };
        let (now, firm_now) = (s >= OCCUPIED, self.is_firm(i));
        let (w, h) = (self.w as i64, self.h as i64);
        let update = |counts: &mut [u16], offsets: &[(i32, i32)], now: bool| {
            for &(dx, dy) in offsets {
                let (x, y) = (c.0 as i64 + i64::from(dx), c.1 as i64 + i64::from(dy));
                if x < 0 || y < 0 || x >= w || y >= h {
                    continue;
                }
                let j = (y * w + x) as usize;
                counts[j] =
                    if now { counts[j].saturating_add(1) } else { counts[j].saturating_sub(1) };
            }
        };
        if was != now {
            update(&mut self.near, &self.disk, now);
            update(&mut self.near_soft, &self.soft_disk, now);
            update(&mut self.near_tight, &self.tight_disk, now);
        }
        if firm_was != firm_now {
            update(&mut self.near_firm, &self.disk, firm_now);
        }
    }

    /// Adds the evidence of an echo at `p`, read from close by (firm).
    pub fn echo(&mut self, p: Vec2) {
        self.add(p, HIT, 0.0);
    }

    /// Adds `k` points of evidence to the cell containing `p`, from an echo
    /// read at `range` metres.
    pub fn add(&mut self, p: Vec2, k: u8, range: f64) {
        if let Some(c) = self.cell_of(p) {
            let i = self.index(c);
            let cm = (100.0 * range).round().clamp(0.0, f64::from(NEVER - 1)) as u8;
            let near = self.nearest[i].min(cm);
            self.update(c, self.score[i].saturating_add(k).min(MAX_SCORE), near);
        }
    }

    /// Removes `k` points of evidence from every cell: what is not seen
    /// again is forgotten (a mover's trail behind the robot, a phantom).
    pub fn fade(&mut self, k: u8) {
        self.fade_where(k, true);
    }

    /// [`EchoMap::fade`], the firm cells too only when `firm_too`.
    pub fn fade_where(&mut self, k: u8, firm_too: bool) {
        for f in &mut self.free {
            *f = f.saturating_sub(k);
        }
        for i in 0..self.score.len() {
            let s = self.score[i];
            if s > 0 && (firm_too || !self.is_firm(i)) {
                let c = (i % self.w, i / self.w);
                self.set(c, s.saturating_sub(k));
            }
        }
    }

    /// Removes one point of evidence from every cell the segment `a → b`
    /// crosses, sampled every half cell.
    pub fn pass_through(&mut self, a: Vec2, b: Vec2) {
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let n = (2.0 * len / self.cell).ceil() as usize;
        let mut last = None;
        for k in 0..=n {
            let t = if n == 0 { 0.0 } else { k as f64 / n as f64 };
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            let Some(c) = self.cell_of(p) else { continue };
            if last == Some(c) {
                continue;
            }
            last = Some(c);
            let i = self.index(c);
            self.crossed[i] = self.scan;
            self.free[i] = self.free[i].saturating_add(1).min(MAX_SCORE);
            let s = self.score[i];
            if s > 0 {
                self.set(c, s - 1);
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_cell_crossed_a_moment_ago_and_not_occupied_stood_empty() {
        let mut m = EchoMap::new([0.0, 0.0], [2.0, 2.0], 0.1, 0.25, 0.5);
        m.begin_scan();
        // A ray along y = 0.55 from x = 0.05 to 1.05 crosses the cells
        // x ∈ [0, 1.1) of that row.
        m.pass_through([0.05, 0.55], [1.05, 0.55]);
        assert!(m.crossed_within([0.55, 0.55], 0));
        assert!(!m.crossed_within([1.55, 0.55], 3), "beyond the ray");
        assert!(!m.crossed_within([0.55, 0.75], 3), "another row");
        // Three scans later it is still within 3, not within 2.
        for _ in 0..3 {
            m.begin_scan();
        }
        assert!(m.crossed_within([0.55, 0.55], 3));
        assert!(!m.crossed_within([0.55, 0.55], 2));
        // An occupied cell is not taken for empty, however recently crossed.
        m.pass_through([0.05, 0.55], [1.05, 0.55]);
        m.add([0.35, 0.55], OCCUPIED + 2, 1.0);
        assert!(!m.crossed_within([0.35, 0.55], 3));
        assert!(m.crossed_within([0.45, 0.55], 3));
    }

    #[test]
    fn a_box_wider_than_the_grid_gets_coarser_cells_not_a_smaller_map() {
        // 1000 m at 0.1 m would be 10,000 cells: the cell grows to
        // 1000 / 4096 m and both far corners stay inside.
        let m = EchoMap::new([0.0, 0.0], [1000.0, 10.0], 0.1, 0.25, 0.5);
        assert_eq!(m.cell(), 1000.0 / 4096.0);
        assert_eq!(m.size().0, MAX_CELLS);
        assert_eq!(m.size().1, (10.0 / m.cell()).ceil() as usize);
        assert!(m.cell_of([999.99, 9.99]).is_some());
        // A box that fits keeps the configured cell.
        assert_eq!(EchoMap::new([0.0, 0.0], [400.0, 1.0], 0.1, 0.25, 0.5).cell(), 0.1);
    }

    #[test]
    fn a_grown_map_keeps_every_cell_where_it_was_and_blocks_across_the_old_edge() {
        let mut m = EchoMap::new([0.0, 0.0], [2.0, 2.0], 0.1, 0.25, 0.5)
            .with_tight(0.35, 3.0)
            .with_firm_range(0.6);
        // A firm echo in the left column and one read from afar.
        let (edge, far) = ([0.05, 1.05], [1.55, 0.55]);
        m.add(edge, 4, 0.4);
        m.add(far, 4, 1.2);
        m.begin_scan();
        m.pass_through([0.0, 1.85], [2.0, 1.85]);
        // Grown by 1.0 m to the left and 0.55 m (six cells) up: 10 + 20 by
        // 20 + 6 cells, the origin moved by ten cells.
        let g = m.grown([-1.0, 0.5], [1.0, 2.55]).unwrap();
        assert_eq!((g.size(), g.cell()), ((30, 26), 0.1));
        assert_eq!(g.bounds(), ([-1.0, 0.0], [2.0, 2.6]));
        for p in [edge, far, [1.05, 1.85], [0.55, 0.25]] {
            let (a, b) = (m.cell_of(p).unwrap(), g.cell_of(p).unwrap());
            assert_eq!(b, (a.0 + 10, a.1));
            assert_eq!(
                (m.occupied(a), m.firm(a), m.blocked(a), m.cautious(a), m.tight_cost(a)),
                (g.occupied(b), g.firm(b), g.blocked(b), g.cautious(b), g.tight_cost(b)),
                "{p:?}"
            );
            assert_eq!(m.explained(p), g.explained(p), "{p:?}");
        }
        assert!(g.firm(g.cell_of(edge).unwrap()) && !g.firm(g.cell_of(far).unwrap()));
        // The cells the old edge cut off the echo's neighbourhood: 0.2 m
        // left of it blocked, 0.3 m left not (the 0.25 m inflation); 0.3 m
        // within the 0.35 m tight radius, 0.4 m not; the new cells empty.
        let at = |x: f64| g.cell_of([x, 1.05]).unwrap();
        assert!(g.blocked(at(-0.15)) && !g.blocked(at(-0.25)));
        assert!(g.tight_cost(at(-0.25)) > 0.0 && g.tight_cost(at(-0.35)) == 0.0);
        assert!(g.cell_of([-0.95, 2.5]).is_some_and(|c| !g.occupied(c) && !g.blocked(c)));
        // A box inside the map, or wider than the grid may be: no growth.
        assert!(m.grown([0.5, 0.5], [1.5, 1.5]).is_none());
        assert!(m.grown([-500.0, 0.0], [2.0, 2.0]).is_none());
        assert!(m.grown([f64::NAN, 0.0], [2.0, 2.0]).is_none());
    }

    #[test]
    fn echoes_block_their_neighbourhood_and_fade() {
        let mut m = EchoMap::new([0.0, 0.0], [2.0, 2.0], 0.1, 0.25, 0.5);
        let c = m.cell_of([1.05, 1.05]);
        assert_eq!(c, Some((10, 10)));
        let c = (10, 10);
        m.echo([1.05, 1.05]);
        assert!(!m.occupied(c), "one echo is not enough");
        m.echo([1.05, 1.05]);
        assert!(m.occupied(c) && m.blocked(c));
        // 0.2 m away: inside the 0.25 m inflation; 0.3 m: outside.
        assert!(m.blocked((12, 10)) && !m.blocked((13, 10)));
        assert!(m.cautious((15, 10)) && !m.cautious((16, 10)));
        // Two echoes (4 points) make a cell occupied; one pass through
        // removes one point, so three echoes (6) take three passes.
        m.echo([1.05, 1.05]);
        for k in 0..3 {
            assert!(m.occupied(c), "pass {k}");
            m.pass_through([0.0, 1.05], [2.0, 1.05]);
        }
        assert!(!m.occupied(c) && !m.blocked((12, 10)));
        // 3 + 2 = 5 points: occupied; fading 2 leaves 3, below the 4 needed.
        m.echo([1.05, 1.05]);
        assert!(m.occupied(c));
        m.fade(1);
        assert!(m.occupied(c));
        m.fade(1);
        assert!(!m.occupied(c));
        assert_eq!(m.cell_of([-0.1, 0.5]), None);
        assert_eq!(m.cell_of([f64::NAN, 0.5]), None);
    }

    #[test]
    fn a_ray_of_this_scan_or_more_rays_than_echoes_explain_a_cell_away() {
        let mut m = EchoMap::new([0.0, 0.0], [2.0, 2.0], 0.1, 0.25, 0.5);
        let (gap, wall) = ([1.05, 1.05], [1.05, 1.55]);
        m.begin_scan();
        assert!(!m.explained(gap), "nothing seen yet");
        // A ray along y = 1.05 crosses the gap's cell in this scan.
        m.pass_through([0.0, 1.05], [2.0, 1.05]);
        assert!(m.explained(gap) && !m.explained(wall));
        // Next scan: no ray this time, but one crossing against no
        // evidence (free 1 > score 0) still explains it away.
        m.begin_scan();
        assert!(m.explained(gap));
        // Three echoes (score 3 > free 1): no longer explained ...
        for _ in 0..3 {
            m.add(gap, 1, 0.0);
        }
        assert!(!m.explained(gap));
        // ... until a ray of the scan crosses it (score 2 now, free 2).
        m.pass_through([0.0, 1.05], [2.0, 1.05]);
        assert!(m.explained(gap));
        // An occupied cell is explained away only by this scan's rays.
        m.begin_scan();
        for _ in 0..6 {
            m.add(wall, 1, 0.0);
        }
        m.pass_through([0.0, 1.55], [2.0, 1.55]);
        assert!(m.occupied((10, 15)) && m.explained(wall));
        m.begin_scan();
        assert!(!m.explained(wall), "occupied (score 5, free 1), no ray this scan");
    }

    #[test]
    fn cells_near_an_echo_cost_the_tight_cost() {
        let mut m = EchoMap::new([0.0, 0.0], [2.0, 2.0], 0.1, 0.15, 0.5).with_tight(0.32, 3.0);
        m.echo([1.05, 1.05]);
        m.echo([1.05, 1.05]);
        // 0.3 m away (three cells): within 0.32 m, tight; 0.4 m: not.
        assert_eq!(m.tight_cost((13, 10)), 3.0);
        assert_eq!(m.tight_cost((14, 10)), 0.0);
        // Without `with_tight` no cell costs extra.
        let mut plain = EchoMap::new([0.0, 0.0], [2.0, 2.0], 0.1, 0.15, 0.5);
        plain.echo([1.05, 1.05]);
        plain.echo([1.05, 1.05]);
        assert_eq!(plain.tight_cost((11, 10)), 0.0);
    }

    #[test]
    fn within_the_probe_radius_only_echoes_read_from_close_by_block() {
        let mut m = EchoMap::new([0.0, 0.0], [4.0, 2.0], 0.1, 0.25, 0.5).with_firm_range(0.6);
        let (far, near) = ([2.05, 1.05], [3.05, 1.05]);
        // Two echoes read from 1.2 m: occupied, not firm; two from 0.4 m:
        // firm.
        for _ in 0..2 {
            m.add(far, 2, 1.2);
            m.add(near, 2, 0.4);
        }
        let (cf, cn) = ((20, 10), (30, 10));
        assert!(m.occupied(cf) && !m.firm(cf) && m.occupied(cn) && m.firm(cn));
        // No probe: both block their neighbourhood.
        assert!(m.blocked((21, 10)) && m.blocked((31, 10)));
        // The robot 1 m from both: within a 1.5 m probe only the firm one
        // blocks; outside the probe radius both do.
        m.set_probe([2.55, 0.05], 1.5);
        assert!(!m.blocked((21, 10)) && m.blocked((31, 10)));
        m.set_probe([2.55, 0.05], 0.5);
        assert!(m.blocked((21, 10)));
        // An echo read from close by makes the far one firm, whatever the
        // probe.
        m.add(far, 1, 0.5);
        m.set_probe([2.55, 0.05], 1.5);
        assert!(m.firm(cf) && m.blocked((21, 10)));
        // Fading that spares firm cells leaves them; a cell that loses all
        // its evidence forgets the range it was read from.
        let mut m = EchoMap::new([0.0, 0.0], [4.0, 2.0], 0.1, 0.25, 0.5).with_firm_range(0.6);
        m.add(far, 4, 1.2);
        m.add(near, 4, 0.4);
        m.fade_where(1, false);
        assert!(!m.occupied(cf) && m.occupied(cn));
        for _ in 0..4 {
            m.fade(1);
        }
        assert!(!m.occupied(cn));
        m.add(near, 4, 1.2);
        assert!(m.occupied(cn) && !m.firm(cn), "read from afar since it held none");
    }
}

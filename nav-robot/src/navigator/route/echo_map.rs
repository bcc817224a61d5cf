//! The navigator's memory of where echoes came from: a grid of evidence
//! scores in the world frame. An echo at range `r` along a sonar's axis adds
//! evidence to the cell it falls in; a reading that passes through a cell
//! well short of its echo removes some (that is how a mover's trace fades).
//! Walls seen head-on again and again keep high scores; a wall lost to
//! specular reflection at grazing incidence loses evidence slowly, one point
//! per pass-through.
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

/// A fixed grid over the region the episode can use.
#[derive(Debug, Clone)]
pub struct EchoMap {
    origin: Vec2,
    cell: f64,
    w: usize,
    h: usize,
    score: Vec<u8>,
    /// Occupied cells within `inflate` cells (Chebyshev disk clipped to a
    /// circle) of each cell.
    near: Vec<u16>,
    /// Offsets of the inflation disk.
    disk: Vec<(i32, i32)>,
    /// Occupied cells within the caution radius of each cell.
    near_soft: Vec<u16>,
    /// Offsets of the caution disk.
    soft_disk: Vec<(i32, i32)>,
}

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
    /// of `caution_m` (passable at a cost).
    pub fn new(lo: Vec2, hi: Vec2, cell: f64, inflate_m: f64, caution_m: f64) -> EchoMap {
        let w = (((hi[0] - lo[0]) / cell).ceil().max(1.0) as usize).min(4096);
        let h = (((hi[1] - lo[1]) / cell).ceil().max(1.0) as usize).min(4096);
        EchoMap {
            origin: lo,
            cell,
            w,
            h,
            score: vec![0; w * h],
            near: vec![0; w * h],
            disk: disk(inflate_m, cell),
            near_soft: vec![0; w * h],
            soft_disk: disk(caution_m, cell),
        }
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

    /// True when an occupied cell lies within the inflation radius.
    pub fn blocked(&self, c: (usize, usize)) -> bool {
        self.near.get(self.index(c)).is_some_and(|&n| n > 0)
    }

    /// True when the cell itself holds enough evidence.
    pub fn occupied(&self, c: (usize, usize)) -> bool {
        self.score.get(self.index(c)).is_some_and(|&s| s >= OCCUPIED)
    }

    fn set(&mut self, c: (usize, usize), s: u8) {
        let i = self.index(c);
        let Some(old) = self.score.get(i).copied() else { return };
        let (was, now) = (old >= OCCUPIED, s >= OCCUPIED);
        self.score[i] = s;
        if was == now {
            return;
        }
        let (w, h) = (self.w as i64, self.h as i64);
        let update = |counts: &mut [u16], offsets: &[(i32, i32)]| {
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
        update(&mut self.near, &self.disk);
        update(&mut self.near_soft, &self.soft_disk);
    }

    /// Adds the evidence of an echo at `p`.
    pub fn echo(&mut self, p: Vec2) {
        self.add(p, HIT);
    }

    /// Adds `k` points of evidence to the cell containing `p`.
    pub fn add(&mut self, p: Vec2, k: u8) {
        if let Some(c) = self.cell_of(p) {
            let s = self.score[self.index(c)];
            self.set(c, s.saturating_add(k).min(MAX_SCORE));
        }
    }

    /// Removes `k` points of evidence from every cell: what is not seen
    /// again is forgotten (a mover's trail behind the robot, a phantom).
    pub fn fade(&mut self, k: u8) {
        for i in 0..self.score.len() {
            let s = self.score[i];
            if s > 0 {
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
            let s = self.score[self.index(c)];
            if s > 0 {
                self.set(c, s - 1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}

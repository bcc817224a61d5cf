//! A navigator's picture of the world, for traces: the cells of its map
//! and the route it last planned on them (`bench --only I --trace DIR`
//! writes it as `<navigator>-<family>-<index>-map.svg`), so that a turn
//! back can be read off the map that caused it.

use crate::geometry::Vec2;

/// What a navigator's map says about one cell, from least to most sure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellView {
    /// Nothing against the robot's centre here.
    Open,
    /// Passable at an extra cost (near an echo).
    Costly,
    /// Too near an echo for the robot's centre: routes avoid it.
    Blocked,
    /// Echoes put enough evidence here.
    Occupied,
    /// Occupied, and seen from close by.
    Firm,
}

/// A grid of [`CellView`]s in the world frame and a route on it.
#[derive(Debug, Clone, PartialEq)]
pub struct MapView {
    /// The corner of cell `(0, 0)` (smallest x and y), metres.
    pub origin: Vec2,
    /// Cell size, metres.
    pub cell: f64,
    /// Width and height in cells.
    pub size: (usize, usize),
    /// Row by row from `origin`: cell `(x, y)` is `cells[y * size.0 + x]`.
    pub cells: Vec<CellView>,
    /// The route the navigator was following, start first (empty: none).
    pub route: Vec<Vec2>,
}

impl MapView {
    /// The cells that are not [`CellView::Open`], with the corner of each
    /// (smallest x and y), metres.
    pub fn marked(&self) -> impl Iterator<Item = (Vec2, CellView)> + '_ {
        let w = self.size.0.max(1);
        self.cells.iter().enumerate().filter(|(_, c)| **c != CellView::Open).map(move |(i, &c)| {
            let (x, y) = (i % w, i / w);
            ([self.origin[0] + x as f64 * self.cell, self.origin[1] + y as f64 * self.cell], c)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marked_cells_come_with_their_corners_row_by_row() {
        use CellView::{Blocked, Firm, Open};
        let v = MapView {
            origin: [-1.0, 2.0],
            cell: 0.5,
            size: (3, 2),
            cells: vec![Open, Firm, Open, Blocked, Open, Open],
            route: vec![],
        };
        let m: Vec<_> = v.marked().collect();
        // (1, 0) and (0, 1): x = -1 + 0.5, y = 2; x = -1, y = 2 + 0.5.
        assert_eq!(m, vec![([-0.5, 2.0], Firm), ([-1.0, 2.5], Blocked)]);
    }
}

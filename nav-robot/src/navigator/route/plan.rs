//! Shortest routes on the echo map: A* (Hart, Nilsson & Raphael 1968) over
//! the 8-connected grid, through cells no echo blocks (unknown space counts
//! as free: the freespace assumption of Koenig & Likhachev's D* Lite, so the
//! robot tries the shortest way it has no evidence against, and every
//! replanning either reaches the target or has learnt a new blocked cell,
//! which is why the escape terminates in a static world). Cells near the
//! robot's own position are passable whatever the map says, so that a robot
//! that brushed a wall can still plan away from it.

use super::echo_map::EchoMap;
use crate::geometry::Vec2;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Extra cost per metre through a cell within the caution radius of an echo.
const CAUTION_COST: f64 = 1.5;

#[derive(Debug, Clone, Copy, PartialEq)]
struct Open {
    f: f64,
    g: f64,
    i: usize,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on f, then larger g first (deeper), then index: total and
        // deterministic.
        o.f.total_cmp(&self.f).then(self.g.total_cmp(&o.g)).then(o.i.cmp(&self.i))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// A route: cell centres from the robot's cell to the target's, and its
/// length in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// Points, start first.
    pub points: Vec<Vec2>,
    /// Length, metres.
    pub length: f64,
    /// A*'s cost of the route (its length with the caution and tight
    /// costs of the cells it crosses), metres.
    pub cost: f64,
}

impl Route {
    /// The index of the route point nearest `p` (the first of equals);
    /// `None` for a route without points.
    pub fn nearest(&self, p: Vec2) -> Option<usize> {
        let pts = &self.points;
        (0..pts.len()).min_by(|&a, &b| dist(pts[a], p).total_cmp(&dist(pts[b], p)))
    }
}

/// The cost of stepping into cell `c` of `map`, `diagonal` or not: the
/// step's length, times the caution and tight costs of cells near an echo
/// (so routes keep their distance where there is room, and squeeze the
/// body through a gap only where the way round is much longer).
fn step_cost(map: &EchoMap, c: (usize, usize), diagonal: bool) -> f64 {
    let step = if diagonal { std::f64::consts::SQRT_2 * map.cell() } else { map.cell() };
    let step = if map.cautious(c) { step * (1.0 + CAUTION_COST) } else { step };
    step * (1.0 + map.tight_cost(c))
}

/// The cost on today's `map` of following `route` from its point nearest
/// `from` to its end, cells within `free_radius` of `from` counting as
/// unblocked as in [`Search::route`]; `None` when a cell on it is now
/// blocked.
pub fn remaining_cost(map: &EchoMap, route: &Route, from: Vec2, free_radius: f64) -> Option<f64> {
    let pts = &route.points;
    let near = route.nearest(from)?;
    let mut cost = 0.0;
    let mut last = map.cell_of(pts[near])?;
    for &q in &pts[near + 1..] {
        let c = map.cell_of(q)?;
        if c == last {
            continue;
        }
        if map.blocked(c) && dist(map.centre(c), from) > free_radius {
            return None;
        }
        let diagonal = c.0 != last.0 && c.1 != last.1;
        cost += step_cost(map, c, diagonal);
        last = c;
    }
    Some(cost)
}

/// The shortest route from `from` to `to` through unblocked cells, cells
/// within `free_radius` metres of `from` or of `to` counting as unblocked (a
/// target close to an obstacle is still reached, by the controllers' final
/// approach); `None` when
/// there is none (or either end is off the grid). At most `budget` cells are
/// expanded. ([`Search::route`] with fresh buffers.)
pub fn shortest_route(
    map: &EchoMap,
    from: Vec2,
    to: Vec2,
    free_radius: f64,
    budget: usize,
) -> Option<Route> {
    Search::default().route(map, from, to, free_radius, budget)
}

/// A*'s buffers (cost so far, parents, open list), kept between searches so
/// that replanning every few steps does not allocate them again. A cell's
/// cost and parent are valid only when its stamp is the current search's,
/// so a search costs what it expands, not the grid's size (a 4096 × 4096
/// map is 16.8 M cells).
#[derive(Debug, Clone, Default)]
pub struct Search {
    best: Vec<f64>,
    parent: Vec<usize>,
    stamp: Vec<u32>,
    search: u32,
    heap: BinaryHeap<Open>,
}

impl Search {
    /// [`shortest_route`], reusing these buffers.
    pub fn route(
        &mut self,
        map: &EchoMap,
        from: Vec2,
        to: Vec2,
        free_radius: f64,
        budget: usize,
    ) -> Option<Route> {
        let s = map.cell_of(from)?;
        let g = map.cell_of(to)?;
        let (w, h) = map.size();
        let cell = map.cell();
        let passable = |c: (usize, usize)| {
            if !map.blocked(c) {
                return true;
            }
            let p = map.centre(c);
            dist(p, from) <= free_radius || dist(p, to) <= free_radius
        };
        let heur = |c: (usize, usize)| {
            let dx = (c.0 as f64 - g.0 as f64).abs();
            let dy = (c.1 as f64 - g.1 as f64).abs();
            cell * (dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy))
        };
        let n = w * h;
        let Search { best, parent, stamp, search, heap } = self;
        if stamp.len() != n || *search == u32::MAX {
            best.clear();
            best.resize(n, f64::INFINITY);
            parent.clear();
            parent.resize(n, usize::MAX);
            stamp.clear();
            stamp.resize(n, 0);
            *search = 0;
        }
        *search += 1;
        let now = *search;
        // Cost so far of cell `i` in this search.
        let cost = |stamp: &[u32], best: &[f64], i: usize| {
            if stamp[i] == now { best[i] } else { f64::INFINITY }
        };
        heap.clear();
        let si = map.index(s);
        best[si] = 0.0;
        parent[si] = usize::MAX;
        stamp[si] = now;
        heap.push(Open { f: heur(s), g: 0.0, i: si });
        let mut expanded = 0;
        let gi = map.index(g);
        while let Some(Open { g: gc, i, .. }) = heap.pop() {
            if gc > cost(stamp, best, i) {
                continue;
            }
            if i == gi {
                break;
            }
            expanded += 1;
            if expanded > budget {
                return None;
            }
            let (x, y) = (i % w, i / w);
            for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    continue;
                }
                let c = (nx as usize, ny as usize);
                if !passable(c) {
                    continue;
                }
                // No corner cutting between two blocked cells.
                if dx != 0
                    && dy != 0
                    && (!passable((nx as usize, y)) || !passable((x, ny as usize)))
                {
                    continue;
                }
                let step = step_cost(map, c, dx != 0 && dy != 0);
                let j = map.index(c);
                let ng = gc + step;
                if ng < cost(stamp, best, j) {
                    best[j] = ng;
                    stamp[j] = now;
                    parent[j] = i;
                    heap.push(Open { f: ng + heur(c), g: ng, i: j });
                }
            }
        }
        if !cost(stamp, best, gi).is_finite() {
            return None;
        }
        let mut points = vec![to];
        let mut i = gi;
        while i != si {
            i = parent[i];
            if i == usize::MAX {
                return None;
            }
            if i != si {
                points.push(map.centre((i % w, i / w)));
            }
        }
        points.push(from);
        points.reverse();
        let length = points.windows(2).map(|p| dist(p[0], p[1])).sum();
        Some(Route { points, length, cost: best[gi] })
    }
}

/// Euclidean distance.
pub fn dist(a: Vec2, b: Vec2) -> f64 {
    ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt()
}

/// True when the straight segment `a → b` crosses no blocked cell (sampled
/// every half cell; cells within `free_radius` of `a` are free as in
/// [`shortest_route`]).
pub fn line_of_sight(map: &EchoMap, a: Vec2, b: Vec2, free_radius: f64) -> bool {
    let len = dist(a, b);
    let n = (2.0 * len / map.cell()).ceil() as usize;
    (0..=n).all(|k| {
        let t = if n == 0 { 0.0 } else { k as f64 / n as f64 };
        let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        t * len <= free_radius || map.cell_of(p).is_none_or(|c| !map.blocked(c))
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn open_grid_route_is_the_straight_line() {
        let m = EchoMap::new([0.0, 0.0], [4.0, 4.0], 0.1, 0.3, 0.6);
        let r = shortest_route(&m, [0.55, 0.55], [3.55, 0.55], 0.3, 100_000).unwrap();
        assert!((r.length - 3.0).abs() < 1e-9, "{}", r.length);
        assert!(line_of_sight(&m, [0.55, 0.55], [3.55, 3.55], 0.3));
    }

    #[test]
    fn the_remaining_cost_of_a_route_is_its_cost_until_a_cell_on_it_is_blocked() {
        let mut m = EchoMap::new([0.0, 0.0], [4.0, 4.0], 0.1, 0.25, 0.6);
        let r = shortest_route(&m, [0.55, 2.05], [3.55, 2.05], 0.3, 100_000).unwrap();
        // 30 straight steps of 0.1 m through open cells: 3 m.
        assert!((r.cost - 3.0).abs() < 1e-9, "{}", r.cost);
        assert_eq!(remaining_cost(&m, &r, [0.55, 2.05], 0.3), Some(r.cost));
        // From halfway along: the 15 steps left.
        let half = remaining_cost(&m, &r, [2.05, 2.1], 0.3).unwrap();
        assert!((half - 1.5).abs() < 1e-9, "{half}");
        // An echo 4 cells (0.4 m) beside the route, outside the 0.25 m
        // inflation: the route cells within the 0.6 m caution radius of it
        // (|dx|² + 4² ≤ 6² cells: the 9 cells |dx| ≤ 4) cost 2.5 times as
        // much, 3 + 9 · 0.1 · 1.5 = 4.35 m.
        for _ in 0..2 {
            m.echo([2.05, 2.45]);
        }
        let near = remaining_cost(&m, &r, [0.55, 2.05], 0.3).unwrap();
        assert!((near - 4.35).abs() < 1e-9, "{near}");
        // An echo on the route blocks it.
        for _ in 0..2 {
            m.echo([2.55, 2.05]);
        }
        assert_eq!(remaining_cost(&m, &r, [0.55, 2.05], 0.3), None);
    }

    #[test]
    fn a_reused_search_forgets_the_previous_search() {
        // One `Search` for a wall's route, the open grid's, and a grid of
        // another size: each equals a fresh search's, and the open grid's
        // is the straight line (no cost or parent left over from the wall).
        let mut walled = EchoMap::new([0.0, 0.0], [4.0, 4.0], 0.1, 0.25, 0.25);
        for k in 0..30 {
            walled.echo([2.05, 0.05 + 0.1 * k as f64]);
            walled.echo([2.05, 0.05 + 0.1 * k as f64]);
        }
        let open = EchoMap::new([0.0, 0.0], [4.0, 4.0], 0.1, 0.25, 0.25);
        let wide = EchoMap::new([0.0, 0.0], [6.0, 2.0], 0.1, 0.25, 0.25);
        let (a, b) = ([1.05, 1.05], [3.05, 1.05]);
        let mut reused = Search::default();
        for (m, to) in [(&walled, b), (&open, b), (&wide, [5.05, 1.05]), (&walled, b)] {
            let r = reused.route(m, a, to, 0.2, 100_000);
            assert_eq!(r, Search::default().route(m, a, to, 0.2, 100_000));
        }
        let straight = reused.route(&open, a, b, 0.2, 100_000).unwrap();
        assert!((straight.length - 2.0).abs() < 1e-9, "{}", straight.length);
    }

    #[test]
    fn a_wall_is_gone_round_and_a_closed_box_has_no_route() {
        let mut m = EchoMap::new([0.0, 0.0], [4.0, 4.0], 0.1, 0.25, 0.25);
        // A wall x = 2, y from 0 to 3 (one echo per cell).
        for k in 0..30 {
            m.echo([2.05, 0.05 + 0.1 * k as f64]);
            m.echo([2.05, 0.05 + 0.1 * k as f64]);
        }
        let r = shortest_route(&m, [1.05, 1.05], [3.05, 1.05], 0.2, 100_000).unwrap();
        // Over the top: the wall ends at y = 3.0 and the inflation reaches
        // 0.25 m beyond it, so the route climbs above y ≈ 3.25 and comes back.
        assert!(r.points.iter().any(|p| p[1] > 3.2));
        assert!(r.length > 2.0 * (2.25f64.hypot(1.0)) - 0.5, "{}", r.length);
        assert!(!line_of_sight(&m, [1.05, 1.05], [3.05, 1.05], 0.2));
        // Close the gap: no route.
        for k in 30..40 {
            m.echo([2.05, 0.05 + 0.1 * k as f64]);
            m.echo([2.05, 0.05 + 0.1 * k as f64]);
        }
        assert!(shortest_route(&m, [1.05, 1.05], [3.05, 1.05], 0.2, 100_000).is_none());
    }

    #[test]
    fn a_tight_gap_is_taken_only_when_the_way_round_is_much_longer() {
        // A wall x = 2 from y = 0 to 4 with a 0.5 m gap at y ∈ [1.8, 2.3]
        // (cells 18–22 empty): the centre row y = 2.05 keeps 0.3 m from the
        // gap's edges, outside the 0.25 m inflation but inside the 0.35 m
        // tight radius. The way round, over the top at y ≈ 4.3, is about
        // 2·√(1² + 2.25²) ≈ 4.9 m against 2 m through the gap.
        let wall = |tight_cost: f64| {
            let mut m =
                EchoMap::new([0.0, 0.0], [4.0, 5.0], 0.1, 0.25, 0.25).with_tight(0.35, tight_cost);
            for k in (0..40).filter(|k| !(18..=22).contains(k)) {
                m.echo([2.05, 0.05 + 0.1 * k as f64]);
                m.echo([2.05, 0.05 + 0.1 * k as f64]);
            }
            m
        };
        let through = |m: &EchoMap| {
            let r = shortest_route(m, [1.05, 2.05], [3.05, 2.05], 0.2, 1_000_000).unwrap();
            (r.points.iter().all(|p| p[1] < 3.0), r.length)
        };
        // Along y = 2.05 the cells x ∈ {1.95, 2.05, 2.15} lie within 0.35 m
        // of the jambs' cells (x = 2.05, y = 1.75 and 2.35): 0.3 m of tight
        // cells. With no tight cost, or 10 (2 + 0.3 · 10 = 5 m, no more than
        // the way round): through the gap.
        let (gap, len) = through(&wall(0.0));
        assert!(gap && (len - 2.0).abs() < 1e-9, "{len}");
        assert!(through(&wall(10.0)).0);
        // Tight cost 30: 2 + 0.3 · 30 = 11 m through the gap, about 5 round.
        let (gap, len) = through(&wall(30.0));
        assert!(!gap && len > 4.5, "{len}");
    }
}

//! The solvability planner: does a collision-free path exist for the robot
//! from the start to the target, and how long is the shortest one (the `ℓ`
//! of SPL, Anderson et al. 2018)?
//!
//! **Robot model.** The robot is a disc of the footprint's circumscribed
//! radius `r = ½·√(length² + width²)` (0.334 m for the Pioneer's
//! 0.51 × 0.43 m body): the disc contains the rectangle at every heading, so
//! a path found for the disc is collision-free for the robot whatever it
//! does with its heading on the way. This is conservative: the rectangle can
//! pass a gap between 0.43 and 0.67 m sideways-on that the disc cannot, so
//! "no path" means "no path for the disc". The generators treat such scenes
//! as unsolvable and draw again.
//!
//! **Method: a visibility (tangent) graph on the obstacles inflated by `r`.**
//! The free space is every point at distance ≥ `r` from every obstacle
//! boundary, outside every obstacle and at least `r` inside the bounds. Its
//! boundary near a convex obstacle vertex is a circular arc of radius `r`;
//! the shortest path is made of straight segments tangent to those arcs and
//! pieces of the arcs. Each arc is replaced by a chain of nodes on a circle
//! of radius `ρ = r·sec(δ/2)` around the vertex, at most `δ` =
//! [`ARC_STEP_DEG`] apart, so that the chain's edges are tangent to the
//! radius-`r` circle (the chain circumscribes the arc). The graph's nodes
//! are these chain nodes plus the start and the target; an edge is any
//! segment between two nodes whose distance to every obstacle edge is at
//! least `r` (an exact segment–segment distance, not a sampled one), and
//! that is locally tangent at both ends (both chain neighbours of a node on
//! the same side of it, within one chain step `δ`: the bitangent rule of
//! visibility graphs, which cuts the candidates by about two orders of
//! magnitude; the slack admits paths through gaps that fit the radius-`r`
//! disc but not the radius-`ρ` chains; edges to the start and the target are
//! exempt, since either may lie within `ρ` of a vertex). Repeated vertices
//! are dropped; a segment's ends get half circles, a point a full one. A
//! property test checks on random triangles that the pruned and unpruned
//! searches agree on solvability and on the length within 1 mm, and that
//! every path keeps the disc clear (sampled). A* with the Euclidean
//! heuristic searches it, testing each edge only when it would improve a
//! node (lazy edge evaluation).
//!
//! Why not a grid: a grid's answer depends on the cell size twice (cells
//! that straddle a gap, and the 8-connected or any-angle path's excess),
//! and a fine grid over a 12 m field costs far more than this graph, whose
//! error has a closed form.
//!
//! **Error bound.** Every returned path is collision-free for the radius-`r`
//! disc (each segment is checked exactly), so the length `L` is an upper
//! bound of the true shortest length `L*(r)`. The chain lies inside the
//! radius-`ρ` circle, so `L ≤ L*(ρ)`, the shortest length for a disc of
//! radius `ρ` (when that disc also fits through the same gaps). Around one
//! corner the path is tangent–arc–tangent and `dL/dr = φ`, the angle the
//! path turns there (the tangents shorten exactly as fast as the arc grows,
//! apart from the arc angle's own growth), so
//! `L − L*(r) ≲ (ρ − r)·Φ` with `Φ` the total turning of the path: with
//! `δ = 7.5°` and `r = 0.334 m`, `ρ − r = 0.72 mm`, i.e. at most 0.72 mm
//! per radian of turning (2.3 mm for a U-turn). The tests check the
//! single-square case against the tangent path computed by hand.

use crate::geometry::{Polygon, Vec2, point_segment_distance};
use crate::robot::RobotParams;
use crate::scenario::Scenario;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Largest angle between two chain nodes around a convex vertex, degrees
/// (`δ` in the module docs).
pub const ARC_STEP_DEG: f64 = 7.5;

/// The footprint's circumscribed radius: half the diagonal of the
/// rectangle, metres (0.334 m for the Pioneer 3-DX).
///
/// ```
/// use nav_robot::{planner::robot_radius, robot::RobotParams};
/// // ½·√(0.51² + 0.43²) = ½·√0.4450 = 0.33354
/// assert!((robot_radius(&RobotParams::default()) - 0.333542).abs() < 1e-6);
/// ```
pub fn robot_radius(robot: &RobotParams) -> f64 {
    0.5 * robot.length.hypot(robot.width)
}

/// A shortest path found by the planner.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Length, metres.
    pub length_m: f64,
    /// Corner points from the start to the target, both included.
    pub waypoints: Vec<Vec2>,
}

/// The shortest path of a scenario's robot (as a disc of
/// [`robot_radius`]) from its start to its target among its static
/// obstacles and bounds; `None` if there is none. Moving obstacles are
/// ignored.
pub fn shortest_path(sc: &Scenario) -> Option<Plan> {
    let polys: Vec<Polygon> =
        sc.obstacles.iter().filter_map(|o| Polygon::new(o.vertices.clone())).collect();
    FreeSpace::new(polys, sc.bounds, robot_radius(&sc.robot))
        .shortest_path([sc.start.x, sc.start.y], sc.target)
}

/// The free space of a disc of radius `radius` among static polygons and
/// optional bounds `[x_min, y_min, x_max, y_max]`.
#[derive(Debug, Clone)]
pub struct FreeSpace {
    polygons: Vec<Polygon>,
    bounds: Option<[f64; 4]>,
    radius: f64,
}

/// A graph node: a chain node around a convex vertex, with its two
/// neighbours along the inflated boundary (for the tangency test).
#[derive(Debug, Clone, Copy)]
struct Node {
    p: Vec2,
    /// `None` for the start and the target (every direction is allowed).
    neighbours: Option<(Vec2, Vec2)>,
}

#[derive(Debug, PartialEq)]
struct Open {
    f: f64,
    node: usize,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // Min-heap on f; ties by node index, so the search is deterministic.
        other.f.total_cmp(&self.f).then_with(|| other.node.cmp(&self.node))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

fn sub(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] - b[0], a[1] - b[1]]
}

fn cross(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn dist(a: Vec2, b: Vec2) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Do the closed segments `ab` and `cd` intersect (touching included)?
fn segments_intersect(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> bool {
    let d1 = cross(sub(b, a), sub(c, a));
    let d2 = cross(sub(b, a), sub(d, a));
    let d3 = cross(sub(d, c), sub(a, c));
    let d4 = cross(sub(d, c), sub(b, c));
    ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
}

/// Distance between the segments `ab` and `cd` (0 if they cross).
pub fn segment_distance(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

/// Twice the signed area (positive for counter-clockwise vertices).
fn signed_area2(v: &[Vec2]) -> f64 {
    let n = v.len();
    (0..n).map(|i| cross(v[i], v[(i + 1) % n])).sum()
}

impl FreeSpace {
    /// The free space of a disc of radius `radius`.
    pub fn new(polygons: Vec<Polygon>, bounds: Option<[f64; 4]>, radius: f64) -> FreeSpace {
        FreeSpace { polygons, bounds, radius }
    }

    /// Is the disc centred at `p` free: inside the bounds by `radius`,
    /// outside every polygon and at least `radius` from every edge?
    pub fn point_free(&self, p: Vec2) -> bool {
        self.point_clearance(p) >= self.radius
    }

    /// Distance from `p` to the nearest obstacle edge or bound, 0 inside an
    /// obstacle or outside the bounds. Obstacles farther than the disc are
    /// skipped by their bounding boxes, so the value is exact only up to
    /// `radius` (anything larger reads as at least `radius`).
    pub fn point_clearance(&self, p: Vec2) -> f64 {
        let r = self.radius;
        let mut best = f64::INFINITY;
        if let Some([x0, y0, x1, y1]) = self.bounds {
            best = (p[0] - x0).min(x1 - p[0]).min(p[1] - y0).min(y1 - p[1]).max(0.0);
        }
        for poly in &self.polygons {
            let b = &poly.aabb;
            if p[0] < b.mins.x - r
                || p[0] > b.maxs.x + r
                || p[1] < b.mins.y - r
                || p[1] > b.maxs.y + r
            {
                continue;
            }
            if poly.contains(p) {
                return 0.0;
            }
            best = best.min(poly.boundary_distance(p));
        }
        best
    }

    /// Is the segment `ab` free for the disc? Both ends must be free; the
    /// segment must stay at least `radius` from every edge (then it crosses
    /// no boundary, so it stays outside every polygon, and inside the
    /// convex bounds).
    pub fn segment_free(&self, a: Vec2, b: Vec2) -> bool {
        self.point_free(a) && self.point_free(b) && self.segment_clear(a, b)
    }

    /// The edge part of [`FreeSpace::segment_free`], for ends known free.
    fn segment_clear(&self, a: Vec2, b: Vec2) -> bool {
        let r = self.radius;
        let (lo, hi) =
            ([a[0].min(b[0]) - r, a[1].min(b[1]) - r], [a[0].max(b[0]) + r, a[1].max(b[1]) + r]);
        self.polygons.iter().all(|poly| {
            let bb = &poly.aabb;
            if bb.maxs.x < lo[0] || bb.mins.x > hi[0] || bb.maxs.y < lo[1] || bb.mins.y > hi[1] {
                return true;
            }
            poly.edges().all(|(c, d)| segment_distance(a, b, c, d) >= r)
        })
    }

    /// The chain nodes around every convex vertex (free ones only).
    fn chain_nodes(&self) -> Vec<Node> {
        let r = self.radius;
        let step = ARC_STEP_DEG.to_radians();
        // One radius for every chain, the circumscribing one for the widest
        // step, and a hair more so that the chains' own edges pass the exact
        // clearance test. (Equal radii put the end nodes of two chains on a
        // common edge's offset line exactly parallel to the edge, which the
        // tangency test needs.)
        let rho = r / (0.5 * step).cos() * (1.0 + 1e-7);
        let mut out = Vec::new();
        for poly in &self.polygons {
            // Repeated vertices carry no edge: drop them (with the wrap).
            let mut v: Vec<Vec2> = Vec::with_capacity(poly.vertices.len());
            for &p in &poly.vertices {
                if v.last() != Some(&p) {
                    v.push(p);
                }
            }
            while v.len() > 1 && v.first() == v.last() {
                v.pop();
            }
            let n = v.len();
            if n == 1 {
                // A point obstacle: a full circle of nodes.
                let m = (std::f64::consts::TAU / step).ceil() as usize;
                let at = |j: usize| {
                    let a = std::f64::consts::TAU * (j % m) as f64 / m as f64;
                    [v[0][0] + rho * a.cos(), v[0][1] + rho * a.sin()]
                };
                for j in 0..m {
                    let pt = at(j);
                    if self.point_free(pt) {
                        out.push(Node { p: pt, neighbours: Some((at(j + m - 1), at(j + 1))) });
                    }
                }
                continue;
            }
            let orient = if signed_area2(&v) >= 0.0 { 1.0 } else { -1.0 };
            for i in 0..n {
                let (p, c, q) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
                let (e1, e2) = (sub(c, p), sub(q, c));
                let (l1, l2) = (e1[0].hypot(e1[1]), e2[0].hypot(e2[1]));
                let (u1, u2) = ([e1[0] / l1, e1[1] / l1], [e2[0] / l2, e2[1] / l2]);
                // Exterior (turning) angle, positive at a convex vertex; an
                // exact spike (a segment's end, cross = ±0) turns by +π.
                let phi = (orient * cross(u1, u2) + 0.0).atan2(u1[0] * u2[0] + u1[1] * u2[1]);
                if phi <= 1e-9 {
                    continue; // reflex or straight: the free boundary has no arc here
                }
                // Outward normal of the incoming edge: right of it for a CCW polygon.
                let a1 = (-orient * u1[0]).atan2(orient * u1[1]);
                let m = (phi / step).ceil().max(1.0) as usize;
                let dphi = phi / m as f64;
                let at = |j: f64| {
                    let a = a1 + orient * j * dphi;
                    [c[0] + rho * a.cos(), c[1] + rho * a.sin()]
                };
                for j in 0..=m {
                    let pt = at(j as f64);
                    let prev = if j == 0 { sub(pt, u1) } else { at(j as f64 - 1.0) };
                    let next =
                        if j == m { [pt[0] + u2[0], pt[1] + u2[1]] } else { at(j as f64 + 1.0) };
                    if self.point_free(pt) {
                        out.push(Node { p: pt, neighbours: Some((prev, next)) });
                    }
                }
            }
        }
        out
    }

    /// The shortest path for the disc from `start` to `target`, or `None`
    /// (also when the start or the target itself is not free).
    pub fn shortest_path(&self, start: Vec2, target: Vec2) -> Option<Plan> {
        self.search(start, target, true)
    }

    /// [`FreeSpace::shortest_path`] without the tangency pruning: every
    /// pair of nodes is a candidate edge. Slower; the tests compare the two.
    pub fn shortest_path_unpruned(&self, start: Vec2, target: Vec2) -> Option<Plan> {
        self.search(start, target, false)
    }

    fn search(&self, start: Vec2, target: Vec2, prune: bool) -> Option<Plan> {
        if !self.point_free(start) || !self.point_free(target) {
            return None;
        }
        if self.segment_free(start, target) {
            return Some(Plan { length_m: dist(start, target), waypoints: vec![start, target] });
        }
        let mut nodes =
            vec![Node { p: start, neighbours: None }, Node { p: target, neighbours: None }];
        nodes.extend(self.chain_nodes());
        let slack = ARC_STEP_DEG.to_radians().sin();
        let tangent = |node: &Node, other: Vec2| match node.neighbours {
            None => true,
            Some((a, b)) => {
                let d = sub(other, node.p);
                let (pa, pb) = (sub(a, node.p), sub(b, node.p));
                let ld = d[0].hypot(d[1]);
                // Sines of the angles from the segment to both neighbours.
                let s1 = cross(d, pa) / (ld * pa[0].hypot(pa[1]));
                let s2 = cross(d, pb) / (ld * pb[0].hypot(pb[1]));
                // Same side, or within one chain step of it: the segment
                // supports the chain here, or cuts into the radius-ρ chain
                // by less than a step, which the radius-r free space may
                // still allow (between two obstacles a gap can admit the
                // r-disc and not the ρ-chain; the exact test decides).
                s1 * s2 >= 0.0 || s1.abs().min(s2.abs()) < slack
            }
        };
        let n = nodes.len();
        let mut g = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let mut closed = vec![false; n];
        let mut heap = BinaryHeap::new();
        g[0] = 0.0;
        heap.push(Open { f: dist(start, target), node: 0 });
        while let Some(Open { node: u, .. }) = heap.pop() {
            if closed[u] {
                continue;
            }
            closed[u] = true;
            if u == 1 {
                let mut waypoints = vec![target];
                let mut k = 1;
                while k != 0 {
                    k = parent[k];
                    waypoints.push(nodes[k].p);
                }
                waypoints.reverse();
                return Some(Plan { length_m: g[1], waypoints });
            }
            let pu = nodes[u].p;
            for v in 1..n {
                if closed[v] {
                    continue;
                }
                let pv = nodes[v].p;
                let cand = g[u] + dist(pu, pv);
                if cand >= g[v] {
                    continue;
                }
                // Edges to or from the start and the target are exempt: either
                // may lie within ρ of a vertex, inside the chain's polygon but
                // in free space, where no chain node sees it tangentially.
                let ends = u < 2 || v < 2;
                if prune && !ends && !(tangent(&nodes[u], pv) && tangent(&nodes[v], pu)) {
                    continue;
                }
                // Every node is free (start and target checked above, chain
                // nodes when built): only the edges remain to test.
                if self.segment_clear(pu, pv) {
                    g[v] = cand;
                    parent[v] = u;
                    heap.push(Open { f: cand + dist(pv, target), node: v });
                }
            }
        }
        None
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
        Polygon::new(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]).unwrap()
    }

    const R: f64 = 0.3;

    #[test]
    fn open_field_is_the_straight_line() {
        // Start (0, 0), target (3, 4): 5 m, nothing in the way.
        let fs = FreeSpace::new(vec![rect(5.0, 5.0, 6.0, 6.0)], Some([-1.0, -1.0, 7.0, 7.0]), R);
        let p = fs.shortest_path([0.0, 0.0], [3.0, 4.0]).unwrap();
        assert!((p.length_m - 5.0).abs() < 1e-12);
        assert_eq!(p.waypoints.len(), 2);
    }

    /// The tangent path around one square, computed by hand.
    ///
    /// Square [−a, a]², start S = (−D, 0), target T = (D, 0), disc radius r.
    /// By symmetry the path goes over the top: from S tangent to the circle
    /// of radius r round the corner C = (−a, a), along the top offset line
    /// y = a + r from x = −a to x = a, and down symmetrically. With
    /// s = |SC| = √((D−a)² + a²), the tangent is t = √(s² − r²); the tangent
    /// leaves S at β + γ above the x axis, β = atan2(a, D − a) (direction of
    /// SC), γ = asin(r/s) (the circle is to the right of the path), and the
    /// arc turns it back to 0: arc r(β + γ). Total L = 2(t + r(β + γ)) + 2a.
    /// a = 0.5, D = 3, r = 0.3: s = √6.5 = 2.549510, t = √6.41 = 2.531798,
    /// β = atan(0.2) = 0.197396, γ = asin(0.117670) = 0.117943,
    /// L = 2(2.531798 + 0.3·0.315339) + 1 = 6.252799.
    #[test]
    fn single_square_gives_the_hand_computed_tangent_path() {
        let (a, d, r) = (0.5_f64, 3.0_f64, R);
        let s = ((d - a).powi(2) + a * a).sqrt();
        let t = (s * s - r * r).sqrt();
        let beta = a.atan2(d - a);
        let gamma = (r / s).asin();
        let exact = 2.0 * (t + r * (beta + gamma)) + 2.0 * a;
        assert!((exact - 6.252799).abs() < 1e-6, "{exact}");
        let fs = FreeSpace::new(vec![rect(-a, -a, a, a)], None, r);
        let p = fs.shortest_path([-d, 0.0], [d, 0.0]).unwrap();
        // Upper bound, within (ρ − r)·Φ: Φ = 2(β + γ) = 0.63 rad,
        // ρ − r = 0.3·(sec 3.75° − 1) = 0.65 mm, so within 0.5 mm.
        assert!(p.length_m >= exact - 1e-9, "{} < {exact}", p.length_m);
        assert!(p.length_m - exact < 5e-4, "{} vs {exact}", p.length_m);
        // The path is over the top or the bottom, never through the square.
        assert!(p.waypoints.iter().all(|w| w[1].abs() >= a + r - 1e-9 || w[0].abs() > a));
    }

    #[test]
    fn a_blocked_world_has_no_path() {
        // A wall across the whole bounded field.
        let fs = FreeSpace::new(vec![rect(1.0, -3.0, 1.2, 3.0)], Some([-2.0, -2.0, 4.0, 2.0]), R);
        assert!(fs.shortest_path([0.0, 0.0], [3.0, 0.0]).is_none());
        // A gap of 0.55 m < 2r = 0.6 m in it: still blocked for the disc.
        let fs = FreeSpace::new(
            vec![rect(1.0, -3.0, 1.2, -0.275), rect(1.0, 0.275, 1.2, 3.0)],
            Some([-2.0, -2.0, 4.0, 2.0]),
            R,
        );
        assert!(fs.shortest_path([0.0, 0.0], [3.0, 0.0]).is_none());
        // A gap of 0.65 m > 0.6 m: passable, and the path is the straight line.
        let fs = FreeSpace::new(
            vec![rect(1.0, -3.0, 1.2, -0.325), rect(1.0, 0.325, 1.2, 3.0)],
            Some([-2.0, -2.0, 4.0, 2.0]),
            R,
        );
        let p = fs.shortest_path([0.0, 0.0], [3.0, 0.0]).unwrap();
        assert!((p.length_m - 3.0).abs() < 1e-12);
        // A target inside an obstacle, or too near a bound: None.
        let fs = FreeSpace::new(vec![rect(1.0, -1.0, 2.0, 1.0)], Some([-2.0, -2.0, 4.0, 2.0]), R);
        assert!(fs.shortest_path([0.0, 0.0], [1.5, 0.0]).is_none());
        assert!(fs.shortest_path([0.0, 0.0], [3.9, 1.9]).is_none());
    }

    #[test]
    fn wall_with_a_far_gap_goes_through_the_gap_corners() {
        // Wall x ∈ [1, 1.2] from y = −3 (the bound) to 1: the path must go
        // round the wall's top end. Start (0, 0), target (2.2, 0). As above,
        // with the corners (1, 1) and (1.2, 1): s = √2, t = √(2 − 0.09) =
        // 1.382027, β = π/4, γ = asin(0.3/√2) = 0.213756; the top line from
        // x = 1 to 1.2 (0.2 m); then the mirror image.
        // L = 2(1.382027 + 0.3(π/4 + 0.213756)) + 0.2 = 3.563548.
        let (s, r) = (2f64.sqrt(), R);
        let exact = 2.0
            * ((s * s - r * r).sqrt() + r * (std::f64::consts::FRAC_PI_4 + (r / s).asin()))
            + 0.2;
        assert!((exact - 3.563548).abs() < 1e-6, "{exact}");
        let fs = FreeSpace::new(vec![rect(1.0, -3.0, 1.2, 1.0)], Some([-3.0, -3.0, 5.0, 3.0]), r);
        let p = fs.shortest_path([0.0, 0.0], [2.2, 0.0]).unwrap();
        assert!(
            p.length_m >= exact - 1e-9 && p.length_m - exact < 1e-3,
            "{} vs {exact}",
            p.length_m
        );
    }

    #[test]
    fn segment_distance_cases() {
        // Crossing: 0. Parallel 1 apart: 1. End to interior: 0.5.
        assert_eq!(segment_distance([0.0, -1.0], [0.0, 1.0], [-1.0, 0.0], [1.0, 0.0]), 0.0);
        assert!(
            (segment_distance([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]) - 1.0).abs() < 1e-12
        );
        assert!(
            (segment_distance([0.5, 0.5], [0.5, 2.0], [0.0, 0.0], [1.0, 0.0]) - 0.5).abs() < 1e-12
        );
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod pruning {
    use super::*;
    use crate::scenario::Scenario;

    /// The tangency pruning must not lose the shortest path: the paper
    /// scenes' lengths with and without it agree.
    #[test]
    fn pruning_loses_nothing_on_the_paper_scenes() {
        for (file, text) in crate::families::paper::SCENES {
            let sc = Scenario::from_str_at(text, file.as_ref()).unwrap();
            let polys =
                sc.obstacles.iter().filter_map(|o| Polygon::new(o.vertices.clone())).collect();
            let fs = FreeSpace::new(polys, sc.bounds, robot_radius(&sc.robot));
            let s = [sc.start.x, sc.start.y];
            let a = fs.shortest_path(s, sc.target).unwrap();
            let b = fs.shortest_path_unpruned(s, sc.target).unwrap();
            assert!(
                (a.length_m - b.length_m).abs() < 1e-9,
                "{file}: {} vs {}",
                a.length_m,
                b.length_m
            );
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod properties {
    use super::*;
    use proptest::prelude::*;

    fn triangle() -> impl Strategy<Value = Vec<Vec2>> {
        (0.0..6.0f64, 0.0..4.0f64, prop::collection::vec((-0.8..0.8f64, -0.8..0.8f64), 3))
            .prop_map(|(x, y, d)| d.into_iter().map(|(a, b)| [x + a, y + b]).collect())
    }

    fn clearance(polys: &[Polygon], p: Vec2) -> f64 {
        polys
            .iter()
            .map(|q| if q.contains(p) { 0.0 } else { q.boundary_distance(p) })
            .fold(f64::INFINITY, f64::min)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

        /// On random triangles (overlapping, degenerate or not): no panic;
        /// a returned path keeps the disc clear (sampled every 1 cm, by the
        /// polygons' own distance and containment) and is at least the
        /// straight line; pruning never turns a solvable scene unsolvable
        /// and never shortens the path.
        #[test]
        fn paths_are_clear_and_pruning_is_safe(
            tris in prop::collection::vec(triangle(), 0..6),
            s in (-0.5..6.5f64, -0.5..4.5f64),
            t in (-0.5..6.5f64, -0.5..4.5f64),
        ) {
            let polys: Vec<Polygon> = tris.into_iter().filter_map(Polygon::new).collect();
            let fs = FreeSpace::new(polys.clone(), Some([-1.0, -1.0, 7.0, 5.0]), 0.3);
            let (s, t) = ([s.0, s.1], [t.0, t.1]);
            let a = fs.shortest_path(s, t);
            let b = fs.shortest_path_unpruned(s, t);
            prop_assert_eq!(a.is_some(), b.is_some());
            if let (Some(a), Some(b)) = (a, b) {
                prop_assert!(b.length_m <= a.length_m + 1e-9);
                prop_assert!(a.length_m - b.length_m < 1e-3);
                prop_assert!(a.length_m >= dist(s, t) - 1e-9);
                for w in a.waypoints.windows(2) {
                    let k = (dist(w[0], w[1]) / 0.01).ceil().max(1.0) as usize;
                    for i in 0..=k {
                        let f = i as f64 / k as f64;
                        let p = [w[0][0] + f * (w[1][0] - w[0][0]), w[0][1] + f * (w[1][1] - w[0][1])];
                        prop_assert!(clearance(&polys, p) >= 0.3 - 1e-9, "{:?}", p);
                    }
                }
            }
        }
    }
}

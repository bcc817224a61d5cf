//! The omniscient feasibility oracle (issue 8): given the static obstacles
//! and every mover's exact pose as a function of time, can the target be
//! reached (within the scenario's tolerance) before the time limit? Two
//! space-time reachability sweeps on a bitset grid ([`grid`]) answer it.
//!
//! **[`relaxed`]: an upper bound on any navigator of our robot.** Every
//! constraint of the simulator ([`crate::sim`]) is loosened, so every
//! episode the real robot can succeed on is feasible here, whatever its
//! navigator:
//! - body: the disc inscribed in the footprint, radius `½·min(length,
//!   width)` = 0.215 m. The footprint is centred on the axle, so the disc
//!   lies inside the rectangle at every heading: a collision-free
//!   rectangle means a collision-free disc;
//! - motion: holonomic, any direction at up to the robot's top speed
//!   `v = max_wheel_speed` (1.2 m/s, both wheels at the limit), with
//!   waiting allowed, and no turning;
//! - collisions are tested only where the simulator tests them: at the
//!   poses after each control period `dt`, against the movers where
//!   [`World::set_time`] puts them at that time (the simulator's own mover
//!   code); the target counts as reached at those times too;
//! - the grid: a cell (side `h`, half-diagonal `e = h/√2`) is free at step
//!   `k` when the disc of radius `0.215 − e` at its centre is clear; a
//!   clear robot disc anywhere in the cell implies that. The reachable set
//!   follows `R_{k+1} = dilate(R_k, v·dt + 2e) ∩ free(k+1)`: the true
//!   positions `p_k, p_{k+1}` are within `e` of their cells' centres and
//!   within `v·dt` of each other. `R_0` is the cells within `e` of the
//!   start, the goal the cells within `tolerance + e` of the target.
//!
//! By induction the cell of the true position at step `k` is in `R_k`, so
//! "infeasible" here means no navigator of the robot can succeed. The
//! earliest arrival time is a lower bound of any navigator's.
//!
//! **[`conservative`]: what a holonomic omniscient agent surely can do.**
//! Not a bound on our robot (which cannot move sideways): an agent of the
//! footprint's circumscribed disc (0.334 m, [`robot_radius`]) plus
//! [`OracleConfig::margin_m`], moving holonomically at up to `v` in
//! continuous time and never touching anything on the way (not only at the
//! step times). It moves between cell centres in `n = ⌊v·dt/(h√2)⌋`
//! sub-steps per period, each at most `ρ = v·dt/n` long (so `ρ ≥ h√2`); a
//! point of a sub-step's segment is within `ρ/2` of one end, so the ends'
//! cells are required clear by `R + ρ/2`. Within a period a mover of speed
//! `s` stays within `s·dt/2` of its position at mid-period (its path is
//! run at constant speed), so movers are tested there with `s·dt/2` more.
//! The first sub-step goes from the start to its cell's centre (at most
//! `h/√2 ≤ ρ/2`). The target counts as reached when a cell centre is within
//! the tolerance at the end of a period. Every success of it is a
//! continuous-time collision-free plan for the circumscribed disc (and so
//! for the rectangle at any heading), so its rate is a lower bound of what
//! a holonomic omniscient agent of the robot's shape and speed achieves;
//! its success implies the relaxed one's (same motion, larger body,
//! tighter goal).
//!
//! **Cost.** Memory and time grow with the grid's cells (a 12 × 9 m field
//! at 5 cm is 43,200 cells, 720 words), times the steps until arrival:
//! meant for scenes of the families' size, not for arbitrary bounds.

pub mod command;
pub mod grid;

use crate::geometry::Vec2;
use crate::planner::robot_radius;
use crate::robot::RobotParams;
use crate::scenario::Scenario;
use crate::world::{MovingObstacle, World};
use grid::{BitGrid, Frame};
use serde::Serialize;
use std::f64::consts::SQRT_2;

/// Default cell side, metres.
pub const DEFAULT_CELL_M: f64 = 0.05;

/// Default clearance the conservative agent keeps beyond the circumscribed
/// disc, metres.
pub const DEFAULT_MARGIN_M: f64 = 0.02;

/// Padding around everything when a scene has no bounds, metres. The
/// sweep cannot leave the grid, so on an unbounded scene whose obstacles do
/// not enclose the robot the relaxed verdict is exact only for paths that
/// stay within this much of the scene (the procedural families are walled
/// or enclosed by their walls).
pub const UNBOUNDED_PAD_M: f64 = 1.0;

/// The grid, the conservative agent's margin and the speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OracleConfig {
    /// Cell side `h`, metres.
    pub cell_m: f64,
    /// The conservative agent's margin beyond the circumscribed disc, metres.
    pub margin_m: f64,
    /// Top speed `v`, m/s; `None`: the robot's (`max_wheel_speed`). A lower
    /// cap makes the relaxed verdict a bound only on navigators that never
    /// drive faster.
    pub speed_mps: Option<f64>,
}

impl Default for OracleConfig {
    fn default() -> Self {
        OracleConfig { cell_m: DEFAULT_CELL_M, margin_m: DEFAULT_MARGIN_M, speed_mps: None }
    }
}

impl OracleConfig {
    /// The top speed `v` for `robot`, m/s.
    pub fn speed(&self, robot: &RobotParams) -> f64 {
        self.speed_mps.unwrap_or(robot.max_wheel_speed)
    }
}

/// The answer of one sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Verdict {
    /// The target can be reached before the time limit.
    pub feasible: bool,
    /// The earliest step time at which it is reached, seconds.
    pub arrival_s: Option<f64>,
}

impl Verdict {
    fn at(t: f64) -> Verdict {
        Verdict { feasible: true, arrival_s: Some(t) }
    }

    const NEVER: Verdict = Verdict { feasible: false, arrival_s: None };
}

/// Both sweeps of one scenario.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Assessment {
    /// The relaxation: an upper bound on any navigator of the robot.
    pub relaxed: Verdict,
    /// The holonomic circumscribed-disc agent: not a bound on the robot.
    pub conservative: Verdict,
    /// The same agent on the scene without its movers: where it fails, the
    /// static part is too narrow for its body, whatever the movers do.
    pub conservative_static: Verdict,
}

/// Both sweeps, and the conservative one without the movers.
pub fn assess(sc: &Scenario, cfg: &OracleConfig) -> Assessment {
    let conservative_static = if sc.moving.is_empty() {
        conservative(sc, cfg)
    } else {
        conservative(&Scenario { moving: Vec::new(), ..sc.clone() }, cfg)
    };
    Assessment {
        relaxed: relaxed(sc, cfg),
        conservative: conservative(sc, cfg),
        conservative_static,
    }
}

/// The radius of the disc inscribed in the footprint: half its smaller side.
///
/// ```
/// use nav_robot::{oracle::inscribed_radius, robot::RobotParams};
/// assert_eq!(inscribed_radius(&RobotParams::default()), 0.215);
/// ```
pub fn inscribed_radius(robot: &RobotParams) -> f64 {
    0.5 * robot.length.min(robot.width)
}

/// The end times `k·dt` of the simulator's control periods, in order: a
/// period runs while `t + 1e-9 < time_limit` ([`crate::sim::Sim::done`]),
/// with `t` computed as the simulator does (`steps as f64 * dt`).
fn step_times(sc: &Scenario) -> impl Iterator<Item = f64> + '_ {
    (1u64..)
        .take_while(|&k| (k - 1) as f64 * sc.dt + 1e-9 < sc.time_limit)
        .map(|k| k as f64 * sc.dt)
}

/// The grid over the scene: its bounds, else everything (static vertices,
/// start, target, mover waypoints) padded by [`UNBOUNDED_PAD_M`].
fn frame_of(sc: &Scenario, world: &World, cell: f64) -> Frame {
    let (lo, hi) = match sc.bounds {
        Some([x0, y0, x1, y1]) => ([x0, y0], [x1, y1]),
        None => {
            let mut lo = [sc.start.x.min(sc.target[0]), sc.start.y.min(sc.target[1])];
            let mut hi = [sc.start.x.max(sc.target[0]), sc.start.y.max(sc.target[1])];
            let statics = world.statics.iter().flat_map(|o| o.polygon.vertices.iter());
            let movers = world.movers.iter().flat_map(|m| m.waypoints.iter());
            for p in statics.chain(movers) {
                lo = [lo[0].min(p[0]), lo[1].min(p[1])];
                hi = [hi[0].max(p[0]), hi[1].max(p[1])];
            }
            let pad = UNBOUNDED_PAD_M;
            ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad])
        }
    };
    let n = |a: f64, b: f64| (((b - a) / cell).ceil() as usize).max(1);
    Frame { origin: lo, cell, nx: n(lo[0], hi[0]), ny: n(lo[1], hi[1]) }
}

/// The cells whose centres are farther than `radius` from every static
/// obstacle (bounds included, as the world's walls).
fn static_free(frame: &Frame, world: &World, radius: f64) -> BitGrid {
    let mut g = frame.empty();
    for o in &world.statics {
        frame.mark_near_polygon(&mut g, &o.polygon.vertices, [0.0, 0.0], radius);
    }
    g.invert();
    g
}

/// Marks into `out` (cleared first) the cells within `radius(mover)` of a
/// mover, at the positions `world` holds.
fn mark_movers(
    frame: &Frame,
    world: &World,
    radius: impl Fn(&MovingObstacle) -> f64,
    out: &mut BitGrid,
) {
    out.clear();
    for (m, &off) in world.movers.iter().zip(world.mover_offsets()) {
        frame.mark_near_polygon(out, &m.shape.polygon.vertices, off, radius(m));
    }
}

fn start_of(sc: &Scenario) -> Vec2 {
    [sc.start.x, sc.start.y]
}

/// Below every exact boundary: the relaxation frees cells whose disc only
/// touches an obstacle (the simulator counts touching as a collision).
const TOUCH: f64 = 1e-9;

/// The relaxed sweep (module docs): an upper bound on the robot.
pub fn relaxed(sc: &Scenario, cfg: &OracleConfig) -> Verdict {
    let mut world = sc.world();
    let h = cfg.cell_m;
    let e = h / SQRT_2;
    let r = (inscribed_radius(&sc.robot) - e - TOUCH).max(0.0);
    let frame = frame_of(sc, &world, h);
    let free = static_free(&frame, &world, r);
    let goal = frame.disc(sc.target, (sc.tolerance + e) * (1.0 + 1e-9), true);
    // Within e of the start, by more than rounding: a start on a cell
    // corner is e from four centres.
    let mut reach = frame.disc(start_of(sc), e * (1.0 + 1e-9), false);
    let (i0, j0) = frame.nearest(start_of(sc));
    reach.set(i0, j0);
    if reach.intersects(&goal) {
        return Verdict::at(0.0);
    }
    let step_cells = (cfg.speed(&sc.robot) * sc.dt + 2.0 * e) / h * (1.0 + 1e-12);
    let mut movers = frame.empty();
    for t in step_times(sc) {
        world.set_time(t);
        mark_movers(&frame, &world, |_| r, &mut movers);
        reach = reach.dilate_disc(step_cells);
        reach.and_assign(&free);
        reach.and_not_assign(&movers);
        if reach.intersects(&goal) {
            return Verdict::at(t);
        }
        if reach.is_empty() {
            return Verdict::NEVER;
        }
    }
    Verdict::NEVER
}

/// Sub-steps per control period of the conservative agent and their
/// length: `n = ⌊v·dt/(h√2)⌋` (at least 1), `ρ = v·dt/n`.
pub fn conservative_substeps(speed: f64, dt: f64, cell: f64) -> (usize, f64) {
    let reach = speed * dt;
    let n = ((reach / (cell * SQRT_2)).floor() as usize).max(1);
    (n, reach / n as f64)
}

/// The conservative sweep (module docs): a holonomic agent of the
/// circumscribed disc plus the margin, collision-free in continuous time.
pub fn conservative(sc: &Scenario, cfg: &OracleConfig) -> Verdict {
    let start = start_of(sc);
    if (start[0] - sc.target[0]).hypot(start[1] - sc.target[1]) < sc.tolerance {
        return Verdict::at(0.0);
    }
    let mut world = sc.world();
    let h = cfg.cell_m;
    let (n, rho) = conservative_substeps(cfg.speed(&sc.robot), sc.dt, h);
    // With ρ < h√2 the first move (start → its cell's centre, up to h/√2)
    // is not covered by ρ/2: no motion is certified.
    if rho < h * SQRT_2 {
        return Verdict::NEVER;
    }
    let body = robot_radius(&sc.robot) + cfg.margin_m + 0.5 * rho;
    let frame = frame_of(sc, &world, h);
    let free = static_free(&frame, &world, body);
    let goal = frame.disc(sc.target, sc.tolerance, true);
    let (i0, j0) = frame.nearest(start);
    let mut first = frame.empty();
    first.set(i0, j0);
    let mut reach = frame.empty();
    let mut window = frame.empty();
    let mut movers = frame.empty();
    for (k, t) in step_times(sc).enumerate() {
        world.set_time(t - 0.5 * sc.dt);
        mark_movers(&frame, &world, |m| body + 0.5 * m.speed.abs() * sc.dt, &mut movers);
        window.clone_from(&free);
        window.and_not_assign(&movers);
        for j in 0..n {
            if k == 0 && j == 0 {
                reach.clone_from(&first);
            } else {
                reach.and_assign(&window);
                reach = reach.dilate_disc(rho / h);
            }
            reach.and_assign(&window);
        }
        if reach.intersects(&goal) {
            return Verdict::at(t);
        }
        if reach.is_empty() {
            return Verdict::NEVER;
        }
    }
    Verdict::NEVER
}

//! `fuzzy-route`: the paper's FLC-RT and FLC-RO, steering along a route that
//! the navigator plans on its own memory of sonar echoes.
//!
//! The paper's navigator (Fig. 4) is purely reactive: FLC-RT toward the
//! target, FLC-RO away from the nearest obstacle. Reactive switching loops in
//! cul-de-sacs and detours far in clutter. This navigator keeps the two
//! controllers as its core and gives them a better target:
//!
//! 1. **Memory** ([`echo_map`]): every echo nearer than `map_range` is
//!    written into a grid in the world frame, on the points of its arc that
//!    the scan's free space does not explain away; readings that pass
//!    through a cell remove evidence, so a mover's trace fades.
//! 2. **Route** ([`plan`]): the shortest path through cells no echo blocks,
//!    unknown space counting as free (the freespace assumption), replanned
//!    every few steps. In a static world each replanning either reaches the
//!    target or has learnt a blocked cell, so the escape from a cul-de-sac
//!    terminates.
//! 3. **Tracking**: FLC-RT on (remaining route length, clockwise bearing of a
//!    waypoint `lookahead` ahead on the route). Two behaviour specs blend
//!    the rest in by weights, after Saffiotti's context-dependent blending:
//!    `specs/route_blend.fzl` weighs FLC-RO in as an obstacle comes close in
//!    front and sets the forward speed from the room ahead and a closing
//!    mover (an echo that closes faster than the robot's own motion
//!    explains; the spec's rules ignore it today: stopping for a mover was
//!    measured to get the robot hit more often); `specs/route_turn.fzl` blends in a turn on the spot as the
//!    waypoint comes off the heading (Table 1 has no negative speeds, so
//!    FLC-RT alone circles a target behind it), backing off first when the
//!    front is near.
//! 4. **Guard** ([`guard`]): every command's footprint is swept over one
//!    period against the recent echoes that no reading has seen past since
//!    ([`recall`]) and replaced by a safe fallback when it would touch one;
//!    reversing only into the robot's own trail.
//! 5. **Progress** ([`progress`]): no new ground and no nearer approach for
//!    `give_up_time`, or no route left: the navigator gives up (the outcome
//!    `gave-up`).
//! 6. **Giving way** ([`give_way`], off unless a forecast is set): the
//!    command is rolled out against a forecast of the movers and replaced
//!    by the admissible alternative that meets them latest. The forecast
//!    is the sonar's moving echoes ([`tracks`], `give_way`) or, as
//!    diagnostics, the movers' true paths or states ([`truth`]).

mod config;
pub mod echo_map;
pub mod give_way;
pub mod guard;
pub mod plan;
pub mod progress;
pub mod recall;
pub mod tracks;
pub mod truth;
pub mod wedge;

pub use config::{RouteConfig, SettingOutOfRange, TrackVelocity};

use super::fuzzy::{NavigatorConfig, govern};
use super::map_view::MapView;
use super::{
    Command, Label, LegendEntry, Navigator, NavigatorEntry, NavigatorError, NavigatorFactory,
    Observation, Rgb, cone_offsets, front_min, target_errors,
};
use crate::controllers::{Controllers, LoadedChoice, WheelController};
use crate::geometry::{Vec2, wrap_angle};
use crate::scenario::Scenario;
use echo_map::EchoMap;
use plan::{Route, Search, dist, line_of_sight};

/// `fuzzy-route` in the registry.
pub const ROUTE: NavigatorEntry = NavigatorEntry {
    name: "fuzzy-route",
    summary: "FLC-RT/FLC-RO tracking a route planned on a memory of sonar echoes (freespace A*)",
    prepare: |o| {
        let loaded = o
            .controllers
            .load()
            .map_err(|source| NavigatorError::Controllers { navigator: "fuzzy-route", source })?;
        Ok(Box::new(RouteFactory { loaded, config: o.route }))
    },
};

/// Builds [`RouteNavigator`]s.
#[derive(Debug)]
pub struct RouteFactory {
    loaded: LoadedChoice,
    config: RouteConfig,
}

impl NavigatorFactory for RouteFactory {
    fn build(&self, scenario: &Scenario) -> Box<dyn Navigator> {
        let mut nav = RouteNavigator::new(
            self.config,
            &self.loaded,
            scenario.sonar.max_range,
            scenario.sonar.cone_deg,
        );
        if self.config.reads_scene() {
            // The perfect-sensing diagnostic reads the scene.
            nav.truth = Some(truth::Truth::of(scenario));
        }
        Box::new(nav)
    }

    fn describe(&self) -> String {
        format!("{} + echo-map route", self.loaded.source())
    }
}

/// Outputs of the behaviour specs within this of 0 or of their ends are
/// taken as exactly that (see [`RouteNavigator::step`]'s turning).
const SPEC_RESIDUE: f64 = 1e-3;

const TRACK: Rgb = [31, 119, 180];
const AVOID: Rgb = [214, 39, 40];
const TURN: Rgb = [44, 160, 44];
const WAIT: Rgb = [255, 127, 14];
const YIELD: Rgb = [148, 103, 189];

const LEGEND: &[LegendEntry] = &[
    LegendEntry { colour: TRACK, text: "path: FLC-RT along the route" },
    LegendEntry { colour: AVOID, text: "path: FLC-RO blended in" },
    LegendEntry { colour: TURN, text: "path: turning on the spot" },
    LegendEntry { colour: WAIT, text: "path: stopped by the guard / no route" },
    LegendEntry { colour: YIELD, text: "path: giving way to a mover" },
];

/// The route navigator.
pub struct RouteNavigator {
    config: RouteConfig,
    controllers: Controllers,
    /// `(d_front, closing) → (avoid, speed)` (specs/route_blend.fzl).
    blend: Box<dyn WheelController>,
    /// `(heading_error, d_front) → (spin, creep)` (specs/route_turn.fzl).
    turn: Box<dyn WheelController>,
    max_range: f64,
    /// Full beam width, radians.
    cone: f64,
    governor: NavigatorConfig,
    map: Option<EchoMap>,
    route: Option<Route>,
    /// A*'s buffers, reused by every replanning.
    search: Search,
    steps: usize,
    failures: usize,
    /// Readings of the last two steps and the forward speed commanded then.
    history: [(Vec<f64>, f64); 2],
    /// The headings of the last two steps.
    headings: [f64; 2],
    last_v: f64,
    /// The moving echoes of the last `track_memory` seconds.
    tracks: tracks::Tracks,
    /// This scan's echoes from where rays passed a moment ago.
    novel: Vec<tracks::MovingEcho>,
    /// Per sonar: its echo's arc lies on cells rays crossed within
    /// `track_turn_novel` scans, none occupied.
    arc_novel: Vec<bool>,
    /// Echo points of the last `guard_memory` seconds that no reading has
    /// seen past since, for the guard.
    recent: recall::Recall,
    /// Beam offsets the guard spreads each echo over.
    offsets: Vec<f64>,
    /// The guard's echo points this step (kept to reuse its allocation).
    guard_points: Vec<Vec2>,
    /// The movers' forecast over the give-way horizon (its buffers reused).
    horizon: give_way::Horizon,
    /// The robot's recent footprints (where it may back into).
    trail: guard::Trail,
    /// Ground covered and nearest approach, for giving up.
    progress: progress::Progress,
    /// Staying on one spot, for forgetting the map.
    wedge: wedge::Wedge,
    /// Fresh starts made so far (see [`RouteConfig::fresh_starts`]).
    fresh_starts: usize,
    /// Declared the target unreachable.
    gave_up: bool,
    /// The scene, for the perfect-sensing diagnostics
    /// ([`RouteConfig::reads_scene`]; `None` otherwise).
    truth: Option<truth::Truth>,
}

impl std::fmt::Debug for RouteNavigator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RouteNavigator")
            .field("config", &self.config)
            .field("controllers", &self.controllers)
            .field("steps", &self.steps)
            .finish_non_exhaustive()
    }
}

impl RouteNavigator {
    /// A navigator with an empty memory, driven by the controllers and
    /// behaviour specs of `loaded`.
    pub fn new(
        config: RouteConfig,
        loaded: &LoadedChoice,
        max_range: f64,
        cone_deg: f64,
    ) -> RouteNavigator {
        RouteNavigator {
            config,
            controllers: loaded.controllers(),
            blend: loaded.blend(),
            turn: loaded.turn(),
            max_range,
            cone: cone_deg.to_radians(),
            governor: NavigatorConfig::default(),
            map: None,
            route: None,
            search: Search::default(),
            steps: 0,
            failures: 0,
            history: [(Vec::new(), 0.0), (Vec::new(), 0.0)],
            headings: [0.0; 2],
            last_v: 0.0,
            tracks: tracks::Tracks::default(),
            novel: Vec::new(),
            arc_novel: Vec::new(),
            recent: recall::Recall::default(),
            offsets: cone_offsets(cone_deg, 3),
            guard_points: Vec::new(),
            horizon: give_way::Horizon::default(),
            trail: guard::Trail::default(),
            progress: progress::Progress::default(),
            wedge: wedge::Wedge::default(),
            fresh_starts: 0,
            gave_up: false,
            truth: None,
        }
    }

    /// The command the wheels get: `(r, l)`, or what giving way to a
    /// forecast of the movers sends instead ([`give_way::give_way`]), when
    /// its sweep over one period keeps `margin` from the recent echoes
    /// ([`guard::Sweep::guard`]), else a safe fallback, relabelled.
    fn guarded(
        &mut self,
        obs: &Observation<'_>,
        (r, l): (f64, f64),
        label: Label,
        margin: f64,
    ) -> Command {
        let c = self.config;
        if !c.guard_all {
            self.last_v = 0.5 * (r + l);
            return Command { v_r: r, v_l: l, label };
        }
        self.guard_points.clear();
        match &self.truth {
            Some(t) if c.oracle_guard => {
                self.guard_points.extend(t.near(obs.pose, c.guard_range, obs.t));
            }
            _ => self.guard_points.extend(self.recent.points()),
        }
        let sweep = guard::Sweep {
            robot: obs.robot,
            pose: obs.pose,
            dt: obs.dt,
            points: &self.guard_points,
            margin,
            escape: c.guard_escape,
        };
        let (mut r, mut l) = (r, l);
        let mut label = label;
        let tracked = self.truth.as_ref().map(|truth| truth::Tracked {
            truth,
            now: obs.t,
            from: obs.pose,
            fov: c.oracle_tracks_fov,
            range: c.oracle_tracks_range,
            velocity: c.oracle_tracks_velocity,
        });
        let forecast: Option<&dyn give_way::Forecast> = match (&self.truth, &tracked) {
            (Some(t), _) if c.oracle_movers => Some(t),
            (_, Some(k)) if c.oracle_tracks => Some(k),
            _ if c.give_way && !self.tracks.is_empty() => Some(&self.tracks),
            _ => None,
        };
        if let Some(t) = forecast {
            // Giving way to the movers' forecast, among the commands the
            // guard would send.
            let p = [obs.pose.x, obs.pose.y];
            let speed = c.dash_speed.max(c.turn_speed).max(0.5 * (r + l).abs());
            let reach = speed * c.give_way_horizon
                + 0.5 * obs.robot.length.hypot(obs.robot.width)
                + c.give_way_margin;
            self.horizon.fill(t, obs.t, c.give_way_horizon, p, reach);
            let (cmd, g) = give_way::give_way(
                &self.horizon,
                obs.robot,
                obs.pose,
                (r, l),
                &self.guard_points,
                c.give_way_margin,
                &give_way::Moves {
                    dash_speed: c.dash_speed,
                    turn_speed: c.turn_speed,
                    arc: c.give_way_arc,
                    arcs: c.give_way_arcs,
                },
                |cmd| sweep.admissible(cmd, |k| self.rear_clear(obs, k)),
            );
            if g == give_way::GaveWay::Replaced {
                (r, l) = cmd;
                label = Label { source: "give-way", mode: "give-way", colour: YIELD };
            }
        }
        let ((r, l), g) = sweep.guard((r, l), c.turn_speed, |cmd| self.rear_clear(obs, cmd));
        let label = match g {
            guard::Guarded::Kept => label,
            guard::Guarded::Replaced => Label { source: "guard", mode: "guard", colour: TURN },
            guard::Guarded::Stopped => Label { source: "guard", mode: "blocked", colour: WAIT },
        };
        self.last_v = 0.5 * (r + l);
        Command { v_r: r, v_l: l, label }
    }

    /// May `cmd` reverse? Only into the robot's own recent footprints, as
    /// nothing looks behind; with the perfect-sensing guard
    /// (`oracle_guard`) always, as the true outlines cover the rear and the
    /// guard sweeps the reverse against them.
    fn rear_clear(&self, obs: &Observation<'_>, cmd: (f64, f64)) -> bool {
        (self.config.oracle_guard && self.truth.is_some())
            || self.trail.covers_rear(obs.robot, obs.pose, cmd, obs.dt)
    }

    /// Whether the heading turned more than `track_max_turn` in either of
    /// the last two periods.
    fn turning(&self, obs: &Observation<'_>) -> bool {
        let turned = |a: f64, b: f64| wrap_angle(a - b).abs() > self.config.track_max_turn;
        let [h1, h2] = self.headings;
        turned(obs.pose.theta, h1) || turned(h1, h2)
    }

    fn remember(&mut self, obs: &Observation<'_>) {
        let c = self.config;
        let turning = self.turning(obs);
        let mut fresh = self.map.is_none();
        let map = self.map.get_or_insert_with(|| {
            let (p, t) = ([obs.pose.x, obs.pose.y], obs.target);
            let lo = [p[0].min(t[0]) - c.margin, p[1].min(t[1]) - c.margin];
            let hi = [p[0].max(t[0]) + c.margin, p[1].max(t[1]) + c.margin];
            EchoMap::new(lo, hi, c.cell, c.inflate, c.caution)
                .with_tight(c.tight, c.tight_cost)
                .with_firm_range(c.firm_range)
        });
        // The way to the target may lead far outside the box around start
        // and target (a winding corridor): within half the margin of an
        // edge the map grows to the margin around the robot, so that no
        // edge of the map ever stands in for a wall.
        let p = [obs.pose.x, obs.pose.y];
        let (lo, hi) = map.bounds();
        let reach = c.margin / 2.0;
        if p[0] - lo[0] < reach
            || hi[0] - p[0] < reach
            || p[1] - lo[1] < reach
            || hi[1] - p[1] < reach
        {
            let m = c.margin;
            if let Some(grown) = map.grown([p[0] - m, p[1] - m], [p[0] + m, p[1] + m]) {
                *map = grown;
                fresh = true;
            }
        }
        if let Some(t) = self.truth.as_mut().filter(|_| c.true_map()) {
            // The perfect-sensing diagnostics: the true obstacles (all, or
            // those seen so far), no echoes. A grown map has the old
            // cells' evidence; stamping again covers its new cells.
            if c.oracle_map {
                if fresh {
                    t.stamp(map);
                }
            } else {
                if fresh {
                    t.stamp_seen(map);
                }
                t.see(map, obs.pose, obs.t, c.map_range, truth::FRONT_FIELD_DEG.to_radians());
            }
            return;
        }
        let (s, co) = obs.pose.theta.sin_cos();
        let half = self.cone / 2.0;
        // The echo came from somewhere on the arc of radius r across the
        // cone, and nothing nearer echoed on any ray of it. Free space
        // first (Elfes 1987): one point off every cell the five rays cross
        // short of the arc, for every reading of the scan. Then the echo's
        // evidence goes to the arc points that the free space does not
        // explain away (a jamb's echo smeared across a doorway that another
        // sonar looks through), or to all five when it explains them all.
        let readings = || {
            obs.ring
                .mounts()
                .iter()
                .zip(obs.ring.axes())
                .zip(&obs.scan.ranges)
                .filter(|(_, r)| **r < self.max_range)
                .map(|((m, a), &r)| {
                    let o = m.origin(obs.pose, (s, co));
                    (o, obs.pose.theta + a, r)
                })
        };
        const ARC: [f64; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let ray = |o: Vec2, dir: f64, d: f64| {
            let (ds, dc) = dir.sin_cos();
            [o[0] + d * dc, o[1] + d * ds]
        };
        map.begin_scan();
        for (o, dir, r) in readings() {
            let clear_to = r.min(c.map_range) - 1.5 * map.cell();
            if clear_to > 0.0 {
                for k in ARC {
                    map.pass_through(o, ray(o, dir + k * half, clear_to));
                }
            }
        }
        // Whether an echo's whole arc lies on cells that rays short of
        // their echoes crossed within `scans` scans and that are not
        // occupied: something has come where nothing stood.
        let came = |o: Vec2, dir: f64, r: f64, scans: u32| {
            ARC.iter().all(|&k| map.crossed_within(ray(o, dir + k * half, r), scans))
        };
        // Read only while turning (`moving_echoes`).
        self.arc_novel.clear();
        if c.give_way && c.track_turn_novel > 0 && turning {
            let scans = u32::try_from(c.track_turn_novel).unwrap_or(u32::MAX);
            for ((m, a), &r) in obs.ring.mounts().iter().zip(obs.ring.axes()).zip(&obs.scan.ranges)
            {
                let o = m.origin(obs.pose, (s, co));
                let dir = obs.pose.theta + a;
                self.arc_novel.push(r < c.yield_range && came(o, dir, r, scans));
            }
        }
        self.novel.clear();
        if c.give_way && c.novel_scans > 0 {
            // Such an echo is a mover's whatever the rate.
            let scans = u32::try_from(c.novel_scans).unwrap_or(u32::MAX);
            for (o, dir, r) in readings().filter(|r| r.2 < c.yield_range) {
                if came(o, dir, r, scans) {
                    let rate = c.novel_rate;
                    self.novel.push(tracks::MovingEcho {
                        origin: o,
                        direction: dir,
                        range: r,
                        rate,
                    });
                }
            }
        }
        for (o, dir, r) in readings() {
            if r > c.map_range {
                continue;
            }
            let arc = ARC.map(|k| ray(o, dir + k * half, r));
            let phantom = |q: Vec2| {
                c.oracle_phantoms && self.truth.as_ref().is_some_and(|t| !t.near_static(q))
            };
            let explained = arc.map(|q| map.explained(q));
            let occupied = arc.map(|q| c.claim_occupied && map.occupied_at(q));
            let to = echo_map::arc_evidence(explained, occupied, c.claim_occupied);
            for (q, to) in arc.into_iter().zip(to) {
                if to && !phantom(q) {
                    map.add(q, 1, r);
                }
            }
        }
    }

    /// The closing rates of the fastest-closing echoes within `yield_range`,
    /// within `ahead` of the heading and anywhere on the ring: the rate at
    /// which each closes beyond what the robot's own speed explains, in
    /// each of the last two periods (the smaller of the two), m/s. `None`:
    /// no echo closes like a mover there.
    fn movers(&self, obs: &Observation<'_>, ahead: f64) -> (Option<f64>, Option<f64>) {
        let mut fastest = (None, None);
        for (i, &axis) in obs.ring.axes().iter().enumerate() {
            let Some(r) = self.closing_rate(obs, i, self.config.yield_rate) else { continue };
            let max = |b: Option<f64>| Some(b.map_or(r, |b: f64| b.max(r)));
            if crate::sonar::axis_within(axis, 0.0, ahead) {
                fastest.0 = max(fastest.0);
            }
            fastest.1 = max(fastest.1);
        }
        fastest
    }

    /// How fast sonar `i`'s echo closes beyond the robot's own approach
    /// along its axis: the smaller of the last two periods' rates, when
    /// both exceed `min_rate` and stay under 1 m/s and the echo is within
    /// `yield_range` (`None` otherwise). The robot's own approach is
    /// `v · cos axis`, or with `cone_own_motion` the largest of any point
    /// in the cone.
    fn closing_rate(&self, obs: &Observation<'_>, i: usize, min_rate: f64) -> Option<f64> {
        let c = self.config;
        let [(r1, v1), (r2, v2)] = &self.history;
        let (&a, &b, &x, axis) =
            (r2.get(i)?, r1.get(i)?, obs.scan.ranges.get(i)?, obs.ring.axis(i)?);
        if !(x < c.yield_range && b < self.max_range && a < self.max_range) {
            return None;
        }
        let half = self.cone / 2.0;
        let own = |v: f64| {
            if !c.cone_own_motion {
                v * axis.cos()
            } else if v >= 0.0 {
                v * (axis.abs() - half).max(0.0).cos()
            } else {
                v * (axis.abs() + half).min(std::f64::consts::PI).cos()
            }
        };
        let rate1 = (a - b) / obs.dt - own(*v2);
        let rate2 = (b - x) / obs.dt - own(*v1);
        let plausible = |r: f64| r > min_rate && r < 1.0;
        (plausible(rate1) && plausible(rate2)).then_some(rate1.min(rate2))
    }

    /// The echoes of the whole ring that close like a mover
    /// ([`Self::closing_rate`] above `track_rate`). While the heading turns
    /// more than `track_max_turn` a period, a turning cone sweeps onto
    /// nearer faces of what stands still, so such an echo counts only
    /// where its arc lies on cells rays crossed a moment ago and none is
    /// occupied (`track_turn_novel` scans; 0: never while turning):
    /// something has come where nothing stood.
    fn moving_echoes(&self, obs: &Observation<'_>) -> Vec<tracks::MovingEcho> {
        let c = self.config;
        let turning = self.turning(obs);
        if turning && c.track_turn_novel == 0 {
            return Vec::new();
        }
        let (s, co) = obs.pose.theta.sin_cos();
        let mut out = Vec::new();
        for (i, (m, &axis)) in obs.ring.mounts().iter().zip(obs.ring.axes()).enumerate() {
            let (Some(rate), Some(&range)) =
                (self.closing_rate(obs, i, c.track_rate), obs.scan.ranges.get(i))
            else {
                continue;
            };
            if turning && !self.arc_novel.get(i).copied().unwrap_or(false) {
                continue;
            }
            let origin = m.origin(obs.pose, (s, co));
            out.push(tracks::MovingEcho { origin, direction: obs.pose.theta + axis, range, rate });
        }
        out
    }

    /// Forgets the echo map and the route planned on it (the next step
    /// maps and plans afresh).
    fn forget_map(&mut self) {
        self.map = None;
        self.route = None;
    }

    fn replan(&mut self, from: Vec2, to: Vec2) {
        let c = self.config;
        let Some(map) = &self.map else { return };
        let (w, h) = map.size();
        let new = self.search.route(map, from, to, c.free_radius, w * h);
        // With hysteresis, the route being followed stays while it is open
        // and not much dearer than the new one (costed only then: this is
        // every third step).
        let keep = c.route_hysteresis > 0.0
            && new.as_ref().is_some_and(|n| {
                self.route
                    .as_ref()
                    .and_then(|r| plan::remaining_cost(map, r, from, c.free_radius))
                    .is_some_and(|old| old <= n.cost * (1.0 + c.route_hysteresis))
            });
        if !keep {
            self.route = new;
        }
        if self.route.is_some() {
            self.failures = 0;
        } else {
            self.failures += 1;
        }
    }

    /// The waypoint and the route length left from it.
    fn waypoint(&self, p: Vec2) -> Option<(Vec2, f64)> {
        let route = self.route.as_ref()?;
        let map = self.map.as_ref()?;
        let pts = &route.points;
        // The route point nearest the robot, then the farthest one ahead of
        // it within the lookahead and in line of sight.
        let near = route.nearest(p)?;
        let mut best = near;
        for (k, q) in pts.iter().enumerate().skip(near) {
            if dist(*q, p) > self.config.lookahead {
                break;
            }
            if line_of_sight(map, p, *q, self.config.free_radius) {
                best = k;
            }
        }
        let rest: f64 = pts[best..].windows(2).map(|w| dist(w[0], w[1])).sum();
        Some((pts[best], dist(p, pts[best]) + rest))
    }
}

impl Navigator for RouteNavigator {
    fn step(&mut self, obs: &Observation<'_>) -> Command {
        let c = self.config;
        self.remember(obs);
        self.recent.update(
            obs.t,
            c.guard_memory,
            obs.pose,
            obs.ring,
            obs.scan,
            c.guard_range.min(self.max_range),
            &self.offsets,
            self.cone / 2.0,
            c.guard_view_tol,
        );
        let p = [obs.pose.x, obs.pose.y];
        if let Some(m) = &mut self.map {
            m.set_probe(p, c.probe_radius);
        }
        let blocked_ahead = self.waypoint(p).is_none_or(|(wp, _)| {
            self.map.as_ref().is_some_and(|m| !line_of_sight(m, p, wp, c.free_radius))
        });
        if self.steps > 0
            && c.fade_every > 0
            && !c.true_map()
            && self.steps.is_multiple_of(c.fade_every)
            && let Some(m) = &mut self.map
        {
            // Firm cells (seen from close by) fade every `firm_fade`-th time.
            let fades = self.steps / c.fade_every;
            m.fade_where(1, fades.is_multiple_of(c.firm_fade.max(1)));
        }
        if self.steps.is_multiple_of(c.replan_every.max(1)) || blocked_ahead {
            self.replan(p, obs.target);
            if self.route.is_none() && !c.true_map() {
                // No way through what is remembered: forget the weakest
                // evidence and try again next step.
                if let Some(m) = &mut self.map {
                    m.fade(2);
                }
            }
        }
        self.steps += 1;
        self.trail.push(obs.pose, c.trail_len);
        let (mover, anywhere) = self.movers(obs, 60f64.to_radians());
        // While an echo closes like a mover anywhere on the ring, the guard
        // keeps `mover_margin` more.
        let mover_near = c.mover_margin > 0.0 && anywhere.is_some();
        let margin = c.guard_margin + if mover_near { c.mover_margin } else { 0.0 };
        if c.give_way {
            let mut echoes = self.moving_echoes(obs);
            echoes.extend(self.novel.iter().copied());
            self.tracks.update(obs.t, c.track_memory, self.cone / 2.0, &echoes);
        }
        self.headings = [obs.pose.theta, self.headings[0]];
        self.history.swap(0, 1);
        self.history[0].0.clone_from(&obs.scan.ranges);
        self.history[0].1 = self.last_v;

        let label = |source, mode, colour| Label { source, mode, colour };
        let (d_target, _) = target_errors(obs.pose, obs.target);
        let stalled = self.progress.stalled(p, d_target, obs.t, c.progress_cell, c.give_up_time);
        if c.wedge_time > 0.0 && self.wedge.wedged(p, obs.t, c.wedge_radius, c.wedge_time) {
            // Turning back and forth on one spot: plan afresh from what
            // the sonars see now.
            self.forget_map();
        }
        if (stalled || self.failures >= c.give_up_after) && self.fresh_starts < c.fresh_starts {
            // Stalled on what is remembered: forget it all and explore
            // afresh. The guard's recent echoes and the trail stay: they
            // keep the body safe, and are not what closed the way.
            self.fresh_starts += 1;
            self.forget_map();
            self.failures = 0;
            // The ground covered stays covered: exploring afresh has
            // `give_up_time` to reach ground the robot has not been on.
            self.progress.restart(obs.t);
        } else if stalled || self.failures >= c.give_up_after {
            // Circling over old ground, or no route through what is
            // remembered however much is forgotten: give up, standing.
            self.gave_up = true;
            self.last_v = 0.0;
            let mode = if stalled { "stalled" } else { "no-route" };
            return Command { v_r: 0.0, v_l: 0.0, label: label("none", mode, WAIT) };
        }
        let Some((wp, left)) = self.waypoint(p) else {
            self.last_v = 0.0;
            // No route yet: the paper's FLC-RT straight at the target.
            let (d, th) = target_errors(obs.pose, obs.target);
            let (r, l) = self.controllers.rt.wheel_speeds(d, th);
            let (r, l) = govern(&self.governor, obs.ring, obs.scan, r, l);
            return self.guarded(obs, (r, l), label("RT", "direct", TRACK), margin);
        };
        let (_, bearing) = target_errors(obs.pose, wp);
        let d = if d_target < 0.5 { d_target } else { left };
        // The turning spec (specs/route_turn.fzl) blends a turn on the spot
        // toward the waypoint into FLC-RT's command as the waypoint comes
        // off the heading, backing off while turning when the front is near.
        let d_front = front_min(obs.ring, obs.scan, 60f64.to_radians()).min(self.max_range);
        let (spin, creep) = self.turn.wheel_speeds(wrap_angle(bearing).abs(), d_front);
        // The sampled centroids leave a residue of about 6e-5 where a term
        // should give exactly 0 or 1; a residual creep would make every turn
        // on the spot a reverse for the guard.
        let snap = |x: f64, lo: f64, hi: f64| {
            let x = x.clamp(lo, hi);
            [lo, 0.0, hi].into_iter().find(|e| (x - e).abs() < SPEC_RESIDUE).unwrap_or(x)
        };
        let (spin, creep) = (snap(spin, 0.0, 1.0), snap(creep, -1.0, 1.0));
        // Tracking: FLC-RT toward the waypoint, FLC-RO blended in and the
        // forward speed set by the blending spec (specs/route_blend.fzl)
        // from the room in front and a closing mover.
        let (mut r, mut l) = self.controllers.rt.wheel_speeds(d, bearing);
        let mut lab = label("RT", "route", TRACK);
        let sc = obs.scan;
        let closing = mover.unwrap_or(0.0);
        let (avoid, speed) = self.blend.wheel_speeds(d_front, closing);
        let (avoid, speed) = (avoid.clamp(0.0, 1.0), speed.clamp(0.0, 1.0));
        // Obstacles behind the target do not pull the robot off it.
        let w = if sc.d_ro < d_target { avoid } else { 0.0 };
        if w > 0.0 {
            let (ro_r, ro_l) = self.controllers.ro.wheel_speeds(sc.d_ro, sc.theta_ro);
            r = (1.0 - w) * r + w * ro_r;
            l = (1.0 - w) * l + w * ro_l;
            if w >= 0.5 {
                lab = label("RO", "avoid", AVOID);
            }
        }
        // Forward speed scaled, turn rate kept.
        let (v, om) = (0.5 * (r + l), 0.5 * (r - l));
        (r, l) = (speed * v + om, speed * v - om);
        if spin > 0.0 {
            // The turn on the spot, weighted by `spin`. Clockwise bearing > 0:
            // the waypoint is on the right, turn clockwise (right wheel
            // slower). Backing off turns at half the rate, and only into the
            // robot's own recent footprints (nothing looks behind): failing
            // that straight back, failing that where it stands.
            let s = c.turn_speed * bearing.signum();
            let at = |v: f64, om: f64| (v - om, v + om);
            let mut cmd = at(creep * c.turn_speed, s * (1.0 - 0.5 * creep.abs()));
            let mut mode = if creep < -0.5 { "back-off" } else { "turn" };
            let rear_clear = |cmd| self.rear_clear(obs, cmd);
            if cmd.0 + cmd.1 < 0.0 && !rear_clear(cmd) {
                let straight = at(creep * c.turn_speed, 0.0);
                (cmd, mode) =
                    if rear_clear(straight) { (straight, mode) } else { (at(0.0, s), "turn") };
            }
            r = (1.0 - spin) * r + spin * cmd.0;
            l = (1.0 - spin) * l + spin * cmd.1;
            if spin >= 0.5 {
                lab = label("turn", mode, TURN);
            }
        }
        self.guarded(obs, (r, l), lab, margin)
    }

    fn reset(&mut self) {
        self.map = None;
        self.route = None;
        self.steps = 0;
        self.failures = 0;
        self.history = [(Vec::new(), 0.0), (Vec::new(), 0.0)];
        self.headings = [0.0; 2];
        self.tracks.clear();
        self.last_v = 0.0;
        self.recent.clear();
        self.trail.clear();
        self.progress.clear();
        self.fresh_starts = 0;
        self.wedge.clear();
        self.gave_up = false;
    }

    fn gave_up(&self) -> bool {
        self.gave_up
    }

    fn legend(&self) -> &'static [LegendEntry] {
        LEGEND
    }

    fn map_view(&self) -> Option<MapView> {
        use super::map_view::CellView;
        let map = self.map.as_ref()?;
        let (w, h) = map.size();
        let cells = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|c| {
                if map.firm(c) {
                    CellView::Firm
                } else if map.occupied(c) {
                    CellView::Occupied
                } else if map.blocked(c) {
                    CellView::Blocked
                } else if map.cautious(c) || map.tight_cost(c) > 0.0 {
                    CellView::Costly
                } else {
                    CellView::Open
                }
            })
            .collect();
        Some(MapView {
            origin: map.bounds().0,
            cell: map.cell(),
            size: (w, h),
            cells,
            route: self.route.as_ref().map(|r| r.points.clone()).unwrap_or_default(),
        })
    }
}

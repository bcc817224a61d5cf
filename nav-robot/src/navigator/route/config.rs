//! The route navigator's settings, each a named and documented parameter.

use serde::{Deserialize, Serialize};

/// Settings of `fuzzy-route`: the defaults, or a TOML file of these fields
/// given with `--route-config FILE` (`run`, `sweep`, `bench`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RouteConfig {
    /// Echo map cell size, metres.
    pub cell: f64,
    /// The map covers the box around start and target grown by this, and
    /// grows to this around the robot whenever the robot comes within half
    /// of it of an edge (cells off the map block every route), metres.
    pub margin: f64,
    /// Route cells keep this far from every echo, metres (rounded to the
    /// cells within it). Less than the footprint's circumscribed radius
    /// (0.334 m for the Pioneer): the 30° cone places echoes up to 0.5 m
    /// off the true surface, so a full-radius inflation closes gaps the
    /// robot fits through; the guard keeps the body clear instead.
    pub inflate: f64,
    /// Route cells within this distance of an echo cost 2.5 times as much,
    /// so routes keep clear where there is room, metres.
    pub caution: f64,
    /// Route cells within this distance of an echo leave the body little
    /// room (the footprint's circumscribed radius is 0.334 m) and cost
    /// `tight_cost` more per metre, metres.
    pub tight: f64,
    /// Extra cost per metre through a cell within `tight` of an echo (on
    /// top of the caution cost), so that a route squeezes through a gap
    /// only where the way round is several times longer.
    pub tight_cost: f64,
    /// Echoes farther than this are not mapped (the 30° cone smears them
    /// across more than a corridor's width), metres.
    pub map_range: f64,
    /// Echoes read nearer than this make their cells *firm*: seen from close
    /// by, where the 30° cone smears little, metres.
    pub firm_range: f64,
    /// An echo whose arc meets an occupied cell puts its evidence on the
    /// occupied cells of its arc alone, the reflector already mapped
    /// ([`echo_map::arc_evidence`](super::echo_map::arc_evidence)).
    pub claim_occupied: bool,
    /// Within this distance of the robot only firm cells block the route
    /// (0: every occupied cell blocks everywhere), so that a gap closed only
    /// by echoes read from afar (a doorway's jambs smeared across it when
    /// seen head-on) is driven up to and looked at from close by before the
    /// route turns away from it, metres.
    pub probe_radius: f64,
    /// Firm cells lose a point only every this many fades (1: as every
    /// other cell): a wall seen from close by stays remembered longer than
    /// one seen from afar (no effect while `fade_every` is 0).
    pub firm_fade: usize,
    /// Steps between replannings (also replanned when the route is blocked).
    pub replan_every: usize,
    /// A replanning keeps the route being followed while no cell on it is
    /// blocked and its remaining cost is within this fraction above the new
    /// route's, so that evidence coming and fading on two ways of similar
    /// cost does not send the robot back and forth between them (0: the
    /// new route always).
    pub route_hysteresis: f64,
    /// The waypoint is the farthest route point within this distance in
    /// line of sight, metres.
    pub lookahead: f64,
    /// Cells within this distance of the robot are passable whatever the
    /// map says (so a robot near a wall can plan away from it), metres.
    pub free_radius: f64,
    /// Wheel speed of an on-the-spot turn, m/s.
    pub turn_speed: f64,
    /// An echo closing faster than this (after the robot's own motion is
    /// taken out), over two periods in a row, is a mover (its rate goes to
    /// the blending spec), m/s.
    pub yield_rate: f64,
    /// The robot's own motion explains the largest closing of a static
    /// point anywhere in the cone (`v · cos(max(0, |axis| − half cone))`),
    /// not only of one on the sonar's axis (`v · cos axis`): an off-axis
    /// echo of something standing closes faster than the axis predicts.
    pub cone_own_motion: bool,
    /// Movers farther than this are ignored, metres.
    pub yield_range: f64,
    /// Every this many steps the map forgets one point of evidence per cell
    /// (0: never; evidence then goes only where rays pass through, or when
    /// no route is left). A static world's walls stay where they were seen,
    /// so a dead end explored is not explored again; a mover's trace is
    /// crossed out by the rays that later pass through it.
    pub fade_every: usize,
    /// Consecutive failed replannings after which the navigator gives up
    /// (the outcome `gave-up`, labelled `no-route`).
    pub give_up_after: usize,
    /// The navigator gives up (labelled `stalled`) after this long without
    /// progress: without reaching a cell of `progress_cell` it had not been
    /// on, or getting nearer the target than ever, seconds.
    pub give_up_time: f64,
    /// Cell size of the progress monitor's grid, metres.
    pub progress_cell: f64,
    /// Times the navigator, stalled or without a route, forgets its echo
    /// map and explores afresh before it gives up: a gap closed by echoes
    /// smeared across it by the 30° cone is open again to the new map.
    pub fresh_starts: usize,
    /// The navigator counts as wedged when its centre has stayed within
    /// `wedge_radius` of one spot for this long, and forgets its echo map
    /// (0: never), seconds.
    pub wedge_time: f64,
    /// See `wedge_time`, metres.
    pub wedge_radius: f64,
    /// The guard remembers echo points for this long, seconds (0: this
    /// scan's only), unless a reading sees past one first
    /// ([`recall`](super::recall)): a face met at an angle stops echoing
    /// once the robot turns along it.
    pub guard_memory: f64,
    /// A reading sees past a remembered echo point only when it looks at
    /// it from within this angle of the direction it was seen from
    /// (from farther off, the surface may be specular to it), radians.
    pub guard_view_tol: f64,
    /// Echoes farther than this are not given to the guard, metres.
    pub guard_range: f64,
    /// The guard keeps the footprint this far from every echo point, metres.
    pub guard_margin: f64,
    /// While an echo closes like a mover, the guard keeps this much more
    /// clearance, metres (a mover closes in while a turn swings the
    /// corners).
    pub mover_margin: f64,
    /// A point the footprint is already within `guard_margin` of stops
    /// only commands that bring the footprint nearer it (`false`: every
    /// command that sweeps within the margin), so that a robot that came
    /// that close can leave.
    pub guard_escape: bool,
    /// A back-off only drives the rear into the footprints of this many
    /// past poses (space the robot's own body has just occupied).
    pub trail_len: usize,
    /// Check every command with the guard (`false`: only back-offs, against
    /// the trail).
    pub guard_all: bool,
    /// A diagnostic, not a navigator setting: the echo map holds the
    /// scene's true static obstacles (firm, never fading) instead of the
    /// sonar's echoes ([`truth`](super::truth)).
    pub oracle_map: bool,
    /// A diagnostic, not a navigator setting: the guard sweeps against the
    /// true outlines of the static obstacles within `guard_range` instead
    /// of the remembered echo points ([`truth`](super::truth)).
    pub oracle_guard: bool,
    /// A diagnostic: echoes put evidence only on the 0.1 m cells that a
    /// true static outline crosses (the arcs' smear off the surfaces is
    /// dropped; what the echoes miss stays missing).
    pub oracle_phantoms: bool,
    /// Seconds over which a command is rolled out against the movers'
    /// forecast ([`give_way`](super::give_way)).
    pub give_way_horizon: f64,
    /// Giving way keeps the footprint this far from a mover's forecast
    /// outline, metres.
    pub give_way_margin: f64,
    /// Wheel speed of giving way's dash straight ahead, m/s.
    pub dash_speed: f64,
    /// Difference of the wheel speeds between two of giving way's arcs,
    /// m/s ([`Moves`](super::give_way::Moves)).
    pub give_way_arc: f64,
    /// Giving way's arcs each way of the dash and of the back-off (0: none;
    /// at most [`Moves::MAX_ARCS`](super::give_way::Moves::MAX_ARCS)).
    pub give_way_arcs: usize,
    /// Give way to the movers the sonar ring sees coming
    /// ([`tracks`](super::tracks), [`give_way`](super::give_way)).
    pub give_way: bool,
    /// A moving echo stays in the forecast this long, seconds.
    pub track_memory: f64,
    /// An echo closing faster than this (beyond the robot's own motion,
    /// two periods in a row) goes into the give-way's forecast, m/s.
    pub track_rate: f64,
    /// While the heading turns more than `track_max_turn`, an echo closing
    /// like a mover still counts when its arc lies on cells rays crossed
    /// within this many scans and none is occupied (0: not while turning).
    pub track_turn_novel: usize,
    /// Echoes read while the heading changed more than this in one of the
    /// last two periods are taken for movers only as `track_turn_novel`
    /// says (a turning cone sweeps onto nearer faces of what stands
    /// still), radians.
    pub track_max_turn: f64,
    /// An echo whose arc lies wholly on cells that rays short of their
    /// echoes crossed within this many scans is a mover too (0: off).
    pub novel_scans: usize,
    /// The speed at which such an echo is forecast to come at the sensor,
    /// m/s.
    pub novel_rate: f64,
    /// A diagnostic: the robot gives way ([`give_way`](super::give_way))
    /// to the movers where their true paths will take them (perfect
    /// prediction).
    pub oracle_movers: bool,
    /// A diagnostic: the robot gives way to the movers forecast from
    /// their true positions and velocities now, at constant velocity
    /// (perfect tracking, no knowledge of their paths' turns).
    pub oracle_tracks: bool,
    /// With `oracle_tracks`: only the movers whose centre lies within this
    /// bearing of the heading (radians; π: all) and within
    /// `oracle_tracks_range` of the robot are tracked (a tracker that
    /// sees what the ring's field of view holds).
    pub oracle_tracks_fov: f64,
    /// See `oracle_tracks_fov`, metres.
    pub oracle_tracks_range: f64,
    /// With `oracle_tracks`: which part of each mover's velocity the
    /// forecast keeps.
    pub oracle_tracks_velocity: TrackVelocity,
    /// A diagnostic: the echo map holds the true static outlines that a
    /// perfect range sensor would have seen so far (within `map_range`,
    /// ±105° of the heading like the front ring, in line of sight), never
    /// fading, instead of the sonar's echoes.
    pub oracle_seen: bool,
}

/// Nine of the defaults were chosen by a random search over ten of these
/// settings (40 draws, 500 + 500 `clutter` and `corridor` dev episodes
/// each, seed 21; the best of five picked on 1,000 dev episodes of seed
/// 33) and confirmed on fresh dev seeds 45 and 57 (nav-robot README,
/// *Results*); the others keep their hand-set values.
impl Default for RouteConfig {
    fn default() -> Self {
        RouteConfig {
            cell: 0.1,
            margin: 6.0,
            inflate: 0.26,
            caution: 0.525,
            tight: 0.31,
            tight_cost: 3.5,
            map_range: 1.76,
            firm_range: 0.6,
            claim_occupied: false,
            probe_radius: 1.5,
            firm_fade: 1,
            replan_every: 3,
            route_hysteresis: 0.0,
            lookahead: 0.62,
            free_radius: 0.4,
            turn_speed: 0.27,
            yield_rate: 0.15,
            cone_own_motion: true,
            yield_range: 1.5,
            fade_every: 0,
            give_up_after: 30,
            give_up_time: 60.0,
            progress_cell: 1.0,
            fresh_starts: 1,
            wedge_time: 8.0,
            wedge_radius: 0.1,
            guard_memory: 3.4,
            guard_view_tol: 0.35,
            guard_range: 1.5,
            guard_margin: 0.022,
            mover_margin: 0.05,
            guard_escape: true,
            trail_len: 40,
            guard_all: true,
            oracle_map: false,
            oracle_guard: false,
            oracle_phantoms: false,
            oracle_seen: false,
            give_way_horizon: 3.0,
            give_way_margin: 0.05,
            dash_speed: 0.5,
            give_way_arc: 0.2,
            give_way_arcs: 1,
            oracle_movers: false,
            oracle_tracks: false,
            oracle_tracks_fov: std::f64::consts::PI,
            oracle_tracks_range: 1e3,
            oracle_tracks_velocity: TrackVelocity::Full,
            give_way: true,
            track_memory: 0.9,
            track_rate: 0.1,
            track_turn_novel: 2,
            track_max_turn: 0.05,
            novel_scans: 0,
            novel_rate: 0.3,
        }
    }
}

impl RouteConfig {
    /// Does a perfect-sensing diagnostic replace the echoes in the map?
    pub fn true_map(&self) -> bool {
        self.oracle_map || self.oracle_seen
    }

    /// Does a perfect-sensing diagnostic read the scene?
    pub fn reads_scene(&self) -> bool {
        self.true_map()
            || self.oracle_guard
            || self.oracle_phantoms
            || self.oracle_movers
            || self.oracle_tracks
    }

    /// Checks every setting is finite and in a range where the navigator
    /// works and stays bounded (the map is at most 4096² cells whatever
    /// the settings); the error names the first bad field.
    ///
    /// ```
    /// use nav_robot::navigator::route::{RouteConfig, SettingOutOfRange};
    /// assert!(RouteConfig::default().check().is_ok());
    /// let bad = RouteConfig { cell: f64::NAN, ..RouteConfig::default() };
    /// let e = bad.check().unwrap_err();
    /// assert_eq!(e.name(), "cell");
    /// assert_eq!(e.to_string(), "`cell` = NaN is outside [0.01, 1]");
    /// let bad = RouteConfig { replan_every: 0, ..RouteConfig::default() };
    /// assert!(matches!(bad.check(), Err(SettingOutOfRange::Count { name: "replan_every", value: 0, .. })));
    /// ```
    pub fn check(&self) -> Result<(), SettingOutOfRange> {
        let reals = [
            ("cell", self.cell, 0.01, 1.0),
            ("margin", self.margin, 0.0, 50.0),
            ("inflate", self.inflate, 0.0, 2.0),
            ("caution", self.caution, 0.0, 3.0),
            ("tight", self.tight, 0.0, 3.0),
            ("tight_cost", self.tight_cost, 0.0, 1000.0),
            ("map_range", self.map_range, 0.0, 10.0),
            ("firm_range", self.firm_range, 0.0, 2.5),
            ("probe_radius", self.probe_radius, 0.0, 5.0),
            ("lookahead", self.lookahead, 0.0, 10.0),
            ("route_hysteresis", self.route_hysteresis, 0.0, 100.0),
            ("free_radius", self.free_radius, 0.0, 2.0),
            ("turn_speed", self.turn_speed, 0.0, 2.0),
            ("yield_rate", self.yield_rate, 0.0, 10.0),
            ("yield_range", self.yield_range, 0.0, 10.0),
            ("give_up_time", self.give_up_time, 0.0, 1e6),
            ("progress_cell", self.progress_cell, 0.01, 10.0),
            ("wedge_time", self.wedge_time, 0.0, 1e6),
            ("wedge_radius", self.wedge_radius, 0.0, 10.0),
            ("guard_memory", self.guard_memory, 0.0, 60.0),
            ("guard_view_tol", self.guard_view_tol, 0.0, 3.15),
            ("guard_range", self.guard_range, 0.0, 10.0),
            ("guard_margin", self.guard_margin, 0.0, 0.5),
            ("mover_margin", self.mover_margin, 0.0, 1.0),
            ("give_way_horizon", self.give_way_horizon, 0.0, 30.0),
            ("give_way_margin", self.give_way_margin, 0.0, 1.0),
            ("dash_speed", self.dash_speed, 0.0, 2.0),
            ("give_way_arc", self.give_way_arc, 0.0, 2.0),
            ("track_memory", self.track_memory, 0.0, 60.0),
            ("track_rate", self.track_rate, 0.0, 10.0),
            ("track_max_turn", self.track_max_turn, 0.0, 3.15),
            ("novel_rate", self.novel_rate, 0.0, 2.0),
            ("oracle_tracks_fov", self.oracle_tracks_fov, 0.0, 3.2),
            ("oracle_tracks_range", self.oracle_tracks_range, 0.0, 1e3),
        ];
        for (name, v, lo, hi) in reals {
            if !(lo..=hi).contains(&v) {
                return Err(SettingOutOfRange::Real { name, value: v, lo, hi });
            }
        }
        let counts = [
            ("replan_every", self.replan_every, 1, 1000),
            ("fade_every", self.fade_every, 0, 100_000),
            ("firm_fade", self.firm_fade, 1, 100_000),
            ("give_up_after", self.give_up_after, 1, 100_000),
            ("trail_len", self.trail_len, 0, 10_000),
            ("fresh_starts", self.fresh_starts, 0, 1000),
            ("novel_scans", self.novel_scans, 0, 100_000),
            ("track_turn_novel", self.track_turn_novel, 0, 100_000),
            ("give_way_arcs", self.give_way_arcs, 0, super::give_way::Moves::MAX_ARCS),
        ];
        for (name, v, lo, hi) in counts {
            if !(lo..=hi).contains(&v) {
                return Err(SettingOutOfRange::Count { name, value: v, lo, hi });
            }
        }
        Ok(())
    }
}

/// A route setting outside its range ([`RouteConfig::check`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingOutOfRange {
    /// A real-valued setting (NaN and ±∞ are outside every range).
    #[error("`{name}` = {value} is outside [{lo}, {hi}]")]
    Real {
        /// The setting's key.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The smallest value allowed.
        lo: f64,
        /// The largest value allowed.
        hi: f64,
    },
    /// A count.
    #[error("`{name}` = {value} is outside [{lo}, {hi}]")]
    Count {
        /// The setting's key.
        name: &'static str,
        /// Its value.
        value: usize,
        /// The smallest value allowed.
        lo: usize,
        /// The largest value allowed.
        hi: usize,
    },
}

impl SettingOutOfRange {
    /// The setting's key in the settings file.
    pub fn name(&self) -> &'static str {
        match *self {
            SettingOutOfRange::Real { name, .. } | SettingOutOfRange::Count { name, .. } => name,
        }
    }
}

/// Which part of a mover's true velocity `oracle_tracks` forecasts with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TrackVelocity {
    /// All of it.
    Full,
    /// Its component along the line from the robot (what range rates
    /// measure).
    Radial,
    /// None: the mover forecast to stand where it is.
    Zero,
}

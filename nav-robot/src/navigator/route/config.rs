//! The route navigator's settings, each a named and documented parameter.

use serde::{Deserialize, Serialize};

/// Settings of `fuzzy-route` (the `[route]` table is not read from scenario
/// files yet: these are the defaults every scene gets).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RouteConfig {
    /// Echo map cell size, metres.
    pub cell: f64,
    /// The map covers the box around start and target grown by this, metres.
    pub margin: f64,
    /// Route cells keep this far from every echo, metres: the footprint's
    /// circumscribed radius (0.334 m for the Pioneer) plus a little.
    pub inflate: f64,
    /// Route cells within this distance of an echo cost 2.5 times as much,
    /// so routes keep clear where there is room, metres.
    pub caution: f64,
    /// Echoes farther than this are not mapped (the 30° cone smears them
    /// across more than a corridor's width), metres.
    pub map_range: f64,
    /// Steps between replannings (also replanned when the route is blocked).
    pub replan_every: usize,
    /// The waypoint is the farthest route point within this distance in
    /// line of sight, metres.
    pub lookahead: f64,
    /// Cells within this distance of the robot are passable whatever the
    /// map says (so a robot near a wall can plan away from it), metres.
    pub free_radius: f64,
    /// A waypoint more than this far off the heading is turned to on the
    /// spot, radians.
    pub turn_in_place: f64,
    /// Nearer than this ahead (sonars within ±60°), an on-the-spot turn
    /// backs off first: the front corners sweep 0.334 m from the axle, metres.
    pub backoff: f64,
    /// Wheel speed of an on-the-spot turn, m/s.
    pub turn_speed: f64,
    /// An echo closing faster than this (after the robot's own motion is
    /// taken out), over two periods in a row, is a mover (its rate goes to
    /// the blending spec), m/s.
    pub yield_rate: f64,
    /// Movers farther than this are ignored, metres.
    pub yield_range: f64,
    /// Every this many steps the map forgets one point of evidence per cell.
    pub fade_every: usize,
    /// Consecutive failed replannings after which the navigator gives up
    /// (stops, labelled `no-route`).
    pub give_up_after: usize,
}

impl Default for RouteConfig {
    fn default() -> Self {
        RouteConfig {
            cell: 0.1,
            margin: 6.0,
            inflate: 0.3,
            caution: 0.6,
            map_range: 2.0,
            replan_every: 3,
            lookahead: 1.0,
            free_radius: 0.4,
            turn_in_place: 1.4,
            backoff: 0.3,
            turn_speed: 0.15,
            yield_rate: 0.15,
            yield_range: 1.5,
            fade_every: 20,
            give_up_after: 30,
        }
    }
}

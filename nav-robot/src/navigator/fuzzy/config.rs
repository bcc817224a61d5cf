//! The navigator's settings: the `[navigator]` table of a scenario file.

use serde::{Deserialize, Serialize};

/// Navigator settings (the `[navigator]` table of a scenario).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NavigatorConfig {
    /// D_RO below which FLC-RO takes over, metres.
    pub switch_on: f64,
    /// D_RO above which FLC-RT takes back over, metres (> `switch_on`).
    pub switch_off: f64,
    /// Seconds without progress before wall following starts.
    pub stuck_time: f64,
    /// Improvement of the best D_RT that counts as progress, metres.
    pub progress_eps: f64,
    /// Enable the wall-following escape (false: the paper's bare Fig. 4).
    pub escape: bool,
    /// Sonar reading to hold on the wall side while following, metres.
    pub follow_distance: f64,
    /// While following, D_RO below which FLC-RO takes over, metres.
    pub follow_guard: f64,
    /// Obstacles hand control to FLC-RO only inside this front sector
    /// (|θ_RO| below it), degrees: a wall beside the robot does not block it.
    pub front_sector_deg: f64,
    /// While following, a nearest reading beyond this means the wall was
    /// lost (an outer corner): turn toward it.
    pub follow_lost: f64,
    /// How much nearer the target than the start of following the robot
    /// must be to leave, metres.
    pub leave_margin: f64,
    /// Distance to the M-line that counts as "on it", metres.
    pub mline_tolerance: f64,
    /// To leave wall following, the sonars toward the target must read
    /// more than `min(D_RT, leave_clear)`, metres; a target nearer than
    /// this in plain view is left for off the M-line too.
    pub leave_clear: f64,
    /// Speed governor: the forward speed is scaled down linearly as the
    /// nearest of the six front sonars (±10, ±30, ±50°) falls from
    /// `slow_distance` to `stop_distance`, metres; the turn rate is kept.
    pub slow_distance: f64,
    /// See `slow_distance`: at or below it the robot only turns on the spot.
    pub stop_distance: f64,
    /// Wall following that lasts longer than this (seconds) gives up and
    /// returns to Goal mode with a fresh progress record.
    pub follow_timeout: f64,
}

impl Default for NavigatorConfig {
    fn default() -> Self {
        NavigatorConfig {
            switch_on: 0.7,
            switch_off: 1.1,
            stuck_time: 8.0,
            progress_eps: 0.1,
            escape: true,
            follow_distance: 0.7,
            follow_guard: 0.45,
            front_sector_deg: 60.0,
            follow_lost: 1.3,
            leave_margin: 0.3,
            mline_tolerance: 0.12,
            leave_clear: 2.5,
            slow_distance: 0.45,
            stop_distance: 0.2,
            follow_timeout: 50.0,
        }
    }
}

//! The documented range of every number in a scenario file, and the limits
//! on the work one scenario may ask for (README, *Scenarios*, "Limits").
//!
//! The ranges are wide enough for any indoor scene a Pioneer drives in and
//! narrow enough that no accepted file can overflow, allocate without bound
//! or run for hours: a scenario's worst-case cost is bounded by
//! [`MAX_WORK`] before the first step is simulated.

use std::fmt;

/// A closed or half-open interval of allowed values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest allowed value (excluded when `min_open`).
    pub min: f64,
    /// Largest allowed value (included).
    pub max: f64,
    /// `(min, max]` instead of `[min, max]`.
    pub min_open: bool,
}

impl Range {
    /// `[min, max]`.
    pub const fn closed(min: f64, max: f64) -> Range {
        Range { min, max, min_open: false }
    }

    /// `(0, max]`: strictly positive.
    pub const fn positive(max: f64) -> Range {
        Range { min: 0.0, max, min_open: true }
    }

    /// Is `v` inside? (false for NaN.)
    pub fn contains(&self, v: f64) -> bool {
        let lo = if self.min_open { v > self.min } else { v >= self.min };
        lo && v <= self.max
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let open = if self.min_open { '(' } else { '[' };
        write!(f, "{open}{}, {}]", self.min, self.max)
    }
}

/// Coordinates (start, target, bounds, vertices, waypoints), metres: ±10 km.
pub const COORD: Range = Range::closed(-1.0e4, 1.0e4);
/// Start heading, degrees.
pub const HEADING_DEG: Range = Range::closed(-360.0, 360.0);
/// Control period `dt`, seconds.
pub const DT: Range = Range::positive(10.0);
/// Episode time limit, seconds (one day).
pub const TIME_LIMIT: Range = Range::positive(86_400.0);
/// Arrival tolerance, metres.
pub const TOLERANCE: Range = Range::positive(100.0);
/// Moving-obstacle speed, m/s.
pub const SPEED: Range = Range::closed(0.0, 100.0);
/// Sonar cone width, degrees.
pub const CONE_DEG: Range = Range::closed(0.0, 180.0);
/// Rays per sonar cone.
pub const RAYS_PER_SONAR: (usize, usize) = (1, 64);
/// Sonar maximum range, metres (`min_range` must lie in `[0, max_range)`).
pub const MAX_RANGE: Range = Range::positive(100.0);
/// Specular-loss cutoff, degrees from the normal.
pub const INCIDENCE_CUTOFF_DEG: Range = Range::closed(0.0, 90.0);
/// Constant noise σ, metres; also the proportional factor (unitless).
pub const NOISE: Range = Range::closed(0.0, 10.0);
/// Probabilities (dropout).
pub const PROBABILITY: Range = Range::closed(0.0, 1.0);
/// Robot dimensions (wheel separation, length, width), metres.
pub const ROBOT_SIZE: Range = Range::positive(10.0);
/// Robot wheel speed limit, m/s.
pub const WHEEL_SPEED: Range = Range::positive(100.0);
/// Wheel acceleration limit (`[uncertainty] wheel_accel`), m/s² (0: none).
pub const WHEEL_ACCEL: Range = Range::closed(0.0, 1000.0);
/// Navigator distances (switch_on/off, follow_*, leave_*, slow/stop, …), metres.
pub const NAV_DISTANCE: Range = Range::closed(0.0, 100.0);
/// Navigator durations (stuck_time, follow_timeout), seconds.
pub const NAV_TIME: Range = Range::closed(0.0, 86_400.0);
/// Navigator angles (front_sector_deg), degrees.
pub const NAV_ANGLE_DEG: Range = Range::closed(0.0, 180.0);

/// Most control steps, `ceil(time_limit / dt)`, one episode may take
/// (at the paper's 0.3 s: 16.7 h of simulated time; the step records of
/// one episode then take about 30 MB).
pub const MAX_STEPS: u64 = 200_000;
/// Sonars in a ring (`[sonar] mounts`; 360 allows a lidar of 1° beams).
pub const MAX_SONARS: usize = 360;
/// A sonar mount's offset from the robot's centre, metres.
pub const MOUNT_OFFSET: Range = Range::closed(-10.0, 10.0);
/// A mover's phase (seconds of head start along its path).
pub const PHASE: Range = Range::closed(0.0, 86_400.0);
/// `[uncertainty] level`.
pub const UNCERTAINTY_LEVEL: Range = Range::closed(0.0, 100.0);
/// `[uncertainty] heading_drift`, radians per period.
pub const HEADING_DRIFT: Range = Range::closed(0.0, std::f64::consts::PI);
/// Most static obstacles.
pub const MAX_OBSTACLES: usize = 1_000;
/// Most moving obstacles.
pub const MAX_MOVING: usize = 100;
/// Most vertices of one polygon.
pub const MAX_POLYGON_VERTICES: usize = 1_024;
/// Most vertices over all polygons (static and moving).
pub const MAX_TOTAL_VERTICES: usize = 8_192;
/// Most waypoints of one moving obstacle.
pub const MAX_WAYPOINTS: usize = 1_000;
/// Largest scenario file read, bytes.
pub const MAX_FILE_BYTES: u64 = 4 << 20;
/// Most elementary tests one episode may ask for, counted as
/// `steps × (8 · (rays_per_sonar + V) · E + W)` with `V` the vertices that
/// can give corner echoes (0 when `corner_echoes = false`), `E` the polygon
/// edges (bounds' walls included) and `W` the waypoints: an upper bound on
/// the ray–edge tests of the sonar model and the path lookups of the movers,
/// ignoring the bounding-box culling that makes real runs far cheaper.
/// The paper's scenarios ask for 5.5·10⁵ (paper-2) to 1.6·10⁶ (paper-1:
/// 400 steps × 8 · (5 + 20) · 20).
pub const MAX_WORK: f64 = 2.0e10;

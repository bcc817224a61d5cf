//! Episode metrics, after the navigation benchmarks (BARN, MRPB,
//! Arena-Rosnav): success, collision, time, path length, clearance,
//! switches, smoothness and SPL.

use serde::Serialize;

/// Who hit whom, when an episode ended in a collision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Contact {
    /// No collision.
    #[default]
    None,
    /// The robot's own motion brought it into contact: had it stood still
    /// during the last step, nothing would have touched it (always the case
    /// for a static obstacle).
    RobotHit,
    /// A moving obstacle ran into the robot: it would have touched the robot
    /// even had the robot stood still during the last step.
    HitByMover,
}

/// The metrics of one episode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    /// Scenario name.
    pub scenario: String,
    /// D_RT fell below the tolerance.
    pub reached: bool,
    /// The footprint touched an obstacle (the episode stops there).
    pub collision: bool,
    /// Who hit whom (`none` without a collision).
    pub contact: Contact,
    /// The navigator declared the target unreachable and the episode ended
    /// there ([`Navigator::gave_up`](crate::navigator::Navigator::gave_up)).
    pub gave_up: bool,
    /// Simulated time at the end, seconds.
    pub time_s: f64,
    /// Control steps taken.
    pub steps: usize,
    /// Length of the path of the robot's centre, metres.
    pub path_length_m: f64,
    /// Smallest footprint-to-obstacle distance over the episode, metres
    /// (capped at 10 m when nothing was ever near).
    pub min_clearance_m: f64,
    /// FLC-RT ↔ FLC-RO hand-overs.
    pub switches: u32,
    /// Final distance to the target, metres.
    pub final_distance_m: f64,
    /// Time with the footprint closer than [`SAFETY_DISTANCE_M`] to an
    /// obstacle (the clearance after each step, counted as one period),
    /// seconds.
    pub time_near_s: f64,
    /// Σ|Δθ| over the episode, radians (lower is smoother).
    pub total_turn_rad: f64,
    /// Mean |Δv|/T of the linear speed, m/s² (lower is smoother).
    pub mean_abs_accel: f64,
    /// Success weighted by path length against the straight start–target
    /// line: `reached · l / max(p, l)`. The straight line is a lower bound
    /// of the shortest collision-free path, so this is a lower bound of the
    /// true SPL.
    pub spl: f64,
}

/// Accumulates metrics step by step.
#[derive(Debug, Clone)]
pub struct MetricsAcc {
    path: f64,
    clearance: f64,
    turn: f64,
    accel_sum: f64,
    last_v: Option<f64>,
    near: f64,
}

/// Clearance reported when nothing comes within this distance, metres.
pub const CLEARANCE_CAP: f64 = 10.0;

/// The safety distance of [`Metrics::time_near_s`], metres: footprint to
/// obstacle, as BARN and MRPB count time spent close to obstacles. 0.2 m
/// lets a robot centred in the narrowest generated corridor (0.9 m wide,
/// 0.43 m robot: 0.235 m each side) count as safe.
pub const SAFETY_DISTANCE_M: f64 = 0.2;

impl Default for MetricsAcc {
    fn default() -> Self {
        MetricsAcc {
            path: 0.0,
            clearance: CLEARANCE_CAP,
            turn: 0.0,
            accel_sum: 0.0,
            last_v: None,
            near: 0.0,
        }
    }
}

impl MetricsAcc {
    /// Records one step: distance moved, heading change, linear speed and
    /// the clearance after it.
    pub fn add(&mut self, moved: f64, dtheta: f64, v: f64, dt: f64, clearance: f64) {
        self.path += moved;
        self.turn += dtheta.abs();
        if let Some(lv) = self.last_v {
            self.accel_sum += (v - lv).abs() / dt;
        }
        self.last_v = Some(v);
        self.clearance = self.clearance.min(clearance);
        if clearance < SAFETY_DISTANCE_M {
            self.near += dt;
        }
    }

    /// The distance up to which the next clearance must be exact: the
    /// smallest clearance so far, but at least [`SAFETY_DISTANCE_M`] (the
    /// simulator culls its clearance queries with it; a culled query
    /// returns this bound, which changes neither the minimum nor the time
    /// near obstacles).
    pub fn clearance(&self) -> f64 {
        self.clearance.max(SAFETY_DISTANCE_M)
    }

    /// Finishes the metrics.
    #[allow(clippy::too_many_arguments)]
    pub fn finish(
        &self,
        scenario: &str,
        reached: bool,
        collision: bool,
        time_s: f64,
        steps: usize,
        switches: u32,
        final_distance_m: f64,
        straight_m: f64,
    ) -> Metrics {
        let spl =
            if reached && straight_m > 0.0 { straight_m / self.path.max(straight_m) } else { 0.0 };
        Metrics {
            scenario: scenario.to_string(),
            reached,
            collision,
            contact: Contact::None,
            gave_up: false,
            time_s,
            steps,
            path_length_m: self.path,
            min_clearance_m: self.clearance,
            switches,
            final_distance_m,
            time_near_s: self.near,
            total_turn_rad: self.turn,
            mean_abs_accel: if steps > 1 { self.accel_sum / (steps - 1) as f64 } else { 0.0 },
            spl,
        }
    }
}

/// A plain-text table of metrics, one row per scenario.
pub fn table(rows: &[Metrics]) -> String {
    let mut s = format!(
        "{:<12} {:>7} {:>9} {:>8} {:>6} {:>8} {:>9} {:>8} {:>8} {:>6}\n",
        "scenario",
        "reached",
        "collision",
        "time_s",
        "steps",
        "path_m",
        "clear_m",
        "switches",
        "turn_rad",
        "spl"
    );
    for m in rows {
        s.push_str(&format!(
            "{:<12} {:>7} {:>9} {:>8.1} {:>6} {:>8.2} {:>9.3} {:>8} {:>8.2} {:>6.3}\n",
            m.scenario,
            m.reached,
            m.collision,
            m.time_s,
            m.steps,
            m.path_length_m,
            m.min_clearance_m,
            m.switches,
            m.total_turn_rad,
            m.spl
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_near_counts_periods_below_the_safety_distance() {
        let mut acc = MetricsAcc::default();
        // Clearances 0.5, 0.19, 0.05, 0.2 (not below), 0.1 with T = 0.3:
        // three periods near, 0.9 s; the minimum is 0.05.
        for c in [0.5, 0.19, 0.05, 0.2, 0.1] {
            acc.add(0.1, 0.0, 0.3, 0.3, c);
        }
        let m = acc.finish("s", false, false, 1.5, 5, 0, 1.0, 2.0);
        assert!((m.time_near_s - 0.9).abs() < 1e-12, "{}", m.time_near_s);
        assert_eq!(m.min_clearance_m, 0.05);
        // The cull bound never drops below the safety distance.
        assert_eq!(acc.clearance(), SAFETY_DISTANCE_M);
    }
}

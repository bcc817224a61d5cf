//! Uncertainty beyond sonar noise, for the type-2 versus type-1 study: the
//! `[uncertainty]` table of a scenario. Each source is one file:
//!
//! - [`actuator`]: wheel-speed noise and slip;
//! - [`calibration`]: a bias and a scale error on each sonar's range;
//! - [`odometry`]: heading drift in the pose the navigator is given;
//! - [`latency`]: commands applied one or more control periods late;
//! - [`inertia`]: wheel speeds that change at a limited acceleration.
//!
//! (Sonar range noise and dropouts are the `[sonar]` table's.)
//!
//! Every source draws from its own random stream, seeded from the episode
//! seed and the source's tag ([`stream_seed`], shared with the scene
//! generator and the sonar), and draws the same number of
//! numbers every step whatever the navigator does. Two navigators run on the
//! same episode therefore meet identical disturbances (paired episodes,
//! BENCH-NOTES), and a source switched off leaves the others' streams alone.
//!
//! `level` scales every magnitude at once (0: none; the study's combined
//! uncertainty axis); `latency_steps` and `wheel_accel` are not scaled.

pub mod actuator;
pub mod calibration;
pub mod inertia;
pub mod latency;
pub mod odometry;

pub use crate::families::split::{Source, stream_seed};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The `[uncertainty]` table. Every magnitude defaults to 0 (none).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct UncertaintyConfig {
    /// Multiplies every magnitude below (not `latency_steps`), ≥ 0.
    pub level: f64,
    /// Wheel-speed noise: each wheel's speed is multiplied by `1 + ε`,
    /// `ε ~ N(0, wheel_noise²)`, drawn per wheel and step.
    pub wheel_noise: f64,
    /// Slip: each wheel loses a fraction `s ~ U(0, slip)` of its speed,
    /// drawn per wheel and step (in `[0, 1]` after scaling).
    pub slip: f64,
    /// Sonar bias: each sonar reads `k_i·r + b_i` with `b_i ~ N(0,
    /// sonar_bias²)` metres, drawn once per episode.
    pub sonar_bias: f64,
    /// Sonar scale error: `k_i ~ N(1, sonar_scale²)`, drawn once per episode.
    pub sonar_scale: f64,
    /// Heading drift of the pose estimate: a random walk with steps
    /// `N(0, heading_drift²)` radians per control period.
    pub heading_drift: f64,
    /// Commands take effect this many control periods late (0–10).
    pub latency_steps: usize,
    /// Each wheel's speed changes by at most this much per second, m/s²
    /// (0: at once, the kinematic model's default).
    pub wheel_accel: f64,
}

impl Default for UncertaintyConfig {
    fn default() -> Self {
        UncertaintyConfig {
            level: 1.0,
            wheel_noise: 0.0,
            slip: 0.0,
            sonar_bias: 0.0,
            sonar_scale: 0.0,
            heading_drift: 0.0,
            latency_steps: 0,
            wheel_accel: 0.0,
        }
    }
}

impl UncertaintyConfig {
    /// The study's combined uncertainty at `level` (level 1: 5 % wheel
    /// noise, up to 5 % slip, 2 cm bias and 2 % scale error per sonar,
    /// 0.5° of heading drift per period, no latency).
    ///
    /// ```
    /// use nav_robot::uncertainty::UncertaintyConfig;
    /// let u = UncertaintyConfig::combined(2.0);
    /// assert_eq!(u.level, 2.0);
    /// assert!((u.scaled().wheel_noise - 0.10).abs() < 1e-15);
    /// ```
    pub fn combined(level: f64) -> UncertaintyConfig {
        UncertaintyConfig {
            level,
            wheel_noise: 0.05,
            slip: 0.05,
            sonar_bias: 0.02,
            sonar_scale: 0.02,
            heading_drift: 0.5f64.to_radians(),
            latency_steps: 0,
            wheel_accel: 0.0,
        }
    }

    /// The magnitudes with `level` applied (level 1 afterwards).
    pub fn scaled(&self) -> UncertaintyConfig {
        let k = self.level;
        UncertaintyConfig {
            level: 1.0,
            wheel_noise: k * self.wheel_noise,
            slip: (k * self.slip).min(1.0),
            sonar_bias: k * self.sonar_bias,
            sonar_scale: k * self.sonar_scale,
            heading_drift: k * self.heading_drift,
            latency_steps: self.latency_steps,
            wheel_accel: self.wheel_accel,
        }
    }

    /// The largest `latency_steps` a scenario may ask for.
    pub const MAX_LATENCY_STEPS: usize = 10;

    /// Checks every number: finite and ≥ 0, slip ≤ 1 after scaling, latency
    /// ≤ [`Self::MAX_LATENCY_STEPS`]. Returns the first offending key.
    pub fn check(&self) -> Result<(), &'static str> {
        for (v, key) in [
            (self.level, "level"),
            (self.wheel_noise, "wheel_noise"),
            (self.slip, "slip"),
            (self.sonar_bias, "sonar_bias"),
            (self.sonar_scale, "sonar_scale"),
            (self.heading_drift, "heading_drift"),
            (self.wheel_accel, "wheel_accel"),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(key);
            }
        }
        if self.level * self.slip > 1.0 {
            return Err("slip");
        }
        if self.latency_steps > Self::MAX_LATENCY_STEPS {
            return Err("latency_steps");
        }
        Ok(())
    }
}

/// A stream for `source` in the episode seeded `episode_seed`.
pub fn stream(episode_seed: u64, source: Source) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(stream_seed(episode_seed, source))
}

/// Every disturbance of one episode, with its state.
#[derive(Debug, Clone)]
pub struct Disturbances {
    /// Wheel noise and slip.
    pub actuator: actuator::Actuator,
    /// Per-sonar bias and scale.
    pub calibration: calibration::Calibration,
    /// Heading drift.
    pub odometry: odometry::Odometry,
    /// The command queue.
    pub latency: latency::Latency,
    /// The wheels' acceleration limit.
    pub inertia: inertia::Inertia,
}

impl Disturbances {
    /// The disturbances of `config` for an episode seeded `seed`, on a ring
    /// of `sonars` sonars.
    pub fn new(config: &UncertaintyConfig, seed: u64, sonars: usize) -> Disturbances {
        let c = config.scaled();
        Disturbances {
            actuator: actuator::Actuator::new(
                c.wheel_noise,
                c.slip,
                stream(seed, Source::Actuator),
            ),
            calibration: calibration::Calibration::new(
                c.sonar_bias,
                c.sonar_scale,
                sonars,
                &mut stream(seed, Source::Calibration),
            ),
            odometry: odometry::Odometry::new(c.heading_drift, stream(seed, Source::Odometry)),
            latency: latency::Latency::new(c.latency_steps),
            inertia: inertia::Inertia::new(c.wheel_accel),
        }
    }
}

//! Episode seeds, the `dev`/`test` split, and one random stream per noise
//! source.
//!
//! **Episode seeds.** [`episode_seed`] maps (base seed, family, split,
//! episode index) to a 64-bit seed: the SplitMix64 finaliser ([`mix64`], a
//! bijection of `u64`) is folded over the base seed, the family's tag and
//! the index, shifted to 63 bits (every seed fits a TOML integer, which is
//! an `i64`), and the lowest bit of the result is then replaced by the
//! split: 0 for [`Split::Dev`], 1 for [`Split::Test`]. A dev seed is even and
//! a test seed is odd, so the two sets are disjoint for every base seed,
//! family and index (whatever collisions the hash may have within one
//! split). Tune on `dev`, report on `test`.
//!
//! **Streams.** Each random source of an episode (the scene generator, the
//! sonar noise, later odometry or actuation noise) gets its own seed
//! [`stream_seed`]`(episode_seed, source)`, so that a navigator that
//! consumes one stream faster than another (or a new source added later)
//! never shifts the others: two navigators on the same episode see the same
//! scene, the same sonar noise sequence and the same mover timing
//! (`BENCH-NOTES.md`, *Paired episodes*).

use super::Family;

/// Which half of the seeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    /// Seeds for tuning and development (even seeds).
    Dev,
    /// Seeds for reported numbers (odd seeds).
    Test,
}

impl Split {
    /// The lowest bit of every seed of this split.
    pub fn bit(self) -> u64 {
        match self {
            Split::Dev => 0,
            Split::Test => 1,
        }
    }

    /// The lower-case name (`dev`, `test`).
    pub fn name(self) -> &'static str {
        match self {
            Split::Dev => "dev",
            Split::Test => "test",
        }
    }
}

/// A random source of an episode, each with its own stream.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Source {
    /// The scene generator (obstacles, start, target, movers).
    Scene,
    /// The sonar ring's noise and dropouts (the scenario's `seed`).
    Sonar,
    /// Wheel-speed noise and slip (`[uncertainty]`).
    Actuator,
    /// Sonar bias and scale errors (`[uncertainty]`).
    Calibration,
    /// Heading drift of the pose estimate (`[uncertainty]`).
    Odometry,
}

impl Source {
    /// A fixed tag per source. Never renumber: it would change every
    /// stream of that source.
    pub fn tag(self) -> u64 {
        match self {
            Source::Scene => 0x0053_4345_4E45,       // "SCENE"
            Source::Sonar => 0x0053_4F4E_4152,       // "SONAR"
            Source::Actuator => 0x0041_4354_5541,    // "ACTUA"
            Source::Calibration => 0x0043_414C_4942, // "CALIB"
            Source::Odometry => 0x004F_444F_4D45,    // "ODOME"
        }
    }
}

/// The SplitMix64 finaliser (Steele, Lea & Flood 2014, *Fast splittable
/// pseudorandom number generators*): a bijection of `u64` that mixes every
/// input bit into every output bit.
///
/// ```
/// use nav_robot::families::split::mix64;
/// // The first output of SplitMix64 seeded with 0 is mix64(0x9E3779B97F4A7C15).
/// assert_eq!(mix64(0x9E37_79B9_7F4A_7C15), 0xE220_A839_7B1D_CDAF);
/// ```
pub fn mix64(x: u64) -> u64 {
    let mut z = x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// The seed of episode `index` of `family` in `split`, from `base`. Dev
/// seeds are even, test seeds odd: the sets are disjoint.
///
/// ```
/// use nav_robot::families::{clutter, split::{Split, episode_seed}};
/// let d = episode_seed(1, clutter::FAMILY, Split::Dev, 0);
/// let t = episode_seed(1, clutter::FAMILY, Split::Test, 0);
/// assert_eq!((d % 2, t % 2), (0, 1));
/// assert_eq!(d, episode_seed(1, clutter::FAMILY, Split::Dev, 0));
/// ```
pub fn episode_seed(base: u64, family: Family, split: Split, index: u64) -> u64 {
    let h = mix64(mix64(mix64(base.wrapping_add(GOLDEN)) ^ family.tag()).wrapping_add(index));
    ((h >> 1) & !1) | split.bit()
}

/// The seed of `source`'s stream in the episode with seed `episode_seed`
/// (63 bits, like the episode seeds).
///
/// ```
/// use nav_robot::families::split::{Source, stream_seed};
/// assert_ne!(stream_seed(7, Source::Scene), stream_seed(7, Source::Sonar));
/// assert_eq!(stream_seed(7, Source::Sonar), stream_seed(7, Source::Sonar));
/// ```
pub fn stream_seed(episode_seed: u64, source: Source) -> u64 {
    mix64(mix64(episode_seed ^ GOLDEN).wrapping_add(source.tag())) >> 1
}

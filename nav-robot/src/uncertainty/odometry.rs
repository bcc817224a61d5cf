//! Odometry drift: the navigator is given the true position but a heading
//! that drifts by a random walk, `δ_{k+1} = δ_k + N(0, σ²)` per control
//! period (one normal drawn every step).

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// The heading drift.
#[derive(Debug, Clone)]
pub struct Odometry {
    sigma: f64,
    drift: f64,
    rng: ChaCha8Rng,
}

impl Odometry {
    /// Drift with step σ (radians per period), starting at 0.
    pub fn new(sigma: f64, rng: ChaCha8Rng) -> Odometry {
        Odometry { sigma, drift: 0.0, rng }
    }

    /// The heading error for this step (after this step's increment).
    pub fn advance(&mut self) -> f64 {
        let z: f64 = self.rng.sample(StandardNormal);
        self.drift += self.sigma * z;
        self.drift
    }
}

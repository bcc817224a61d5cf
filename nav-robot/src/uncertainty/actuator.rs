//! Wheel-speed noise and slip: what the wheels do differs from what was
//! commanded. Each wheel's speed becomes `v·(1 + ε)·(1 − s)` with
//! `ε ~ N(0, σ²)` and `s ~ U(0, slip)`, drawn per wheel and step; both draws
//! happen every step, whatever σ and slip are.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// The actuator disturbance.
#[derive(Debug, Clone)]
pub struct Actuator {
    sigma: f64,
    slip: f64,
    rng: ChaCha8Rng,
}

impl Actuator {
    /// Noise σ (fraction of the speed) and the largest slip fraction.
    pub fn new(sigma: f64, slip: f64, rng: ChaCha8Rng) -> Actuator {
        Actuator { sigma, slip, rng }
    }

    /// The wheel speeds `(v_r, v_l)` as the wheels turn them this step.
    pub fn apply(&mut self, v_r: f64, v_l: f64) -> (f64, f64) {
        let mut wheel = |v: f64| {
            let e: f64 = self.rng.sample(StandardNormal);
            let u: f64 = self.rng.random();
            v * (1.0 + self.sigma * e) * (1.0 - self.slip * u)
        };
        let r = wheel(v_r);
        (r, wheel(v_l))
    }
}

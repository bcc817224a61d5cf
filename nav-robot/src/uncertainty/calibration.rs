//! Sonar miscalibration: sonar `i` reads `k_i·r + b_i` instead of `r`, with
//! `b_i ~ N(0, bias²)` metres and `k_i ~ N(1, scale²)` drawn once per
//! episode. Readings at the maximum range (no echo, dropouts) stay there;
//! the rest are clamped to the sonar's range.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// Per-sonar bias and scale.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    bias: Vec<f64>,
    scale: Vec<f64>,
}

impl Calibration {
    /// Draws the errors of `sonars` sonars (two normals per sonar, bias
    /// first, always drawn).
    pub fn new(bias: f64, scale: f64, sonars: usize, rng: &mut ChaCha8Rng) -> Calibration {
        let mut b = Vec::with_capacity(sonars);
        let mut k = Vec::with_capacity(sonars);
        for _ in 0..sonars {
            let zb: f64 = rng.sample(StandardNormal);
            let zk: f64 = rng.sample(StandardNormal);
            b.push(bias * zb);
            k.push(1.0 + scale * zk);
        }
        Calibration { bias: b, scale: k }
    }

    /// Applies the errors to one scan's readings in place.
    pub fn apply(&self, ranges: &mut [f64], min_range: f64, max_range: f64) {
        for ((r, b), k) in ranges.iter_mut().zip(&self.bias).zip(&self.scale) {
            if *r < max_range {
                *r = (k * *r + b).clamp(min_range, max_range);
            }
        }
    }

    /// True when every sonar is exact (bias 0, scale 1).
    pub fn is_exact(&self) -> bool {
        self.bias.iter().all(|&b| b == 0.0) && self.scale.iter().all(|&k| k == 1.0)
    }
}

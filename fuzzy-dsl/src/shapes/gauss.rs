//! The Gaussian `gauss(mean, sigma)`.

use super::prelude::*;

/// Gaussian `h · exp(−(x − mean)² / (2σ²))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gauss {
    /// Centre.
    pub mean: f64,
    /// Standard deviation (> 0).
    pub sigma: f64,
    /// Height.
    pub h: f64,
}

impl Shape for Gauss {
    const NAME: &'static str = "gauss";
    const FLL: Option<&'static str> = Some("Gaussian");
    const PIECEWISE_LINEAR: bool = false;

    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        F::lit(self.h) * unit(x, F::lit(self.mean), F::lit(self.sigma))
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.mean, 0.0, 0.0, 0.0], 1)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.mean, self.mean]
    }


    /// Positive everywhere (mathematically; far tails may underflow to 0).
    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

    /// Over a Gaussian with the same mean (`gauss_uncertain_sigma`, or
    /// `gauss(m, σ₂) lower gauss(m, σ₁) height h`): the UMF is kept, the
    /// lower σ and height move to `u + s·(l − u)` (Mendel 2017, §6.3: the
    /// FOU of an uncertain standard deviation), clamped above scale 1 while
    /// both stay positive.
    #[cfg(feature = "std")]
    fn scale_fou(&self, lower: &Mf, scale: f64, _: Universe) -> Option<It2Set> {
        let Mf::Gauss { mean, sigma: s2, h: h2 } = *lower else { return None };
        if mean != self.mean {
            return None;
        }
        let upper = Mf::from(*self);
        if scale == 0.0 {
            return Some(It2Set::type1(upper));
        }
        let lower = |s: f64| Gauss { mean, sigma: lerp(self.sigma, s2, s), h: lerp(self.h, h2, s) };
        let valid = |s: f64| {
            let l = lower(s);
            l.sigma > 0.0 && l.h > 0.0
        };
        Some(It2Set { upper, lower: lower(clamp(scale, valid)).into() })
    }
}

impl Callable for Gauss {
    /// `sigma > 0`, `mean` in the universe.
    const RULES: Rules = Rules { positive: &[1], located: &[0], ..Rules::NONE };
    const WORDS: &'static str = "a Gaussian";
}

/// The unit Gaussian `exp(−(x − mean)² / (2σ²))`.
#[inline(always)]
pub(super) fn unit<F: Float>(x: F, mean: F, sigma: F) -> F {
    let z = (x - mean) / sigma;
    F::exp(-F::lit(0.5) * z * z)
}

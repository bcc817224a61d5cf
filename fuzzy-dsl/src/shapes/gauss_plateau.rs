//! The upper MF of a Gaussian with uncertain mean `m ∈ [m1, m2]`
//! (Mendel, *Uncertain Rule-Based Fuzzy Systems*, 2nd ed., §6.3), built by
//! `gauss_uncertain_mean`.

use super::gauss::unit;
use super::prelude::*;

/// The UMF of a Gaussian with uncertain mean `m ∈ [m1, m2]`: the left
/// Gaussian below `m1`, `h` on `[m1, m2]`, the right Gaussian above `m2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussPlateau {
    /// Smallest mean.
    pub m1: f64,
    /// Largest mean.
    pub m2: f64,
    /// Standard deviation (> 0).
    pub sigma: f64,
    /// Height.
    pub h: f64,
}

impl Shape for GaussPlateau {
    const NAME: &'static str = "gauss plateau";
    // Exported as `GaussianProduct` ([`Shape::fll`] below).
    const FLL: Option<&'static str> = None;
    const PIECEWISE_LINEAR: bool = false;

    /// The left Gaussian below `m1`, `h` on `[m1, m2]`, the right one above `m2`.
    #[inline(always)]
    fn eval<F: Float>(&self, x: F, _: [F; 2]) -> F {
        let (m1, m2, sigma, h) = (F::lit(self.m1), F::lit(self.m2), F::lit(self.sigma), F::lit(self.h));
        if x < m1 {
            h * unit(x, m1, sigma)
        } else if x > m2 {
            h * unit(x, m2, sigma)
        } else {
            h
        }
    }

    fn support(&self) -> Option<(f64, f64)> {
        None
    }

    fn breakpoints(&self) -> ([f64; 4], usize) {
        ([self.m1, self.m2, 0.0, 0.0], 2)
    }

    fn peaks(&self) -> [f64; 2] {
        [self.m1, self.m2]
    }

    /// `GaussianProduct(m1, σ, m2, σ)`: the left Gaussian below m1, 1 on
    /// [m1, m2], the right one above m2: exactly the plateau.
    #[cfg(feature = "std")]
    fn fll(&self) -> Result<(&'static str, Vec<f64>), &'static str> {
        Ok(("GaussianProduct", vec![self.m1, self.sigma, self.m2, self.sigma]))
    }


    #[cfg(feature = "std")]
    fn positive_set(&self) -> Option<Piece> {
        None
    }

    /// Over its valley (`gauss_uncertain_mean(m1, m2, σ)`): the mean
    /// interval is scaled about its centre `c = (m1 + m2)/2`:
    /// `m1' = c − s(c − m1)`, `m2' = c + s(m2 − c)`, σ and the height kept,
    /// the spread clamped so that both means stay in `universe`. Both MFs
    /// change; at scale 0 both become `gauss(c, σ)`.
    #[cfg(feature = "std")]
    fn scale_fou(&self, lower: &Mf, scale: f64, u: Universe) -> Option<It2Set> {
        let GaussPlateau { m1, m2, sigma, h } = *self;
        let Mf::GaussValley { m1: n1, m2: n2, sigma: s2, h: h2 } = *lower else { return None };
        if (m1, m2, sigma, h) != (n1, n2, s2, h2) {
            return None;
        }
        let c = 0.5 * (m1 + m2);
        if scale == 0.0 {
            return Some(It2Set::type1(Mf::Gauss { mean: c, sigma, h }));
        }
        let half = 0.5 * (m2 - m1);
        let room = (c - u.lo).min(u.hi - c);
        let s = if half * scale > room { room / half } else { scale };
        let (n1, n2) = (c - s * (c - m1), c + s * (m2 - c));
        Some(It2Set {
            upper: Mf::GaussPlateau { m1: n1, m2: n2, sigma, h },
            lower: Mf::GaussValley { m1: n1, m2: n2, sigma, h },
        })
    }
}

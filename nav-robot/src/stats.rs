//! Statistics for benchmark results: the Wilson score interval of a rate
//! and McNemar's exact test for two navigators on the same episodes
//! (definitions in `BENCH-NOTES.md`).
//!
//! - Wilson (1927), *Probable inference, the law of succession, and
//!   statistical inference*: for `k` successes in `n` trials and
//!   `z = 1.959964` (95 %), centre `(k + z²/2)/(n + z²)` and half-width
//!   `z/(n + z²)·√(k(n − k)/n + z²/4)`. Unlike the normal approximation it
//!   stays inside [0, 1] and gives a non-zero upper bound for 0 of n.
//! - McNemar (1947), exact form: only discordant pairs count (`b` = A
//!   succeeds where B fails, `c` = the reverse); the two-sided p-value is
//!   `min(1, 2·P[X ≤ min(b, c)])` with `X ~ Binomial(b + c, ½)`.

use serde::Serialize;

/// The normal quantile of a two-sided 95 % interval.
pub const Z95: f64 = 1.959964;

/// A rate with its Wilson 95 % interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rate {
    /// Successes.
    pub k: u64,
    /// Trials.
    pub n: u64,
    /// `k / n` (0 when `n = 0`).
    pub rate: f64,
    /// Lower end of the Wilson 95 % interval.
    pub lo: f64,
    /// Upper end of the Wilson 95 % interval.
    pub hi: f64,
}

/// `k` of `n` with its Wilson 95 % interval. `n = 0` gives the
/// uninformative interval [0, 1]; `k > n` is clamped to `n`.
///
/// ```
/// use nav_robot::stats::wilson;
/// let r = wilson(0, 10);
/// assert_eq!(r.lo, 0.0);
/// assert!((r.hi - 0.2775).abs() < 1e-4);
/// ```
pub fn wilson(k: u64, n: u64) -> Rate {
    if n == 0 {
        return Rate { k: 0, n: 0, rate: 0.0, lo: 0.0, hi: 1.0 };
    }
    let k = k.min(n);
    let (kf, nf) = (k as f64, n as f64);
    let z2 = Z95 * Z95;
    let centre = (kf + z2 / 2.0) / (nf + z2);
    let half = Z95 / (nf + z2) * (kf * (nf - kf) / nf + z2 / 4.0).sqrt();
    // At k = 0 (k = n) the lower (upper) end is 0 (1) exactly; rounding
    // could leave ±1e-17.
    let lo = if k == 0 { 0.0 } else { (centre - half).max(0.0) };
    let hi = if k == n { 1.0 } else { (centre + half).min(1.0) };
    Rate { k, n, rate: kf / nf, lo, hi }
}

/// Natural log of `P[X ≤ k]` for `X ~ Binomial(n, ½)`, `k ≤ n/2`.
///
/// The terms `C(n, i)` for `i ≤ k ≤ n/2` grow with `i`, so the sum is taken
/// relative to the largest, `C(n, k)`: `Σ_{i≤k} C(n,i)/C(n,k)` with the
/// ratio `C(n, i−1)/C(n, i) = i/(n − i + 1)`, stopping once the terms fall
/// below 1e-17 of the sum. `ln C(n, k)` is accumulated as
/// `Σ_{i<k} ln((n − i)/(i + 1))`. Everything stays in log space, so
/// `n = 10⁶` gives `ln P ≈ −6.9·10⁵` without underflow.
fn ln_binomial_half_cdf(k: u64, n: u64) -> f64 {
    debug_assert!(2 * k <= n);
    let nf = n as f64;
    let mut ln_c = 0.0;
    for i in 0..k {
        ln_c += ((nf - i as f64) / (i as f64 + 1.0)).ln();
    }
    let mut sum = 1.0;
    let mut term = 1.0;
    let mut i = k;
    while i > 0 {
        term *= i as f64 / (nf - i as f64 + 1.0);
        sum += term;
        if term < 1e-17 * sum {
            break;
        }
        i -= 1;
    }
    ln_c - nf * std::f64::consts::LN_2 + sum.ln()
}

/// McNemar's exact two-sided p-value for `b` and `c` discordant pairs:
/// `min(1, 2·P[X ≤ min(b, c)])`, `X ~ Binomial(b + c, ½)`; 1 when there
/// are no discordant pairs.
///
/// ```
/// use nav_robot::stats::mcnemar_exact;
/// // b = 0, c = 5: 2·(½)⁵ = 0.0625.
/// assert!((mcnemar_exact(0, 5) - 0.0625).abs() < 1e-15);
/// ```
pub fn mcnemar_exact(b: u64, c: u64) -> f64 {
    let n = b + c;
    if n == 0 {
        return 1.0;
    }
    let k = b.min(c);
    let ln_p = std::f64::consts::LN_2 + ln_binomial_half_cdf(k, n);
    ln_p.exp().min(1.0)
}

/// Why a paired comparison could not be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PairingError {
    /// The two outcome lists cover different numbers of episodes.
    #[error("paired outcomes need the same episodes: {a} for A, {b} for B")]
    LengthMismatch {
        /// Episodes of A.
        a: usize,
        /// Episodes of B.
        b: usize,
    },
}

/// Two navigators' successes on the same episodes, McNemar's test and each
/// one's success rate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairedSummary {
    /// Episodes.
    pub n: u64,
    /// Both succeeded.
    pub both: u64,
    /// A succeeded, B failed (McNemar's `b`).
    pub only_a: u64,
    /// B succeeded, A failed (McNemar's `c`).
    pub only_b: u64,
    /// Both failed.
    pub neither: u64,
    /// A's success rate with its Wilson interval.
    pub rate_a: Rate,
    /// B's success rate with its Wilson interval.
    pub rate_b: Rate,
    /// McNemar's exact two-sided p-value.
    pub p_value: f64,
}

impl PairedSummary {
    /// Compares success lists of A and B, index `i` being the same episode
    /// (scene, seeds and mover timing) for both.
    pub fn from_outcomes(a: &[bool], b: &[bool]) -> Result<PairedSummary, PairingError> {
        if a.len() != b.len() {
            return Err(PairingError::LengthMismatch { a: a.len(), b: b.len() });
        }
        let (mut both, mut only_a, mut only_b, mut neither) = (0, 0, 0, 0);
        for (&x, &y) in a.iter().zip(b) {
            match (x, y) {
                (true, true) => both += 1,
                (true, false) => only_a += 1,
                (false, true) => only_b += 1,
                (false, false) => neither += 1,
            }
        }
        let n = a.len() as u64;
        Ok(PairedSummary {
            n,
            both,
            only_a,
            only_b,
            neither,
            rate_a: wilson(both + only_a, n),
            rate_b: wilson(both + only_b, n),
            p_value: mcnemar_exact(only_a, only_b),
        })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) {
        assert!((a - b).abs() <= tol, "{a} vs {b}");
    }

    #[test]
    fn wilson_against_hand_values() {
        // z² = 3.841459. k = 0, n = 10: centre = 1.920730/13.841459 =
        // 0.138766, half = (1.959964/13.841459)·√0.960365 = 0.138766:
        // [0, 0.277533].
        let r = wilson(0, 10);
        assert_eq!(r.lo, 0.0);
        close(r.hi, 0.277533, 1e-6);
        // k = 5, n = 10: centre 0.5, half = 0.141601·√(2.5 + 0.960365)
        // = 0.263407: [0.236593, 0.763407].
        let r = wilson(5, 10);
        close(r.lo, 0.236593, 1e-6);
        close(r.hi, 0.763407, 1e-6);
        // k = 10, n = 10: the mirror of 0 of 10: [0.722467, 1].
        let r = wilson(10, 10);
        close(r.lo, 0.722467, 1e-6);
        assert_eq!(r.hi, 1.0);
        // k = 1, n = 100: centre = 2.920730/103.841459 = 0.028127,
        // half = (1.959964/103.841459)·√(0.99 + 0.960365) = 0.026359:
        // [0.001767, 0.054486].
        let r = wilson(1, 100);
        close(r.lo, 0.001767, 1e-6);
        close(r.hi, 0.054486, 1e-6);
        // k = 182, n = 10000 (paper-1's 1.8 % of timeouts): centre =
        // 183.920730/10003.841459 = 0.018385, half = (1.959964/10003.841)
        // ·√(178.6876 + 0.960365) = 0.002626: [0.015759, 0.021011].
        let r = wilson(182, 10_000);
        close(r.lo, 0.015759, 1e-6);
        close(r.hi, 0.021011, 1e-6);
        close(r.rate, 0.0182, 1e-15);
        // n = 0: nothing known.
        assert_eq!((wilson(0, 0).lo, wilson(0, 0).hi), (0.0, 1.0));
    }

    #[test]
    fn mcnemar_small_by_explicit_binomial_sums() {
        // b = 2, c = 8: n = 10, P[X ≤ 2] = (1 + 10 + 45)/1024, p = 112/1024.
        close(mcnemar_exact(2, 8), 112.0 / 1024.0, 1e-15);
        close(mcnemar_exact(8, 2), 112.0 / 1024.0, 1e-15);
        // b = c = 3: P[X ≤ 3] = (1 + 6 + 15 + 20)/64 = 42/64, doubled > 1: p = 1.
        assert_eq!(mcnemar_exact(3, 3), 1.0);
        // b = 1, c = 20: n = 21, 2·(1 + 21)/2²¹ = 44/2097152.
        close(mcnemar_exact(1, 20), 44.0 / 2_097_152.0, 1e-18);
        // b = 10, c = 30: 2·Σ_{i≤10} C(40, i)/2⁴⁰, the sum in exact integers
        // (0.0022214 by Python's math.comb).
        let mut sum: u128 = 0;
        let mut c: u128 = 1; // C(40, 0)
        for i in 0..=10u128 {
            sum += c;
            c = c * (40 - i) / (i + 1);
        }
        close(mcnemar_exact(10, 30), 2.0 * sum as f64 / 2f64.powi(40), 1e-15);
        close(mcnemar_exact(10, 30), 0.0022214337732293643, 1e-15);
        // No discordant pairs: no evidence.
        assert_eq!(mcnemar_exact(0, 0), 1.0);
    }

    #[test]
    fn mcnemar_large_is_stable() {
        // Reference values from mpmath at 40 digits (binomial(n, i) summed over
        // the 20 000 terms nearest k, far past where they matter).
        let cases = [
            (490_000, 510_000, -203.2172914886451),
            (499_000, 501_000, -3.08766556443273),
            (100, 200, -18.64196661974733),
            (1, 1000, -686.2374272783005),
            (499_500, 500_500, -1.146349729350993),
        ];
        for (b, c, ln_ref) in cases {
            let p = mcnemar_exact(b, c);
            close(p.ln(), ln_ref, 1e-7 * ln_ref.abs().max(1.0));
        }
        // Far in the tail the value underflows to 0, never NaN.
        assert_eq!(mcnemar_exact(0, 1_000_000), 0.0);
        assert_eq!(mcnemar_exact(500_000, 500_000), 1.0);
    }

    #[test]
    fn paired_summary_counts() {
        let a = [true, true, false, true, false, true];
        let b = [true, false, false, false, true, true];
        let s = PairedSummary::from_outcomes(&a, &b).unwrap();
        assert_eq!((s.n, s.both, s.only_a, s.only_b, s.neither), (6, 2, 2, 1, 1));
        assert_eq!((s.rate_a.k, s.rate_b.k), (4, 3));
        // b = 2, c = 1: 2·P[X ≤ 1], n = 3: 2·4/8 = 1.
        assert_eq!(s.p_value, 1.0);
        assert_eq!(
            PairedSummary::from_outcomes(&a, &b[..3]),
            Err(PairingError::LengthMismatch { a: 6, b: 3 })
        );
    }
}

//! The spike `spike(center, width)` (FuzzyLite's `Spike`).

/// `h · exp(−|10 / width · (x − center)|)`: `h` at the centre, `h · e⁻⁵` at
/// `center ± width / 2`.
#[inline(always)]
pub(super) fn eval(x: f64, center: f64, width: f64, h: f64) -> f64 {
    h * libm::exp(-libm::fabs(10.0 / width * (x - center)))
}

//! The sigmoid `sigmoid(inflection, slope)` (FuzzyLite's `Sigmoid`).

/// `h / (1 + exp(−slope · (x − inflection)))`: `h/2` at the inflection,
/// rising for a positive slope, falling for a negative one.
#[inline(always)]
pub(super) fn eval(x: f64, inflection: f64, slope: f64, h: f64) -> f64 {
    h / (1.0 + libm::exp(-slope * (x - inflection)))
}

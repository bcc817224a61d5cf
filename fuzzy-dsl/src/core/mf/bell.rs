//! The generalised bell `bell(center, width, slope)` (FuzzyLite's `Bell`,
//! MATLAB's `gbellmf`).

/// `h / (1 + |(x − center) / width|^(2 · slope))`: `h` at the centre, `h/2`
/// at `center ± width`.
#[inline(always)]
pub(super) fn eval(x: f64, center: f64, width: f64, slope: f64, h: f64) -> f64 {
    h * (1.0 / (1.0 + libm::pow(libm::fabs((x - center) / width), 2.0 * slope)))
}

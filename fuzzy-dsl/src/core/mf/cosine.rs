//! The raised cosine `cosine(center, width)` (FuzzyLite's `Cosine`).

/// `h · (1 + cos(2π (x − center) / width)) / 2` on
/// `[center − width/2, center + width/2]`, 0 outside: `h` at the centre,
/// `h/2` at `center ± width/4`.
#[inline(always)]
pub(super) fn eval(x: f64, center: f64, width: f64, h: f64) -> f64 {
    if x < center - width / 2.0 || x > center + width / 2.0 {
        0.0
    } else {
        h * 0.5 * (1.0 + libm::cos(2.0 / width * core::f64::consts::PI * (x - center)))
    }
}

//! The rectangle `rectangle(start, end)` (FuzzyLite's `Rectangle`).

/// `h` on `[start, end]`, 0 elsewhere.
#[inline(always)]
pub(super) fn eval(x: f64, start: f64, end: f64, h: f64) -> f64 {
    if start <= x && x <= end { h } else { 0.0 }
}

//! The concave edge `concave(inflection, end)` (FuzzyLite's `Concave`).

/// Increasing (`inflection < end`): `h (e − i) / (2e − i − x)` left of `end`,
/// `h` from `end` on. Decreasing (`inflection > end`): the mirror image,
/// `h (i − e) / (i − 2e + x)` right of `end`. `h/2` at the inflection.
#[inline(always)]
pub(super) fn eval(x: f64, inflection: f64, end: f64, h: f64) -> f64 {
    if inflection <= end {
        if x < end { h * (end - inflection) / (2.0 * end - inflection - x) } else { h }
    } else if x > end {
        h * (inflection - end) / (inflection - 2.0 * end + x)
    } else {
        h
    }
}

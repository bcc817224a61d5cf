//! `discrete((x₁, y₁), (x₂, y₂), …)`: piecewise linear through the points,
//! constant beyond the first and last (FuzzyLite's `Discrete`).

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use super::{Build, Form, ShapeSpec};
use crate::core::{It2Set, Mf};

/// Two or more points, `x` strictly increasing and in the universe, `y` in
/// `[0, 1]` (the point checks of `validate::mf_checks`).
pub(super) const SPEC: ShapeSpec = ShapeSpec {
    keyword: "discrete",
    // The coordinates of one point.
    params: &["x", "y"],
    order: &[],
    strict: false,
    distinct: &[],
    positive: &[],
    // `x` lies in the universe.
    located: &[0],
    form: Form::Single,
    build: Build::Points(|points, h| {
        (points.len() >= 2).then(|| It2Set::type1(Mf::Discrete { points: intern(points), h }))
    }),
};

/// The `'static` copy of a point list that [`Mf::Discrete`] borrows (`Mf`
/// is `Copy`: it cannot own a `Vec`). Equal lists (bit for bit) share one
/// copy, so reloading a spec, or loading many specs with the same terms,
/// does not grow memory; each distinct list is kept for the life of the
/// process, like an interned name.
fn intern(points: &[(f64, f64)]) -> &'static [(f64, f64)] {
    type Pool = HashMap<Vec<(u64, u64)>, &'static [(f64, f64)]>;
    static POOL: OnceLock<Mutex<Pool>> = OnceLock::new();
    let key: Vec<(u64, u64)> = points.iter().map(|&(x, y)| (x.to_bits(), y.to_bits())).collect();
    // A panic elsewhere while holding the lock leaves the map intact.
    let mut pool =
        POOL.get_or_init(Mutex::default).lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    pool.entry(key).or_insert_with(|| Box::leak(points.to_vec().into_boxed_slice()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_lists_share_one_copy() {
        let a = intern(&[(0.0, 0.0), (1.0, 1.0)]);
        let b = intern(&[(0.0, 0.0), (1.0, 1.0)]);
        let c = intern(&[(0.0, 0.0), (1.0, 0.5)]);
        assert!(std::ptr::eq(a, b));
        assert!(!std::ptr::eq(a, c));
        assert_eq!(c, &[(0.0, 0.0), (1.0, 0.5)]);
        // -0.0 and 0.0 are different bits: different lists.
        assert!(!std::ptr::eq(intern(&[(-0.0, 0.0), (1.0, 1.0)]), a));
    }
}

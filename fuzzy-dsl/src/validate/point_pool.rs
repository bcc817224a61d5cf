//! The `'static` copies of the point lists that point-list shapes
//! ([`crate::shapes::Points`]) borrow.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// The `'static` copy of `points` (`Mf` is `Copy`: it cannot own a `Vec`).
/// Equal lists (bit for bit) share one copy, so reloading a spec, or
/// loading many specs with the same terms, does not grow memory; each
/// distinct list is kept for the life of the process, like an interned
/// name.
pub(crate) fn intern(points: &[(f64, f64)]) -> &'static [(f64, f64)] {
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

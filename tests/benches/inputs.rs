//! The benches' inputs: a module of `inference.rs` and `inference_min.rs`,
//! not a bench of its own.

/// `n` inputs spread over the universes `lo..hi` (deterministic: the same
/// points in every bench and every run).
pub fn inputs(lo: [f64; 2], hi: [f64; 2], n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = (k * 37 % n) as f64 / n as f64;
            let b = (k * 11 % n) as f64 / n as f64;
            [lo[0] + a * (hi[0] - lo[0]), lo[1] + b * (hi[1] - lo[1])]
        })
        .collect()
}

//! The rows of `pyit2fls_flc_rt_points.csv` (PyIT2FLS 0.9.0 outputs; see
//! `shared/reference/README.md`). Shared by the interpreter-side
//! (`fuzzy-dsl/tests/pyit2fls_reference.rs`) and generated-side
//! (`tests/reference.rs`) tests, which include this file with `#[path]`.

use std::path::Path;

/// One CSV row: a point, an inference configuration, PyIT2FLS's outputs.
pub struct Row {
    /// Point number (0–24).
    pub point: u32,
    /// `D_RT`.
    pub d: f64,
    /// `THETA_RT`.
    pub theta: f64,
    /// `Centroid` or `CoSet`.
    pub method: String,
    /// `KM`, `EKM`, `EIASC`, `WM` or `NT`.
    pub alg: String,
    /// Output samples.
    pub n: usize,
    /// `min` or `product`.
    pub t: String,
    /// v_r, v_l, v_r_yl, v_r_yr, v_l_yl, v_l_yr (NaN where PyIT2FLS gives none).
    pub values: [f64; 6],
}

/// Every row of the CSV at `path`.
///
/// # Panics
/// If the file is missing or malformed (a test fixture).
pub fn rows(path: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let num = |s: &str| if s == "nan" { f64::NAN } else { s.parse::<f64>().expect(s) };
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            assert_eq!(f.len(), 13, "{line}");
            Row {
                point: f[0].parse().expect(f[0]),
                d: num(f[1]),
                theta: num(f[2]),
                method: f[3].to_string(),
                alg: f[4].to_string(),
                n: f[5].parse().expect(f[5]),
                t: f[6].to_string(),
                values: std::array::from_fn(|i| num(f[7 + i])),
            }
        })
        .collect()
}

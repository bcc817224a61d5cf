//! The interpreter against PyIT2FLS 0.9.0, an implementation nobody here
//! wrote: `specs/reference/pyit2fls_flc_rt.fzl` at 25 points under 22
//! inference configurations (`tests/data/pyit2fls_flc_rt_points.csv`, a copy
//! of `shared/reference/`; see its README for what PyIT2FLS computes).
//!
//! - KM and EIASC rows: reproduced to 1e-12 (summation order only).
//! - EKM rows: PyIT2FLS's EKM is inexact (up to 1.5e-3 off), so our exact
//!   EKM is compared with the KM row of the same configuration instead.
//! - WM rows: the left ends `y_l` are reproduced to 1e-12 where PyIT2FLS
//!   gives a number (CoSet + WM is NaN whenever all firing rules share a
//!   consequent; ours returns a number). The right ends differ by design:
//!   PyIT2FLS 0.9.0 takes the inner bound `y̲_r = min(y⁰, yᴺ)` where Wu &
//!   Mendel (2002) have `max(y⁰, yᴺ)`; its "bounds" then need not contain
//!   the exact `y_r` (x = [0, 0.5], lo = [0, 0.17], up = [1, 1]: exact 0.5,
//!   PyIT2FLS's bounds [0.25, 0.25]). We implement the published bound, which
//!   is never below PyIT2FLS's: checked here as `ours ≥ theirs`, and
//!   `tests/type_reduction.rs` checks that our bounds bracket the exact end.
//! - NT rows: crisp output only (PyIT2FLS leaves y_l, y_r NaN).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_dsl::Spec;
use fuzzy_dsl::core::{TNorm, TrAlgorithm};
use fuzzy_dsl::model::TypeReduction;

const TOL: f64 = 1e-12;

#[path = "../../tests/data/pyit2fls_csv.rs"]
mod pyit2fls_csv;
use pyit2fls_csv::Row;

fn rows() -> Vec<Row> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/pyit2fls_flc_rt_points.csv");
    pyit2fls_csv::rows(std::path::Path::new(path))
}

fn method(row: &Row) -> TypeReduction {
    match row.method.as_str() {
        "Centroid" => TypeReduction::Centroid,
        "CoSet" => TypeReduction::CentreOfSets,
        m => panic!("method {m}"),
    }
}

fn t_norm(row: &Row) -> TNorm {
    match row.t.as_str() {
        "min" => TNorm::Min,
        "product" => TNorm::Product,
        t => panic!("t-norm {t}"),
    }
}

fn spec_for(base: &Spec, method: TypeReduction, alg: TrAlgorithm, n: usize, t: TNorm) -> Spec {
    let mut s = base.model().settings;
    s.type_reduction = method;
    s.algorithm = alg;
    s.resolution = n;
    s.t_norm = t;
    base.clone().with_settings(s)
}

fn base() -> Spec {
    Spec::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../specs/reference/pyit2fls_flc_rt.fzl"))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Our outputs in the CSV's column order.
fn ours(spec: &Spec, d: f64, theta: f64) -> [f64; 6] {
    let y = spec.eval_interval(&[d, theta]).unwrap();
    [y[0].midpoint(), y[1].midpoint(), y[0].lo, y[0].hi, y[1].lo, y[1].hi]
}

fn check(row: &Row, got: [f64; 6], want: [f64; 6], columns: std::ops::Range<usize>) -> usize {
    let mut checked = 0;
    for c in columns {
        if want[c].is_nan() {
            continue;
        }
        assert!(
            (got[c] - want[c]).abs() <= TOL,
            "point {} {:?} {} N={} {:?} column {c}: ours {} vs PyIT2FLS {}",
            row.point,
            row.method,
            row.alg,
            row.n,
            row.t,
            got[c],
            want[c]
        );
        checked += 1;
    }
    checked
}

#[test]
fn km_eiasc_wm_nt_rows_are_reproduced() {
    let base = base();
    let rows = rows();
    assert_eq!(rows.len(), 22 * 25);
    let mut checked = 0;
    for row in &rows {
        let alg = match row.alg.as_str() {
            "KM" => TrAlgorithm::Km,
            "EIASC" => TrAlgorithm::Eiasc,
            "WM" => TrAlgorithm::WuMendel,
            "NT" => TrAlgorithm::NieTan,
            _ => continue,
        };
        let spec = spec_for(&base, method(row), alg, row.n, t_norm(row));
        let got = ours(&spec, row.d, row.theta);
        match alg {
            // NT: crisp columns only.
            TrAlgorithm::NieTan => checked += check(row, got, row.values, 0..2),
            TrAlgorithm::WuMendel => {
                // y_l columns exactly; y_r (and so the crisp values) at least theirs.
                checked += check(row, got, row.values, 2..3);
                checked += check(row, got, row.values, 4..5);
                for c in [0, 1, 3, 5] {
                    if !row.values[c].is_nan() {
                        assert!(
                            got[c] >= row.values[c] - TOL,
                            "point {} {:?} WM N={} column {c}: ours {} below PyIT2FLS {}",
                            row.point,
                            row.method,
                            row.n,
                            got[c],
                            row.values[c]
                        );
                        checked += 1;
                    }
                }
            }
            _ => checked += check(row, got, row.values, 0..6),
        }
    }
    // 16 configurations × 25 points × 6 columns, less NT's 4 NaN columns and
    // the CoSet+WM NaNs: make sure the loop really compared something.
    assert!(checked > 2000, "only {checked} values compared");
}

#[test]
fn exact_ekm_reproduces_the_km_rows() {
    let base = base();
    let rows = rows();
    let mut checked = 0;
    for row in rows.iter().filter(|r| r.alg == "KM") {
        let spec = spec_for(&base, method(row), TrAlgorithm::Ekm, row.n, t_norm(row));
        checked += check(row, ours(&spec, row.d, row.theta), row.values, 0..6);
    }
    assert!(checked >= 7 * 25 * 6, "only {checked} values compared");
}

#[test]
fn pyit2fls_wm_nan_cases_get_a_number() {
    // Point 0 fires one rule (S·NB → Z/Z); PyIT2FLS's CoSet + WM is NaN there.
    let base = base();
    let spec = spec_for(&base, TypeReduction::CentreOfSets, TrAlgorithm::WuMendel, 101, TNorm::Min);
    let y = ours(&spec, 0.5, -2.5);
    assert!(y.iter().all(|v| v.is_finite()), "{y:?}");
    // One firing term: every algorithm returns that term's centroid interval,
    // which is the KM row's value here.
    let km = spec_for(&base, TypeReduction::CentreOfSets, TrAlgorithm::Km, 101, TNorm::Min);
    let k = ours(&km, 0.5, -2.5);
    assert!((y[0] - k[0]).abs() < 1e-3, "{y:?} vs {k:?}");
}

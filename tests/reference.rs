//! The GENERATED code against PyIT2FLS 0.9.0 (the interpreter-side test is
//! `fuzzy-dsl/tests/pyit2fls_reference.rs`): `specs/reference/pyit2fls_flc_rt.fzl`
//! compiled by `controller!` once per inference configuration of
//! `tests/data/pyit2fls_flc_rt_points.csv` (a copy of
//! `shared/reference/pyit2fls_flc_rt_points.csv`; see its README), with the
//! configuration given as setting overrides.
//!
//! - KM and EIASC rows: all six columns to 1e-12;
//! - EKM: our exact EKM against the KM rows of the same configuration
//!   (PyIT2FLS's EKM is inexact, see the README);
//! - WM: the left ends to 1e-12, the right ends (and crisp values) at least
//!   PyIT2FLS's (it takes the inner bound with `min` where Wu & Mendel have
//!   `max`; see the interpreter-side test);
//! - NT: the crisp columns.
//!
//! Not compiled: Centroid KM with N = 10001 (160,000 embedded samples; the
//! interpreter-side test covers it). Every configuration is also compared
//! with the interpreter under the same settings, bit for bit.
#![allow(clippy::unwrap_used)]

use fuzzy_dsl::core::Interval;

macro_rules! configs {
    ($($name:ident: $tr:ident, $alg:ident, $n:literal, $t:ident;)*) => {
        $(fuzzy_macros::controller!(
            $name = "../specs/reference/pyit2fls_flc_rt.fzl",
            type_reduction = $tr, algorithm = $alg, resolution = $n, and = $t
        );)*
        /// (CSV method, CSV algorithm, N, t-norm, generated inference).
        const CONFIGS: &[(&str, &str, usize, &str, fn([f64; 2]) -> [Interval; 2])] = &[
            $((csv_method(stringify!($tr)), csv_alg(stringify!($alg)), $n, stringify!($t), $name::infer_array)),*
        ];
    };
}

const fn csv_method(tr: &str) -> &'static str {
    if tr.len() == "centroid".len() { "Centroid" } else { "CoSet" }
}

const fn csv_alg(alg: &str) -> &'static str {
    match alg.as_bytes() {
        b"km" => "KM",
        b"ekm" => "EKM",
        b"eiasc" => "EIASC",
        b"wu_mendel" => "WM",
        _ => "NT",
    }
}

configs! {
    CKm101: centroid, km, 101, min;
    CKm1001: centroid, km, 1001, min;
    CEkm101: centroid, ekm, 101, min;
    CEkm1001: centroid, ekm, 1001, min;
    CEiasc101: centroid, eiasc, 101, min;
    CEiasc1001: centroid, eiasc, 1001, min;
    CWm101: centroid, wu_mendel, 101, min;
    CWm1001: centroid, wu_mendel, 1001, min;
    CNt101: centroid, nie_tan, 101, min;
    CNt1001: centroid, nie_tan, 1001, min;
    CKm101P: centroid, km, 101, product;
    CKm1001P: centroid, km, 1001, product;
    SKm101: centre_of_sets, km, 101, min;
    SKm1001: centre_of_sets, km, 1001, min;
    SEkm101: centre_of_sets, ekm, 101, min;
    SEkm1001: centre_of_sets, ekm, 1001, min;
    SEiasc101: centre_of_sets, eiasc, 101, min;
    SEiasc1001: centre_of_sets, eiasc, 1001, min;
    SWm101: centre_of_sets, wu_mendel, 101, min;
    SWm1001: centre_of_sets, wu_mendel, 1001, min;
    SKm101P: centre_of_sets, km, 101, product;
}

const TOL: f64 = 1e-12;

#[path = "data/pyit2fls_csv.rs"]
mod pyit2fls_csv;
use pyit2fls_csv::Row;

fn rows() -> Vec<Row> {
    pyit2fls_csv::rows(
        &integration_tests::workspace_root().join("tests/data/pyit2fls_flc_rt_points.csv"),
    )
}

fn columns(y: [Interval; 2]) -> [f64; 6] {
    [y[0].midpoint(), y[1].midpoint(), y[0].lo, y[0].hi, y[1].lo, y[1].hi]
}

fn find(method: &str, alg: &str, n: usize, t: &str) -> Option<fn([f64; 2]) -> [Interval; 2]> {
    CONFIGS.iter().find(|c| c.0 == method && c.1 == alg && c.2 == n && c.3 == t).map(|c| c.4)
}

#[test]
fn generated_code_reproduces_pyit2fls() {
    let rows = rows();
    assert_eq!(rows.len(), 22 * 25);
    let mut checked = 0;
    let mut close = |row: &Row, got: [f64; 6], cols: &[usize], at_least: bool| {
        for &c in cols {
            let want = row.values[c];
            if want.is_nan() {
                continue;
            }
            let ok = if at_least { got[c] >= want - TOL } else { (got[c] - want).abs() <= TOL };
            assert!(
                ok,
                "point {} {} {} N={} {} column {c}: generated {} vs PyIT2FLS {want}",
                row.point, row.method, row.alg, row.n, row.t, got[c]
            );
            checked += 1;
        }
    };
    for row in &rows {
        let x = [row.d, row.theta];
        match row.alg.as_str() {
            "KM" | "EIASC" => {
                let Some(f) = find(&row.method, &row.alg, row.n, &row.t) else {
                    assert_eq!(row.n, 10001, "configuration not compiled");
                    continue;
                };
                close(row, columns(f(x)), &[0, 1, 2, 3, 4, 5], false);
                // Exact EKM equals the KM rows.
                if row.alg == "KM"
                    && let Some(ekm) = find(&row.method, "EKM", row.n, &row.t)
                {
                    close(row, columns(ekm(x)), &[0, 1, 2, 3, 4, 5], false);
                }
            }
            "WM" => {
                let got = columns(find(&row.method, "WM", row.n, &row.t).unwrap()(x));
                close(row, got, &[2, 4], false);
                close(row, got, &[0, 1, 3, 5], true);
            }
            "NT" => close(
                row,
                columns(find(&row.method, "NT", row.n, &row.t).unwrap()(x)),
                &[0, 1],
                false,
            ),
            _ => {} // PyIT2FLS's inexact EKM rows: see above.
        }
    }
    assert!(checked > 2500, "only {checked} values compared");
}

#[test]
fn every_configuration_matches_the_interpreter_bit_for_bit() {
    let rows = rows();
    for &(method, alg, n, t, f) in CONFIGS {
        let tr = if method == "Centroid" { "centroid" } else { "centre_of_sets" };
        let a = match alg {
            "KM" => "km",
            "EKM" => "ekm",
            "EIASC" => "eiasc",
            "WM" => "wu_mendel",
            _ => "nie_tan",
        };
        let spec = integration_tests::interpreter_with(
            "specs/reference/pyit2fls_flc_rt.fzl",
            &[("type_reduction", tr), ("algorithm", a), ("resolution", &n.to_string()), ("and", t)],
        );
        for row in &rows {
            let want = spec.eval_interval(&[row.d, row.theta]).unwrap();
            let got = f([row.d, row.theta]);
            for (g, w) in got.iter().zip(&want) {
                assert_eq!((g.lo.to_bits(), g.hi.to_bits()), (w.lo.to_bits(), w.hi.to_bits()));
            }
        }
    }
}

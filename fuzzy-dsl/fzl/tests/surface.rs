//! `fzl plot --surface`: the heatmap's cells and the CSV beside it hold
//! `Spec::eval`'s values at the cell centres, for the crisp output and (IT2)
//! the width panel.
#![allow(clippy::unwrap_used)]

use std::process::Command;

use fuzzy_dsl::Spec;
use fuzzy_dsl::view::surface::colour;

/// Two IT2 inputs and a third held fixed with `--at`.
const SPEC: &str = "controller three {
    input a [0, 2] { S = tri(0, 0, 2) lower tri(0, 0, 1.6) height 0.7; B = tri(0, 2, 2) lower tri(0.4, 2, 2) height 0.7; }
    input b [-1, 1] { S = trap(-1, -1, -0.6, 1); B = trap(-1, 0.6, 1, 1); }
    input c [0, 1] { S = tri(0, 0, 1); B = tri(0, 1, 1); }
    output x [0, 1] { L = tri(0, 0, 0.6) lower tri(0, 0, 0.4); H = tri(0.4, 1, 1) lower tri(0.6, 1, 1); }
    rules {
        if a is S and b is S then x is L;
        if a is B and b is S then x is H;
        if a is S and b is B and c is S then x is H;
        if a is B and b is B and c is B then x is L;
    }
}
";

const N: usize = 9;

/// The `fill="#RRGGBB"` of every `<rect>`, in document order.
fn rect_fills(svg: &str) -> Vec<String> {
    svg.split("<rect ")
        .skip(1)
        .map(|r| {
            let f = r.split("fill=\"").nth(1).unwrap();
            f[..7].to_string()
        })
        .collect()
}

fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02X}{g:02X}{b:02X}")
}

#[test]
fn surface_cells_equal_spec_eval_at_their_centres() {
    let dir = std::env::temp_dir().join(format!("fzl-surface-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("three.fzl");
    std::fs::write(&file, SPEC).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fzl"))
        .args([
            "plot",
            file.to_str().unwrap(),
            "--surface",
            "--inputs",
            "b,a",
            "--at",
            "c=0.25",
            "--csv",
        ])
        .args(["--cells", &N.to_string(), "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let spec = Spec::from_source("three.fzl", SPEC).unwrap();
    let csv = std::fs::read_to_string(dir.join("three_x_surface.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        csv.lines().skip(1).map(|l| l.split(',').map(|f| f.parse().unwrap()).collect()).collect();
    assert_eq!(csv.lines().next(), Some("b,a,x,x_yl,x_yr"));
    assert_eq!(rows.len(), N * N);
    let svg = std::fs::read_to_string(dir.join("three_x_surface.svg")).unwrap();
    let fills = rect_fills(&svg);
    // Background, N² cells, a 100-step colour bar, N² width cells, a bar.
    assert_eq!(fills.len(), 1 + 2 * (N * N + 100), "rects in the SVG");
    let max_width = rows.iter().map(|r| r[4] - r[3]).fold(0.0, f64::max);
    assert!(max_width > 0.0, "an IT2 spec has a proper interval somewhere");
    for (i, j) in [(0, 0), (N - 1, 0), (0, N - 1), (4, 4), (2, 7), (N - 1, N - 1)] {
        // Cell centres by hand: b across [-1, 1], a up [0, 2].
        let b = -1.0 + 2.0 * (i as f64 + 0.5) / N as f64;
        let a = 2.0 * (j as f64 + 0.5) / N as f64;
        let row = &rows[j * N + i];
        assert!((row[0] - b).abs() < 1e-12 && (row[1] - a).abs() < 1e-12, "{row:?}");
        let iv = spec.eval_interval(&[row[1], row[0], 0.25]).unwrap()[0];
        let y = spec.eval(&[row[1], row[0], 0.25]).unwrap()[0];
        assert_eq!((row[2], row[3], row[4]), (y, iv.lo, iv.hi), "cell ({i}, {j})");
        // The crisp panel colours over the universe [0, 1], the width panel
        // over [0, max width].
        assert_eq!(fills[1 + j * N + i], hex(colour(y)), "crisp cell ({i}, {j})");
        let w = fills[1 + N * N + 100 + j * N + i].clone();
        assert_eq!(w, hex(colour((iv.hi - iv.lo) / max_width)), "width cell ({i}, {j})");
    }
}

#[test]
fn surface_usage_errors_list_the_inputs() {
    let dir = std::env::temp_dir().join(format!("fzl-surface-err-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("three.fzl");
    std::fs::write(&file, SPEC).unwrap();
    for (args, msg) in [
        (vec!["--inputs", "a,q"], "unknown input `q` (inputs: a, b, c)"),
        (vec!["--inputs", "a"], "`--inputs` takes two input names, got 1 (inputs: a, b, c)"),
        (vec!["--at", "z=1"], "unknown input `z` (inputs: a, b, c)"),
        (vec!["--at", "c=nan"], "`--at c=NaN`: a surface needs a finite value"),
        (vec!["--at", "c=-inf"], "`--at c=-inf`: a surface needs a finite value"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_fzl"))
            .args(["plot", file.to_str().unwrap(), "--surface", "--out", dir.to_str().unwrap()])
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(msg), "{args:?}: {err}");
    }
}

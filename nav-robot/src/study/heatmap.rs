//! The heatmap SVG: one panel per family, uncertainty level across, FOU
//! scale down, each cell coloured by the IT2 − type-1 success difference
//! (blue: IT2 better, red: worse) and marked `*` where McNemar's p < 0.05.

use super::cells::Cell;
use crate::families::Family;
use std::fmt::Write;

const CELL_W: f64 = 56.0;
const CELL_H: f64 = 30.0;
const LEFT: f64 = 56.0;
const TOP: f64 = 60.0;
const GAP: f64 = 30.0;

/// Blue for positive, red for negative, white at 0; saturated at `±span`.
fn colour(d: f64, span: f64) -> String {
    let t = (d / span).clamp(-1.0, 1.0);
    let (r, g, b) = if t >= 0.0 {
        (255.0 * (1.0 - t), 255.0 * (1.0 - 0.55 * t), 255.0)
    } else {
        (255.0, 255.0 * (1.0 + 0.55 * t), 255.0 * (1.0 + t))
    };
    format!("rgb({:.0},{:.0},{:.0})", r, g, b)
}

/// The SVG of `cells` (scale-0 cells are the reference and not drawn).
pub fn svg(cells: &[Cell], title: &str) -> String {
    let mut families: Vec<Family> = Vec::new();
    let mut levels: Vec<f64> = Vec::new();
    let mut scales: Vec<f64> = Vec::new();
    for c in cells.iter().filter(|c| c.scale != 0.0) {
        if !families.contains(&c.family) {
            families.push(c.family);
        }
        if !levels.contains(&c.level) {
            levels.push(c.level);
        }
        if !scales.contains(&c.scale) {
            scales.push(c.scale);
        }
    }
    let span = cells.iter().map(|c| c.difference().abs()).fold(0.05, f64::max);
    let panel_w = LEFT + CELL_W * levels.len() as f64;
    let width = GAP + panel_w * families.len() as f64 + GAP * families.len() as f64;
    let height = TOP + CELL_H * scales.len() as f64 + 70.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(s, r#"<text x="{GAP}" y="16" font-size="13">{title}</text>"#);
    for (fi, &f) in families.iter().enumerate() {
        let x0 = GAP + fi as f64 * (panel_w + GAP);
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-weight="bold">{}</text>"#,
            x0 + LEFT,
            TOP - 18.0,
            f.name()
        );
        for (li, &l) in levels.iter().enumerate() {
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">L={l}</text>"#,
                x0 + LEFT + (li as f64 + 0.5) * CELL_W,
                TOP - 4.0
            );
        }
        for (si, &sc) in scales.iter().enumerate() {
            let y = TOP + si as f64 * CELL_H;
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="end">FOU {sc}</text>"#,
                x0 + LEFT - 4.0,
                y + CELL_H / 2.0 + 4.0
            );
            for (li, &l) in levels.iter().enumerate() {
                let Some(c) = cells.iter().find(|c| c.family == f && c.level == l && c.scale == sc)
                else {
                    continue;
                };
                let x = x0 + LEFT + li as f64 * CELL_W;
                let d = c.difference();
                let mark = if c.vs_type1.p_value < 0.05 { "*" } else { "" };
                let _ = writeln!(
                    s,
                    r#"<rect x="{x:.1}" y="{y:.1}" width="{CELL_W}" height="{CELL_H}" fill="{}" stroke="grey"/><text x="{:.1}" y="{:.1}" text-anchor="middle"{}>{:+.1}{mark}</text>"#,
                    colour(d, span),
                    x + CELL_W / 2.0,
                    y + CELL_H / 2.0 + 4.0,
                    if mark.is_empty() { "" } else { r#" font-weight="bold""# },
                    100.0 * d
                );
            }
        }
    }
    let _ = writeln!(
        s,
        r#"<text x="{GAP}" y="{:.1}">Cell: success of FOU scale s minus the type-1 arm (scale 0), percentage points, on the same episodes.</text>"#,
        height - 36.0
    );
    let _ = writeln!(
        s,
        r#"<text x="{GAP}" y="{:.1}">Blue: IT2 better, red: worse (saturated at ±{:.0} pp). * and bold: McNemar exact p &lt; 0.05 (not corrected for multiple cells).</text>"#,
        height - 18.0,
        100.0 * span
    );
    s.push_str("</svg>\n");
    s
}

//! `fzl plot`: one SVG per variable showing every term's footprint of
//! uncertainty (the region between its lower and upper MF, shaded), the
//! upper MF as a solid line and the lower MF as a dashed one; the legend,
//! above the curves, gives each term's definition as written.

use std::path::Path;

use fuzzy_dsl::Spec;
use fuzzy_dsl::model::Variable;
use plotters::prelude::*;

/// Sample points per curve.
const SAMPLES: usize = 301;

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
];

/// Writes `<dir>/<controller>_<variable>.svg` for every input and output of
/// `spec`; returns the files written.
pub fn write_all(spec: &Spec, dir: &Path) -> Result<Vec<String>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{}`: {e}", dir.display()))?;
    let m = spec.model();
    let mut written = Vec::new();
    for (kind, v) in
        m.inputs.iter().map(|v| ("input", v)).chain(m.outputs.iter().map(|v| ("output", v)))
    {
        let path = dir.join(format!("{}_{}.svg", m.name, v.name));
        let svg = render(&m.name, kind, v)?;
        std::fs::write(&path, svg)
            .map_err(|e| format!("cannot write `{}`: {e}", path.display()))?;
        written.push(path.display().to_string());
    }
    Ok(written)
}

/// One variable's terms as an SVG document.
fn render(controller: &str, kind: &str, v: &Variable) -> Result<String, String> {
    let err = |e: &dyn std::fmt::Debug| format!("plotting `{}` failed: {e:?}", v.name);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let u = v.universe;
        let unit = v.unit.as_deref().map(|s| format!(" ({s})")).unwrap_or_default();
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{controller}: {kind} `{}`", v.name), ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(u.lo..u.hi, 0.0..1.5)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc(format!("{}{unit}", v.name))
            .y_desc("membership")
            .y_labels(8)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| err(&e))?;
        let xs: Vec<f64> =
            (0..SAMPLES).map(|k| u.lo + (u.hi - u.lo) * k as f64 / (SAMPLES - 1) as f64).collect();
        for (i, t) in v.terms.iter().enumerate() {
            let c = PALETTE[i % PALETTE.len()];
            let upper: Vec<(f64, f64)> = xs.iter().map(|&x| (x, t.set.upper.eval(x))).collect();
            let lower: Vec<(f64, f64)> = xs.iter().map(|&x| (x, t.set.lower.eval(x))).collect();
            // The FOU: along the upper MF and back along the lower one.
            let fou: Vec<(f64, f64)> = upper.iter().chain(lower.iter().rev()).copied().collect();
            chart
                .draw_series(std::iter::once(Polygon::new(fou, c.mix(0.18))))
                .map_err(|e| err(&e))?;
            chart
                .draw_series(LineSeries::new(upper.iter().copied(), c.stroke_width(2)))
                .map_err(|e| err(&e))?
                .label(format!("{} = {}", t.name, t.source))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
            chart
                .draw_series(DashedLineSeries::new(lower.iter().copied(), 5, 4, c.stroke_width(1)))
                .map_err(|e| err(&e))?;
            // The term's name above the peak of its upper MF.
            let (px, py) =
                upper.iter().copied().fold((u.lo, -1.0), |b, p| if p.1 > b.1 { p } else { b });
            chart
                .draw_series(std::iter::once(Text::new(
                    t.name.clone(),
                    (px, py + 0.04),
                    ("sans-serif", 16).into_font().color(&c),
                )))
                .map_err(|e| err(&e))?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.3))
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(svg)
}

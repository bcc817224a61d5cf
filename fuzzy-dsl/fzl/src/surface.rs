//! `fzl plot --surface`: per output, a heatmap SVG of the crisp output over
//! two inputs with the rule grid overlaid (dashed lines where the inputs'
//! terms peak); for an IT2 spec a second panel shows the width `y_r − y_l`
//! of the type-reduced interval. With `--csv`, a CSV beside each SVG holds
//! the sampled values (`a,b,y,y_l,y_r`, one row per cell).

use fuzzy_dsl::Spec;
use fuzzy_dsl::view::surface::{self, Surface, colour, grid_lines};
use plotters::prelude::*;

use crate::cli::PlotArgs;
use crate::commands::{assign, input_index};
use crate::{Fail, bad, usage};

/// Writes `<dir>/<controller>_<output>_surface.svg` (and `.csv`) for every
/// output; returns the files written.
pub fn write_all(spec: &Spec, args: &PlotArgs) -> Result<Vec<String>, Fail> {
    let m = spec.model();
    let names: Vec<&str> = m.inputs.iter().map(|v| v.name.as_str()).collect();
    let (a, b) = match args.inputs.as_slice() {
        [] if names.len() >= 2 => (0, 1),
        [] => return Err(usage(format!("`{}` has one input: a surface needs two", m.name))),
        [x, y] => (input_index(&names, x)?, input_index(&names, y)?),
        other => {
            return Err(usage(format!(
                "`--inputs` takes two input names, got {} (inputs: {})",
                other.len(),
                names.join(", ")
            )));
        }
    };
    if a == b {
        return Err(usage("`--inputs` names the same input twice"));
    }
    let given = assign(&names, &args.at, false)?;
    // `eval` takes NaN and ±∞ to show what the controller does with them; a
    // surface is drawn over the universes, and a non-finite fixed input
    // would only draw that fallback, so it is refused.
    if let Some((name, v)) =
        names.iter().zip(&given).find_map(|(n, g)| g.filter(|v| !v.is_finite()).map(|v| (n, v)))
    {
        return Err(usage(format!("`--at {name}={v}`: a surface needs a finite value")));
    }
    let fixed: Vec<f64> =
        m.inputs.iter().zip(&given).map(|(v, g)| g.unwrap_or(v.universe.midpoint())).collect();
    let surfaces = surface::sample(spec, a, b, &fixed, args.cells as usize).map_err(bad)?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| bad(format!("cannot create `{}`: {e}", args.out.display())))?;
    let it2 = m.inputs.iter().chain(&m.outputs).any(|v| v.terms.iter().any(|t| !t.set.is_type1()));
    let mut written = Vec::new();
    for s in &surfaces {
        let o = &m.outputs[s.output];
        let stem = args.out.join(format!("{}_{}_surface", m.name, o.name));
        let svg = render(spec, s, a, b, &fixed, it2).map_err(bad)?;
        let mut csv = format!("{},{},{n},{n}_yl,{n}_yr\n", names[a], names[b], n = o.name);
        for (j, y) in s.ys.iter().enumerate() {
            for (i, x) in s.xs.iter().enumerate() {
                let v = s.at(i, j);
                csv.push_str(&format!("{x},{y},{},{},{}\n", v.midpoint(), v.lo, v.hi));
            }
        }
        let files = [("svg", Some(svg)), ("csv", args.csv.then_some(csv))];
        for (ext, text) in files.into_iter().filter_map(|(e, t)| t.map(|t| (e, t))) {
            let path = stem.with_extension(ext);
            std::fs::write(&path, text)
                .map_err(|e| bad(format!("cannot write `{}`: {e}", path.display())))?;
            written.push(path.display().to_string());
        }
    }
    Ok(written)
}

fn render(
    spec: &Spec,
    s: &Surface,
    a: usize,
    b: usize,
    fixed: &[f64],
    it2: bool,
) -> Result<String, String> {
    let m = spec.model();
    let o = &m.outputs[s.output];
    let err = |e: &dyn std::fmt::Debug| format!("plotting `{}` failed: {e:?}", o.name);
    let panels = if it2 { 2 } else { 1 };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (620 * panels, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let others: Vec<String> = m
            .inputs
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != a && *k != b)
            .map(|(k, v)| format!("{} = {}", v.name, fixed[k]))
            .collect();
        let at =
            if others.is_empty() { String::new() } else { format!(" at {}", others.join(", ")) };
        let root = root
            .titled(&format!("{}: output `{}`{at}", m.name, o.name), ("sans-serif", 20))
            .map_err(|e| err(&e))?;
        let areas = root.split_evenly((1, panels as usize));
        let crisp: Vec<f64> = s.values.iter().map(|v| v.midpoint()).collect();
        let u = o.universe;
        let unit = o.unit.as_deref().map(|s| format!(" {s}")).unwrap_or_default();
        panel(&areas[0], spec, s, a, b, &crisp, (u.lo, u.hi), &format!("{}{unit}", o.name))
            .map_err(|e| err(&e))?;
        if it2 {
            let width: Vec<f64> = s.values.iter().map(|v| v.hi - v.lo).collect();
            let max = width.iter().copied().fold(0.0, f64::max);
            let max = if max > 0.0 { max } else { 1.0 };
            panel(&areas[1], spec, s, a, b, &width, (0.0, max), &format!("width y_r - y_l{unit}"))
                .map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    Ok(svg)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// One heatmap of `values` (cell `(i, j)` at `j * n + i`), coloured over
/// `range`, with the rule grid and a colour bar.
#[allow(clippy::too_many_arguments)]
fn panel(
    area: &Area<'_>,
    spec: &Spec,
    s: &Surface,
    a: usize,
    b: usize,
    values: &[f64],
    range: (f64, f64),
    label: &str,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let m = spec.model();
    let (va, vb) = (&m.inputs[a], &m.inputs[b]);
    let (map_area, bar_area) = area.split_horizontally(area.dim_in_pixel().0 - 100);
    let mut chart = ChartBuilder::on(&map_area)
        .caption(label, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(va.universe.lo..va.universe.hi, vb.universe.lo..vb.universe.hi)?;
    let unit = |v: &fuzzy_dsl::model::Variable| {
        v.unit.as_deref().map(|u| format!("{} ({u})", v.name)).unwrap_or_else(|| v.name.clone())
    };
    chart.configure_mesh().disable_mesh().x_desc(unit(va)).y_desc(unit(vb)).draw()?;
    let n = s.xs.len();
    let (dx, dy) = (
        (va.universe.hi - va.universe.lo) / n as f64,
        (vb.universe.hi - vb.universe.lo) / s.ys.len() as f64,
    );
    let scale = |v: f64| (v - range.0) / (range.1 - range.0);
    chart.draw_series(s.ys.iter().enumerate().flat_map(|(j, &y)| {
        s.xs.iter().enumerate().map(move |(i, &x)| {
            let (r, g, bl) = colour(scale(values[j * n + i]));
            Rectangle::new(
                [(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)],
                RGBColor(r, g, bl).filled(),
            )
        })
    }))?;
    // The rule grid: where the terms of each input peak.
    let grid = WHITE.mix(0.8).stroke_width(1);
    for (x, name) in grid_lines(va) {
        chart.draw_series(DashedLineSeries::new(
            [(x, vb.universe.lo), (x, vb.universe.hi)],
            4,
            4,
            grid,
        ))?;
        chart.draw_series(std::iter::once(Text::new(
            name.to_string(),
            (x, vb.universe.hi - dy),
            ("sans-serif", 13).into_font().color(&WHITE),
        )))?;
    }
    for (y, name) in grid_lines(vb) {
        chart.draw_series(DashedLineSeries::new(
            [(va.universe.lo, y), (va.universe.hi, y)],
            4,
            4,
            grid,
        ))?;
        chart.draw_series(std::iter::once(Text::new(
            name.to_string(),
            (va.universe.lo + dx, y),
            ("sans-serif", 13).into_font().color(&WHITE),
        )))?;
    }
    // The colour bar.
    let mut bar = ChartBuilder::on(&bar_area)
        .margin_top(36)
        .margin_bottom(50)
        .margin_right(25)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..1.0, range.0..range.1)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(6)
        .y_label_style(("sans-serif", 12))
        .draw()?;
    let steps = 100;
    bar.draw_series((0..steps).map(|k| {
        let lo = range.0 + (range.1 - range.0) * k as f64 / steps as f64;
        let hi = range.0 + (range.1 - range.0) * (k + 1) as f64 / steps as f64;
        let (r, g, bl) = colour((k as f64 + 0.5) / steps as f64);
        Rectangle::new([(0.0, lo), (1.0, hi)], RGBColor(r, g, bl).filled())
    }))?;
    Ok(())
}

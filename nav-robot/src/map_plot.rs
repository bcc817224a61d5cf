//! SVG plot of a navigator's map at the end of an episode
//! ([`MapView`]): its cells by state under the true obstacles' outlines,
//! the path driven and the route last planned. Written next to the
//! episode's plot by `bench --only I --trace DIR`.

use crate::navigator::map_view::{CellView, MapView};
use crate::plot::{PlotError, err, extent, svg_chart};
use crate::scenario::Scenario;
use crate::sim::Episode;
use plotters::prelude::*;

/// The colour of a cell state, and its legend text.
fn style(c: CellView) -> (RGBColor, &'static str) {
    match c {
        CellView::Open => (WHITE, "open"),
        CellView::Costly => (RGBColor(253, 224, 221), "costly (near an echo)"),
        CellView::Blocked => (RGBColor(250, 159, 181), "blocked (inflation)"),
        CellView::Occupied => (RGBColor(197, 27, 138), "occupied"),
        CellView::Firm => (RGBColor(73, 0, 106), "occupied, seen from close by"),
    }
}

/// Renders `map` over the scene and the episode's path as an SVG document.
pub fn render_map_svg(sc: &Scenario, ep: &Episode, map: &MapView) -> Result<String, PlotError> {
    let world = sc.world();
    let (x0, x1, y0, y1) = extent(sc, ep);
    let title = format!("{}: the echo map and route at the end", sc.name);
    svg_chart((x0, x1, y0, y1), &title, |chart, _| {
        let inside = |p: [f64; 2]| {
            p[0] + map.cell >= x0 && p[0] <= x1 && p[1] + map.cell >= y0 && p[1] <= y1
        };
        for state in [CellView::Costly, CellView::Blocked, CellView::Occupied, CellView::Firm] {
            let (col, text) = style(state);
            let cells = map.marked().filter(|&(p, c)| c == state && inside(p)).map(|(p, _)| {
                Rectangle::new([(p[0], p[1]), (p[0] + map.cell, p[1] + map.cell)], col.filled())
            });
            chart
                .draw_series(cells)
                .map_err(err)?
                .label(text)
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], col.filled()));
        }
        let outlines = world.statics.iter().map(|o| {
            let mut v: Vec<(f64, f64)> = o.polygon.vertices.iter().map(|v| (v[0], v[1])).collect();
            v.extend(v.first().copied());
            PathElement::new(v, RGBColor(31, 119, 180).stroke_width(2))
        });
        chart
            .draw_series(outlines)
            .map_err(err)?
            .label("obstacle (true outline)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], RGBColor(31, 119, 180)));
        let path: Vec<(f64, f64)> = ep
            .records
            .iter()
            .map(|r| (r.pose.x, r.pose.y))
            .chain(std::iter::once((ep.final_pose.x, ep.final_pose.y)))
            .collect();
        chart
            .draw_series(std::iter::once(PathElement::new(path, BLACK.mix(0.5).stroke_width(1))))
            .map_err(err)?
            .label("path driven")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], BLACK.mix(0.5)));
        let route: Vec<(f64, f64)> = map.route.iter().map(|p| (p[0], p[1])).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(route, GREEN.stroke_width(3))))
            .map_err(err)?
            .label("route last planned")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], GREEN.stroke_width(3)));
        chart
            .draw_series([
                Circle::new((ep.final_pose.x, ep.final_pose.y), 6, BLUE.filled()),
                Circle::new((sc.target[0], sc.target[1]), 6, MAGENTA.stroke_width(2)),
            ])
            .map_err(err)?
            .label("robot at the end, target")
            .legend(|(x, y)| Circle::new((x + 7, y), 5, BLUE.filled()));
        Ok(())
    })
}

//! SVG plots of an episode: obstacles, start and target, the path coloured
//! by the navigator's labels (its legend says what each colour means), the footprint every few steps, the moving
//! obstacles' trails, sonar rays at a few moments, a legend, metres on the
//! axes.

use crate::robot::{Pose, RobotParams};
use crate::scenario::Scenario;
use crate::sim::Episode;
use crate::sonar::SonarMount;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// Why a plot failed.
#[derive(Debug, thiserror::Error)]
#[error("plotting failed: {0}")]
pub struct PlotError(String);

pub(crate) fn err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError(format!("{e:?}"))
}

const OBST: RGBColor = RGBColor(150, 150, 150);
const MOVER: RGBColor = RGBColor(148, 103, 189);

/// The plotted box `(x0, x1, y0, y1)`: obstacles (bounds included), path,
/// movers' sweeps, start and target, with a 0.5 m pad, metres.
pub(crate) fn extent(sc: &Scenario, ep: &Episode) -> (f64, f64, f64, f64) {
    let world = sc.world();
    let mut lo = [sc.start.x.min(sc.target[0]), sc.start.y.min(sc.target[1])];
    let mut hi = [sc.start.x.max(sc.target[0]), sc.start.y.max(sc.target[1])];
    let mut grow = |p: [f64; 2]| {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    };
    for o in &world.statics {
        o.polygon.vertices.iter().for_each(|v| grow(*v));
    }
    for r in &ep.records {
        grow([r.pose.x, r.pose.y]);
    }
    for (m, trail) in world.movers.iter().zip(&ep.mover_trails) {
        for p in trail {
            m.shape.polygon.vertices.iter().for_each(|v| grow([v[0] + p[0], v[1] + p[1]]));
        }
    }
    let pad = 0.5;
    (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad)
}

/// A chart in metres on an SVG page.
pub(crate) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// An SVG document of one chart over `extent` (`x0, x1, y0, y1`, metres)
/// at equal scale on both axes, captioned `title`: `draw` draws the series
/// (given the scale, pixels per metre), then the legend goes top left.
pub(crate) fn svg_chart(
    (x0, x1, y0, y1): (f64, f64, f64, f64),
    title: &str,
    draw: impl FnOnce(&mut Chart<'_, '_>, f64) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let scale = 900.0 / (x1 - x0).max(y1 - y0);
    let size = (((x1 - x0) * scale) as u32 + 120, ((y1 - y0) * scale) as u32 + 110);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        draw(&mut chart, scale)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// Renders the episode as an SVG document.
pub fn render_svg(sc: &Scenario, ep: &Episode) -> Result<String, PlotError> {
    let world = sc.world();
    let m = &ep.metrics;
    let title = format!(
        "{}: {} in {:.1} s, path {:.2} m, clearance {:.2} m",
        sc.name,
        if m.reached {
            "reached"
        } else if m.collision {
            "COLLISION"
        } else {
            "NOT reached"
        },
        m.time_s,
        m.path_length_m,
        m.min_clearance_m
    );
    svg_chart(extent(sc, ep), &title, |chart, scale| {
        // Obstacles.
        let polys = world.statics.iter().map(|o| {
            Polygon::new(
                o.polygon.vertices.iter().map(|v| (v[0], v[1])).collect::<Vec<_>>(),
                OBST.filled(),
            )
        });
        chart
            .draw_series(polys)
            .map_err(err)?
            .label("obstacle")
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], OBST.filled()));

        // Moving obstacles: trail and the shape at a few moments.
        for (mv, trail) in world.movers.iter().zip(&ep.mover_trails) {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    trail.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
                    MOVER.mix(0.6).stroke_width(1),
                )))
                .map_err(err)?
                .label("moving obstacle (trail, shape every 5 s)")
                .legend(|(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 14, y + 5)], MOVER.mix(0.5).filled())
                });
            let every = ((5.0 / sc.dt).round() as usize).max(1);
            let shapes = trail.iter().step_by(every).map(|p| {
                Polygon::new(
                    mv.shape
                        .polygon
                        .vertices
                        .iter()
                        .map(|v| (v[0] + p[0], v[1] + p[1]))
                        .collect::<Vec<_>>(),
                    MOVER.mix(0.35).filled(),
                )
            });
            chart.draw_series(shapes).map_err(err)?;
        }

        // Footprint every few steps.
        let robot: RobotParams = sc.robot;
        let every = (ep.records.len() / 25).max(4);
        let fps = ep.records.iter().step_by(every).map(|r| {
            let c = robot.corners(r.pose);
            let mut pts: Vec<(f64, f64)> = c.iter().map(|p| (p[0], p[1])).collect();
            pts.push(pts[0]);
            PathElement::new(pts, BLACK.mix(0.25))
        });
        chart
            .draw_series(fps)
            .map_err(err)?
            .label("footprint")
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], BLACK.mix(0.4)));

        // Sonar rays at six moments.
        let n = ep.records.len();
        let moments: Vec<usize> =
            if n == 0 { vec![] } else { (0..6).map(|k| k * (n - 1) / 5).collect() };
        let layout = sc.sonar.layout();
        let mut rays = Vec::new();
        for &k in &moments {
            let r = &ep.records[k];
            for (m, &range) in layout.mounts().iter().zip(&r.ranges) {
                if range < sc.sonar.max_range {
                    let (a, b) = sonar_segment(r.pose, m, range);
                    rays.push(PathElement::new(vec![a, b], RGBColor(255, 127, 14).mix(0.7)));
                }
            }
        }
        chart
            .draw_series(rays)
            .map_err(err)?
            .label("sonar readings")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], RGBColor(255, 127, 14)));

        // Path by label colour, in the navigator's legend order.
        for entry in ep.legend {
            let (label, rgb) = (entry.text, entry.colour);
            let col = RGBColor(rgb[0], rgb[1], rgb[2]);
            let segs = ep.records.windows(2).filter(|w| w[0].label.colour == rgb).map(|w| {
                PathElement::new(
                    vec![(w[0].pose.x, w[0].pose.y), (w[1].pose.x, w[1].pose.y)],
                    col.stroke_width(3),
                )
            });
            let last = ep.records.last().filter(|r| r.label.colour == rgb).map(|r| {
                PathElement::new(
                    vec![(r.pose.x, r.pose.y), (ep.final_pose.x, ep.final_pose.y)],
                    col.stroke_width(3),
                )
            });
            chart.draw_series(segs.chain(last)).map_err(err)?.label(label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 14, y)], col.stroke_width(3))
            });
        }

        // Start, target and tolerance.
        chart
            .draw_series(std::iter::once(TriangleMarker::new(
                (sc.start.x, sc.start.y),
                9,
                BLACK.filled(),
            )))
            .map_err(err)?
            .label("start")
            .legend(|(x, y)| TriangleMarker::new((x + 7, y), 6, BLACK.filled()));
        let tol_px = (sc.tolerance * scale).max(3.0) as i32;
        chart
            .draw_series([
                Circle::new((sc.target[0], sc.target[1]), tol_px, BLACK.stroke_width(1)),
                Circle::new((sc.target[0], sc.target[1]), 4, BLACK.filled()),
            ])
            .map_err(err)?
            .label("target (tolerance circle)")
            .legend(|(x, y)| Circle::new((x + 7, y), 5, BLACK.stroke_width(1)));
        Ok(())
    })
}

/// The world-frame segment from a sonar's mount along its axis, `range`
/// long.
pub fn sonar_segment(pose: Pose, m: &SonarMount, range: f64) -> ((f64, f64), (f64, f64)) {
    let [ox, oy] = m.origin(pose, pose.theta.sin_cos());
    let o = (ox, oy);
    let a = pose.theta + m.angle_deg.to_radians();
    (o, (o.0 + range * a.cos(), o.1 + range * a.sin()))
}

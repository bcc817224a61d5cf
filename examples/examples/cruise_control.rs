//! An allocation-free IT2 controller in a control loop: a fuzzy PI cruise
//! control (`examples/specs/cruise.fzl`) drives a car model through two
//! set-point changes; the speed and throttle are plotted to an SVG.
//!
//! `cargo run -p fzl-examples --example cruise_control [-- OUT.svg]`
//! (default: `cruise_control.svg` in the system's temporary directory).
//!
//! The loop allocates nothing: `Cruise::infer` is straight-line code over
//! constants, and the trajectory goes into fixed-size arrays. Only the plot,
//! after the loop, allocates.

use plotters::prelude::*;

fuzzy_macros::controller!(Cruise = "../specs/cruise.fzl");

/// Control period (s).
const DT: f64 = 0.1;
/// Simulated steps: 80 s.
const STEPS: usize = 800;
/// Car mass (kg), peak drive/brake force (N), aerodynamic drag coefficient
/// ½ρC_dA (kg/m) and rolling resistance (N).
const MASS: f64 = 1200.0;
const FORCE: f64 = 4000.0;
const DRAG: f64 = 0.42;
const ROLLING: f64 = 150.0;

/// The set point: 25 m/s for 40 s, then 22 m/s.
fn reference(t: f64) -> f64 {
    if t < 40.0 { 25.0 } else { 22.0 }
}

/// One run from 20 m/s with the throttle at the cruise value for 20 m/s:
/// time, speed and throttle per step.
struct Trajectory {
    speed: [f64; STEPS],
    throttle: [f64; STEPS],
}

fn simulate() -> Trajectory {
    let mut tr = Trajectory { speed: [0.0; STEPS], throttle: [0.0; STEPS] };
    let mut v: f64 = 20.0;
    let mut u = (DRAG * v * v + ROLLING) / FORCE;
    let mut last_error = reference(0.0) - v;
    for k in 0..STEPS {
        let t = k as f64 * DT;
        let error = reference(t) - v;
        let trend = (error - last_error) / DT;
        last_error = error;
        // The controller: no allocation, no panic, never NaN.
        u = (u + Cruise::infer(error, trend).throttle_rate * DT).clamp(-1.0, 1.0);
        let accel = (u * FORCE - DRAG * v * v - ROLLING * v.signum()) / MASS;
        v += accel * DT;
        tr.speed[k] = v;
        tr.throttle[k] = u;
    }
    tr
}

fn plot(tr: &Trajectory, path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(360);
    let t = |k: usize| k as f64 * DT;
    let mut c = ChartBuilder::on(&top)
        .caption("fuzzy PI cruise control", ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..t(STEPS), 19.0..26.0)?;
    c.configure_mesh().y_desc("speed (m/s)").draw()?;
    c.draw_series(LineSeries::new((0..STEPS).map(|k| (t(k), tr.speed[k])), BLUE.stroke_width(2)))?
        .label("speed")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLUE));
    c.draw_series(LineSeries::new((0..STEPS).map(|k| (t(k), reference(t(k)))), RED))?
        .label("set point")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], RED));
    c.configure_series_labels().border_style(BLACK).background_style(WHITE).draw()?;
    let mut c = ChartBuilder::on(&bottom)
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..t(STEPS), -0.2..0.6)?;
    c.configure_mesh().x_desc("time (s)").y_desc("throttle").draw()?;
    c.draw_series(LineSeries::new(
        (0..STEPS).map(|k| (t(k), tr.throttle[k])),
        GREEN.stroke_width(2),
    ))?;
    root.present()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let tr = simulate();
    let path = std::env::args()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("cruise_control.svg"));
    plot(&tr, &path)?;
    println!("final speed {:.3} m/s (set point 22); plot: {}", tr.speed[STEPS - 1], path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn main_runs_and_plots() {
        let tr = simulate();
        let path = std::env::temp_dir().join(format!("cruise_test_{}.svg", std::process::id()));
        plot(&tr, &path).unwrap();
        assert!(std::fs::read_to_string(&path).unwrap().starts_with("<svg"));
    }

    #[test]
    fn tracks_both_set_points() {
        let tr = simulate();
        // The last 5 s before each set-point change: within 0.2 m/s.
        for (end, target) in [(400, 25.0), (STEPS, 22.0)] {
            for k in end - 50..end {
                assert!((tr.speed[k] - target).abs() < 0.2, "step {k}: {}", tr.speed[k]);
            }
        }
        // Cruising at 22 m/s needs the throttle that balances the losses.
        let cruise = (DRAG * 22.0 * 22.0 + ROLLING) / FORCE;
        assert!((tr.throttle[STEPS - 1] - cruise).abs() < 0.01, "{}", tr.throttle[STEPS - 1]);
    }
}

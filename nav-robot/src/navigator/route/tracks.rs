//! The sonar ring's forecast of the movers, for giving way
//! ([`give_way`](super::give_way)): an echo that closes faster than the
//! robot's own motion explains is a mover's near face, somewhere on the
//! arc of its range across the beam, coming at the sensor at that rate.
//! The ring measures only the range rate, so the forecast moves the whole
//! arc straight at the sensor; a mover passing across the beam closes
//! slowly and is forecast to stand. Each moving echo is kept for
//! `memory` seconds (a mover's echo drops out of a beam as it turns or
//! as the robot does), extrapolated from when it was read.

use super::give_way::Forecast;
use crate::geometry::Vec2;

/// Points across a beam's arc: 0.1 m apart at 1.9 m for the 30° cone, so
/// that the footprint grown by the give-way margin cannot pass between two.
pub const ARC_POINTS: usize = 9;

/// An echo that closes like a mover.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingEcho {
    /// Where the sonar is, world frame.
    pub origin: Vec2,
    /// Its axis, world frame, radians.
    pub direction: f64,
    /// The reading, metres.
    pub range: f64,
    /// How fast it closes beyond the robot's own approach, m/s (> 0).
    pub rate: f64,
}

#[derive(Debug, Clone)]
struct Track {
    arc: [Vec2; ARC_POINTS],
    velocity: Vec2,
    seen: f64,
}

/// The moving echoes of the last `memory` seconds.
#[derive(Debug, Clone, Default)]
pub struct Tracks {
    tracks: Vec<Track>,
}

impl Tracks {
    /// Drops the echoes read more than `memory` seconds before `t` and
    /// adds `echoes`, read at `t` by beams of half width `half_cone`.
    pub fn update(&mut self, t: f64, memory: f64, half_cone: f64, echoes: &[MovingEcho]) {
        self.tracks.retain(|k| t - k.seen <= memory);
        for e in echoes {
            let (s, c) = e.direction.sin_cos();
            let arc = std::array::from_fn(|k| {
                let f = 2.0 * k as f64 / (ARC_POINTS - 1) as f64 - 1.0;
                let (ds, dc) = (e.direction + f * half_cone).sin_cos();
                [e.origin[0] + e.range * dc, e.origin[1] + e.range * ds]
            });
            self.tracks.push(Track { arc, velocity: [-e.rate * c, -e.rate * s], seen: t });
        }
    }

    /// Forgets every echo.
    pub fn clear(&mut self) {
        self.tracks.clear();
    }

    /// No moving echo remembered.
    pub fn is_empty(&self) -> bool {
        self.tracks.is_empty()
    }
}

impl Forecast for Tracks {
    fn movers_at(&self, t: f64, _centre: Vec2, _range: f64, out: &mut Vec<Vec2>) {
        for k in &self.tracks {
            let dt = t - k.seen;
            let [vx, vy] = k.velocity;
            out.extend(k.arc.iter().map(|p| [p[0] + vx * dt, p[1] + vy * dt]));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_moving_echo_is_an_arc_coming_at_the_sensor() {
        // A sonar at the origin looking along +x reads 1.5 m, closing at
        // 0.4 m/s. The arc spans ±15° at 1.5 m: its middle point (1.5, 0),
        // its ends (1.5 cos 15°, ±1.5 sin 15°) = (1.4489, ±0.3882).
        let mut tr = Tracks::default();
        let e = MovingEcho { origin: [0.0, 0.0], direction: 0.0, range: 1.5, rate: 0.4 };
        tr.update(10.0, 0.9, 15f64.to_radians(), &[e]);
        let mut out = Vec::new();
        tr.movers_at(10.0, [0.0, 0.0], 5.0, &mut out);
        assert_eq!(out.len(), ARC_POINTS);
        let near = |p: Vec2, q: Vec2| (p[0] - q[0]).abs() < 1e-4 && (p[1] - q[1]).abs() < 1e-4;
        assert!(near(out[ARC_POINTS / 2], [1.5, 0.0]));
        assert!(near(out[0], [1.4489, -0.3882]) && near(out[ARC_POINTS - 1], [1.4489, 0.3882]));
        // 2 s on, everything is 0.8 m nearer along −x.
        out.clear();
        tr.movers_at(12.0, [0.0, 0.0], 5.0, &mut out);
        assert!(near(out[ARC_POINTS / 2], [0.7, 0.0]) && near(out[0], [0.6489, -0.3882]));
        // Read 1 s ago with a 0.9 s memory, it is dropped.
        tr.update(11.0, 0.9, 15f64.to_radians(), &[]);
        assert!(tr.is_empty());
    }
}

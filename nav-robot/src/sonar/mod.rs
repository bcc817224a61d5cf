//! The Pioneer 3-DX sonar ring and its reading model.
//!
//! Which sonars exist and where they sit is data ([`RingLayout`]): the
//! paper's eight front sonars by default, the rear ring as an option
//! (`[sonar] rings = ["front", "rear"]`), or any list of mounts. Each sonar is a cone sampled by a few rays; the reading is
//! the nearest echo among the rays that are not lost to specular reflection
//! (a ray meeting a surface farther than the incidence cutoff from its
//! normal returns nothing), or the nearest polygon vertex inside the beam
//! and in line of sight (corners and edges diffract sound back from any
//! direction, so a corner pointing at the robot is still seen). Gaussian range noise (constant + proportional)
//! and random dropouts (a dropped reading reports the maximum range) come
//! from a seeded ChaCha RNG; every sonar draws the same number of random
//! numbers every step whatever it sees, so runs are reproducible.

mod layout;

pub use layout::{PIONEER_FRONT, PIONEER_REAR, Ring, RingLayout, SonarMount, axis_within};

use crate::geometry::wrap_angle;
use crate::robot::Pose;
use crate::world::World;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// Sonar model settings (the `[sonar]` table of a scenario).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SonarConfig {
    /// The Pioneer rings fitted, in reading order (default `["front"]`, the
    /// paper's eight sonars; `["front", "rear"]` adds units 8–15).
    pub rings: Vec<Ring>,
    /// Explicit mounts instead of `rings` (any number of sonars, e.g. a
    /// 16-sonar ring or a lidar as many one-ray beams).
    pub mounts: Option<Vec<SonarMount>>,
    /// Full beam width in degrees (30, MobileSim).
    pub cone_deg: f64,
    /// Rays per cone, spread evenly over the beam edges (5: every 7.5°).
    pub rays_per_sonar: usize,
    /// Shortest measurable range, metres (0.1); nearer echoes read this.
    pub min_range: f64,
    /// Longest range, metres (5.0); no echo reads this.
    pub max_range: f64,
    /// Rays meeting a surface more than this many degrees away from its
    /// normal are lost (specular reflection). 40 by default; see the README.
    pub incidence_cutoff_deg: f64,
    /// Polygon vertices inside the beam and in line of sight echo whatever
    /// the incidence (diffraction at edges and corners). Default true.
    pub corner_echoes: bool,
    /// Constant part of the range noise standard deviation, metres.
    pub noise_sigma: f64,
    /// Proportional part of the range noise standard deviation (σ += k·r).
    pub noise_prop: f64,
    /// Probability that a reading drops out (reads max range).
    pub dropout: f64,
}

impl Default for SonarConfig {
    fn default() -> Self {
        SonarConfig {
            rings: vec![Ring::Front],
            mounts: None,
            cone_deg: 30.0,
            rays_per_sonar: 5,
            min_range: 0.1,
            max_range: 5.0,
            incidence_cutoff_deg: 40.0,
            corner_echoes: true,
            noise_sigma: 0.01,
            noise_prop: 0.01,
            dropout: 0.01,
        }
    }
}

impl SonarConfig {
    /// The sonars this configuration describes.
    pub fn layout(&self) -> RingLayout {
        match &self.mounts {
            Some(m) => RingLayout::new(m.clone()),
            None => RingLayout::pioneer(&self.rings),
        }
    }
}

/// One scan of the ring.
#[derive(Debug, Clone, PartialEq)]
pub struct Scan {
    /// Readings in the layout's order, metres.
    pub ranges: Vec<f64>,
    /// D_RO = min of the readings (eq. 11), metres.
    pub d_ro: f64,
    /// θ_RO in the controllers' convention: measured clockwise from the
    /// heading, in (−π, π], positive = obstacle on the robot's right. It is
    /// the bearing, seen from the robot's centre, of the point at the
    /// nearest reading along that sonar's axis. 0 when nothing is seen.
    pub theta_ro: f64,
    /// Index of the sonar with the nearest reading (`None`: nothing seen).
    pub nearest: Option<usize>,
}

/// The sonar ring with its noise RNG and precomputed ray directions.
#[derive(Debug, Clone)]
pub struct SonarRing {
    /// Settings.
    pub config: SonarConfig,
    layout: RingLayout,
    /// Ray angle offsets within a cone (radians, relative to the axis).
    offsets: Vec<f64>,
    cos_cutoff: f64,
    rng: ChaCha8Rng,
}

impl SonarRing {
    /// A ring with the given settings and noise seed.
    pub fn new(config: SonarConfig, seed: u64) -> SonarRing {
        let n = config.rays_per_sonar.max(1);
        let half = config.cone_deg.to_radians() / 2.0;
        let offsets = if n == 1 {
            vec![0.0]
        } else {
            (0..n).map(|k| -half + 2.0 * half * k as f64 / (n - 1) as f64).collect()
        };
        SonarRing {
            layout: config.layout(),
            cos_cutoff: config.incidence_cutoff_deg.to_radians().cos(),
            config,
            offsets,
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    /// Where the sonars are.
    pub fn layout(&self) -> &RingLayout {
        &self.layout
    }

    /// The noise-free range of sonar `i` at `pose`: nearest non-specular
    /// echo over the cone's rays, clamped to `[min_range, max_range]`;
    /// `max_range` if no ray returns.
    /// `max_range` for an index past the layout's end.
    pub fn ideal_range(&self, world: &World, pose: Pose, i: usize) -> f64 {
        let c = &self.config;
        let (Some(m), Some(a)) = (self.layout.mounts().get(i), self.layout.axis(i)) else {
            return c.max_range;
        };
        let origin = m.origin(pose, pose.theta.sin_cos());
        let axis = pose.theta + a;
        let mut best = c.max_range;
        for off in &self.offsets {
            let (ds, dc) = (axis + off).sin_cos();
            let dir = [dc, ds];
            if let Some(h) = world.cast_ray(origin, dir, best) {
                let cos_inc = -(dir[0] * h.normal[0] + dir[1] * h.normal[1]);
                if cos_inc >= self.cos_cutoff {
                    best = h.t;
                }
            }
        }
        if c.corner_echoes {
            let (s, co) = axis.sin_cos();
            let cos_half = (c.cone_deg.to_radians() / 2.0).cos();
            if let Some(d) = world.corner_echo(origin, [co, s], cos_half, best) {
                best = d;
            }
        }
        best.max(c.min_range)
    }

    /// Reads every sonar (noise and dropouts included) and derives D_RO
    /// and θ_RO.
    pub fn scan(&mut self, world: &World, pose: Pose) -> Scan {
        let c = &self.config;
        let mut ranges = vec![c.max_range; self.layout.len()];
        for (i, r) in ranges.iter_mut().enumerate() {
            let ideal = self.ideal_range(world, pose, i);
            let u: f64 = self.rng.random();
            let z: f64 = self.rng.sample(StandardNormal);
            *r = if u < c.dropout || ideal >= c.max_range {
                c.max_range
            } else {
                (ideal + z * (c.noise_sigma + c.noise_prop * ideal)).clamp(c.min_range, c.max_range)
            };
        }
        derive(&self.layout, ranges, c.max_range)
    }
}

/// D_RO, θ_RO and the nearest sonar from the readings of `layout`'s
/// sonars: the minimum reading (eq. 11, first sonar wins ties) and the
/// clockwise bearing of the point it implies. Readings past the layout's
/// end are ignored.
///
/// ```
/// use nav_robot::sonar::{Ring, RingLayout, derive};
/// let front = RingLayout::pioneer(&[Ring::Front]);
/// // Only sonar 1 (+50°, left-front) sees something, at 1 m.
/// let s = derive(&front, vec![5.0, 1.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0], 5.0);
/// assert_eq!(s.d_ro, 1.0);
/// assert!(s.theta_ro < 0.0); // on the left: negative in the clockwise convention
/// ```
pub fn derive(layout: &RingLayout, ranges: Vec<f64>, max_range: f64) -> Scan {
    let mut nearest = None;
    let mut d = max_range;
    for (i, &r) in ranges.iter().enumerate().take(layout.len()) {
        if r < d {
            d = r;
            nearest = Some(i);
        }
    }
    let theta_ro = match nearest.and_then(|i| Some((layout.mounts().get(i)?, layout.axis(i)?))) {
        Some((m, a)) => {
            let p = [m.x + d * a.cos(), m.y + d * a.sin()];
            wrap_angle(-p[1].atan2(p[0]))
        }
        None => 0.0,
    };
    Scan { ranges, d_ro: d, theta_ro, nearest }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::geometry::Polygon;

    fn wall_x(x: f64) -> World {
        World::new(
            vec![
                Polygon::new(vec![[x, -10.0], [x + 0.2, -10.0], [x + 0.2, 10.0], [x, 10.0]])
                    .unwrap(),
            ],
            vec![],
            None,
        )
    }

    fn quiet() -> SonarConfig {
        SonarConfig { noise_sigma: 0.0, noise_prop: 0.0, dropout: 0.0, ..SonarConfig::default() }
    }

    #[test]
    fn wall_ahead_at_known_range() {
        // Wall face at x = 2; robot at the origin facing +x.
        let w = wall_x(2.0);
        let mut ring = SonarRing::new(quiet(), 1);
        let s = ring.scan(&w, Pose { x: 0.0, y: 0.0, theta: 0.0 });
        // Sonar 3 (+10°) at (0.166, 0.027): its five rays are at −5, 2.5, 10,
        // 17.5, 25°; the one nearest the wall normal, 2.5°, gives the shortest
        // echo: (2 − 0.166)/cos 2.5° = 1.834/0.999048 = 1.835747.
        // Sonar 4 mirrors it (same range).
        let expect = 1.834 / 2.5f64.to_radians().cos();
        assert!((s.ranges[3] - expect).abs() < 1e-9, "{:?}", s.ranges);
        assert!((s.ranges[4] - expect).abs() < 1e-9);
        // Sonar 2 (+30°) at (0.148, 0.078): rays 15..45°, nearest at 15°:
        // 1.852/cos 15° = 1.917322.
        assert!((s.ranges[2] - 1.852 / 15f64.to_radians().cos()).abs() < 1e-9);
        // ±50° sonars: rays 35..65° meet the wall 35..65° off its normal; 35°
        // is inside the 40° cutoff: (2 − 0.114)/cos 35° = 2.302393.
        assert!((s.ranges[1] - 1.886 / 35f64.to_radians().cos()).abs() < 1e-9);
        // ±90° sonars: rays 75..105° off the normal: all lost → max range.
        assert_eq!(s.ranges[0], 5.0);
        assert_eq!(s.ranges[7], 5.0);
        // D_RO is sonar 3's reading (first of the tie); θ_RO of the point
        // (0.166 + 1.8357 cos 10°, 0.027 + 1.8357 sin 10°) = (1.9739, 0.3458):
        // atan2 = 9.94°, clockwise convention → −9.937° (obstacle left of the heading).
        assert_eq!(s.nearest, Some(3));
        let p =
            [0.166 + expect * 10f64.to_radians().cos(), 0.027 + expect * 10f64.to_radians().sin()];
        assert!((s.theta_ro + p[1].atan2(p[0])).abs() < 1e-12);
        assert!(s.theta_ro < 0.0);
    }

    #[test]
    fn wall_at_an_angle_and_incidence_cutoff() {
        let w = wall_x(2.0);
        let ring = SonarRing::new(quiet(), 1);
        // Heading −40°: sonar 3's axis points at −30°, its rays at −45..−15°
        // meet the wall 15..45° off the normal; −15° is nearest and kept:
        // mount (0.166, 0.027) rotated by −40° has x = 0.166 cos40 + 0.027 sin40
        // = 0.12716 + 0.01736 = 0.14452; range = (2 − 0.14452)/cos 15° = 1.920915.
        let p = Pose { x: 0.0, y: 0.0, theta: -40f64.to_radians() };
        let mx = 0.166 * 40f64.to_radians().cos() + 0.027 * 40f64.to_radians().sin();
        let r = ring.ideal_range(&w, p, 3);
        assert!((r - (2.0 - mx) / 15f64.to_radians().cos()).abs() < 1e-9, "{r}");
        // Heading −70°: sonar 3's rays at −75..−45°: every one is ≥ 45° off the
        // normal, beyond the 40° cutoff: the wall is invisible to it.
        let p = Pose { x: 0.0, y: 0.0, theta: -70f64.to_radians() };
        assert_eq!(ring.ideal_range(&w, p, 3), 5.0);
        // With a 50° cutoff the −45° ray returns.
        let wide = SonarRing::new(SonarConfig { incidence_cutoff_deg: 50.0, ..quiet() }, 1);
        assert!(wide.ideal_range(&w, p, 3) < 5.0);
    }

    #[test]
    fn rear_ring_sees_behind() {
        // Wall face at x = −2 behind a robot facing +x.
        let w = World::new(
            vec![
                Polygon::new(vec![[-2.2, -10.0], [-2.0, -10.0], [-2.0, 10.0], [-2.2, 10.0]])
                    .unwrap(),
            ],
            vec![],
            None,
        );
        let pose = Pose { x: 0.0, y: 0.0, theta: 0.0 };
        let mut front = SonarRing::new(quiet(), 1);
        assert!(front.scan(&w, pose).ranges.iter().all(|&r| r == 5.0));
        let both = SonarConfig { rings: vec![Ring::Front, Ring::Rear], ..quiet() };
        let mut ring = SonarRing::new(both, 1);
        let s = ring.scan(&w, pose);
        assert_eq!(s.ranges.len(), 16);
        // Unit 11 (−170°) at (−0.255, −0.027): rays at −185, −177.5, …; the
        // −177.5° ray is 2.5° off the wall normal: (2 − 0.255)/cos 2.5°.
        let expect = 1.745 / 2.5f64.to_radians().cos();
        assert!((s.ranges[11] - expect).abs() < 1e-9, "{:?}", s.ranges);
        assert!((s.ranges[12] - expect).abs() < 1e-9);
        assert_eq!(s.nearest, Some(11));
        // Behind on the left (θ_RO clockwise, near ±π).
        assert!(s.theta_ro.abs() > 170f64.to_radians(), "{}", s.theta_ro);
    }

    #[test]
    fn range_limits_and_noise_are_seeded() {
        let w = wall_x(0.2);
        let ring = SonarRing::new(quiet(), 1);
        // Face 0.034 m ahead of sonar 3: below the 0.1 m minimum, reads 0.1.
        assert_eq!(ring.ideal_range(&w, Pose { x: 0.0, y: 0.0, theta: 0.0 }, 3), 0.1);
        let far = wall_x(8.0);
        assert_eq!(ring.ideal_range(&far, Pose { x: 0.0, y: 0.0, theta: 0.0 }, 3), 5.0);
        let noisy = SonarConfig { noise_sigma: 0.05, dropout: 0.2, ..SonarConfig::default() };
        let a: Vec<Scan> = {
            let mut r = SonarRing::new(noisy.clone(), 7);
            (0..20).map(|_| r.scan(&wall_x(2.0), Pose { x: 0.0, y: 0.0, theta: 0.0 })).collect()
        };
        let b: Vec<Scan> = {
            let mut r = SonarRing::new(noisy, 7);
            (0..20).map(|_| r.scan(&wall_x(2.0), Pose { x: 0.0, y: 0.0, theta: 0.0 })).collect()
        };
        assert_eq!(a, b);
        assert!(a.windows(2).any(|p| p[0].ranges != p[1].ranges));
    }
}

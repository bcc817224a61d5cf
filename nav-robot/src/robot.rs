//! The Pioneer 3-DX: parameters and the discrete kinematics of the paper's
//! eq. (3).
//!
//! World frame: x right, y up, angles counter-clockwise (atan2). With
//! `ω = (V_r − V_l)/(2L)` a faster right wheel turns the robot left, which is
//! physically right for a differential drive.

use serde::{Deserialize, Serialize};

/// A planar pose: position in metres, heading in radians (CCW from +x).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
    /// Heading in radians, counter-clockwise from +x.
    #[serde(default)]
    pub theta: f64,
}

/// Robot parameters. Defaults are the Pioneer 3-DX's (ARIA `p3dx.p`,
/// MobileSim): see the README for the sources and the paper's unitless
/// "L = 46".
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotParams {
    /// Distance between the wheels, `2L` in eq. (3), metres (0.33).
    pub wheel_separation: f64,
    /// Magnitude limit applied to each commanded wheel speed, m/s (1.2).
    pub max_wheel_speed: f64,
    /// Footprint length along the heading, metres (0.51), centred on the axle.
    pub length: f64,
    /// Footprint width, metres (0.43).
    pub width: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams { wheel_separation: 0.33, max_wheel_speed: 1.2, length: 0.51, width: 0.43 }
    }
}

impl RobotParams {
    /// Half-extents of the rectangular footprint (along, across the heading).
    pub fn half_extents(&self) -> [f64; 2] {
        [self.length / 2.0, self.width / 2.0]
    }

    /// One step of eq. (3): the wheel speeds are clamped to
    /// `±max_wheel_speed`, then
    /// `x += (V_r+V_l)/2·T·cos θ`, `y += (V_r+V_l)/2·T·sin θ`,
    /// `θ += T·(V_r−V_l)/(2L)` with `2L = wheel_separation`. The heading is
    /// kept unwrapped (continuous); callers wrap where they need to.
    ///
    /// ```
    /// use nav_robot::robot::{Pose, RobotParams};
    /// let p = RobotParams::default();
    /// let next = p.step(Pose { x: 0.0, y: 0.0, theta: 0.0 }, 0.5, 0.5, 0.3);
    /// assert!((next.x - 0.15).abs() < 1e-12 && next.y == 0.0 && next.theta == 0.0);
    /// ```
    pub fn step(&self, pose: Pose, v_r: f64, v_l: f64, dt: f64) -> Pose {
        let (v_r, v_l) = self.clamp(v_r, v_l);
        let v = 0.5 * (v_r + v_l);
        let (s, c) = pose.theta.sin_cos();
        Pose {
            x: pose.x + v * dt * c,
            y: pose.y + v * dt * s,
            theta: pose.theta + dt * (v_r - v_l) / self.wheel_separation,
        }
    }

    /// Clamps both wheel speeds to `±max_wheel_speed` (NaN becomes 0).
    pub fn clamp(&self, v_r: f64, v_l: f64) -> (f64, f64) {
        let m = self.max_wheel_speed;
        let c = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(-m, m) };
        (c(v_r), c(v_l))
    }

    /// The footprint's four corners in the world frame, counter-clockwise.
    pub fn corners(&self, pose: Pose) -> [[f64; 2]; 4] {
        let [hx, hy] = self.half_extents();
        let (s, c) = pose.theta.sin_cos();
        let f = |lx: f64, ly: f64| [pose.x + c * lx - s * ly, pose.y + s * lx + c * ly];
        [f(hx, hy), f(-hx, hy), f(-hx, -hy), f(hx, -hy)]
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const P: RobotParams =
        RobotParams { wheel_separation: 0.33, max_wheel_speed: 1.2, length: 0.51, width: 0.43 };

    #[test]
    fn straight_line() {
        // V_r = V_l = 0.4 m/s, T = 0.3 s, θ = 0: each step moves 0.4·0.3 = 0.12 m along x.
        // Ten steps: x = 1.2 m, y = 0, θ = 0 (Vr − Vl = 0).
        let mut p = Pose { x: 0.0, y: 0.0, theta: 0.0 };
        for _ in 0..10 {
            p = P.step(p, 0.4, 0.4, 0.3);
        }
        assert!((p.x - 1.2).abs() < 1e-12);
        assert_eq!(p.y, 0.0);
        assert_eq!(p.theta, 0.0);
        // Heading 90°: motion along +y. 10·0.12 = 1.2; x stays at cos(π/2)·… ≈ 7e-17·1.2.
        let mut q = Pose { x: 0.0, y: 0.0, theta: PI / 2.0 };
        for _ in 0..10 {
            q = P.step(q, 0.4, 0.4, 0.3);
        }
        assert!((q.y - 1.2).abs() < 1e-12 && q.x.abs() < 1e-12);
    }

    #[test]
    fn turn_on_the_spot() {
        // V_r = 0.2, V_l = −0.2: v = 0, ω = 0.4/0.33 = 1.212121… rad/s.
        // One step of T = 0.3 s turns by 0.3·0.4/0.33 = 0.363636… rad, position unchanged.
        let p = P.step(Pose { x: 1.0, y: 2.0, theta: 0.0 }, 0.2, -0.2, 0.3);
        assert_eq!((p.x, p.y), (1.0, 2.0));
        assert!((p.theta - 0.12 / 0.33).abs() < 1e-12);
        // Vr > Vl turns left (CCW, θ increases): the sign convention.
        assert!(p.theta > 0.0);
    }

    #[test]
    fn constant_arc_matches_the_circle() {
        // V_r = 0.5, V_l = 0.3: v = 0.4 m/s, ω = 0.2/0.33 = 0.60606 rad/s,
        // radius R = v/ω = 0.4·0.33/0.2 = 0.66 m, centre (0, R) from pose (0,0,0).
        // A quarter turn takes π/2 / ω = 2.5918 s; with T = 0.003 s (864 steps,
        // angle 864·0.003·0.60606 = 1.5709 ≈ π/2) the Euler integration of
        // eq. (3) stays within O(v·T) ≈ 1.2 mm of the circle x² + (y−R)² = R².
        let dt = 0.003;
        let r = 0.66;
        let mut p = Pose { x: 0.0, y: 0.0, theta: 0.0 };
        let steps = (PI / 2.0 / (0.2 / 0.33) / dt).round() as usize;
        for _ in 0..steps {
            p = P.step(p, 0.5, 0.3, dt);
            let rr = (p.x * p.x + (p.y - r) * (p.y - r)).sqrt();
            assert!((rr - r).abs() < 2e-3, "off the circle by {}", rr - r);
        }
        // After a quarter turn the robot is near (R, R) heading +y.
        assert!((p.x - r).abs() < 3e-3 && (p.y - r).abs() < 3e-3, "{p:?}");
        assert!((p.theta - PI / 2.0).abs() < 2e-3);
    }

    #[test]
    fn speeds_are_clamped() {
        let p = P.step(Pose { x: 0.0, y: 0.0, theta: 0.0 }, 5.0, 5.0, 1.0);
        assert!((p.x - 1.2).abs() < 1e-12);
        assert_eq!(P.clamp(f64::NAN, -3.0), (0.0, -1.2));
    }
}

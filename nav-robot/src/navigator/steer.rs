//! Unicycle commands `(v, ω)` as wheel speeds under the robot's wheel limit,
//! and the proportional heading controller the APF and Bug2 baselines steer
//! with.

use crate::geometry::wrap_angle;
use crate::robot::RobotParams;

/// Wheel speeds `(v_r, v_l)` for forward speed `v` (m/s) and turn rate `ω`
/// (rad/s, counter-clockwise), the inverse of eq. (3):
/// `v_r = v + ω·2L/2`, `v_l = v − ω·2L/2` with `2L = wheel_separation`.
/// When a wheel would exceed `max_wheel_speed` the turn is kept (clamped to
/// what the wheels can do on the spot) and `v` is reduced, so that steering
/// away from an obstacle is never traded for speed.
///
/// ```
/// use nav_robot::navigator::steer::wheels;
/// use nav_robot::robot::RobotParams;
/// let p = RobotParams::default(); // 2L = 0.33 m, 1.2 m/s per wheel
/// let (r, l) = wheels(&p, 0.5, 1.0); // ω·2L/2 = 0.165
/// assert!((r - 0.665).abs() < 1e-12 && (l - 0.335).abs() < 1e-12);
/// let (r, l) = wheels(&p, 1.2, 2.0); // 0.33 of turn: v drops to 0.87
/// assert!((r - 1.2).abs() < 1e-12 && (l - 0.54).abs() < 1e-12);
/// ```
pub fn wheels(robot: &RobotParams, v: f64, omega: f64) -> (f64, f64) {
    let m = robot.max_wheel_speed;
    let w = (0.5 * omega * robot.wheel_separation).clamp(-m, m);
    let room = m - w.abs();
    let v = v.clamp(-room, room);
    (v + w, v - w)
}

/// A proportional heading controller: turn rate `ω = k·e` (clamped to
/// `±omega_max`) on the heading error `e = wrap(φ − θ)` (world frame,
/// counter-clockwise), forward speed `v_max·max(0, cos e)` so that the robot
/// turns on the spot toward a heading behind it. Returns `(v, ω)`.
///
/// ```
/// use nav_robot::navigator::steer::heading_control;
/// let (v, w) = heading_control(0.0, std::f64::consts::FRAC_PI_3, 0.4, 2.0, 1.5);
/// assert!((v - 0.2).abs() < 1e-12); // cos 60° = 0.5
/// assert!((w - 1.5).abs() < 1e-12); // 2·π/3 = 2.09, clamped
/// ```
pub fn heading_control(theta: f64, phi: f64, v_max: f64, k: f64, omega_max: f64) -> (f64, f64) {
    let e = wrap_angle(phi - theta);
    (v_max * e.cos().max(0.0), (k * e).clamp(-omega_max, omega_max))
}

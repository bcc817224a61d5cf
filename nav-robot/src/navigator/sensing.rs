//! What the navigator derives from the pose, the target and the sonar scan:
//! the target errors (eqs. 4–7), whether the way to the target is clear, and
//! the speed governor near walls ahead.

use super::NavigatorConfig;
use crate::geometry::{Vec2, wrap_angle};
use crate::robot::Pose;
use crate::sonar::{N_SONARS, SONAR_ANGLES_DEG, Scan};

/// D_RT (eq. 4) and θ_RT in the controllers' clockwise convention:
/// `wrap(θ_R − θ_T)`, positive when the target is on the robot's right.
///
/// ```
/// use nav_robot::navigator::target_errors;
/// use nav_robot::robot::Pose;
/// // Target straight to the left of a robot facing +x.
/// let (d, th) = target_errors(Pose { x: 0.0, y: 0.0, theta: 0.0 }, [0.0, 2.0]);
/// assert_eq!(d, 2.0);
/// assert!((th + std::f64::consts::FRAC_PI_2).abs() < 1e-12); // left = negative
/// ```
pub fn target_errors(pose: Pose, target: Vec2) -> (f64, f64) {
    let ex = target[0] - pose.x;
    let ey = target[1] - pose.y;
    let d = (ex * ex + ey * ey).sqrt();
    let theta_t = ey.atan2(ex);
    (d, wrap_angle(pose.theta - theta_t))
}

/// Is the way toward the target free? Every sonar whose axis is within 45°
/// of the target's bearing reads more than `min(d_rt, need)`. `theta_rt` is
/// clockwise (the controllers' convention). A target outside the ring's
/// field of view (beyond ±120°, i.e. more than 15° behind the side
/// sonars' beam edges) is not known to be clear.
pub fn target_clear(scan: &Scan, theta_rt: f64, d_rt: f64, need: f64) -> bool {
    let bearing = -theta_rt;
    if bearing.abs() > 120f64.to_radians() {
        return false;
    }
    let need = d_rt.min(need);
    (0..N_SONARS).all(|i| {
        (SONAR_ANGLES_DEG[i].to_radians() - bearing).abs() > 45f64.to_radians()
            || scan.ranges[i] > need
    })
}

/// The speed governor: keeps the controllers' turn rate `v_r − v_l` and
/// scales the forward speed `(v_r + v_l)/2` by
/// `clamp((f − stop)/(slow − stop), 0, 1)`, `f` the nearest of the six
/// front sonars. FLC-RO's row S never stops (its slowest cell, Z/M, still
/// moves the centre at 0.1 m/s; Z/F at 0.18 m/s): within ~0.3 m of a wall
/// ahead, turning while creeping forward swept the body's front corners
/// (0.334 m from the axle) into it.
///
/// ```
/// use nav_robot::navigator::{NavigatorConfig, govern};
/// use nav_robot::sonar::derive;
/// let c = NavigatorConfig::default();
/// let s = derive([5.0, 5.0, 5.0, 0.15, 5.0, 5.0, 5.0, 5.0], 5.0);
/// let (r, l) = govern(&c, &s, 0.0, 0.35);
/// assert!((r + l).abs() < 1e-12 && l > r); // turns on the spot, same rate
/// ```
pub fn govern(c: &NavigatorConfig, scan: &Scan, v_r: f64, v_l: f64) -> (f64, f64) {
    let f = scan.ranges[1..N_SONARS - 1].iter().copied().fold(f64::INFINITY, f64::min);
    let span = (c.slow_distance - c.stop_distance).max(1e-9);
    let k = ((f - c.stop_distance) / span).clamp(0.0, 1.0);
    let (v, w) = (0.5 * (v_r + v_l), 0.5 * (v_r - v_l));
    (k * v + w, k * v - w)
}

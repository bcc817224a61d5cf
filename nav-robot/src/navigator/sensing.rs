//! What navigators derive from the pose, the target and the sonar scan: the
//! target errors (eqs. 4–7), whether the way to the target is clear, and the
//! nearest reading ahead.

use crate::geometry::{Vec2, wrap_angle};
use crate::robot::Pose;
use crate::sonar::{RingLayout, Scan};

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

/// Half-width of the sector of sonars that must see past the target for the
/// way to count as clear, radians (45°).
fn clear_sector() -> f64 {
    45f64.to_radians()
}

/// Is the way toward the target free? Every sonar whose axis is within 45°
/// of the target's bearing reads more than `min(d_rt, need)`. `theta_rt` is
/// clockwise (the controllers' convention). A target outside the ring's
/// field of view by more than 30° (for the front ring: beyond ±120°, 15°
/// behind the side sonars' beam edges) is not known to be clear.
///
/// ```
/// use nav_robot::navigator::target_clear;
/// use nav_robot::sonar::{Ring, RingLayout, derive};
/// let front = RingLayout::pioneer(&[Ring::Front]);
/// let mut r = vec![5.0; 8];
/// r[3] = 0.6; // +10°: an obstacle just left of straight ahead
/// let s = derive(&front, r, 5.0);
/// assert!(!target_clear(&front, &s, 0.0, 3.0, 1.0)); // target ahead: blocked
/// assert!(target_clear(&front, &s, -1.4, 3.0, 1.0)); // target at +80° (left): clear
/// assert!(!target_clear(&front, &s, 3.0, 3.0, 1.0)); // behind: unknown
/// ```
pub fn target_clear(ring: &RingLayout, scan: &Scan, theta_rt: f64, d_rt: f64, need: f64) -> bool {
    let bearing = -theta_rt;
    if bearing.abs() > ring.field_of_view() + 30f64.to_radians() {
        return false;
    }
    let need = d_rt.min(need);
    ring.within(bearing, clear_sector()).all(|i| scan.ranges.get(i).is_none_or(|&r| r > need))
}

/// The nearest reading of the sonars whose axes are within `half_width` of
/// straight ahead, metres (`∞` if there is none).
pub fn front_min(ring: &RingLayout, scan: &Scan, half_width: f64) -> f64 {
    ring.within(0.0, half_width)
        .filter_map(|i| scan.ranges.get(i).copied())
        .fold(f64::INFINITY, f64::min)
}

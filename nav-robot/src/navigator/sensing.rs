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

/// `n` bearings spread evenly over a sonar beam of full width `cone_deg`,
/// radians relative to its axis (`[0]` for `n ≤ 1`): where along its beam an
/// echo may have come from.
///
/// ```
/// use nav_robot::navigator::cone_offsets;
/// let o = cone_offsets(30.0, 3);
/// assert_eq!(o.len(), 3);
/// assert!((o[0] + 15f64.to_radians()).abs() < 1e-12 && o[1] == 0.0);
/// assert_eq!(cone_offsets(30.0, 1), vec![0.0]);
/// ```
pub fn cone_offsets(cone_deg: f64, n: usize) -> Vec<f64> {
    if n <= 1 {
        return vec![0.0];
    }
    let half = 0.5 * cone_deg.to_radians();
    (0..n).map(|k| -half + 2.0 * half * k as f64 / (n - 1) as f64).collect()
}

/// The echo points of a scan in the world frame: for every sonar whose
/// reading is below `max_range` (an echo, not a miss or a dropout), a point
/// at that range from its mount along its axis turned by each of `offsets`
/// (radians; `&[0.0]` for the axis alone, [`cone_offsets`] to spread the
/// echo over the beam, since a sonar does not tell where in its cone the
/// echo came from), at `pose`. The conventional baselines (APF, DWA) treat
/// these as obstacle points.
///
/// ```
/// use nav_robot::navigator::echo_points;
/// use nav_robot::robot::Pose;
/// use nav_robot::sonar::{Ring, RingLayout, derive};
/// let front = RingLayout::pioneer(&[Ring::Front]);
/// let mut r = vec![5.0; 8];
/// r[0] = 1.0; // +90°, mounted at (0.069, 0.136): the point (0.069, 1.136)
/// let s = derive(&front, r, 5.0);
/// let p: Vec<_> =
///     echo_points(Pose { x: 1.0, y: 0.0, theta: 0.0 }, &front, &s, 5.0, &[0.0]).collect();
/// assert_eq!(p.len(), 1);
/// assert!((p[0][0] - 1.069).abs() < 1e-12 && (p[0][1] - 1.136).abs() < 1e-12);
/// ```
pub fn echo_points<'a>(
    pose: Pose,
    ring: &'a RingLayout,
    scan: &'a Scan,
    max_range: f64,
    offsets: &'a [f64],
) -> impl Iterator<Item = Vec2> + 'a {
    let (s, c) = pose.theta.sin_cos();
    ring.mounts()
        .iter()
        .zip(ring.axes())
        .zip(&scan.ranges)
        .filter(move |(_, r)| **r < max_range)
        .flat_map(move |((m, a), r)| {
            offsets.iter().map(move |o| {
                let lx = m.x + r * (a + o).cos();
                let ly = m.y + r * (a + o).sin();
                [pose.x + c * lx - s * ly, pose.y + s * lx + c * ly]
            })
        })
}

/// Remembered echo points nearer than this to a new one are replaced by
/// it, metres (about a sonar's range resolution plus noise).
pub const MERGE_RADIUS: f64 = 0.08;

/// Echo points of the last `horizon` seconds in the world frame (the pose
/// is known, so old points stay where they were seen): a short memory that
/// lets a front-only ring remember a wall after turning away from it.
/// `horizon = 0` keeps only the current scan. A new point replaces the
/// remembered ones within [`MERGE_RADIUS`] of it, so a wall seen on many
/// scans is as many points as one sighting (a potential field summed over
/// the points does not grow with the time spent looking at it).
///
/// ```
/// use nav_robot::navigator::EchoMemory;
/// use nav_robot::robot::Pose;
/// use nav_robot::sonar::{Ring, RingLayout, derive};
/// let front = RingLayout::pioneer(&[Ring::Front]);
/// let mut r = vec![5.0; 8];
/// r[3] = 1.0;
/// let s = derive(&front, r, 5.0);
/// let p = Pose { x: 0.0, y: 0.0, theta: 0.0 };
/// let mut m = EchoMemory::default();
/// m.update(0.0, 1.0, p, &front, &s, 5.0, &[0.0]);
/// m.update(0.3, 1.0, p, &front, &s, 5.0, &[0.0]); // the same echo again: merged
/// assert_eq!(m.points().count(), 1);
/// m.update(2.0, 1.0, p, &front, &derive(&front, vec![5.0; 8], 5.0), 5.0, &[0.0]);
/// assert_eq!(m.points().count(), 0); // older than 1 s: forgotten
/// // A reading 0.2 m away spread over the beam (±15°): its three points
/// // are 5 cm apart, and all three are kept (they are one scan's, not a
/// // repeat of an older sighting).
/// let mut r = vec![5.0; 8];
/// r[3] = 0.2;
/// let near = derive(&front, r, 5.0);
/// let spread = [-0.26, 0.0, 0.26];
/// m.update(3.0, 1.0, p, &front, &near, 5.0, &spread);
/// assert_eq!(m.points().count(), 3);
/// m.update(3.3, 1.0, p, &front, &near, 5.0, &spread); // seen again: still 3
/// assert_eq!(m.points().count(), 3);
/// ```
#[derive(Debug, Clone, Default)]
pub struct EchoMemory {
    /// (time seen, point), oldest first.
    points: std::collections::VecDeque<(f64, Vec2)>,
}

impl EchoMemory {
    /// Drops points older than `horizon` seconds before `t`, then adds this
    /// scan's echo points seen at time `t` (each reading at the beam
    /// `offsets`, see [`echo_points`]).
    #[allow(clippy::too_many_arguments)]
    pub fn update(
        &mut self,
        t: f64,
        horizon: f64,
        pose: Pose,
        ring: &RingLayout,
        scan: &Scan,
        max_range: f64,
        offsets: &[f64],
    ) {
        while self.points.front().is_some_and(|(seen, _)| t - seen > horizon + 1e-9) {
            self.points.pop_front();
        }
        let r2 = MERGE_RADIUS * MERGE_RADIUS;
        for p in echo_points(pose, ring, scan, max_range, offsets) {
            // Only older sightings are merged away: the points of this
            // scan are all kept, however close (a near reading's points
            // spread over the beam are centimetres apart).
            self.points.retain(|(seen, q)| {
                *seen >= t || (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) >= r2
            });
            self.points.push_back((t, p));
        }
    }

    /// The remembered points, oldest first.
    pub fn points(&self) -> impl Iterator<Item = Vec2> + '_ {
        self.points.iter().map(|(_, p)| *p)
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.points.clear();
    }
}

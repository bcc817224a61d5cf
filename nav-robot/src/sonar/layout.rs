//! Where the sonars are: each one's mount point and axis in the robot frame,
//! as data. The code asks the layout by bearing ("the sonar nearest −90°",
//! "every sonar within 45° of the target"), never by index, so that the
//! Pioneer's front ring, its front and rear rings, or a scenario's own list
//! of mounts (a 16-sonar ring, a lidar as many narrow beams) are a config
//! change.

use crate::geometry::wrap_angle;
use serde::{Deserialize, Serialize};

/// One sonar: mount point in metres in the robot frame (x forward, y left)
/// and axis angle in degrees (0 = straight ahead, positive = left).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SonarMount {
    /// Forward offset, metres.
    pub x: f64,
    /// Leftward offset, metres.
    pub y: f64,
    /// Axis, degrees counter-clockwise from the heading.
    pub angle_deg: f64,
}

impl SonarMount {
    /// Where the sonar is in the world frame with the robot at `pose`,
    /// given `pose.theta`'s sine and cosine (`pose.theta.sin_cos()`, taken
    /// once for the whole ring).
    ///
    /// ```
    /// use nav_robot::robot::Pose;
    /// use nav_robot::sonar::SonarMount;
    /// let m = SonarMount { x: 0.1, y: 0.2, angle_deg: 0.0 };
    /// let pose = Pose { x: 1.0, y: 2.0, theta: std::f64::consts::FRAC_PI_2 };
    /// // Facing +y: forward 0.1 is +y, left 0.2 is -x.
    /// let [x, y] = m.origin(pose, pose.theta.sin_cos());
    /// assert!((x - 0.8).abs() < 1e-12 && (y - 2.1).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn origin(&self, pose: crate::robot::Pose, (s, c): (f64, f64)) -> [f64; 2] {
        [pose.x + c * self.x - s * self.y, pose.y + s * self.x + c * self.y]
    }
}

/// A named ring of the Pioneer 3-DX (ARIA `p3dx.p`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Ring {
    /// Units 0–7: +90, +50, +30, +10, −10, −30, −50, −90° (the paper's ring).
    Front,
    /// Units 8–15: −90, −130, −150, −170, 170, 150, 130, 90°.
    Rear,
}

/// The Pioneer 3-DX front ring, units 0–7 (0 on the left side): mounts
/// (69, 136), (114, 119), (148, 78), (166, 27) mm, mirrored.
pub const PIONEER_FRONT: [SonarMount; 8] = [
    SonarMount { x: 0.069, y: 0.136, angle_deg: 90.0 },
    SonarMount { x: 0.114, y: 0.119, angle_deg: 50.0 },
    SonarMount { x: 0.148, y: 0.078, angle_deg: 30.0 },
    SonarMount { x: 0.166, y: 0.027, angle_deg: 10.0 },
    SonarMount { x: 0.166, y: -0.027, angle_deg: -10.0 },
    SonarMount { x: 0.148, y: -0.078, angle_deg: -30.0 },
    SonarMount { x: 0.114, y: -0.119, angle_deg: -50.0 },
    SonarMount { x: 0.069, y: -0.136, angle_deg: -90.0 },
];

/// The Pioneer 3-DX rear ring, units 8–15 (ARIA `p3dx.p`, mm and degrees):
/// (−157, −136, −90), (−203, −119, −130), (−237, −78, −150),
/// (−255, −27, −170), (−255, 27, 170), (−237, 78, 150), (−203, 119, 130),
/// (−157, 136, 90).
pub const PIONEER_REAR: [SonarMount; 8] = [
    SonarMount { x: -0.157, y: -0.136, angle_deg: -90.0 },
    SonarMount { x: -0.203, y: -0.119, angle_deg: -130.0 },
    SonarMount { x: -0.237, y: -0.078, angle_deg: -150.0 },
    SonarMount { x: -0.255, y: -0.027, angle_deg: -170.0 },
    SonarMount { x: -0.255, y: 0.027, angle_deg: 170.0 },
    SonarMount { x: -0.237, y: 0.078, angle_deg: 150.0 },
    SonarMount { x: -0.203, y: 0.119, angle_deg: 130.0 },
    SonarMount { x: -0.157, y: 0.136, angle_deg: 90.0 },
];

impl Ring {
    /// The ring's mounts.
    pub fn mounts(self) -> &'static [SonarMount] {
        match self {
            Ring::Front => &PIONEER_FRONT,
            Ring::Rear => &PIONEER_REAR,
        }
    }
}

/// The sonars of a robot, in reading order.
#[derive(Debug, Clone, PartialEq)]
pub struct RingLayout {
    mounts: Vec<SonarMount>,
    /// Axis angles in radians (`angle_deg.to_radians()`), counter-clockwise.
    axes: Vec<f64>,
}

impl RingLayout {
    /// A layout from a list of mounts.
    pub fn new(mounts: Vec<SonarMount>) -> RingLayout {
        let axes = mounts.iter().map(|m| m.angle_deg.to_radians()).collect();
        RingLayout { mounts, axes }
    }

    /// The named Pioneer rings, in the order given.
    pub fn pioneer(rings: &[Ring]) -> RingLayout {
        RingLayout::new(rings.iter().flat_map(|r| r.mounts().iter().copied()).collect())
    }

    /// Number of sonars.
    pub fn len(&self) -> usize {
        self.mounts.len()
    }

    /// True when there is no sonar.
    pub fn is_empty(&self) -> bool {
        self.mounts.is_empty()
    }

    /// The mounts, in reading order.
    pub fn mounts(&self) -> &[SonarMount] {
        &self.mounts
    }

    /// Sonar `i`'s axis, radians counter-clockwise from the heading
    /// (`None` past the end).
    pub fn axis(&self, i: usize) -> Option<f64> {
        self.axes.get(i).copied()
    }

    /// The axes, radians counter-clockwise from the heading, in reading order.
    pub fn axes(&self) -> &[f64] {
        &self.axes
    }

    /// The sonar whose axis is nearest `bearing` (radians, counter-clockwise;
    /// the first wins ties), if its axis is within `tolerance` of it.
    ///
    /// ```
    /// use nav_robot::sonar::{Ring, RingLayout};
    /// let front = RingLayout::pioneer(&[Ring::Front]);
    /// assert_eq!(front.nearest_axis((-90f64).to_radians(), 0.1), Some(7));
    /// assert_eq!(front.nearest_axis(std::f64::consts::PI, 0.5), None); // nothing looks back
    /// ```
    pub fn nearest_axis(&self, bearing: f64, tolerance: f64) -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for (i, a) in self.axes.iter().enumerate() {
            let d = wrap_angle(a - bearing).abs();
            if best.is_none_or(|(_, bd)| d < bd) {
                best = Some((i, d));
            }
        }
        best.filter(|&(_, d)| d <= tolerance).map(|(i, _)| i)
    }

    /// Indices of the sonars whose axes are within `half_width` of
    /// `bearing` (radians, counter-clockwise).
    pub fn within(&self, bearing: f64, half_width: f64) -> impl Iterator<Item = usize> + '_ {
        self.axes
            .iter()
            .enumerate()
            .filter(move |(_, a)| axis_within(**a, bearing, half_width))
            .map(|(i, _)| i)
    }

    /// The widest angle from the heading that some sonar's axis reaches,
    /// radians (π/2 for the front ring, π with the rear ring).
    pub fn field_of_view(&self) -> f64 {
        self.axes.iter().map(|a| wrap_angle(*a).abs()).fold(0.0, f64::max)
    }
}

/// Is a sonar axis (radians, robot frame) within `half_width` of
/// `bearing`? The test of [`RingLayout::within`].
pub fn axis_within(axis: f64, bearing: f64, half_width: f64) -> bool {
    wrap_angle(axis - bearing).abs() <= half_width
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn pioneer_rings_match_aria() {
        let both = RingLayout::pioneer(&[Ring::Front, Ring::Rear]);
        assert_eq!(both.len(), 16);
        // Unit 11 (index 11) at (−255, −27) mm, −170°.
        assert_eq!(both.mounts()[11], SonarMount { x: -0.255, y: -0.027, angle_deg: -170.0 });
        // Straight back: units 11 and 12 are 10° off; the first wins the tie.
        assert_eq!(both.nearest_axis(std::f64::consts::PI, 0.2), Some(11));
        // Within 45° of straight ahead: ±10 and ±30°.
        let front = RingLayout::pioneer(&[Ring::Front]);
        assert_eq!(front.within(0.0, 45f64.to_radians()).collect::<Vec<_>>(), vec![2, 3, 4, 5]);
        assert!((front.field_of_view() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((both.field_of_view() - 170f64.to_radians()).abs() < 1e-15);
    }
}

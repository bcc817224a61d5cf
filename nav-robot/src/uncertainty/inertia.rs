//! Inertia: each wheel's speed moves toward its command by at most
//! `wheel_accel · dt` per control period, instead of reaching it at once
//! (the kinematic model of eq. (3) alone changes speed within a period).
//! The wheels start at rest.

/// The wheels' speeds and their acceleration limit.
#[derive(Debug, Clone)]
pub struct Inertia {
    /// m/s² per wheel; 0: none (the command acts at once).
    accel: f64,
    /// The wheels' speeds now, m/s.
    wheels: (f64, f64),
}

impl Inertia {
    /// A limit of `accel` m/s² per wheel (0: none).
    pub fn new(accel: f64) -> Inertia {
        Inertia { accel, wheels: (0.0, 0.0) }
    }

    /// The wheel speeds over the next `dt` seconds under command `cmd`.
    ///
    /// ```
    /// use nav_robot::uncertainty::inertia::Inertia;
    /// // 1 m/s², 0.1 s periods: 0.1 m/s more per period.
    /// let mut i = Inertia::new(1.0);
    /// let (r, l) = i.apply((0.5, -0.05), 0.1);
    /// assert!((r - 0.1).abs() < 1e-15 && (l + 0.05).abs() < 1e-15);
    /// let (r, _) = i.apply((0.5, 0.0), 0.1);
    /// assert!((r - 0.2).abs() < 1e-15);
    /// // No limit: the command at once.
    /// assert_eq!(Inertia::new(0.0).apply((0.5, -0.3), 0.1), (0.5, -0.3));
    /// ```
    pub fn apply(&mut self, cmd: (f64, f64), dt: f64) -> (f64, f64) {
        if self.accel <= 0.0 {
            return cmd;
        }
        let step = self.accel * dt;
        let toward = |now: f64, to: f64| now + (to - now).clamp(-step, step);
        self.wheels = (toward(self.wheels.0, cmd.0), toward(self.wheels.1, cmd.1));
        self.wheels
    }
}

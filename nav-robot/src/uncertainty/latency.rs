//! Latency: a command reaches the wheels `n` control periods after it was
//! decided; until the first one arrives the wheels stand still.

use std::collections::VecDeque;

/// A FIFO of wheel commands, `n` deep.
#[derive(Debug, Clone)]
pub struct Latency {
    queue: VecDeque<(f64, f64)>,
}

impl Latency {
    /// `n` periods of delay (0: none).
    pub fn new(n: usize) -> Latency {
        Latency { queue: std::iter::repeat_n((0.0, 0.0), n).collect() }
    }

    /// Queues this step's command and returns the one that acts now.
    ///
    /// ```
    /// use nav_robot::uncertainty::latency::Latency;
    /// let mut l = Latency::new(1);
    /// assert_eq!(l.delay((0.3, 0.2)), (0.0, 0.0));
    /// assert_eq!(l.delay((0.1, 0.1)), (0.3, 0.2));
    /// assert_eq!(Latency::new(0).delay((0.3, 0.2)), (0.3, 0.2));
    /// ```
    pub fn delay(&mut self, cmd: (f64, f64)) -> (f64, f64) {
        self.queue.push_back(cmd);
        self.queue.pop_front().unwrap_or(cmd)
    }
}

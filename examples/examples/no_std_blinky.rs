//! What a microcontroller crate writes: a `#![no_std]` library (no heap, no
//! floats formatting, no panics on any input) that turns a 12-bit ambient
//! light reading into the PWM duty of a blinking LED. The fuzzy part is
//! `examples/specs/dimmer.fzl` compiled with `controller!`: the darker the
//! room, the brighter the blink. The crate depends on `fuzzy-dsl` with
//! `default-features = false` (the numeric core only) and `fuzzy-macros`.
//!
//! On a board, a timer interrupt would call [`Blinky::tick`] every 10 ms and
//! write the result to the PWM compare register. Here the tests run it on the
//! host (with std, for the test harness only).
#![cfg_attr(not(test), no_std)]

fuzzy_macros::controller!(Dimmer = "../specs/dimmer.fzl");

/// PWM counts at full duty (a 10-bit timer).
pub const PWM_TOP: u16 = 1023;
/// Ticks per blink period (1 s at 10 ms per tick): on for the first half.
pub const PERIOD: u16 = 100;

/// The blinking LED's state.
#[derive(Debug, Clone, Copy, Default)]
pub struct Blinky {
    tick: u16,
}

impl Blinky {
    /// Advance one tick with the latest ambient reading (12-bit ADC, 0 =
    /// dark, 4095 = bright); returns the PWM duty in `0..=PWM_TOP`.
    pub fn tick(&mut self, adc: u16) -> u16 {
        self.tick = (self.tick + 1) % PERIOD;
        if self.tick >= PERIOD / 2 {
            return 0;
        }
        let ambient = f64::from(adc.min(4095)) / 4095.0;
        let power = Dimmer::infer(ambient).power;
        // `power` is in [0, 1] (never NaN), so the cast cannot overflow.
        (power * f64::from(PWM_TOP) + 0.5) as u16
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blinks_brighter_in_the_dark() {
        let mut led = Blinky::default();
        let dark: [u16; 100] = core::array::from_fn(|_| led.tick(0));
        let mut led = Blinky::default();
        let bright: [u16; 100] = core::array::from_fn(|_| led.tick(4095));
        // Half of each period on, half off.
        assert_eq!(dark.iter().filter(|&&d| d > 0).count(), 50);
        // Dark: `HIGH` alone, centroid 0.75 → round(0.75 · 1023) = 767.
        assert_eq!(dark[0], 767);
        // Bright: `LOW` alone, centroid 0.25 → round(0.25 · 1023) = 256.
        assert_eq!(bright[0], 256);
        // Out-of-range readings are clamped, never a panic.
        assert_eq!(Blinky::default().tick(u16::MAX), 256);
    }
}

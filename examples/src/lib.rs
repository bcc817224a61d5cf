//! Runnable examples of `.fzl` controllers compiled with
//! `fuzzy_macros::controller!`; see `examples/` (run one with
//! `cargo run -p fzl-examples --example tipper`):
//!
//! - `tipper`: the classic tipping problem as an IT2 controller, a first
//!   controller;
//! - `cruise_control`: an allocation-free controller called in a loop, its
//!   trajectory plotted to SVG;
//! - `from_fuzzylite`: a FuzzyLite (FLL) engine turned into `.fzl` and
//!   compiled;
//! - `no_std_blinky`: a `#![no_std]` library, what a microcontroller crate
//!   writes.
//!
//! The library itself is empty: Cargo needs a target to hang the examples on.
#![no_std]

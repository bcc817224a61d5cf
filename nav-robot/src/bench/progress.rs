//! The terminal progress bar (`indicatif`): one tick per scene generated
//! and per (navigator, episode) run. It stays hidden for the first second, so short runs print
//! nothing but their table, and it is off entirely under `--json` or when
//! stdout is not a terminal (pipes, CI logs, tests). It draws on stderr.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How long a run goes before its bar appears.
pub const SHOW_AFTER: Duration = Duration::from_secs(1);

/// A progress bar that may be off; shared between rayon threads.
#[derive(Debug)]
pub struct Progress {
    bar: Option<ProgressBar>,
    shown: AtomicBool,
}

impl Progress {
    /// No bar at all.
    pub fn off() -> Progress {
        Progress { bar: None, shown: AtomicBool::new(false) }
    }

    /// A bar over `total` ticks if `enabled`, drawn from [`SHOW_AFTER`] on.
    pub fn new(total: u64, enabled: bool) -> Progress {
        if !enabled {
            return Progress::off();
        }
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} scenes+runs, eta {eta}",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        Progress { bar: Some(bar), shown: AtomicBool::new(false) }
    }

    /// One scene or run done.
    pub fn tick(&self) {
        if let Some(bar) = &self.bar {
            bar.inc(1);
            if bar.elapsed() >= SHOW_AFTER && !self.shown.swap(true, Ordering::Relaxed) {
                bar.set_draw_target(ProgressDrawTarget::stderr());
            }
        }
    }

    /// Clears the bar from the terminal.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

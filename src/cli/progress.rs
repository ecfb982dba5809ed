//! The progress bar of the long commands (`tune-gains`, `map`): indicatif on stderr, hidden
//! with `--quiet` or when stderr is not a terminal.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use towfish_opt::tuning::Progress;

/// An indicatif bar fed by a search's (or a map's) progress.
pub struct Bar(pub ProgressBar);

impl Bar {
    /// A bar of `len` steps labelled `command`.
    pub fn new(command: &str, len: u64, quiet: bool) -> Self {
        let bar = ProgressBar::with_draw_target(
            Some(len),
            if quiet || !std::io::stderr().is_terminal() {
                ProgressDrawTarget::hidden()
            } else {
                ProgressDrawTarget::stderr()
            },
        );
        bar.set_style(
            ProgressStyle::with_template(&format!(
                "{{spinner}} {command} [{{bar:30}}] {{pos}}/{{len}} {{msg}} ({{elapsed}})"
            ))
            .expect("template")
            .progress_chars("=> "),
        );
        Bar(bar)
    }
}

impl Progress for Bar {
    fn step(&self, phase: &'static str, step: u64, best: f64) {
        self.0.set_position(step);
        if best.is_nan() {
            // The sea objective's check and the map report no cost, only their runs.
            self.0.set_message(format!("{phase}: runs"));
        } else {
            self.0
                .set_message(format!("{phase}: best worst-case cost {best:.3}"));
        }
    }
}

//! The live status line of a headless run on a terminal (a spinner with the phase and counts),
//! shared by the progress printer and the console reviewer. A question must stay on the screen
//! while it waits, and the spinner redraws its line ten times a second, so the line leaves the
//! screen while any question is open and comes back when the last one is answered.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

const TICK: Duration = Duration::from_millis(120);

/// The status line, or nothing when stderr is not a terminal (or events go out as JSON).
#[derive(Clone, Default)]
pub struct StatusLine {
    bar: Option<ProgressBar>,
    /// Questions open now.
    asking: Arc<AtomicUsize>,
}

impl StatusLine {
    /// A spinner on stderr when it is a terminal and `enabled`.
    pub fn on_stderr(enabled: bool) -> StatusLine {
        let bar = (enabled && std::io::stderr().is_terminal()).then(|| {
            let b = ProgressBar::new_spinner();
            if let Ok(style) = ProgressStyle::with_template("{spinner} {elapsed_precise} {msg}") {
                b.set_style(style);
            }
            b.enable_steady_tick(TICK);
            b
        });
        StatusLine { bar, asking: Arc::new(AtomicUsize::new(0)) }
    }

    pub fn is_shown(&self) -> bool {
        self.bar.is_some()
    }

    pub fn set_message(&self, message: String) {
        if let Some(b) = &self.bar {
            b.set_message(message);
        }
    }

    /// A line above the status line (or plainly, while a question has the screen).
    pub fn println(&self, line: &str) {
        match &self.bar {
            Some(b) if !b.is_hidden() => b.println(line),
            // Not `eprintln!`: it panics when the reader of stderr went away.
            _ => {
                let _ = writeln!(std::io::stderr().lock(), "{line}");
            }
        }
    }

    /// Takes the status line off the screen until the returned guard is dropped.
    pub fn hold(&self) -> Held {
        if let Some(b) = &self.bar {
            if self.asking.fetch_add(1, Ordering::SeqCst) == 0 {
                b.disable_steady_tick();
                b.set_draw_target(ProgressDrawTarget::hidden());
                // The last drawn line stays where it was; clear it so the question starts clean.
                let mut err = std::io::stderr().lock();
                let _ = write!(err, "\r\x1b[2K");
                let _ = err.flush();
            }
        }
        Held { line: self.clone() }
    }

    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// While alive, the status line stays off the screen.
pub struct Held {
    line: StatusLine,
}

impl Drop for Held {
    fn drop(&mut self) {
        if let Some(b) = &self.line.bar {
            if self.line.asking.fetch_sub(1, Ordering::SeqCst) == 1 {
                b.set_draw_target(ProgressDrawTarget::stderr());
                b.enable_steady_tick(TICK);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_a_terminal_there_is_no_line_and_holding_it_is_harmless() {
        let line = StatusLine::on_stderr(false);
        assert!(!line.is_shown());
        let held = line.hold();
        line.println("still printed");
        drop(held);
        assert_eq!(line.asking.load(Ordering::SeqCst), 0);
    }
}

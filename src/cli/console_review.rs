//! Reviewing proposals on a plain terminal (headless runs with `--review each|best` started
//! from a terminal): the proposal's diff and reason on stderr, the decision read from stdin,
//! edits in $EDITOR; an iteration's winner (`best` mode) may also be edited and adopted without
//! scoring (`s`), after the prompt says what that does and a second `s`. The same review can be
//! answered from another terminal meanwhile (`learnact show --follow DIR --review`); then this
//! prompt says so and stops asking.

use std::io::{BufRead, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use tokio::sync::{mpsc, oneshot, Mutex};

use super::status_line::StatusLine;
use crate::learn::review::{unscored_sentence, Reviewer, UNSCORED_ONLY_FOR_A_WINNER};
use crate::run::events::{ReviewDecision, ReviewRequest};

/// Lines from stdin, read one at a time and only when a question wants one, so that nothing
/// reads the terminal while an editor has it. `None` is the end of input.
struct StdinLines {
    wanted: std::sync::mpsc::Sender<()>,
    lines: Mutex<mpsc::UnboundedReceiver<Option<String>>>,
    /// A line was asked for and has not arrived yet (its question may have been answered
    /// elsewhere meanwhile; the line then goes to the next question).
    outstanding: AtomicBool,
}

impl StdinLines {
    fn start() -> StdinLines {
        let (wanted, want_rx) = std::sync::mpsc::channel::<()>();
        let (line_tx, lines) = mpsc::unbounded_channel();
        std::thread::spawn(move || {
            while want_rx.recv().is_ok() {
                let mut line = String::new();
                let n = std::io::stdin().lock().read_line(&mut line).unwrap_or(0);
                let eof = n == 0;
                if line_tx.send((!eof).then_some(line)).is_err() || eof {
                    return;
                }
            }
        });
        StdinLines { wanted, lines: Mutex::new(lines), outstanding: AtomicBool::new(false) }
    }
}

pub struct ConsoleReviewer {
    stdin: Arc<StdinLines>,
    status: StatusLine,
}

impl ConsoleReviewer {
    /// Asks at this terminal; `status` is the run's status line, kept off the screen while a
    /// question waits.
    pub fn new(status: StatusLine) -> ConsoleReviewer {
        ConsoleReviewer { stdin: Arc::new(StdinLines::start()), status }
    }
}

fn diff(old: &str, new: &str) -> String {
    let d = similar::TextDiff::from_lines(old, new);
    d.unified_diff().context_radius(3).header("current", "proposed").to_string()
}

fn say(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = write!(err, "{text}");
    let _ = err.flush();
}

/// The question as the person reads it: the proposal by its name (the review's 64-bit id is
/// for decision files, not for people).
fn describe(request: &ReviewRequest) -> String {
    let name = crate::run::names::proposal_name(request.iteration, request.candidate);
    let mut out = format!("\n── review of {name}, {} proposal ──\n", request.kind);
    if let Some(failed) = &request.failed_check {
        out += &format!("{}\nthe learner's last reply:\n{}\nedit it into shape, or reject it to discard it\n", failed.sentence(), failed.reply);
    }
    if let Some(r) = &request.reason {
        out += &format!("reason: {r}\n");
    }
    if let Some(e) = &request.edit_error {
        out += &format!("your edit was refused: {e}\n");
    }
    out += &diff(&request.current.module_source(), &request.proposed.module_source());
    out.push('\n');
    for a in &request.proposed.actions {
        if !a.notes.is_empty() {
            out += &format!("notes on {}: {}\n", a.name, a.notes.join(" / "));
        }
    }
    out
}

/// Asks until a decision is typed, the review is decided elsewhere (`reply` closed), or stdin
/// ends (then the review is left to other terminals).
async fn ask_console(stdin: Arc<StdinLines>, status: StatusLine, request: ReviewRequest, mut reply: oneshot::Sender<ReviewDecision>) {
    // Until this question is answered the spinner would draw over it.
    let _held = status.hold();
    say(&describe(&request));
    // An edit of a winner to adopt without scoring, said first and waiting for a second `s`.
    let mut unscored: Option<String> = None;
    let name = crate::run::names::proposal_name(request.iteration, request.candidate);
    loop {
        say(match (&unscored, request.mu) {
            (Some(_), _) => "type s again to adopt it so, anything else goes back: ",
            (None, Some(_)) => "[a]ccept, [r]eject, [e]dit, [s] edit and adopt without scoring (ends learning)? ",
            (None, None) => "[a]ccept, [r]eject, [e]dit? ",
        });
        let mut lines = tokio::select! {
            guard = stdin.lines.lock() => guard,
            _ = reply.closed() => { say("\n(decided elsewhere)\n"); return; }
        };
        if !stdin.outstanding.swap(true, Ordering::SeqCst) && stdin.wanted.send(()).is_err() {
            stdin.outstanding.store(false, Ordering::SeqCst);
        }
        let line = tokio::select! {
            line = lines.recv() => line.flatten(),
            _ = reply.closed() => { say("\n(decided elsewhere)\n"); return; }
        };
        stdin.outstanding.store(false, Ordering::SeqCst);
        drop(lines);
        let Some(line) = line else {
            say("\nstdin is closed: the review waits for a decision from `learnact show --follow DIR --review`\n");
            return;
        };
        if let Some(text) = unscored.take() {
            if matches!(line.trim(), "s" | "S") {
                let _ = reply.send(ReviewDecision::Edit { text, unscored: true });
                return;
            }
            say("not adopted; the proposal is still waiting\n");
            continue;
        }
        let decision = match line.trim() {
            "a" | "accept" => ReviewDecision::Accept,
            "r" | "reject" => ReviewDecision::Reject,
            "s" | "S" if request.mu.is_none() => {
                say(&format!("{UNSCORED_ONLY_FOR_A_WINNER}\n"));
                continue;
            }
            answer @ ("e" | "edit" | "s" | "S") => {
                let seed = crate::run::edit_seed::edit_seed(&request);
                match tokio::task::spawn_blocking(move || crate::tui::editor::edit_text(&seed.text, seed.suffix())).await {
                    Ok(Ok(text)) if matches!(answer, "s" | "S") => {
                        say(&format!("{}\n", unscored_sentence(&name)));
                        unscored = Some(text);
                        continue;
                    }
                    Ok(Ok(text)) => ReviewDecision::edit(text),
                    Ok(Err(e)) => {
                        say(&format!("{e}\n"));
                        continue;
                    }
                    Err(e) => {
                        say(&format!("the editor failed: {e}\n"));
                        continue;
                    }
                }
            }
            _ => continue,
        };
        let _ = reply.send(decision);
        return;
    }
}

impl Reviewer for ConsoleReviewer {
    fn name(&self) -> &str {
        "console"
    }
    fn ask(&self, _review: u64, request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision> {
        let (tx, rx) = oneshot::channel();
        tokio::spawn(ask_console(self.stdin.clone(), self.status.clone(), request.clone(), tx));
        rx
    }
}

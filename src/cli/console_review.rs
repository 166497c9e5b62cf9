//! Reviewing proposals on a plain terminal (headless runs with `--review each|best`): the
//! proposal's diff and reason on stderr, the decision read from stdin, edits in $EDITOR.

use std::io::{BufRead, Write};

use tokio::sync::oneshot;

use crate::learn::review::Reviewer;
use crate::run::events::{ProposalKind, ReviewDecision, ReviewRequest};

pub struct ConsoleReviewer;

fn diff(old: &str, new: &str) -> String {
    let d = similar::TextDiff::from_lines(old, new);
    d.unified_diff().context_radius(3).header("current", "proposed").to_string()
}

fn ask_console(request: &ReviewRequest) -> ReviewDecision {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "\n── review: {} proposal, iteration {}, candidate {} ──", request.kind, request.iteration, request.candidate);
    if let Some(r) = &request.reason {
        let _ = writeln!(err, "reason: {r}");
    }
    if let Some(e) = &request.edit_error {
        let _ = writeln!(err, "your edit was refused: {e}");
    }
    let _ = writeln!(err, "{}", diff(&request.current.module_source(), &request.proposed.module_source()));
    for a in &request.proposed.actions {
        if !a.notes.is_empty() {
            let _ = writeln!(err, "notes on {}: {}", a.name, a.notes.join(" / "));
        }
    }
    loop {
        let _ = write!(err, "[a]ccept, [r]eject, [e]dit? ");
        let _ = err.flush();
        let mut line = String::new();
        if std::io::stdin().lock().read_line(&mut line).unwrap_or(0) == 0 {
            return ReviewDecision::Reject;
        }
        match line.trim() {
            "a" | "accept" => return ReviewDecision::Accept,
            "r" | "reject" => return ReviewDecision::Reject,
            "e" | "edit" => {
                let initial = if request.kind == ProposalKind::Plan {
                    request.proposed.actions.iter().flat_map(|a| a.notes.last()).next().cloned().unwrap_or_default()
                } else {
                    request.proposed.module_source()
                };
                let suffix = if request.kind == ProposalKind::Plan { ".txt" } else { ".py" };
                match crate::tui::editor::edit_text(&initial, suffix) {
                    Ok(text) => return ReviewDecision::Edit { text },
                    Err(e) => {
                        let _ = writeln!(err, "{e}");
                    }
                }
            }
            _ => {}
        }
    }
}

impl Reviewer for ConsoleReviewer {
    fn name(&self) -> &str {
        "console"
    }
    fn ask(&self, _review: u64, request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision> {
        let (tx, rx) = oneshot::channel();
        let request = request.clone();
        std::thread::spawn(move || {
            let _ = tx.send(ask_console(&request));
        });
        rx
    }
}

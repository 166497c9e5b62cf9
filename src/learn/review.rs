//! The human review gate: before a proposal enters the candidate pool or the action space the
//! engine asks a [`Reviewer`]. Reviewers answer through a oneshot channel, so the interactive
//! one (the TUI) can take its time while the engine waits without blocking a thread. Besides
//! the reviewer in the process, a decision may come through the run directory
//! (`run::review_files`), from a rule, or from a timeout (`gate`).

use parking_lot::Mutex;
use std::collections::VecDeque;

use serde::{Deserialize, Serialize};
use tokio::sync::{mpsc, oneshot};

use crate::run::events::{ReviewDecision, ReviewRequest};

/// When the engine asks. There is no `Default`: where a run is started decides it, and each
/// place names its choice ([`ReviewMode::COMMAND_LINE`], [`ReviewMode::UNATTENDED`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ReviewMode {
    /// Accept everything without asking.
    Auto,
    /// Ask about every proposal.
    Each,
    /// Ask only about the winner of an iteration, before it is adopted.
    Best,
}

impl ReviewMode {
    /// `train` without `--review`: a person at the terminal sees every proposal.
    pub const COMMAND_LINE: ReviewMode = ReviewMode::Each;
    /// A run built in code (the library API, tests) unless told otherwise: nobody is there
    /// to ask.
    pub const UNATTENDED: ReviewMode = ReviewMode::Auto;
}

impl std::fmt::Display for ReviewMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ReviewMode::Auto => "auto",
            ReviewMode::Each => "each",
            ReviewMode::Best => "best",
        })
    }
}

/// Why an edit asked to go unscored cannot: only the winner of an iteration (review mode
/// `best`) was scored before the question, so only its edit may skip the scoring. Every
/// reviewer says it (the TUI, the console, the engine to a decision file).
pub const UNSCORED_ONLY_FOR_A_WINNER: &str =
    "only your checked edit of an iteration's winner (review mode best) can be adopted without scoring; this proposal is scored when it enters the pool";

/// What adopting an edit of `name` (a proposal's name) without scoring does, said before a
/// person does it.
pub fn unscored_sentence(name: &str) -> String {
    format!(
        "Adopting your edit of {name} without scoring it makes it the action space at once, with no μ, and ends learning here: with no training episodes of it there is no error case to learn from, so the test stage follows."
    )
}

/// Someone who decides about proposals.
pub trait Reviewer: Send + Sync {
    /// A short name recorded with each decision (`tui`, `auto`, `scripted`).
    fn name(&self) -> &str;
    /// Asks about one proposal; the answer arrives on the returned channel. A dropped sender
    /// means the reviewer went away (the run stops and can be resumed).
    fn ask(&self, review: u64, request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision>;
    /// Whether someone in this process can answer at all. When not, reviews wait for a
    /// decision filed in the run directory (`learnact show --follow DIR --review`).
    fn attached(&self) -> bool {
        true
    }
}

/// No reviewer in this process (a headless run without a terminal): every review waits in the
/// run directory for a person attached from elsewhere.
pub struct DetachedReviewer;

impl Reviewer for DetachedReviewer {
    fn name(&self) -> &str {
        "nobody"
    }
    fn ask(&self, _review: u64, _request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision> {
        // Never called while `attached` is false; a dropped sender reads as "went away".
        oneshot::channel().1
    }
    fn attached(&self) -> bool {
        false
    }
}

/// Accepts everything.
pub struct AutoReviewer;

impl Reviewer for AutoReviewer {
    fn name(&self) -> &str {
        "auto"
    }
    fn ask(&self, _review: u64, _request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision> {
        let (tx, rx) = oneshot::channel();
        let _ = tx.send(ReviewDecision::Accept);
        rx
    }
}

/// Answers from a fixed list of decisions, then accepts (for tests). Records what it was asked.
#[derive(Default)]
pub struct ScriptedReviewer {
    decisions: Mutex<VecDeque<ReviewDecision>>,
    pub asked: Mutex<Vec<ReviewRequest>>,
}

impl ScriptedReviewer {
    pub fn new(decisions: impl IntoIterator<Item = ReviewDecision>) -> ScriptedReviewer {
        ScriptedReviewer { decisions: Mutex::new(decisions.into_iter().collect()), asked: Mutex::new(Vec::new()) }
    }
}

impl Reviewer for ScriptedReviewer {
    fn name(&self) -> &str {
        "scripted"
    }
    fn ask(&self, _review: u64, request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision> {
        self.asked.lock().push(request.clone());
        let decision = self.decisions.lock().pop_front().unwrap_or(ReviewDecision::Accept);
        let (tx, rx) = oneshot::channel();
        let _ = tx.send(decision);
        rx
    }
}

/// A proposal waiting for a person, as the TUI receives it.
pub struct ReviewTicket {
    pub review: u64,
    pub request: ReviewRequest,
    pub reply: oneshot::Sender<ReviewDecision>,
}

/// Sends each question to an interactive front end as a [`ReviewTicket`].
pub struct ChannelReviewer {
    tickets: mpsc::UnboundedSender<ReviewTicket>,
}

impl ChannelReviewer {
    pub fn new() -> (ChannelReviewer, mpsc::UnboundedReceiver<ReviewTicket>) {
        let (tx, rx) = mpsc::unbounded_channel();
        (ChannelReviewer { tickets: tx }, rx)
    }
}

impl Reviewer for ChannelReviewer {
    fn name(&self) -> &str {
        "tui"
    }
    fn ask(&self, review: u64, request: &ReviewRequest) -> oneshot::Receiver<ReviewDecision> {
        let (tx, rx) = oneshot::channel();
        // If the front end is gone the ticket (and its sender) is dropped, which the engine sees.
        let _ = self.tickets.send(ReviewTicket { review, request: request.clone(), reply: tx });
        rx
    }
}

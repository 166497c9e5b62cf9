//! What flows through the UI: every `Action` that can change the state, and every `Effect`
//! `App::handle` asks the runtime to perform. Keeping effects as data (not channel sends or
//! calls inside `handle`) is what lets tests drive the app without a terminal, an engine or
//! an editor, and assert on what would have been done.

use crossterm::event::{KeyEvent, MouseEvent};

use crate::learn::review::ReviewTicket;
use crate::run::events::{EventRecord, ReviewDecision, ReviewRequest};
use crate::tui::RunChoice;

/// Checks an edited proposal: Ok, or a one-sentence reason.
pub type Validator = Box<dyn Fn(&ReviewRequest, &str) -> Result<(), String> + Send>;

/// Everything that can change the state.
pub enum Action {
    Key(KeyEvent),
    Mouse(MouseEvent),
    Engine(EventRecord),
    Review(ReviewTicket),
    /// The external editor returned for a review: the new text, or why it failed.
    EditorDone {
        review: u64,
        result: Result<String, String>,
    },
    /// The launcher failed on the home screen.
    LaunchFailed(String),
    /// A run was launched: switch to the live view with its validator.
    Launched(Validator),
    /// The home screen started a run in a process of its own: follow its directory and decide
    /// its reviews there, as the person running it.
    Followed(Validator),
    /// Wall-clock time for the elapsed counter, milliseconds since the Unix epoch.
    Tick(u64),
    Resize,
    /// The engine's event channel closed (the run task ended).
    EngineClosed,
    /// Whether a followed run's engine holds its lock (checked about once a second).
    EngineLiveness(bool),
    /// A message for the footer (e.g. the follow tailer's problems).
    Status(String),
    /// A decision sent through the run directory was filed (`Ok(None)`), lost to one filed
    /// first (`Ok(Some(who))`), or could not be written.
    DecisionFiled {
        review: u64,
        outcome: Result<Option<String>, String>,
    },
}

/// What the runtime must do after an action.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    Quit,
    /// Stop the followed run's engine (the person chose to when quitting).
    StopRun,
    OpenEditor {
        review: u64,
        seed: String,
    },
    Launch(RunChoice),
    /// Answer the engine's ticket for a review (perform it with [`App::send_reply`](crate::tui::app::App::send_reply)).
    Reply {
        review: u64,
        decision: ReviewDecision,
    },
    /// File a decision in the followed run's directory (review from another terminal).
    FileDecision {
        review: u64,
        decision: ReviewDecision,
    },
}

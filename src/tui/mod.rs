//! The interactive terminal UI: watch a LearnAct run live, review every proposal, browse
//! finished runs. Built on ratatui + crossterm on tokio with one-way state flow:
//!
//! ```text
//! terminal keys ─┐
//! engine events ─┼─▶ Action ─▶ App::handle ─▶ state changed? ─▶ draw (≤ 30 fps, synchronized)
//! review tickets ┤                 │
//! timers, tailer ┘                 └─▶ Effect (quit, open $EDITOR, launch a run) ─▶ runtime
//! ```
//!
//! # Entry points (called from inside a tokio multi-thread runtime)
//! - [`run_home`]: `learnact` with no arguments: a form to choose env, method, models and
//!   settings; Enter calls [`Launcher::launch`] and switches to the live view.
//! - [`run_live`]: `learnact train …`: the live view on a run that is starting.
//! - [`show_run`]: `learnact show DIR [--follow] [--review]`: a finished run from `DIR/events.jsonl`, or
//!   (follow) a run another process is writing, read-only.
//! - [`show_comparison`]: `learnact compare RUN…`: the Compare screen on runs read beforehand.
//!
//! When the user quits these return; the receivers in [`LiveRun`] are dropped (the engine
//! notices) and unanswered review tickets are dropped with them.
//!
//! # Modules
//! `app` (shared state, routing) and `action` (what flows in and out of it); `screens/`, one
//! component per screen and overlay (episodes, library, candidates, model log, results,
//! history, home, compare, review, help): each owns its view state, keys, footer commands and
//! drawing; `ui` (the frame layout) and `widgets/` (header and footer, shared by the run
//! screens); `text` (display-width clipping and wrapping); `run_state` (events folded into
//! data), `runtime` (event loop), `terminal` (take over / restore), `keymap`, `theme`,
//! `color`, `config`, `highlight` (syntect), `diff` (similar), `library_text`, `editor`,
//! `loader`, `text_input`, `search` (the `/` search the screens share); `sample` builds a realistic run for tests and benchmarks.

pub mod action;
pub mod app;
pub mod color;
pub mod config;
pub mod diff;
pub mod editor;
pub mod highlight;
pub mod keymap;
pub mod library_text;
pub mod loader;
pub mod run_state;
pub mod runtime;
#[doc(hidden)]
pub mod sample;
pub mod screens;
pub mod search;
pub mod terminal;
pub mod text;
pub mod text_input;
pub mod theme;
pub mod ui;
pub mod widgets;

#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

pub use color::ColorChoice;

use crate::learn::review::ReviewTicket;
use crate::run::events::EventRecord;

/// A run the engine is executing, as the UI receives it.
pub struct LiveRun {
    /// Every event of the run as it happens, durable and live-only (ModelToken) alike. For a
    /// resumed run the first events replay the log.
    pub events: tokio::sync::mpsc::UnboundedReceiver<EventRecord>,
    /// Proposals waiting for a person's decision (only when the run's review mode asks for
    /// them). Answer via `ticket.reply`.
    pub reviews: tokio::sync::mpsc::UnboundedReceiver<ReviewTicket>,
    /// Validates an edited proposal text before the decision is sent: Ok(()) or Err(one-sentence
    /// reason).
    pub validate_edit: app::Validator,
}

/// The settings of a run started from the home screen.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunChoice {
    pub env: String,
    pub method: String,
    pub agent_model: String,
    pub learner_model: String,
    pub samples: u32,
    pub iterations: u32,
    /// `auto`, `each` or `best`.
    pub review: String,
    pub seed: u64,
    /// How long the offline `scripted` model takes per reply, in milliseconds, so that a
    /// person can follow the run (real models take the time they take).
    pub pace_ms: u64,
}

/// What the home screen offers.
#[derive(Debug, Clone)]
pub struct HomeOptions {
    /// (name, one-line summary)
    pub envs: Vec<(String, String)>,
    pub methods: Vec<String>,
    /// Suggestions for the model fields (which also accept any typed name).
    pub models: Vec<String>,
    pub default: RunChoice,
    /// Shown on screen when set, e.g. "No API key found: using the offline scripted model."
    pub offline_notice: Option<String>,
}

/// A run the home screen started, and how the UI takes part in it.
pub enum Launched {
    /// The engine is a task of this process (tests): quitting the UI ends the run.
    InProcess(LiveRun),
    /// The engine runs in a process of its own and writes `dir`; the UI follows the directory
    /// and decides its reviews there under `reviewer`, as `learnact attach` does, so the run
    /// outlives the terminal.
    Detached { dir: PathBuf, reviewer: String, validate: app::Validator },
}

/// Starts a run for the home screen.
pub trait Launcher: Send {
    fn launch(&mut self, choice: &RunChoice) -> anyhow::Result<Launched>;
}

/// Terminal options from the command line.
#[derive(Debug, Clone, Default)]
pub struct UiOptions {
    pub color: ColorChoice,
    /// Mouse capture (off by default: it breaks copy and paste over SSH).
    pub mouse: bool,
    /// Overrides `$XDG_CONFIG_HOME/learnact` / `~/.config/learnact`.
    pub config_dir: Option<PathBuf>,
}

fn new_app(ui: &UiOptions, validate: app::Validator) -> app::App {
    let loaded = config::load(ui);
    let mut app = app::App::new(loaded.keymap, loaded.theme, loaded.highlighter, validate);
    app.warnings = loaded.warnings;
    app
}

fn no_edits() -> app::Validator {
    Box::new(|_, _| Err("no run is attached to check the edit".to_string()))
}

/// `learnact` with no arguments: the home screen, then the live view of the launched run.
pub async fn run_home(home: HomeOptions, launcher: Box<dyn Launcher>, ui: UiOptions) -> anyhow::Result<()> {
    let app = new_app(&ui, no_edits()).with_home(home);
    let sources = runtime::Sources { launcher: Some(launcher), ..Default::default() };
    runtime::run(app, sources, ui.mouse).await
}

/// `learnact train …`: the live view of a run.
pub async fn run_live(run: LiveRun, ui: UiOptions) -> anyhow::Result<()> {
    let mut app = new_app(&ui, run.validate_edit);
    app.live = true;
    let sources = runtime::Sources { events: Some(run.events), reviews: Some(run.reviews), ..Default::default() };
    runtime::run(app, sources, ui.mouse).await
}

/// How a viewer of a run directory takes part.
#[derive(Debug, Clone, Default)]
pub struct Viewer {
    /// Keep reading what the run's engine appends.
    pub follow: bool,
    /// Decide the waiting reviews through the run directory, under this name (else watch).
    pub review_as: Option<String>,
    /// The person running it (`train`, `attach`): quitting asks whether to stop the run or
    /// leave it running.
    pub stoppable: bool,
}

/// `learnact show DIR [--follow] [--review]`, `attach DIR` and the live view of `train`: open
/// a run from its event log; with `follow`, keep reading what another process appends. Its
/// waiting reviews are shown; with `review_as` this viewer decides them through the run
/// directory, else it only watches.
pub async fn show_run(run_dir: &Path, viewer: Viewer, validate: app::Validator, ui: UiOptions) -> anyhow::Result<()> {
    let Viewer { follow, review_as, stoppable } = viewer;
    let path = run_dir.join("events.jsonl");
    let mut reader = loader::LogReader::open(&path)?;
    // Load before taking over the terminal so a bad log is a plain one-line error.
    let records = reader.poll(!follow)?;
    let mut app = new_app(&ui, if review_as.is_some() { validate } else { no_edits() });
    app.read_only = review_as.is_none();
    app.review.access = if review_as.is_some() { app::ReviewAccess::Decide } else { app::ReviewAccess::Watch };
    app.stoppable = stoppable && follow;
    app.run_dir = Some(run_dir.to_path_buf());
    for r in records {
        app.handle(app::Action::Engine(r));
    }
    let inbox = review_as.map(|name| (run_dir.to_path_buf(), name));
    let followed = follow.then(|| run_dir.to_path_buf());
    let sources = runtime::Sources { tail: follow.then_some(reader), inbox, followed, ..Default::default() };
    runtime::run(app, sources, ui.mouse).await
}

/// `learnact compare RUN…` in a terminal: the Compare screen (read-only; the runs were read
/// before the terminal was taken over, so a bad run directory is a plain one-line error).
pub async fn show_comparison(comparison: crate::run::compare::Comparison, ui: UiOptions) -> anyhow::Result<()> {
    let app = new_app(&ui, no_edits()).with_compare(screens::compare::CompareScreen::new(comparison));
    runtime::run(app, runtime::Sources::default(), ui.mouse).await
}

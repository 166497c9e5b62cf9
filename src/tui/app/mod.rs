//! The application state and its one update function. Everything that happens (a key press,
//! an engine event, a review ticket, a timer, an editor that returned) arrives as an `Action`;
//! `App::handle` routes it to the component it concerns (a screen in `screens/`, the review or
//! the help overlay) and returns the side effects the runtime must perform (quit, open the
//! editor, launch a run, answer or file a review decision). `App` itself holds only what the
//! components share: the run, the keymap, the theme, the focused pane and the footer message.
//! Nothing here touches the terminal or a channel, so tests drive the whole UI by calling
//! `handle` and drawing into a `TestBackend`.

use std::cell::Cell;
use std::sync::Arc;

use crossterm::event::KeyEventKind;
use ratatui::layout::Rect;

mod input;

pub use super::action::{Action, Effect, Validator};
use super::highlight::Highlighter;
use super::keymap::Keymap;
use super::run_state::{RunState, RunStatus};
use super::screens::compare::CompareScreen;
use super::screens::help::HelpOverlay;
use super::screens::home::HomeScreen;
use super::screens::review::ReviewOverlay;
pub use super::screens::review::{PendingReview, ReviewAccess};
use super::screens::{Component, Cx, Screens};
pub use super::screens::{Pane, Screen, RUN_SCREENS};
use super::theme::Theme;
use super::HomeOptions;
use crate::run::events::ReviewDecision;

pub struct App {
    pub run: RunState,
    pub screen: Screen,
    pub pane: Pane,
    pub screens: Screens,
    pub review: ReviewOverlay,
    pub help: HelpOverlay,
    pub keymap: Keymap,
    pub theme: Theme,
    pub highlighter: Arc<Highlighter>,
    /// Wall clock for the elapsed time (set by ticks; fixed in tests).
    pub now_ms: u64,
    /// A live engine is attached (its events and tickets may still come).
    pub live: bool,
    /// The run is watched read-only (`show --follow`).
    pub read_only: bool,
    /// For a run followed through its directory: whether its engine holds the run's lock
    /// (`run::liveness`), as last checked. `None` when nobody checks (this process's own
    /// engine, or a log opened without `--follow`).
    pub engine_alive: Option<bool>,
    /// This viewer is the person running the followed run (`train`, `attach`): quitting while
    /// its engine runs asks whether to stop it or leave it running.
    pub stoppable: bool,
    /// That question is on screen.
    pub quit_prompt: bool,
    /// The run's directory when it is known (a followed run), for the commands the
    /// messages suggest.
    pub run_dir: Option<std::path::PathBuf>,
    /// Startup problems (bad config files) for the banner.
    pub warnings: Vec<String>,
    pub status: Option<String>,
    pub mouse: bool,
    /// Pane areas from the last draw, for mouse hit-testing: (left, right).
    pub last_panes: Cell<(Rect, Rect)>,
    /// The frame was too small for the layout at the last draw (only quit and help act then).
    pub too_small: Cell<bool>,
    /// The latest time the header clock has shown: it never goes back, so when the engine
    /// dies it stays where it was instead of falling back to the last event.
    clock_ms: u64,
    dirty: bool,
}

impl App {
    pub fn new(keymap: Keymap, theme: Theme, highlighter: Arc<Highlighter>, validate: Validator) -> App {
        App {
            run: RunState::default(),
            screen: Screen::Episodes,
            pane: Pane::Left,
            screens: Screens::default(),
            review: ReviewOverlay::new(validate),
            help: HelpOverlay::default(),
            keymap,
            theme,
            highlighter,
            now_ms: 0,
            live: false,
            read_only: false,
            engine_alive: None,
            stoppable: false,
            quit_prompt: false,
            run_dir: None,
            warnings: Vec::new(),
            status: None,
            mouse: false,
            last_panes: Cell::new(Default::default()),
            too_small: Cell::new(false),
            clock_ms: 0,
            dirty: true,
        }
    }

    /// Start on the home screen.
    pub fn with_home(mut self, options: HomeOptions) -> App {
        self.screens.home = Some(HomeScreen::new(options));
        self.screen = Screen::Home;
        self
    }

    /// Start on the Compare screen.
    pub fn with_compare(mut self, compare: CompareScreen) -> App {
        self.screens.compare = Some(compare);
        self.screen = Screen::Compare;
        self.read_only = true;
        self.prepare();
        self
    }

    /// A followed run's engine is known to be gone while its log says it has not ended.
    pub fn engine_gone(&self) -> bool {
        self.engine_alive == Some(false) && matches!(self.run.status, RunStatus::Running | RunStatus::Waiting)
    }

    /// The run's directory as a command's argument (a placeholder when it is not known).
    pub fn dir_arg(&self) -> String {
        super::screens::dir_arg(self.run_dir.as_deref())
    }

    /// Whether something changed since the last draw; clears the flag.
    pub fn take_dirty(&mut self) -> bool {
        std::mem::replace(&mut self.dirty, false)
    }

    /// The review shown in the overlay (front of the queue) when it is visible.
    pub fn active_review(&self) -> Option<&PendingReview> {
        self.review.active()
    }

    /// The component drawn in the body.
    pub fn active_screen(&self) -> Option<&dyn Component> {
        self.screens.get(self.screen)
    }

    /// The active screen, the review overlay and the shared state they may change, borrowed
    /// apart so a component can change its own state and the shared one in one call.
    fn parts<'a>(&'a mut self, effects: &'a mut Vec<Effect>) -> (Option<&'a mut dyn Component>, &'a mut ReviewOverlay, Cx<'a>) {
        let engine_gone = self.engine_alive == Some(false) && matches!(self.run.status, RunStatus::Running | RunStatus::Waiting);
        let App { run, keymap, highlighter, pane, status, now_ms, screen, screens, review, run_dir, .. } = self;
        let active = screens.get_mut(*screen);
        (active, review, Cx { run, keymap, highlighter, pane, status, effects, now_ms: *now_ms, engine_gone, run_dir: run_dir.as_deref() })
    }

    /// Apply one action; returns what the runtime must do.
    pub fn handle(&mut self, action: Action) -> Vec<Effect> {
        let mut effects = Vec::new();
        // What the clock showed before this action, though `now_ms` was set directly.
        self.clock_ms = self.clock_ms.max(self.clock_end());
        let changed = match action {
            Action::Key(key) if key.kind == KeyEventKind::Release => false,
            Action::Key(key) => {
                self.on_key(key, &mut effects);
                true
            }
            Action::Mouse(m) => self.on_mouse(m, &mut effects),
            Action::Engine(record) => {
                self.run.apply(&record);
                if self.live || self.engine_alive == Some(true) {
                    self.screens.episodes.follow_live(&self.run);
                }
                let (_, review, mut cx) = self.parts(&mut effects);
                review.track(&record, &mut cx);
                true
            }
            Action::DecisionFiled { review, outcome } => {
                let (_, overlay, mut cx) = self.parts(&mut effects);
                overlay.decision_filed(review, outcome, &mut cx);
                true
            }
            Action::Review(ticket) => {
                let (_, review, mut cx) = self.parts(&mut effects);
                review.push_ticket(ticket, &mut cx);
                true
            }
            Action::EditorDone { review, result } => {
                let (_, overlay, mut cx) = self.parts(&mut effects);
                overlay.editor_done(review, result, &mut cx);
                true
            }
            Action::LaunchFailed(msg) => {
                if let Some(h) = &mut self.screens.home {
                    h.error = Some(msg);
                }
                true
            }
            Action::Launched(validate) => {
                self.review.validate = validate;
                self.live = true;
                self.run = RunState::default();
                self.clock_ms = 0;
                self.screen = Screen::Episodes;
                true
            }
            Action::Followed(validate) => {
                self.review.validate = validate;
                self.review.access = ReviewAccess::Decide;
                self.read_only = false;
                self.stoppable = true;
                self.run = RunState::default();
                self.clock_ms = 0;
                self.screen = Screen::Episodes;
                true
            }
            Action::Tick(now) => {
                let before = self.elapsed_secs();
                self.now_ms = now;
                before != self.elapsed_secs()
            }
            Action::Resize => true,
            Action::EngineLiveness(alive) => {
                let was_gone = self.engine_gone();
                self.engine_alive = Some(alive);
                if self.engine_gone() && !was_gone {
                    self.status = Some(format!("engine gone (killed or stopped): `learnact resume {}` continues the run", self.dir_arg()));
                }
                was_gone != self.engine_gone()
            }
            Action::EngineClosed => {
                self.live = false;
                self.review.engine_closed();
                true
            }
            Action::Status(msg) => {
                self.status = Some(msg);
                true
            }
        };
        self.clock_ms = self.clock_ms.max(self.clock_end());
        self.prepare();
        self.dirty |= changed;
        effects
    }

    /// Perform `Effect::Reply`: answer the engine's ticket.
    pub fn send_reply(&mut self, review: u64, decision: ReviewDecision) {
        self.review.send(review, decision, &mut self.run);
        self.dirty = true;
    }

    /// Compute what the next frame needs that is slow (diffs, highlighting), so drawing does
    /// not; `handle` calls it after every action.
    pub fn prepare(&mut self) {
        let mut none = Vec::new();
        let (active, review, cx) = self.parts(&mut none);
        if let Some(screen) = active {
            screen.prepare(cx.run, cx.highlighter);
        }
        review.prepare(cx.highlighter);
    }

    /// Whole seconds since the run started (for the header clock). It runs with the wall
    /// clock while an engine works on the run, else stands at the last event; and it never
    /// goes back: an engine that dies leaves it at the last time shown.
    pub fn elapsed_secs(&self) -> u64 {
        let Some(start) = self.run.started_ms else { return 0 };
        self.clock_ms.max(self.clock_end()).saturating_sub(start) / 1000
    }

    /// Where the clock would stand now, not counting what it showed before.
    fn clock_end(&self) -> u64 {
        match self.run.status {
            RunStatus::Running if self.live || self.engine_alive == Some(true) => self.now_ms.max(self.run.last_event_ms),
            _ => self.run.last_event_ms,
        }
    }
}

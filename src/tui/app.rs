//! The application state and its one update function. Everything that happens (a key press,
//! an engine event, a review ticket, a timer, an editor that returned) arrives as an `Action`;
//! `App::handle` changes the state and returns the side effects the runtime must perform
//! (quit, open the editor, launch a run). Nothing here touches the terminal, so tests drive
//! the whole UI by calling `handle` and drawing into a `TestBackend`.

use std::cell::{Cell, RefCell};
use std::collections::{HashSet, VecDeque};
use std::sync::Arc;

use crossterm::event::{KeyEvent, KeyEventKind, MouseEvent, MouseEventKind};

use super::diff::{DiffColors, DiffDocument};
use super::highlight::Highlighter;
use super::home::HomeState;
use super::keymap::{Command, Context, Key, Keymap};
use super::library_text::{apply_edit, edit_seed, library_text};
use super::run_state::{decision_text, review_summary, HistoryKind, RunState};
use super::text_input::{InputOutcome, TextInput};
use super::theme::Theme;
use super::{HomeOptions, RunChoice};
use crate::learn::review::ReviewTicket;
use crate::run::events::{Event, EventRecord, Library, ProposalKind, ReviewDecision, ReviewRequest};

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
    /// Wall-clock time for the elapsed counter, milliseconds since the Unix epoch.
    Tick(u64),
    Resize,
    /// The engine's event channel closed (the run task ended).
    EngineClosed,
    /// A message for the footer (e.g. the follow tailer's problems).
    Status(String),
    /// A decision sent through the run directory was filed (`Ok(None)`), lost to one filed
    /// first (`Ok(Some(who))`), or could not be written.
    DecisionFiled {
        review: u64,
        outcome: Result<Option<String>, String>,
    },
}

/// Who answers the reviews this UI shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ReviewAccess {
    /// An engine in this process asks through tickets.
    #[default]
    Live,
    /// A followed run's waiting reviews are shown; this viewer cannot decide.
    Watch,
    /// A followed run's waiting reviews are shown and decided through the run directory.
    Decide,
}

/// What the runtime must do after an action.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    Quit,
    OpenEditor {
        review: u64,
        seed: String,
    },
    Launch(RunChoice),
    /// File a decision in the followed run's directory (review from another terminal).
    FileDecision {
        review: u64,
        decision: ReviewDecision,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Screen {
    Home,
    Episodes,
    Library,
    Candidates,
    ModelLog,
    Results,
    History,
    /// `learnact compare`: runs side by side (see `tui::compare`).
    Compare,
}

pub const RUN_SCREENS: [Screen; 6] = [Screen::Episodes, Screen::Library, Screen::Candidates, Screen::ModelLog, Screen::Results, Screen::History];

impl Screen {
    pub fn title(self) -> &'static str {
        match self {
            Screen::Home => "Home",
            Screen::Episodes => "Episodes",
            Screen::Library => "Library",
            Screen::Candidates => "Candidates",
            Screen::ModelLog => "Model log",
            Screen::Results => "Results",
            Screen::History => "History",
            Screen::Compare => "Compare",
        }
    }
}

/// A proposal waiting for the person, with the edit state of the overlay.
pub struct PendingReview {
    pub review: u64,
    pub request: ReviewRequest,
    reply: Option<tokio::sync::oneshot::Sender<ReviewDecision>>,
    /// A validated edit; accepting sends it as `Edit { text }`.
    pub edited: Option<String>,
    /// The text of an edit that failed validation (seeds the next edit) and why it failed.
    pub rejected_edit: Option<(String, String)>,
    /// Current action space versus the proposal (or the edited proposal).
    pub diff: DiffDocument,
}

impl PendingReview {
    fn new(review: u64, request: ReviewRequest, reply: Option<tokio::sync::oneshot::Sender<ReviewDecision>>) -> PendingReview {
        let diff = DiffDocument::new(&library_text(&request.current), &library_text(&request.proposed), 3);
        let rejected_edit = request.edit_error.clone().map(|e| (String::new(), e));
        PendingReview { review, request, reply, edited: None, rejected_edit, diff }
    }

    fn set_edit(&mut self, text: String) {
        let lib: Library = apply_edit(&self.request, &text);
        self.diff = DiffDocument::new(&library_text(&self.request.current), &library_text(&lib), 3);
        self.edited = Some(text);
        self.rejected_edit = None;
    }

    fn undo_edit(&mut self) {
        self.edited = None;
        self.diff = DiffDocument::new(&library_text(&self.request.current), &library_text(&self.request.proposed), 3);
    }
}

/// Where the keyboard goes inside a two-pane screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pane {
    Left,
    Right,
}

/// Per-screen selections and scroll positions.
#[derive(Debug, Default)]
pub struct Views {
    pub episode: usize,
    /// Selected step of the trajectory; `None` follows the newest step.
    pub step: Option<usize>,
    pub expanded: HashSet<(u64, usize)>,
    pub expand_all: bool,
    /// First visible step (kept by the renderer so the selection stays in view).
    pub traj_top: Cell<usize>,
    /// Selected library version (index into `RunState::versions`); `None` = newest.
    pub version: Option<usize>,
    pub function: usize,
    pub show_diff: bool,
    pub split: bool,
    /// How many versions back the diff base is (1 = previous version).
    pub base_back: usize,
    pub lib_scroll: usize,
    pub candidate: usize,
    pub call: usize,
    pub log_scroll: usize,
    pub search: Option<String>,
    pub search_input: Option<TextInput>,
    pub results: usize,
    pub history_scroll: usize,
}

/// Diffs and highlights keyed by what they were computed from; drawing reuses them.
/// A computed library diff: what it was computed from (screen, version, base) and the result.
pub type CachedDiff = ((usize, usize, usize), Arc<DiffDocument>, Arc<DiffColors>);

#[derive(Default)]
pub struct ViewCache {
    pub lib_diff: Option<CachedDiff>,
}

pub struct App {
    pub run: RunState,
    pub screen: Screen,
    pub pane: Pane,
    pub views: Views,
    pub keymap: Keymap,
    pub theme: Theme,
    pub highlighter: Arc<Highlighter>,
    pub reviews: VecDeque<PendingReview>,
    pub review_visible: bool,
    pub review_scroll: usize,
    pub review_split: bool,
    pub note_input: Option<TextInput>,
    pub help_visible: bool,
    pub help_scroll: usize,
    pub home: Option<HomeState>,
    /// The Compare screen's component (`learnact compare`).
    pub compare: Option<super::compare::CompareScreen>,
    validate: Validator,
    /// Wall clock for the elapsed time (set by ticks; fixed in tests).
    pub now_ms: u64,
    /// A live engine is attached (its events and tickets may still come).
    pub live: bool,
    /// The run is watched read-only (`show --follow`).
    pub read_only: bool,
    pub review_access: ReviewAccess,
    /// Reviews decided here and sent through the run directory, until the run takes them.
    sent_reviews: Vec<PendingReview>,
    /// The text of the last edit sent from here, to start from if the run refuses it.
    last_sent_edit: Option<String>,
    /// Startup problems (bad config files) for the banner.
    pub warnings: Vec<String>,
    pub status: Option<String>,
    pub mouse: bool,
    pub cache: RefCell<ViewCache>,
    /// Pane areas from the last draw, for mouse hit-testing: (left, right).
    pub last_panes: Cell<(ratatui::layout::Rect, ratatui::layout::Rect)>,
    dirty: bool,
}

impl App {
    pub fn new(keymap: Keymap, theme: Theme, highlighter: Arc<Highlighter>, validate: Validator) -> App {
        App {
            run: RunState::default(),
            screen: Screen::Episodes,
            pane: Pane::Left,
            views: Views { base_back: 1, ..Views::default() },
            keymap,
            theme,
            highlighter,
            reviews: VecDeque::new(),
            review_visible: true,
            review_scroll: 0,
            review_split: false,
            note_input: None,
            help_visible: false,
            help_scroll: 0,
            home: None,
            compare: None,
            validate,
            now_ms: 0,
            live: false,
            read_only: false,
            review_access: ReviewAccess::Live,
            sent_reviews: Vec::new(),
            last_sent_edit: None,
            warnings: Vec::new(),
            status: None,
            mouse: false,
            cache: RefCell::new(ViewCache::default()),
            last_panes: Cell::new(Default::default()),
            dirty: true,
        }
    }

    /// Start on the home screen.
    pub fn with_home(mut self, options: HomeOptions) -> App {
        self.home = Some(HomeState::new(options));
        self.screen = Screen::Home;
        self
    }

    /// Start on the Compare screen.
    pub fn with_compare(mut self, compare: super::compare::CompareScreen) -> App {
        self.compare = Some(compare);
        self.screen = Screen::Compare;
        self.read_only = true;
        self
    }

    /// Whether something changed since the last draw; clears the flag.
    pub fn take_dirty(&mut self) -> bool {
        std::mem::replace(&mut self.dirty, false)
    }

    /// The review shown in the overlay (front of the queue) when it is visible.
    pub fn active_review(&self) -> Option<&PendingReview> {
        if self.review_visible {
            self.reviews.front()
        } else {
            None
        }
    }

    /// Apply one action; returns what the runtime must do.
    pub fn handle(&mut self, action: Action) -> Vec<Effect> {
        let mut effects = Vec::new();
        let changed = match action {
            Action::Key(key) => {
                if key.kind == KeyEventKind::Release {
                    false
                } else {
                    self.on_key(key, &mut effects);
                    true
                }
            }
            Action::Mouse(m) => self.on_mouse(m),
            Action::Engine(record) => {
                self.run.apply(&record);
                self.track_review(&record);
                true
            }
            Action::DecisionFiled { review, outcome } => {
                self.on_decision_filed(review, outcome);
                true
            }
            Action::Review(ticket) => {
                let ReviewTicket { review, request, reply } = ticket;
                if self.reviews.is_empty() {
                    self.review_scroll = 0;
                }
                self.reviews.push_back(PendingReview::new(review, request, Some(reply)));
                self.review_visible = true;
                true
            }
            Action::EditorDone { review, result } => {
                self.on_editor_done(review, result);
                true
            }
            Action::LaunchFailed(msg) => {
                if let Some(h) = &mut self.home {
                    h.error = Some(msg);
                }
                true
            }
            Action::Launched(validate) => {
                self.validate = validate;
                self.live = true;
                self.run = RunState::default();
                self.screen = Screen::Episodes;
                true
            }
            Action::Tick(now) => {
                let before = self.elapsed_secs();
                self.now_ms = now;
                before != self.elapsed_secs()
            }
            Action::Resize => true,
            Action::EngineClosed => {
                self.live = false;
                // Tickets that can no longer be answered are dropped with their channel.
                self.reviews.retain(|r| r.reply.as_ref().is_some_and(|s| !s.is_closed()));
                true
            }
            Action::Status(msg) => {
                self.status = Some(msg);
                true
            }
        };
        self.dirty |= changed;
        effects
    }

    /// Whole seconds since the run started (for the header clock).
    pub fn elapsed_secs(&self) -> u64 {
        let Some(start) = self.run.started_ms else { return 0 };
        let end = match self.run.status {
            super::run_state::RunStatus::Running if self.live => self.now_ms.max(self.run.last_event_ms),
            _ => self.run.last_event_ms,
        };
        end.saturating_sub(start) / 1000
    }

    fn context(&self) -> Context {
        match self.screen {
            Screen::Home => Context::Home,
            Screen::Episodes => Context::Episodes,
            Screen::Library => Context::Library,
            Screen::ModelLog => Context::ModelLog,
            _ => Context::Navigate,
        }
    }

    fn on_key(&mut self, key: KeyEvent, effects: &mut Vec<Effect>) {
        self.status = None;
        // Text fields take every key first.
        if let Some(input) = &mut self.note_input {
            match input.handle(&key, &self.keymap) {
                InputOutcome::Confirmed => {
                    let text = self.note_input.take().map(|i| i.text).unwrap_or_default();
                    if let Some(r) = self.reviews.front() {
                        let review = r.review;
                        self.on_editor_done(review, Ok(text));
                    }
                }
                InputOutcome::Cancelled => self.note_input = None,
                _ => {}
            }
            return;
        }
        if let Some(input) = &mut self.views.search_input {
            match input.handle(&key, &self.keymap) {
                InputOutcome::Confirmed => {
                    let q = self.views.search_input.take().map(|i| i.text).unwrap_or_default();
                    self.views.search = if q.trim().is_empty() { None } else { Some(q) };
                    self.jump_to_match(0, true);
                }
                InputOutcome::Cancelled => self.views.search_input = None,
                _ => {}
            }
            return;
        }
        if let Some(home) = &mut self.home {
            if let Some(input) = &mut home.editing {
                match input.handle(&key, &self.keymap) {
                    InputOutcome::Confirmed => home.commit_edit(),
                    InputOutcome::Cancelled => home.editing = None,
                    _ => {}
                }
                return;
            }
        }
        let k = Key::from_event(&key);
        if self.help_visible {
            match self.keymap.lookup(Context::Navigate, k) {
                Some(Command::Down) => self.help_scroll += 1,
                Some(Command::Up) => self.help_scroll = self.help_scroll.saturating_sub(1),
                Some(Command::PageDown) => self.help_scroll += 10,
                Some(Command::PageUp) => self.help_scroll = self.help_scroll.saturating_sub(10),
                Some(Command::Quit) | Some(Command::Help) => self.help_visible = false,
                _ if self.keymap.lookup(Context::Input, k) == Some(Command::Cancel) => self.help_visible = false,
                _ => {}
            }
            return;
        }
        if let (Screen::Compare, Some(compare)) = (self.screen, self.compare.as_mut()) {
            match self.keymap.lookup(Context::Compare, k) {
                Some(Command::Quit) => effects.push(Effect::Quit),
                Some(Command::Help) => self.help_visible = true,
                Some(cmd) => {
                    compare.handle(cmd);
                }
                None => {}
            }
            return;
        }
        if self.active_review().is_some() {
            if let Some(cmd) = self.keymap.lookup(Context::Review, k) {
                self.on_review_command(cmd, effects);
                return;
            }
            // Help and quit still work from the overlay.
            match self.keymap.lookup(Context::Global, k) {
                Some(Command::Help) => self.help_visible = true,
                Some(Command::Quit) => effects.push(Effect::Quit),
                _ => {}
            }
            return;
        }
        let cmd = self.keymap.lookup(self.context(), k).or_else(|| {
            // The home form is modal, but help works there too.
            let global = self.keymap.lookup(Context::Global, k);
            global.filter(|c| *c == Command::Help)
        });
        let Some(cmd) = cmd else { return };
        if cmd == Command::Help {
            self.help_visible = true;
            return;
        }
        if self.screen == Screen::Home {
            self.on_home_command(cmd, effects);
            return;
        }
        match cmd {
            Command::Quit => effects.push(Effect::Quit),
            Command::Help => self.help_visible = true,
            Command::NextScreen | Command::PrevScreen => {
                let i = RUN_SCREENS.iter().position(|s| *s == self.screen).unwrap_or(0) as i32;
                let d = if cmd == Command::NextScreen { 1 } else { -1 };
                self.screen = RUN_SCREENS[(i + d).rem_euclid(RUN_SCREENS.len() as i32) as usize];
            }
            Command::ScreenEpisodes => self.screen = Screen::Episodes,
            Command::ScreenLibrary => self.screen = Screen::Library,
            Command::ScreenCandidates => self.screen = Screen::Candidates,
            Command::ScreenModelLog => self.screen = Screen::ModelLog,
            Command::ScreenResults => self.screen = Screen::Results,
            Command::ScreenHistory => self.screen = Screen::History,
            Command::OpenReview => {
                if self.reviews.is_empty() {
                    self.status = Some("no review is waiting".into());
                } else {
                    self.review_visible = true;
                }
            }
            Command::FocusLeft => self.pane = Pane::Left,
            Command::FocusRight => self.pane = Pane::Right,
            other => self.on_screen_command(other),
        }
    }

    fn on_mouse(&mut self, m: MouseEvent) -> bool {
        if !self.mouse {
            return false;
        }
        let (left, right) = self.last_panes.get();
        let pos = ratatui::layout::Position::new(m.column, m.row);
        let pane = if left.contains(pos) {
            Pane::Left
        } else if right.contains(pos) {
            Pane::Right
        } else {
            return false;
        };
        match m.kind {
            MouseEventKind::ScrollDown | MouseEventKind::ScrollUp => {
                self.pane = pane;
                let cmd = if m.kind == MouseEventKind::ScrollDown { Command::Down } else { Command::Up };
                for _ in 0..3 {
                    self.on_screen_command(cmd);
                }
                true
            }
            MouseEventKind::Down(_) => {
                self.pane = pane;
                true
            }
            _ => false,
        }
    }

    fn on_home_command(&mut self, cmd: Command, effects: &mut Vec<Effect>) {
        let Some(home) = &mut self.home else { return };
        home.error = None;
        match cmd {
            Command::Quit => effects.push(Effect::Quit),
            Command::Up => home.move_by(-1),
            Command::Down => home.move_by(1),
            Command::Increase => home.adjust(1),
            Command::Decrease => home.adjust(-1),
            Command::EditField => home.begin_edit(),
            Command::Start => {
                if home.current().is_text() {
                    home.begin_edit();
                } else {
                    effects.push(Effect::Launch(home.choice.clone()));
                }
            }
            _ => {}
        }
    }

    fn on_review_command(&mut self, cmd: Command, effects: &mut Vec<Effect>) {
        let Some(front) = self.reviews.front_mut() else { return };
        let deciding = matches!(cmd, Command::Accept | Command::Reject | Command::Edit | Command::EditNote);
        if deciding && front.reply.is_none() && self.review_access != ReviewAccess::Decide {
            self.status = Some("read-only: attach with `learnact show --follow DIR --review` to decide".into());
            return;
        }
        match cmd {
            Command::Accept => {
                let decision = match &front.edited {
                    Some(text) => ReviewDecision::Edit { text: text.clone() },
                    None => ReviewDecision::Accept,
                };
                self.decide(decision, effects);
            }
            Command::Reject => self.decide(ReviewDecision::Reject, effects),
            Command::Edit => {
                let seed = front
                    .edited
                    .clone()
                    .or_else(|| front.rejected_edit.as_ref().map(|(t, _)| t.clone()).filter(|t| !t.is_empty()))
                    .unwrap_or_else(|| edit_seed(&front.request));
                effects.push(Effect::OpenEditor { review: front.review, seed });
            }
            Command::EditNote => {
                if front.request.kind == ProposalKind::Plan {
                    let seed = front.edited.clone().unwrap_or_else(|| edit_seed(&front.request));
                    self.note_input = Some(TextInput::new(seed.trim()));
                } else {
                    self.status =
                        Some(format!("inline edit is for Plan notes; press {} to edit code in your editor", self.keymap.hint(Context::Review, Command::Edit)));
                }
            }
            Command::UndoEdit => front.undo_edit(),
            Command::NextReview => {
                if let Some(r) = self.reviews.pop_front() {
                    self.reviews.push_back(r);
                }
                self.review_scroll = 0;
            }
            Command::ToggleSplit => self.review_split = !self.review_split,
            Command::Hide => self.review_visible = false,
            Command::ScrollDown => self.review_scroll += 1,
            Command::ScrollUp => self.review_scroll = self.review_scroll.saturating_sub(1),
            Command::PageDown => self.review_scroll += 10,
            Command::PageUp => self.review_scroll = self.review_scroll.saturating_sub(10),
            _ => {}
        }
    }

    /// Send a decision for the front review and record it in the history.
    fn decide(&mut self, decision: ReviewDecision, effects: &mut Vec<Effect>) {
        let Some(mut r) = self.reviews.pop_front() else { return };
        let summary = review_summary(&r.request);
        let stat = r.diff.stat();
        self.run.decided_here.insert(r.review);
        let time = self.now_ms.max(self.run.last_event_ms);
        self.review_scroll = 0;
        if r.reply.is_none() {
            // From another terminal: the run takes it from its directory; until it does, the
            // review is kept in case the decision cannot be filed.
            if let ReviewDecision::Edit { text } = &decision {
                self.last_sent_edit = Some(text.clone());
            }
            effects.push(Effect::FileDecision { review: r.review, decision: decision.clone() });
            self.run.push_history(time, HistoryKind::Decision, format!("{} {summary} ({stat}) (you)", decision_text(&decision)));
            self.status = Some(format!("{} review #{}: sent to the run", decision_text(&decision), r.review));
            self.sent_reviews.push(r);
            return;
        }
        let sent = r.reply.take().map(|tx| tx.send(decision.clone()).is_ok()).unwrap_or(false);
        let note = if sent { "" } else { " — the run had already stopped" };
        self.run.push_history(time, HistoryKind::Decision, format!("{} {summary} ({stat}) (you){note}", decision_text(&decision)));
        self.status = Some(format!("{} review #{}", decision_text(&decision), r.review));
    }

    /// Keeps the queue of a followed run's reviews in step with its log, and drops any review
    /// (live or followed) once the log says someone decided it.
    fn track_review(&mut self, record: &EventRecord) {
        match &record.event {
            Event::ReviewRequested { review, request } if self.review_access != ReviewAccess::Live => {
                let known = self.reviews.iter().chain(&self.sent_reviews).any(|r| r.review == *review);
                let decided = self.run.reviews.iter().any(|r| r.review == *review && r.decision.is_some());
                if known || decided {
                    return;
                }
                if self.reviews.is_empty() {
                    self.review_scroll = 0;
                }
                let mut pending = PendingReview::new(*review, request.clone(), None);
                if let (Some(why), Some(text)) = (&request.edit_error, self.last_sent_edit.take()) {
                    pending.rejected_edit = Some((text, why.clone()));
                }
                self.reviews.push_back(pending);
                self.review_visible = true;
            }
            Event::ReviewDecided { review, decision, reviewer } => {
                // This run's own UI answered, but a decision from another terminal had been
                // filed first: that one counts, and the history must say so.
                if self.review_access == ReviewAccess::Live && reviewer != "tui" && self.run.decided_here.remove(review) {
                    let time = self.now_ms.max(self.run.last_event_ms);
                    let text = format!("review #{review}: {reviewer} had decided first ({}); your decision was not used", decision_text(decision));
                    self.run.push_history(time, HistoryKind::Decision, text.clone());
                    self.status = Some(text);
                }
                self.sent_reviews.retain(|r| r.review != *review);
                if let Some(pos) = self.reviews.iter().position(|r| r.review == *review) {
                    self.reviews.remove(pos);
                    if pos == 0 {
                        self.review_scroll = 0;
                    }
                    self.status = Some(format!("review #{review} was decided by {reviewer}: {}", decision_text(decision)));
                }
            }
            _ => {}
        }
    }

    fn on_decision_filed(&mut self, review: u64, outcome: Result<Option<String>, String>) {
        match outcome {
            Ok(None) => {}
            Ok(Some(first)) => {
                // Theirs counts; the log's decision event will say so in the history.
                self.run.decided_here.remove(&review);
                self.sent_reviews.retain(|r| r.review != review);
                self.status = Some(format!("review #{review} had already been decided by {first}; your decision was not used"));
            }
            Err(e) => {
                self.run.decided_here.remove(&review);
                if let Some(pos) = self.sent_reviews.iter().position(|r| r.review == review) {
                    let r = self.sent_reviews.remove(pos);
                    self.reviews.push_front(r);
                    self.review_visible = true;
                }
                self.status = Some(format!("the decision could not be sent: {e}"));
            }
        }
    }

    fn on_editor_done(&mut self, review: u64, result: Result<String, String>) {
        let Some(r) = self.reviews.iter_mut().find(|r| r.review == review) else { return };
        match result {
            Err(e) => self.status = Some(format!("editor: {e}")),
            Ok(text) => {
                let trimmed = text.trim_end().to_string() + if r.request.kind == ProposalKind::Plan { "" } else { "\n" };
                if trimmed.trim().is_empty() {
                    self.status = Some("the edit was empty; the proposal is unchanged".into());
                    return;
                }
                match (self.validate)(&r.request, &trimmed) {
                    Ok(()) => {
                        r.set_edit(trimmed);
                        let (accept, undo) = (self.keymap.hint(Context::Review, Command::Accept), self.keymap.hint(Context::Review, Command::UndoEdit));
                        self.status = Some(format!("edit checked: press {accept} to accept it, {undo} to go back to the proposal"));
                    }
                    Err(reason) => {
                        r.rejected_edit = Some((trimmed, reason));
                    }
                }
                self.review_scroll = 0;
            }
        }
    }

    fn selected_episode(&self) -> Option<&super::run_state::Episode> {
        self.run.episodes.get(self.views.episode)
    }

    fn on_screen_command(&mut self, cmd: Command) {
        let page = 10usize;
        let step = |sel: usize, len: usize, cmd: Command| -> usize {
            if len == 0 {
                return 0;
            }
            match cmd {
                Command::Up => sel.saturating_sub(1),
                Command::Down => (sel + 1).min(len - 1),
                Command::PageUp => sel.saturating_sub(page),
                Command::PageDown => (sel + page).min(len - 1),
                Command::Top => 0,
                Command::Bottom => len - 1,
                _ => sel.min(len - 1),
            }
        };
        let nav = matches!(cmd, Command::Up | Command::Down | Command::PageUp | Command::PageDown | Command::Top | Command::Bottom);
        match self.screen {
            Screen::Episodes => match (cmd, self.pane) {
                (c, Pane::Left) if nav => {
                    let n = self.run.episodes.len();
                    let before = self.views.episode;
                    self.views.episode = step(self.views.episode, n, c);
                    if before != self.views.episode {
                        self.views.step = None;
                        self.views.traj_top.set(0);
                    }
                }
                (c, Pane::Right) if nav => {
                    let n = self.selected_episode().map(|e| e.steps.len()).unwrap_or(0);
                    let cur = self.views.step.unwrap_or(n.saturating_sub(1));
                    let next = step(cur, n, c);
                    // Moving to the newest step re-attaches to the live tail.
                    self.views.step = if c == Command::Bottom { None } else { Some(next) };
                }
                (Command::ToggleExpand, _) => {
                    if let Some(e) = self.selected_episode() {
                        let n = e.steps.len();
                        if n > 0 {
                            let s = self.views.step.unwrap_or(n - 1);
                            let key = (e.id, s);
                            if !self.views.expanded.remove(&key) {
                                self.views.expanded.insert(key);
                            }
                            self.pane = Pane::Right;
                        }
                    }
                }
                (Command::ExpandAll, _) => {
                    self.views.expand_all = !self.views.expand_all;
                    self.views.expanded.clear();
                }
                (Command::Follow, _) => {
                    // Select the newest running episode and follow its tail.
                    if let Some(i) = self.run.episodes.iter().rposition(|e| e.status == super::run_state::EpisodeStatus::Running) {
                        self.views.episode = i;
                    } else if !self.run.episodes.is_empty() {
                        self.views.episode = self.run.episodes.len() - 1;
                    }
                    self.views.step = None;
                }
                (Command::JumpFailure, _) => {
                    if let Some(f) = self.selected_episode().and_then(|e| e.failing_step()) {
                        self.views.step = Some(f);
                        self.pane = Pane::Right;
                    } else {
                        self.status = Some("this episode has no failing step".into());
                    }
                }
                _ => {}
            },
            Screen::Library => {
                let nversions = self.run.versions.len();
                match (cmd, self.pane) {
                    (c, Pane::Left) if nav => {
                        let n = self.library_entries().len();
                        self.views.function = step(self.views.function, n, c);
                        self.views.lib_scroll = 0;
                    }
                    (Command::Up | Command::ScrollUp, Pane::Right) => self.views.lib_scroll = self.views.lib_scroll.saturating_sub(1),
                    (Command::Down | Command::ScrollDown, Pane::Right) => self.views.lib_scroll += 1,
                    (Command::PageUp, Pane::Right) => self.views.lib_scroll = self.views.lib_scroll.saturating_sub(page),
                    (Command::PageDown, Pane::Right) => self.views.lib_scroll += page,
                    (Command::Top, Pane::Right) => self.views.lib_scroll = 0,
                    (Command::Bottom, Pane::Right) => self.views.lib_scroll = usize::MAX / 2,
                    (Command::ToggleDiff, _) => {
                        self.views.show_diff = !self.views.show_diff;
                        self.views.lib_scroll = 0;
                    }
                    (Command::ToggleSplit, _) => {
                        self.views.split = !self.views.split;
                        self.views.show_diff = true;
                    }
                    (Command::PrevVersion | Command::NextVersion, _) if nversions > 0 => {
                        let cur = self.views.version.unwrap_or(nversions - 1);
                        let next = if cmd == Command::PrevVersion { cur.saturating_sub(1) } else { (cur + 1).min(nversions - 1) };
                        self.views.version = if next == nversions - 1 { None } else { Some(next) };
                        self.views.base_back = self.views.base_back.min(next.max(1));
                        self.views.lib_scroll = 0;
                    }
                    (Command::OlderBase, _) => {
                        let cur = self.views.version.unwrap_or(nversions.saturating_sub(1));
                        self.views.base_back = (self.views.base_back + 1).min(cur.max(1));
                        self.views.show_diff = true;
                    }
                    (Command::NewerBase, _) => {
                        self.views.base_back = self.views.base_back.saturating_sub(1).max(1);
                        self.views.show_diff = true;
                    }
                    _ => {}
                }
            }
            Screen::Candidates if nav => {
                self.views.candidate = step(self.views.candidate, self.run.candidates.len(), cmd);
            }
            Screen::ModelLog => match (cmd, self.pane) {
                (Command::Search, _) => self.views.search_input = Some(TextInput::new(self.views.search.as_deref().unwrap_or(""))),
                (Command::NextMatch, _) => self.jump_to_match(1, false),
                (Command::PrevMatch, _) => self.jump_to_match(-1, false),
                (Command::ClearSearch, _) => self.views.search = None,
                (c, Pane::Left) if nav => {
                    self.views.call = step(self.views.call, self.run.calls.len(), c);
                    self.views.log_scroll = 0;
                }
                (Command::Up, Pane::Right) => self.views.log_scroll = self.views.log_scroll.saturating_sub(1),
                (Command::Down, Pane::Right) => self.views.log_scroll += 1,
                (Command::PageUp, Pane::Right) => self.views.log_scroll = self.views.log_scroll.saturating_sub(page),
                (Command::PageDown, Pane::Right) => self.views.log_scroll += page,
                (Command::Top, Pane::Right) => self.views.log_scroll = 0,
                (Command::Bottom, Pane::Right) => self.views.log_scroll = usize::MAX / 2,
                _ => {}
            },
            Screen::Results if nav => {
                let n = self.run.results.as_ref().map(|r| r.problems.len()).unwrap_or(0);
                self.views.results = step(self.views.results, n, cmd);
            }
            Screen::History if nav => {
                let n = self.run.history.len();
                self.views.history_scroll = step(self.views.history_scroll, n, cmd);
            }
            _ => {}
        }
    }

    /// Whether a model call matches the search (case-insensitive, prompt or reply).
    pub fn call_matches(&self, i: usize, query: &str) -> bool {
        let q = query.to_lowercase();
        let Some(c) = self.run.calls.get(i) else { return false };
        c.reply.to_lowercase().contains(&q) || c.purpose.to_lowercase().contains(&q) || c.messages.iter().any(|m| m.content.to_lowercase().contains(&q))
    }

    /// Move the model-log selection to the next (`dir` 1) or previous (-1) matching call;
    /// `inclusive` accepts the current one.
    fn jump_to_match(&mut self, dir: i32, inclusive: bool) {
        let Some(q) = self.views.search.clone() else { return };
        let n = self.run.calls.len();
        if n == 0 {
            return;
        }
        let start = self.views.call as i64;
        let dir = if dir == 0 { 1 } else { dir as i64 };
        for k in 0..n as i64 {
            let off = if inclusive { k } else { k + 1 };
            let i = (start + dir * off).rem_euclid(n as i64) as usize;
            if self.call_matches(i, &q) {
                self.views.call = i;
                self.views.log_scroll = 0;
                return;
            }
        }
        self.status = Some(format!("no model call contains “{q}”"));
    }

    /// The library version being viewed (index), if there is one.
    pub fn viewed_version(&self) -> Option<usize> {
        let n = self.run.versions.len();
        if n == 0 {
            None
        } else {
            Some(self.views.version.unwrap_or(n - 1).min(n - 1))
        }
    }

    /// Entries of the library list: each function, then the usage example.
    pub fn library_entries(&self) -> Vec<String> {
        let Some(v) = self.viewed_version() else { return Vec::new() };
        let lib = &self.run.versions[v].library;
        let mut names: Vec<String> = lib.actions.iter().map(|a| a.name.clone()).collect();
        // Functions removed since the base version still get an entry so their deletion shows.
        if let Some(b) = self.base_version() {
            for a in &self.run.versions[b].library.actions {
                if !names.contains(&a.name) {
                    names.push(a.name.clone());
                }
            }
        }
        names.push(USAGE_ENTRY.into());
        names
    }

    /// The version the diff compares against.
    pub fn base_version(&self) -> Option<usize> {
        let v = self.viewed_version()?;
        v.checked_sub(self.views.base_back.max(1))
    }

    /// Cached diff of the selected function between the base and the viewed version.
    pub fn library_diff(&self) -> Option<(Arc<DiffDocument>, Arc<DiffColors>)> {
        let v = self.viewed_version()?;
        let b = self.base_version();
        let key = (v, b.map(|b| b + 1).unwrap_or(0), self.views.function);
        if let Some((k, d, c)) = &self.cache.borrow().lib_diff {
            if *k == key {
                return Some((d.clone(), c.clone()));
            }
        }
        let entries = self.library_entries();
        let name = entries.get(self.views.function)?;
        let text_of = |i: usize| -> String {
            let lib = &self.run.versions[i].library;
            if name == USAGE_ENTRY {
                super::library_text::usage_text(lib)
            } else {
                lib.get(name).map(super::library_text::action_text).unwrap_or_default()
            }
        };
        let old = b.map(text_of).unwrap_or_default();
        let new = text_of(v);
        let doc = Arc::new(DiffDocument::new(&old, &new, 3));
        let colors = Arc::new(DiffColors::new(&doc, &self.highlighter));
        self.cache.borrow_mut().lib_diff = Some((key, doc.clone(), colors.clone()));
        Some((doc, colors))
    }
}

pub const USAGE_ENTRY: &str = "(usage example)";

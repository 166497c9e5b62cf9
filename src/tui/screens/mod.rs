//! The screens and overlays of the UI, one module each, as components in the gitui sense: each
//! owns its view state (selections, scroll positions, list and table state kept between
//! frames), turns the commands of its keymap context into state changes, names the commands
//! its footer shows, and draws itself. `App` only routes: it picks the component that gets a
//! key and holds what all of them share (the run, the keymap, the theme, the focused pane).
//!
//! Work that is slow compared with a frame (diffs, syntax highlighting) is done in
//! [`Component::prepare`], which the app calls after every action, so `draw` only lays out
//! what is already computed.

pub mod candidates;
pub mod compare;
pub mod episodes;
pub mod help;
pub mod history;
pub mod home;
pub mod library;
pub mod model_log;
pub mod results;
pub mod review;

use crossterm::event::KeyEvent;
use ratatui::layout::Rect;
use ratatui::Frame;

use super::app::{App, Effect};
use super::highlight::Highlighter;
use super::keymap::{Command, Context, Keymap};
use super::run_state::RunState;
use super::search::{Search, SearchStep};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Screen {
    Home,
    Episodes,
    Library,
    Candidates,
    ModelLog,
    Results,
    History,
    /// `learnact compare`: runs side by side (see [`compare`]).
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

/// The screen a screen-switching command leads to from `current`, if `cmd` is one.
pub fn switch(current: Screen, cmd: Command) -> Option<Screen> {
    let i = RUN_SCREENS.iter().position(|s| *s == current).unwrap_or(0);
    let n = RUN_SCREENS.len();
    Some(match cmd {
        Command::NextScreen => RUN_SCREENS[(i + 1) % n],
        Command::PrevScreen => RUN_SCREENS[(i + n - 1) % n],
        Command::ScreenEpisodes => Screen::Episodes,
        Command::ScreenLibrary => Screen::Library,
        Command::ScreenCandidates => Screen::Candidates,
        Command::ScreenModelLog => Screen::ModelLog,
        Command::ScreenResults => Screen::Results,
        Command::ScreenHistory => Screen::History,
        _ => return None,
    })
}

/// Every screen's component. The run screens always exist (their state survives switching
/// between them); Home and Compare only in the modes that start on them.
#[derive(Default)]
pub struct Screens {
    pub episodes: episodes::EpisodesScreen,
    pub library: library::LibraryScreen,
    pub candidates: candidates::CandidatesScreen,
    pub model_log: model_log::ModelLogScreen,
    pub results: results::ResultsScreen,
    pub history: history::HistoryScreen,
    pub home: Option<home::HomeScreen>,
    pub compare: Option<compare::CompareScreen>,
}

impl Screens {
    pub fn get(&self, screen: Screen) -> Option<&dyn Component> {
        match screen {
            Screen::Episodes => Some(&self.episodes),
            Screen::Library => Some(&self.library),
            Screen::Candidates => Some(&self.candidates),
            Screen::ModelLog => Some(&self.model_log),
            Screen::Results => Some(&self.results),
            Screen::History => Some(&self.history),
            Screen::Home => self.home.as_ref().map(|h| h as &dyn Component),
            Screen::Compare => self.compare.as_ref().map(|c| c as &dyn Component),
        }
    }

    pub fn get_mut(&mut self, screen: Screen) -> Option<&mut dyn Component> {
        match screen {
            Screen::Episodes => Some(&mut self.episodes),
            Screen::Library => Some(&mut self.library),
            Screen::Candidates => Some(&mut self.candidates),
            Screen::ModelLog => Some(&mut self.model_log),
            Screen::Results => Some(&mut self.results),
            Screen::History => Some(&mut self.history),
            Screen::Home => self.home.as_mut().map(|h| h as &mut dyn Component),
            Screen::Compare => self.compare.as_mut().map(|c| c as &mut dyn Component),
        }
    }
}

/// Where the keyboard goes inside a two-pane screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pane {
    Left,
    Right,
}

/// A key hint: the context its key is looked up in, the command, and a one-word label.
pub type CommandInfo = (Context, Command, &'static str);

/// What a component may read and change besides its own state while it handles a command.
pub struct Cx<'a> {
    pub run: &'a mut RunState,
    pub keymap: &'a Keymap,
    pub highlighter: &'a Highlighter,
    /// Shared by the run screens: the focus stays on the same side when the screen changes.
    pub pane: &'a mut Pane,
    pub status: &'a mut Option<String>,
    pub effects: &'a mut Vec<Effect>,
    pub now_ms: u64,
    /// A followed run's engine is gone: decisions filed now wait for `learnact resume`.
    pub engine_gone: bool,
    /// The run's directory, when known, for the commands messages suggest.
    pub run_dir: Option<&'a std::path::Path>,
}

/// A run directory as a command's argument: its path, or a placeholder that says what goes
/// there when the viewer does not know it (a run of this process).
pub fn dir_arg(dir: Option<&std::path::Path>) -> String {
    dir.map_or_else(|| "<run directory>".to_string(), |d| d.display().to_string())
}

/// A list screen that `/` searches (History, Model log, Library): it names its search and how
/// it moves to a match; the search's keys and commands are then taken the same way on each.
pub trait Searchable {
    fn search_mut(&mut self) -> &mut Search;

    /// Moves the selection to the next (`dir` 1) or previous (-1) match; `inclusive` accepts
    /// the current one. Where there is none, the status line says so.
    fn jump_to_match(&mut self, cx: &mut Cx, dir: i64, inclusive: bool);

    /// A key while the search line is open: whether the search took it.
    fn search_key(&mut self, key: &KeyEvent, cx: &mut Cx) -> bool {
        let step = self.search_mut().key(key, cx.keymap);
        self.take_search_step(step, cx)
    }

    /// A command: whether it was the search's (`/`, next and previous match).
    fn search_command(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        let step = self.search_mut().command(cmd);
        self.take_search_step(step, cx)
    }

    fn take_search_step(&mut self, step: SearchStep, cx: &mut Cx) -> bool {
        match step {
            SearchStep::Jump { dir, inclusive } => self.jump_to_match(cx, dir, inclusive),
            SearchStep::Handled => {}
            SearchStep::Ignored => return false,
        }
        true
    }
}

/// One screen (gitui's `Component` and `DrawableComponent` in one trait).
pub trait Component {
    /// The keymap context its keys are looked up in (falling back as the keymap says).
    fn context(&self) -> Context;

    /// A key before the keymap sees it: a text field being typed in takes every key.
    /// True when the key was used.
    fn capture_key(&mut self, _key: &KeyEvent, _cx: &mut Cx) -> bool {
        false
    }

    /// Apply a command; false when the screen has no use for it.
    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool;

    /// The screen's own commands for the footer (the app adds the global ones).
    fn commands(&self) -> Vec<CommandInfo> {
        Vec::new()
    }

    /// Compute what `draw` needs that is slow (diffs, highlighting); called after every action.
    fn prepare(&mut self, _run: &RunState, _highlighter: &Highlighter) {}

    /// The screen's `/` search, if it has one (the footer shows the field while it is typed).
    fn search(&self) -> Option<&Search> {
        None
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect);
}

/// The rows a movement command selects in a list of `len` rows.
pub fn step(sel: usize, len: usize, cmd: Command) -> usize {
    const PAGE: usize = 10;
    if len == 0 {
        return 0;
    }
    match cmd {
        Command::Up => sel.saturating_sub(1),
        Command::Down => (sel + 1).min(len - 1),
        Command::PageUp => sel.saturating_sub(PAGE),
        Command::PageDown => (sel + PAGE).min(len - 1),
        Command::Top => 0,
        Command::Bottom => len - 1,
        _ => sel.min(len - 1),
    }
}

/// Whether a command moves a selection.
pub fn is_nav(cmd: Command) -> bool {
    matches!(cmd, Command::Up | Command::Down | Command::PageUp | Command::PageDown | Command::Top | Command::Bottom)
}

/// A scroll offset after a movement command (no upper bound: drawing clamps it).
pub fn scroll(pos: usize, cmd: Command) -> usize {
    match cmd {
        Command::Up | Command::ScrollUp => pos.saturating_sub(1),
        Command::Down | Command::ScrollDown => pos + 1,
        Command::PageUp => pos.saturating_sub(10),
        Command::PageDown => pos + 10,
        Command::Top => 0,
        Command::Bottom => usize::MAX / 2,
        _ => pos,
    }
}

/// Table and list state kept between frames, so ratatui's scroll offset stays where it was
/// when the selection moves inside the visible rows. A new size lays the rows out afresh
/// (from the top, as the first frame does).
#[derive(Default)]
pub struct Kept<S> {
    state: std::cell::RefCell<(Rect, S)>,
}

impl<S: Default> Kept<S> {
    /// The state for drawing into `area`.
    pub fn at(&self, area: Rect) -> std::cell::RefMut<'_, S> {
        let mut s = self.state.borrow_mut();
        if s.0 != area {
            *s = (area, S::default());
        }
        std::cell::RefMut::map(s, |(_, st)| st)
    }
}

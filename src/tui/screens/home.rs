//! The home screen: a form to choose environment, method, models and settings for the next
//! run, the offline notice when there is no API key, and Enter to start. Starting is an
//! `Effect::Launch`; the runtime calls the launcher.

use crossterm::event::KeyEvent;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};
use ratatui::Frame;

use super::{CommandInfo, Component, Cx};
use crate::tui::app::{App, Effect};
use crate::tui::keymap::{Command, Command as C, Context, Context as X};
use crate::tui::text_input::{InputOutcome, TextInput};
use crate::tui::ui::{centered, hints};
use crate::tui::{HomeOptions, RunChoice};

/// The form's rows, top to bottom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Env,
    Method,
    AgentModel,
    LearnerModel,
    Samples,
    Iterations,
    Review,
    Seed,
    Pace,
    Start,
}

pub const FIELDS: [Field; 10] = [
    Field::Env,
    Field::Method,
    Field::AgentModel,
    Field::LearnerModel,
    Field::Samples,
    Field::Iterations,
    Field::Review,
    Field::Seed,
    Field::Pace,
    Field::Start,
];

pub const REVIEW_MODES: [&str; 3] = ["auto", "each", "best"];

/// The scripted model's paces offered, in milliseconds per reply: as fast as it goes, and
/// slower ones a person can follow.
pub const PACES_MS: [u64; 5] = [0, 100, 250, 500, 1000];

/// `250 ms a reply (offline model)`.
pub fn pace_text(ms: u64) -> String {
    if ms == 0 {
        "as fast as it goes (offline model)".into()
    } else {
        format!("{ms} ms a reply (offline model)")
    }
}

impl Field {
    pub fn label(self) -> &'static str {
        match self {
            Field::Env => "Environment",
            Field::Method => "Method",
            Field::AgentModel => "Agent model",
            Field::LearnerModel => "Learner model",
            Field::Samples => "Samples (K)",
            Field::Iterations => "Iterations",
            Field::Review => "Review",
            Field::Seed => "Seed",
            Field::Pace => "Pace",
            Field::Start => "",
        }
    }
    /// Fields typed as text (the others cycle with ←/→).
    pub fn is_text(self) -> bool {
        matches!(self, Field::AgentModel | Field::LearnerModel | Field::Seed)
    }
}

pub struct HomeScreen {
    pub options: HomeOptions,
    pub choice: RunChoice,
    pub field: usize,
    pub editing: Option<TextInput>,
    /// The launcher's error, shown under the form.
    pub error: Option<String>,
}

fn cycle<T: PartialEq + Clone>(list: &[T], current: &T, delta: i32) -> Option<T> {
    if list.is_empty() {
        return None;
    }
    let i = list.iter().position(|x| x == current).map(|i| i as i32).unwrap_or(-1);
    let n = list.len() as i32;
    Some(list[((i + delta).rem_euclid(n)) as usize].clone())
}

impl HomeScreen {
    pub fn new(options: HomeOptions) -> HomeScreen {
        let choice = options.default.clone();
        HomeScreen { options, choice, field: 0, editing: None, error: None }
    }

    pub fn current(&self) -> Field {
        FIELDS[self.field]
    }

    pub fn move_by(&mut self, delta: i32) {
        self.field = (self.field as i32 + delta).rem_euclid(FIELDS.len() as i32) as usize;
    }

    /// ←/→ on the current field.
    pub fn adjust(&mut self, delta: i32) {
        let field = self.current();
        let c = &mut self.choice;
        match field {
            Field::Env => {
                let names: Vec<String> = self.options.envs.iter().map(|(n, _)| n.clone()).collect();
                if let Some(v) = cycle(&names, &c.env, delta) {
                    c.env = v;
                }
            }
            Field::Method => {
                if let Some(v) = cycle(&self.options.methods, &c.method, delta) {
                    c.method = v;
                }
            }
            Field::AgentModel => {
                if let Some(v) = cycle(&self.options.models, &c.agent_model, delta) {
                    c.agent_model = v;
                }
            }
            Field::LearnerModel => {
                if let Some(v) = cycle(&self.options.models, &c.learner_model, delta) {
                    c.learner_model = v;
                }
            }
            Field::Samples => c.samples = (c.samples as i64 + delta as i64).clamp(1, 64) as u32,
            Field::Iterations => c.iterations = (c.iterations as i64 + delta as i64).clamp(0, 50) as u32,
            Field::Review => {
                let modes: Vec<String> = REVIEW_MODES.iter().map(|s| s.to_string()).collect();
                if let Some(v) = cycle(&modes, &c.review, delta) {
                    c.review = v;
                }
            }
            Field::Seed => c.seed = (c.seed as i64 + delta as i64).max(0) as u64,
            Field::Pace => {
                if let Some(v) = cycle(&PACES_MS, &c.pace_ms, delta) {
                    c.pace_ms = v;
                }
            }
            Field::Start => {}
        }
    }

    pub fn value(&self, f: Field) -> String {
        let c = &self.choice;
        match f {
            Field::Env => c.env.clone(),
            Field::Method => c.method.clone(),
            Field::AgentModel => c.agent_model.clone(),
            Field::LearnerModel => c.learner_model.clone(),
            Field::Samples => c.samples.to_string(),
            Field::Iterations => c.iterations.to_string(),
            Field::Review => c.review.clone(),
            Field::Seed => c.seed.to_string(),
            Field::Pace => pace_text(c.pace_ms),
            Field::Start => String::new(),
        }
    }

    pub fn begin_edit(&mut self) {
        if self.current().is_text() {
            self.editing = Some(TextInput::new(&self.value(self.current())));
        }
    }

    /// Store a typed value; a bad number is an error line, not a crash.
    pub fn commit_edit(&mut self) {
        let Some(input) = self.editing.take() else { return };
        let text = input.text.trim().to_string();
        match self.current() {
            Field::AgentModel if !text.is_empty() => self.choice.agent_model = text,
            Field::LearnerModel if !text.is_empty() => self.choice.learner_model = text,
            Field::Seed => match text.parse() {
                Ok(s) => self.choice.seed = s,
                Err(_) => self.error = Some(format!("`{text}` is not a seed (a whole number)")),
            },
            _ => {}
        }
    }

    pub fn env_summary(&self) -> Option<&str> {
        self.options.envs.iter().find(|(n, _)| *n == self.choice.env).map(|(_, s)| s.as_str())
    }
}

impl Component for HomeScreen {
    fn context(&self) -> Context {
        Context::Home
    }

    fn capture_key(&mut self, key: &KeyEvent, cx: &mut Cx) -> bool {
        let Some(input) = &mut self.editing else { return false };
        match input.handle(key, cx.keymap) {
            InputOutcome::Confirmed => self.commit_edit(),
            InputOutcome::Cancelled => self.editing = None,
            _ => {}
        }
        true
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        self.error = None;
        match cmd {
            Command::Quit => cx.effects.push(Effect::Quit),
            Command::Up => self.move_by(-1),
            Command::Down => self.move_by(1),
            Command::Increase => self.adjust(1),
            Command::Decrease => self.adjust(-1),
            Command::EditField => self.begin_edit(),
            Command::Start if self.current().is_text() => self.begin_edit(),
            Command::Start => cx.effects.push(Effect::Launch(self.choice.clone())),
            _ => return false,
        }
        true
    }

    /// The form draws its own key line, so these are all of them (help included).
    fn commands(&self) -> Vec<CommandInfo> {
        vec![
            (X::Home, C::Down, "field"),
            (X::Home, C::Increase, "change"),
            (X::Home, C::EditField, "type"),
            (X::Home, C::Start, "start"),
            (X::Global, C::Help, "help"),
            (X::Home, C::Quit, "quit"),
        ]
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_screen(self, app, frame, area);
    }
}

fn draw_screen(home: &HomeScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let box_area = centered(area, 78, 22);
    let block =
        Block::default().borders(Borders::ALL).border_style(t.border(true)).title(Line::styled(" learnact · agents that learn their own actions ", t.title()));
    let inner = block.inner(box_area);
    frame.render_widget(block, box_area);
    let notice_h = if home.options.offline_notice.is_some() { 2 } else { 0 };
    let [notice, form, info, keys] =
        Layout::vertical([Constraint::Length(notice_h), Constraint::Length(FIELDS.len() as u16 + 1), Constraint::Min(1), Constraint::Length(1)]).areas(inner);
    if let Some(n) = &home.options.offline_notice {
        frame.render_widget(Paragraph::new(Line::styled(format!(" ⓘ {n}"), t.warning())).wrap(Wrap { trim: true }), notice);
    }
    let mut lines = Vec::new();
    for (i, f) in FIELDS.iter().enumerate() {
        let selected = i == home.field;
        if *f == Field::Start {
            let style = if selected { t.selection().add_modifier(Modifier::BOLD) } else { t.accent().add_modifier(Modifier::BOLD) };
            lines.push(Line::raw(""));
            lines.push(Line::from(vec![Span::raw("                  "), Span::styled("  ▶ Start the run  ", style)]));
            continue;
        }
        let value = match (&home.editing, selected) {
            (Some(input), true) => format!("{}▏", input.text),
            _ => home.value(*f),
        };
        let arrows = if f.is_text() { "  (e to type, ←/→ suggestions)" } else { "  ←/→" };
        let label_style = if selected { t.title() } else { t.muted() };
        let value_style = if selected { t.selection() } else { t.text() };
        let mut spans = vec![
            Span::styled(format!(" {} {:<15}", if selected { "▶" } else { " " }, f.label()), label_style),
            Span::styled(format!(" {value} "), value_style),
        ];
        if selected && home.editing.is_none() {
            spans.push(Span::styled(arrows, t.muted()));
        }
        lines.push(Line::from(spans));
    }
    frame.render_widget(Paragraph::new(lines), form);
    let mut info_lines = Vec::new();
    if let Some(s) = home.env_summary() {
        info_lines.push(Line::from(vec![Span::styled(format!(" {}: ", home.choice.env), t.accent()), Span::raw(s.to_string())]));
    }
    if let Some(e) = &home.error {
        info_lines.push(Line::styled(format!(" ✘ {e}"), t.failure()));
    }
    if let Some(w) = app.warnings.first() {
        info_lines.push(Line::styled(format!(" ⚠ {w}"), t.warning()));
    }
    frame.render_widget(Paragraph::new(info_lines).wrap(Wrap { trim: true }), info);
    let k = hints(app, &home.commands());
    let mut spans = vec![Span::raw(" ")];
    spans.extend(k);
    frame.render_widget(Paragraph::new(Line::from(spans)), keys);
}

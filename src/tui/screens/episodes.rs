//! The Episodes screen: every candidate × problem episode with its live status on the left;
//! the selected episode's trajectory on the right (goal, each step's action and observation,
//! learned calls expandable into their atomic sub-steps, the failing step marked, and the
//! agent's reply streaming in at the bottom while it is generated). `F` narrows the list to
//! the failed episodes (the title says how many of how many) and back. While a run is
//! watched live the view follows it: when the episode shown ends, the newest running one is
//! shown next, until the person picks an episode or a step (`f` follows again).
//!
//! The trajectory can hold 10,000 steps: only the steps on screen are laid out, starting from a
//! remembered first visible step, so a frame costs the same however long the episode is.

use std::cell::Cell as StdCell;
use std::collections::HashSet;

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Cell, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use super::{is_nav, step, CommandInfo, Component, Cx, Kept, Pane};
use crate::learn::context::SERVER_FAILED;
use crate::run::events::Stage;
use crate::run::names::candidate_letter;
use crate::tui::app::App;
use crate::tui::highlight::Highlighter;
use crate::tui::keymap::{Command, Context};
use crate::tui::run_state::{Episode, EpisodeStatus, RunState, Step};
use crate::tui::text::{self, clip, wrap};
use crate::tui::ui::{hidden_rows_cue, pane_block};

#[derive(Default)]
pub struct EpisodesScreen {
    pub episode: usize,
    /// Selected step of the trajectory; `None` follows the newest step.
    pub step: Option<usize>,
    pub expanded: HashSet<(u64, usize)>,
    pub expand_all: bool,
    /// Only the failed episodes are listed.
    pub failed_only: bool,
    /// The person picked the episode or a step: the view no longer moves on to the next
    /// running episode when this one ends (see [`EpisodesScreen::follow_live`]).
    pub pinned: bool,
    /// First visible step (kept by the renderer so the selection stays in view).
    pub traj_top: StdCell<usize>,
    table: Kept<TableState>,
}

impl EpisodesScreen {
    /// The episodes listed (indexes into `RunState::episodes`): all, or the failed ones.
    pub fn listed(&self, episodes: &[Episode]) -> Vec<usize> {
        (0..episodes.len()).filter(|&i| !self.failed_only || episodes[i].status == EpisodeStatus::Failed).collect()
    }

    /// The selected episode's row in the list, if it is listed.
    fn row(&self, listed: &[usize]) -> Option<usize> {
        listed.iter().position(|&i| i == self.episode)
    }

    /// Moves on with a live run unless the person picked what to look at: when the episode
    /// shown is not running (it ended, or none has started), the newest running episode is
    /// shown from its newest step; with none running, the one shown stays, at its end.
    pub fn follow_live(&mut self, run: &RunState) {
        let running = |e: &Episode| e.status == EpisodeStatus::Running;
        if self.pinned || self.failed_only || run.episodes.get(self.episode).is_some_and(running) {
            return;
        }
        if let Some(i) = run.episodes.iter().rposition(running) {
            self.select(i);
        }
    }

    /// Select `episode`, starting its trajectory from the newest step.
    fn select(&mut self, episode: usize) {
        if episode != self.episode {
            self.episode = episode;
            self.step = None;
            self.traj_top.set(0);
        }
    }
}

impl Component for EpisodesScreen {
    fn context(&self) -> Context {
        Context::Episodes
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        let selected = cx.run.episodes.get(self.episode);
        match (cmd, *cx.pane) {
            (Command::FailedOnly, _) => {
                self.failed_only = !self.failed_only;
                let listed = self.listed(&cx.run.episodes);
                if self.failed_only && listed.is_empty() {
                    *cx.status = Some("no episode has failed yet".into());
                }
            }
            (c, Pane::Left) if is_nav(c) => {
                let listed = self.listed(&cx.run.episodes);
                let before = self.episode;
                if let Some(&next) = listed.get(step(self.row(&listed).unwrap_or(0), listed.len(), c)) {
                    self.episode = next;
                }
                if before != self.episode {
                    self.step = None;
                    self.traj_top.set(0);
                    self.pinned = true;
                }
            }
            (c, Pane::Right) if is_nav(c) => {
                let n = selected.map(|e| e.steps.len()).unwrap_or(0);
                let next = step(self.step.unwrap_or(n.saturating_sub(1)), n, c);
                // Moving to the newest step re-attaches to the live tail, and of a running
                // episode to the live run.
                self.step = if c == Command::Bottom { None } else { Some(next) };
                self.pinned = match self.step {
                    Some(_) => true,
                    None => self.pinned && !selected.is_some_and(|e| e.status == EpisodeStatus::Running),
                };
            }
            (Command::ToggleExpand, _) => {
                if let Some(e) = selected.filter(|e| !e.steps.is_empty()) {
                    let key = (e.id, self.step.unwrap_or(e.steps.len() - 1));
                    if !self.expanded.remove(&key) {
                        self.expanded.insert(key);
                    }
                    *cx.pane = Pane::Right;
                }
            }
            (Command::ExpandAll, _) => {
                self.expand_all = !self.expand_all;
                self.expanded.clear();
            }
            (Command::Follow, _) => {
                // Select the newest running episode and follow its tail; a running episode
                // has not failed, so it is listed only among all of them.
                if self.failed_only {
                    self.failed_only = false;
                    *cx.status = Some("showing all episodes, to follow the live one".into());
                }
                if let Some(i) = cx.run.episodes.iter().rposition(|e| e.status == EpisodeStatus::Running) {
                    self.episode = i;
                } else if !cx.run.episodes.is_empty() {
                    self.episode = cx.run.episodes.len() - 1;
                }
                self.step = None;
                self.pinned = false;
            }
            (Command::JumpFailure, _) => match selected.and_then(|e| e.failing_step()) {
                Some(f) => {
                    self.step = Some(f);
                    self.pinned = true;
                    *cx.pane = Pane::Right;
                }
                None => *cx.status = Some("this episode has no failing step".into()),
            },
            _ => return false,
        }
        true
    }

    fn commands(&self) -> Vec<CommandInfo> {
        vec![
            (Context::Episodes, Command::ToggleExpand, "expand"),
            (Context::Episodes, Command::JumpFailure, "failure"),
            (Context::Episodes, Command::Follow, "follow"),
            (Context::Episodes, Command::FailedOnly, if self.failed_only { "all" } else { "failed" }),
        ]
    }

    /// With the filter on, the selection is always a listed episode: it stays if it is one,
    /// else moves to the next listed (an episode that fails later joins the list).
    fn prepare(&mut self, run: &RunState, _highlighter: &Highlighter) {
        let listed = self.listed(&run.episodes);
        if self.failed_only && self.row(&listed).is_none() {
            if let Some(&i) = listed.iter().find(|&&i| i > self.episode).or(listed.last()) {
                self.select(i);
            }
        }
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        let left_w = if area.width >= 120 { 44 } else { 30 };
        let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
        app.last_panes.set((left, right));
        draw_list(self, app, frame, left);
        draw_trajectory(self, app, frame, right);
    }
}

fn status_cell(app: &App, e: &Episode) -> Span<'static> {
    let t = &app.theme;
    match e.status {
        EpisodeStatus::Running => Span::styled("● run", t.running()),
        EpisodeStatus::Solved => Span::styled("✔ ok", t.success()),
        EpisodeStatus::Failed => Span::styled("✘ fail", t.failure()),
        EpisodeStatus::NotScored => Span::styled("– not scored", t.failure()),
    }
}

fn draw_list(s: &EpisodesScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let focused = app.pane == Pane::Left;
    let wide = area.width >= 40;
    let listed = s.listed(&app.run.episodes);
    let rows: Vec<Row> = listed
        .iter()
        .map(|&i| &app.run.episodes[i])
        .map(|e| {
            let who = match (e.stage, e.candidate) {
                (Stage::Test, _) => "test".to_string(),
                (Stage::Train, Some(c)) => format!("i{} {}{}", e.iteration, candidate_letter(c), if e.edited { "✎" } else { "" }),
                (Stage::Train, None) => format!("i{}", e.iteration),
            };
            let acc = e.step_accuracy().map(|a| format!("{:>3.0}%", a * 100.0)).unwrap_or_else(|| "   -".into());
            let mut cells = vec![Cell::from(who), Cell::from(e.problem.clone()), Cell::from(status_cell(app, e))];
            cells.push(Cell::from(format!("{:>3}", e.steps.len())));
            if wide {
                cells.push(Cell::from(acc));
            }
            Row::new(cells)
        })
        .collect();
    let mut widths = vec![Constraint::Length(6), Constraint::Min(6), Constraint::Length(6), Constraint::Length(3)];
    let mut header = vec!["who", "problem", "status", "st"];
    if wide {
        widths.push(Constraint::Length(4));
        header.push("acc");
    }
    let table = Table::new(rows, widths)
        .header(Row::new(header).style(t.muted().add_modifier(Modifier::BOLD)))
        .row_highlight_style(if focused { t.selection() } else { t.selection_unfocused() })
        .column_spacing(1)
        .block(pane_block(app, episodes_title(s, &listed, app.run.episodes.len()), focused));
    let mut state = s.table.at(area);
    state.select(s.row(&listed));
    frame.render_stateful_widget(table, area, &mut *state);
    let above = state.offset().min(listed.len());
    hidden_rows_cue(app, frame, area, above, listed.len().saturating_sub(above + area.height.saturating_sub(3) as usize));
    if listed.is_empty() && s.failed_only {
        let inner = area.inner(ratatui::layout::Margin { horizontal: 1, vertical: 2 });
        let all = app.keymap.hint(Context::Episodes, Command::FailedOnly);
        let lines = vec![Line::raw("No episode has failed yet."), Line::raw(format!("{all} shows all."))];
        frame.render_widget(Paragraph::new(lines).style(t.muted()), inner);
    }
}

/// `Episodes (8)`, or with the filter on `Episodes · failed 3 of 8`.
fn episodes_title(s: &EpisodesScreen, listed: &[usize], all: usize) -> String {
    if s.failed_only {
        format!(" Episodes · failed {} of {all} ", listed.len())
    } else {
        format!(" Episodes ({all}) ")
    }
}

/// The lines of one step at a given width.
fn step_lines(scr: &EpisodesScreen, app: &App, e: &Episode, idx: usize, s: &Step, width: usize, selected: bool) -> Vec<Line<'static>> {
    let t = &app.theme;
    let expanded = scr.expand_all != scr.expanded.contains(&(e.id, idx));
    let is_error_case = e.error_case.map(|(i, _)| i) == Some(idx);
    let failing = e.failing_step() == Some(idx);
    let mut lines = Vec::new();
    let marker = if selected { "▶" } else { " " };
    let valid = if s.valid { Span::styled("✓", t.success()) } else { Span::styled("✗", t.failure()) };
    let fold = if s.is_learned_call() {
        if expanded {
            format!(" ▾ {} sub-steps", s.substeps.len())
        } else {
            format!(" ▸ {} sub-steps", s.substeps.len())
        }
    } else {
        String::new()
    };
    let action_style = if failing { t.failure().add_modifier(Modifier::BOLD) } else { t.accent().add_modifier(Modifier::BOLD) };
    let head_w = width.saturating_sub(8 + text::width(&fold));
    let mut head = vec![
        Span::styled(format!("{marker}{:>4} ", s.step), if selected { t.selection() } else { t.muted() }),
        valid,
        Span::raw(" "),
        Span::styled(clip(&s.action, head_w), action_style),
        Span::styled(fold, t.muted()),
    ];
    if is_error_case {
        head.push(Span::styled("  ◀ error case", t.warning()));
    }
    lines.push(Line::from(head));
    let obs_style = if s.valid { t.text() } else { t.failure() };
    for l in wrap(&s.observation, width.saturating_sub(8)) {
        lines.push(Line::from(vec![Span::raw("       "), Span::styled(l, obs_style)]));
    }
    if expanded {
        let failing_sub = e.error_case.filter(|(i, _)| *i == idx).and_then(|(_, s)| s.map(|x| x as usize)).or(s.failing_substep());
        let n = s.substeps.len();
        for (k, sub) in s.substeps.iter().enumerate() {
            let branch = if k + 1 == n && s.error.is_none() { "└─" } else { "├─" };
            let is_fail = failing_sub == Some(k);
            let st = if is_fail {
                t.failure().add_modifier(Modifier::BOLD)
            } else if sub.lookup {
                // Look-ups read the state and take no step: dimmed beside the actions.
                t.muted()
            } else if sub.valid {
                t.text()
            } else {
                t.failure()
            };
            let mark = if sub.lookup {
                "?"
            } else if sub.valid {
                "✓"
            } else {
                "✗"
            };
            let text = clip(&format!("{} → {}", sub.action, sub.observation), width.saturating_sub(14));
            let mut spans = vec![Span::styled(format!("       {branch} {mark} "), t.muted()), Span::styled(text, st)];
            if is_fail {
                spans.push(Span::styled(" ◀", t.warning()));
            }
            lines.push(Line::from(spans));
        }
        if let Some(err) = &s.error {
            for (k, l) in wrap(err, width.saturating_sub(12)).into_iter().enumerate() {
                let prefix = if k == 0 { "       └─ ! " } else { "          " };
                lines.push(Line::from(vec![Span::styled(prefix, t.muted()), Span::styled(l, t.failure())]));
            }
        }
    } else if let Some(err) = &s.error {
        lines.push(Line::from(vec![Span::raw("       "), Span::styled(clip(&format!("! {err}"), width.saturating_sub(8)), t.failure())]));
    }
    lines
}

fn intro_lines(app: &App, e: &Episode, width: usize) -> Vec<Line<'static>> {
    let t = &app.theme;
    let mut lines = Vec::new();
    for (k, l) in wrap(&e.goal, width.saturating_sub(7)).into_iter().enumerate() {
        let label = if k == 0 { " goal  " } else { "       " };
        lines.push(Line::from(vec![Span::styled(label, t.muted()), Span::styled(l, t.title())]));
    }
    for l in wrap(&e.observation, width.saturating_sub(7)) {
        lines.push(Line::from(vec![Span::raw("       "), Span::styled(l, t.text())]));
    }
    lines
}

fn live_lines(app: &App, e: &Episode, width: usize) -> Vec<Line<'static>> {
    let t = &app.theme;
    let Some(call) = e.live_call.and_then(|c| app.run.call(c)) else { return Vec::new() };
    let mut lines = vec![Line::styled("   ⋯  agent is replying".to_string(), t.running())];
    let text = if call.reply.is_empty() { "…".to_string() } else { format!("{}▌", call.reply) };
    for l in wrap(&text, width.saturating_sub(8)) {
        lines.push(Line::from(vec![Span::raw("       "), Span::styled(l, t.running())]));
    }
    lines
}

fn draw_trajectory(s: &EpisodesScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let focused = app.pane == Pane::Right;
    let shown = app.run.episodes.get(s.episode).filter(|e| !s.failed_only || e.status == EpisodeStatus::Failed);
    let Some(e) = shown else {
        let block = pane_block(app, " Trajectory ", focused);
        if s.failed_only {
            frame.render_widget(Paragraph::new(Line::styled("No failed episode to show.", t.muted())).block(block), area);
            return;
        }
        frame.render_widget(Paragraph::new(Line::styled("No episode yet: the run is creating actions.", t.muted())).block(block), area);
        return;
    };
    // Narrow panes drop the word "Trajectory" before the episode's name.
    let label = if area.width >= 70 { " Trajectory ·" } else { "" };
    let title = format!(
        "{label} {} · {} · {} steps{} ",
        e.name,
        match e.status {
            EpisodeStatus::Running => "running",
            EpisodeStatus::Solved => "solved",
            EpisodeStatus::Failed => "failed",
            // The model server's failures begin with its name; every other is the
            // environment's process (an external program, an MCP server).
            EpisodeStatus::NotScored if e.not_scored.as_deref().is_some_and(|r| r.starts_with(SERVER_FAILED)) => "not scored: the model server failed",
            EpisodeStatus::NotScored => "not scored: the environment's process failed",
        },
        e.steps.len(),
        if s.step.is_none() && e.status == EpisodeStatus::Running { " · following" } else { "" }
    );
    let block = pane_block(app, title, focused);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let width = inner.width as usize;
    let height = inner.height as usize;
    if height == 0 {
        return;
    }
    // Items: 0 = goal and first observation, 1..=n = steps, n+1 = the live reply.
    let n = e.steps.len();
    let live = live_lines(app, e, width);
    let item_lines = |i: usize, selected_item: usize| -> Vec<Line<'static>> {
        if i == 0 {
            intro_lines(app, e, width)
        } else if i <= n {
            step_lines(s, app, e, i - 1, &e.steps[i - 1], width, i == selected_item && s.step.is_some())
        } else {
            live.clone()
        }
    };
    let last_item = if live.is_empty() { n } else { n + 1 };
    let selected = match s.step {
        Some(s) => (s + 1).min(n),
        None => last_item,
    };
    // Keep the selected item visible: walk back from it until the pane is full.
    let mut top = s.traj_top.get().min(selected);
    let mut used = 0usize;
    let mut first_fit = selected;
    let mut i = selected as i64;
    while i >= 0 {
        let h = item_lines(i as usize, selected).len();
        if used + h > height && (i as usize) < selected {
            break;
        }
        used += h;
        first_fit = i as usize;
        i -= 1;
        if i < top as i64 {
            break;
        }
    }
    if top < first_fit {
        top = first_fit;
    }
    s.traj_top.set(top);
    let mut lines = Vec::with_capacity(height);
    let mut i = top;
    while lines.len() < height && i <= last_item {
        lines.extend(item_lines(i, selected));
        i += 1;
    }
    lines.truncate(height);
    frame.render_widget(Paragraph::new(lines), inner);
}

//! The Model log screen: every model call of the run (numbered in the order they were made,
//! role, purpose, tokens, status) and the selected call's full prompt and reply (code keeps
//! its indentation); `/` searches all of them, counts and highlights the matching calls, and
//! scrolls the call to its first match.

use crossterm::event::KeyEvent;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Cell, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use super::{is_nav, scroll, step, CommandInfo, Component, Cx, Kept, Pane, Searchable};
use crate::llm::types::Role;
use crate::run::events::ModelRole;
use crate::tui::app::App;
use crate::tui::highlight::Highlighter;
use crate::tui::keymap::{Command, Context};
use crate::tui::run_state::{CallStatus, RunState};
use crate::tui::search::{first_line_with, highlight_matches, scroll_to, Search};
use crate::tui::text::wrap_indented;
use crate::tui::ui::{hidden_rows_cue, human_count, pane_block};

#[derive(Default)]
pub struct ModelLogScreen {
    pub call: usize,
    pub scroll: usize,
    /// `/`: the search, shared with the other screens that have one.
    pub search: Search,
    /// Which calls match the search, computed in `prepare`: lowercasing every prompt of the
    /// run on each frame would cost more than the frame.
    hits: Hits,
    table: Kept<TableState>,
    /// A jump to a match is pending: the next draw scrolls the call to its first matching line
    /// (only drawing knows where the wrapped lines fall).
    seek_match: bool,
    /// The scroll position the last draw used, to go on from after a seek.
    drawn_scroll: std::cell::Cell<usize>,
}

/// The search's matches: the query, and per call whether it matches and the status it had
/// when checked (a streaming call is checked again as its reply grows, and once it ends).
#[derive(Default)]
struct Hits {
    query: Option<String>,
    calls: Vec<(bool, CallStatus)>,
}

impl ModelLogScreen {
    /// Whether a model call matches the search (case-insensitive, prompt or reply).
    pub fn call_matches(&self, run: &RunState, i: usize) -> bool {
        let Some(c) = run.calls.get(i) else { return false };
        let s = &self.search;
        s.matches(&c.reply) || s.matches(&c.purpose) || c.messages.iter().any(|m| s.matches(&m.content))
    }
}

impl Searchable for ModelLogScreen {
    fn search_mut(&mut self) -> &mut Search {
        &mut self.search
    }

    fn jump_to_match(&mut self, cx: &mut Cx, dir: i64, inclusive: bool) {
        if self.search.query.is_none() {
            return;
        }
        match self.search.find(self.call, cx.run.calls.len(), dir, inclusive, |i| self.call_matches(cx.run, i)) {
            Some(i) => {
                self.call = i;
                self.scroll = 0;
                self.seek_match = true;
            }
            None => *cx.status = Some(self.search.not_found("model call")),
        }
    }
}

impl Component for ModelLogScreen {
    fn context(&self) -> Context {
        Context::ModelLog
    }

    fn capture_key(&mut self, key: &KeyEvent, cx: &mut Cx) -> bool {
        self.search_key(key, cx)
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if self.search_command(cmd, cx) {
            return true;
        }
        match (cmd, *cx.pane) {
            (c, Pane::Left) if is_nav(c) => {
                self.call = step(self.call, cx.run.calls.len(), c);
                self.scroll = 0;
                self.seek_match = false;
            }
            (c, Pane::Right) if is_nav(c) => {
                if std::mem::take(&mut self.seek_match) {
                    self.scroll = self.drawn_scroll.get();
                }
                self.scroll = scroll(self.scroll, c);
            }
            _ => return false,
        }
        true
    }

    fn search(&self) -> Option<&Search> {
        Some(&self.search)
    }

    fn commands(&self) -> Vec<CommandInfo> {
        vec![(Context::ModelLog, Command::Search, "search"), (Context::ModelLog, Command::NextMatch, "next")]
    }

    fn prepare(&mut self, run: &RunState, _highlighter: &Highlighter) {
        if self.hits.query != self.search.query {
            self.hits = Hits { query: self.search.query.clone(), calls: Vec::new() };
        }
        if self.search.query.is_none() {
            return;
        }
        self.hits.calls.truncate(run.calls.len());
        for (i, c) in run.calls.iter().enumerate() {
            match self.hits.calls.get(i) {
                Some((_, status)) if *status == c.status && c.status != CallStatus::Streaming => {}
                Some(_) => self.hits.calls[i] = (self.call_matches(run, i), c.status),
                None => self.hits.calls.push((self.call_matches(run, i), c.status)),
            }
        }
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_screen(self, app, frame, area);
    }
}

fn draw_screen(s: &ModelLogScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let left_w = if area.width >= 120 { 50 } else { 34 };
    let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
    app.last_panes.set((left, right));
    let query = s.search.query.as_deref();
    let rows: Vec<Row> = app
        .run
        .calls
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let role = match c.role {
                ModelRole::Agent => "agent",
                ModelRole::Learner => "learn",
            };
            let status = match c.status {
                CallStatus::Streaming => Span::styled("…", t.running()),
                CallStatus::Done if c.cached => Span::styled("⟲", t.muted()),
                CallStatus::Done if c.finish_reason.as_deref() == Some("length") => Span::styled("✂", t.warning()),
                CallStatus::Done => Span::styled("✓", t.success()),
                CallStatus::Failed => Span::styled("✗", t.failure()),
            };
            let hit = query.is_some() && s.hits.calls.get(i).is_some_and(|(hit, _)| *hit);
            let style = if hit { t.search_match() } else { Style::new() };
            // Calls are numbered in the order the run made them: their ids are 64-bit
            // numbers, kept for the event log.
            let mut cells = vec![Cell::from(format!("{:>4}", i + 1)), Cell::from(status), Cell::from(role), Cell::from(c.purpose.clone())];
            if left_w >= 50 {
                // `~`: counted here, not reported by the server.
                let mark = if c.usage_source.is_reported() { "" } else { "~" };
                cells.push(Cell::from(format!("{:>6}", format!("{mark}{}", human_count(c.prompt_tokens + c.completion_tokens)))));
            }
            Row::new(cells).style(style)
        })
        .collect();
    let focused = app.pane == Pane::Left;
    let mut widths = vec![Constraint::Length(4), Constraint::Length(1), Constraint::Length(5), Constraint::Min(8)];
    let mut header = vec!["call", "", "role", "purpose"];
    if left_w >= 50 {
        widths.push(Constraint::Length(6));
        header.push("tokens");
    }
    let hits = s.hits.calls.iter().filter(|(hit, _)| *hit).count();
    let title = match s.search.title(hits, app.run.calls.len(), "calls") {
        Some(found) => format!(" {found} "),
        None => format!(" Model calls ({}) ", app.run.calls.len()),
    };
    let table = Table::new(rows, widths)
        .header(Row::new(header).style(t.muted().add_modifier(Modifier::BOLD)))
        .row_highlight_style(if focused { t.selection() } else { t.selection_unfocused() })
        .block(pane_block(app, title, focused));
    let mut state = s.table.at(left);
    state.select((!app.run.calls.is_empty()).then(|| s.call.min(app.run.calls.len() - 1)));
    frame.render_stateful_widget(table, left, &mut *state);
    let above = state.offset().min(app.run.calls.len());
    hidden_rows_cue(app, frame, left, above, app.run.calls.len().saturating_sub(above + left.height.saturating_sub(3) as usize));
    draw_detail(s, app, frame, right);
}

fn draw_detail(s: &ModelLogScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let focused = app.pane == Pane::Right;
    let index = s.call.min(app.run.calls.len().saturating_sub(1));
    let Some(c) = app.run.calls.get(index) else {
        frame.render_widget(Paragraph::new(Line::styled("No model call yet.", t.muted())).block(pane_block(app, " Call ", focused)), area);
        return;
    };
    let mut notes = String::new();
    if !c.usage_source.is_reported() {
        notes.push_str(&format!(" ({})", c.usage_source.label()));
    }
    if c.cached_prompt_tokens > 0 {
        notes.push_str(&format!(" · {} prompt tokens cached", c.cached_prompt_tokens));
    }
    if c.finish_reason.as_deref() == Some("length") {
        notes.push_str(" · cut at the token limit");
    }
    let title = format!(
        " {} {} · {} · {} in / {} out{notes} · {} ms{} ",
        index + 1,
        c.purpose,
        c.model,
        c.prompt_tokens,
        c.completion_tokens,
        c.duration_ms,
        if c.cached { " · cached" } else { "" }
    );
    let block = pane_block(app, title, focused);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let width = inner.width as usize;
    let query = s.search.query.as_deref();
    let mut lines: Vec<Line> = Vec::new();
    let mut section = |label: String, style: Style, body: &str| {
        lines.push(Line::styled(label, style));
        for l in wrap_indented(body, width.saturating_sub(2)) {
            let mut spans = vec![Span::raw("  ")];
            spans.extend(highlight_matches(&l, query, t.text(), t.search_match()));
            lines.push(Line::from(spans));
        }
        lines.push(Line::raw(""));
    };
    for m in &c.messages {
        let label = match m.role {
            Role::System => "── system",
            Role::User => "── user",
            Role::Assistant => "── assistant",
        };
        section(label.to_string(), t.role(m.role), &m.content);
    }
    let reply_label = match c.status {
        CallStatus::Streaming => "── reply (streaming)",
        CallStatus::Done if c.finish_reason.as_deref() == Some("length") => "── reply (cut at the token limit)",
        CallStatus::Done => "── reply",
        CallStatus::Failed => "── failed",
    };
    let body = match (&c.status, &c.error) {
        (CallStatus::Failed, Some(e)) => e.clone(),
        _ => c.reply.clone(),
    };
    section(reply_label.to_string(), t.role(Role::Assistant), &body);
    let h = inner.height as usize;
    let wanted = match query.filter(|_| s.seek_match) {
        // Two lines of context above the first match.
        Some(q) => first_line_with(&lines, q).map(scroll_to).unwrap_or(s.scroll),
        None => s.scroll,
    };
    let scroll = wanted.min(lines.len().saturating_sub(h));
    s.drawn_scroll.set(scroll);
    let visible: Vec<Line> = lines.into_iter().skip(scroll).take(h).collect();
    frame.render_widget(Paragraph::new(visible), inner);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::{Event, EventRecord};
    use crate::tui::color::ColorLevel;
    use crate::tui::sample;

    #[test]
    fn search_hits_follow_the_query_and_a_streaming_reply() {
        let mut run = RunState::default();
        for r in sample::live_events() {
            run.apply(&r);
        }
        let hl = Highlighter::new("ansi", ColorLevel::None, None);
        let mut screen = ModelLogScreen { search: Search { query: Some("cabinet".into()), input: None }, ..Default::default() };
        screen.prepare(&run, &hl);
        let expected: Vec<bool> = (0..run.calls.len()).map(|i| screen.call_matches(&run, i)).collect();
        assert_eq!(screen.hits.calls.iter().map(|(hit, _)| *hit).collect::<Vec<_>>(), expected);
        assert!(expected.contains(&true) && expected.contains(&false), "{expected:?}");

        screen.search.query = Some("zebra".into());
        screen.prepare(&run, &hl);
        assert!(screen.hits.calls.iter().all(|(hit, _)| !hit));
        let last = run.calls.last().unwrap();
        assert_eq!(last.status, CallStatus::Streaming);
        let event = Event::ModelToken { call: last.id, text: " a zebra".into() };
        run.apply(&EventRecord { seq: 0, time_ms: run.last_event_ms, event });
        screen.prepare(&run, &hl);
        assert_eq!(screen.hits.calls.last().map(|(hit, _)| *hit), Some(true));
    }
}

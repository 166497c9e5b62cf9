//! The Model log screen: every model call of the run (role, purpose, tokens, status) and the
//! selected call's full prompt and reply; `/` searches all of them and highlights the matches.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Cell, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use crate::llm::types::{Role, UsageSource};
use crate::run::events::ModelRole;
use crate::tui::app::{App, Pane};
use crate::tui::run_state::CallStatus;
use crate::tui::ui::{human_count, pane_block};
use crate::tui::widgets::episodes::wrap;

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let left_w = if area.width >= 120 { 50 } else { 34 };
    let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
    app.last_panes.set((left, right));
    let query = app.views.search.as_deref();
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
            let hit = query.is_some_and(|q| app.call_matches(i, q));
            let style = if hit { t.search_match() } else { Style::new() };
            let mut cells = vec![Cell::from(format!("{:>4}", c.id)), Cell::from(status), Cell::from(role), Cell::from(c.purpose.clone())];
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
    let title = match query {
        Some(q) => format!(" Model calls ({}) · /{q} ", app.run.calls.len()),
        None => format!(" Model calls ({}) ", app.run.calls.len()),
    };
    let table = Table::new(rows, widths)
        .header(Row::new(header).style(t.muted().add_modifier(Modifier::BOLD)))
        .row_highlight_style(if focused { t.selection() } else { t.selection_unfocused() })
        .block(pane_block(app, title, focused));
    let mut state = TableState::default();
    if !app.run.calls.is_empty() {
        state.select(Some(app.views.call.min(app.run.calls.len() - 1)));
    }
    frame.render_stateful_widget(table, left, &mut state);
    draw_detail(app, frame, right);
}

/// Split `text` into spans with every case-insensitive occurrence of `query` highlighted.
fn highlight_matches(text: &str, query: Option<&str>, base: Style, hit: Style) -> Vec<Span<'static>> {
    let Some(q) = query.filter(|q| !q.is_empty()) else { return vec![Span::styled(text.to_string(), base)] };
    let lower = text.to_lowercase();
    let ql = q.to_lowercase();
    // Lowercasing can change byte lengths outside ASCII; then skip highlighting for the line.
    if lower.len() != text.len() {
        return vec![Span::styled(text.to_string(), base)];
    }
    let mut spans = Vec::new();
    let mut at = 0;
    while let Some(pos) = lower[at..].find(&ql) {
        let s = at + pos;
        if s > at {
            spans.push(Span::styled(text[at..s].to_string(), base));
        }
        spans.push(Span::styled(text[s..s + ql.len()].to_string(), hit));
        at = s + ql.len();
    }
    if at < text.len() {
        spans.push(Span::styled(text[at..].to_string(), base));
    }
    spans
}

fn draw_detail(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let focused = app.pane == Pane::Right;
    let Some(c) = app.run.calls.get(app.views.call.min(app.run.calls.len().saturating_sub(1))) else {
        frame.render_widget(Paragraph::new(Line::styled("No model call yet.", t.muted())).block(pane_block(app, " Call ", focused)), area);
        return;
    };
    let mut notes = String::new();
    match c.usage_source {
        UsageSource::Reported => {}
        UsageSource::Counted => notes.push_str(" (counted)"),
        UsageSource::Estimated => notes.push_str(" (estimated)"),
    }
    if c.cached_prompt_tokens > 0 {
        notes.push_str(&format!(" · {} prompt tokens cached", c.cached_prompt_tokens));
    }
    if c.finish_reason.as_deref() == Some("length") {
        notes.push_str(" · cut at the token limit");
    }
    let title = format!(
        " #{} {} · {} · {} in / {} out{notes} · {} ms{} ",
        c.id,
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
    let query = app.views.search.as_deref();
    let mut lines: Vec<Line> = Vec::new();
    let mut section = |label: String, style: Style, body: &str| {
        lines.push(Line::styled(label, style));
        for l in wrap(body, width.saturating_sub(2)) {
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
    let scroll = app.views.log_scroll.min(lines.len().saturating_sub(h));
    let visible: Vec<Line> = lines.into_iter().skip(scroll).take(h).collect();
    frame.render_widget(Paragraph::new(visible), inner);
}

//! The Episodes screen: every candidate × problem episode with its live status on the left;
//! the selected episode's trajectory on the right (goal, each step's action and observation,
//! learned calls expandable into their atomic sub-steps, the failing step marked, and the
//! agent's reply streaming in at the bottom while it is generated).
//!
//! The trajectory can hold 10,000 steps: only the steps on screen are laid out, starting from a
//! remembered first visible step, so a frame costs the same however long the episode is.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Cell, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use crate::run::events::Stage;
use crate::tui::app::{App, Pane};
use crate::tui::run_state::{Episode, EpisodeStatus, Step};
use crate::tui::ui::{clip, pane_block};

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let left_w = if area.width >= 120 { 44 } else { 30 };
    let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
    app.last_panes.set((left, right));
    draw_list(app, frame, left);
    draw_trajectory(app, frame, right);
}

fn status_cell(app: &App, e: &Episode) -> Span<'static> {
    let t = &app.theme;
    match e.status {
        EpisodeStatus::Running => Span::styled("● run", t.running()),
        EpisodeStatus::Solved => Span::styled("✔ ok", t.success()),
        EpisodeStatus::Failed => Span::styled("✘ fail", t.failure()),
    }
}

fn draw_list(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let focused = app.pane == Pane::Left;
    let wide = area.width >= 40;
    let rows: Vec<Row> = app
        .run
        .episodes
        .iter()
        .map(|e| {
            let who = match (e.stage, e.candidate) {
                (Stage::Test, _) => "test".to_string(),
                (Stage::Train, Some(c)) => format!("i{} c{}", e.iteration, c),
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
        .block(pane_block(app, format!(" Episodes ({}) ", app.run.episodes.len()), focused));
    let mut state = TableState::default();
    if !app.run.episodes.is_empty() {
        state.select(Some(app.views.episode.min(app.run.episodes.len() - 1)));
    }
    frame.render_stateful_widget(table, area, &mut state);
}

/// Wrap plain text into lines of at most `width` characters, breaking at spaces when possible.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(8);
    let mut out = Vec::new();
    for raw in text.lines() {
        let mut line = String::new();
        let mut len = 0;
        for word in raw.split(' ') {
            let wl = word.chars().count();
            if len > 0 && len + 1 + wl > width {
                out.push(std::mem::take(&mut line));
                len = 0;
            }
            if wl > width {
                // A very long token: hard-break it.
                let chars: Vec<char> = word.chars().collect();
                for chunk in chars.chunks(width) {
                    if len > 0 {
                        out.push(std::mem::take(&mut line));
                    }
                    line = chunk.iter().collect();
                    len = chunk.len();
                }
                continue;
            }
            if len > 0 {
                line.push(' ');
                len += 1;
            }
            line.push_str(word);
            len += wl;
        }
        out.push(line);
    }
    if out.is_empty() {
        out.push(String::new());
    }
    out
}

/// The lines of one step at a given width.
fn step_lines(app: &App, e: &Episode, idx: usize, s: &Step, width: usize, selected: bool) -> Vec<Line<'static>> {
    let t = &app.theme;
    let expanded = app.views.expand_all != app.views.expanded.contains(&(e.id, idx));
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
    let head_w = width.saturating_sub(8 + fold.chars().count());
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
            } else if sub.valid {
                t.text()
            } else {
                t.failure()
            };
            let mark = if sub.valid { "✓" } else { "✗" };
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
    let mut lines = vec![Line::styled(format!("   ⋯  agent is replying (call #{})", call.id), t.running())];
    let text = if call.reply.is_empty() { "…".to_string() } else { format!("{}▌", call.reply) };
    for l in wrap(&text, width.saturating_sub(8)) {
        lines.push(Line::from(vec![Span::raw("       "), Span::styled(l, t.running())]));
    }
    lines
}

fn draw_trajectory(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let focused = app.pane == Pane::Right;
    let Some(e) = app.run.episodes.get(app.views.episode) else {
        let block = pane_block(app, " Trajectory ", focused);
        frame.render_widget(Paragraph::new(Line::styled("No episode yet: the run is creating actions.", t.muted())).block(block), area);
        return;
    };
    let title = format!(
        " Trajectory · {} · {} · {} steps{} ",
        e.problem,
        match e.status {
            EpisodeStatus::Running => "running",
            EpisodeStatus::Solved => "solved",
            EpisodeStatus::Failed => "failed",
        },
        e.steps.len(),
        if app.views.step.is_none() && e.status == EpisodeStatus::Running { " · following" } else { "" }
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
            step_lines(app, e, i - 1, &e.steps[i - 1], width, i == selected_item && app.views.step.is_some())
        } else {
            live.clone()
        }
    };
    let last_item = if live.is_empty() { n } else { n + 1 };
    let selected = match app.views.step {
        Some(s) => (s + 1).min(n),
        None => last_item,
    };
    // Keep the selected item visible: walk back from it until the pane is full.
    let mut top = app.views.traj_top.get().min(selected);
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
    app.views.traj_top.set(top);
    let mut lines = Vec::with_capacity(height);
    let mut i = top;
    while lines.len() < height && i <= last_item {
        lines.extend(item_lines(i, selected));
        i += 1;
    }
    lines.truncate(height);
    frame.render_widget(Paragraph::new(lines), inner);
}

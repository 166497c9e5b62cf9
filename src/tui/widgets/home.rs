//! The home screen: a form to choose environment, method, models and settings, the offline
//! notice when there is no API key, and Enter to start.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};
use ratatui::Frame;

use crate::tui::app::App;
use crate::tui::home::{Field, FIELDS};
use crate::tui::keymap::{Command as C, Context as X};
use crate::tui::ui::{centered, hints};

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let Some(home) = &app.home else { return };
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
    let k = hints(
        app,
        &[
            (X::Home, C::Down, "field"),
            (X::Home, C::Increase, "change"),
            (X::Home, C::EditField, "type"),
            (X::Home, C::Start, "start"),
            (X::Global, C::Help, "help"),
            (X::Home, C::Quit, "quit"),
        ],
    );
    let mut spans = vec![Span::raw(" ")];
    spans.extend(k);
    frame.render_widget(Paragraph::new(Line::from(spans)), keys);
}

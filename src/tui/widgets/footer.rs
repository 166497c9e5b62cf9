//! The bottom line: a status or warning message when there is one, else the key hints of the
//! current screen (taken from the keymap, so they follow rebinding); where they do not all fit,
//! the screen's last hints give way and help and quit stay.

use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use ratatui::Frame;

use crate::tui::app::App;
use crate::tui::keymap::{Command as C, Context as X};
use crate::tui::screens::CommandInfo;
use crate::tui::ui::hints;

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    if let Some(input) = app.active_screen().and_then(|s| s.search()).and_then(|s| s.input.as_ref()) {
        let line = Line::from(vec![Span::styled("/", t.accent()), Span::raw(input.text.clone()), Span::styled("▏", t.accent())]);
        frame.render_widget(Paragraph::new(line), area);
        return;
    }
    if let Some(msg) = &app.status {
        frame.render_widget(Paragraph::new(Line::styled(format!(" {msg}"), t.info())), area);
        return;
    }
    if let Some(w) = app.warnings.first() {
        let more = if app.warnings.len() > 1 { format!(" (+{} more)", app.warnings.len() - 1) } else { String::new() };
        frame.render_widget(Paragraph::new(Line::styled(format!(" ⚠ {w}{more}"), t.warning())), area);
        return;
    }
    // Where the screen's hints do not all fit, its last ones give way: help and quit stay.
    let mut own = app.active_screen().map(|s| s.commands()).unwrap_or_default();
    let line = loop {
        let mut all: Vec<CommandInfo> = vec![(X::Global, C::NextScreen, "screen"), (X::Navigate, C::FocusRight, "pane")];
        all.extend(own.iter().copied());
        all.push((X::Global, C::Help, "help"));
        all.push((X::Global, C::Quit, "quit"));
        let mut spans = vec![Span::raw(" ")];
        spans.extend(hints(app, &all));
        let line = Line::from(spans);
        if line.width() <= area.width as usize || own.pop().is_none() {
            break line;
        }
    };
    frame.render_widget(Paragraph::new(line), area);
}

//! The bottom line: a status or warning message when there is one, else the key hints of the
//! current screen (taken from the keymap, so they follow rebinding). A message too long for
//! one line takes two (each message says what matters first, so a cut keeps it); where the
//! hints do not all fit, the generic ones give way first (the pane and screen keys, which the
//! tabs and help show), then the screen's last ones; help and quit stay.

use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use ratatui::Frame;

use crate::tui::app::App;
use crate::tui::keymap::{Command as C, Context as X};
use crate::tui::screens::CommandInfo;
use crate::tui::text::{clip, wrap};
use crate::tui::ui::hints;

/// The most lines a message takes.
pub const MESSAGE_LINES: usize = 2;

/// The footer's message, if it shows one instead of the key hints (the search line aside).
fn message(app: &App) -> Option<String> {
    if app.active_screen().and_then(|s| s.search()).is_some_and(|s| s.input.is_some()) {
        return None;
    }
    if let Some(msg) = &app.status {
        return Some(format!(" {msg}"));
    }
    // With more than one, how many comes first: the end of a long warning may be cut.
    app.warnings.first().map(|w| match app.warnings.len() {
        1 => format!(" ⚠ {w}"),
        n => format!(" ⚠ 1 of {n}: {w}"),
    })
}

/// How many lines the footer needs at `width` columns: one, or two for a long message.
pub fn height(app: &App, width: u16) -> u16 {
    message(app).map_or(1, |m| message_lines(&m, width as usize, MESSAGE_LINES).len() as u16)
}

/// `text` wrapped into at most `max` lines of `width` columns, the last one ending in `…` when
/// there was more.
pub fn message_lines(text: &str, width: usize, max: usize) -> Vec<String> {
    let mut lines = wrap(text, width);
    if lines.len() > max {
        let rest = lines.split_off(max).join(" ");
        let last = lines.pop().unwrap_or_default();
        lines.push(format!("{last} {rest}"));
    }
    lines.into_iter().map(|l| clip(&l, width)).collect()
}

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    if let Some(input) = app.active_screen().and_then(|s| s.search()).and_then(|s| s.input.as_ref()) {
        let line = Line::from(vec![Span::styled("/", t.accent()), Span::raw(input.text.clone()), Span::styled("▏", t.accent())]);
        frame.render_widget(Paragraph::new(line), area);
        return;
    }
    if let Some(msg) = message(app) {
        let style = if app.status.is_some() { t.info() } else { t.warning() };
        let lines: Vec<Line> = message_lines(&msg, area.width as usize, area.height.max(1) as usize).into_iter().map(|l| Line::styled(l, style)).collect();
        frame.render_widget(Paragraph::new(lines), area);
        return;
    }
    let own = app.active_screen().map(|s| s.commands()).unwrap_or_default();
    frame.render_widget(Paragraph::new(hint_line(app, own, area.width as usize)), area);
}

/// The key hints that fit in `width` columns, dropped in this order: the pane key, the screen
/// key, then the screen's own from the last; help and quit always stay.
fn hint_line(app: &App, mut own: Vec<CommandInfo>, width_cols: usize) -> Line<'static> {
    let mut generic: Vec<CommandInfo> = vec![(X::Global, C::NextScreen, "screen"), (X::Navigate, C::FocusRight, "pane")];
    loop {
        let mut all = generic.clone();
        all.extend(own.iter().copied());
        all.push((X::Global, C::Help, "help"));
        all.push((X::Global, C::Quit, "quit"));
        let mut spans = vec![Span::raw(" ")];
        spans.extend(hints(app, &all));
        let line = Line::from(spans);
        if line.width() <= width_cols || (generic.pop().is_none() && own.pop().is_none()) {
            break line;
        }
    }
}

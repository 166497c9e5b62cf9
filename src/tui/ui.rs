//! Lays out the whole frame from `&App`: header, screen tabs, the active screen's component,
//! the footer with key hints, and the overlays (review, help) on top, plus the small drawing
//! helpers the components share. Below the minimum size a clear "terminal too small" screen
//! replaces the layout.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Wrap};
use ratatui::Frame;

use super::app::{App, Screen};
use super::widgets;

/// The smallest terminal the layout is designed for.
pub const MIN_WIDTH: u16 = 60;
pub const MIN_HEIGHT: u16 = 16;

pub fn draw(app: &App, frame: &mut Frame) {
    let area = frame.area();
    app.too_small.set(area.width < MIN_WIDTH || area.height < MIN_HEIGHT);
    if app.too_small.get() {
        too_small(app, frame, area);
        return;
    }
    let Some(screen) = app.active_screen() else { return };
    // Home and Compare draw their own frame; the run screens share the header and footer.
    if matches!(app.screen, Screen::Home | Screen::Compare) {
        screen.draw(app, frame, area);
        app.help.draw(app, frame, area);
        return;
    }
    let footer_h = widgets::footer::height(app, area.width);
    let [header, tabs, body, footer] =
        Layout::vertical([Constraint::Length(2), Constraint::Length(1), Constraint::Min(1), Constraint::Length(footer_h)]).areas(area);
    widgets::header::draw(app, frame, header);
    widgets::header::draw_tabs(app, frame, tabs);
    screen.draw(app, frame, body);
    widgets::footer::draw(app, frame, footer);
    app.review.draw(app, frame, body.union(footer));
    app.help.draw(app, frame, area);
    if app.quit_prompt {
        quit_prompt(app, frame, area);
    }
}

/// The question of `q` while the run goes on: its engine runs in a process of its own, so
/// quitting the viewer need not stop it.
fn quit_prompt(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let key = |k: &str| Span::styled(format!("{k:<11}"), t.accent());
    let lines = vec![
        Line::styled("The run is still going.", t.title()),
        Line::raw(""),
        Line::from(vec![key("l / Enter"), Span::raw("leave it running (`learnact attach` comes back)")]),
        Line::from(vec![key("s"), Span::raw("stop the run (`learnact resume` continues it)")]),
        Line::from(vec![key("Esc"), Span::raw("stay here")]),
    ];
    let rect = centered(area, 64, lines.len() as u16 + 2);
    frame.render_widget(Clear, rect);
    let block = Block::default().borders(Borders::ALL).border_style(t.overlay_border()).title(Line::styled(" Quit ", t.overlay_border()));
    frame.render_widget(Paragraph::new(lines).block(block).wrap(Wrap { trim: false }), rect);
}

fn too_small(app: &App, frame: &mut Frame, area: Rect) {
    let lines = vec![
        Line::styled("Terminal too small", app.theme.warning()),
        Line::from(format!("{}×{}, need at least {MIN_WIDTH}×{MIN_HEIGHT}", area.width, area.height)),
        Line::styled(if app.quit_prompt { "q leaves the run running, s stops it, Esc stays" } else { "Enlarge the window; q quits" }, app.theme.muted()),
    ];
    let h = (lines.len() as u16).min(area.height);
    let y = area.y + area.height.saturating_sub(h) / 2;
    frame.render_widget(Clear, area);
    frame.render_widget(Paragraph::new(lines).centered().wrap(Wrap { trim: true }), Rect { y, height: h, ..area });
}

/// A bordered block whose border shows focus.
pub fn pane_block<'a>(app: &App, title: impl Into<Line<'a>>, focused: bool) -> Block<'a> {
    Block::default().borders(Borders::ALL).border_style(app.theme.border(focused)).title(title.into().style(if focused {
        app.theme.title()
    } else {
        app.theme.muted()
    }))
}

/// Says on a bordered list's bottom border how many of its rows are out of view
/// (`↑ 2 above · ↓ 3 more`), right-aligned; nothing when all of them show.
pub fn hidden_rows_cue(app: &App, frame: &mut Frame, area: Rect, above: usize, below: usize) {
    let mut parts = Vec::new();
    if above > 0 {
        parts.push(format!("↑ {above} above"));
    }
    if below > 0 {
        parts.push(format!("↓ {below} more"));
    }
    if parts.is_empty() || area.width < 4 || area.height < 2 {
        return;
    }
    let cue = super::text::clip(&format!(" {} ", parts.join(" · ")), area.width as usize - 2);
    let w = super::text::width(&cue) as u16;
    let rect = Rect { x: area.right() - 1 - w, y: area.bottom() - 1, width: w, height: 1 };
    frame.render_widget(Paragraph::new(Line::styled(cue, app.theme.accent())), rect);
}

/// A centred rectangle of at most `w`×`h` inside `area`.
pub fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let w = w.min(area.width);
    let h = h.min(area.height);
    Rect { x: area.x + (area.width - w) / 2, y: area.y + (area.height - h) / 2, width: w, height: h }
}

/// "12.3k"
pub fn human_count(n: u64) -> String {
    match n {
        0..=999 => n.to_string(),
        1000..=999_999 => format!("{:.1}k", n as f64 / 1000.0),
        _ => format!("{:.2}M", n as f64 / 1_000_000.0),
    }
}

pub fn hms(secs: u64) -> String {
    format!("{:02}:{:02}:{:02}", secs / 3600, (secs / 60) % 60, secs % 60)
}

/// Key hint spans: "key desc · key desc".
pub fn hints(app: &App, items: &[super::screens::CommandInfo]) -> Vec<Span<'static>> {
    let mut spans = Vec::new();
    for (i, (ctx, cmd, label)) in items.iter().enumerate() {
        if i > 0 {
            spans.push(Span::styled(" · ", app.theme.muted()));
        }
        spans.push(Span::styled(app.keymap.hint(*ctx, *cmd), app.theme.accent()));
        spans.push(Span::raw(format!(" {label}")));
    }
    spans
}

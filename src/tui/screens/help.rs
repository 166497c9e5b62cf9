//! The help overlay, generated from the keymap: every context's bindings with their
//! descriptions, so it is always what the keys really do. What is on screen comes first (the
//! review overlay's keys, then the screen's own), and cues say when more lies below or above.

use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph};
use ratatui::Frame;

use crate::tui::app::App;
use crate::tui::keymap::{Command, Context, Key, Keymap};
use crate::tui::ui::centered;

#[derive(Default)]
pub struct HelpOverlay {
    pub visible: bool,
    pub scroll: usize,
    /// The furthest scroll the last draw allowed, so scrolling past the end is not counted
    /// (the way back up starts at once).
    max_scroll: std::cell::Cell<usize>,
}

impl HelpOverlay {
    /// A key while the overlay is open: it scrolls or closes it, nothing else.
    pub fn handle(&mut self, key: Key, keymap: &Keymap) {
        let max = self.max_scroll.get();
        match keymap.lookup(Context::Navigate, key) {
            Some(Command::Down) => self.scroll = (self.scroll + 1).min(max),
            Some(Command::Up) => self.scroll = self.scroll.min(max).saturating_sub(1),
            Some(Command::PageDown) => self.scroll = (self.scroll + 10).min(max),
            Some(Command::PageUp) => self.scroll = self.scroll.min(max).saturating_sub(10),
            Some(Command::Top) => self.scroll = 0,
            Some(Command::Bottom) => self.scroll = max,
            Some(Command::Quit) | Some(Command::Help) => self.visible = false,
            _ if keymap.lookup(Context::Input, key) == Some(Command::Cancel) => self.visible = false,
            _ => {}
        }
    }

    pub fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        if self.visible {
            draw_overlay(self, app, frame, area);
        }
    }
}

fn draw_overlay(o: &HelpOverlay, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let box_area = centered(area, 76, area.height.saturating_sub(2));
    frame.render_widget(Clear, box_area);
    let block = Block::default()
        .borders(Borders::ALL)
        .border_style(t.overlay_border())
        .title(Line::styled(format!(" Keys (from keymap.toml) · {} closes ", app.keymap.hint(Context::Input, Command::Cancel)), t.overlay_border()));
    let inner = block.inner(box_area);
    frame.render_widget(block, box_area);
    let mut lines = Vec::new();
    let here = app.active_screen().map(|s| s.context());
    let review = app.active_review().map(|_| Context::Review);
    let first: Vec<Context> = [review, here].into_iter().flatten().collect();
    let order = first.iter().copied().chain(Context::ALL.into_iter().filter(|c| !first.contains(c)));
    for ctx in order {
        let bindings = app.keymap.bindings(ctx);
        if bindings.is_empty() {
            continue;
        }
        lines.push(Line::styled(ctx.title(), t.title().add_modifier(Modifier::UNDERLINED)));
        for b in bindings {
            let keys: Vec<String> = b.keys.iter().map(|k| k.to_string()).collect();
            lines.push(Line::from(vec![Span::styled(format!("  {:<18}", keys.join(" ")), t.accent()), Span::raw(b.desc.clone())]));
        }
        lines.push(Line::raw(""));
    }
    let h = inner.height as usize;
    o.max_scroll.set(lines.len().saturating_sub(h));
    let scroll = o.scroll.min(lines.len().saturating_sub(h));
    let more = lines.len() > scroll + h;
    let total = lines.len();
    frame.render_widget(Paragraph::new(lines.into_iter().skip(scroll).take(h).collect::<Vec<_>>()), inner);
    if inner.height == 0 {
        return;
    }
    // Which way there is more, and where the view is ("↓ more below · lines 1–20 of 97"), on
    // the frame's border so that no line of help is covered.
    let mut cue = |more: &str, y: u16| {
        let text = format!(" {more} · lines {}–{} of {total} ", scroll + 1, (scroll + h).min(total));
        let w = crate::tui::text::width(&text) as u16;
        let mark = Rect { x: inner.right().saturating_sub(w + 1), y, width: w.min(inner.width), height: 1 };
        frame.render_widget(Paragraph::new(Line::styled(text, t.muted().add_modifier(Modifier::REVERSED))), mark);
    };
    if more {
        cue("↓ more below", inner.bottom());
    }
    if scroll > 0 {
        cue("↑ more above", inner.y.saturating_sub(1));
    }
}

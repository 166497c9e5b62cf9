//! The Library screen: the version history and the functions of the selected version on the
//! left; on the right the selected function as highlighted Python (with its description,
//! notes and usage example as comments) or its diff against an earlier version, unified or
//! side by side.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState, Paragraph};
use ratatui::Frame;

use crate::tui::app::{App, Pane, USAGE_ENTRY};
use crate::tui::diff::DiffPainter;
use crate::tui::library_text::{action_text, usage_text};
use crate::tui::ui::{clip, pane_block};

/// Below this width a side-by-side diff is unreadable; unified is used instead.
const SPLIT_MIN_WIDTH: u16 = 100;

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let left_w = if area.width >= 120 { 36 } else { 26 };
    let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
    app.last_panes.set((left, right));
    let Some(v) = app.viewed_version() else {
        let msg = "No library adopted yet. Functions appear here when the first candidate is adopted.";
        frame.render_widget(Paragraph::new(Line::styled(msg, t.muted())).block(pane_block(app, " Library ", true)), area);
        return;
    };
    let nv = app.run.versions.len();
    let hist_h = (nv as u16 + 2).min(left.height / 2).max(3);
    let [hist, funcs] = Layout::vertical([Constraint::Length(hist_h), Constraint::Min(3)]).areas(left);

    // Version history, newest last; the viewed one and the diff base are marked.
    let base = app.base_version();
    let items: Vec<ListItem> = app
        .run
        .versions
        .iter()
        .enumerate()
        .map(|(i, ver)| {
            let mark = if i == v {
                "▶"
            } else if Some(i) == base {
                "◆"
            } else {
                " "
            };
            let text = format!("{mark} v{} it{} c{} μ {:.2}", ver.version, ver.iteration, ver.candidate, ver.mu);
            let style = if i == v {
                t.title()
            } else if Some(i) == base {
                t.accent()
            } else {
                t.text()
            };
            ListItem::new(Line::styled(clip(&text, hist.width.saturating_sub(2) as usize), style))
        })
        .collect();
    let mut hs = ListState::default();
    hs.select(Some(v));
    frame.render_stateful_widget(List::new(items).block(pane_block(app, " Versions ", false)), hist, &mut hs);

    let lib = &app.run.versions[v].library;
    let entries = app.library_entries();
    let focused_left = app.pane == Pane::Left;
    let items: Vec<ListItem> = entries
        .iter()
        .map(|name| {
            let changed = base.map(|b| {
                let old = app.run.versions[b].library.get(name);
                let new = lib.get(name);
                match (old, new) {
                    (None, Some(_)) => "+",
                    (Some(_), None) => "−",
                    (Some(o), Some(n)) if o != n => "~",
                    _ => " ",
                }
            });
            let mark = if name == USAGE_ENTRY { " " } else { changed.unwrap_or(" ") };
            let style = match mark {
                "+" => t.success(),
                "−" => t.failure(),
                "~" => t.warning(),
                _ => t.text(),
            };
            ListItem::new(Line::from(vec![Span::styled(format!("{mark} "), style), Span::raw(name.clone())]))
        })
        .collect();
    let mut fs = ListState::default();
    fs.select(Some(app.views.function.min(entries.len().saturating_sub(1))));
    let list = List::new(items).highlight_style(if focused_left { t.selection() } else { t.selection_unfocused() }).block(pane_block(
        app,
        format!(" Functions v{} ", app.run.versions[v].version),
        focused_left,
    ));
    frame.render_stateful_widget(list, funcs, &mut fs);

    draw_detail(app, frame, right, v, &entries);
}

fn draw_detail(app: &App, frame: &mut Frame, area: Rect, v: usize, entries: &[String]) {
    let t = &app.theme;
    let focused = app.pane == Pane::Right;
    let Some(name) = entries.get(app.views.function.min(entries.len().saturating_sub(1))) else { return };
    let lib = &app.run.versions[v].library;
    if app.views.show_diff {
        let base = app.base_version();
        let base_label = base.map(|b| format!("v{}", app.run.versions[b].version)).unwrap_or_else(|| "nothing".into());
        let Some((doc, colors)) = app.library_diff() else { return };
        let split = app.views.split && area.width >= SPLIT_MIN_WIDTH;
        let mode = if split { "side by side" } else { "unified" };
        let title = format!(" {name}: {base_label} → v{} · {} · {mode} ", app.run.versions[v].version, doc.stat());
        let block = pane_block(app, title, focused);
        let inner = block.inner(area);
        frame.render_widget(block, area);
        if doc.is_empty() {
            frame.render_widget(Paragraph::new(Line::styled(format!("No change since {base_label}."), t.muted())), inner);
            return;
        }
        let total = doc.len(split);
        let h = inner.height as usize;
        let scroll = app.views.lib_scroll.min(total.saturating_sub(h));
        let painter = DiffPainter { doc: &doc, colors: Some(&colors), theme: t };
        let lines = if split { painter.side_by_side(scroll..scroll + h, inner.width) } else { painter.unified(scroll..scroll + h, inner.width) };
        frame.render_widget(Paragraph::new(lines), inner);
        return;
    }
    let text = if name == USAGE_ENTRY {
        usage_text(lib)
    } else {
        match lib.get(name) {
            Some(a) => action_text(a),
            None => format!("# `{name}` was removed in this version.\n"),
        }
    };
    let highlighted = app.highlighter.highlight(&text);
    let block = pane_block(app, format!(" {name} · v{} ", app.run.versions[v].version), focused);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let h = inner.height as usize;
    let total = highlighted.len();
    let scroll = app.views.lib_scroll.min(total.saturating_sub(h));
    let gw = total.max(1).to_string().len();
    let lines: Vec<Line> = highlighted
        .iter()
        .enumerate()
        .skip(scroll)
        .take(h)
        .map(|(i, spans)| {
            let mut out = vec![Span::styled(format!("{:>gw$} ", i + 1), t.gutter())];
            out.extend(spans.iter().map(|(s, text)| Span::styled(text.clone(), *s)));
            Line::from(out)
        })
        .collect();
    frame.render_widget(Paragraph::new(lines).style(t.text().remove_modifier(Modifier::BOLD)), inner);
}

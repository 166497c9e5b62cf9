//! The Library screen: the version history and the functions of the selected version on the
//! left; on the right the selected function as highlighted Python (with its description,
//! notes and usage example as comments) or its diff against an earlier version, unified or
//! side by side. The diff and the highlighting are computed in `prepare`, keyed by what they
//! were computed from, so scrolling and redrawing reuse them. `/` searches the functions of
//! the viewed version (name, code, description, notes, usage): matching entries are marked
//! and counted, and a jump selects one and scrolls its text to the first matching line.

use std::sync::Arc;

use crossterm::event::KeyEvent;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState, Paragraph};
use ratatui::Frame;

use super::{is_nav, scroll, step, CommandInfo, Component, Cx, Kept, Pane, Searchable};
use crate::run::names::candidate_letter;
use crate::tui::app::App;
use crate::tui::diff::{DiffColors, DiffDocument, DiffPainter, DiffRow};
use crate::tui::highlight::{Highlighter, StyledLine};
use crate::tui::keymap::{Command, Context};
use crate::tui::library_text::{action_text, usage_text};
use crate::tui::run_state::RunState;
use crate::tui::search::{contains, scroll_to, Search};
use crate::tui::text::clip;
use crate::tui::ui::pane_block;

pub const USAGE_ENTRY: &str = "(usage example)";

/// What a library diff was computed from: (viewed version, base version + 1 or 0, entry).
type DiffKey = (usize, usize, usize);
type CachedDiff = (DiffKey, Arc<DiffDocument>, Arc<DiffColors>);
/// Highlighted source and what it is of: (viewed version, entry).
type CachedSource = ((usize, usize), Arc<Vec<StyledLine>>);

pub struct LibraryScreen {
    /// Selected library version (index into `RunState::versions`); `None` = newest.
    pub version: Option<usize>,
    pub function: usize,
    pub show_diff: bool,
    pub split: bool,
    /// How many versions back the diff base is (1 = previous version).
    pub base_back: usize,
    pub scroll: usize,
    pub search: Search,
    /// A jump to a match is pending: the next draw scrolls the entry to its first matching line.
    seek_match: bool,
    /// The scroll position the last draw used, to go on from after a seek.
    drawn_scroll: std::cell::Cell<usize>,
    diff: Option<CachedDiff>,
    source: Option<CachedSource>,
    versions_list: Kept<ListState>,
    functions_list: Kept<ListState>,
    /// The detail pane's width at the last draw: side by side needs `SPLIT_MIN_WIDTH`.
    detail_width: std::cell::Cell<u16>,
}

impl Default for LibraryScreen {
    fn default() -> Self {
        LibraryScreen {
            version: None,
            function: 0,
            show_diff: false,
            split: false,
            base_back: 1,
            scroll: 0,
            search: Search::default(),
            seek_match: false,
            drawn_scroll: std::cell::Cell::new(0),
            diff: None,
            source: None,
            versions_list: Kept::default(),
            functions_list: Kept::default(),
            detail_width: std::cell::Cell::new(u16::MAX),
        }
    }
}

impl LibraryScreen {
    /// The library version being viewed (index), if there is one.
    pub fn viewed_version(&self, run: &RunState) -> Option<usize> {
        let n = run.versions.len();
        if n == 0 {
            None
        } else {
            Some(self.version.unwrap_or(n - 1).min(n - 1))
        }
    }

    /// The version the diff compares against.
    pub fn base_version(&self, run: &RunState) -> Option<usize> {
        let v = self.viewed_version(run)?;
        v.checked_sub(self.base_back.max(1))
    }

    /// Entries of the library list: each function, then the usage example.
    pub fn entries(&self, run: &RunState) -> Vec<String> {
        let Some(v) = self.viewed_version(run) else { return Vec::new() };
        let lib = &run.versions[v].library;
        let mut names: Vec<String> = lib.actions.iter().map(|a| a.name.clone()).collect();
        // Functions removed since the base version still get an entry so their deletion shows.
        if let Some(b) = self.base_version(run) {
            for a in &run.versions[b].library.actions {
                if !names.contains(&a.name) {
                    names.push(a.name.clone());
                }
            }
        }
        names.push(USAGE_ENTRY.into());
        names
    }

    fn diff_key(&self, run: &RunState) -> DiffKey {
        (self.viewed_version(run).unwrap_or(0), self.base_version(run).map(|b| b + 1).unwrap_or(0), self.function)
    }

    /// The text of entry `name` in version `i`.
    fn text_of(run: &RunState, i: usize, name: &str) -> String {
        let lib = &run.versions[i].library;
        if name == USAGE_ENTRY {
            usage_text(lib)
        } else {
            lib.get(name).map(action_text).unwrap_or_default()
        }
    }
}

impl LibraryScreen {
    /// Whether entry `name` of the viewed version matches the search.
    fn entry_matches(&self, run: &RunState, name: &str) -> bool {
        let Some(v) = self.viewed_version(run) else { return false };
        self.search.matches(name) || self.search.matches(&Self::text_of(run, v, name))
    }
}

impl Searchable for LibraryScreen {
    fn search_mut(&mut self) -> &mut Search {
        &mut self.search
    }

    fn jump_to_match(&mut self, cx: &mut Cx, dir: i64, inclusive: bool) {
        let entries = self.entries(cx.run);
        match self.search.find(self.function, entries.len(), dir, inclusive, |i| self.entry_matches(cx.run, &entries[i])) {
            Some(i) => {
                self.function = i;
                self.scroll = 0;
                self.seek_match = true;
            }
            None => *cx.status = Some(self.search.not_found("function of this version")),
        }
    }
}

impl Component for LibraryScreen {
    fn context(&self) -> Context {
        Context::Library
    }

    fn capture_key(&mut self, key: &KeyEvent, cx: &mut Cx) -> bool {
        self.search_key(key, cx)
    }

    fn search(&self) -> Option<&Search> {
        Some(&self.search)
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if self.search_command(cmd, cx) {
            return true;
        }
        let nversions = cx.run.versions.len();
        if std::mem::take(&mut self.seek_match) && *cx.pane == Pane::Right && is_nav(cmd) {
            self.scroll = self.drawn_scroll.get();
        }
        match (cmd, *cx.pane) {
            (c, Pane::Left) if is_nav(c) => {
                self.function = step(self.function, self.entries(cx.run).len(), c);
                self.scroll = 0;
            }
            (c @ (Command::ScrollUp | Command::ScrollDown), Pane::Right) => self.scroll = scroll(self.scroll, c),
            (c, Pane::Right) if is_nav(c) => self.scroll = scroll(self.scroll, c),
            (Command::ToggleDiff, _) => {
                self.show_diff = !self.show_diff;
                self.scroll = 0;
            }
            // Too narrow for two columns: say so rather than flip a state nothing shows.
            (Command::ToggleSplit, _) if !self.split && self.detail_width.get() < SPLIT_MIN_WIDTH => {
                *cx.status =
                    Some(format!("side by side needs {SPLIT_MIN_WIDTH} columns for the diff (it has {}); widen the terminal", self.detail_width.get()));
            }
            (Command::ToggleSplit, _) => {
                self.split = !self.split;
                self.show_diff = true;
            }
            (Command::PrevVersion | Command::NextVersion, _) if nversions > 0 => {
                let cur = self.version.unwrap_or(nversions - 1);
                let next = if cmd == Command::PrevVersion { cur.saturating_sub(1) } else { (cur + 1).min(nversions - 1) };
                self.version = if next == nversions - 1 { None } else { Some(next) };
                self.base_back = self.base_back.min(next.max(1));
                self.scroll = 0;
            }
            (Command::OlderBase, _) => {
                let cur = self.version.unwrap_or(nversions.saturating_sub(1));
                self.base_back = (self.base_back + 1).min(cur.max(1));
                self.show_diff = true;
            }
            (Command::NewerBase, _) => {
                self.base_back = self.base_back.saturating_sub(1).max(1);
                self.show_diff = true;
            }
            _ => return false,
        }
        true
    }

    fn commands(&self) -> Vec<CommandInfo> {
        vec![
            (Context::Library, Command::ToggleDiff, "diff"),
            (Context::Library, Command::ToggleSplit, "split"),
            (Context::Library, Command::PrevVersion, "version"),
            (Context::Library, Command::OlderBase, "base"),
            (Context::Library, Command::Search, "search"),
        ]
    }

    fn prepare(&mut self, run: &RunState, highlighter: &Highlighter) {
        let Some(v) = self.viewed_version(run) else { return };
        let entries = self.entries(run);
        let Some(name) = entries.get(self.function.min(entries.len().saturating_sub(1))) else { return };
        if self.show_diff {
            let key = self.diff_key(run);
            if self.diff.as_ref().is_some_and(|(k, _, _)| *k == key) {
                return;
            }
            let old = self.base_version(run).map(|b| Self::text_of(run, b, name)).unwrap_or_default();
            let doc = Arc::new(DiffDocument::new(&old, &Self::text_of(run, v, name), 3));
            let colors = Arc::new(DiffColors::new(&doc, highlighter));
            self.diff = Some((key, doc, colors));
        } else {
            let key = (v, self.function);
            if self.source.as_ref().is_some_and(|(k, _)| *k == key) {
                return;
            }
            let lib = &run.versions[v].library;
            let text = if name == USAGE_ENTRY {
                usage_text(lib)
            } else {
                match lib.get(name) {
                    Some(a) => action_text(a),
                    None => format!("# `{name}` was removed in this version.\n"),
                }
            };
            self.source = Some((key, highlighter.highlight(&text)));
        }
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_screen(self, app, frame, area);
    }
}

/// Below this width a side-by-side diff is unreadable; unified is used instead.
const SPLIT_MIN_WIDTH: u16 = 100;

fn draw_screen(s: &LibraryScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let left_w = if area.width >= 120 { 36 } else { 26 };
    let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
    app.last_panes.set((left, right));
    let Some(v) = s.viewed_version(&app.run) else {
        let msg = "No library adopted yet. Functions appear here when the first candidate is adopted.";
        frame.render_widget(Paragraph::new(Line::styled(msg, t.muted())).block(pane_block(app, " Library ", true)), area);
        return;
    };
    let nv = app.run.versions.len();
    let hist_h = (nv as u16 + 2).min(left.height / 2).max(3);
    let [hist, funcs] = Layout::vertical([Constraint::Length(hist_h), Constraint::Min(3)]).areas(left);

    // Version history, newest last; the viewed one and the diff base are marked.
    let base = s.base_version(&app.run);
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
            let edit = if ver.by_person.is_some() { "✎" } else { "" };
            let text = if ver.given {
                format!("{mark} v{} given", ver.version)
            } else {
                format!("{mark} v{} it{} {}{edit} {}", ver.version, ver.iteration, candidate_letter(ver.candidate), ver.mu_text())
            };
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
    let mut hs = s.versions_list.at(hist);
    hs.select(Some(v));
    frame.render_stateful_widget(List::new(items).block(pane_block(app, " Versions ", false)), hist, &mut *hs);

    let lib = &app.run.versions[v].library;
    let entries = s.entries(&app.run);
    let focused_left = app.pane == Pane::Left;
    let mut hits = 0;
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
            let hit = s.search.query.is_some() && s.entry_matches(&app.run, name);
            hits += usize::from(hit);
            let name_style = if hit { t.search_match() } else { t.text() };
            ListItem::new(Line::from(vec![Span::styled(format!("{mark} "), style), Span::styled(name.clone(), name_style)]))
        })
        .collect();
    let mut fs = s.functions_list.at(funcs);
    fs.select(Some(s.function.min(entries.len().saturating_sub(1))));
    let list = List::new(items).highlight_style(if focused_left { t.selection() } else { t.selection_unfocused() }).block(pane_block(
        app,
        format!(" Functions v{} ", app.run.versions[v].version),
        focused_left,
    ));
    frame.render_stateful_widget(list, funcs, &mut *fs);

    // The search's count goes with the text on the right, where the title has room for it.
    let found = s.search.title(hits, entries.len(), "entries").map(|f| format!("· {f} ")).unwrap_or_default();
    draw_detail(s, app, frame, right, v, &entries, &found);
}

fn draw_detail(s: &LibraryScreen, app: &App, frame: &mut Frame, area: Rect, v: usize, entries: &[String], found: &str) {
    let t = &app.theme;
    let focused = app.pane == Pane::Right;
    let Some(name) = entries.get(s.function.min(entries.len().saturating_sub(1))) else { return };
    s.detail_width.set(area.width);
    if s.show_diff {
        let base = s.base_version(&app.run);
        let base_label = base.map(|b| format!("v{}", app.run.versions[b].version)).unwrap_or_else(|| "nothing".into());
        let Some((doc, colors)) = s.diff.as_ref().filter(|(k, _, _)| *k == s.diff_key(&app.run)).map(|(_, d, c)| (d.clone(), c.clone())) else { return };
        let split = s.split && area.width >= SPLIT_MIN_WIDTH;
        let mode = if split { "side by side" } else { "unified" };
        let title = format!(" {name}: {base_label} → v{} · {} · {mode} {found}", app.run.versions[v].version, doc.stat());
        let block = pane_block(app, title, focused);
        let inner = block.inner(area);
        frame.render_widget(block, area);
        if doc.is_empty() {
            frame.render_widget(Paragraph::new(Line::styled(format!("No change since {base_label}."), t.muted())), inner);
            return;
        }
        let total = doc.len(split);
        let h = inner.height as usize;
        let seek = s.search.query.as_deref().filter(|_| s.seek_match).and_then(|q| {
            let row_has = |i: usize| matches!(&doc.rows[i], DiffRow::Line { text, .. } if contains(text, q));
            if split {
                doc.pairs.iter().position(|(l, r)| l.is_some_and(row_has) || r.is_some_and(row_has))
            } else {
                (0..doc.rows.len()).position(row_has)
            }
        });
        let scroll = seek.map(scroll_to).unwrap_or(s.scroll).min(total.saturating_sub(h));
        s.drawn_scroll.set(scroll);
        let painter = DiffPainter { doc: &doc, colors: Some(&colors), theme: t };
        let lines = if split { painter.side_by_side(scroll..scroll + h, inner.width) } else { painter.unified(scroll..scroll + h, inner.width) };
        frame.render_widget(Paragraph::new(lines), inner);
        return;
    }
    let Some(highlighted) = s.source.as_ref().filter(|(k, _)| *k == (v, s.function)).map(|(_, h)| h.clone()) else { return };
    let block = pane_block(app, format!(" {name} · v{} {found}", app.run.versions[v].version), focused);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let h = inner.height as usize;
    let total = highlighted.len();
    let seek = s
        .search
        .query
        .as_deref()
        .filter(|_| s.seek_match)
        .and_then(|q| highlighted.iter().position(|spans| contains(&spans.iter().map(|(_, text)| text.as_str()).collect::<String>(), q)));
    let scroll = seek.map(scroll_to).unwrap_or(s.scroll).min(total.saturating_sub(h));
    s.drawn_scroll.set(scroll);
    let lines = crate::tui::highlight::numbered(&highlighted, scroll, h, t.gutter());
    frame.render_widget(Paragraph::new(lines).style(t.text().remove_modifier(Modifier::BOLD)), inner);
}

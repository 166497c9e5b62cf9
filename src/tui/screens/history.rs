//! The History screen: the run's story in one list: phases, adopted versions, error cases,
//! review decisions (the person's and the automatic reviewer's), notices and problems. `/`
//! searches it: the matching entries are counted in the title and highlighted, and `n`/`N`
//! move the selection (and the list with it) from one to the next.

use crossterm::event::KeyEvent;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState};
use ratatui::Frame;

use super::{is_nav, step, CommandInfo, Component, Cx, Kept, Searchable};
use crate::tui::app::App;
use crate::tui::keymap::{Command, Context};
use crate::tui::run_state::HistoryKind;
use crate::tui::search::{highlight_matches, Search};
use crate::tui::text::clip;
use crate::tui::ui::{hidden_rows_cue, hms, pane_block};

#[derive(Default)]
pub struct HistoryScreen {
    pub selected: usize,
    pub search: Search,
    state: Kept<ListState>,
}

impl Searchable for HistoryScreen {
    fn search_mut(&mut self) -> &mut Search {
        &mut self.search
    }

    fn jump_to_match(&mut self, cx: &mut Cx, dir: i64, inclusive: bool) {
        let history = &cx.run.history;
        match self.search.find(self.selected, history.len(), dir, inclusive, |i| self.search.matches(&history[i].text)) {
            Some(i) => self.selected = i,
            None => *cx.status = Some(self.search.not_found("history entry")),
        }
    }
}

impl Component for HistoryScreen {
    fn context(&self) -> Context {
        Context::History
    }

    fn capture_key(&mut self, key: &KeyEvent, cx: &mut Cx) -> bool {
        self.search_key(key, cx)
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if self.search_command(cmd, cx) {
            return true;
        }
        if !is_nav(cmd) {
            return false;
        }
        self.selected = step(self.selected, cx.run.history.len(), cmd);
        true
    }

    fn commands(&self) -> Vec<CommandInfo> {
        vec![(Context::History, Command::Search, "search"), (Context::History, Command::NextMatch, "next")]
    }

    fn search(&self) -> Option<&Search> {
        Some(&self.search)
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_screen(self, app, frame, area);
    }
}

fn draw_screen(s: &HistoryScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    app.last_panes.set((area, area));
    let start = app.run.started_ms.unwrap_or(0);
    let width = area.width.saturating_sub(14) as usize;
    let query = s.search.query.as_deref();
    let mut hits = 0;
    let items: Vec<ListItem> = app
        .run
        .history
        .iter()
        .map(|h| {
            let style = match h.kind {
                HistoryKind::Phase => t.muted(),
                HistoryKind::Adopted => t.success(),
                HistoryKind::Decision => t.title(),
                HistoryKind::Discarded => t.warning(),
                HistoryKind::ErrorCase => t.failure(),
                HistoryKind::Notice => t.info(),
                HistoryKind::Problem => t.failure(),
                HistoryKind::Fork => t.title(),
            };
            hits += usize::from(s.search.matches(&h.text));
            let when = hms(h.time_ms.saturating_sub(start) / 1000);
            let mut spans = vec![Span::styled(format!("{when}  "), t.muted())];
            spans.extend(highlight_matches(&clip(&h.text, width), query, style, t.search_match()));
            ListItem::new(Line::from(spans))
        })
        .collect();
    let mut state = s.state.at(area);
    state.select((!app.run.history.is_empty()).then(|| s.selected.min(app.run.history.len() - 1)));
    let title = match s.search.title(hits, app.run.history.len(), "entries") {
        Some(found) => format!(" Run history · {found} "),
        None => " Run history ".to_string(),
    };
    let list = List::new(items).highlight_style(t.selection_unfocused()).block(pane_block(app, title, true));
    frame.render_stateful_widget(list, area, &mut *state);
    let above = state.offset().min(app.run.history.len());
    hidden_rows_cue(app, frame, area, above, app.run.history.len().saturating_sub(above + area.height.saturating_sub(2) as usize));
}

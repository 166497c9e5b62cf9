//! The History screen: the run's story in one list: phases, adopted versions, error cases,
//! review decisions (the person's and the automatic reviewer's), notices and problems.

use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState};
use ratatui::Frame;

use super::{is_nav, step, Component, Cx, Kept};
use crate::tui::app::App;
use crate::tui::keymap::{Command, Context};
use crate::tui::run_state::HistoryKind;
use crate::tui::text::clip;
use crate::tui::ui::{hms, pane_block};

#[derive(Default)]
pub struct HistoryScreen {
    pub selected: usize,
    state: Kept<ListState>,
}

impl Component for HistoryScreen {
    fn context(&self) -> Context {
        Context::Navigate
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if !is_nav(cmd) {
            return false;
        }
        self.selected = step(self.selected, cx.run.history.len(), cmd);
        true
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
            let when = hms(h.time_ms.saturating_sub(start) / 1000);
            ListItem::new(Line::from(vec![Span::styled(format!("{when}  "), t.muted()), Span::styled(clip(&h.text, width), style)]))
        })
        .collect();
    let mut state = s.state.at(area);
    state.select((!app.run.history.is_empty()).then(|| s.selected.min(app.run.history.len() - 1)));
    let list = List::new(items).highlight_style(t.selection_unfocused()).block(pane_block(app, " Run history ", true));
    frame.render_stateful_widget(list, area, &mut *state);
}

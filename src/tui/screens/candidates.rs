//! The Candidates screen: the K candidate libraries of every iteration with p_succ, p_stepacc
//! and μ, under the letters their reviews gave them; the adopted one marked, a rejected one
//! kept and marked, a person's edit marked; and a chart of the best μ per iteration.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Cell, Chart, Dataset, GraphType, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use super::{is_nav, step, Component, Cx, Kept};
use crate::tui::app::App;
use crate::tui::keymap::{Command, Context};
use crate::tui::run_state::kind_name;
use crate::tui::ui::pane_block;

#[derive(Default)]
pub struct CandidatesScreen {
    pub candidate: usize,
    state: Kept<TableState>,
}

impl Component for CandidatesScreen {
    fn context(&self) -> Context {
        Context::Navigate
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if !is_nav(cmd) {
            return false;
        }
        self.candidate = step(self.candidate, cx.run.candidates.len(), cmd);
        true
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_screen(self, app, frame, area);
    }
}

fn draw_screen(s: &CandidatesScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let wide = area.width >= 110;
    let (table_area, chart_area) = if wide {
        let [a, b] = Layout::horizontal([Constraint::Percentage(58), Constraint::Percentage(42)]).areas(area);
        (a, b)
    } else {
        let [a, b] = Layout::vertical([Constraint::Min(6), Constraint::Length(9)]).areas(area);
        (a, b)
    };
    app.last_panes.set((table_area, chart_area));
    let fmt = |x: Option<f64>| x.map(|v| format!("{v:.3}")).unwrap_or_else(|| "  -  ".into());
    let rows: Vec<Row> = app
        .run
        .candidates
        .iter()
        .map(|c| {
            let s = c.score;
            let mark = if c.adopted {
                Span::styled("★", t.warning())
            } else if c.rejected {
                Span::styled("✘", t.failure())
            } else {
                Span::raw(" ")
            };
            let style = if c.adopted {
                t.title()
            } else if c.rejected {
                t.muted()
            } else {
                t.text()
            };
            Row::new(vec![
                Cell::from(mark),
                Cell::from(c.iteration.to_string()),
                Cell::from(c.label()),
                Cell::from(kind_name(c.kind)),
                Cell::from(c.library.actions.len().to_string()),
                Cell::from(fmt(s.map(|s| s.p_succ))),
                Cell::from(fmt(s.map(|s| s.p_stepacc))),
                Cell::from(Span::styled(fmt(s.map(|s| s.mu)), style.add_modifier(Modifier::BOLD))),
            ])
            .style(style)
        })
        .collect();
    let widths = [
        Constraint::Length(1),
        Constraint::Length(4),
        Constraint::Length(5),
        Constraint::Length(9),
        Constraint::Length(5),
        Constraint::Length(7),
        Constraint::Length(9),
        Constraint::Length(6),
    ];
    let table = Table::new(rows, widths)
        .header(Row::new(vec!["", "it", "cand", "kind", "fns", "p_succ", "p_stepacc", "μ"]).style(t.muted().add_modifier(Modifier::BOLD)))
        .row_highlight_style(t.selection())
        .block(pane_block(app, " Candidates (★ adopted ✘ rejected ✎ edited ✚ rescued) ", true));
    let mut state = s.state.at(table_area);
    state.select((!app.run.candidates.is_empty()).then(|| s.candidate.min(app.run.candidates.len() - 1)));
    frame.render_stateful_widget(table, table_area, &mut *state);

    let best = app.run.best_mu_per_iteration();
    let block = pane_block(app, " Best μ per iteration ", false);
    if best.is_empty() {
        frame.render_widget(Paragraph::new(Line::styled("No scores yet.", t.muted())).block(block), chart_area);
        return;
    }
    let points: Vec<(f64, f64)> = best.iter().map(|(i, m)| (*i as f64, *m)).collect();
    let max_it = best.last().map(|(i, _)| *i).unwrap_or(1).max(1) as f64;
    let min_it = best.first().map(|(i, _)| *i).unwrap_or(0) as f64;
    let datasets = vec![
        Dataset::default().marker(Marker::Braille).graph_type(GraphType::Line).style(t.chart()).data(&points),
        Dataset::default().marker(Marker::Dot).graph_type(GraphType::Scatter).style(t.warning()).data(&points),
    ];
    let x_labels: Vec<Line> = vec![Line::from(format!("{}", min_it as u32)), Line::from(format!("{}", max_it as u32))];
    let chart = Chart::new(datasets)
        .block(block)
        .x_axis(Axis::default().title("iteration").style(t.muted()).bounds([min_it, max_it.max(min_it + 1.0)]).labels(x_labels))
        .y_axis(Axis::default().title("μ").style(t.muted()).bounds([0.0, 2.0]).labels(vec![Line::from("0"), Line::from("1"), Line::from("2")]));
    frame.render_widget(chart, chart_area);
}

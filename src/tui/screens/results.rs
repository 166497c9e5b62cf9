//! The Results screen: the test table per problem and the averages, laid out like the paper's
//! tables (success rate, progress rate, step accuracy), labelled with the model's exact name.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Cell, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use super::{is_nav, step, Component, Cx, Kept};
use crate::tui::app::App;
use crate::tui::keymap::{Command, Context};
use crate::tui::ui::pane_block;

#[derive(Default)]
pub struct ResultsScreen {
    pub selected: usize,
    state: Kept<TableState>,
}

impl Component for ResultsScreen {
    fn context(&self) -> Context {
        Context::Navigate
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if !is_nav(cmd) {
            return false;
        }
        self.selected = step(self.selected, cx.run.results.as_ref().map(|r| r.problems.len()).unwrap_or(0), cmd);
        true
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_screen(self, app, frame, area);
    }
}

/// The run's reviews in one line, when it had any: how many a person edited or rescued.
fn reviews_line(app: &App) -> Line<'static> {
    let tally = app.run.review_tally();
    if tally.asked == 0 {
        return Line::default();
    }
    Line::styled(format!(" reviews: {} ", tally.sentence()), app.theme.muted())
}

fn draw_screen(s: &ResultsScreen, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let Some(r) = &app.run.results else {
        let msg = match &app.run.status {
            crate::tui::run_state::RunStatus::Failed(e) => format!("The run failed before its test stage: {e}"),
            crate::tui::run_state::RunStatus::OverBudget(e) => format!("The run stopped before its test stage: {e}"),
            _ => "Results appear when the test stage has finished.".to_string(),
        };
        frame.render_widget(Paragraph::new(Line::styled(msg, t.muted())).block(pane_block(app, " Results ", true)), area);
        return;
    };
    let [summary, table_area] = Layout::vertical([Constraint::Length(6), Constraint::Min(3)]).areas(area);
    let pct = |x: f64| format!("{:.1}", x * 100.0);
    let summary_rows = vec![Row::new(vec![
        Cell::from(r.model.clone()),
        Cell::from(r.method.clone()),
        Cell::from(pct(r.success_rate)),
        Cell::from(pct(r.progress_rate)),
        Cell::from(pct(r.step_accuracy)),
    ])
    .style(t.title())];
    let summary_table =
        Table::new(summary_rows, [Constraint::Min(10), Constraint::Min(10), Constraint::Length(9), Constraint::Length(9), Constraint::Length(9)])
            .header(Row::new(vec!["model", "method", "success%", "progress%", "step acc%"]).style(t.muted().add_modifier(Modifier::BOLD)))
            .block(pane_block(app, format!(" Test results · {} · {} problems ", r.env, r.problems.len()), false).title_bottom(reviews_line(app)));
    frame.render_widget(summary_table, summary);

    let mut rows: Vec<Row> = r
        .problems
        .iter()
        .map(|p| {
            let acc = if p.steps == 0 { 0.0 } else { p.valid_steps as f64 / p.steps as f64 };
            let ok = if p.success { Span::styled("✔", t.success()) } else { Span::styled("✘", t.failure()) };
            Row::new(vec![
                Cell::from(p.problem.clone()),
                Cell::from(ok),
                Cell::from(pct(p.progress)),
                Cell::from(p.steps.to_string()),
                Cell::from(p.valid_steps.to_string()),
                Cell::from(pct(acc)),
            ])
        })
        .collect();
    let n = r.problems.len().max(1) as f64;
    let steps: u32 = r.problems.iter().map(|p| p.steps).sum();
    let valid: u32 = r.problems.iter().map(|p| p.valid_steps).sum();
    rows.push(
        Row::new(vec![
            Cell::from("average"),
            Cell::from(pct(r.success_rate)),
            Cell::from(pct(r.progress_rate)),
            Cell::from(format!("{:.1}", steps as f64 / n)),
            Cell::from(format!("{:.1}", valid as f64 / n)),
            Cell::from(pct(r.step_accuracy)),
        ])
        .style(t.title()),
    );
    let table = Table::new(
        rows,
        [Constraint::Min(12), Constraint::Length(8), Constraint::Length(9), Constraint::Length(6), Constraint::Length(6), Constraint::Length(9)],
    )
    .header(Row::new(vec!["problem", "success", "progress%", "steps", "valid", "step acc%"]).style(t.muted().add_modifier(Modifier::BOLD)))
    .row_highlight_style(t.selection())
    .block(pane_block(app, format!(" Per problem · {} ", r.model), true));
    let mut state = s.state.at(table_area);
    state.select(Some(s.selected.min(r.problems.len().saturating_sub(1))));
    frame.render_stateful_widget(table, table_area, &mut *state);
}

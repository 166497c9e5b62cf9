//! The Candidates screen: the K candidate libraries of every iteration with p_succ, p_stepacc
//! and μ, under the letters their reviews gave them; the adopted one marked, a rejected one
//! kept and marked, a person's edit marked; and a chart of the best μ per iteration. Enter on
//! a row opens that candidate: its functions, and its code or its diff against the current
//! library (the newest adopted version), until Esc. Rows the pane cannot hold are counted on
//! its border (`↑ 2 above · ↓ 3 more`), and the selection scrolls them into view.

use std::sync::Arc;

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Cell, Chart, Dataset, GraphType, Paragraph, Row, Table, TableState};
use ratatui::Frame;

use super::{is_nav, scroll, step, CommandInfo, Component, Cx, Kept};
use crate::run::names::proposal_name;
use crate::tui::app::App;
use crate::tui::diff::{DiffColors, DiffDocument, DiffPainter};
use crate::tui::highlight::{Highlighter, StyledLine};
use crate::tui::keymap::{Command, Context};
use crate::tui::library_text::library_text;
use crate::tui::run_state::{kind_name, Candidate, RunState};
use crate::tui::text::clip;
use crate::tui::ui::{hidden_rows_cue, pane_block};

/// Below this width a side-by-side diff is unreadable; unified is used instead.
const SPLIT_MIN_WIDTH: u16 = 100;

#[derive(Default)]
pub struct CandidatesScreen {
    pub candidate: usize,
    /// The candidate opened with Enter, shown instead of the table until Esc.
    pub open: Option<OpenCandidate>,
    state: Kept<TableState>,
}

/// An opened candidate: which one (by its identity, as the table may gain rows), what is
/// shown of it, and the texts computed for that in `prepare`.
pub struct OpenCandidate {
    pub iteration: u32,
    pub candidate: u32,
    /// The diff against the current library (else the candidate's code).
    pub show_diff: bool,
    pub split: bool,
    pub scroll: usize,
    prepared: Option<Prepared>,
}

/// What drawing an opened candidate needs, and what it was computed from.
struct Prepared {
    /// The candidate's library text and the current library's (version index, text).
    key: (String, Option<usize>, String),
    code: Arc<Vec<StyledLine>>,
    diff: Arc<DiffDocument>,
    colors: Arc<DiffColors>,
}

impl OpenCandidate {
    fn of<'a>(&self, run: &'a RunState) -> Option<&'a Candidate> {
        run.candidates.iter().find(|c| (c.iteration, c.candidate) == (self.iteration, self.candidate))
    }
}

impl Component for CandidatesScreen {
    fn context(&self) -> Context {
        Context::Candidates
    }

    fn handle(&mut self, cmd: Command, cx: &mut Cx) -> bool {
        if let Some(open) = &mut self.open {
            match cmd {
                Command::Back => self.open = None,
                Command::ToggleDiff => {
                    open.show_diff = !open.show_diff;
                    open.scroll = 0;
                }
                Command::ToggleSplit => {
                    open.split = !open.split;
                    open.show_diff = true;
                }
                c if is_nav(c) => open.scroll = scroll(open.scroll, c),
                _ => return false,
            }
            return true;
        }
        match cmd {
            Command::OpenCandidate => {
                let Some(c) = cx.run.candidates.get(self.candidate.min(cx.run.candidates.len().saturating_sub(1))) else {
                    *cx.status = Some("no candidate yet".into());
                    return true;
                };
                self.open = Some(OpenCandidate { iteration: c.iteration, candidate: c.candidate, show_diff: true, split: false, scroll: 0, prepared: None });
            }
            c if is_nav(c) => self.candidate = step(self.candidate, cx.run.candidates.len(), c),
            _ => return false,
        }
        true
    }

    fn commands(&self) -> Vec<CommandInfo> {
        match &self.open {
            Some(open) => vec![
                (Context::Candidates, Command::ToggleDiff, if open.show_diff { "code" } else { "diff" }),
                (Context::Candidates, Command::ToggleSplit, "split"),
                (Context::Candidates, Command::Back, "back"),
            ],
            None => vec![(Context::Candidates, Command::OpenCandidate, "open")],
        }
    }

    fn prepare(&mut self, run: &RunState, highlighter: &Highlighter) {
        let Some(open) = &mut self.open else { return };
        let Some(c) = open.of(run) else { return };
        let current = run.versions.len().checked_sub(1);
        let key = (library_text(&c.library), current, current.map(|v| library_text(&run.versions[v].library)).unwrap_or_default());
        if open.prepared.as_ref().is_some_and(|p| p.key == key) {
            return;
        }
        let diff = Arc::new(DiffDocument::new(&key.2, &key.0, 3));
        let colors = Arc::new(DiffColors::new(&diff, highlighter));
        open.prepared = Some(Prepared { code: highlighter.highlight(&key.0), diff, colors, key });
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        match &self.open {
            Some(open) => draw_open(open, app, frame, area),
            None => draw_screen(self, app, frame, area),
        }
    }
}

/// An opened candidate: its functions on the left (marked against the current library), its
/// code or diff on the right.
fn draw_open(open: &OpenCandidate, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let name = proposal_name(open.iteration, open.candidate);
    let (Some(c), Some(p)) = (open.of(&app.run), open.prepared.as_ref()) else {
        let block = pane_block(app, format!(" {name} "), true);
        frame.render_widget(Paragraph::new(Line::styled("This candidate is not in the run.", t.muted())).block(block), area);
        return;
    };
    let left_w = if area.width >= 120 { 36 } else { 30 };
    let [left, right] = Layout::horizontal([Constraint::Length(left_w), Constraint::Min(20)]).areas(area);
    app.last_panes.set((left, right));
    let current = app.run.current_library();
    let base_label = current.map(|v| format!("v{}", v.version)).unwrap_or_else(|| "no library yet".into());
    let mut lines = vec![
        Line::styled(clip(&format!("{} · {}", kind_name(c.kind), c.label()), left_w as usize - 2), t.title()),
        Line::styled(
            match c.score {
                Some(s) => format!("μ {:.3}", s.mu),
                None => "not scored".into(),
            },
            t.text(),
        ),
    ];
    if let Some(s) = c.score {
        lines.push(Line::styled(clip(&format!("p_succ {:.2} · p_stepacc {:.2}", s.p_succ, s.p_stepacc), left_w as usize - 2), t.muted()));
    }
    if c.unscored {
        lines.push(Line::styled("your edit, adopted unscored", t.muted()));
        if let Some(b) = c.score_before_edit {
            lines.push(Line::styled(clip(&format!("the proposal scored μ {:.3}", b.mu), left_w as usize - 2), t.muted()));
        }
    }
    let state = if c.adopted {
        "★ adopted"
    } else if c.rejected {
        "✘ rejected"
    } else {
        ""
    };
    if !state.is_empty() {
        lines.push(Line::styled(state, if c.adopted { t.warning() } else { t.failure() }));
    }
    lines.push(Line::raw(""));
    lines.push(Line::styled(format!("Functions (vs {base_label})"), t.muted()));
    for a in &c.library.actions {
        let (mark, style) = match current.and_then(|v| v.library.get(&a.name)) {
            None => ("+", t.success()),
            Some(old) if old != a => ("~", t.warning()),
            Some(_) => (" ", t.text()),
        };
        lines.push(Line::from(vec![Span::styled(format!("{mark} "), style), Span::raw(clip(&a.name, left_w as usize - 4))]));
    }
    for a in current.map(|v| v.library.actions.as_slice()).unwrap_or_default().iter().filter(|a| c.library.get(&a.name).is_none()) {
        lines.push(Line::from(vec![Span::styled("− ", t.failure()), Span::raw(clip(&a.name, left_w as usize - 4))]));
    }
    frame.render_widget(Paragraph::new(lines).block(pane_block(app, format!(" {name} "), false)), left);

    let split = open.split && right.width >= SPLIT_MIN_WIDTH;
    let title = if open.show_diff {
        let mode = if split { "side by side" } else { "unified" };
        format!(" diff against the current library ({base_label}) · {} · {mode} ", p.diff.stat())
    } else {
        format!(" code of {} ", c.label())
    };
    let block = pane_block(app, title, true);
    let inner = block.inner(right);
    frame.render_widget(block, right);
    let h = inner.height as usize;
    if open.show_diff {
        if p.diff.is_empty() {
            frame.render_widget(Paragraph::new(Line::styled(format!("The same as the current library ({base_label})."), t.muted())), inner);
            return;
        }
        let total = p.diff.len(split);
        let scroll = open.scroll.min(total.saturating_sub(h));
        let painter = DiffPainter { doc: &p.diff, colors: Some(&p.colors), theme: t };
        let lines = if split { painter.side_by_side(scroll..scroll + h, inner.width) } else { painter.unified(scroll..scroll + h, inner.width) };
        frame.render_widget(Paragraph::new(lines), inner);
        return;
    }
    let total = p.code.len();
    let scroll = open.scroll.min(total.saturating_sub(h));
    let lines = crate::tui::highlight::numbered(&p.code, scroll, h, t.gutter());
    frame.render_widget(Paragraph::new(lines).style(t.text().remove_modifier(Modifier::BOLD)), inner);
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
                Cell::from(Span::styled(if c.unscored { "not scored".into() } else { fmt(s.map(|s| s.mu)) }, style.add_modifier(Modifier::BOLD))),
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
        Constraint::Length(10),
    ];
    let table = Table::new(rows, widths)
        .header(Row::new(vec!["", "it", "cand", "kind", "fns", "p_succ", "p_stepacc", "μ"]).style(t.muted().add_modifier(Modifier::BOLD)))
        .row_highlight_style(t.selection())
        .block(pane_block(app, " Candidates (★ adopted ✘ rejected ✎ edited ✚ rescued) ", true));
    let mut state = s.state.at(table_area);
    state.select((!app.run.candidates.is_empty()).then(|| s.candidate.min(app.run.candidates.len() - 1)));
    frame.render_stateful_widget(table, table_area, &mut *state);
    // The rows the pane cannot hold: the table scrolls to the selection, the border says
    // how many are out of view on each side (inside the borders, below the header row).
    let shown = table_area.height.saturating_sub(3) as usize;
    let above = state.offset().min(app.run.candidates.len());
    let below = app.run.candidates.len().saturating_sub(above + shown);
    hidden_rows_cue(app, frame, table_area, above, below);

    let best = app.run.best_mu_per_iteration();
    // An iteration adopted without scoring has no point; the title says which.
    let unscored: Vec<String> = app.run.unscored_iterations().iter().map(u32::to_string).collect();
    let title = match unscored.len() {
        0 => " Best μ per iteration ".to_string(),
        1 => format!(" Best μ per iteration · iteration {} not scored ", unscored[0]),
        _ => format!(" Best μ per iteration · iterations {} not scored ", unscored.join(", ")),
    };
    let block = pane_block(app, title, false);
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

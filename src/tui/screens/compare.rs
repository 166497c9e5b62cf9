//! The Compare screen of `learnact compare`: two or more runs side by side. A component in the
//! gitui sense: it owns its view state (section, selections, diff pair), turns commands into
//! state changes, names the commands its footer shows, and draws itself from a
//! [`Comparison`] computed by `run::compare` (the same data the Markdown report prints).
//!
//! Sections (Tab / ⇧Tab): Problems (success and progress per test problem, ≠ where the runs
//! differ), Library (the final libraries as a diff of each run against A), Settings (only
//! those that differ), Iterations (best μ per iteration) and Usage (model calls, tokens and
//! cost per phase). At 140 columns and more, Problems and Library share the screen.

use std::sync::Arc;

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Cell, Paragraph, Row, Table, TableState, Wrap};
use ratatui::Frame;

use super::{CommandInfo, Component, Cx, Kept};
use crate::run::compare::{add_usage, phase_label, usage_cell, Comparison};
use crate::run::events::PhaseUsage;
use crate::tui::app::App;
use crate::tui::diff::{DiffColors, DiffDocument, DiffPainter};
use crate::tui::highlight::Highlighter;
use crate::tui::keymap::{Command, Context};
use crate::tui::library_text::library_text;
use crate::tui::run_state::RunState;
use crate::tui::text::{clip, width};
use crate::tui::ui::{hints, pane_block};

/// The parts of the comparison, in tab order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    Problems,
    Library,
    Settings,
    Iterations,
    Usage,
}

pub const SECTIONS: [Section; 5] = [Section::Problems, Section::Library, Section::Settings, Section::Iterations, Section::Usage];

impl Section {
    pub fn title(self) -> &'static str {
        match self {
            Section::Problems => "Problems",
            Section::Library => "Library",
            Section::Settings => "Settings",
            Section::Iterations => "Iterations",
            Section::Usage => "Usage",
        }
    }

    fn index(self) -> usize {
        SECTIONS.iter().position(|s| *s == self).unwrap_or(0)
    }
}

/// From this width Problems and Library are drawn side by side.
const WIDE: u16 = 140;

pub struct CompareScreen {
    pub comparison: Comparison,
    pub section: Section,
    /// Selected row (or, for the library, first visible diff row) per section.
    pub selected: [usize; 5],
    /// Which run the library diff compares with A (1 = B).
    pub pair: usize,
    pub split: bool,
    /// Show only the problems where the runs differ.
    pub only_differences: bool,
    /// A's library against each other run's, by run index (index 0 is A against itself).
    diffs: Vec<Arc<DiffDocument>>,
    /// Syntax colours of each diff, computed in `prepare` when the diff is first shown.
    colors: Vec<Option<Arc<DiffColors>>>,
    tables: [Kept<TableState>; 5],
}

impl CompareScreen {
    pub fn new(comparison: Comparison) -> CompareScreen {
        let base = comparison.runs.first().map(|r| library_text(&r.library)).unwrap_or_default();
        let diffs: Vec<Arc<DiffDocument>> = comparison.runs.iter().map(|r| Arc::new(DiffDocument::new(&base, &library_text(&r.library), 3))).collect();
        let colors = vec![None; diffs.len()];
        let pair = if comparison.runs.len() > 1 { 1 } else { 0 };
        CompareScreen {
            comparison,
            section: Section::Problems,
            selected: [0; 5],
            pair,
            split: false,
            only_differences: false,
            diffs,
            colors,
            tables: Default::default(),
        }
    }

    /// The problem rows shown (all, or only those that differ).
    fn problem_rows(&self) -> Vec<&crate::run::compare::ProblemRow> {
        self.comparison.problems.iter().filter(|p| !self.only_differences || p.differs).collect()
    }

    fn rows_in(&self, section: Section) -> usize {
        match section {
            Section::Problems => self.problem_rows().len(),
            Section::Library => self.diffs.get(self.pair).map(|d| d.len(self.split)).unwrap_or(0),
            Section::Settings => self.comparison.settings.len(),
            Section::Iterations => self.comparison.iterations.len(),
            Section::Usage => self.comparison.usage.len() + 1,
        }
    }

    /// Applies a command; false when the screen has no use for it.
    fn apply(&mut self, cmd: Command) -> bool {
        let i = self.section.index();
        let n = self.rows_in(self.section);
        let last = n.saturating_sub(1);
        let sel = &mut self.selected[i];
        match cmd {
            Command::NextScreen | Command::PrevScreen => {
                let d = if cmd == Command::NextScreen { 1 } else { SECTIONS.len() - 1 };
                self.section = SECTIONS[(i + d) % SECTIONS.len()];
            }
            Command::Up | Command::ScrollUp => *sel = sel.saturating_sub(1),
            Command::Down | Command::ScrollDown => *sel = (*sel + 1).min(last),
            Command::PageUp => *sel = sel.saturating_sub(10),
            Command::PageDown => *sel = (*sel + 10).min(last),
            Command::Top => *sel = 0,
            Command::Bottom => *sel = last,
            Command::OnlyDifferences => {
                self.only_differences = !self.only_differences;
                self.selected[Section::Problems.index()] = 0;
            }
            Command::ToggleSplit => {
                self.split = !self.split;
                self.selected[Section::Library.index()] = 0;
            }
            Command::NextPair | Command::PrevPair if self.comparison.runs.len() > 2 => {
                let others = self.comparison.runs.len() - 1;
                let k = self.pair - 1;
                self.pair = 1 + if cmd == Command::NextPair { (k + 1) % others } else { (k + others - 1) % others };
                self.selected[Section::Library.index()] = 0;
            }
            _ => return false,
        }
        true
    }

    /// The footer's key hints for this screen.
    fn hints(&self) -> Vec<CommandInfo> {
        let mut items = vec![(Context::Global, Command::NextScreen, "section"), (Context::Compare, Command::OnlyDifferences, "only ≠")];
        items.push((Context::Compare, Command::ToggleSplit, "split"));
        if self.comparison.runs.len() > 2 {
            items.push((Context::Compare, Command::NextPair, "next run"));
        }
        items.push((Context::Global, Command::Help, "help"));
        items.push((Context::Global, Command::Quit, "quit"));
        items
    }

    fn draw_screen(&self, app: &App, frame: &mut Frame, area: Rect) {
        let t = &app.theme;
        let c = &self.comparison;
        let legend_rows = c.runs.len().min(4) as u16;
        let notes: Vec<&String> = [&c.env_note, &c.problems_note].into_iter().flatten().collect();
        let note_h = if notes.is_empty() { 0 } else { (notes.len() as u16 * 2).min(area.height / 6).max(1) };
        let [header, legend, tabs, note, body, footer] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Length(legend_rows),
            Constraint::Length(1),
            Constraint::Length(note_h),
            Constraint::Min(1),
            Constraint::Length(1),
        ])
        .areas(area);

        let env = c.runs.first().map(|r| r.env.as_str()).unwrap_or("");
        let right = format!("≠ {} of {} problems differ ", c.differing_problems(), c.problems.len());
        let left = clip(&format!(" learnact · compare · {} runs · {env}", c.runs.len()), (area.width as usize).saturating_sub(width(&right) + 1));
        let pad = (area.width as usize).saturating_sub(width(&left) + width(&right));
        let base = t.header();
        let line = Line::from(vec![Span::styled(left, base.add_modifier(Modifier::BOLD)), Span::styled(" ".repeat(pad), base), Span::styled(right, base)]);
        frame.render_widget(Paragraph::new(line).style(base), header);

        let mut lines = Vec::new();
        for (i, r) in c.runs.iter().enumerate().take(legend_rows as usize) {
            if i + 1 == legend_rows as usize && c.runs.len() > legend_rows as usize {
                lines.push(Line::styled(format!(" … and {} more runs", c.runs.len() - i), t.muted()));
                break;
            }
            let rates = r
                .results
                .as_ref()
                .map(|x| if x.is_complete() { format!("{:.1}% / {:.1}%", 100.0 * x.success_rate, 100.0 * x.progress_rate) } else { "not scored".into() })
                .unwrap_or_else(|| "no results".into());
            let models =
                if r.agent_model == r.learner_model { r.agent_model.clone() } else { format!("agent {} · learner {}", r.agent_model, r.learner_model) };
            // The directory's name last: it is the longest and the first to be clipped.
            let text = format!("{} · {models} · {rates} · {} · {}", r.method, r.status(), r.name());
            lines.push(Line::from(vec![
                Span::styled(format!(" {:<2} ", r.letter), t.accent().add_modifier(Modifier::BOLD)),
                Span::raw(clip(&text, (area.width as usize).saturating_sub(4))),
            ]));
        }
        frame.render_widget(Paragraph::new(lines), legend);

        let mut spans = vec![Span::raw(" ")];
        for s in SECTIONS {
            let style = if s == self.section { t.tab_active() } else { Style::new().patch(t.muted()) };
            spans.push(Span::styled(s.title(), style));
            spans.push(Span::raw("  "));
        }
        frame.render_widget(Paragraph::new(Line::from(spans)), tabs);

        if note_h > 0 {
            let lines: Vec<Line> = notes.iter().map(|n| Line::styled(format!(" ⚠ {n}"), t.warning())).collect();
            frame.render_widget(Paragraph::new(lines).wrap(Wrap { trim: false }), note);
        }

        let wide = body.width >= WIDE && matches!(self.section, Section::Problems | Section::Library);
        if wide {
            let [l, r] = Layout::horizontal([Constraint::Percentage(45), Constraint::Percentage(55)]).areas(body);
            self.draw_problems(app, frame, l, self.section == Section::Problems);
            self.draw_library(app, frame, r, self.section == Section::Library);
        } else {
            match self.section {
                Section::Problems => self.draw_problems(app, frame, body, true),
                Section::Library => self.draw_library(app, frame, body, true),
                Section::Settings => self.draw_settings(app, frame, body),
                Section::Iterations => self.draw_iterations(app, frame, body),
                Section::Usage => self.draw_usage(app, frame, body),
            }
        }

        let mut spans = vec![Span::raw(" ")];
        spans.extend(hints(app, &self.hints()));
        frame.render_widget(Paragraph::new(Line::from(spans)), footer);
    }

    fn empty(&self, app: &App, frame: &mut Frame, area: Rect, title: &str, msg: &str, focused: bool) {
        frame.render_widget(
            Paragraph::new(Line::styled(msg.to_string(), app.theme.muted())).wrap(Wrap { trim: true }).block(pane_block(app, title.to_string(), focused)),
            area,
        );
    }

    /// The selected row of a section's table of `rows` rows (none when it lacks focus).
    fn selection(&self, section: Section, rows: usize, focused: bool) -> Option<usize> {
        (focused && rows > 0).then(|| self.selected[section.index()].min(rows - 1))
    }

    fn letters_header(&self, app: &App, first: &str, extra: &[&str]) -> Row<'static> {
        let mut cells = vec![first.to_string()];
        cells.extend(self.comparison.runs.iter().map(|r| r.letter.clone()));
        cells.extend(extra.iter().map(|s| s.to_string()));
        Row::new(cells).style(app.theme.muted().add_modifier(Modifier::BOLD))
    }

    fn draw_problems(&self, app: &App, frame: &mut Frame, area: Rect, focused: bool) {
        let t = &app.theme;
        let c = &self.comparison;
        let shown = self.problem_rows();
        let title =
            format!(" Test problems · {} · ≠ {} differ{} ", c.problems.len(), c.differing_problems(), if self.only_differences { " · only ≠" } else { "" });
        if shown.is_empty() {
            let msg = if c.problems.is_empty() { "No run has test results yet." } else { "The runs agree on every problem." };
            return self.empty(app, frame, area, &title, msg, focused);
        }
        let mut rows: Vec<Row> = shown
            .iter()
            .map(|p| {
                let mut cells = vec![Cell::from(p.problem.clone())];
                for r in &p.results {
                    cells.push(match r {
                        Some(r) => Cell::from(Line::from(vec![
                            if r.success { Span::styled("✔", t.success()) } else { Span::styled("✘", t.failure()) },
                            Span::raw(format!(" {:.2} {:>2}/{:<2}", r.progress, r.valid_steps, r.steps)),
                        ])),
                        None => Cell::from(Span::styled("–", t.muted())),
                    });
                }
                cells.push(if p.differs { Cell::from(Span::styled("≠", t.warning())) } else { Cell::from("") });
                Row::new(cells)
            })
            .collect();
        let n = rows.len();
        for (label, f) in [("success %", 0usize), ("progress %", 1)] {
            let mut cells = vec![Cell::from(label)];
            for r in &c.runs {
                cells.push(Cell::from(
                    r.results
                        .as_ref()
                        .filter(|x| x.is_complete())
                        .map(|x| format!("{:.1}", 100.0 * if f == 0 { x.success_rate } else { x.progress_rate }))
                        .unwrap_or_else(|| "–".into()),
                ));
            }
            cells.push(Cell::from(""));
            rows.push(Row::new(cells).style(t.title()));
        }
        let name_w = shown.iter().map(|p| width(&p.problem)).max().unwrap_or(0).clamp(10, 28) as u16;
        let mut widths = vec![Constraint::Length(name_w)];
        widths.extend(c.runs.iter().map(|_| Constraint::Length(13)));
        // The ≠ column takes the rest, so the runs' columns stay next to the names.
        widths.push(Constraint::Fill(1));
        let table = Table::new(rows, widths).header(self.letters_header(app, "problem", &[""])).block(pane_block(app, title, focused));
        render_table(app, frame, area, table, self.selection(Section::Problems, n, focused), &self.tables[0]);
    }

    fn draw_library(&self, app: &App, frame: &mut Frame, area: Rect, focused: bool) {
        let t = &app.theme;
        let c = &self.comparison;
        let Some(b) = c.runs.get(self.pair) else { return };
        let a = &c.runs[0];
        let doc = &self.diffs[self.pair];
        let more = if c.runs.len() > 2 { format!(" · {} next run", app.keymap.hint(Context::Compare, Command::NextPair)) } else { String::new() };
        let title = format!(" Library · A → {} · {}{more} ", b.letter, doc.stat());
        let empty_a = a.library.actions.is_empty() && a.library.policy.is_empty();
        let empty_b = b.library.actions.is_empty() && b.library.policy.is_empty();
        if doc.is_empty() {
            let msg = if empty_a { "Neither run learned actions." } else { "The final libraries are the same." };
            return self.empty(app, frame, area, &title, msg, focused);
        }
        let block = pane_block(app, title, focused);
        let inner = block.inner(area);
        frame.render_widget(block, area);
        let mut notes = Vec::new();
        for (r, empty) in [(a, empty_a), (b, empty_b)] {
            if empty {
                notes.push(Line::styled(format!("{} ({}) learned no actions.", r.letter, r.method), t.muted()));
            }
        }
        let [note_area, diff_area] = Layout::vertical([Constraint::Length(notes.len() as u16), Constraint::Min(0)]).areas(inner);
        frame.render_widget(Paragraph::new(notes), note_area);
        let colors = self.colors.get(self.pair).and_then(|c| c.as_deref());
        let painter = DiffPainter { doc, colors, theme: t };
        let h = diff_area.height as usize;
        let total = doc.len(self.split);
        let top = self.selected[Section::Library.index()].min(total.saturating_sub(h));
        let lines = if self.split { painter.side_by_side(top..top + h, diff_area.width) } else { painter.unified(top..top + h, diff_area.width) };
        frame.render_widget(Paragraph::new(lines), diff_area);
    }

    fn draw_settings(&self, app: &App, frame: &mut Frame, area: Rect) {
        let c = &self.comparison;
        let title = format!(" Settings that differ · {} ", c.settings.len());
        if c.settings.is_empty() {
            return self.empty(app, frame, area, &title, "The runs have the same settings (apart from their ids).", true);
        }
        let per_run = (area.width.saturating_sub(24) / c.runs.len().max(1) as u16).max(6) as usize;
        let rows: Vec<Row> = c
            .settings
            .iter()
            .map(|s| {
                let mut cells = vec![Cell::from(s.key.clone())];
                cells.extend(s.values.iter().map(|v| Cell::from(clip(v.as_deref().unwrap_or("–"), per_run.saturating_sub(1)))));
                Row::new(cells)
            })
            .collect();
        let mut widths = vec![Constraint::Length(22)];
        widths.extend(c.runs.iter().map(|_| Constraint::Fill(1)));
        let table = Table::new(rows, widths).header(self.letters_header(app, "setting", &[])).block(pane_block(app, title, true));
        render_table(app, frame, area, table, self.selection(Section::Settings, c.settings.len(), true), &self.tables[2]);
    }

    fn draw_iterations(&self, app: &App, frame: &mut Frame, area: Rect) {
        let t = &app.theme;
        let c = &self.comparison;
        let title = " Best μ per iteration (p_succ + p_stepacc) ";
        if c.iterations.is_empty() {
            return self.empty(app, frame, area, title, "No run scored learning iterations (only learnact scores candidates).", true);
        }
        let rows: Vec<Row> = c
            .iterations
            .iter()
            .map(|it| {
                let mut cells = vec![Cell::from(it.iteration.to_string())];
                cells.extend(it.points.iter().map(|p| match p {
                    Some(p) => match p.scores {
                        Some(s) => Cell::from(Line::from(vec![
                            Span::styled(format!("{:.3}", s.mu), t.title()),
                            Span::raw(format!(" ({:.2} + {:.2})", s.p_succ, s.p_stepacc)),
                        ])),
                        None => Cell::from(Span::styled("not scored", t.muted())),
                    },
                    None => Cell::from(Span::styled("–", t.muted())),
                }));
                Row::new(cells)
            })
            .collect();
        let mut widths = vec![Constraint::Length(10)];
        widths.extend(c.runs.iter().map(|_| Constraint::Length(20)));
        let table = Table::new(rows, widths).header(self.letters_header(app, "iteration", &[])).block(pane_block(app, title, true));
        render_table(app, frame, area, table, self.selection(Section::Iterations, c.iterations.len(), true), &self.tables[3]);
    }

    fn draw_usage(&self, app: &App, frame: &mut Frame, area: Rect) {
        let t = &app.theme;
        let c = &self.comparison;
        let title = " Model use per phase: calls · prompt + completion tokens · cost ";
        if c.usage.is_empty() {
            return self.empty(app, frame, area, title, "No run has recorded model use yet.", true);
        }
        let mut totals = vec![PhaseUsage::default(); c.runs.len()];
        let mut rows: Vec<Row> = c
            .usage
            .iter()
            .map(|u| {
                let mut cells = vec![Cell::from(phase_label(u.phase))];
                for (i, x) in u.usage.iter().enumerate() {
                    if let Some(x) = x {
                        add_usage(&mut totals[i], x);
                    }
                    cells.push(Cell::from(x.as_ref().map(usage_cell).unwrap_or_else(|| "–".into())));
                }
                Row::new(cells)
            })
            .collect();
        let mut cells = vec![Cell::from("total")];
        cells.extend(totals.iter().map(|x| Cell::from(usage_cell(x))));
        rows.push(Row::new(cells).style(t.title()));
        let mut widths = vec![Constraint::Length(9)];
        widths.extend(c.runs.iter().map(|_| Constraint::Fill(1)));
        let n = rows.len();
        let table = Table::new(rows, widths).header(self.letters_header(app, "phase", &[])).block(pane_block(app, title, true));
        render_table(app, frame, area, table, self.selection(Section::Usage, n, true), &self.tables[4]);
    }
}

/// A table with its selected row highlighted and kept in view (ratatui scrolls to it).
fn render_table(app: &App, frame: &mut Frame, area: Rect, table: Table, selected: Option<usize>, kept: &Kept<TableState>) {
    let mut state = kept.at(area);
    state.select(selected);
    let style = if selected.is_some() { app.theme.selection() } else { Style::new() };
    frame.render_stateful_widget(table.row_highlight_style(style), area, &mut *state);
}

impl Component for CompareScreen {
    fn context(&self) -> Context {
        Context::Compare
    }

    fn handle(&mut self, cmd: Command, _cx: &mut Cx) -> bool {
        self.apply(cmd)
    }

    fn commands(&self) -> Vec<CommandInfo> {
        self.hints()
    }

    fn prepare(&mut self, _run: &RunState, highlighter: &Highlighter) {
        if let (Some(slot @ None), Some(doc)) = (self.colors.get_mut(self.pair), self.diffs.get(self.pair)) {
            *slot = Some(Arc::new(DiffColors::new(doc, highlighter)));
        }
    }

    fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        self.draw_screen(app, frame, area);
    }
}

//! The review overlay: the proposal at the front of the queue with the failed case it answers,
//! the learner's reason, its kind, its diff against the current action space (re-diffed after
//! an edit) and its test case, plus the keys to accept, reject or edit it.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph};
use ratatui::Frame;

use crate::run::events::ProposalKind;
use crate::tui::app::{App, ReviewAccess};
use crate::tui::diff::{DiffColors, DiffPainter};
use crate::tui::keymap::{Command as C, Context as X};
use crate::tui::run_state::review_summary;
use crate::tui::ui::hints;
use crate::tui::widgets::episodes::wrap;

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let Some(r) = app.active_review() else { return };
    frame.render_widget(Clear, area);
    let title = format!(" Review {} of {} · {} ", 1, app.reviews.len(), review_summary(&r.request));
    let block = Block::default().borders(Borders::ALL).border_style(t.overlay_border()).title(Line::styled(title, t.overlay_border()));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let input_h = if app.note_input.is_some() { 1 } else { 0 };
    let [body, input_area, keys] = Layout::vertical([Constraint::Min(3), Constraint::Length(input_h), Constraint::Length(1)]).areas(inner);
    let width = body.width as usize;

    let mut lines: Vec<Line> = Vec::new();
    let kind = match r.request.kind {
        ProposalKind::Update => "Update: rewrites or adds functions",
        ProposalKind::Plan => "Plan: adds a note to a function's description",
        ProposalKind::Creation => "Creation: a new set of functions",
        ProposalKind::Incumbent => "Incumbent",
        ProposalKind::Forked => "Forked: the library given to `learnact fork`",
    };
    lines.push(Line::from(vec![Span::styled("Kind    ", t.muted()), Span::styled(kind.to_string(), t.title())]));
    if let Some(reason) = &r.request.reason {
        for (k, l) in wrap(reason, width.saturating_sub(8)).into_iter().enumerate() {
            let label = if k == 0 { "Reason  " } else { "        " };
            lines.push(Line::from(vec![Span::styled(label, t.muted()), Span::styled(l, t.text())]));
        }
    }
    if r.edited.is_some() {
        let undo = app.keymap.hint(X::Review, C::UndoEdit);
        lines.push(Line::styled(
            format!("✎ Edited and checked: the diff shows your version; accept sends it ({undo} drops the edit)."),
            t.info().add_modifier(Modifier::BOLD),
        ));
    }
    if let Some((_, why)) = &r.rejected_edit {
        let key = |c| app.keymap.hint(X::Review, c);
        let (edit, accept, reject) = (key(C::Edit), key(C::Accept), key(C::Reject));
        for l in wrap(&format!("✘ Edit refused: {why} Press {edit} to edit again, {accept} to accept the original, {reject} to reject."), width) {
            lines.push(Line::styled(l, t.failure().add_modifier(Modifier::BOLD)));
        }
    }
    lines.push(Line::raw(""));
    let what = if r.request.kind == ProposalKind::Plan { "note" } else { "code" };
    lines.push(Line::styled(format!("── Proposal vs current action space ({}, {what})", r.diff.stat()), t.accent().add_modifier(Modifier::BOLD)));
    if r.diff.is_empty() {
        lines.push(Line::styled("  (no change)", t.muted()));
    } else {
        let colors = DiffColors::new(&r.diff, &app.highlighter);
        let painter = DiffPainter { doc: &r.diff, colors: Some(&colors), theme: t };
        let split = app.review_split && width >= 100;
        let n = r.diff.len(split);
        lines.extend(if split { painter.side_by_side(0..n, body.width) } else { painter.unified(0..n, body.width) });
    }
    let mut section = |label: &str, text: &Option<String>| {
        if let Some(text) = text.as_ref().filter(|s| !s.trim().is_empty()) {
            lines.push(Line::raw(""));
            lines.push(Line::styled(format!("── {label}"), t.accent().add_modifier(Modifier::BOLD)));
            for l in wrap(text, width.saturating_sub(2)) {
                lines.push(Line::from(vec![Span::raw("  "), Span::styled(l, t.text())]));
            }
        }
    };
    section("Failed case", &r.request.failed_case);
    section("Test case", &r.request.test_case);
    let h = body.height as usize;
    let scroll = app.review_scroll.min(lines.len().saturating_sub(h));
    let more = lines.len() > scroll + h;
    let visible: Vec<Line> = lines.into_iter().skip(scroll).take(h).collect();
    frame.render_widget(Paragraph::new(visible), body);
    if more && body.height > 0 {
        let mark = Rect { x: body.right().saturating_sub(8), y: body.bottom() - 1, width: 8.min(body.width), height: 1 };
        frame.render_widget(Paragraph::new(Line::styled(" ↓ more ", t.muted().add_modifier(Modifier::REVERSED))), mark);
    }
    if let Some(note) = &app.note_input {
        let line = Line::from(vec![Span::styled("note> ", t.accent()), Span::raw(note.text.clone()), Span::styled("▏", t.accent())]);
        frame.render_widget(Paragraph::new(line), input_area);
    }
    // The overlay covers the footer, so its messages (a refused or late decision, a decision
    // taken elsewhere) are shown here instead of the keys until the next key.
    if let Some(msg) = &app.status {
        frame.render_widget(Paragraph::new(Line::styled(msg.clone(), t.info())), keys);
        return;
    }
    let watching = app.review_access == ReviewAccess::Watch;
    let mut items = if watching { vec![] } else { vec![(X::Review, C::Accept, "accept"), (X::Review, C::Reject, "reject"), (X::Review, C::Edit, "edit")] };
    if r.request.kind == ProposalKind::Plan && !watching {
        items.push((X::Review, C::EditNote, "note"));
    }
    if app.reviews.len() > 1 {
        items.push((X::Review, C::NextReview, "next"));
    }
    items.push((X::Review, C::ScrollDown, "scroll"));
    items.push((X::Review, C::Hide, "hide"));
    let mut line = hints(app, &items);
    if watching {
        line.insert(0, Span::styled("read-only: decided from a terminal attached with --review · ", t.muted()));
    }
    frame.render_widget(Paragraph::new(Line::from(line)), keys);
}

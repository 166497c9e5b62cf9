//! The review overlay: the queue of proposals waiting for the person, drawn over the screen
//! with the failed case each answers, the learner's reason, its kind, its diff against the
//! current action space (re-diffed after an edit) and its test case, plus the keys to accept,
//! reject or edit it. `A` accepts every remaining proposal of the iteration under review
//! after one question: this one now, and each later one of the same iteration as it arrives,
//! one decision per proposal as if the person had pressed `a` on each (a proposal that failed
//! its code check, or whose edit was refused, still waits for the person).
//!
//! A decision leaves `App::handle` as an effect: `Effect::Reply` for a review this process's
//! engine asked about (the runtime performs it with `App::send_reply`, which answers the
//! ticket through [`ReviewOverlay::send`]), `Effect::FileDecision` for one decided through a
//! followed run's directory. The history line is written at once; only the send happens
//! later, so tests can assert on the decision without a channel.

use std::collections::VecDeque;
use std::sync::Arc;

use crossterm::event::KeyEvent;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph};
use ratatui::Frame;
use tokio::sync::oneshot;

use super::Cx;
use crate::learn::review::{ReviewTicket, UNSCORED_ONLY_FOR_A_WINNER};
use crate::run::edit_seed::edit_seed;
use crate::run::events::{CheckFailed, Event, EventRecord, Library, ProposalKind, ReviewDecision, ReviewRequest};
use crate::run::names::proposal_name;
use crate::tui::app::{App, Effect, Validator};
use crate::tui::diff::{DiffColors, DiffDocument, DiffPainter};
use crate::tui::highlight::Highlighter;
use crate::tui::keymap::{Command, Command as C, Context, Context as X};
use crate::tui::library_text::{apply_edit, library_text};
use crate::tui::run_state::{decision_line, decision_text, review_summary, HistoryKind, RunState};
use crate::tui::text::{self, wrap};
use crate::tui::text_input::{InputOutcome, TextInput};
use crate::tui::ui::hints;
use crate::tui::widgets::footer::{message_lines, MESSAGE_LINES};

mod unscored;

/// Who answers the reviews this UI shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ReviewAccess {
    /// An engine in this process asks through tickets.
    #[default]
    Live,
    /// A followed run's waiting reviews are shown; this viewer cannot decide.
    Watch,
    /// A followed run's waiting reviews are shown and decided through the run directory.
    Decide,
}

/// A proposal waiting for the person, with the edit state of the overlay.
pub struct PendingReview {
    pub review: u64,
    pub request: ReviewRequest,
    reply: Option<oneshot::Sender<ReviewDecision>>,
    /// A validated edit; accepting sends it as `Edit { text }`.
    pub edited: Option<String>,
    /// The text of an edit that failed validation (seeds the next edit) and why it failed.
    pub rejected_edit: Option<(String, String)>,
    /// Current action space versus the proposal (or the edited proposal).
    pub diff: DiffDocument,
    /// The diff's syntax colours, computed in `prepare` (not while drawing).
    colors: Option<Arc<DiffColors>>,
}

impl PendingReview {
    fn new(review: u64, request: ReviewRequest, reply: Option<oneshot::Sender<ReviewDecision>>) -> PendingReview {
        let diff = DiffDocument::new(&library_text(&request.current), &library_text(&request.proposed), 3);
        let rejected_edit = request.edit_error.clone().map(|e| (String::new(), e));
        PendingReview { review, request, reply, edited: None, rejected_edit, diff, colors: None }
    }

    fn set_edit(&mut self, text: String) {
        let lib: Library = apply_edit(&self.request, &text);
        self.diff = DiffDocument::new(&library_text(&self.request.current), &library_text(&lib), 3);
        self.colors = None;
        self.edited = Some(text);
        self.rejected_edit = None;
    }

    fn undo_edit(&mut self) {
        self.edited = None;
        self.diff = DiffDocument::new(&library_text(&self.request.current), &library_text(&self.request.proposed), 3);
        self.colors = None;
    }
}

pub struct ReviewOverlay {
    pub queue: VecDeque<PendingReview>,
    pub visible: bool,
    pub scroll: usize,
    pub split: bool,
    /// The inline editor of a Plan note.
    pub note_input: Option<TextInput>,
    pub access: ReviewAccess,
    pub validate: Validator,
    /// Live decisions returned as `Effect::Reply`, until the runtime sends them: the ticket's
    /// channel and the history line to amend if the run had stopped.
    replies: Vec<(u64, oneshot::Sender<ReviewDecision>, usize)>,
    /// Reviews decided here and sent through the run directory, until the run takes them.
    sent: Vec<PendingReview>,
    /// The text of the last edit sent from here, to start from if the run refuses it.
    last_sent_edit: Option<String>,
    /// `A` asks first: (iteration, how many of its proposals are left).
    pub accept_all_prompt: Option<(u32, usize)>,
    /// Every proposal of this iteration is accepted as it arrives (the person said so).
    pub accepting_all: Option<u32>,
    /// `S` asks first: the review whose edit would be adopted without scoring.
    pub unscored_prompt: Option<u64>,
    /// What was just decided here, as the status says it: shown before the keys rather than
    /// instead of them, so that the next review does not come up without the keys that decide it.
    decided_notice: Option<String>,
}

impl ReviewOverlay {
    pub fn new(validate: Validator) -> ReviewOverlay {
        ReviewOverlay {
            queue: VecDeque::new(),
            visible: true,
            scroll: 0,
            split: false,
            note_input: None,
            access: ReviewAccess::Live,
            validate,
            replies: Vec::new(),
            sent: Vec::new(),
            last_sent_edit: None,
            accept_all_prompt: None,
            accepting_all: None,
            unscored_prompt: None,
            decided_notice: None,
        }
    }

    /// The review shown (front of the queue) when the overlay is visible.
    pub fn active(&self) -> Option<&PendingReview> {
        if self.visible {
            self.queue.front()
        } else {
            None
        }
    }

    fn enqueue(&mut self, r: PendingReview) {
        if self.queue.is_empty() {
            self.scroll = 0;
        }
        self.queue.push_back(r);
        self.visible = true;
    }

    /// A ticket from this process's engine.
    pub fn push_ticket(&mut self, ticket: ReviewTicket, cx: &mut Cx) {
        let ReviewTicket { review, request, reply } = ticket;
        self.enqueue(PendingReview::new(review, request, Some(reply)));
        self.accept_remaining(cx);
    }

    /// `A`: ask once whether to accept every proposal of this iteration that is left.
    fn ask_accept_all(&mut self, cx: &mut Cx) {
        let Some(front) = self.queue.front() else { return };
        let iteration = front.request.iteration;
        let waiting = self.queue.iter().filter(|r| r.request.iteration == iteration).map(|r| r.request.candidate).collect();
        self.accept_all_prompt = Some((iteration, cx.run.proposals_left(iteration, &waiting).max(1)));
    }

    /// The answer to `A`'s question: y (or Enter) accepts, n (or Esc) does nothing.
    fn answer_accept_all(&mut self, key: &KeyEvent, cx: &mut Cx) {
        use crossterm::event::KeyCode;
        let Some((iteration, _)) = self.accept_all_prompt else { return };
        match key.code {
            KeyCode::Char('y' | 'Y') | KeyCode::Enter => {
                self.accept_all_prompt = None;
                self.accepting_all = Some(iteration);
                self.accept_remaining(cx);
            }
            KeyCode::Char('n' | 'N') | KeyCode::Esc => {
                self.accept_all_prompt = None;
                *cx.status = Some("nothing was accepted".into());
            }
            _ => {}
        }
    }

    /// While every proposal of an iteration is being accepted: accept those of it that wait,
    /// as `a` would (an edit checked here is sent as the edit); a proposal that failed its
    /// check, or whose edit the run refused, is left to the person. A proposal of another
    /// iteration ends it.
    fn accept_remaining(&mut self, cx: &mut Cx) {
        let Some(iteration) = self.accepting_all else { return };
        if self.queue.iter().any(|r| r.request.iteration > iteration) {
            self.accepting_all = None;
            return;
        }
        let mut left_to_you = Vec::new();
        while let Some(pos) = self.queue.iter().position(|r| r.request.iteration == iteration && !left_to_you.contains(&r.review)) {
            let r = &self.queue[pos];
            let decision = match &r.edited {
                Some(text) => ReviewDecision::edit(text.clone()),
                None if r.request.failed_check.is_some() || r.rejected_edit.is_some() => {
                    left_to_you.push(r.review);
                    continue;
                }
                None => ReviewDecision::Accept,
            };
            if let Some(r) = self.queue.remove(pos) {
                self.queue.push_front(r);
            }
            self.decide_as(decision, cx, Some(iteration));
        }
        if let Some(r) = left_to_you.first().and_then(|id| self.queue.iter().position(|r| r.review == *id)).and_then(|pos| self.queue.remove(pos)) {
            let why = match r.request.failed_check.as_ref().map(|f| f.failed) {
                Some(CheckFailed::Code) => "failed its code check",
                Some(CheckFailed::Unreadable) => "is an answer that could not be read",
                Some(CheckFailed::NoteWithoutFunction) => "is a note on no function",
                None => "has an edit the run refused",
            };
            *cx.status = Some(format!(
                "{} {why}, so it waits for you; the other proposals of iteration {iteration} are accepted as they come",
                proposal_name(r.request.iteration, r.request.candidate)
            ));
            self.queue.push_front(r);
            self.visible = true;
        }
    }

    /// The engine's channel closed: tickets that can no longer be answered are dropped with it.
    pub fn engine_closed(&mut self) {
        self.queue.retain(|r| r.reply.as_ref().is_some_and(|s| !s.is_closed()));
    }

    /// Answer a ticket (`Effect::Reply`); a run that had stopped is noted in its history line.
    pub fn send(&mut self, review: u64, decision: ReviewDecision, run: &mut RunState) {
        let Some(pos) = self.replies.iter().position(|(r, _, _)| *r == review) else { return };
        let (_, tx, line) = self.replies.remove(pos);
        if tx.send(decision).is_err() {
            if let Some(h) = run.history.get_mut(line) {
                h.text.push_str(" — the run had already stopped");
            }
        }
    }

    /// Syntax colours for the review on show.
    pub fn prepare(&mut self, highlighter: &Highlighter) {
        if let Some(r) = self.queue.front_mut().filter(|r| r.colors.is_none() && !r.diff.is_empty()) {
            r.colors = Some(Arc::new(DiffColors::new(&r.diff, highlighter)));
        }
    }

    /// Keys for the inline note editor, which takes every key while open, and for the
    /// question of `A`.
    pub fn capture_key(&mut self, key: &KeyEvent, cx: &mut Cx) -> bool {
        if self.accept_all_prompt.is_some() {
            self.answer_accept_all(key, cx);
            return true;
        }
        if self.unscored_prompt.is_some() {
            // Asked about the review on show; one decided meanwhile takes its question along.
            if self.visible && self.queue.front().map(|r| r.review) == self.unscored_prompt {
                self.answer_unscored(key, cx);
                return true;
            }
            self.unscored_prompt = None;
        }
        let Some(input) = &mut self.note_input else { return false };
        match input.handle(key, cx.keymap) {
            InputOutcome::Confirmed => {
                let text = self.note_input.take().map(|i| i.text).unwrap_or_default();
                if let Some(review) = self.queue.front().map(|r| r.review) {
                    self.editor_done(review, Ok(text), cx);
                }
            }
            InputOutcome::Cancelled => self.note_input = None,
            _ => {}
        }
        true
    }

    pub fn handle(&mut self, cmd: Command, cx: &mut Cx) {
        let Some(front) = self.queue.front_mut() else { return };
        let deciding = matches!(cmd, Command::Accept | Command::AcceptAll | Command::AcceptUnscored | Command::Reject | Command::Edit | Command::EditNote);
        if deciding && front.reply.is_none() && self.access != ReviewAccess::Decide {
            *cx.status = Some(format!("read-only: attach with `learnact attach {}` to decide", super::dir_arg(cx.run_dir)));
            return;
        }
        match cmd {
            Command::Accept => {
                let decision = match &front.edited {
                    Some(text) => ReviewDecision::edit(text.clone()),
                    None if front.request.failed_check.is_some() => {
                        let (edit, reject) = (cx.keymap.hint(Context::Review, Command::Edit), cx.keymap.hint(Context::Review, Command::Reject));
                        let why = front.request.failed_check.as_ref().map_or("", |f| f.failed.short());
                        *cx.status =
                            Some(format!("there is nothing to accept as it is ({why}): press {edit} to edit it into shape, or {reject} to discard it"));
                        return;
                    }
                    None => ReviewDecision::Accept,
                };
                self.decide(decision, cx);
            }
            Command::AcceptAll => self.ask_accept_all(cx),
            Command::Reject => self.decide(ReviewDecision::Reject, cx),
            Command::AcceptUnscored => match (&front.edited, front.request.mu) {
                // Said first, done on a second S: it also ends learning.
                (Some(_), Some(_)) => self.ask_unscored(),
                (None, Some(_)) => {
                    *cx.status = Some(format!(
                        "edit the winner first ({}): only your checked edit can be adopted without scoring",
                        cx.keymap.hint(Context::Review, Command::Edit)
                    ))
                }
                (_, None) => *cx.status = Some(UNSCORED_ONLY_FOR_A_WINNER.into()),
            },
            Command::Edit => {
                let seed = front
                    .edited
                    .clone()
                    .or_else(|| front.rejected_edit.as_ref().map(|(t, _)| t.clone()).filter(|t| !t.is_empty()))
                    .unwrap_or_else(|| edit_seed(&front.request).text);
                cx.effects.push(Effect::OpenEditor { review: front.review, seed });
            }
            Command::EditNote => {
                if front.request.failed_check.is_some() {
                    // Its function is chosen on the seed's `function:` line, in the editor.
                    *cx.status = Some(format!("press {} to put this note on a function in your editor", cx.keymap.hint(Context::Review, Command::Edit)));
                } else if front.request.kind == ProposalKind::Plan {
                    let seed = front.edited.clone().unwrap_or_else(|| edit_seed(&front.request).text);
                    self.note_input = Some(TextInput::new(seed.trim()));
                } else {
                    *cx.status =
                        Some(format!("inline edit is for Plan notes; press {} to edit code in your editor", cx.keymap.hint(Context::Review, Command::Edit)));
                }
            }
            Command::UndoEdit => front.undo_edit(),
            Command::NextReview => {
                if let Some(r) = self.queue.pop_front() {
                    self.queue.push_back(r);
                }
                self.scroll = 0;
            }
            Command::ToggleSplit => self.split = !self.split,
            Command::Hide => self.visible = false,
            Command::ScrollDown => self.scroll += 1,
            Command::ScrollUp => self.scroll = self.scroll.saturating_sub(1),
            Command::PageDown => self.scroll += 10,
            Command::PageUp => self.scroll = self.scroll.saturating_sub(10),
            _ => {}
        }
    }

    /// Decide the front review: record it in the history and return the decision as an effect.
    fn decide(&mut self, decision: ReviewDecision, cx: &mut Cx) {
        self.decide_as(decision, cx, None);
    }

    /// `decide`, saying in the history when it was one of accepting all of an iteration.
    fn decide_as(&mut self, decision: ReviewDecision, cx: &mut Cx, all_of: Option<u32>) {
        let Some(mut r) = self.queue.pop_front() else { return };
        let summary = review_summary(&r.request);
        let stat = r.diff.stat();
        cx.run.decided_here.insert(r.review);
        let time = cx.now_ms.max(cx.run.last_event_ms);
        self.scroll = 0;
        // Filed while the followed run's engine is gone, the decision waits in the run
        // directory for `learnact resume`, which takes it before asking anyone.
        let later = r.reply.is_none() && cx.engine_gone;
        let who = match (later, all_of) {
            (true, _) => "you; taken when the run resumes".to_string(),
            (false, Some(i)) => format!("you, accepting all of iteration {i}"),
            (false, None) => "you".to_string(),
        };
        cx.run.push_history(time, HistoryKind::Decision, format!("{} {summary} ({stat}) ({who})", decision_line(&decision, &r.request)));
        let name = proposal_name(r.request.iteration, r.request.candidate);
        match r.reply.take() {
            Some(tx) => {
                self.replies.push((r.review, tx, cx.run.history.len() - 1));
                *cx.status = Some(format!("{} {name}", decision_line(&decision, &r.request)));
                self.decided_notice = cx.status.clone();
                cx.effects.push(Effect::Reply { review: r.review, decision });
            }
            None => {
                // From another terminal: the run takes it from its directory; until it does,
                // the review is kept in case the decision cannot be filed.
                if let ReviewDecision::Edit { text, .. } = &decision {
                    self.last_sent_edit = Some(text.clone());
                }
                *cx.status = Some(if later {
                    format!(
                        "{} {name}: taken when the run resumes (its engine is gone; the decision waits in the run directory)",
                        decision_line(&decision, &r.request)
                    )
                } else {
                    format!("{} {name}: sent to the run", decision_line(&decision, &r.request))
                });
                self.decided_notice = cx.status.clone();
                cx.effects.push(Effect::FileDecision { review: r.review, decision });
                self.sent.push(r);
            }
        }
    }

    /// Keeps the queue of a followed run's reviews in step with its log, and drops any review
    /// (live or followed) once the log says someone decided it.
    pub fn track(&mut self, record: &EventRecord, cx: &mut Cx) {
        match &record.event {
            Event::ReviewRequested { review, request } if self.access != ReviewAccess::Live => {
                let known = self.queue.iter().chain(&self.sent).any(|r| r.review == *review);
                let decided = cx.run.reviews.iter().any(|r| r.review == *review && r.decision.is_some());
                if known || decided {
                    return;
                }
                let mut pending = PendingReview::new(*review, request.clone(), None);
                if let (Some(why), Some(text)) = (&request.edit_error, self.last_sent_edit.take()) {
                    pending.rejected_edit = Some((text, why.clone()));
                }
                self.enqueue(pending);
                self.accept_remaining(cx);
            }
            Event::ReviewDecided { review, decision, reviewer } => {
                // This run's own UI answered, but a decision from another terminal had been
                // filed first: that one counts, and the history must say so.
                if self.access == ReviewAccess::Live && reviewer != "tui" && cx.run.decided_here.remove(review) {
                    let time = cx.now_ms.max(cx.run.last_event_ms);
                    let text =
                        format!("{}: {reviewer} had decided first ({}); your decision was not used", cx.run.review_name(*review), decision_text(decision));
                    cx.run.push_history(time, HistoryKind::Decision, text.clone());
                    *cx.status = Some(text);
                }
                self.sent.retain(|r| r.review != *review);
                if let Some(pos) = self.queue.iter().position(|r| r.review == *review) {
                    self.queue.remove(pos);
                    if pos == 0 {
                        self.scroll = 0;
                    }
                    *cx.status = Some(format!("{} was decided by {reviewer}: {}", cx.run.review_name(*review), decision_text(decision)));
                }
            }
            _ => {}
        }
    }

    /// What became of a decision filed in the run directory.
    pub fn decision_filed(&mut self, review: u64, outcome: Result<Option<String>, String>, cx: &mut Cx) {
        match outcome {
            Ok(None) => {}
            Ok(Some(first)) => {
                // Theirs counts; the log's decision event will say so in the history.
                cx.run.decided_here.remove(&review);
                self.sent.retain(|r| r.review != review);
                *cx.status = Some(format!("{} had already been decided by {first}; your decision was not used", cx.run.review_name(review)));
            }
            Err(e) => {
                cx.run.decided_here.remove(&review);
                if let Some(pos) = self.sent.iter().position(|r| r.review == review) {
                    let r = self.sent.remove(pos);
                    self.queue.push_front(r);
                    self.visible = true;
                }
                *cx.status = Some(format!("the decision could not be sent: {e}"));
            }
        }
    }

    /// The external editor (or the note field) returned: check the text and re-diff.
    pub fn editor_done(&mut self, review: u64, result: Result<String, String>, cx: &mut Cx) {
        let Some(r) = self.queue.iter_mut().find(|r| r.review == review) else { return };
        match result {
            Err(e) => *cx.status = Some(format!("editor: {e}")),
            Ok(text) => {
                let trimmed = text.trim_end().to_string() + if r.request.kind == ProposalKind::Plan { "" } else { "\n" };
                if trimmed.trim().is_empty() {
                    *cx.status = Some("the edit was empty; the proposal is unchanged".into());
                    return;
                }
                match (self.validate)(&r.request, &trimmed) {
                    Ok(()) => {
                        r.set_edit(trimmed);
                        let (accept, undo) = (cx.keymap.hint(Context::Review, Command::Accept), cx.keymap.hint(Context::Review, Command::UndoEdit));
                        // A winner was scored before the question: its edit may skip scoring.
                        let unscored = match r.request.mu {
                            Some(_) => {
                                format!(", {} to adopt it without scoring (which ends learning)", cx.keymap.hint(Context::Review, Command::AcceptUnscored))
                            }
                            None => String::new(),
                        };
                        *cx.status = Some(format!(
                            "edit checked: press {accept} to accept it (it is scored before it is adopted){unscored}, {undo} to go back to the proposal"
                        ));
                    }
                    Err(reason) => r.rejected_edit = Some((trimmed, reason)),
                }
                self.scroll = 0;
            }
        }
    }

    pub fn draw(&self, app: &App, frame: &mut Frame, area: Rect) {
        draw_overlay(self, app, frame, area);
    }
}

/// A reason as a sentence of its own: one line, ending with a full stop ("…, found newline"
/// must not run into the next sentence).
fn sentence(reason: &str) -> String {
    let one_line = reason.split_whitespace().collect::<Vec<_>>().join(" ");
    match one_line.chars().last() {
        Some('.' | '!' | '?') | None => one_line,
        Some(_) => format!("{one_line}."),
    }
}

fn draw_overlay(o: &ReviewOverlay, app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let Some(r) = o.active() else { return };
    frame.render_widget(Clear, area);
    let title = format!(" Review {} of {} · {} ", 1, o.queue.len(), review_summary(&r.request));
    let block = Block::default().borders(Borders::ALL).border_style(t.overlay_border()).title(Line::styled(title, t.overlay_border()));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let input_h = if o.note_input.is_some() { 1 } else { 0 };
    // The question of adopting an edit unscored takes the keys' place while it is asked.
    let question = o.unscored_question(app, inner.width);
    let key_lines = if question.is_empty() { key_lines(o, r, app, inner.width as usize) } else { Vec::new() };
    let keys_h = if question.is_empty() { key_lines.len() } else { question.len() } as u16;
    let [body, input_area, keys] = Layout::vertical([Constraint::Min(3), Constraint::Length(input_h), Constraint::Length(keys_h)]).areas(inner);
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
    if let Some(failed) = r.request.failed_check.as_ref().filter(|_| r.edited.is_none()) {
        let key = |c| app.keymap.hint(X::Review, c);
        let what = match (failed.failed, r.request.kind) {
            (CheckFailed::NoteWithoutFunction, ProposalKind::Plan) => "to choose the function it belongs to",
            (CheckFailed::NoteWithoutFunction, _) => "to write the function it is about",
            _ => "to edit it into shape",
        };
        let text = format!("⚠ {} Press {} {what} (checked, then scored), or {} to discard it.", sentence(&failed.sentence()), key(C::Edit), key(C::Reject));
        for l in wrap(&text, width) {
            lines.push(Line::styled(l, t.warning().add_modifier(Modifier::BOLD)));
        }
    }
    if r.edited.is_some() {
        let undo = app.keymap.hint(X::Review, C::UndoEdit);
        // Wrapped, not cut at the edge: what accept does with the edit and the key that
        // drops it come last.
        let text = format!("✎ Edited and checked: the diff shows your version; accept sends it to be scored and adopted ({undo} drops the edit).");
        for l in wrap(&text, width) {
            lines.push(Line::styled(l, t.info().add_modifier(Modifier::BOLD)));
        }
    }
    if let Some((_, why)) = &r.rejected_edit {
        let key = |c| app.keymap.hint(X::Review, c);
        let (edit, accept, reject) = (key(C::Edit), key(C::Accept), key(C::Reject));
        for l in wrap(&format!("✘ Edit refused: {} Press {edit} to edit again, {accept} to accept the original, {reject} to reject.", sentence(why)), width) {
            lines.push(Line::styled(l, t.failure().add_modifier(Modifier::BOLD)));
        }
    }
    lines.push(Line::raw(""));
    let what = if r.request.kind == ProposalKind::Plan { "note" } else { "code" };
    let failed_code = r.request.failed_check.as_ref().filter(|_| r.edited.is_none()).map(|f| f.code.clone());
    if let (Some(code), Some(failed)) = (&failed_code, &r.request.failed_check) {
        // Nothing passed the check, so there is no diff: the code is what there is to fix.
        let label = match failed.failed {
            CheckFailed::Code => "── The code that failed its check",
            _ => "── What an edit starts from",
        };
        lines.push(Line::styled(label, t.accent().add_modifier(Modifier::BOLD)));
        for l in code.lines() {
            lines.push(Line::from(vec![Span::raw("  "), Span::styled(l.to_string(), t.text())]));
        }
    } else {
        lines.push(Line::styled(format!("── Proposal vs current action space ({}, {what})", r.diff.stat()), t.accent().add_modifier(Modifier::BOLD)));
    }
    if failed_code.is_none() && r.diff.is_empty() {
        lines.push(Line::styled("  (no change)", t.muted()));
    } else if failed_code.is_none() {
        let painter = DiffPainter { doc: &r.diff, colors: r.colors.as_deref(), theme: t };
        let split = o.split && width >= 100;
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
    if let Some(failed) = &r.request.failed_check {
        section("The learner's last reply", &Some(failed.reply.clone()));
    }
    let h = body.height as usize;
    let scroll = o.scroll.min(lines.len().saturating_sub(h));
    let more = lines.len() > scroll + h;
    let visible: Vec<Line> = lines.into_iter().skip(scroll).take(h).collect();
    frame.render_widget(Paragraph::new(visible), body);
    if more && body.height > 0 {
        let mark = Rect { x: body.right().saturating_sub(8), y: body.bottom() - 1, width: 8.min(body.width), height: 1 };
        frame.render_widget(Paragraph::new(Line::styled(" ↓ more ", t.muted().add_modifier(Modifier::REVERSED))), mark);
    }
    if let Some(note) = &o.note_input {
        let line = Line::from(vec![Span::styled("note> ", t.accent()), Span::raw(note.text.clone()), Span::styled("▏", t.accent())]);
        frame.render_widget(Paragraph::new(line), input_area);
    }
    if question.is_empty() {
        frame.render_widget(Paragraph::new(key_lines), keys);
    } else {
        unscored::draw_question(question, app, frame, keys);
    }
}

/// The overlay's last lines: the question of accepting all, a message, or the keys (after the
/// confirmation of a decision made here). A message that does not fit takes a second line; a
/// confirmation before the keys takes the lines above them that it needs, whole.
fn key_lines(o: &ReviewOverlay, r: &PendingReview, app: &App, width: usize) -> Vec<Line<'static>> {
    let t = &app.theme;
    if let Some((iteration, n)) = o.accept_all_prompt {
        let what = if n == 1 { "the 1 remaining proposal".to_string() } else { format!("all {n} remaining proposals") };
        let question = format!("accept {what} of iteration {iteration}? y/n");
        return vec![Line::styled(question, t.warning().add_modifier(Modifier::BOLD))];
    }
    // The overlay covers the footer, so its messages (a refused or late decision, a decision
    // taken elsewhere) are shown here instead of the keys until the next key; the confirmation
    // of a decision made here goes before the keys instead.
    let notice = app.status.as_ref().filter(|msg| o.decided_notice.as_ref() == Some(*msg));
    if let Some(msg) = app.status.as_ref().filter(|_| notice.is_none()) {
        return message_lines(msg, width, MESSAGE_LINES).into_iter().map(|l| Line::styled(l, t.info())).collect();
    }
    let watching = o.access == ReviewAccess::Watch;
    let failed = r.request.failed_check.is_some() && r.edited.is_none();
    let mut items = if watching {
        vec![]
    } else if failed {
        let note = r.request.kind == ProposalKind::Plan && r.request.failed_check.as_ref().is_some_and(|f| f.failed == CheckFailed::NoteWithoutFunction);
        vec![(X::Review, C::Edit, if note { "put on a function" } else { "edit into shape" }), (X::Review, C::Reject, "discard")]
    } else {
        vec![(X::Review, C::Accept, "accept"), (X::Review, C::Reject, "reject"), (X::Review, C::Edit, "edit"), (X::Review, C::AcceptAll, "all")]
    };
    if r.request.kind == ProposalKind::Plan && !watching && !failed {
        items.push((X::Review, C::EditNote, "note"));
    }
    if r.edited.is_some() && r.request.mu.is_some() && !watching {
        items.push((X::Review, C::AcceptUnscored, "adopt unscored, ends learning"));
    }
    if o.queue.len() > 1 {
        items.push((X::Review, C::NextReview, "next"));
    }
    items.push((X::Review, C::ScrollDown, "scroll"));
    items.push((X::Review, C::Hide, "hide"));
    let mut line = hints(app, &items);
    if watching {
        line.insert(0, Span::styled("read-only: decided from `learnact attach` · ", t.muted()));
    }
    let Some(msg) = notice else { return vec![Line::from(line)] };
    let one = Line::from(line.clone());
    if text::width(msg) + 3 + one.width() <= width {
        line.insert(0, Span::styled(format!("{msg} · "), t.info()));
        return vec![Line::from(line)];
    }
    // All of it, on as many lines as it takes: cut to one, a confirmation that needs more
    // (a decision taken when the run resumes) would lose what it says of the decision.
    let mut lines: Vec<Line> = wrap(msg, width).into_iter().map(|l| Line::styled(l, t.info())).collect();
    lines.push(Line::from(line));
    lines
}

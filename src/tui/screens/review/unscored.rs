//! `S` on a checked edit of an iteration's winner: what adopting it without scoring does (it
//! becomes the action space with no μ, and learning ends) is said first, and only a second `S`
//! (or Enter) does it; Esc (or n) goes back to the review with the edit kept.

use crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;
use ratatui::Frame;

use super::ReviewOverlay;
use crate::learn::review::unscored_sentence;
use crate::run::events::ReviewDecision;
use crate::run::names::proposal_name;
use crate::tui::app::App;
use crate::tui::keymap::{Command, Context, Key};
use crate::tui::screens::Cx;
use crate::tui::text::wrap;

impl ReviewOverlay {
    /// `S` with a checked edit of a winner: ask first.
    pub(super) fn ask_unscored(&mut self) {
        self.unscored_prompt = self.queue.front().filter(|r| r.edited.is_some()).map(|r| r.review);
    }

    /// The answer to the question of `S`: `S` again or Enter adopts, Esc or n goes back.
    pub(super) fn answer_unscored(&mut self, key: &KeyEvent, cx: &mut Cx) {
        let Some(review) = self.unscored_prompt else { return };
        let again = cx.keymap.lookup(Context::Review, Key::from_event(key)) == Some(Command::AcceptUnscored);
        match key.code {
            _ if again => self.adopt_unscored(review, cx),
            KeyCode::Enter | KeyCode::Char('y' | 'Y') => self.adopt_unscored(review, cx),
            KeyCode::Esc | KeyCode::Char('n' | 'N') => {
                self.unscored_prompt = None;
                let accept = cx.keymap.hint(Context::Review, Command::Accept);
                *cx.status = Some(format!("nothing was adopted: your edit is kept, and {accept} sends it to be scored before it is adopted"));
            }
            _ => {}
        }
    }

    fn adopt_unscored(&mut self, review: u64, cx: &mut Cx) {
        self.unscored_prompt = None;
        let Some(text) = self.queue.front().filter(|r| r.review == review).and_then(|r| r.edited.clone()) else { return };
        self.decide(ReviewDecision::Edit { text, unscored: true }, cx);
    }

    /// The question's lines at `width`, when it is asked.
    pub(super) fn unscored_question(&self, app: &App, width: u16) -> Vec<String> {
        let Some(r) = self.unscored_prompt.and_then(|id| self.queue.front().filter(|r| r.review == id)) else { return Vec::new() };
        let key = app.keymap.hint(Context::Review, Command::AcceptUnscored);
        let name = proposal_name(r.request.iteration, r.request.candidate);
        let text = format!("{} Press {key} again or Enter to adopt it so, Esc to go back.", unscored_sentence(&name));
        wrap(&text, width as usize)
    }
}

/// Draws the question where the keys go.
pub(super) fn draw_question(lines: Vec<String>, app: &App, frame: &mut Frame, area: Rect) {
    let style = app.theme.warning().add_modifier(Modifier::BOLD);
    frame.render_widget(Paragraph::new(lines.into_iter().map(|l| Line::styled(l, style)).collect::<Vec<_>>()), area);
}

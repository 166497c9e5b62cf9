//! The `/` search that the Model log, History and Library screens share: the query being
//! typed (the footer shows it), the query in force, the jump to the next or previous matching
//! item (wrapping around), the count for the pane's title, and matches highlighted in drawn
//! text. Each screen says what its items are and what an item's text is; the rest is here, so
//! the three searches behave alike.

use crossterm::event::KeyEvent;
use ratatui::style::Style;
use ratatui::text::{Line, Span};

use super::keymap::{Command, Keymap};
use super::text_input::{InputOutcome, TextInput};

#[derive(Debug, Default)]
pub struct Search {
    /// The query in force (case-insensitive), if any.
    pub query: Option<String>,
    /// The field while it is being typed in.
    pub input: Option<TextInput>,
}

/// What a key or a command asks the screen to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SearchStep {
    /// Nothing to do beyond what the search did to itself (typing, clearing).
    Handled,
    /// Move the selection to a match: `dir` 1 forward, -1 back; `inclusive` accepts the item
    /// selected now (a new query).
    Jump { dir: i64, inclusive: bool },
    /// Not a search key or command.
    Ignored,
}

impl Search {
    /// A key while the field is open (it takes every key then).
    pub fn key(&mut self, key: &KeyEvent, keymap: &Keymap) -> SearchStep {
        let Some(input) = &mut self.input else { return SearchStep::Ignored };
        match input.handle(key, keymap) {
            InputOutcome::Confirmed => {
                let q = self.input.take().map(|i| i.text).unwrap_or_default();
                self.query = if q.trim().is_empty() { None } else { Some(q) };
                if self.query.is_some() {
                    return SearchStep::Jump { dir: 1, inclusive: true };
                }
            }
            InputOutcome::Cancelled => self.input = None,
            _ => {}
        }
        SearchStep::Handled
    }

    /// A command of the screen's keymap context: `/` opens the field, `n`/`N` jump, Esc clears.
    pub fn command(&mut self, cmd: Command) -> SearchStep {
        match cmd {
            Command::Search => self.input = Some(TextInput::new(self.query.as_deref().unwrap_or(""))),
            Command::NextMatch => return SearchStep::Jump { dir: 1, inclusive: false },
            Command::PrevMatch => return SearchStep::Jump { dir: -1, inclusive: false },
            Command::ClearSearch if self.query.is_some() => self.query = None,
            _ => return SearchStep::Ignored,
        }
        SearchStep::Handled
    }

    /// Whether `text` contains the query (false without one).
    pub fn matches(&self, text: &str) -> bool {
        self.query.as_deref().is_some_and(|q| contains(text, q))
    }

    /// The matching item a jump from `current` among `n` items lands on, if any matches.
    pub fn find(&self, current: usize, n: usize, dir: i64, inclusive: bool, is_match: impl Fn(usize) -> bool) -> Option<usize> {
        self.query.as_ref()?;
        let start = current.min(n.saturating_sub(1)) as i64;
        (0..n as i64).map(|k| if inclusive { k } else { k + 1 }).map(|off| (start + dir * off).rem_euclid(n.max(1) as i64) as usize).find(|&i| is_match(i))
    }

    /// The footer message when nothing matches: `no model call contains “zebra”`.
    pub fn not_found(&self, what: &str) -> String {
        format!("no {what} contains “{}”", self.query.as_deref().unwrap_or(""))
    }

    /// The pane title's part for the query: `/zebra: 2 of 3 calls`.
    pub fn title(&self, hits: usize, total: usize, noun: &str) -> Option<String> {
        self.query.as_ref().map(|q| format!("/{q}: {hits} of {total} {noun}"))
    }
}

/// Case-insensitive `contains`.
pub fn contains(text: &str, query: &str) -> bool {
    text.to_lowercase().contains(&query.to_lowercase())
}

/// `text` as spans with every case-insensitive occurrence of `query` in the `hit` style.
pub fn highlight_matches(text: &str, query: Option<&str>, base: Style, hit: Style) -> Vec<Span<'static>> {
    let Some(q) = query.filter(|q| !q.is_empty()) else { return vec![Span::styled(text.to_string(), base)] };
    let lower = text.to_lowercase();
    let ql = q.to_lowercase();
    // Lowercasing can change byte lengths outside ASCII; then the line is not highlighted.
    if lower.len() != text.len() {
        return vec![Span::styled(text.to_string(), base)];
    }
    let mut spans = Vec::new();
    let mut at = 0;
    while let Some(pos) = lower[at..].find(&ql) {
        let s = at + pos;
        if s > at {
            spans.push(Span::styled(text[at..s].to_string(), base));
        }
        spans.push(Span::styled(text[s..s + ql.len()].to_string(), hit));
        at = s + ql.len();
    }
    if at < text.len() {
        spans.push(Span::styled(text[at..].to_string(), base));
    }
    spans
}

/// The first drawn line that contains `query` (case-insensitive).
pub fn first_line_with(lines: &[Line], query: &str) -> Option<usize> {
    lines.iter().position(|l| contains(&l.spans.iter().map(|s| s.content.as_ref()).collect::<String>(), query))
}

/// Where to scroll so that line `at` shows with two lines of context above it.
pub fn scroll_to(at: usize) -> usize {
    at.saturating_sub(2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(q: &str) -> Search {
        Search { query: Some(q.into()), input: None }
    }

    #[test]
    fn jumps_wrap_around_and_a_new_query_may_stay_put() {
        let items = ["alpha", "zebra one", "beta", "Zebra two"];
        let s = with("zebra");
        let hit = |i: usize| s.matches(items[i]);
        assert_eq!(s.find(1, 4, 1, true, hit), Some(1));
        assert_eq!(s.find(1, 4, 1, false, hit), Some(3), "case does not matter");
        assert_eq!(s.find(3, 4, 1, false, hit), Some(1), "past the end it wraps");
        assert_eq!(s.find(1, 4, -1, false, hit), Some(3), "and before the start");
        assert_eq!(with("gamma").find(0, 4, 1, true, |i| with("gamma").matches(items[i])), None);
        assert_eq!(Search::default().find(0, 4, 1, true, |_| true), None, "no query, no jump");
        assert_eq!(s.title(2, 4, "entries").as_deref(), Some("/zebra: 2 of 4 entries"));
    }

    #[test]
    fn typing_confirms_into_a_jump_and_an_empty_query_clears() {
        use crossterm::event::{KeyCode, KeyModifiers};
        let keymap = Keymap::default();
        let press = |c| KeyEvent::new(c, KeyModifiers::NONE);
        let mut s = Search::default();
        assert_eq!(s.key(&press(KeyCode::Char('x')), &keymap), SearchStep::Ignored, "closed, it takes nothing");
        assert_eq!(s.command(Command::Search), SearchStep::Handled);
        for c in "cab".chars() {
            assert_eq!(s.key(&press(KeyCode::Char(c)), &keymap), SearchStep::Handled);
        }
        assert_eq!(s.key(&press(KeyCode::Enter), &keymap), SearchStep::Jump { dir: 1, inclusive: true });
        assert_eq!(s.query.as_deref(), Some("cab"));
        s.command(Command::Search);
        s.key(&KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL), &keymap);
        assert_eq!(s.key(&press(KeyCode::Enter), &keymap), SearchStep::Handled);
        assert_eq!(s.query, None);
        assert_eq!(s.command(Command::ClearSearch), SearchStep::Ignored, "Esc without a query is left to the screen");
    }
}

//! A one-line text field (search query, a model name, a Plan note): the text, a cursor, and
//! the few editing keys that work in every terminal.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::keymap::{Command, Context, Key, Keymap};

#[derive(Debug, Clone, Default, PartialEq)]
pub struct TextInput {
    pub text: String,
    /// Cursor position in characters.
    pub cursor: usize,
}

/// What a key did to the field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputOutcome {
    Edited,
    Confirmed,
    Cancelled,
    Ignored,
}

impl TextInput {
    pub fn new(text: &str) -> TextInput {
        TextInput { text: text.to_string(), cursor: text.chars().count() }
    }

    fn byte_at(&self, char_idx: usize) -> usize {
        self.text.char_indices().nth(char_idx).map(|(b, _)| b).unwrap_or(self.text.len())
    }

    /// Applies one key. Confirming and cancelling use the `[input]` keys of the keymap; the
    /// editing keys are fixed.
    pub fn handle(&mut self, key: &KeyEvent, keymap: &Keymap) -> InputOutcome {
        match keymap.lookup(Context::Input, Key::from_event(key)) {
            Some(Command::Confirm) => return InputOutcome::Confirmed,
            Some(Command::Cancel) => return InputOutcome::Cancelled,
            _ => {}
        }
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        match key.code {
            KeyCode::Char('u') if ctrl => {
                self.text.clear();
                self.cursor = 0;
                InputOutcome::Edited
            }
            KeyCode::Char(c) if !ctrl => {
                let b = self.byte_at(self.cursor);
                self.text.insert(b, c);
                self.cursor += 1;
                InputOutcome::Edited
            }
            KeyCode::Backspace if self.cursor > 0 => {
                self.cursor -= 1;
                let b = self.byte_at(self.cursor);
                self.text.remove(b);
                InputOutcome::Edited
            }
            KeyCode::Delete if self.cursor < self.text.chars().count() => {
                let b = self.byte_at(self.cursor);
                self.text.remove(b);
                InputOutcome::Edited
            }
            KeyCode::Left => {
                self.cursor = self.cursor.saturating_sub(1);
                InputOutcome::Edited
            }
            KeyCode::Right => {
                self.cursor = (self.cursor + 1).min(self.text.chars().count());
                InputOutcome::Edited
            }
            KeyCode::Home => {
                self.cursor = 0;
                InputOutcome::Edited
            }
            KeyCode::End => {
                self.cursor = self.text.chars().count();
                InputOutcome::Edited
            }
            _ => InputOutcome::Ignored,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn press(code: KeyCode, mods: KeyModifiers) -> KeyEvent {
        KeyEvent::new(code, mods)
    }

    #[test]
    fn confirm_and_cancel_follow_the_input_keys_of_the_keymap() {
        let builtin = Keymap::default();
        let mut input = TextInput::new("ab");
        assert_eq!(input.handle(&press(KeyCode::Enter, KeyModifiers::NONE), &builtin), InputOutcome::Confirmed);
        assert_eq!(input.handle(&press(KeyCode::Esc, KeyModifiers::NONE), &builtin), InputOutcome::Cancelled);
        let mut warnings = Vec::new();
        let rebound = Keymap::load(Some("[input]\nconfirm = [\"ctrl-s\"]\ncancel = [\"ctrl-g\"]\n"), &mut warnings);
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(input.handle(&press(KeyCode::Enter, KeyModifiers::NONE), &rebound), InputOutcome::Ignored);
        assert_eq!(input.handle(&press(KeyCode::Char('s'), KeyModifiers::CONTROL), &rebound), InputOutcome::Confirmed);
        assert_eq!(input.handle(&press(KeyCode::Char('g'), KeyModifiers::CONTROL), &rebound), InputOutcome::Cancelled);
        assert_eq!(input.handle(&press(KeyCode::Esc, KeyModifiers::NONE), &rebound), InputOutcome::Ignored);
        assert_eq!(input.text, "ab");
    }
}

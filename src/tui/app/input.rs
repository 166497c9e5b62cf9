//! How the person's keys and mouse reach the UI: the quit question, the too-small screen,
//! text fields first, then help, the review overlay, the screen in view and the global keys.

use crossterm::event::{KeyEvent, MouseEvent, MouseEventKind};
use ratatui::layout::Position;

use super::{App, Effect, Pane, Screen, RUN_SCREENS};
use crate::tui::keymap::{Command, Context, Key};
use crate::tui::run_state::RunStatus;
use crate::tui::screens::switch;

impl App {
    pub(super) fn on_key(&mut self, key: KeyEvent, effects: &mut Vec<Effect>) {
        self.status = None;
        if self.quit_prompt {
            return self.answer_quit_prompt(&key, effects);
        }
        if self.too_small.get() {
            // The screen says only "q quits": nothing may happen unseen behind it.
            match self.keymap.lookup(Context::Global, Key::from_event(&key)) {
                Some(Command::Quit) => self.quit(effects),
                Some(Command::Help) => self.help.visible = !self.help.visible,
                _ => {}
            }
            return;
        }
        {
            // Text fields take every key first.
            let (active, review, mut cx) = self.parts(effects);
            if review.capture_key(&key, &mut cx) || active.is_some_and(|s| s.capture_key(&key, &mut cx)) {
                return;
            }
        }
        let k = Key::from_event(&key);
        if self.help.visible {
            return self.help.handle(k, &self.keymap);
        }
        let global = self.keymap.lookup(Context::Global, k);
        if self.screen == Screen::Compare {
            match self.keymap.lookup(Context::Compare, k) {
                Some(Command::Quit) => self.quit(effects),
                Some(Command::Help) => self.help.visible = true,
                Some(cmd) => self.screen_command(cmd, effects),
                None => {}
            }
            return;
        }
        if self.review.active().is_some() {
            match (self.keymap.lookup(Context::Review, k), global) {
                (Some(cmd), _) => {
                    let (_, review, mut cx) = self.parts(effects);
                    review.handle(cmd, &mut cx);
                }
                // Help and quit still work from the overlay.
                (None, Some(Command::Help)) => self.help.visible = true,
                (None, Some(Command::Quit)) => self.quit(effects),
                _ => {}
            }
            return;
        }
        let context = self.active_screen().map(|s| s.context()).unwrap_or(Context::Navigate);
        // The home form is modal, but help works there too.
        let Some(cmd) = self.keymap.lookup(context, k).or(global.filter(|c| *c == Command::Help)) else { return };
        match cmd {
            Command::Help => self.help.visible = true,
            _ if self.screen == Screen::Home => self.screen_command(cmd, effects),
            c if switch(self.screen, c).is_some() => self.screen = switch(self.screen, c).unwrap_or(self.screen),
            Command::Quit => self.quit(effects),
            Command::OpenReview if self.review.queue.is_empty() => self.status = Some("no review is waiting".into()),
            Command::OpenReview => self.review.visible = true,
            Command::FocusLeft => self.pane = Pane::Left,
            Command::FocusRight => self.pane = Pane::Right,
            other => self.screen_command(other, effects),
        }
    }

    /// Quit, or, for the person running a run that goes on, ask first whether to stop it.
    pub(super) fn quit(&mut self, effects: &mut Vec<Effect>) {
        let going = self.engine_alive == Some(true) && matches!(self.run.status, RunStatus::Running | RunStatus::Waiting);
        if self.stoppable && going {
            self.quit_prompt = true;
        } else {
            effects.push(Effect::Quit);
        }
    }

    /// The quit question's keys: leave it running (the default), stop it, or stay.
    pub(super) fn answer_quit_prompt(&mut self, key: &KeyEvent, effects: &mut Vec<Effect>) {
        use crossterm::event::{KeyCode, KeyModifiers};
        let ctrl_c = key.code == KeyCode::Char('c') && key.modifiers.contains(KeyModifiers::CONTROL);
        match key.code {
            _ if ctrl_c => effects.push(Effect::Quit),
            KeyCode::Enter | KeyCode::Char('l' | 'L' | 'q') => effects.push(Effect::Quit),
            KeyCode::Char('s' | 'S') => effects.extend([Effect::StopRun, Effect::Quit]),
            KeyCode::Esc | KeyCode::Char('c') => self.quit_prompt = false,
            _ => {}
        }
    }

    pub(super) fn screen_command(&mut self, cmd: Command, effects: &mut Vec<Effect>) {
        if let (Some(screen), _, mut cx) = self.parts(effects) {
            screen.handle(cmd, &mut cx);
        }
    }

    pub(super) fn on_mouse(&mut self, m: MouseEvent, effects: &mut Vec<Effect>) -> bool {
        if !self.mouse || !RUN_SCREENS.contains(&self.screen) {
            return false;
        }
        let (left, right) = self.last_panes.get();
        let pos = Position::new(m.column, m.row);
        let pane = match (left.contains(pos), right.contains(pos)) {
            (true, _) => Pane::Left,
            (_, true) => Pane::Right,
            _ => return false,
        };
        match m.kind {
            MouseEventKind::ScrollDown | MouseEventKind::ScrollUp => {
                self.pane = pane;
                let cmd = if m.kind == MouseEventKind::ScrollDown { Command::Down } else { Command::Up };
                for _ in 0..3 {
                    self.screen_command(cmd, effects);
                }
                true
            }
            MouseEventKind::Down(_) => {
                self.pane = pane;
                true
            }
            _ => false,
        }
    }
}

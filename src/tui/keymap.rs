//! Key bindings: the built-in `themes/keymap.toml`, partial overrides from the user's
//! `keymap.toml`, lookup by context, and the data the help overlay and the footer hints are
//! drawn from (so hints follow rebinding). A bad user file is a warning, never a crash.

use std::collections::BTreeMap;
use std::fmt;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use serde::Deserialize;

const DEFAULT_KEYMAP: &str = include_str!("../../themes/keymap.toml");

/// Where a key press is interpreted. Modal contexts (`Review`, `Help`, `Input`, `Home`) see
/// keys alone; a screen context falls back to `Navigate`, then `Global`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Context {
    Global,
    Navigate,
    Episodes,
    Library,
    Candidates,
    ModelLog,
    History,
    Review,
    Home,
    Input,
    Compare,
}

impl Context {
    pub const ALL: [Context; 11] = [
        Context::Global,
        Context::Navigate,
        Context::Episodes,
        Context::Library,
        Context::Candidates,
        Context::ModelLog,
        Context::History,
        Context::Review,
        Context::Home,
        Context::Input,
        Context::Compare,
    ];
    pub fn title(self) -> &'static str {
        match self {
            Context::Global => "Everywhere",
            Context::Navigate => "Lists and panes",
            Context::Episodes => "Episodes screen",
            Context::Library => "Library screen",
            Context::Candidates => "Candidates screen",
            Context::ModelLog => "Model log screen",
            Context::History => "History screen",
            Context::Review => "Review overlay",
            Context::Home => "Home screen",
            Context::Input => "Text input",
            Context::Compare => "Compare screen",
        }
    }
}

/// Everything a key can ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    Quit,
    Help,
    NextScreen,
    PrevScreen,
    ScreenEpisodes,
    ScreenLibrary,
    ScreenCandidates,
    ScreenModelLog,
    ScreenResults,
    ScreenHistory,
    OpenReview,
    Up,
    Down,
    PageUp,
    PageDown,
    Top,
    Bottom,
    FocusLeft,
    FocusRight,
    ToggleExpand,
    ExpandAll,
    /// Episodes: show only the failed ones, or all again.
    FailedOnly,
    Follow,
    JumpFailure,
    ToggleDiff,
    ToggleSplit,
    OlderBase,
    NewerBase,
    PrevVersion,
    NextVersion,
    Search,
    NextMatch,
    PrevMatch,
    ClearSearch,
    /// Candidates: open the selected candidate's code and diff.
    OpenCandidate,
    /// Leave a detail view for the list it was opened from.
    Back,
    Accept,
    /// Accept every remaining proposal of the iteration under review (asked once).
    AcceptAll,
    /// Adopt a checked edit of an iteration's winner without scoring it.
    AcceptUnscored,
    Reject,
    Edit,
    EditNote,
    UndoEdit,
    NextReview,
    Hide,
    ScrollUp,
    ScrollDown,
    Increase,
    Decrease,
    EditField,
    Start,
    Confirm,
    Cancel,
    OnlyDifferences,
    NextPair,
    PrevPair,
}

/// One key with its modifiers, normalized so `G` and `shift-g` are the same key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Key {
    pub code: KeyCode,
    pub mods: KeyModifiers,
}

impl Key {
    pub fn new(code: KeyCode, mods: KeyModifiers) -> Key {
        let mut mods = mods & (KeyModifiers::CONTROL | KeyModifiers::ALT | KeyModifiers::SHIFT);
        let code = match code {
            // Terminals disagree on whether a capital letter also reports SHIFT; the character
            // itself already says it.
            KeyCode::Char(c) => {
                mods.remove(KeyModifiers::SHIFT);
                if mods.contains(KeyModifiers::CONTROL) {
                    KeyCode::Char(c.to_ascii_lowercase())
                } else {
                    KeyCode::Char(c)
                }
            }
            KeyCode::BackTab => {
                mods.remove(KeyModifiers::SHIFT);
                KeyCode::BackTab
            }
            other => other,
        };
        Key { code, mods }
    }

    pub fn from_event(ev: &KeyEvent) -> Key {
        Key::new(ev.code, ev.modifiers)
    }

    /// Parse a key name as written in keymap.toml.
    pub fn parse(text: &str) -> Result<Key, String> {
        let mut mods = KeyModifiers::NONE;
        let mut rest = text;
        loop {
            let lower = rest.to_ascii_lowercase();
            if rest.len() > 1 && (lower.starts_with("ctrl-") || lower.starts_with("ctrl+")) {
                mods |= KeyModifiers::CONTROL;
                rest = &rest[5..];
            } else if rest.len() > 1 && (lower.starts_with("alt-") || lower.starts_with("alt+")) {
                mods |= KeyModifiers::ALT;
                rest = &rest[4..];
            } else if rest.len() > 1 && (lower.starts_with("shift-") || lower.starts_with("shift+")) {
                mods |= KeyModifiers::SHIFT;
                rest = &rest[6..];
            } else {
                break;
            }
        }
        let mut chars = rest.chars();
        let code = match (chars.next(), chars.next()) {
            (Some(c), None) => {
                if mods.contains(KeyModifiers::SHIFT) && c.is_ascii_alphabetic() {
                    KeyCode::Char(c.to_ascii_uppercase())
                } else {
                    KeyCode::Char(c)
                }
            }
            _ => match rest.to_ascii_lowercase().as_str() {
                "enter" | "return" => KeyCode::Enter,
                "esc" | "escape" => KeyCode::Esc,
                "tab" if mods.contains(KeyModifiers::SHIFT) => KeyCode::BackTab,
                "tab" => KeyCode::Tab,
                "backtab" => KeyCode::BackTab,
                "backspace" => KeyCode::Backspace,
                "delete" | "del" => KeyCode::Delete,
                "space" => KeyCode::Char(' '),
                "up" => KeyCode::Up,
                "down" => KeyCode::Down,
                "left" => KeyCode::Left,
                "right" => KeyCode::Right,
                "pageup" | "pgup" => KeyCode::PageUp,
                "pagedown" | "pgdn" => KeyCode::PageDown,
                "home" => KeyCode::Home,
                "end" => KeyCode::End,
                "insert" => KeyCode::Insert,
                f if f.starts_with('f') && f[1..].parse::<u8>().is_ok_and(|n| (1..=24).contains(&n)) => KeyCode::F(f[1..].parse().unwrap_or(1)),
                _ => return Err(format!("unknown key `{text}`")),
            },
        };
        Ok(Key::new(code, mods))
    }
}

impl fmt::Display for Key {
    /// Short names for hints: `q`, `^c`, `⇧Tab`, `Enter`, `PgDn`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.mods.contains(KeyModifiers::CONTROL) {
            write!(f, "^")?;
        }
        if self.mods.contains(KeyModifiers::ALT) {
            write!(f, "M-")?;
        }
        match self.code {
            KeyCode::Char(' ') => write!(f, "Space"),
            KeyCode::Char(c) => write!(f, "{c}"),
            KeyCode::Enter => write!(f, "Enter"),
            KeyCode::Esc => write!(f, "Esc"),
            KeyCode::Tab => write!(f, "Tab"),
            KeyCode::BackTab => write!(f, "⇧Tab"),
            KeyCode::Backspace => write!(f, "Bksp"),
            KeyCode::Up => write!(f, "↑"),
            KeyCode::Down => write!(f, "↓"),
            KeyCode::Left => write!(f, "←"),
            KeyCode::Right => write!(f, "→"),
            KeyCode::PageUp => write!(f, "PgUp"),
            KeyCode::PageDown => write!(f, "PgDn"),
            KeyCode::Home => write!(f, "Home"),
            KeyCode::End => write!(f, "End"),
            KeyCode::F(n) => write!(f, "F{n}"),
            other => write!(f, "{other:?}"),
        }
    }
}

/// One command's keys in one context.
#[derive(Debug, Clone)]
pub struct Binding {
    pub command: Command,
    pub keys: Vec<Key>,
    pub desc: String,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum BindingSpec {
    One(String),
    Many(Vec<String>),
    Full { keys: Vec<String>, desc: Option<String> },
}

/// All bindings, per context, in file order.
#[derive(Debug, Clone)]
pub struct Keymap {
    contexts: BTreeMap<Context, Vec<Binding>>,
}

impl Default for Keymap {
    fn default() -> Self {
        let mut warnings = Vec::new();
        let map = Keymap::load(None, &mut warnings);
        debug_assert!(warnings.is_empty(), "built-in keymap: {warnings:?}");
        map
    }
}

impl Keymap {
    /// The built-in bindings with the user's file (if any) applied over them.
    pub fn load(user: Option<&str>, warnings: &mut Vec<String>) -> Keymap {
        let mut map = Keymap { contexts: BTreeMap::new() };
        map.apply(DEFAULT_KEYMAP, "built-in keymap", warnings);
        if let Some(text) = user {
            map.apply(text, "keymap.toml", warnings);
        }
        map.check_conflicts(warnings);
        map
    }

    fn apply(&mut self, text: &str, origin: &str, warnings: &mut Vec<String>) {
        let table: toml::Table = match toml::from_str(text) {
            Ok(t) => t,
            Err(e) => {
                warnings.push(format!("{origin} ignored: {}", e.to_string().lines().next().unwrap_or("")));
                return;
            }
        };
        for (ctx_name, entries) in table {
            let Ok(context) = Context::deserialize(toml::Value::String(ctx_name.clone())) else {
                warnings.push(format!("{origin}: unknown section [{ctx_name}]"));
                continue;
            };
            let Some(entries) = entries.as_table() else { continue };
            for (cmd_name, spec) in entries {
                let Ok(command) = Command::deserialize(toml::Value::String(cmd_name.clone())) else {
                    warnings.push(format!("{origin}: unknown command `{cmd_name}` in [{ctx_name}]"));
                    continue;
                };
                let spec = match BindingSpec::deserialize(spec.clone()) {
                    Ok(s) => s,
                    Err(_) => {
                        warnings.push(format!("{origin}: `{cmd_name}` needs a key, a list of keys or {{ keys, desc }}"));
                        continue;
                    }
                };
                let (names, desc) = match spec {
                    BindingSpec::One(k) => (vec![k], None),
                    BindingSpec::Many(ks) => (ks, None),
                    BindingSpec::Full { keys, desc } => (keys, desc),
                };
                let mut keys = Vec::new();
                for name in names {
                    match Key::parse(&name) {
                        Ok(k) => keys.push(k),
                        Err(e) => warnings.push(format!("{origin}: {e} for `{cmd_name}`")),
                    }
                }
                let list = self.contexts.entry(context).or_default();
                if let Some(existing) = list.iter_mut().find(|b| b.command == command) {
                    existing.keys = keys;
                    if let Some(d) = desc {
                        existing.desc = d;
                    }
                } else {
                    list.push(Binding { command, keys, desc: desc.unwrap_or_else(|| cmd_name.replace('_', " ")) });
                }
            }
        }
    }

    /// One key bound to two commands where both could fire: a warning naming both.
    fn check_conflicts(&self, warnings: &mut Vec<String>) {
        for (ctx, list) in &self.contexts {
            for (i, a) in list.iter().enumerate() {
                for b in &list[i + 1..] {
                    for k in a.keys.iter().filter(|k| b.keys.contains(k)) {
                        warnings.push(format!("keymap: `{k}` is bound to both `{:?}` and `{:?}` in [{:?}]; the first wins", a.command, b.command, ctx));
                    }
                }
            }
        }
    }

    /// The command a key means in `context`, looking through the context's fallbacks.
    pub fn lookup(&self, context: Context, key: Key) -> Option<Command> {
        for ctx in Self::chain(context) {
            if let Some(list) = self.contexts.get(ctx) {
                if let Some(b) = list.iter().find(|b| b.keys.contains(&key)) {
                    return Some(b.command);
                }
            }
        }
        None
    }

    fn chain(context: Context) -> &'static [Context] {
        match context {
            Context::Episodes => &[Context::Episodes, Context::Navigate, Context::Global],
            Context::Library => &[Context::Library, Context::Navigate, Context::Global],
            Context::Candidates => &[Context::Candidates, Context::Navigate, Context::Global],
            Context::ModelLog => &[Context::ModelLog, Context::Navigate, Context::Global],
            Context::History => &[Context::History, Context::Navigate, Context::Global],
            Context::Compare => &[Context::Compare, Context::Navigate, Context::Global],
            Context::Navigate => &[Context::Navigate, Context::Global],
            Context::Global => &[Context::Global],
            Context::Review => &[Context::Review],
            Context::Home => &[Context::Home],
            Context::Input => &[Context::Input],
        }
    }

    pub fn bindings(&self, context: Context) -> &[Binding] {
        self.contexts.get(&context).map(Vec::as_slice).unwrap_or(&[])
    }

    /// The first key of a command, for hints ("a accept"); `?` if unbound.
    pub fn hint(&self, context: Context, command: Command) -> String {
        for ctx in Self::chain(context) {
            if let Some(b) = self.bindings(*ctx).iter().find(|b| b.command == command) {
                if let Some(k) = b.keys.first() {
                    return k.to_string();
                }
            }
        }
        "?".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn built_in_keymap_is_clean() {
        let mut w = Vec::new();
        let map = Keymap::load(None, &mut w);
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(map.lookup(Context::Episodes, Key::parse("q").unwrap()), Some(Command::Quit));
        assert_eq!(map.lookup(Context::Library, Key::parse("j").unwrap()), Some(Command::Down));
        assert_eq!(map.lookup(Context::Review, Key::parse("q").unwrap()), None);
    }

    #[test]
    fn bindings_keep_the_order_of_the_file() {
        let map = Keymap::default();
        let global: Vec<Command> = map.bindings(Context::Global).iter().map(|b| b.command).collect();
        assert_eq!(&global[..4], &[Command::Quit, Command::Help, Command::NextScreen, Command::PrevScreen]);
        let review: Vec<Command> = map.bindings(Context::Review).iter().map(|b| b.command).take(3).collect();
        assert_eq!(review, vec![Command::Accept, Command::Reject, Command::Edit]);
    }

    #[test]
    fn capitals_match_with_or_without_shift() {
        let map = Keymap::default();
        let plain = Key::new(KeyCode::Char('G'), KeyModifiers::NONE);
        let shifted = Key::new(KeyCode::Char('G'), KeyModifiers::SHIFT);
        assert_eq!(map.lookup(Context::Navigate, plain), Some(Command::Bottom));
        assert_eq!(map.lookup(Context::Navigate, shifted), Some(Command::Bottom));
        assert_eq!(Key::parse("shift-tab").unwrap(), Key::new(KeyCode::BackTab, KeyModifiers::SHIFT));
    }

    #[test]
    fn user_overrides_replace_one_command() {
        let mut w = Vec::new();
        let map = Keymap::load(Some("[global]\nquit = [\"ctrl-q\"]\n[review]\naccept = \"Y\"\n"), &mut w);
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(map.lookup(Context::Global, Key::parse("q").unwrap()), None);
        assert_eq!(map.lookup(Context::Global, Key::parse("ctrl-q").unwrap()), Some(Command::Quit));
        assert_eq!(map.lookup(Context::Review, Key::parse("Y").unwrap()), Some(Command::Accept));
        assert_eq!(map.lookup(Context::Review, Key::parse("y").unwrap()), None);
        assert_eq!(map.hint(Context::Global, Command::Help), "?");
    }

    #[test]
    fn bad_user_entries_are_warnings() {
        let mut w = Vec::new();
        Keymap::load(Some("[global]\nfly = \"f\"\nquit = \"ctrl-nope\"\n[review]\naccept = \"r\"\n"), &mut w);
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(w.iter().any(|m| m.contains("bound to both")));
    }
}

//! Where the user's files live and how they are read: `keymap.toml`, `theme.toml` and
//! `themes/*.tmTheme` in `--config-dir`, else `$XDG_CONFIG_HOME/learnact`, else
//! `~/.config/learnact`. Missing files are normal; unreadable or bad ones become warnings.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::color::ColorLevel;
use super::highlight::Highlighter;
use super::keymap::Keymap;
use super::theme::Theme;
use super::UiOptions;

/// The config directory for this process.
pub fn config_dir(explicit: Option<&Path>, env: impl Fn(&str) -> Option<String>) -> Option<PathBuf> {
    if let Some(p) = explicit {
        return Some(p.to_path_buf());
    }
    if let Some(x) = env("XDG_CONFIG_HOME").filter(|s| !s.is_empty()) {
        return Some(PathBuf::from(x).join("learnact"));
    }
    env("HOME").filter(|s| !s.is_empty()).map(|h| PathBuf::from(h).join(".config").join("learnact"))
}

fn read_optional(path: &Path, warnings: &mut Vec<String>) -> Option<String> {
    match std::fs::read_to_string(path) {
        Ok(s) => Some(s),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => {
            warnings.push(format!("cannot read {}: {e}", path.display()));
            None
        }
    }
}

/// Everything the UI needs from configuration, with the problems found on the way.
pub struct Loaded {
    pub keymap: Keymap,
    pub theme: Theme,
    pub highlighter: Arc<Highlighter>,
    pub level: ColorLevel,
    pub warnings: Vec<String>,
}

pub fn load(ui: &UiOptions) -> Loaded {
    let env = |k: &str| std::env::var(k).ok();
    let level = ColorLevel::resolve(ui.color, env);
    let dir = config_dir(ui.config_dir.as_deref(), env);
    let mut warnings = Vec::new();
    let keymap_text = dir.as_ref().and_then(|d| read_optional(&d.join("keymap.toml"), &mut warnings));
    let theme_text = dir.as_ref().and_then(|d| read_optional(&d.join("theme.toml"), &mut warnings));
    let keymap = Keymap::load(keymap_text.as_deref(), &mut warnings);
    let base = if level <= ColorLevel::Ansi16 { "ansi16" } else { "dark" };
    let theme = Theme::from_layers(base, theme_text.as_deref(), level, &mut warnings);
    let highlighter = Arc::new(Highlighter::new(&theme.syntax, level, dir.map(|d| d.join("themes"))));
    Loaded { keymap, theme, highlighter, level, warnings }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_dir_precedence() {
        let env = |vars: &'static [(&'static str, &'static str)]| move |k: &str| vars.iter().find(|(n, _)| *n == k).map(|(_, v)| v.to_string());
        assert_eq!(config_dir(Some(Path::new("/c")), env(&[("HOME", "/h")])), Some(PathBuf::from("/c")));
        assert_eq!(config_dir(None, env(&[("XDG_CONFIG_HOME", "/x"), ("HOME", "/h")])), Some(PathBuf::from("/x/learnact")));
        assert_eq!(config_dir(None, env(&[("HOME", "/h")])), Some(PathBuf::from("/h/.config/learnact")));
        assert_eq!(config_dir(None, env(&[])), None);
    }
}

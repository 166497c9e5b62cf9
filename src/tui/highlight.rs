//! Python syntax highlighting with syntect (pure-Rust fancy-regex engine). The syntax set and
//! the themes load lazily on first use, so the first frame never waits for them; results are
//! cached per (text, theme) because highlighting is far slower than drawing.
//!
//! Colour decoding follows the bat convention used by `themes/ansi.tmTheme`: alpha 0 stores an
//! ANSI palette index in the red byte, alpha 1 means "terminal default".

use std::collections::HashMap;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::io::Cursor;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

use ratatui::style::{Color, Modifier, Style};
use syntect::easy::HighlightLines;
use syntect::highlighting::{FontStyle, Theme as SyntaxTheme, ThemeSet};
use syntect::parsing::SyntaxSet;
use syntect::util::LinesWithEndings;

use super::color::ColorLevel;

const ANSI_THEME: &[u8] = include_bytes!("../../themes/ansi.tmTheme");
/// Beyond these sizes highlighting costs more than it helps; plain text is shown.
const MAX_BYTES: usize = 512 * 1024;
const MAX_LINES: usize = 10_000;

/// Styled pieces of one source line.
pub type StyledLine = Vec<(Style, String)>;

/// `height` highlighted lines from `scroll` on, each behind its line number in the gutter.
pub fn numbered(code: &[StyledLine], scroll: usize, height: usize, gutter: Style) -> Vec<ratatui::text::Line<'static>> {
    let width = code.len().max(1).to_string().len();
    code.iter()
        .enumerate()
        .skip(scroll)
        .take(height)
        .map(|(i, spans)| {
            let mut out = vec![ratatui::text::Span::styled(format!("{:>width$} ", i + 1), gutter)];
            out.extend(spans.iter().map(|(s, text)| ratatui::text::Span::styled(text.clone(), *s)));
            ratatui::text::Line::from(out)
        })
        .collect()
}

fn syntax_set() -> &'static SyntaxSet {
    static SET: OnceLock<SyntaxSet> = OnceLock::new();
    SET.get_or_init(SyntaxSet::load_defaults_newlines)
}

fn default_themes() -> &'static ThemeSet {
    static SET: OnceLock<ThemeSet> = OnceLock::new();
    SET.get_or_init(ThemeSet::load_defaults)
}

/// Names accepted for `syntax = ...` in a theme file besides user .tmTheme files.
pub fn built_in_syntax_themes() -> Vec<String> {
    let mut names: Vec<String> = default_themes().themes.keys().cloned().collect();
    names.push("ansi".into());
    names.sort();
    names
}

/// Highlights Python for one UI theme and colour level.
pub struct Highlighter {
    theme_name: String,
    level: ColorLevel,
    user_dir: Option<PathBuf>,
    theme: OnceLock<Option<Arc<SyntaxTheme>>>,
    cache: Mutex<HashMap<u64, Arc<Vec<StyledLine>>>>,
    /// A message for the startup banner when the named theme could not be found.
    pub warning: Mutex<Option<String>>,
}

impl Highlighter {
    /// `user_dir` is where `<name>.tmTheme` files are looked up (the config dir's `themes/`).
    pub fn new(theme_name: &str, level: ColorLevel, user_dir: Option<PathBuf>) -> Highlighter {
        Highlighter {
            theme_name: theme_name.to_string(),
            level,
            user_dir,
            theme: OnceLock::new(),
            cache: Mutex::new(HashMap::new()),
            warning: Mutex::new(None),
        }
    }

    fn theme(&self) -> Option<Arc<SyntaxTheme>> {
        self.theme
            .get_or_init(|| {
                if self.level == ColorLevel::None {
                    return None;
                }
                if self.theme_name == "ansi" {
                    return ThemeSet::load_from_reader(&mut Cursor::new(ANSI_THEME)).ok().map(Arc::new);
                }
                if let Some(t) = default_themes().themes.get(&self.theme_name) {
                    return Some(Arc::new(t.clone()));
                }
                if let Some(dir) = &self.user_dir {
                    let path = dir.join(format!("{}.tmTheme", self.theme_name));
                    if let Ok(t) = ThemeSet::get_theme(&path) {
                        return Some(Arc::new(t));
                    }
                }
                if let Ok(mut w) = self.warning.lock() {
                    *w = Some(format!("syntax theme `{}` not found (built in: {}); using ansi", self.theme_name, built_in_syntax_themes().join(", ")));
                }
                ThemeSet::load_from_reader(&mut Cursor::new(ANSI_THEME)).ok().map(Arc::new)
            })
            .clone()
    }

    /// Load the syntax set and theme and compile the Python grammar now (called from a
    /// background task at startup so the first library view does not stall).
    pub fn warm_up(&self) {
        let _ = self.highlight("def f(x):\n    return x  # ok\n");
    }

    /// Highlight Python source into one styled line per source line. Always succeeds: an
    /// oversized input or a missing theme gives plain text.
    pub fn highlight(&self, code: &str) -> Arc<Vec<StyledLine>> {
        let mut h = DefaultHasher::new();
        code.hash(&mut h);
        let key = h.finish();
        if let Some(hit) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return hit;
        }
        let lines = Arc::new(self.highlight_uncached(code));
        if let Ok(mut c) = self.cache.lock() {
            if c.len() > 512 {
                c.clear();
            }
            c.insert(key, lines.clone());
        }
        lines
    }

    fn highlight_uncached(&self, code: &str) -> Vec<StyledLine> {
        let plain = || code.lines().map(|l| vec![(Style::new(), l.replace('\t', "    "))]).collect::<Vec<_>>();
        if code.len() > MAX_BYTES || code.lines().count() > MAX_LINES {
            return plain();
        }
        let Some(theme) = self.theme() else { return plain() };
        let ss = syntax_set();
        let Some(syntax) = ss.find_syntax_by_extension("py") else { return plain() };
        let mut hl = HighlightLines::new(syntax, &theme);
        let mut out = Vec::new();
        for line in LinesWithEndings::from(code) {
            let Ok(regions) = hl.highlight_line(line, ss) else { return plain() };
            let mut spans: StyledLine = Vec::new();
            for (style, text) in regions {
                let text = text.trim_end_matches(['\n', '\r']).replace('\t', "    ");
                if text.is_empty() {
                    continue;
                }
                spans.push((self.convert(style), text));
            }
            out.push(spans);
        }
        out
    }

    fn convert(&self, s: syntect::highlighting::Style) -> Style {
        let mut style = Style::new();
        if let Some(fg) = decode_color(s.foreground) {
            style = style.fg(self.level.adapt(fg));
        }
        // Only bold: italics and underlines render poorly in many terminals.
        if s.font_style.contains(FontStyle::BOLD) {
            style = style.add_modifier(Modifier::BOLD);
        }
        style
    }
}

/// bat's alpha convention (see the module note).
fn decode_color(c: syntect::highlighting::Color) -> Option<Color> {
    match c.a {
        0 => Some(match c.r {
            0 => Color::Black,
            1 => Color::Red,
            2 => Color::Green,
            3 => Color::Yellow,
            4 => Color::Blue,
            5 => Color::Magenta,
            6 => Color::Cyan,
            7 => Color::Gray,
            8 => Color::DarkGray,
            n => Color::Indexed(n),
        }),
        1 => None,
        _ => Some(Color::Rgb(c.r, c.g, c.b)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_styled_line_per_source_line() {
        let h = Highlighter::new("base16-ocean.dark", ColorLevel::TrueColor, None);
        let lines = h.highlight("def put(x):\n    return x\n");
        assert_eq!(lines.len(), 2);
        let text: String = lines[0].iter().map(|(_, t)| t.as_str()).collect();
        assert_eq!(text, "def put(x):");
        assert!(lines[0].iter().any(|(s, _)| s.fg.is_some()));
    }

    #[test]
    fn ansi_theme_uses_palette_colours() {
        let h = Highlighter::new("ansi", ColorLevel::Ansi16, None);
        let lines = h.highlight("def f():\n    return 'x'\n");
        assert!(lines.iter().flatten().any(|(s, _)| matches!(s.fg, Some(Color::Magenta) | Some(Color::Green) | Some(Color::Blue))));
    }

    #[test]
    fn unknown_theme_falls_back_with_warning() {
        let h = Highlighter::new("no-such-theme", ColorLevel::TrueColor, None);
        let _ = h.highlight("x = 1\n");
        assert!(h.warning.lock().unwrap().is_some());
    }
}

//! UI colours. A theme is a flat TOML table of named colours (see `themes/*.toml`); the three
//! shipped themes are built in, and a user's `theme.toml` overrides single keys on top of one
//! of them (`base = "light"`). Widgets never name a colour: they ask for a semantic style
//! (`theme.success()`, `theme.diff_add()`), already brought down to the terminal's colour depth.

use ratatui::style::{Color, Modifier, Style};
use serde::Deserialize;

use super::color::ColorLevel;

const DARK: &str = include_str!("../../themes/dark.toml");
const LIGHT: &str = include_str!("../../themes/light.toml");
const ANSI16: &str = include_str!("../../themes/ansi16.toml");

/// Declares the colour keys once; generates the resolved `Palette` and the all-optional
/// `ThemeFile` that a partial override deserializes into.
macro_rules! theme_colors {
    ($($name:ident),* $(,)?) => {
        /// Resolved colours of a theme (before adapting to the colour level).
        #[derive(Debug, Clone, PartialEq)]
        pub struct Palette { $(pub $name: Color,)* }

        /// One theme file: every key optional so a user's file can override a few.
        #[derive(Debug, Clone, Default, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct ThemeFile {
            /// Which built-in theme the keys apply to (user files only).
            pub base: Option<String>,
            pub syntax: Option<String>,
            $(pub $name: Option<String>,)*
        }

        impl Palette {
            /// Apply a file's keys over this palette; bad colour names become warnings.
            fn apply(&mut self, file: &ThemeFile, warnings: &mut Vec<String>) {
                $(
                    if let Some(value) = &file.$name {
                        match value.parse::<Color>() {
                            Ok(c) => self.$name = c,
                            Err(_) => warnings.push(format!("theme: `{}` is not a colour for `{}`", value, stringify!($name))),
                        }
                    }
                )*
            }
            fn empty() -> Palette { Palette { $($name: Color::Reset,)* } }
        }
    };
}

theme_colors!(
    text,
    muted,
    accent,
    title,
    border,
    border_focus,
    selection_fg,
    selection_bg,
    header_fg,
    header_bg,
    tab_active,
    success,
    failure,
    running,
    warning,
    info,
    search_match_fg,
    search_match_bg,
    role_system,
    role_user,
    role_assistant,
    gutter,
    diff_add_fg,
    diff_del_fg,
    diff_add_bg,
    diff_del_bg,
    diff_add_emph_bg,
    diff_del_emph_bg,
    diff_emph_fg,
    diff_hunk,
    chart,
    overlay_border,
);

/// The names of the built-in themes.
pub const BUILT_IN: [&str; 3] = ["dark", "light", "ansi16"];

fn built_in_source(name: &str) -> Option<&'static str> {
    match name {
        "dark" => Some(DARK),
        "light" => Some(LIGHT),
        "ansi16" | "16" => Some(ANSI16),
        _ => None,
    }
}

/// A theme ready to draw with at one colour level.
#[derive(Debug, Clone)]
pub struct Theme {
    pub palette: Palette,
    pub level: ColorLevel,
    /// The syntect theme name (or `ansi`, or a user .tmTheme stem).
    pub syntax: String,
    pub name: String,
}

impl Theme {
    /// A built-in theme by name; `dark` if the name is unknown.
    pub fn built_in(name: &str, level: ColorLevel) -> Theme {
        let mut warnings = Vec::new();
        Self::from_layers(name, None, level, &mut warnings)
    }

    /// The default for a colour level: the 16-colour theme when that is all there is.
    pub fn default_for(level: ColorLevel) -> Theme {
        Self::built_in(if level <= ColorLevel::Ansi16 { "ansi16" } else { "dark" }, level)
    }

    /// Build from a base theme and an optional user override (`theme.toml` text). Problems in
    /// the user file are reported in `warnings` and otherwise ignored, never fatal.
    pub fn from_layers(base: &str, user: Option<&str>, level: ColorLevel, warnings: &mut Vec<String>) -> Theme {
        let user_file = user.and_then(|text| match toml::from_str::<ThemeFile>(text) {
            Ok(f) => Some(f),
            Err(e) => {
                warnings.push(format!("theme.toml ignored: {}", first_line(&e.to_string())));
                None
            }
        });
        let base = user_file.as_ref().and_then(|f| f.base.clone()).unwrap_or_else(|| base.to_string());
        let source = built_in_source(&base).unwrap_or_else(|| {
            warnings.push(format!("theme: unknown base theme `{base}`; using dark"));
            DARK
        });
        // The built-in themes are tested to parse; were one not to, the palette stays empty.
        let base_file: ThemeFile = toml::from_str(source).unwrap_or_else(|e| {
            warnings.push(format!("theme: the built-in theme `{base}` does not parse ({e})"));
            ThemeFile::default()
        });
        let mut palette = Palette::empty();
        palette.apply(&base_file, warnings);
        let mut syntax = base_file.syntax.clone().unwrap_or_else(|| "base16-ocean.dark".into());
        if let Some(f) = &user_file {
            palette.apply(f, warnings);
            if let Some(s) = &f.syntax {
                syntax = s.clone();
            }
        }
        // Below 256 colours an RGB syntax theme quantizes badly; follow the terminal palette.
        if level <= ColorLevel::Ansi16 {
            syntax = "ansi".into();
        }
        Theme { palette, level, syntax, name: base }
    }

    fn fg(&self, c: Color) -> Style {
        self.level.adapt_style(Style::new().fg(c))
    }
    fn fg_bg(&self, fg: Color, bg: Color) -> Style {
        self.level.adapt_style(Style::new().fg(fg).bg(bg))
    }
    /// Adapt any style built from palette colours to the colour level.
    pub fn adapt(&self, style: Style) -> Style {
        self.level.adapt_style(style)
    }

    pub fn text(&self) -> Style {
        self.fg(self.palette.text)
    }
    pub fn muted(&self) -> Style {
        if self.level == ColorLevel::None {
            Style::new().add_modifier(Modifier::DIM)
        } else {
            self.fg(self.palette.muted)
        }
    }
    pub fn accent(&self) -> Style {
        self.fg(self.palette.accent)
    }
    pub fn title(&self) -> Style {
        self.fg(self.palette.title).add_modifier(Modifier::BOLD)
    }
    pub fn border(&self, focused: bool) -> Style {
        if focused {
            self.fg(self.palette.border_focus).add_modifier(Modifier::BOLD)
        } else {
            self.fg(self.palette.border)
        }
    }
    pub fn selection(&self) -> Style {
        if self.level == ColorLevel::None {
            Style::new().add_modifier(Modifier::REVERSED)
        } else {
            self.fg_bg(self.palette.selection_fg, self.palette.selection_bg)
        }
    }
    /// The selected row of a list that does not have focus.
    pub fn selection_unfocused(&self) -> Style {
        if self.level == ColorLevel::None {
            Style::new().add_modifier(Modifier::UNDERLINED)
        } else {
            self.fg(self.palette.selection_bg).add_modifier(Modifier::BOLD)
        }
    }
    pub fn header(&self) -> Style {
        self.fg_bg(self.palette.header_fg, self.palette.header_bg)
    }
    pub fn tab_active(&self) -> Style {
        self.fg(self.palette.tab_active).add_modifier(Modifier::BOLD | Modifier::UNDERLINED)
    }
    pub fn success(&self) -> Style {
        self.fg(self.palette.success)
    }
    pub fn failure(&self) -> Style {
        self.fg(self.palette.failure)
    }
    pub fn running(&self) -> Style {
        self.fg(self.palette.running)
    }
    pub fn warning(&self) -> Style {
        self.fg(self.palette.warning).add_modifier(Modifier::BOLD)
    }
    pub fn info(&self) -> Style {
        self.fg(self.palette.info)
    }
    pub fn search_match(&self) -> Style {
        if self.level == ColorLevel::None {
            Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
        } else {
            self.fg_bg(self.palette.search_match_fg, self.palette.search_match_bg)
        }
    }
    pub fn gutter(&self) -> Style {
        self.muted()
    }
    pub fn role(&self, role: crate::llm::types::Role) -> Style {
        use crate::llm::types::Role;
        let c = match role {
            Role::System => self.palette.role_system,
            Role::User => self.palette.role_user,
            Role::Assistant => self.palette.role_assistant,
        };
        self.fg(c).add_modifier(Modifier::BOLD)
    }
    /// Background of a whole added / deleted diff line.
    pub fn diff_line_bg(&self, added: bool) -> Style {
        let bg = if added { self.palette.diff_add_bg } else { self.palette.diff_del_bg };
        self.level.adapt_style(Style::new().bg(bg))
    }
    /// The +/- sign and plain text colour of a changed line.
    pub fn diff_sign(&self, added: bool) -> Style {
        let fg = if added { self.palette.diff_add_fg } else { self.palette.diff_del_fg };
        if self.level == ColorLevel::None {
            Style::new().add_modifier(Modifier::BOLD)
        } else {
            self.fg(fg).add_modifier(Modifier::BOLD)
        }
    }
    /// Word-level emphasis inside a changed line.
    pub fn diff_emph(&self, added: bool) -> Style {
        if self.level == ColorLevel::None {
            return Style::new().add_modifier(Modifier::REVERSED);
        }
        let bg = if added { self.palette.diff_add_emph_bg } else { self.palette.diff_del_emph_bg };
        let mut s = self.level.adapt_style(Style::new().bg(bg)).add_modifier(Modifier::BOLD);
        if self.palette.diff_emph_fg != Color::Reset {
            s = s.fg(self.level.adapt(self.palette.diff_emph_fg));
        }
        s
    }
    /// Whether changed lines show their colour in the text (no background tints available).
    pub fn diff_text_colored(&self) -> bool {
        self.palette.diff_add_bg == Color::Reset
    }
    pub fn diff_hunk(&self) -> Style {
        self.fg(self.palette.diff_hunk)
    }
    pub fn chart(&self) -> Style {
        self.fg(self.palette.chart)
    }
    pub fn overlay_border(&self) -> Style {
        self.fg(self.palette.overlay_border).add_modifier(Modifier::BOLD)
    }
}

fn first_line(s: &str) -> String {
    s.lines().next().unwrap_or("").to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn built_in_themes_parse_completely() {
        for name in BUILT_IN {
            let mut w = Vec::new();
            let t = Theme::from_layers(name, None, ColorLevel::TrueColor, &mut w);
            assert!(w.is_empty(), "{name}: {w:?}");
            assert_ne!(t.palette.accent, Color::Reset, "{name}");
        }
    }

    #[test]
    fn user_file_overrides_single_keys() {
        let mut w = Vec::new();
        let t = Theme::from_layers("dark", Some("base = \"light\"\naccent = \"#ff0000\"\n"), ColorLevel::TrueColor, &mut w);
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(t.name, "light");
        assert_eq!(t.palette.accent, Color::Rgb(255, 0, 0));
        assert_eq!(t.syntax, "InspiredGitHub");
    }

    #[test]
    fn bad_user_file_is_a_warning() {
        let mut w = Vec::new();
        let t = Theme::from_layers("dark", Some("accent = \"not-a-colour\"\n"), ColorLevel::Ansi256, &mut w);
        assert_eq!(w.len(), 1);
        assert_eq!(t.name, "dark");
        let mut w = Vec::new();
        Theme::from_layers("dark", Some("colour = 3"), ColorLevel::Ansi256, &mut w);
        assert_eq!(w.len(), 1);
    }
}

//! Colour depth: what the terminal can show, how it is detected, and how theme colours are
//! brought down to it. Every theme is written once; below truecolour its RGB values are
//! quantized here, so a demo over SSH (where COLORTERM is usually not forwarded) still looks
//! right at 256 or 16 colours.

use std::str::FromStr;

use ratatui::style::{Color, Modifier, Style};

/// What the user asked for with `--color` (or the config); `Auto` detects.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ColorChoice {
    #[default]
    Auto,
    Never,
    Ansi16,
    Ansi256,
    TrueColor,
}

impl FromStr for ColorChoice {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "auto" => Ok(Self::Auto),
            "never" | "none" | "off" => Ok(Self::Never),
            "16" | "ansi16" => Ok(Self::Ansi16),
            "256" | "ansi256" => Ok(Self::Ansi256),
            "truecolor" | "24bit" | "16m" => Ok(Self::TrueColor),
            other => Err(format!("unknown colour mode `{other}`: use auto, never, 16, 256 or truecolor")),
        }
    }
}

/// The colour depth the UI draws with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum ColorLevel {
    /// No colours at all (NO_COLOR, `--color never`, TERM=dumb): emphasis by bold and reverse.
    None,
    Ansi16,
    Ansi256,
    TrueColor,
}

impl ColorLevel {
    /// Resolve a choice against the environment. `env` looks up a variable (a parameter so
    /// tests do not touch the process environment).
    pub fn resolve(choice: ColorChoice, env: impl Fn(&str) -> Option<String>) -> ColorLevel {
        match choice {
            ColorChoice::Never => ColorLevel::None,
            ColorChoice::Ansi16 => ColorLevel::Ansi16,
            ColorChoice::Ansi256 => ColorLevel::Ansi256,
            ColorChoice::TrueColor => ColorLevel::TrueColor,
            ColorChoice::Auto => Self::detect(env),
        }
    }

    fn detect(env: impl Fn(&str) -> Option<String>) -> ColorLevel {
        // https://no-color.org: any non-empty value disables colour.
        if env("NO_COLOR").is_some_and(|v| !v.is_empty()) {
            return ColorLevel::None;
        }
        let term = env("TERM").unwrap_or_default().to_ascii_lowercase();
        if term == "dumb" {
            return ColorLevel::None;
        }
        let colorterm = env("COLORTERM").unwrap_or_default().to_ascii_lowercase();
        if colorterm == "truecolor" || colorterm == "24bit" || term.ends_with("-direct") || term.contains("truecolor") {
            return ColorLevel::TrueColor;
        }
        if term.contains("256") || term.starts_with("tmux") || term.starts_with("screen.") || term == "xterm-kitty" {
            return ColorLevel::Ansi256;
        }
        ColorLevel::Ansi16
    }

    /// Bring a colour down to this level.
    pub fn adapt(self, color: Color) -> Color {
        match (self, color) {
            (ColorLevel::None, _) => Color::Reset,
            (ColorLevel::TrueColor, c) => c,
            (ColorLevel::Ansi256, Color::Rgb(r, g, b)) => Color::Indexed(rgb_to_256(r, g, b)),
            (ColorLevel::Ansi256, c) => c,
            (ColorLevel::Ansi16, Color::Rgb(r, g, b)) => nearest_ansi16(r, g, b),
            (ColorLevel::Ansi16, Color::Indexed(i)) if i >= 16 => {
                let (r, g, b) = indexed_to_rgb(i);
                nearest_ansi16(r, g, b)
            }
            (ColorLevel::Ansi16, Color::Indexed(i)) => ANSI16[i as usize].0,
            (ColorLevel::Ansi16, c) => c,
        }
    }

    /// Adapt both colours of a style. Without colours, keep the modifiers only.
    pub fn adapt_style(self, style: Style) -> Style {
        if self == ColorLevel::None {
            return Style { fg: None, bg: None, underline_color: None, ..style };
        }
        Style { fg: style.fg.map(|c| self.adapt(c)), bg: style.bg.map(|c| self.adapt(c)), ..style }
    }

    /// Whether background tints carry meaning at this level (diff lines, selection).
    pub fn has_backgrounds(self) -> bool {
        self != ColorLevel::None
    }
}

/// The 16 ANSI colours with typical xterm values, used to find the nearest one.
const ANSI16: [(Color, (u8, u8, u8)); 16] = [
    (Color::Black, (0, 0, 0)),
    (Color::Red, (205, 0, 0)),
    (Color::Green, (0, 205, 0)),
    (Color::Yellow, (205, 205, 0)),
    (Color::Blue, (0, 0, 238)),
    (Color::Magenta, (205, 0, 205)),
    (Color::Cyan, (0, 205, 205)),
    (Color::Gray, (229, 229, 229)),
    (Color::DarkGray, (127, 127, 127)),
    (Color::LightRed, (255, 0, 0)),
    (Color::LightGreen, (0, 255, 0)),
    (Color::LightYellow, (255, 255, 0)),
    (Color::LightBlue, (92, 92, 255)),
    (Color::LightMagenta, (255, 0, 255)),
    (Color::LightCyan, (0, 255, 255)),
    (Color::White, (255, 255, 255)),
];

fn distance((r1, g1, b1): (u8, u8, u8), (r2, g2, b2): (u8, u8, u8)) -> u32 {
    // Weighted Euclidean ("redmean"-like weights); good enough to pick a palette entry.
    let dr = r1 as i32 - r2 as i32;
    let dg = g1 as i32 - g2 as i32;
    let db = b1 as i32 - b2 as i32;
    (2 * dr * dr + 4 * dg * dg + 3 * db * db) as u32
}

fn nearest_ansi16(r: u8, g: u8, b: u8) -> Color {
    ANSI16.iter().min_by_key(|(_, rgb)| distance(*rgb, (r, g, b))).map(|(c, _)| *c).unwrap_or(Color::Reset)
}

const CUBE: [u8; 6] = [0, 95, 135, 175, 215, 255];

/// The RGB value of a 256-colour palette entry 16..=255 (cube and grey ramp).
pub fn indexed_to_rgb(i: u8) -> (u8, u8, u8) {
    if i >= 232 {
        let v = 8 + 10 * (i - 232);
        return (v, v, v);
    }
    if i < 16 {
        return ANSI16[i as usize].1;
    }
    let i = i - 16;
    (CUBE[(i / 36) as usize], CUBE[((i / 6) % 6) as usize], CUBE[(i % 6) as usize])
}

/// The nearest entry among 16..=255 (0..15 depend on the user's terminal theme, so they are
/// never chosen for an RGB colour).
pub fn rgb_to_256(r: u8, g: u8, b: u8) -> u8 {
    let level = |v: u8| CUBE.iter().enumerate().min_by_key(|(_, c)| (**c as i32 - v as i32).abs()).map(|(i, _)| i as u8).unwrap_or(0);
    let cube = 16 + 36 * level(r) + 6 * level(g) + level(b);
    let avg = (r as u32 + g as u32 + b as u32) / 3;
    let grey = 232 + (((avg.saturating_sub(8)) / 10).min(23)) as u8;
    if distance(indexed_to_rgb(grey), (r, g, b)) < distance(indexed_to_rgb(cube), (r, g, b)) {
        grey
    } else {
        cube
    }
}

/// A style that stands out even without colours (selection, focus).
pub fn emphasis_without_color(style: Style, level: ColorLevel) -> Style {
    if level == ColorLevel::None {
        style.add_modifier(Modifier::REVERSED)
    } else {
        style
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(vars: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |k| vars.iter().find(|(n, _)| *n == k).map(|(_, v)| v.to_string())
    }

    #[test]
    fn detects_levels_from_term() {
        assert_eq!(ColorLevel::resolve(ColorChoice::Auto, env(&[("TERM", "xterm-256color")])), ColorLevel::Ansi256);
        assert_eq!(ColorLevel::resolve(ColorChoice::Auto, env(&[("TERM", "xterm"), ("COLORTERM", "truecolor")])), ColorLevel::TrueColor);
        assert_eq!(ColorLevel::resolve(ColorChoice::Auto, env(&[("TERM", "xterm")])), ColorLevel::Ansi16);
        assert_eq!(ColorLevel::resolve(ColorChoice::Auto, env(&[("TERM", "xterm-256color"), ("NO_COLOR", "1")])), ColorLevel::None);
        assert_eq!(ColorLevel::resolve(ColorChoice::TrueColor, env(&[("NO_COLOR", "1")])), ColorLevel::TrueColor);
        assert_eq!(ColorLevel::resolve(ColorChoice::Auto, env(&[])), ColorLevel::Ansi16);
    }

    #[test]
    fn parses_choice_names() {
        assert_eq!("256".parse::<ColorChoice>().unwrap(), ColorChoice::Ansi256);
        assert_eq!("truecolor".parse::<ColorChoice>().unwrap(), ColorChoice::TrueColor);
        assert!("purple".parse::<ColorChoice>().is_err());
    }

    #[test]
    fn quantizes_rgb() {
        assert_eq!(rgb_to_256(255, 0, 0), 196);
        assert!(rgb_to_256(0x21, 0x3a, 0x2b) >= 16);
        assert_eq!(rgb_to_256(128, 128, 128), 244);
        assert_eq!(ColorLevel::Ansi16.adapt(Color::Rgb(0, 200, 0)), Color::Green);
        assert_eq!(ColorLevel::None.adapt(Color::Red), Color::Reset);
    }
}

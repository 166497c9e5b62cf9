//! Measuring, clipping and wrapping text for the terminal, all by display width (the columns a
//! string takes), never by `char` count. A CJK character or most emoji take two columns; counting
//! them as one made a reply overflow its pane and pushed the header's right side off screen.
//! ratatui measures spans with the same `unicode-width` tables, so what is computed here is what
//! it draws. Every screen clips and wraps through this module.

use unicode_width::{UnicodeWidthChar, UnicodeWidthStr};

/// Columns `s` takes on screen.
pub fn width(s: &str) -> usize {
    UnicodeWidthStr::width(s)
}

/// The longest start of `s` that fits in `max` columns (a hard cut, no ellipsis).
pub fn take(s: &str, max: usize) -> &str {
    let mut used = 0;
    for (i, c) in s.char_indices() {
        used += c.width().unwrap_or(0);
        if used > max {
            return &s[..i];
        }
    }
    s
}

/// Cut `s` to at most `max` columns, with an ellipsis when something was cut.
pub fn clip(s: &str, max: usize) -> String {
    if width(s) <= max {
        return s.to_string();
    }
    if max == 0 {
        return String::new();
    }
    let mut out = String::new();
    let mut used = 0;
    for c in s.chars() {
        let w = c.width().unwrap_or(0);
        // A wide character that would straddle the limit is left out whole.
        if used + w > max - 1 {
            break;
        }
        out.push(c);
        used += w;
    }
    out.push('…');
    out
}

/// Wrap plain text into lines of at most `max` columns (at least 8), breaking at spaces when
/// possible and inside a word that is wider than a line (a URL, a run of CJK text).
///
/// Greedy first-fit, no hyphenation, and leading spaces dropped: that is how the UI has always
/// wrapped, and the snapshots hold it to that.
pub fn wrap(text: &str, max: usize) -> Vec<String> {
    let options = textwrap::Options::new(max.max(8))
        .word_separator(textwrap::WordSeparator::AsciiSpace)
        .word_splitter(textwrap::WordSplitter::NoHyphenation)
        .wrap_algorithm(textwrap::WrapAlgorithm::FirstFit)
        .break_words(true);
    let mut out = Vec::new();
    for line in text.lines() {
        out.extend(textwrap::wrap(line.trim_start_matches(' '), &options).into_iter().map(|l| l.into_owned()));
    }
    if out.is_empty() {
        out.push(String::new());
    }
    out
}

/// Wrap text as [`wrap`] does, but keep each line's leading spaces, and indent its
/// continuation lines as deep (code keeps its shape). An indent deeper than half a line is cut
/// to half.
pub fn wrap_indented(text: &str, max: usize) -> Vec<String> {
    let max = max.max(8);
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.replace('\t', "    ");
        let body = line.trim_start_matches(' ');
        let depth = (line.len() - body.len()).min(max / 2);
        let indent = " ".repeat(depth);
        let options = textwrap::Options::new(max)
            .word_separator(textwrap::WordSeparator::AsciiSpace)
            .word_splitter(textwrap::WordSplitter::NoHyphenation)
            .wrap_algorithm(textwrap::WrapAlgorithm::FirstFit)
            .break_words(true)
            .initial_indent(&indent)
            .subsequent_indent(&indent);
        out.extend(textwrap::wrap(body, &options).into_iter().map(|l| l.into_owned()));
    }
    if out.is_empty() {
        out.push(String::new());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wide_characters_count_twice() {
        assert_eq!(width("abc"), 3);
        assert_eq!(width("日本語"), 6);
        assert_eq!(width("ok ✅"), 5);
    }

    #[test]
    fn clip_measures_columns() {
        assert_eq!(clip("hello", 5), "hello");
        assert_eq!(clip("hello world", 6), "hello…");
        assert_eq!(clip("日本語のテキスト", 7), "日本語…");
        assert!(width(&clip("日本語のテキスト", 6)) <= 6);
        assert_eq!(clip("abc", 0), "");
        assert_eq!(take("日本語", 5), "日本");
        assert_eq!(take("abc", 5), "abc");
    }

    #[test]
    fn wrap_keeps_every_line_within_the_width() {
        let text = "The agent said: 冷蔵庫を開けて、リンゴを取り出してください 🍎🍎🍎 then cool it with fridge 1.";
        for w in [8, 13, 20, 31] {
            for line in wrap(text, w) {
                assert!(width(&line) <= w, "{line:?} is wider than {w}");
            }
        }
    }

    #[test]
    fn wrap_is_greedy_and_breaks_long_words() {
        assert_eq!(wrap("aaa bbb ccc ddd", 8), vec!["aaa bbb", "ccc ddd"]);
        assert_eq!(wrap("x abcdefghijkl y", 8), vec!["x", "abcdefgh", "ijkl y"]);
        assert_eq!(wrap("  indented\n\nnext-line", 20), vec!["indented", "", "next-line"]);
        assert_eq!(wrap("", 10), vec![String::new()]);
    }

    #[test]
    fn wrap_indented_keeps_the_shape_of_code() {
        let code = "def f(x):\n    if x:\n        return take(x, 'a long argument')\n";
        assert_eq!(wrap_indented(code, 30), vec!["def f(x):", "    if x:", "        return take(x, 'a long", "        argument')"]);
        assert_eq!(wrap_indented("a\n\n\tb", 20), vec!["a", "", "    b"]);
        for line in wrap_indented(code, 12) {
            assert!(width(&line) <= 12, "{line:?}");
        }
    }
}

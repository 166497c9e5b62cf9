//! Diffs between two versions of a text (a function across library versions, or the action
//! space now versus a proposal), computed once with `similar` and drawn many times: unified or
//! side by side, with line numbers, +/- signs, tinted changed lines, word-level emphasis and
//! syntax colours. Drawing touches only the visible rows, so a long diff costs no more per
//! frame than a short one.

use std::ops::Range;
use std::time::Duration;

use ratatui::style::Style;
use ratatui::text::{Line, Span};
use similar::{Algorithm, ChangeTag, TextDiff};

use super::highlight::{Highlighter, StyledLine};
use super::theme::Theme;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowKind {
    Equal,
    Delete,
    Insert,
}

/// One row of a unified diff.
#[derive(Debug, Clone, PartialEq)]
pub enum DiffRow {
    /// The start of a hunk: `@@ -old_start,old_len +new_start,new_len @@`.
    Hunk { old_start: usize, old_len: usize, new_start: usize, new_len: usize },
    Line {
        kind: RowKind,
        /// 0-based line indexes in the old / new text.
        old: Option<usize>,
        new: Option<usize>,
        text: String,
        /// Byte ranges of `text` that changed within a replaced line (word-level).
        emph: Vec<Range<usize>>,
    },
}

/// A computed diff, ready to draw.
#[derive(Debug, Clone)]
pub struct DiffDocument {
    pub old: String,
    pub new: String,
    pub rows: Vec<DiffRow>,
    /// Rows paired for the side-by-side view: (left row, right row) indexes into `rows`.
    pub pairs: Vec<(Option<usize>, Option<usize>)>,
    pub added: usize,
    pub removed: usize,
}

impl DiffDocument {
    /// Diff two texts with `context` lines around each change.
    pub fn new(old: &str, new: &str, context: usize) -> DiffDocument {
        let diff = TextDiff::configure()
            // Patience keeps functions aligned on their unique lines (def ...), better for code.
            .algorithm(Algorithm::Patience)
            .timeout(Duration::from_millis(200))
            .diff_lines(old, new);
        let mut rows = Vec::new();
        let (mut added, mut removed) = (0, 0);
        for group in diff.grouped_ops(context) {
            let (Some(first), Some(last)) = (group.first(), group.last()) else { continue };
            let old_r = first.old_range().start..last.old_range().end;
            let new_r = first.new_range().start..last.new_range().end;
            rows.push(DiffRow::Hunk { old_start: old_r.start + 1, old_len: old_r.len(), new_start: new_r.start + 1, new_len: new_r.len() });
            for op in &group {
                for change in diff.iter_inline_changes(op) {
                    let kind = match change.tag() {
                        ChangeTag::Equal => RowKind::Equal,
                        ChangeTag::Delete => RowKind::Delete,
                        ChangeTag::Insert => RowKind::Insert,
                    };
                    match kind {
                        RowKind::Insert => added += 1,
                        RowKind::Delete => removed += 1,
                        RowKind::Equal => {}
                    }
                    let mut text = String::new();
                    let mut emph = Vec::new();
                    let mut any_plain = false;
                    for (emphasized, piece) in change.iter_strings_lossy() {
                        let piece = piece.trim_end_matches(['\n', '\r']);
                        let start = text.len();
                        text.push_str(piece);
                        if emphasized && !piece.is_empty() {
                            emph.push(start..text.len());
                        } else if !piece.trim().is_empty() {
                            any_plain = true;
                        }
                    }
                    // A line that changed completely gets the line tint only: emphasizing
                    // all of it would say nothing.
                    if !any_plain {
                        emph.clear();
                    }
                    let text = text.replace('\t', "    ");
                    rows.push(DiffRow::Line { kind, old: change.old_index(), new: change.new_index(), text, emph });
                }
            }
        }
        let pairs = pair_rows(&rows);
        DiffDocument { old: old.to_string(), new: new.to_string(), rows, pairs, added, removed }
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// How many rows the view has in a mode.
    pub fn len(&self, side_by_side: bool) -> usize {
        if side_by_side {
            self.pairs.len()
        } else {
            self.rows.len()
        }
    }

    /// "+12 −3"
    pub fn stat(&self) -> String {
        format!("+{} −{}", self.added, self.removed)
    }
}

/// Pair deletions with the insertions that follow them so a replaced line sits beside its
/// replacement; equal rows and hunk headers sit on both sides.
fn pair_rows(rows: &[DiffRow]) -> Vec<(Option<usize>, Option<usize>)> {
    let mut pairs = Vec::new();
    let mut i = 0;
    while i < rows.len() {
        match &rows[i] {
            DiffRow::Line { kind: RowKind::Delete, .. } | DiffRow::Line { kind: RowKind::Insert, .. } => {
                let del_start = i;
                while matches!(rows.get(i), Some(DiffRow::Line { kind: RowKind::Delete, .. })) {
                    i += 1;
                }
                let ins_start = i;
                while matches!(rows.get(i), Some(DiffRow::Line { kind: RowKind::Insert, .. })) {
                    i += 1;
                }
                let dels = ins_start - del_start;
                let ins = i - ins_start;
                for k in 0..dels.max(ins) {
                    pairs.push(((k < dels).then_some(del_start + k), (k < ins).then_some(ins_start + k)));
                }
            }
            _ => {
                pairs.push((Some(i), Some(i)));
                i += 1;
            }
        }
    }
    pairs
}

/// Syntax colours for both sides, looked up by line index.
pub struct DiffColors {
    pub old: std::sync::Arc<Vec<StyledLine>>,
    pub new: std::sync::Arc<Vec<StyledLine>>,
}

impl DiffColors {
    pub fn new(doc: &DiffDocument, hl: &Highlighter) -> DiffColors {
        DiffColors { old: hl.highlight(&doc.old), new: hl.highlight(&doc.new) }
    }
}

/// Draws rows of a diff into lines for a given width.
pub struct DiffPainter<'a> {
    pub doc: &'a DiffDocument,
    pub colors: Option<&'a DiffColors>,
    pub theme: &'a Theme,
}

impl DiffPainter<'_> {
    fn gutter_width(&self) -> usize {
        let max = self.doc.old.lines().count().max(self.doc.new.lines().count()).max(1);
        max.to_string().len()
    }

    /// Unified rows `range` (clipped to the document).
    pub fn unified(&self, range: Range<usize>, width: u16) -> Vec<Line<'static>> {
        let g = self.gutter_width();
        let end = range.end.min(self.doc.rows.len());
        let start = range.start.min(end);
        self.doc.rows[start..end].iter().map(|row| self.unified_row(row, g, width as usize)).collect()
    }

    fn unified_row(&self, row: &DiffRow, g: usize, width: usize) -> Line<'static> {
        match row {
            DiffRow::Hunk { old_start, old_len, new_start, new_len } => {
                Line::styled(format!("{:>w$} @@ -{old_start},{old_len} +{new_start},{new_len} @@", "⋮", w = 2 * g + 1), self.theme.diff_hunk())
            }
            DiffRow::Line { kind, old, new, text, emph } => {
                let num = |n: &Option<usize>| n.map(|n| format!("{:>g$}", n + 1)).unwrap_or_else(|| " ".repeat(g));
                let mut spans = vec![Span::styled(format!("{} {} ", num(old), num(new)), self.theme.gutter())];
                spans.extend(self.content(*kind, *old, *new, text, emph, width.saturating_sub(2 * g + 2)));
                self.finish_line(spans, *kind)
            }
        }
    }

    /// Side-by-side pairs `range`; each side gets half the width.
    pub fn side_by_side(&self, range: Range<usize>, width: u16) -> Vec<Line<'static>> {
        let g = self.gutter_width();
        let half = (width as usize).saturating_sub(1) / 2;
        let end = range.end.min(self.doc.pairs.len());
        let start = range.start.min(end);
        let mut out = Vec::new();
        for (left, right) in &self.doc.pairs[start..end] {
            let mut spans = Vec::new();
            if let (Some(l), Some(r)) = (left, right) {
                if l == r {
                    if let DiffRow::Hunk { .. } = &self.doc.rows[*l] {
                        out.push(self.unified_row(&self.doc.rows[*l], g, width as usize));
                        continue;
                    }
                }
            }
            spans.extend(self.half(left.map(|i| &self.doc.rows[i]), false, g, half));
            spans.push(Span::styled("│", self.theme.gutter()));
            spans.extend(self.half(right.map(|i| &self.doc.rows[i]), true, g, half));
            out.push(Line::from(spans));
        }
        out
    }

    /// One side of a side-by-side row, padded to exactly `width` columns so the tint fills it.
    fn half(&self, row: Option<&DiffRow>, right: bool, g: usize, width: usize) -> Vec<Span<'static>> {
        let Some(DiffRow::Line { kind, old, new, text, emph }) = row else {
            return vec![Span::raw(" ".repeat(width))];
        };
        let n = if right { new } else { old };
        let mut spans = vec![Span::styled(format!("{:>g$} ", n.map(|n| (n + 1).to_string()).unwrap_or_default()), self.theme.gutter())];
        let content_w = width.saturating_sub(g + 1);
        let content = self.content(*kind, *old, *new, text, emph, content_w);
        let used: usize = content.iter().map(|s| super::text::width(&s.content)).sum();
        spans.extend(content);
        let bg = match kind {
            RowKind::Equal => Style::new(),
            RowKind::Insert => self.theme.diff_line_bg(true),
            RowKind::Delete => self.theme.diff_line_bg(false),
        };
        if used < content_w {
            spans.push(Span::styled(" ".repeat(content_w - used), bg));
        }
        for s in spans.iter_mut().skip(1) {
            s.style = bg.patch(s.style);
        }
        spans
    }

    /// Sign and content spans of one line, clipped to `width` columns.
    fn content(&self, kind: RowKind, old: Option<usize>, new: Option<usize>, text: &str, emph: &[Range<usize>], width: usize) -> Vec<Span<'static>> {
        let added = kind == RowKind::Insert;
        let sign = match kind {
            RowKind::Equal => Span::raw(" "),
            RowKind::Insert => Span::styled("+", self.theme.diff_sign(true)),
            RowKind::Delete => Span::styled("−", self.theme.diff_sign(false)),
        };
        // Syntax colours of the same line in its own text; unchanged text renders as is.
        let syntax: Option<&StyledLine> = self.colors.and_then(|c| match kind {
            RowKind::Delete => old.and_then(|i| c.old.get(i)),
            _ => new.and_then(|i| c.new.get(i)),
        });
        let base = match kind {
            RowKind::Equal => Style::new(),
            _ if self.theme.diff_text_colored() => self.theme.diff_sign(added).remove_modifier(ratatui::style::Modifier::BOLD),
            _ => Style::new(),
        };
        let pieces: Vec<(Style, &str)> = match syntax {
            Some(line) if line.iter().map(|(_, t)| t.len()).sum::<usize>() == text.len() => {
                line.iter().map(|(s, t)| (if kind == RowKind::Equal || !self.theme.diff_text_colored() { *s } else { base }, t.as_str())).collect()
            }
            _ => vec![(base, text)],
        };
        let emph_style = self.theme.diff_emph(added);
        let mut spans = vec![sign];
        let mut offset = 0;
        let mut budget = width.saturating_sub(1);
        'outer: for (style, piece) in pieces {
            // Split the piece at emphasis boundaries.
            let mut cuts = vec![0, piece.len()];
            for r in emph {
                for b in [r.start, r.end] {
                    if b > offset && b < offset + piece.len() {
                        cuts.push(b - offset);
                    }
                }
            }
            cuts.sort_unstable();
            cuts.dedup();
            for w in cuts.windows(2) {
                let (a, b) = (w[0], w[1]);
                let Some(seg) = piece.get(a..b) else { continue };
                let at = offset + a;
                let emphasized = emph.iter().any(|r| r.start <= at && at < r.end);
                let st = if emphasized { style.patch(emph_style) } else { style };
                let n = super::text::width(seg);
                if n > budget {
                    spans.push(Span::styled(super::text::take(seg, budget).to_string(), st));
                    break 'outer;
                }
                budget -= n;
                spans.push(Span::styled(seg.to_string(), st));
            }
            offset += piece.len();
        }
        spans
    }

    fn finish_line(&self, spans: Vec<Span<'static>>, kind: RowKind) -> Line<'static> {
        let line = Line::from(spans);
        match kind {
            RowKind::Equal => line,
            RowKind::Insert => line.style(self.theme.diff_line_bg(true)),
            RowKind::Delete => line.style(self.theme.diff_line_bg(false)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn word_emphasis_marks_only_changed_words() {
        let doc = DiffDocument::new("def f(x):\n    return x + 1\n", "def f(x):\n    return x + 2\n", 3);
        assert_eq!((doc.added, doc.removed), (1, 1));
        let ins = doc.rows.iter().find_map(|r| match r {
            DiffRow::Line { kind: RowKind::Insert, text, emph, .. } => Some((text.clone(), emph.clone())),
            _ => None,
        });
        let (text, emph) = ins.unwrap();
        assert_eq!(emph.len(), 1);
        assert_eq!(&text[emph[0].clone()], "2");
    }

    #[test]
    fn side_by_side_pairs_replacements() {
        let doc = DiffDocument::new("a\nb\nc\n", "a\nB\nc\nd\n", 1);
        // hunk, a, (b|B), c, (-|d)
        assert_eq!(doc.pairs.len(), 5);
        assert!(doc.pairs.iter().any(|(l, r)| l.is_some() && r.is_some() && l != r));
        assert!(doc.pairs.iter().any(|(l, r)| l.is_none() && r.is_some()));
    }

    #[test]
    fn equal_texts_give_no_rows() {
        assert!(DiffDocument::new("x\n", "x\n", 3).is_empty());
    }
}

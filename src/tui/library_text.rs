//! How an action library becomes text: to show (source with its description and notes as
//! Python comments, so one highlighted view carries everything), to diff between versions, and
//! to edit in $EDITOR and read back.

use crate::run::events::{LearnedAction, Library, ProposalKind, ReviewRequest};

/// One function as shown and diffed: its source, then the description and notes as comments.
pub fn action_text(action: &LearnedAction) -> String {
    let mut out = action.source.trim_end().to_string();
    out.push('\n');
    if !action.description.trim().is_empty() {
        out.push_str("\n# Description:\n");
        // Wrapped so a diff of a changed description stays readable at 80 columns.
        for line in super::text::wrap(action.description.trim(), 64) {
            out.push_str(&format!("#   {line}\n"));
        }
    }
    if !action.notes.is_empty() {
        out.push_str("\n# Notes:\n");
        for note in &action.notes {
            for (k, line) in super::text::wrap(note.trim(), 62).into_iter().enumerate() {
                out.push_str(&format!("#   {} {line}\n", if k == 0 { "-" } else { " " }));
            }
        }
    }
    out
}

/// The usage example as comment lines (it is a trajectory, not code).
pub fn usage_text(lib: &Library) -> String {
    let mut out = String::new();
    if !lib.usage.trim().is_empty() {
        out.push_str("# Usage example:\n");
        for line in lib.usage.trim().lines() {
            out.push_str(&format!("#   {line}\n"));
        }
    }
    if !lib.policy.is_empty() {
        out.push_str("\n# Policy:\n");
        for p in &lib.policy {
            out.push_str(&format!("#   - {p}\n"));
        }
    }
    out
}

/// The whole library as one document, functions in order, usage last.
pub fn library_text(lib: &Library) -> String {
    let mut parts: Vec<String> = lib.actions.iter().map(action_text).collect();
    let usage = usage_text(lib);
    if !usage.is_empty() {
        parts.push(usage);
    }
    parts.join("\n\n")
}

/// Split Python source into top-level functions: (name, source). Text before the first `def`
/// (imports, comments) is attached to the first function.
pub fn split_functions(source: &str) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = Vec::new();
    let mut preamble = String::new();
    for line in source.lines() {
        let name = line.strip_prefix("def ").and_then(|rest| rest.split('(').next()).map(|n| n.trim().to_string());
        match name {
            Some(n) if !n.is_empty() => {
                let mut body = std::mem::take(&mut preamble);
                body.push_str(line);
                body.push('\n');
                out.push((n, body));
            }
            _ => match out.last_mut() {
                Some((_, body)) => {
                    body.push_str(line);
                    body.push('\n');
                }
                None => {
                    preamble.push_str(line);
                    preamble.push('\n');
                }
            },
        }
    }
    for (_, body) in &mut out {
        let trimmed = body.trim_end().to_string();
        *body = trimmed + "\n";
    }
    out
}

/// The library the engine would get from an edited proposal (used only to re-diff and show it;
/// the engine applies the edit itself). Plan: the note replaced; code: edited functions replace
/// or join the current ones (Creation replaces the whole set).
pub fn apply_edit(req: &ReviewRequest, text: &str) -> Library {
    if req.kind == ProposalKind::Plan {
        let mut lib = req.current.clone();
        if let Ok((target, note)) = crate::run::edit_seed::plan_edit_target(req, text) {
            if let Some(a) = lib.actions.iter_mut().find(|a| a.name == target) {
                a.notes.push(note);
            }
        }
        return lib;
    }
    let mut lib = if req.kind == ProposalKind::Creation { Library { actions: Vec::new(), ..req.proposed.clone() } } else { req.current.clone() };
    for (name, source) in split_functions(text) {
        let description = req.proposed.get(&name).or_else(|| req.current.get(&name)).map(|a| a.description.clone()).unwrap_or_default();
        let notes = req.current.get(&name).map(|a| a.notes.clone()).unwrap_or_default();
        match lib.actions.iter_mut().find(|a| a.name == name) {
            Some(a) => a.source = source,
            None => lib.actions.push(LearnedAction { name, source, description, notes }),
        }
    }
    lib
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_top_level_functions() {
        let src = "# helpers\ndef a(x):\n    return x\n\n\ndef b():\n    pass\n";
        let f = split_functions(src);
        assert_eq!(f.len(), 2);
        assert_eq!(f[0].0, "a");
        assert!(f[0].1.starts_with("# helpers\ndef a"));
        assert_eq!(f[1].1, "def b():\n    pass\n");
    }
}

//! The text a person starts from when editing a proposal, the same at every reviewer (the TUI,
//! the console prompt, decision files written by other tools): for a Plan the note it adds to its
//! target, for code the source of the new or changed functions, for a proposal that failed its
//! check the code that failed.

use std::fmt::Write as _;

use super::events::{Library, ProposalKind, ReviewRequest};

/// What to edit, and whether it is a note (plain text) rather than Python.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EditSeed {
    pub text: String,
    pub is_note: bool,
}

impl EditSeed {
    /// The file suffix an editor should see, so that it highlights what it is given.
    pub fn suffix(&self) -> &'static str {
        if self.is_note {
            ".txt"
        } else {
            ".py"
        }
    }
}

/// Names of functions that are new or changed in `proposed` compared with `current`.
pub fn changed_functions(current: &Library, proposed: &Library) -> Vec<String> {
    proposed.actions.iter().filter(|p| current.get(&p.name).is_none_or(|c| c != *p)).map(|p| p.name.clone()).collect()
}

/// The note a Plan proposal adds to its target function (the last note not already there).
pub fn plan_note(req: &ReviewRequest) -> Option<String> {
    let target = req.target.as_deref()?;
    let proposed = req.proposed.get(target)?;
    let existing = req.current.get(target).map(|a| a.notes.clone()).unwrap_or_default();
    proposed.notes.iter().rev().find(|n| !existing.contains(n)).or(proposed.notes.last()).cloned()
}

/// A Plan edit as a person writes it: the function the note goes to, when a line
/// `function: NAME` before the note names one, and the note. Lines starting with `#` are left
/// out (the seed of a note that named no function explains itself in them).
pub fn read_plan_edit(text: &str) -> (Option<String>, String) {
    let mut function = None;
    let mut note: Vec<&str> = Vec::new();
    for line in text.lines().filter(|l| !l.trim_start().starts_with('#')) {
        let before_note = note.iter().all(|l| l.trim().is_empty());
        match line.trim().strip_prefix("function:") {
            Some(name) if before_note && function.is_none() => function = Some(name.trim().to_string()),
            _ => note.push(line),
        }
    }
    (function, note.join("\n").trim().to_string())
}

/// The function a Plan edit's note goes to and the note, or why the edit cannot be applied:
/// the function named on its `function:` line, else the proposal's target, must be one of the
/// library's.
pub fn plan_edit_target(req: &ReviewRequest, text: &str) -> Result<(String, String), String> {
    let (named, note) = read_plan_edit(text);
    if note.is_empty() {
        return Err("the note is empty".into());
    }
    let names: Vec<&str> = req.current.actions.iter().map(|a| a.name.as_str()).collect();
    let choose = || match names.as_slice() {
        [] => "the library has no function to put a note on: reject this proposal".to_string(),
        _ => format!("write the function the note belongs to on a line `function: NAME` before it, one of: {}", names.join(", ")),
    };
    let target = match named.or_else(|| req.target.clone()) {
        Some(t) if !t.is_empty() => t,
        _ => return Err(format!("the note names no function: {}", choose())),
    };
    if !names.contains(&target.as_str()) {
        return Err(format!("the library has no function '{target}': {}", choose()));
    }
    Ok((target, note))
}

/// What a person edits when a Plan's note names no function of `library`: the note under a
/// `function:` line to fill in, or, in a library without functions, the note as a comment
/// above the functions to write (such a proposal is put to the reviewer as code).
pub fn orphan_note_seed(library: &Library, named: Option<&str>, note: &str) -> String {
    let named = named.unwrap_or("none");
    let names: Vec<&str> = library.actions.iter().map(|a| a.name.as_str()).collect();
    if names.is_empty() {
        let note: String = note.lines().map(|l| format!("#   {l}\n")).collect();
        return format!(
            "# The learner proposed a note (on: {named}), but the library has no function to put it on.\n# The note:\n{note}#\n# Write the function it is about below (its code, with the basic actions), or reject this proposal.\n"
        );
    }
    format!(
        "# The learner's note names no function of the library (it named: {named}).\n# Write the function it belongs to after `function:`; the library has\n#   {}\n# Lines that start with # are not part of the note.\nfunction: \n{}\n",
        names.join(", "),
        note.trim()
    )
}

/// What a person edits when the learner's answer could not be read: its text as comments, and
/// the code read from it (`code`, maybe none), to be written into functions.
pub fn unreadable_seed(reason: &str, reply: &str, code: &str) -> String {
    let mut out = format!("# The learner's answer could not be read as a proposal: {}\n", reason.lines().next().unwrap_or(""));
    out.push_str("# Write the functions it meant as Python (its text follows as comments), or reject it.\n#\n");
    for l in reply.lines() {
        out.push_str(&if l.trim().is_empty() { "#\n".to_string() } else { format!("# {l}\n") });
    }
    if !code.trim().is_empty() {
        out.push('\n');
        out.push_str(code.trim_end());
        out.push('\n');
    }
    out
}

/// What a person edits when the learner's answer could not be read in a run that learns notes
/// only: its text as comments, and a note to write under a `function:` line (filled with
/// `function`, the one the error case is about, when there is one) that names one of
/// `library`'s functions.
pub fn unreadable_note_seed(reason: &str, reply: &str, library: &Library, function: Option<&str>) -> String {
    let names: Vec<&str> = library.actions.iter().map(|a| a.name.as_str()).collect();
    let mut out = format!(
        "# The learner's answer could not be read as a proposal: {}
",
        reason.lines().next().unwrap_or("")
    );
    out.push_str(
        "# This run learns notes only: write the note it meant below, after the function it goes on
",
    );
    let _ = writeln!(out, "# (one of: {}), or reject it. Its text follows as comments.", names.join(", "));
    out.push_str(
        "# Lines that start with # are not part of the note.
#
",
    );
    for l in reply.lines() {
        out.push_str(&if l.trim().is_empty() { "#\n".to_string() } else { format!("# {l}\n") });
    }
    let _ = writeln!(out, "function: {}", function.unwrap_or(""));
    out
}

/// The text a person edits for `req`.
pub fn edit_seed(req: &ReviewRequest) -> EditSeed {
    let code = |text: String| EditSeed { text, is_note: false };
    if let Some(failed) = &req.failed_check {
        // The code that failed its check (or the note, or the answer) is what there is to put
        // into shape.
        return EditSeed { text: failed.code.clone(), is_note: req.kind == ProposalKind::Plan };
    }
    if req.kind == ProposalKind::Plan {
        return EditSeed { text: plan_note(req).unwrap_or_default(), is_note: true };
    }
    let changed = changed_functions(&req.current, &req.proposed);
    if req.kind == ProposalKind::Creation || changed.is_empty() {
        return code(req.proposed.module_source());
    }
    let sources: Vec<String> = req.proposed.actions.iter().filter(|a| changed.contains(&a.name)).map(|a| format!("{}\n", a.source.trim_end())).collect();
    code(sources.join("\n\n"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::{FailedCheck, LearnedAction};

    fn action(name: &str, notes: &[&str]) -> LearnedAction {
        LearnedAction {
            name: name.into(),
            source: format!("def {name}(b):\n    Pickup(b)\n"),
            description: String::new(),
            notes: notes.iter().map(|n| n.to_string()).collect(),
        }
    }

    fn request(kind: ProposalKind, current: Vec<LearnedAction>, proposed: Vec<LearnedAction>, target: Option<&str>) -> ReviewRequest {
        ReviewRequest {
            iteration: 1,
            candidate: 0,
            kind,
            target: target.map(String::from),
            reason: None,
            failed_case: None,
            test_case: None,
            current: Library { actions: current, ..Library::default() },
            proposed: Library { actions: proposed, ..Library::default() },
            edit_error: None,
            mu: None,
            current_mu: None,
            failed_check: None,
            allowed_imports: Vec::new(),
        }
    }

    #[test]
    fn a_plan_starts_from_its_targets_new_note_even_when_another_function_has_notes() {
        let current = vec![action("lift", &["old note on lift"]), action("carry", &["kept"])];
        let proposed = vec![action("lift", &["old note on lift"]), action("carry", &["kept", "the new note"])];
        let seed = edit_seed(&request(ProposalKind::Plan, current, proposed, Some("carry")));
        assert_eq!(seed, EditSeed { text: "the new note".into(), is_note: true });
        assert_eq!(seed.suffix(), ".txt");
    }

    #[test]
    fn an_update_starts_from_the_changed_functions_and_a_failed_check_from_its_code() {
        let mut changed = action("carry", &[]);
        changed.source = "def carry(b):\n    Putdown(b)\n".into();
        let req = request(ProposalKind::Update, vec![action("lift", &[]), action("carry", &[])], vec![action("lift", &[]), changed], Some("carry"));
        assert_eq!(edit_seed(&req), EditSeed { text: "def carry(b):\n    Putdown(b)\n".into(), is_note: false });
        let mut failed = req.clone();
        failed.failed_check = Some(FailedCheck { error: "NameError".into(), reply: String::new(), code: "def broken(:\n".into(), failed: Default::default() });
        assert_eq!(edit_seed(&failed).text, "def broken(:\n");
        let creation = request(ProposalKind::Creation, vec![], vec![action("lift", &[])], None);
        assert_eq!(edit_seed(&creation).text, creation.proposed.module_source());
    }
}

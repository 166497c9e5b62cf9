//! The text a person starts from when editing a proposal, the same at every reviewer (the TUI,
//! the console prompt, decision files written by other tools): for a Plan the note it adds to its
//! target, for code the source of the new or changed functions, for a proposal that failed its
//! check the code that failed.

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

/// The text a person edits for `req`.
pub fn edit_seed(req: &ReviewRequest) -> EditSeed {
    let code = |text: String| EditSeed { text, is_note: false };
    if let Some(failed) = &req.failed_check {
        // The code that failed its check is what there is to put into shape.
        return code(failed.code.clone());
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
        failed.failed_check = Some(FailedCheck { error: "NameError".into(), reply: String::new(), code: "def broken(:\n".into() });
        assert_eq!(edit_seed(&failed).text, "def broken(:\n");
        let creation = request(ProposalKind::Creation, vec![], vec![action("lift", &[])], None);
        assert_eq!(edit_seed(&creation).text, creation.proposed.module_source());
    }
}

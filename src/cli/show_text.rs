//! `learnact show DIR` without a terminal (`show DIR | less`, `show DIR </dev/null`): the run's
//! summary as Markdown on stdout instead of the UI, as `compare` does: where it stands (the
//! sentence `learnact runs` gives it), its settings, the test results, the best μ per
//! iteration, what reviewers decided and the learned library.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;

use crate::run::compare::RunSummary;
use crate::run::liveness;
use crate::run::names::candidate_letter;
use crate::run::store::{read_log, results_markdown, reviews_markdown, RunDir};

use super::runs::status_of;

/// The summary of the run in `dir`.
pub fn summary(dir: &Path) -> Result<String> {
    let run = RunDir::open(dir)?;
    let records = if run.events_path().exists() { read_log(&run.events_path())?.records } else { Vec::new() };
    let (status, waiting) = status_of(liveness::is_live(dir), &records);
    let s = RunSummary::load(dir, "A")?;
    let mut out = format!("# Run {}\n\n", s.name());
    let rows = [
        ("directory", format!("`{}`", dir.display())),
        ("environment", s.env.clone()),
        ("method", s.method.clone()),
        ("agent model", s.agent_model.clone()),
        ("learner model", s.learner_model.clone()),
        ("status", status),
    ];
    out.push_str("| | |\n|---|---|\n");
    for (label, value) in rows {
        let _ = writeln!(out, "| {label} | {} |", value.replace('|', "\\|"));
    }
    if waiting.count > 0 {
        let _ = writeln!(out, "\nDecide the waiting review(s) with `learnact show --follow {} --review`.", dir.display());
    }
    if !s.curve.is_empty() {
        out.push_str("\n## Best μ per iteration\n\n| iteration | candidate | μ | training success | step accuracy |\n|---|---|---|---|---|\n");
        for p in &s.curve {
            // Named by letter, as every screen and the events' readers name candidates.
            let letter = candidate_letter(p.candidate);
            let _ = match p.scores {
                Some(s) => writeln!(out, "| {} | {letter} | {:.3} | {:.2} | {:.2} |", p.iteration, s.mu, s.p_succ, s.p_stepacc),
                // The proposal's scores are not the adopted edit's.
                None => writeln!(out, "| {} | {letter} (a person's edit) | not scored | – | – |", p.iteration),
            };
        }
    }
    out.push_str(&reviews_markdown(&records));
    match &s.results {
        Some(results) => {
            out.push('\n');
            out.push_str(&results_markdown(results).replacen("# Results", "## Results", 1));
        }
        None => out.push_str("\nNo test results yet.\n"),
    }
    let library = s.library_source();
    if library.trim().is_empty() {
        out.push_str("\nNo learned actions.\n");
    } else {
        let _ = write!(out, "\n## Learned library\n\n```python\n{}\n```\n", library.trim_end());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::{Event, PersonEdit};
    use crate::run::store::EventLog;
    use crate::shared::Library;

    #[test]
    fn an_iteration_adopted_not_scored_says_so_in_the_best_mu_table() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("run.toml"), "env = \"gripper\"\nmethod = \"learnact\"\n").unwrap();
        let (mut log, _) = EventLog::open(&dir.path().join("events.jsonl")).unwrap();
        let adopted = |iteration: u32, mu: Option<f64>, unscored: bool| Event::LibraryAdopted {
            iteration,
            candidate: 1,
            version: iteration,
            mu,
            library: Library::default(),
            by_person: unscored.then_some(PersonEdit::Edited),
            unscored,
        };
        let scored = |iteration, mu| Event::CandidateScored { iteration, candidate: 1, p_succ: 1.0, p_stepacc: mu - 1.0, mu };
        for event in [scored(0, 1.5), adopted(0, Some(1.5), false), scored(1, 2.0), adopted(1, None, true)] {
            log.append(event).unwrap();
        }
        let md = summary(dir.path()).unwrap();
        assert!(md.contains("| 0 | B | 1.500 | 1.00 | 0.50 |"), "{md}");
        assert!(md.contains("| 1 | B (a person's edit) | not scored | – | – |"), "{md}");
        assert!(!md.contains("2.000"), "the proposal's μ is not the edit's: {md}");
    }
}

//! Review decisions through the run directory, so that a person in another terminal (or on
//! another SSH session) can answer a run that has no reviewer of its own. The protocol is a
//! file per review: `reviews/<review>.json`, created atomically and never overwritten, so the
//! first decision wins and a writer killed mid-write leaves no decision at all (only a hidden
//! temporary file, which nobody reads). The engine still records every decision as an event;
//! the file is only the ballot box. `docs/review-protocol.md` describes it for other tools.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::events::ReviewDecision;
use super::store::now_ms;

/// The folder of decision files inside a run directory.
pub fn reviews_dir(run_dir: &Path) -> PathBuf {
    run_dir.join("reviews")
}

/// Where the decision for `review` is (or will be) filed.
pub fn decision_path(run_dir: &Path, review: u64) -> PathBuf {
    reviews_dir(run_dir).join(format!("{review}.json"))
}

/// A decision as it is filed: what was decided, by whom, when.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FiledDecision {
    pub decision: ReviewDecision,
    /// Who decided, as the run's History shows it: `alice@box (attach)`, `tui`, `rule:gain`.
    pub reviewer: String,
    #[serde(default)]
    pub time_ms: u64,
}

/// The outcome of filing a decision.
#[derive(Debug, Clone, PartialEq)]
pub enum Filing {
    /// This decision is the one that counts.
    Filed,
    /// Someone decided first; theirs counts.
    AlreadyDecided(FiledDecision),
}

/// What is in the ballot box for one review.
#[derive(Debug, Clone, PartialEq)]
pub enum Ballot {
    Empty,
    Decided(FiledDecision),
    /// A file that is not a decision (written by hand, or damaged). It has been moved aside to
    /// `set_aside` so that a proper decision can still be filed.
    Garbled {
        reason: String,
        set_aside: PathBuf,
    },
}

#[derive(Debug, thiserror::Error)]
#[error("cannot file the decision in {path}: {error}")]
pub struct FilingError {
    pub path: String,
    pub error: String,
}

/// Files `decision` for `review` unless a decision is already there. Atomic: the text is
/// written and synced to a temporary file which is then linked to its final name, and that
/// link fails if the name exists.
pub fn file_decision(run_dir: &Path, review: u64, decision: &ReviewDecision, reviewer: &str) -> Result<Filing, FilingError> {
    let dir = reviews_dir(run_dir);
    let err = |e: &dyn std::fmt::Display| FilingError { path: dir.display().to_string(), error: e.to_string() };
    fs::create_dir_all(&dir).map_err(|e| err(&e))?;
    let filed = FiledDecision { decision: decision.clone(), reviewer: reviewer.to_string(), time_ms: now_ms() };
    let text = serde_json::to_string_pretty(&filed).map_err(|e| err(&e))?;
    let mut tmp = tempfile::Builder::new().prefix(&format!(".{review}.")).suffix(".tmp").tempfile_in(&dir).map_err(|e| err(&e))?;
    tmp.write_all(text.as_bytes()).map_err(|e| err(&e))?;
    tmp.as_file().sync_all().map_err(|e| err(&e))?;
    let path = decision_path(run_dir, review);
    match tmp.persist_noclobber(&path) {
        Ok(_) => Ok(Filing::Filed),
        Err(e) if e.error.kind() == std::io::ErrorKind::AlreadyExists => match read_ballot(run_dir, review) {
            Ballot::Decided(first) => Ok(Filing::AlreadyDecided(first)),
            // The file in the way was not a decision and has been moved aside: try once more.
            Ballot::Garbled { .. } | Ballot::Empty => match e.file.persist_noclobber(&path) {
                Ok(_) => Ok(Filing::Filed),
                Err(e) => match read_ballot(run_dir, review) {
                    Ballot::Decided(first) => Ok(Filing::AlreadyDecided(first)),
                    _ => Err(err(&e.error)),
                },
            },
        },
        Err(e) => Err(err(&e.error)),
    }
}

/// Reads the decision filed for `review`, if any. A file that does not parse is renamed to
/// `<review>.garbled-<time>` and reported, so it can neither block nor be taken for a decision.
pub fn read_ballot(run_dir: &Path, review: u64) -> Ballot {
    let path = decision_path(run_dir, review);
    let bytes = match fs::read(&path) {
        Ok(b) => b,
        Err(_) => return Ballot::Empty,
    };
    // A decision is small; a huge file is not one (and is not read into a parser whole).
    const MAX_DECISION_BYTES: usize = 4 << 20;
    let parsed = if bytes.len() > MAX_DECISION_BYTES {
        Err(format!("it is {} bytes long, more than a decision can be", bytes.len()))
    } else {
        serde_json::from_slice::<FiledDecision>(&bytes).map_err(|e| e.to_string())
    };
    match parsed {
        Ok(d) => Ballot::Decided(d),
        Err(reason) => {
            let set_aside = reviews_dir(run_dir).join(format!("{review}.garbled-{}", now_ms()));
            match fs::rename(&path, &set_aside) {
                Ok(()) => Ballot::Garbled { reason, set_aside },
                // Someone else moved it (or replaced it) meanwhile: look again next time.
                Err(_) => Ballot::Empty,
            }
        }
    }
}

/// The name a person is recorded under when they decide from another terminal.
pub fn local_reviewer_name(via: &str) -> String {
    let user = std::env::var("USER").or_else(|_| std::env::var("LOGNAME")).unwrap_or_else(|_| "someone".into());
    let host = fs::read_to_string("/proc/sys/kernel/hostname").or_else(|_| fs::read_to_string("/etc/hostname")).unwrap_or_default();
    let host = host.trim();
    if host.is_empty() {
        format!("{user} ({via})")
    } else {
        format!("{user}@{host} ({via})")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("learnact-review-files-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_filed_decision_reads_back() {
        let dir = run_dir("roundtrip");
        assert_eq!(read_ballot(&dir, 7), Ballot::Empty);
        let edit = ReviewDecision::edit("def f():\n    pass\n");
        assert_eq!(file_decision(&dir, 7, &edit, "ann").unwrap(), Filing::Filed);
        match read_ballot(&dir, 7) {
            Ballot::Decided(d) => {
                assert_eq!(d.decision, edit);
                assert_eq!(d.reviewer, "ann");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn the_first_of_two_decisions_wins() {
        let dir = run_dir("first");
        assert_eq!(file_decision(&dir, 1, &ReviewDecision::Accept, "ann").unwrap(), Filing::Filed);
        match file_decision(&dir, 1, &ReviewDecision::Reject, "bob").unwrap() {
            Filing::AlreadyDecided(d) => {
                assert_eq!(d.reviewer, "ann");
                assert_eq!(d.decision, ReviewDecision::Accept);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn decisions_filed_at_once_from_many_threads_have_one_winner() {
        let dir = run_dir("race");
        let winners: Vec<bool> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..16)
                .map(|i| {
                    let dir = dir.clone();
                    s.spawn(move || {
                        let d = if i % 2 == 0 { ReviewDecision::Accept } else { ReviewDecision::Reject };
                        file_decision(&dir, 3, &d, &format!("viewer{i}")).unwrap() == Filing::Filed
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(winners.iter().filter(|w| **w).count(), 1, "{winners:?}");
        let Ballot::Decided(d) = read_ballot(&dir, 3) else { panic!("no decision") };
        let winner = winners.iter().position(|w| *w).unwrap();
        assert_eq!(d.reviewer, format!("viewer{winner}"));
    }

    #[test]
    fn a_writer_that_died_mid_write_leaves_no_decision() {
        let dir = run_dir("torn");
        fs::create_dir_all(reviews_dir(&dir)).unwrap();
        // What a killed writer leaves: its temporary file, half written.
        fs::write(reviews_dir(&dir).join(".4.abc123.tmp"), br#"{"decision":{"decision":"acc"#).unwrap();
        assert_eq!(read_ballot(&dir, 4), Ballot::Empty);
        assert_eq!(file_decision(&dir, 4, &ReviewDecision::Reject, "bob").unwrap(), Filing::Filed);
    }

    #[test]
    fn a_garbled_decision_is_set_aside_and_does_not_block_a_real_one() {
        let dir = run_dir("garbled");
        fs::create_dir_all(reviews_dir(&dir)).unwrap();
        fs::write(decision_path(&dir, 5), "accept please").unwrap();
        match read_ballot(&dir, 5) {
            Ballot::Garbled { reason, set_aside } => {
                assert!(!reason.is_empty());
                assert!(set_aside.exists());
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(read_ballot(&dir, 5), Ballot::Empty);
        fs::write(decision_path(&dir, 5), r#"{"decision":{"decision":"maybe"},"reviewer":"x"}"#).unwrap();
        // Filing over a garbled file moves it aside and files.
        assert_eq!(file_decision(&dir, 5, &ReviewDecision::Accept, "ann").unwrap(), Filing::Filed);
        assert!(matches!(read_ballot(&dir, 5), Ballot::Decided(d) if d.reviewer == "ann"));
    }

    #[test]
    fn a_huge_file_is_not_a_decision() {
        let dir = run_dir("huge");
        fs::create_dir_all(reviews_dir(&dir)).unwrap();
        fs::write(decision_path(&dir, 6), vec![b'['; 5 << 20]).unwrap();
        assert!(matches!(read_ballot(&dir, 6), Ballot::Garbled { .. }));
    }
}

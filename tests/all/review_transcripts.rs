//! Transcripts carry the review decisions: real runs made by the binary (gripper, the offline
//! model, no terminal), their reviews decided through the run directory as a person attached
//! from elsewhere would (`docs/review-protocol.md`), then `export --transcripts md` read back.
//! Each review says what was proposed and what was decided, under the candidate's short name;
//! an edit says it is a person's, and one adopted unscored says "not scored".

use std::path::Path;
use std::process::Child;
use std::time::{Duration, Instant};

use learnact::run::events::{Event, EventRecord, ReviewDecision, ReviewRequest};
use learnact::run::names::proposal_name;
use learnact::run::review_files::file_decision;

use super::support::{fresh_dir, headless_gripper, log_records, run_learnact};

fn start(run: &Path, mode: &str, samples: &str) -> Child {
    headless_gripper(run, mode, samples).env_remove("CI").spawn().unwrap()
}

fn records(run: &Path) -> Vec<EventRecord> {
    log_records(run)
}

/// Decides each review as it waits with `decide` (given its request and how many came before)
/// until the run's process ends; returns the log.
fn decide_until_done(mut child: Child, run: &Path, decide: impl Fn(&ReviewRequest, usize) -> ReviewDecision) -> Vec<EventRecord> {
    let start = Instant::now();
    let mut decided: Vec<u64> = Vec::new();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            let _ = std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err);
            assert!(status.success(), "the run failed: {err}");
            break;
        }
        for r in records(run) {
            if let Event::ReviewRequested { review, request } = r.event {
                if !decided.contains(&review) {
                    let _ = file_decision(run, review, &decide(&request, decided.len()), "ann").unwrap();
                    decided.push(review);
                }
            }
        }
        assert!(start.elapsed() < Duration::from_secs(300), "the run did not finish");
        std::thread::sleep(Duration::from_millis(50));
    }
    records(run)
}

/// A person's edit of a proposal: its functions with a comment of theirs.
fn edited(request: &ReviewRequest) -> String {
    let source = request.proposed.module_source();
    let (head, body) = source.split_once('\n').unwrap();
    format!("{head}\n    # checked by ann\n{body}")
}

fn transcript(run: &Path) -> String {
    let out = run_learnact(&["export", run.to_str().unwrap(), "--transcripts", "md"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// The section of the transcript about one review: from its heading to the next section.
fn section<'a>(md: &'a str, name: &str) -> &'a str {
    let at = md.find(&format!("\n## Review: {name} ")).unwrap_or_else(|| panic!("no review of {name} in:\n{md}"));
    let rest = &md[at + 1..];
    &rest[..rest[3..].find("\n## ").map(|i| i + 3).unwrap_or(rest.len())]
}

#[test]
fn each_review_says_what_was_proposed_and_what_was_decided() {
    let dir = fresh_dir("review-transcripts", "each");
    let run = dir.join("run");
    // The first proposal rejected, the second edited, the rest accepted.
    let log = decide_until_done(start(&run, "each", "3"), &run, |request, n| match n {
        0 => ReviewDecision::Reject,
        1 => ReviewDecision::edit(edited(request)),
        _ => ReviewDecision::Accept,
    });
    let asked: Vec<ReviewRequest> =
        log.iter().filter_map(|r| if let Event::ReviewRequested { request, .. } = &r.event { Some(request.clone()) } else { None }).collect();
    assert!(asked.len() >= 3, "three proposals were asked about: {}", asked.len());
    let md = transcript(&run);
    assert_eq!(md.matches("\n## Review: ").count(), asked.len(), "every review:\n{md}");

    let rejected = section(&md, &proposal_name(asked[0].iteration, asked[0].candidate));
    assert!(rejected.contains("(Creation)") && rejected.contains("**Decision:** rejected by ann."), "{rejected}");
    assert!(rejected.contains("```diff") && rejected.contains("+def "), "what was proposed is shown: {rejected}");
    assert!(!rejected.contains("**Adopted**"), "{rejected}");

    let edit = section(&md, &proposal_name(asked[1].iteration, asked[1].candidate));
    assert!(edit.contains("**Decision:** edited by a person (ann), scored before it could be adopted:"), "{edit}");
    assert!(edit.contains("# checked by ann"), "the person's own text: {edit}");

    let accepted = section(&md, &proposal_name(asked[2].iteration, asked[2].candidate));
    assert!(accepted.contains("**Decision:** accepted by ann."), "{accepted}");

    let jsonl = run_learnact(&["export", run.to_str().unwrap(), "--transcripts", "jsonl"]);
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&jsonl.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let reviews: Vec<&serde_json::Value> = lines.iter().filter(|l| l["kind"] == "review").collect();
    assert_eq!(reviews.len(), asked.len(), "for tools too");
    assert_eq!((reviews[0]["decision"]["decision"].as_str(), reviews[1]["decision"]["decision"].as_str()), (Some("reject"), Some("edit")));
    assert_eq!(reviews[1]["decision"]["reviewer"], "ann");

    // The adopted candidate's review says which version it became; the others do not. An
    // iteration that keeps its incumbent adopts nothing a review let through.
    let adopted: Vec<(u32, u32, u32)> = log
        .iter()
        .filter_map(|r| if let Event::LibraryAdopted { iteration, candidate, version, .. } = r.event { Some((iteration, candidate, version)) } else { None })
        .collect();
    assert!(!adopted.is_empty(), "a library was adopted");
    let names: Vec<String> = asked.iter().map(|r| proposal_name(r.iteration, r.candidate)).collect();
    let unique: std::collections::BTreeSet<&String> = names.iter().collect();
    assert_eq!(unique.len(), names.len(), "one review per proposal: {names:?}");
    let mut said_adopted = 0;
    for (request, name) in asked.iter().zip(&names) {
        let review = section(&md, name);
        let version = adopted.iter().find(|(i, c, _)| (*i, *c) == (request.iteration, request.candidate)).map(|a| a.2);
        match version {
            Some(v) => {
                assert!(review.contains(&format!("**Adopted** as library v{v} (μ ")), "{name} became v{v}:\n{review}");
                assert_eq!(review.matches("**Adopted**").count(), 1, "{review}");
                said_adopted += 1;
            }
            None => assert!(!review.contains("**Adopted**"), "{name} was not adopted:\n{review}"),
        }
    }
    let edited_one = &names[1];
    if let Some(&(_, _, v)) = adopted.iter().find(|(i, c, _)| (*i, *c) == (asked[1].iteration, asked[1].candidate)) {
        assert!(section(&md, edited_one).contains(&format!("**Adopted** as library v{v} (μ ")) && section(&md, edited_one).contains(", edited by a person)."));
    }
    assert!(said_adopted >= 1, "the first adoption is of a reviewed proposal: {adopted:?}");
    assert_eq!(md.matches("**Adopted**").count(), said_adopted, "only the adopted reviews say so:\n{md}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_edit_adopted_without_scoring_says_not_scored() {
    let dir = fresh_dir("review-transcripts", "best");
    let run = dir.join("run");
    let log = decide_until_done(start(&run, "best", "2"), &run, |request, _| ReviewDecision::Edit { text: edited(request), unscored: true });
    let asked = log.iter().find_map(|r| if let Event::ReviewRequested { request, .. } = &r.event { Some(request.clone()) } else { None }).unwrap();
    let md = transcript(&run);
    let review = section(&md, &proposal_name(asked.iteration, asked.candidate));
    assert!(review.contains("Scored before the question: μ "), "a winner in best mode is scored first: {review}");
    assert!(review.contains("**Decision:** edited by a person (ann), to be adopted not scored:"), "{review}");
    assert!(review.contains("**Adopted** as library v") && review.contains("(not scored, edited by a person)."), "{review}");
    // results.md and `show` count it as edited and say it was adopted not scored.
    let name = proposal_name(asked.iteration, asked.candidate);
    let said = format!("is a person's edit of {name} adopted **not scored**");
    let results = std::fs::read_to_string(run.join("results.md")).unwrap();
    assert!(results.contains("**Reviews:** 1 asked: 0 accepted, 0 rejected, 1 edited, 0 rescued.") && results.contains(&said), "{results}");
    let show = run_learnact(&["show", run.to_str().unwrap()]);
    let show = String::from_utf8_lossy(&show.stdout);
    assert!(show.contains("1 edited") && show.contains(&said), "{show}");
    let _ = std::fs::remove_dir_all(&dir);
}

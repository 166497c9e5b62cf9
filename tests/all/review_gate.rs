//! The human review gate inside the engine, with a scripted reviewer: every proposal is asked
//! about in `each` mode, rejected proposals never enter the pool, an invalid edit comes back to
//! the reviewer with the reason, a valid edit replaces the proposal, every decision is an event;
//! in `best` mode only winners are asked about, and a rejected winner gives way to the next.

use std::sync::Arc;

use learnact::learn::learnact::learn;
use learnact::learn::review::{ReviewMode, ScriptedReviewer};
use learnact::learn::settings::{Method, Preset, RunSettings};
use learnact::learn::Context;
use learnact::run::events::{Event, EventRecord, ProposalKind, ReviewDecision};

use super::support::scripted_context;

fn context(mode: ReviewMode, reviewer: Arc<ScriptedReviewer>) -> (Context, tokio::sync::mpsc::UnboundedReceiver<EventRecord>) {
    let all: Vec<String> = (1..=20).map(|i| format!("p{i:02}")).collect();
    let mut s = RunSettings::new("review".into(), "blockworld", Method::Learnact, Preset::Improved, vec!["p04".into(), "p07".into(), "p11".into()], &all);
    s.samples = 2;
    s.iterations = 1;
    s.review = mode;
    scripted_context(s, reviewer)
}

fn drain(rx: &mut tokio::sync::mpsc::UnboundedReceiver<EventRecord>) -> Vec<Event> {
    let mut out = Vec::new();
    while let Ok(r) = rx.try_recv() {
        out.push(r.event);
    }
    out
}

const EDITED: &str = "def lift_and_place(block, below, target):\n    Unstack(block, below)\n    Stack(block, target)\n";

#[tokio::test(flavor = "multi_thread")]
async fn each_mode_asks_about_every_proposal_and_checks_edits() {
    let reviewer = Arc::new(ScriptedReviewer::new([ReviewDecision::Reject, ReviewDecision::edit("def broken(:\n    pass\n"), ReviewDecision::edit(EDITED)]));
    let (ctx, mut rx) = context(ReviewMode::Each, reviewer.clone());
    let library = learn(&ctx).await.unwrap();
    let asked = reviewer.asked.lock().clone();
    assert!(asked.len() >= 3, "asked {} times", asked.len());
    assert_eq!(asked[0].kind, ProposalKind::Creation);
    assert_eq!(asked[1].kind, ProposalKind::Creation);
    assert!(asked[1].edit_error.is_none());
    let refused = asked[2].edit_error.as_deref().expect("the invalid edit came back with its reason");
    assert!(refused.contains("SyntaxError"), "{refused}");
    let events = drain(&mut rx);
    let decided = events.iter().filter(|e| matches!(e, Event::ReviewDecided { .. })).count();
    assert_eq!(decided, asked.len(), "every decision is an event");
    let created: Vec<_> = events
        .iter()
        .filter_map(|e| match e {
            Event::CandidateAdded { iteration: 0, library, .. } => Some(library.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(created.len(), 1, "the rejected candidate never entered the pool");
    assert_eq!(created[0].actions.len(), 1);
    assert_eq!(created[0].actions[0].name, "lift_and_place");
    assert!(!created[0].actions[0].description.is_empty(), "the edited function was described");
    assert!(library.get("lift_and_place").is_some(), "the edited library was adopted: {library:?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn best_mode_asks_only_about_winners() {
    let reviewer = Arc::new(ScriptedReviewer::new([ReviewDecision::Reject]));
    let (ctx, mut rx) = context(ReviewMode::Best, reviewer.clone());
    learn(&ctx).await.unwrap();
    let asked = reviewer.asked.lock().clone();
    let events = drain(&mut rx);
    let scored: Vec<(u32, u32, f64)> = events
        .iter()
        .filter_map(|e| match e {
            Event::CandidateScored { iteration: 0, candidate, mu, .. } => Some((0, *candidate, *mu)),
            _ => None,
        })
        .collect();
    assert_eq!(scored.len(), 2);
    // The first question is about round 0's winner; rejecting it moves on to the other one.
    assert!(asked.len() >= 2, "{}", asked.len());
    assert_eq!((asked[0].iteration, asked[1].iteration), (0, 0));
    assert_ne!(asked[0].candidate, asked[1].candidate);
    let adopted = events.iter().find_map(|e| match e {
        Event::LibraryAdopted { iteration: 0, candidate, .. } => Some(*candidate),
        _ => None,
    });
    assert_eq!(adopted, Some(asked[1].candidate));
}

#[tokio::test(flavor = "multi_thread")]
async fn an_accepted_edit_is_adopted_with_its_comments_and_not_asked_again() {
    let commented = "# Lift the block off the one below, then put it on the target.\ndef lift_and_place(block, below, target):\n    Unstack(block, below)  # the arm must be empty here\n    Stack(block, target)\n";
    // Every other proposal is rejected, so the edited one is the only library there is to adopt.
    let decisions = std::iter::once(ReviewDecision::edit(commented)).chain(std::iter::repeat_n(ReviewDecision::Reject, 20));
    let reviewer = Arc::new(ScriptedReviewer::new(decisions));
    let (ctx, mut rx) = context(ReviewMode::Each, reviewer.clone());
    let library = learn(&ctx).await.unwrap();
    let asked = reviewer.asked.lock().clone();
    let first = (asked[0].iteration, asked[0].candidate, asked[0].kind);
    assert_eq!(asked.iter().filter(|r| (r.iteration, r.candidate, r.kind) == first).count(), 1, "the edited proposal was not put to the reviewer again");
    let events = drain(&mut rx);
    let added = events.iter().find_map(|e| match e {
        Event::CandidateAdded { iteration: 0, candidate: 0, library, .. } => Some(library.clone()),
        _ => None,
    });
    let source = &added.expect("the edit entered the pool").actions[0].source;
    assert!(source.contains("# Lift the block off") && source.contains("# the arm must be empty here"), "{source}");
    let adopted = events.iter().find_map(|e| match e {
        Event::LibraryAdopted { library, .. } => library.get("lift_and_place").map(|a| a.source.clone()),
        _ => None,
    });
    let adopted = adopted.expect("the edited library was adopted");
    assert!(adopted.contains("# the arm must be empty here"), "the adopted library keeps the comments: {adopted}");
    let learned = library.get("lift_and_place").expect("the run ends with the edited function");
    assert!(learned.source.contains("# the arm must be empty here"), "{}", learned.source);
}

/// `best` mode with every creation rejected falls back as `each` does: the basic actions alone
/// are scored and adopted, a notice says why, and learning goes on (was: the run ended with
/// "no candidates").
#[tokio::test(flavor = "multi_thread")]
async fn best_mode_with_every_creation_rejected_goes_on_with_the_basic_actions() {
    for mode in [ReviewMode::Best, ReviewMode::Each] {
        let reviewer = Arc::new(ScriptedReviewer::new(std::iter::repeat_n(ReviewDecision::Reject, 40)));
        let (ctx, mut rx) = context(mode, reviewer.clone());
        learn(&ctx).await.unwrap_or_else(|e| panic!("{mode}: {e}"));
        let events = drain(&mut rx);
        let first = events.iter().find_map(|e| match e {
            Event::LibraryAdopted { iteration: 0, library, mu, .. } => Some((library.actions.len(), *mu)),
            _ => None,
        });
        let (functions, mu) = first.unwrap_or_else(|| panic!("{mode}: iteration 0 adopted a library"));
        assert_eq!(functions, 0, "{mode}: the basic actions alone");
        assert!(mu.is_some(), "{mode}: scored");
        let notice = events.iter().any(|e| matches!(e, Event::Notice { message } if message.contains("learning goes on with the basic actions only")));
        assert!(notice, "{mode}: a notice says why");
        let went_on = events.iter().any(|e| matches!(e, Event::ErrorCaseSelected { iteration: 0, .. } | Event::LearningConverged { iteration: 0 }));
        assert!(went_on, "{mode}: learning went on from the basic actions (an error case, or nothing left to learn)");
    }
}

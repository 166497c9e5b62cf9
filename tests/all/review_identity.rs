//! One identity per proposal, and what is adopted is what was decided: the engine runs gripper
//! with an agent and a learner behind an OpenAI-compatible server of ours, so that every
//! proposal and every score is known in advance, and a scripted reviewer decides. For each
//! review mode (`each`, `best`) × proposal kind (Creation, Update, Plan) × decision (accept,
//! reject, edit) the test checks that the number a review asked about is the number added to
//! the pool, scored and adopted; that an edit is adopted with its own episodes and μ, marked as
//! a person's edit; and that a Plan's edit lands on its function in every mode. A learner that
//! always writes an undefined name checks that a failed proposal goes to the person, whose fix
//! is scored and adopted.
//!
//! The agent makes one valid move whenever its prompt carries the word MARK (which only a
//! fixed function's description or a Plan's note puts there) and an invalid one otherwise, so
//! a proposal with MARK scores above one without.

use std::sync::Arc;

use learnact::learn::emitter::Emitter;
use learnact::learn::learnact::learn;
use learnact::learn::review::{ReviewMode, ScriptedReviewer};
use learnact::learn::settings::{Ablation, Method, Preset, RunSettings};
use learnact::learn::Context;
use learnact::llm::config::Limits;
use learnact::llm::limits::Gate;
use learnact::llm::openai::{ClientConfig, OpenAiClient};
use learnact::llm::provider::{Backend, Model};
use learnact::python::runtime::RuntimeConfig;
use learnact::run::events::{CheckFailed, Event, EventRecord, Library, PersonEdit, ProposalKind, ReviewDecision, ReviewRequest};
use learnact::tui::run_state::RunState;
use tokio::io::AsyncWriteExt;
use tokio::net::TcpListener;

const CREATED: &str = "Here are two high-level actions.\n```python\ndef carry_two_balls(ball1, ball2, from_room, to_room):\n    pick(ball1, from_room, 'left')\n    pick(ball2, from_room, 'right')\n    drop(ball1, to_room, 'left')\n    drop(ball2, to_room, 'right')\n\ndef drop_two(ball1, ball2, room):\n    drop(ball1, room, 'left')\n    drop(ball2, room, 'right')\n```";

const FIXED: &str = "def carry_two_balls(ball1, ball2, from_room, to_room):\n    # MARK: walk over before dropping\n    pick(ball1, from_room, 'left')\n    pick(ball2, from_room, 'right')\n    move(from_room, to_room)\n    drop(ball1, to_room, 'left')\n    drop(ball2, to_room, 'right')\n";

/// A person's version of the fix: the same behaviour, their own comment.
const EDITED_CODE: &str = "def carry_two_balls(ball1, ball2, from_room, to_room):\n    # MARK: a person's edit\n    pick(ball1, from_room, 'left')\n    pick(ball2, from_room, 'right')\n    move(from_room, to_room)\n    drop(ball1, to_room, 'left')\n    drop(ball2, to_room, 'right')\n";

const NOTE: &str = "MARK: call drop_two only in the room the balls must reach.";
const ORPHAN_NOTE: &str = "MARK: walk to the target room before dropping.";
const EDITED_NOTE: &str = "MARK: a person's note: walk to the target room first.";

/// How the learner answers.
#[derive(Clone, Copy, PartialEq)]
enum Learner {
    /// Creation as above; ActionLearn sample 0 an Update (the fix), sample 1 a Plan on drop_two.
    Good,
    /// Every piece of code calls a function that does not exist.
    Undefined,
    /// Creation as `Good`; every ActionLearn answer a Plan whose note names no function.
    OrphanNote,
    /// Creation as `Good`; every ActionLearn answer prose, with no proposal in it.
    Prose,
}

fn learner_reply(learner: Learner, prompt: &str, seed: u64) -> String {
    if prompt.contains("## Task: describe a high-level action") {
        // A description carries MARK when the function it describes does, so the agent sees it.
        let mark = if prompt.contains("# MARK") { " MARK" } else { "" };
        return format!("Use this function to move balls with both grippers.{mark}");
    }
    if prompt.contains("## Task: write a usage example") {
        return "Action: carry_two_balls('ball1', 'ball2', 'rooma', 'roomb')\nObservation: done.".into();
    }
    if learner == Learner::Undefined {
        return "Failed reason: x\nImprove: Update: [carry_two_balls]\nContent:\n```python\ndef carry_two_balls(ball1, ball2, from_room, to_room):\n    if is_clear(from_room):\n        pick(ball1, from_room, 'left')\n```".into();
    }
    if prompt.contains("## Task: write high-level actions") {
        return CREATED.into();
    }
    match learner {
        Learner::OrphanNote => {
            return format!("Failed reason: the balls were dropped in the wrong room.\nImprove: Plan: [no_such_function]\nContent: {ORPHAN_NOTE}")
        }
        Learner::Prose => return "I am not sure what went wrong; the agent should look around more.".into(),
        _ => {}
    }
    match seed {
        1 => format!("Failed reason: the balls were dropped in the wrong room.\nImprove: Update: [carry_two_balls]\nContent:\n```python\n{FIXED}```"),
        _ => format!("Failed reason: the balls were dropped in the wrong room.\nImprove: Plan: [drop_two]\nContent: {NOTE}"),
    }
}

fn answer(learner: Learner, body: &serde_json::Value) -> String {
    let messages = body["messages"].as_array().cloned().unwrap_or_default();
    if body["model"] == "agent" {
        let marked = messages.iter().any(|m| m["content"].as_str().is_some_and(|c| c.contains("MARK")));
        return if marked { "Action: move('rooma', 'roomb')".into() } else { "Action: fly('rooma')".into() };
    }
    let prompt = messages.iter().rev().find(|m| m["role"] == "user").and_then(|m| m["content"].as_str()).unwrap_or("");
    let first = messages.iter().find(|m| m["role"] == "user").and_then(|m| m["content"].as_str()).unwrap_or("");
    let heading = if prompt.contains("## Task:") { prompt } else { first };
    learner_reply(learner, heading, body["seed"].as_u64().unwrap_or(0))
}

/// Serves chat completions as event streams; returns the base URL.
async fn serve(learner: Learner) -> String {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    tokio::spawn(async move {
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            tokio::spawn(async move {
                let Some((_, body)) = super::support::read_http_request(&mut sock).await else { return };
                let request: serde_json::Value = serde_json::from_str(&body).unwrap_or_default();
                let text = answer(learner, &request);
                super::support::write_streamed_reply(&mut sock, &text).await;
                let _ = sock.shutdown().await;
            });
        }
    });
    url
}

fn model(url: &str, name: &str) -> Model {
    let client = OpenAiClient::new(ClientConfig::new(url, name)).unwrap();
    Model::new(name, Backend::Http(client), Arc::new(Gate::new(Limits { max_concurrent: 16, ..Limits::default() })), None)
}

struct Outcome {
    events: Vec<Event>,
    asked: Vec<ReviewRequest>,
    library: Library,
}

async fn run(learner: Learner, mode: ReviewMode, iterations: u32, decisions: Vec<ReviewDecision>) -> Outcome {
    run_ablated(learner, mode, iterations, decisions, None).await
}

async fn run_ablated(learner: Learner, mode: ReviewMode, iterations: u32, decisions: Vec<ReviewDecision>, ablation: Option<Ablation>) -> Outcome {
    let url = serve(learner).await;
    let all: Vec<String> = (1..=20).map(|i| format!("p{i:02}")).collect();
    let mut s = RunSettings::new("identity".into(), "gripper", Method::Learnact, Preset::Improved, vec!["p02".into(), "p04".into()], &all);
    s.samples = 2;
    s.iterations = iterations;
    s.review = mode;
    s.learn_max_steps = 2;
    s.code_tries = 2;
    s.learner.seed = Some(1);
    s.ablation = ablation;
    let emitter = Arc::new(Emitter::detached());
    let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel::<EventRecord>();
    emitter.watch(tx);
    let reviewer = Arc::new(ScriptedReviewer::new(decisions));
    let runtime = RuntimeConfig { worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()), ..RuntimeConfig::default() };
    let ctx = Context::new(s, Arc::new(model(&url, "agent")), Arc::new(model(&url, "learner")), emitter, reviewer.clone(), runtime).unwrap();
    let library = learn(&ctx).await.unwrap();
    let mut events = Vec::new();
    while let Ok(r) = rx.try_recv() {
        events.push(r.event);
    }
    let asked = reviewer.asked.lock().clone();
    Outcome { events, asked, library }
}

impl Outcome {
    fn added(&self, iteration: u32, candidate: u32) -> Vec<(Library, Option<PersonEdit>)> {
        self.events
            .iter()
            .filter_map(|e| match e {
                Event::CandidateAdded { iteration: i, candidate: c, library, by_person, .. } if (*i, *c) == (iteration, candidate) => {
                    Some((library.clone(), *by_person))
                }
                _ => None,
            })
            .collect()
    }
    fn scores(&self, iteration: u32, candidate: u32) -> Vec<f64> {
        self.events
            .iter()
            .filter_map(|e| match e {
                Event::CandidateScored { iteration: i, candidate: c, mu, .. } if (*i, *c) == (iteration, candidate) => Some(*mu),
                _ => None,
            })
            .collect()
    }
    /// (candidate, μ, by_person, library) of the iteration's adoption.
    fn adopted(&self, iteration: u32) -> Option<(u32, f64, Option<PersonEdit>, Library)> {
        self.events.iter().find_map(|e| match e {
            Event::LibraryAdopted { iteration: i, candidate, mu, by_person, library, .. } if *i == iteration => {
                Some((*candidate, mu.unwrap_or(0.0), *by_person, library.clone()))
            }
            _ => None,
        })
    }
    /// The question asked about (iteration, candidate), the first time.
    fn question(&self, iteration: u32, candidate: u32) -> &ReviewRequest {
        self.asked
            .iter()
            .find(|r| (r.iteration, r.candidate) == (iteration, candidate))
            .unwrap_or_else(|| panic!("asked about {iteration}/{candidate}: {:?}", self.numbers()))
    }
    fn numbers(&self) -> Vec<(u32, u32, ProposalKind)> {
        self.asked.iter().map(|r| (r.iteration, r.candidate, r.kind)).collect()
    }
    fn history(&self) -> Vec<String> {
        let mut state = RunState::default();
        for (seq, event) in self.events.iter().enumerate() {
            state.apply(&EventRecord { seq: seq as u64, time_ms: seq as u64, event: event.clone() });
        }
        state.history.iter().map(|h| h.text.clone()).collect()
    }
}

fn notes(library: &Library, function: &str) -> Vec<String> {
    library.get(function).map(|a| a.notes.clone()).unwrap_or_default()
}

fn source(library: &Library, function: &str) -> String {
    library.get(function).map(|a| a.source.clone()).unwrap_or_default()
}

const A: ReviewDecision = ReviewDecision::Accept;
const R: ReviewDecision = ReviewDecision::Reject;

fn edit(text: &str) -> ReviewDecision {
    ReviewDecision::edit(text)
}

/// `each` mode asks about creation A, creation B, then the Update (B) and the Plan (C) of
/// iteration 1, in that order.
#[tokio::test(flavor = "multi_thread")]
async fn each_mode_creation_accept_reject_edit() {
    let accepted = run(Learner::Good, ReviewMode::Each, 0, vec![A, A]).await;
    assert_eq!(accepted.numbers(), [(0, 0, ProposalKind::Creation), (0, 1, ProposalKind::Creation)]);
    assert_eq!(accepted.added(0, 0), [(accepted.question(0, 0).proposed.clone(), None)]);
    assert_eq!(accepted.adopted(0).map(|a| a.0), Some(0), "the tie goes to the first: candidate A");

    // Rejecting candidate A: it never enters the pool, and B keeps its number to the adoption.
    let rejected = run(Learner::Good, ReviewMode::Each, 0, vec![R, A]).await;
    assert!(rejected.added(0, 0).is_empty(), "the rejected candidate is not in the pool");
    assert_eq!(rejected.added(0, 1).len(), 1);
    let (candidate, mu, ..) = rejected.adopted(0).unwrap();
    assert_eq!(candidate, 1, "the adopted candidate is the one reviewed as candidate B");
    assert_eq!(rejected.scores(0, 1), [mu]);
    let history = rejected.history();
    assert!(history.iter().any(|h| h == "✘ rejected iteration 0 · candidate A · Creation (scripted)"), "{history:#?}");
    assert!(history.iter().any(|h| h.starts_with("iteration 0: candidate B adopted as library v1")), "{history:#?}");

    // An edit enters the pool under the proposal's number, marked, and is scored as edited.
    let created = format!("{FIXED}\ndef drop_two(ball1, ball2, room):\n    drop(ball1, room, 'left')\n    drop(ball2, room, 'right')\n");
    let edited = run(Learner::Good, ReviewMode::Each, 0, vec![edit(&created), A]).await;
    let added = edited.added(0, 0);
    assert_eq!(added.len(), 1);
    assert_eq!(added[0].1, Some(PersonEdit::Edited));
    assert!(source(&added[0].0, "carry_two_balls").contains("# MARK"), "{:?}", added[0].0);
    let (candidate, mu, by_person, library) = edited.adopted(0).unwrap();
    assert_eq!((candidate, by_person), (0, Some(PersonEdit::Edited)), "the edit scores above B and is adopted as a person's edit");
    assert_eq!(edited.scores(0, 0), [mu], "with its own μ");
    assert!(mu > edited.scores(0, 1)[0]);
    assert_eq!(library, added[0].0);
}

#[tokio::test(flavor = "multi_thread")]
async fn each_mode_update_accept_reject_edit() {
    let accepted = run(Learner::Good, ReviewMode::Each, 1, vec![A, A, A, A]).await;
    assert_eq!(accepted.numbers()[2..], [(1, 1, ProposalKind::Update), (1, 2, ProposalKind::Plan)]);
    let (candidate, mu, by_person, library) = accepted.adopted(1).unwrap();
    assert_eq!((candidate, by_person), (1, None), "the Update (B) wins its tie with the Plan (C) by pool order");
    assert_eq!(accepted.scores(1, 1), [mu]);
    assert_eq!(library, accepted.question(1, 1).proposed);

    let rejected = run(Learner::Good, ReviewMode::Each, 1, vec![A, A, R, A]).await;
    assert!(rejected.added(1, 1).is_empty());
    assert_eq!(rejected.adopted(1).map(|a| a.0), Some(2), "the Plan, reviewed as candidate C, is adopted as C");

    let edited = run(Learner::Good, ReviewMode::Each, 1, vec![A, A, edit(EDITED_CODE), A]).await;
    assert_eq!(edited.added(1, 1)[0].1, Some(PersonEdit::Edited));
    let (candidate, mu, by_person, library) = edited.adopted(1).unwrap();
    assert_eq!((candidate, by_person), (1, Some(PersonEdit::Edited)));
    assert_eq!(edited.scores(1, 1), [mu]);
    assert!(source(&library, "carry_two_balls").contains("a person's edit"), "{library:?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn each_mode_plan_accept_reject_edit() {
    let accepted = run(Learner::Good, ReviewMode::Each, 1, vec![A, A, R, A]).await;
    let (_, _, _, library) = accepted.adopted(1).unwrap();
    assert_eq!(notes(&library, "drop_two"), [NOTE]);

    let rejected = run(Learner::Good, ReviewMode::Each, 1, vec![A, A, R, R]).await;
    assert!(rejected.adopted(1).is_none(), "both proposals rejected: no new version");
    // The incumbent stays: the library learning hands on is the one adopted in iteration 0,
    // the one both proposals of iteration 1 were reviewed against.
    let (_, _, _, incumbent) = rejected.adopted(0).expect("iteration 0 adopted a library");
    assert_eq!(rejected.library, incumbent, "the library in use after iteration 1 is the incumbent");
    assert!(rejected.asked.iter().filter(|r| r.iteration == 1).all(|r| r.current == incumbent), "iteration 1 was reviewed against the incumbent");
    assert!(notes(&rejected.library, "drop_two").is_empty() && !source(&rejected.library, "carry_two_balls").contains("MARK"), "neither proposal's change");
    let history = rejected.history();
    assert!(history.iter().any(|h| h == "✘ rejected iteration 1 · candidate C · Plan `drop_two` (scripted)"), "{history:#?}");

    let edited = run(Learner::Good, ReviewMode::Each, 1, vec![A, A, R, edit(EDITED_NOTE)]).await;
    let (candidate, mu, by_person, library) = edited.adopted(1).unwrap();
    assert_eq!((candidate, by_person), (2, Some(PersonEdit::Edited)));
    assert_eq!(notes(&library, "drop_two"), [EDITED_NOTE], "the edited note lands on the Plan's function");
    assert_eq!(edited.scores(1, 2), [mu]);
}

/// `best` mode asks about the winner of each iteration: creation A (B when A is rejected),
/// then the Update B of iteration 1 (the Plan C when B is rejected).
#[tokio::test(flavor = "multi_thread")]
async fn best_mode_creation_accept_reject_edit() {
    let accepted = run(Learner::Good, ReviewMode::Best, 0, vec![A]).await;
    let (candidate, mu, ..) = accepted.adopted(0).unwrap();
    assert_eq!((candidate, accepted.numbers()), (0, vec![(0, 0, ProposalKind::Creation)]));
    assert_eq!(accepted.question(0, 0).mu, Some(mu));

    let rejected = run(Learner::Good, ReviewMode::Best, 0, vec![R, A]).await;
    let next = rejected.question(0, 1);
    let reason = next.reason.as_deref().unwrap_or("");
    assert!(reason.starts_with("the next best candidate of iteration 0") && reason.ends_with("after candidate A was rejected"), "{reason}");
    assert_eq!(rejected.adopted(0).map(|a| a.0), Some(1));

    let created = format!("{FIXED}\ndef drop_two(ball1, ball2, room):\n    drop(ball1, room, 'left')\n");
    let edited = run(Learner::Good, ReviewMode::Best, 0, vec![edit(&created)]).await;
    let scores = edited.scores(0, 0);
    assert_eq!(scores.len(), 2, "scored as proposed, then as edited");
    let (candidate, mu, by_person, library) = edited.adopted(0).unwrap();
    assert_eq!((candidate, by_person), (0, Some(PersonEdit::Edited)));
    assert_eq!(mu, scores[1], "adopted with the edit's own μ, not the proposal's");
    assert_ne!(scores[0], scores[1], "the edit scores differently from the proposal");
    assert!(source(&library, "carry_two_balls").contains("# MARK"));
    let history = edited.history();
    assert!(history.iter().any(|h| h.starts_with("iteration 0: candidate A (a person's edit) adopted as library v1")), "{history:#?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn best_mode_an_edit_adopted_unscored_says_so_and_ends_learning() {
    let created = format!("{FIXED}\ndef drop_two(ball1, ball2, room):\n    drop(ball1, room, 'left')\n");
    let out = run(Learner::Good, ReviewMode::Best, 1, vec![ReviewDecision::Edit { text: created, unscored: true }]).await;
    assert_eq!(out.scores(0, 0).len(), 1, "the edit was not scored");
    let unscored = out.events.iter().find_map(|e| match e {
        Event::LibraryAdopted { iteration: 0, unscored, by_person, .. } => Some((*unscored, *by_person)),
        _ => None,
    });
    assert_eq!(unscored, Some((true, Some(PersonEdit::Edited))));
    assert!(out.history().iter().any(|h| h.contains("adopted as library v1 (not scored")), "{:#?}", out.history());
    assert!(!out.events.iter().any(|e| matches!(e, Event::PhaseStarted { iteration: 1, .. })), "no error case without episodes: learning stopped");
}

#[tokio::test(flavor = "multi_thread")]
async fn best_mode_update_accept_reject_edit() {
    let accepted = run(Learner::Good, ReviewMode::Best, 1, vec![A, A]).await;
    assert_eq!(accepted.numbers(), [(0, 0, ProposalKind::Creation), (1, 1, ProposalKind::Update)]);
    assert_eq!(accepted.adopted(1).map(|a| (a.0, a.2)), Some((1, None)));

    let rejected = run(Learner::Good, ReviewMode::Best, 1, vec![A, R, A]).await;
    assert_eq!(rejected.numbers()[2], (1, 2, ProposalKind::Plan));
    assert_eq!(rejected.adopted(1).map(|a| a.0), Some(2));

    let edited = run(Learner::Good, ReviewMode::Best, 1, vec![A, edit(EDITED_CODE)]).await;
    let scores = edited.scores(1, 1);
    assert_eq!(scores.len(), 2, "scored as proposed, then as edited");
    let (candidate, mu, by_person, library) = edited.adopted(1).unwrap();
    assert_eq!((candidate, by_person, mu), (1, Some(PersonEdit::Edited), scores[1]));
    assert!(source(&library, "carry_two_balls").contains("a person's edit"));
}

/// In `best` mode an edit of the winner is scored before it can replace the current library;
/// one that scores no higher (here the fix without its MARK, as the creation it would replace)
/// comes back to the person with both figures. Accepting it then adopts it with its own μ;
/// rejecting it moves on to the next candidate and, that rejected too, keeps the incumbent.
#[tokio::test(flavor = "multi_thread")]
async fn best_mode_asks_again_about_an_edit_that_scores_no_higher_than_the_current_library() {
    let unmarked = FIXED.replace("    # MARK: walk over before dropping\n", "");
    assert_ne!(unmarked, FIXED);
    let out = run(Learner::Good, ReviewMode::Best, 1, vec![A, edit(&unmarked), A]).await;
    let current = out.scores(0, 0)[0];
    let again: Vec<&ReviewRequest> = out.asked.iter().filter(|r| (r.iteration, r.candidate) == (1, 1)).collect();
    assert_eq!(again.len(), 2, "asked about the winner, then about the edit: {:?}", out.numbers());
    let (edit_mu, reason) = (again[1].mu.expect("the edit's μ"), again[1].reason.clone().unwrap_or_default());
    assert_eq!(again[1].current_mu, Some(current), "beside the current library's μ");
    assert!(edit_mu <= current, "{edit_mu} {current}");
    assert_eq!(
        reason,
        format!("your edit of candidate B scored μ = {edit_mu:.3}, not above the current library's μ = {current:.3}, which it would replace: adopt it anyway, edit it again, or reject it")
    );
    assert!(
        source(&again[1].proposed, "carry_two_balls").contains("move(from_room, to_room)") && !source(&again[1].proposed, "carry_two_balls").contains("MARK")
    );
    let (candidate, mu, by_person, library) = out.adopted(1).expect("adopted anyway");
    assert_eq!((candidate, mu, by_person), (1, edit_mu, Some(PersonEdit::Edited)));
    assert!(!source(&library, "carry_two_balls").contains("MARK"));

    let kept = run(Learner::Good, ReviewMode::Best, 1, vec![A, edit(&unmarked), R, R]).await;
    assert_eq!(kept.numbers()[3], (1, 2, ProposalKind::Plan), "after the edit is rejected the next candidate is asked about");
    assert!(kept.adopted(1).is_none(), "the incumbent is kept");
    let (b, c) = (kept.scores(1, 1)[0], kept.scores(1, 2)[0]);
    let (first, second) = if c > b { (format!("C (μ {c:.3})"), format!("B (μ {b:.3})")) } else { (format!("B (μ {b:.3})"), format!("C (μ {c:.3})")) };
    let kept_line = format!("iteration 1: kept v1 (μ {:.3}) over the proposals {first}, {second}", kept.scores(1, 0)[0]);
    assert!(kept.history().contains(&kept_line), "the History says the current library was kept: {kept_line}\n{:#?}", kept.history());

    // An edit that scores above the current library is adopted without a second question.
    let better = run(Learner::Good, ReviewMode::Best, 1, vec![A, edit(EDITED_CODE)]).await;
    assert_eq!(better.asked.iter().filter(|r| (r.iteration, r.candidate) == (1, 1)).count(), 1);
}

#[tokio::test(flavor = "multi_thread")]
async fn best_mode_plan_accept_reject_edit() {
    let accepted = run(Learner::Good, ReviewMode::Best, 1, vec![A, R, A]).await;
    let plan = accepted.question(1, 2);
    assert_eq!((plan.kind, plan.target.as_deref()), (ProposalKind::Plan, Some("drop_two")), "the winner's question names the Plan's function");
    assert_eq!(notes(&accepted.adopted(1).unwrap().3, "drop_two"), [NOTE]);

    let rejected = run(Learner::Good, ReviewMode::Best, 1, vec![A, R, R]).await;
    assert!(rejected.adopted(1).is_none(), "after both proposals the incumbent comes up and is kept");

    let edited = run(Learner::Good, ReviewMode::Best, 1, vec![A, R, edit(EDITED_NOTE)]).await;
    let (candidate, mu, by_person, library) = edited.adopted(1).expect("the edited Plan is adopted");
    assert_eq!((candidate, by_person), (2, Some(PersonEdit::Edited)));
    assert_eq!(notes(&library, "drop_two"), [EDITED_NOTE]);
    assert_eq!(edited.scores(1, 2).last(), Some(&mu), "with the edit's own μ");
}

/// A learner that always calls `is_clear`, which gripper does not have: in `each` and `best`
/// mode the failed proposal comes to the person with its error and the learner's reply, and
/// their fix is checked, scored and adopted; in `auto` mode it is discarded.
#[tokio::test(flavor = "multi_thread")]
async fn a_proposal_that_failed_its_check_goes_to_the_person_who_may_rescue_it() {
    let fix = format!("{FIXED}\ndef drop_two(ball1, ball2, room):\n    drop(ball1, room, 'left')\n");
    for mode in [ReviewMode::Each, ReviewMode::Best] {
        let out = run(Learner::Undefined, mode, 0, vec![ReviewDecision::Accept, edit(&fix), R]).await;
        let first = &out.asked[0];
        let failed = first.failed_check.as_ref().expect("the proposal came with its failed check");
        assert!(failed.error.contains("is_clear"), "{}", failed.error);
        assert!(failed.reply.contains("def carry_two_balls") && failed.code.contains("is_clear"), "{failed:?}");
        assert_eq!(first.proposed, first.current, "nothing to accept as it is");
        // Accepting it as it is was refused; the person's edit then rescued it.
        assert!(out.asked[1].edit_error.as_deref().unwrap_or("").contains("nothing to accept as it is (failed its check)"), "{:?}", out.asked[1].edit_error);
        let added = out.added(0, 0);
        assert_eq!(added.len(), 1, "{mode}");
        assert_eq!(added[0].1, Some(PersonEdit::Rescued));
        let (candidate, mu, by_person, library) = out.adopted(0).expect("the rescued proposal is adopted");
        assert_eq!((candidate, by_person), (0, Some(PersonEdit::Rescued)), "{mode}");
        assert_eq!(out.scores(0, 0).last(), Some(&mu), "after scoring");
        assert!(source(&library, "carry_two_balls").contains("# MARK"));
        assert!(out.events.iter().all(|e| !matches!(e, Event::ProposalDiscarded { candidate: 0, .. })), "{mode}");
        let history = out.history();
        assert!(history.iter().any(|h| h.starts_with("✚ rescued by an edit iteration 0 · candidate A · Creation (failed its check)")), "{history:#?}");
        assert!(history.iter().any(|h| h.starts_with("iteration 0: candidate A (rescued by a person) adopted")), "{history:#?}");
    }
    let auto = run(Learner::Undefined, ReviewMode::Auto, 0, vec![]).await;
    assert!(auto.asked.is_empty());
    let discarded = auto.events.iter().filter(|e| matches!(e, Event::ProposalDiscarded { reply, .. } if reply.contains("is_clear"))).count();
    assert_eq!(discarded, 2, "both samples discarded with the learner's reply");
    assert!(auto.library.actions.is_empty());
}

/// An edit asked to go unscored where nothing was scored before the question (`each` mode,
/// as a decision file or the console can send it) is refused with the sentence the TUI says,
/// and asked again: it is not scored with the pool as if it were an ordinary edit.
#[tokio::test(flavor = "multi_thread")]
async fn each_mode_refuses_an_unscored_edit_as_the_tui_does() {
    let created = format!("{FIXED}\ndef drop_two(ball1, ball2, room):\n    drop(ball1, room, 'left')\n");
    let out = run(Learner::Good, ReviewMode::Each, 0, vec![ReviewDecision::Edit { text: created, unscored: true }, A, A]).await;
    assert_eq!(out.numbers()[..2], [(0, 0, ProposalKind::Creation), (0, 0, ProposalKind::Creation)], "asked again about candidate A");
    let refused = out.asked[1].edit_error.as_deref().unwrap_or("");
    assert!(refused.contains("only your checked edit of an iteration's winner (review mode best) can be adopted without scoring"), "{refused}");
    assert_eq!(out.added(0, 0), [(out.question(0, 0).proposed.clone(), None)], "the proposal as it was, accepted the second time");
    assert!(!out.events.iter().any(|e| matches!(e, Event::LibraryAdopted { unscored: true, .. })));
}

/// `each` mode: a Plan whose note names no function of the library goes to the person (it was
/// discarded unseen), whose edit names the function on its `function:` line; `auto` mode
/// still discards it.
#[tokio::test(flavor = "multi_thread")]
async fn a_note_on_no_function_goes_to_the_person_who_chooses_its_function() {
    let chosen = format!("function: drop_two\n{ORPHAN_NOTE}");
    let out = run(Learner::OrphanNote, ReviewMode::Each, 1, vec![A, A, A, edit(&chosen), R]).await;
    let first = out.question(1, 1);
    let failed = first.failed_check.as_ref().expect("put to the person as a failed proposal");
    assert_eq!((first.kind, failed.failed), (ProposalKind::Plan, CheckFailed::NoteWithoutFunction));
    assert!(failed.error.contains("names no function of the library (no_such_function)"), "{}", failed.error);
    assert!(failed.code.contains("function: \n") && failed.code.contains(ORPHAN_NOTE), "the seed: {}", failed.code);
    assert!(failed.code.contains("carry_two_balls, drop_two"), "the seed names the functions to choose from: {}", failed.code);
    // Accepting it as it is was refused; the edit put the note on drop_two.
    assert!(out.asked[3].edit_error.as_deref().unwrap_or("").contains("nothing to accept as it is (note on no function)"), "{:?}", out.asked[3].edit_error);
    let added = out.added(1, 1);
    assert_eq!(added.len(), 1, "{:?}", out.numbers());
    assert_eq!(added[0].1, Some(PersonEdit::Rescued));
    assert_eq!(notes(&added[0].0, "drop_two"), [ORPHAN_NOTE]);
    assert!(out.added(1, 2).is_empty(), "the second one was rejected");
    assert!(!out.events.iter().any(|e| matches!(e, Event::ProposalDiscarded { iteration: 1, .. })), "nothing discarded unseen");

    let auto = run(Learner::OrphanNote, ReviewMode::Auto, 1, vec![]).await;
    let discarded =
        auto.events.iter().filter(|e| matches!(e, Event::ProposalDiscarded { iteration: 1, reason, .. } if reason.contains("names no function"))).count();
    assert_eq!(discarded, 2, "auto mode discards them as before");
}

/// A library without functions (both creations rejected) has none to put the note on: the
/// proposal comes as code to write, its seed showing the note.
#[tokio::test(flavor = "multi_thread")]
async fn a_note_with_no_function_in_the_library_comes_as_code_to_write() {
    let written = "def walk_and_drop(ball1, ball2, from_room, to_room):\n    # MARK: walk over first\n    move(from_room, to_room)\n    drop(ball1, to_room, 'left')\n    drop(ball2, to_room, 'right')\n";
    let out = run(Learner::OrphanNote, ReviewMode::Each, 1, vec![R, R, edit(written), R]).await;
    let first = out.question(1, 1);
    let failed = first.failed_check.as_ref().expect("put to the person");
    assert_eq!((first.kind, failed.failed), (ProposalKind::Update, CheckFailed::NoteWithoutFunction));
    assert!(failed.code.contains("no function to put it on") && failed.code.contains(ORPHAN_NOTE), "the seed: {}", failed.code);
    let added = out.added(1, 1);
    assert_eq!(added.len(), 1, "{:?}", out.numbers());
    assert_eq!(added[0].1, Some(PersonEdit::Rescued));
    assert!(source(&added[0].0, "walk_and_drop").contains("MARK"), "{:?}", added[0].0);
}

/// An answer with no proposal in it goes to the person as its raw text in `each` and `best`
/// mode (it was discarded unseen); `auto` mode still discards it.
#[tokio::test(flavor = "multi_thread")]
async fn an_unreadable_answer_goes_to_the_person_as_its_text() {
    for (mode, decisions) in [(ReviewMode::Each, vec![A, A, edit(EDITED_CODE), R]), (ReviewMode::Best, vec![A, edit(EDITED_CODE), R, A])] {
        let out = run(Learner::Prose, mode, 1, decisions).await;
        let first = out.question(1, 1);
        let failed = first.failed_check.as_ref().unwrap_or_else(|| panic!("{mode}: put to the person"));
        assert_eq!((first.kind, failed.failed), (ProposalKind::Update, CheckFailed::Unreadable), "{mode}");
        assert!(failed.error.starts_with("unreadable answer after 2 tries"), "{}", failed.error);
        assert!(failed.reply.contains("I am not sure what went wrong"), "the raw text: {}", failed.reply);
        assert!(failed.code.contains("# I am not sure what went wrong"), "the seed shows it: {}", failed.code);
        let added = out.added(1, 1);
        assert_eq!(added.len(), 1, "{mode}: {:?}", out.numbers());
        assert_eq!(added[0].1, Some(PersonEdit::Rescued), "{mode}");
        assert!(source(&added[0].0, "carry_two_balls").contains("a person's edit"), "{mode}");
        assert!(!out.events.iter().any(|e| matches!(e, Event::ProposalDiscarded { iteration: 1, .. })), "{mode}: nothing discarded unseen");
        let history = out.history();
        assert!(history.iter().any(|h| h.starts_with("✚ rescued by an edit iteration 1 · candidate B · Update (answer unreadable)")), "{history:#?}");
    }
    let auto = run(Learner::Prose, ReviewMode::Auto, 1, vec![]).await;
    let discarded =
        auto.events.iter().filter(|e| matches!(e, Event::ProposalDiscarded { iteration: 1, reason, .. } if reason.starts_with("unreadable answer"))).count();
    assert_eq!(discarded, 2, "auto mode discards them as before");
}

/// A run that learns notes only (`no-updates`) asks the person for a note, as it asks the
/// learner, when an answer could not be read: the proposal is a Plan whose seed has the
/// answer as comments and a `function:` line, and the person's note lands on its function.
#[tokio::test(flavor = "multi_thread")]
async fn an_unreadable_answer_in_a_notes_only_run_comes_as_a_note_to_write() {
    let written = format!("function: drop_two\n{EDITED_NOTE}");
    let out = run_ablated(Learner::Prose, ReviewMode::Each, 1, vec![A, A, edit(&written), R], Some(Ablation::NoUpdates)).await;
    let first = out.question(1, 1);
    let failed = first.failed_check.as_ref().expect("put to the person");
    assert_eq!((first.kind, failed.failed), (ProposalKind::Plan, CheckFailed::Unreadable), "a note to write, not code");
    assert!(failed.code.contains("# I am not sure what went wrong") && failed.code.contains("\nfunction: "), "the seed: {}", failed.code);
    assert!(
        failed.code.contains("carry_two_balls, drop_two") && !failed.code.contains("def "),
        "the seed names the functions, asks for no code: {}",
        failed.code
    );
    let added = out.added(1, 1);
    assert_eq!(added.len(), 1, "{:?}", out.numbers());
    assert_eq!(added[0].1, Some(PersonEdit::Rescued));
    assert_eq!(notes(&added[0].0, "drop_two"), [EDITED_NOTE]);
    assert_eq!(source(&added[0].0, "carry_two_balls"), source(&first.current, "carry_two_balls"), "no function rewritten");
}

fn tmux(args: &[&str]) -> String {
    let out = std::process::Command::new("tmux").args(args).output().expect("tmux runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Waits until one of the needles is on screen; returns which one and the screen.
fn wait_for_any(session: &str, needles: &[&str]) -> (usize, String) {
    let start = std::time::Instant::now();
    loop {
        let screen = tmux(&["capture-pane", "-p", "-t", session]);
        if let Some(i) = needles.iter().position(|n| screen.contains(n)) {
            return (i, screen);
        }
        assert!(start.elapsed() < std::time::Duration::from_secs(120), "timed out waiting for {needles:?}; screen:\n{screen}");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
}

/// The done-when of one identity per proposal, in a real terminal: in a `--review each` run,
/// candidate A is rejected; the review, History, Candidates, the adopted version and the
/// Library screen all name the candidate that was reviewed as B as the one adopted.
#[test]
fn a_rejected_candidate_keeps_its_letter_on_every_screen() {
    let name = "review_identity::a_rejected_candidate_keeps_its_letter_on_every_screen";
    if !super::support::require(name, "tmux is not installed", super::support::has_program("tmux")) {
        return;
    }
    let session = format!("learnact-identity-{}", std::process::id());
    let dir = super::support::fresh_dir("identity", "tmux");
    let run = dir.join("run");
    let bin = env!("CARGO_BIN_EXE_learnact");
    let cmd = format!(
        "env -u OPENAI_API_KEY XDG_CONFIG_HOME=/nonexistent TERM=xterm-256color {bin} train --env gripper --review each --samples 2 --iterations 0 --test p02 --run-dir {}; sleep 60",
        run.display()
    );
    assert!(std::process::Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "120", "-y", "32", &cmd]).status().unwrap().success());
    let (_, first) = wait_for_any(&session, &["a accept"]);
    assert!(first.contains("iteration 0 · candidate A · Creation"), "{first}");
    tmux(&["send-keys", "-t", &session, "r", ""]);
    let (_, second) = wait_for_any(&session, &["Review 1 of 1 · iteration 0 · candidate B · Creation"]);
    assert!(second.contains("✘ rejected iteration 0 · candidate A"), "the decision is confirmed under the candidate's name: {second}");
    tmux(&["send-keys", "-t", &session, "a", ""]);
    wait_for_any(&session, &["finished"]);
    tmux(&["send-keys", "-t", &session, "6", ""]);
    let (_, history) = wait_for_any(&session, &["adopted as library v1"]);
    assert!(history.contains("✘ rejected iteration 0 · candidate A · Creation"), "{history}");
    assert!(history.contains("iteration 0: candidate B adopted as library v1"), "{history}");
    tmux(&["send-keys", "-t", &session, "3", ""]);
    let (_, candidates) = wait_for_any(&session, &["Candidates ("]);
    let row = |letter: &str| {
        candidates.lines().find(|l| l.split_whitespace().nth(2) == Some(letter) || l.split_whitespace().nth(3) == Some(letter)).map(str::to_string)
    };
    let a = row("A").unwrap_or_else(|| panic!("candidate A is listed: {candidates}"));
    let b = row("B").unwrap_or_else(|| panic!("candidate B is listed: {candidates}"));
    assert!(a.contains('✘') && !a.contains('★'), "A is marked rejected: {a}");
    assert!(b.contains('★'), "B is marked adopted: {b}");
    tmux(&["send-keys", "-t", &session, "2", ""]);
    let (_, library) = wait_for_any(&session, &["v1 it0"]);
    assert!(library.contains("v1 it0 B"), "the version names candidate B: {library}");
    let log = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    assert!(log.contains(r#""type":"library_adopted","iteration":0,"candidate":1"#), "the log adopts candidate 1 (B)");
    tmux(&["kill-session", "-t", &session]);
    let _ = std::fs::remove_dir_all(&dir);
}

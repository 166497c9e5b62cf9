//! Steering runs through the binary: budgets (a run stops at its limit, resumable, and a larger
//! budget resumes it to the result of an unlimited run, without counting cached calls twice),
//! `fork` (a new run from iteration N of a finished one that asks nothing of iteration 0 again,
//! from the parent's library or an edited one), `export --transcripts`, and one clear sentence
//! for each kind of bad input to them. All offline, with the scripted model.

use std::path::{Path, PathBuf};
use std::process::Output;

use learnact::llm::Message;
use learnact::run::events::{Event, EventRecord, ModelRole, Phase, ProposalKind};
use learnact::run::store::read_log;
use learnact::tui::run_state::{HistoryKind, RunState};

use super::support::run_learnact as run;
use super::support::train_scripted;

fn temp(name: &str) -> PathBuf {
    super::support::fresh_dir("steering", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn ok(out: &Output, what: &str) {
    assert!(out.status.success(), "{what}: {}", String::from_utf8_lossy(&out.stderr));
}

/// A small LearnAct run that goes through iteration 1 (about a hundred model calls).
fn train(dir: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "--env",
        "blockworld",
        "--samples",
        "2",
        "--iterations",
        "1",
        "--test",
        "p01,p02",
        // A seed whose scripted samples leave an error case after iteration 0, so that the
        // run learns (with seed 0 the offline model's first library solves the training set).
        "--seed",
        "1",
        "--run-dir",
        s(dir),
    ];
    args.extend_from_slice(extra);
    train_scripted(&args)
}

fn events(dir: &Path) -> Vec<EventRecord> {
    read_log(&dir.join("events.jsonl")).unwrap().records
}

fn results(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).expect("results.json")).unwrap()
}

/// Calls a model answered (not the cache) after the fork point, if any.
fn fresh_calls(records: &[EventRecord]) -> usize {
    let own = records.iter().rposition(|r| matches!(r.event, Event::RunForked { .. })).map_or(0, |i| i + 1);
    records[own..].iter().filter(|r| matches!(r.event, Event::ModelCallFinished { cached: false, .. })).count()
}

fn one_line_error(out: &Output, needle: &str) {
    assert!(!out.status.success(), "should fail");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line on stderr, got: {err}");
    assert!(err.starts_with("learnact: error: ") && err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_run_capped_at_50_model_calls_stops_there_and_resumes_to_the_unlimited_result() {
    let root = temp("budget");
    let unlimited = root.join("unlimited");
    ok(&train(&unlimited, &[]), "the unlimited run");
    assert!(fresh_calls(&events(&unlimited)) > 50, "the run needs more than the budget");

    let capped = root.join("capped");
    let out = train(&capped, &["--max-model-calls", "50"]);
    assert_eq!(out.status.code(), Some(2), "a budget stop has its own exit status: {}", String::from_utf8_lossy(&out.stderr));
    let err = String::from_utf8_lossy(&out.stderr);
    let last = err.lines().last().unwrap_or("");
    assert!(last.starts_with("learnact: the run in ") && last.contains("budget of 50 model calls") && last.contains("learnact resume"), "{err}");
    let log = events(&capped);
    assert_eq!(fresh_calls(&log), 50, "exactly the budget was asked of the model");
    match &log.last().unwrap().event {
        Event::BudgetReached { limit, spent, .. } => {
            assert_eq!(*limit, learnact::llm::budget::BudgetLimit::ModelCalls);
            assert_eq!(spent.calls, 50);
        }
        other => panic!("the log ends with the budget: {other:?}"),
    }
    assert!(!capped.join("results.json").exists());
    let listing = String::from_utf8_lossy(&run(&["runs", "--root", s(&root)]).stdout).to_string();
    assert!(listing.contains("stopped at its budget"), "{listing}");

    // The same budget again: the 50 calls come from the cache and are not counted twice.
    let again = run(&["resume", s(&capped), "--headless"]);
    assert_eq!(again.status.code(), Some(2), "{}", String::from_utf8_lossy(&again.stderr));
    assert_eq!(fresh_calls(&events(&capped)), 50, "no call was asked twice, none beyond the budget");

    let resumed = run(&["resume", s(&capped), "--headless", "--max-model-calls", "1000"]);
    ok(&resumed, "the resume with a larger budget");
    assert_eq!(results(&capped), results(&unlimited), "the same result as the unlimited run");
    assert_eq!(fresh_calls(&events(&capped)), fresh_calls(&events(&unlimited)), "each call asked once in all");
    let toml = std::fs::read_to_string(capped.join("run.toml")).unwrap();
    assert!(toml.contains("[budget]\nmax_model_calls = 1000"), "{toml}");
    let budgets: Vec<u64> = events(&capped)
        .iter()
        .filter_map(|r| match &r.event {
            Event::BudgetSet { budget } => budget.max_model_calls,
            _ => None,
        })
        .collect();
    assert_eq!(budgets, [50, 1000], "the budget is logged when it is set and when it changes");

    // The header of the UI shows spent / budget.
    let mut state = RunState::default();
    for r in &events(&capped) {
        state.apply(r);
    }
    assert_eq!(state.budget.and_then(|b| b.max_model_calls), Some(1000));
    assert_eq!(state.budget_spent.calls as usize, fresh_calls(&events(&unlimited)));
}

#[test]
fn a_token_budget_names_its_limit() {
    let root = temp("tokens");
    let out = train(&root.join("run"), &["--max-tokens", "5000"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("budget of 5000 tokens") && err.contains("--max-tokens"), "{err}");
}

#[test]
fn bench_applies_the_budget_per_cell_and_marks_the_cells_that_hit_it() {
    let root = temp("bench");
    let out = run(&["bench", "--env", "blockworld", "--methods", "act", "--model", "scripted", "--max-model-calls", "5", "--runs-dir", s(&root.join("runs"))]);
    ok(&out, "bench");
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("| act | budget † |") && table.contains("† 1 run(s) stopped at their budget"), "{table}");
}

/// A library file as a person would write it from the parent's library of iteration 0 (the one
/// iteration 1 learned from): a function added.
fn edited_library(parent: &Path, root: &Path) -> PathBuf {
    let mut module = std::fs::read_to_string(parent.join("actions/v1.py")).expect("the parent's first library");
    module.push_str("\n\ndef clear_and_stack(block, below, target):\n    Unstack(block, below)\n    Stack(block, target)\n");
    let path = root.join("edited.py");
    std::fs::write(&path, module).unwrap();
    path
}

#[test]
fn a_fork_at_iteration_1_asks_nothing_of_iteration_0_and_starts_from_an_edited_library() {
    let root = temp("fork");
    let parent = root.join("parent");
    ok(&train(&parent, &[]), "the parent run");
    let parent_log = events(&parent);
    let iteration_0_prompts: Vec<Vec<Message>> = {
        let learn_at = parent_log.iter().position(|r| matches!(r.event, Event::PhaseStarted { iteration: 1, .. })).unwrap();
        parent_log[..learn_at]
            .iter()
            .filter_map(|r| match &r.event {
                Event::ModelCallStarted { messages, .. } => Some(messages.clone()),
                _ => None,
            })
            .collect()
    };
    assert!(!iteration_0_prompts.is_empty());

    // From the parent's own library, with the same flags: every call is the parent's.
    let same = root.join("same");
    ok(&run(&["fork", s(&parent), "--iteration", "1", "--run-dir", s(&same), "--headless"]), "fork from the parent's library");
    assert_eq!(fresh_calls(&events(&same)), 0, "nothing was asked of a model again");
    assert_eq!(results(&same)["problems"], results(&parent)["problems"]);
    let toml = std::fs::read_to_string(same.join("run.toml")).unwrap();
    assert!(toml.contains("[fork]") && toml.contains(&format!("parent = \"{}\"", s(&parent))) && toml.contains("iteration = 1"), "{toml}");

    // From an edited library.
    let edited = edited_library(&parent, &root);
    let fork = root.join("edited");
    let out = run(&["fork", s(&parent), "--iteration", "1", "--library", s(&edited), "--run-dir", s(&fork), "--headless"]);
    ok(&out, "fork from an edited library");
    let log = events(&fork);
    let marker = log.iter().position(|r| matches!(r.event, Event::RunForked { .. })).expect("the fork point is logged");
    let own = &log[marker + 1..];
    assert!(matches!(log.last().unwrap().event, Event::RunFinished { .. }), "the fork finished");
    assert!(fork.join("results.json").exists());
    assert!(!own.iter().any(|r| matches!(r.event, Event::PhaseStarted { phase: Phase::Create, .. })), "no creation again");
    // Until iteration 1 begins, the only work is the edited library's: no prompt of the
    // parent's iteration 0 is asked again, and no episode of its candidates is played again.
    // (Later, iteration 1 may send a prompt iteration 0 also sent, such as the description of
    // a function a proposal rewrites back; the cache answers it.)
    let learn_at = own.iter().position(|r| matches!(r.event, Event::PhaseStarted { iteration: 1, phase: Phase::Learn })).expect("iteration 1 learns");
    let parent_episodes: Vec<u64> = parent_log
        .iter()
        .filter_map(|r| match r.event {
            Event::EpisodeStarted { episode, .. } => Some(episode),
            _ => None,
        })
        .collect();
    for r in &own[..learn_at] {
        match &r.event {
            Event::ModelCallStarted { messages, purpose, .. } => assert!(!iteration_0_prompts.contains(messages), "asked again from iteration 0: {purpose}"),
            Event::EpisodeStarted { episode, iteration, .. } => {
                assert!(!parent_episodes.contains(episode) && *iteration == 0, "only the edited library is scored before iteration 1");
            }
            _ => {}
        }
    }
    let started = own.iter().find_map(|r| match &r.event {
        Event::CandidateAdded { kind: ProposalKind::Forked, library, iteration, .. } => Some((*iteration, library.clone())),
        _ => None,
    });
    let (iteration, library) = started.expect("the edited library joins the pool");
    assert_eq!(iteration, 0);
    assert!(library.get("clear_and_stack").is_some() && !library.get("clear_and_stack").unwrap().description.is_empty(), "checked and described");
    let adopted = own.iter().find_map(|r| match &r.event {
        Event::LibraryAdopted { library, .. } => Some(library.clone()),
        _ => None,
    });
    assert_eq!(adopted.as_ref(), Some(&library), "iteration 1 starts from the edited library");
    assert!(own.iter().any(|r| matches!(&r.event, Event::ModelCallStarted { role: ModelRole::Learner, purpose, .. } if purpose.starts_with("learn"))));

    // The History screen shows the fork.
    let mut state = RunState::default();
    for r in &log {
        state.apply(r);
    }
    let line = state.history.iter().find(|h| h.kind == HistoryKind::Fork).expect("a fork line in the history");
    assert!(line.text.contains("forked from parent at iteration 1"), "{}", line.text);
    assert_eq!(state.forked, Some(("parent".to_string(), 1)));
}

#[test]
fn bad_fork_requests_get_one_sentence() {
    let root = temp("badfork");
    let parent = root.join("parent");
    ok(&train(&parent, &[]), "the parent run");
    let p = s(&parent);
    let target = root.join("never");
    let t = s(&target);
    one_line_error(&run(&["fork", s(&root.join("missing")), "--iteration", "1", "--run-dir", t]), "is not a run directory");
    one_line_error(&run(&["fork", p, "--iteration", "7", "--run-dir", t]), "no iteration 7 to fork from");
    one_line_error(&run(&["fork", p, "--iteration", "0", "--run-dir", t]), "iteration 1 or later");
    one_line_error(&run(&["fork", p, "--iteration", "1", "--library", s(&root.join("none.py")), "--run-dir", t]), "cannot read the library");
    let broken = root.join("broken.py");
    std::fs::write(&broken, "def lift(block:\n    Pickup(block)\n").unwrap();
    one_line_error(&run(&["fork", p, "--iteration", "1", "--library", s(&broken), "--run-dir", t]), "does not pass the check");
    let unknown = root.join("unknown.py");
    std::fs::write(&unknown, "def lift(block):\n    Levitate(block)\n").unwrap();
    one_line_error(&run(&["fork", p, "--iteration", "1", "--library", s(&unknown), "--run-dir", t]), "Levitate");
    one_line_error(&run(&["fork", p, "--iteration", "2", "--run-dir", t]), "needs at least 2 iterations");
    assert!(!target.exists(), "a refused fork writes nothing");
    let act = root.join("act");
    ok(&train_scripted(&["--env", "blockworld", "--method", "act", "--test", "p01", "--run-dir", s(&act)]), "an act run");
    one_line_error(&run(&["fork", s(&act), "--iteration", "1", "--run-dir", t]), "only learnact runs");
    one_line_error(&run(&["export", s(&root), "--transcripts", "md"]), "is not a run directory");
}

#[test]
fn transcripts_hold_every_episode_and_every_learner_exchange() {
    let root = temp("transcripts");
    let dir = root.join("run");
    ok(&train(&dir, &[]), "the run");
    let log = events(&dir);
    let episodes = log.iter().filter(|r| matches!(r.event, Event::EpisodeStarted { .. })).count();
    let exchanges = log.iter().filter(|r| matches!(r.event, Event::ModelCallStarted { role: ModelRole::Learner, .. })).count();
    assert!(episodes > 5 && exchanges > 5, "{episodes} episodes, {exchanges} exchanges");

    let md = run(&["export", s(&dir), "--transcripts", "md"]);
    ok(&md, "export md");
    let text = String::from_utf8_lossy(&md.stdout);
    assert_eq!(text.matches("\n## Episode: ").count(), episodes, "every episode");
    assert_eq!(text.matches("\n## Learner exchange ").count(), exchanges, "every learner exchange");
    assert!(
        text.contains("**Goal:**") && text.contains("### Prompt") && text.contains("### Reply") && text.contains("- sub-step `"),
        "{}",
        &text[..2000.min(text.len())]
    );

    let file = root.join("t.jsonl");
    ok(&run(&["export", s(&dir), "--transcripts", "jsonl", "--out", s(&file)]), "export jsonl");
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&file).unwrap().lines().map(|l| serde_json::from_str(l).expect("a JSON line")).collect();
    let kind = |k: &str| lines.iter().filter(|l| l["kind"] == k).count();
    assert_eq!((kind("run"), kind("episode"), kind("learner_exchange")), (1, episodes, exchanges));
    let first = lines.iter().find(|l| l["kind"] == "learner_exchange").unwrap();
    assert!(first["messages"][0]["content"].as_str().is_some_and(|c| !c.is_empty()) && first["reply"].is_string(), "{first}");
}

//! Reviews answered from outside the engine's process, through the run directory: a headless
//! run with no terminal waits at its proposals and takes a decision filed by another process;
//! killed while a review waits, it asks the same review again on resume (and takes a decision
//! filed while it was dead); a garbled decision file is set aside and the review still waits;
//! timeouts accept or pause; rules decide without asking; `learnact runs` tells live, waiting,
//! paused and resumable runs apart.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use learnact::run::events::{Event, EventRecord, ReviewDecision};
use learnact::run::review_files::{decision_path, file_decision, reviews_dir, Filing};

/// Generous: the machine may be busy. Nothing here measures time; it only bounds a hang.
const PATIENCE: Duration = Duration::from_secs(300);

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("learnact-remote-review-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_learnact"));
    c.env("XDG_CONFIG_HOME", "/nonexistent").env_remove("OPENAI_API_KEY").env_remove("CI");
    c
}

/// A headless run with no terminal (stdin is /dev/null), as under nohup.
fn start(args: &[&str], run: &Path) -> Child {
    super::support::headless_gripper(run, "best", "2").env_remove("CI").args(args).spawn().unwrap()
}

fn records(run: &Path) -> Vec<EventRecord> {
    super::support::log_records(run)
}

/// Reviews requested and not decided, oldest first.
fn waiting(run: &Path) -> Vec<u64> {
    let mut open = Vec::new();
    for r in records(run) {
        match r.event {
            Event::ReviewRequested { review, .. } if !open.contains(&review) => open.push(review),
            Event::ReviewDecided { review, .. } => open.retain(|id| *id != review),
            _ => {}
        }
    }
    open
}

fn wait_until(what: &str, mut done: impl FnMut() -> bool) {
    let start = Instant::now();
    while !done() {
        assert!(start.elapsed() < PATIENCE, "gave up waiting: {what}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn runs_json(root: &Path) -> serde_json::Value {
    let out = bin().args(["runs", "--json", "--root"]).arg(root).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Answers every review that waits until the run's process ends; returns its exit status and
/// stderr.
fn answer_until_done(mut child: Child, run: &Path, decision: &ReviewDecision, who: &str) -> (bool, String) {
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        for review in waiting(run) {
            let _ = file_decision(run, review, decision, who).unwrap();
        }
        assert!(start.elapsed() < PATIENCE, "the run did not finish");
        std::thread::sleep(Duration::from_millis(50));
    };
    let mut err = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = std::io::Read::read_to_string(&mut e, &mut err);
    }
    (status.success(), err)
}

fn deciders(run: &Path) -> Vec<String> {
    records(run)
        .into_iter()
        .filter_map(|r| match r.event {
            Event::ReviewDecided { reviewer, .. } => Some(reviewer),
            _ => None,
        })
        .collect()
}

#[test]
fn a_run_without_a_terminal_waits_and_takes_a_decision_filed_elsewhere() {
    let root = temp("detached");
    let run = root.join("run");
    let child = start(&[], &run);
    wait_until("a waiting review", || !waiting(&run).is_empty());
    let listed = runs_json(&root);
    assert_eq!(listed[0]["live"], true, "{listed}");
    assert_eq!(listed[0]["waiting_reviews"], 1, "{listed}");
    assert!(listed[0]["status"].as_str().unwrap().starts_with("live, waiting for 1 review"), "{listed}");
    let (ok, err) = answer_until_done(child, &run, &ReviewDecision::Accept, "tester@elsewhere");
    assert!(ok, "{err}");
    assert!(err.contains("answer them with `learnact show --follow"), "the run says where to answer: {err}");
    let who = deciders(&run);
    assert!(!who.is_empty() && who.iter().all(|w| w == "tester@elsewhere"), "{who:?}");
    let listed = runs_json(&root);
    assert_eq!(listed[0]["live"], false);
    assert!(listed[0]["status"].as_str().unwrap().starts_with("finished"), "{listed}");
    let _ = std::fs::remove_dir_all(&root);
}

/// Starts a run, kills it (SIGKILL) once a review waits; returns that review.
fn killed_while_waiting(run: &Path) -> u64 {
    let mut child = start(&[], run);
    wait_until("a waiting review", || !waiting(run).is_empty());
    let first = waiting(run)[0];
    child.kill().unwrap();
    child.wait().unwrap();
    first
}

/// `learnact resume --headless` with no terminal.
fn resume(run: &Path) -> Child {
    bin().args(["resume", "--headless"]).arg(run).stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap()
}

#[test]
fn a_run_killed_while_a_review_waits_asks_it_again_on_resume() {
    let root = temp("killed");
    let run = root.join("run");
    let first = killed_while_waiting(&run);
    let listed = runs_json(&root);
    assert_eq!(listed[0]["live"], false, "{listed}");
    assert!(listed[0]["status"].as_str().unwrap().starts_with("stopped while waiting for 1 review"), "{listed}");

    // Resumed: the same review waits again, in a live process.
    let resumed = resume(&run);
    wait_until("the resumed engine", || runs_json(&root)[0]["live"] == true);
    wait_until("the resumed run to be waiting", || records(&run).iter().any(|r| matches!(r.event, Event::RunResumed { .. })));
    assert_eq!(waiting(&run).first(), Some(&first), "the same review waits");
    let (ok, err) = answer_until_done(resumed, &run, &ReviewDecision::Accept, "tester");
    assert!(ok, "{err}");
    let decided_first = records(&run).iter().filter(|r| matches!(&r.event, Event::ReviewDecided { review, .. } if *review == first)).count();
    assert_eq!(decided_first, 1, "the review was decided once");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_decision_filed_while_the_engine_was_dead_is_taken_on_resume() {
    let root = temp("dead-decision");
    let run = root.join("run");
    let first = killed_while_waiting(&run);
    assert_eq!(file_decision(&run, first, &ReviewDecision::Reject, "night-shift").unwrap(), Filing::Filed);
    let resumed = resume(&run);
    let (ok, err) = answer_until_done(resumed, &run, &ReviewDecision::Accept, "day-shift");
    assert!(ok, "{err}");
    let by = records(&run).into_iter().find_map(|r| match r.event {
        Event::ReviewDecided { review, reviewer, decision } if review == first => Some((reviewer, decision)),
        _ => None,
    });
    assert_eq!(by, Some(("night-shift".to_string(), ReviewDecision::Reject)));
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_garbled_decision_file_is_set_aside_and_the_review_still_waits() {
    let root = temp("garbled");
    let run = root.join("run");
    let child = start(&[], &run);
    wait_until("a waiting review", || !waiting(&run).is_empty());
    let first = waiting(&run)[0];
    std::fs::write(decision_path(&run, first), "{\"decision\": \"yes please").unwrap();
    wait_until("the note about the garbled file", || {
        records(&run).iter().any(|r| matches!(&r.event, Event::Notice { message } if message.contains("could not be read")))
    });
    assert_eq!(waiting(&run).first(), Some(&first), "still waiting");
    let set_aside = std::fs::read_dir(reviews_dir(&run)).unwrap().filter_map(|e| e.ok()).any(|e| e.file_name().to_string_lossy().contains(".garbled-"));
    assert!(set_aside);
    let (ok, err) = answer_until_done(child, &run, &ReviewDecision::Accept, "tester");
    assert!(ok, "{err}");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_review_nobody_answers_is_accepted_at_the_timeout() {
    let root = temp("timeout-accept");
    let run = root.join("run");
    let child =
        super::support::headless_gripper(&run, "best", "2").env_remove("CI").args(["--review-timeout", "1s", "--on-timeout", "accept"]).spawn().unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // The progress (on stderr) names each review by its proposal; the 64-bit ids are for
    // decision files.
    let printed = String::from_utf8_lossy(&out.stderr);
    assert!(printed.contains("  review waiting: iteration 0 · candidate "), "{printed}");
    assert!(printed.contains("  review of iteration 0 · candidate ") && printed.contains(": nobody answered in 1 s; accepted"), "{printed}");
    assert!(!printed.contains("review #"), "{printed}");
    let who = deciders(&run);
    assert!(!who.is_empty() && who.iter().all(|w| w == "timeout"), "{who:?}");
    assert!(records(&run).iter().any(|r| matches!(&r.event, Event::ReviewTimedOut { outcome, .. } if outcome == "accepted")));
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_paused_review_keeps_waiting_and_says_so() {
    let root = temp("timeout-pause");
    let run = root.join("run");
    let child = start(&["--review-timeout", "1s", "--on-timeout", "pause"], &run);
    wait_until("the run to show as paused", || runs_json(&root)[0]["paused"] == true);
    let status = runs_json(&root)[0]["status"].as_str().unwrap().to_string();
    assert!(status.starts_with("live, paused"), "{status}");
    let (ok, err) = answer_until_done(child, &run, &ReviewDecision::Accept, "late-reviewer");
    assert!(ok, "{err}");
    assert!(deciders(&run).iter().all(|w| w == "late-reviewer"));
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn a_rule_decides_without_asking_and_is_named() {
    let root = temp("rules");
    let run = root.join("run");
    let config = root.join("config.toml");
    std::fs::write(&config, "[review]\n[[review.rules]]\nname = \"any-gain\"\ndecide = \"accept\"\nmin_mu_gain = -100.0\n").unwrap();
    let out = start(&["--config", config.to_str().unwrap()], &run).wait_with_output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let who = deciders(&run);
    assert!(!who.is_empty() && who.iter().all(|w| w == "rule:any-gain"), "{who:?}");
    let settings = std::fs::read_to_string(run.join("run.toml")).unwrap();
    assert!(settings.contains("any-gain"), "the run records its rules: {settings}");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn bad_review_options_are_one_sentence() {
    let root = temp("bad-options");
    let config = root.join("config.toml");
    std::fs::write(&config, "[review]\n[[review.rules]]\nname = \"x\"\ndecide = \"perhaps\"\n").unwrap();
    for args in [
        vec!["train", "--env", "gripper", "--headless", "--review-timeout", "soon"],
        vec!["train", "--env", "gripper", "--headless", "--review-timeout", "0s"],
        vec!["train", "--env", "gripper", "--headless", "--config", config.to_str().unwrap()],
        vec!["show", "--review", "/nonexistent/run"],
        vec!["attach", root.to_str().unwrap()],
    ] {
        let out = bin().args(&args).current_dir(&root).stdin(Stdio::null()).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(!err.contains("panicked") && !err.trim().is_empty(), "{args:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(&root);
}

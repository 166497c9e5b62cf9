//! Replays reference traces recorded with the real ALFWorld engine (alfworld 0.4.2 + textworld
//! 1.7.0, both grammars) through our engine and requires identical observations, admissible
//! command lists and won flags at every step.
//!
//! Sources: the public set (vendored in `tests/data/fidelity/alfworld-public`)
//! and our own cases in `tests/data/alfworld` (made with the oracle's
//! `make_cases.py`).

use std::path::{Path, PathBuf};

use learnact::env::alfworld::{load_game_path, AlfworldEnv, Grammar};
use learnact::env::Environment;
use serde_json::Value;

fn grammar_of(case: &Value) -> Grammar {
    match case["grammar"].as_str() {
        Some("0.4.2") => Grammar::V042,
        _ => Grammar::V035,
    }
}

fn strings(v: &Value) -> Vec<String> {
    v.as_array().map(|a| a.iter().map(|s| s.as_str().unwrap_or_default().to_string()).collect()).unwrap_or_default()
}

/// Replays one case; returns the first difference.
fn replay(dir: &Path, case: &Value) -> Result<(), String> {
    let game_path = dir.join(case["game_file"].as_str().ok_or("no game_file")?);
    let game = load_game_path(&game_path).map_err(|e| e.to_string())?;
    // Raw commands only: a line such as `look()` is "Nothing happens." to the real engine.
    let mut env = AlfworldEnv::new(game, grammar_of(case), false).with_calls(false);
    let reset = env.reset();
    let want = case["initial_observation_without_header"].as_str().unwrap_or_default();
    if reset.observation != want {
        return Err(format!("reset observation\n  ours: {:?}\n  real: {:?}", reset.observation, want));
    }
    if Some(reset.goal.as_str()) != case["goal"].as_str() {
        return Err(format!("goal: ours {:?}, real {:?}", reset.goal, case["goal"]));
    }
    if env.initial_text() != case["initial_observation"].as_str().unwrap_or_default() {
        return Err("initial text with header differs".into());
    }
    if env.won() != case["initial_won"].as_bool().unwrap_or(false) {
        return Err(format!("won at reset: ours {}", env.won()));
    }
    let adm = strings(&case["initial_admissible_commands"]);
    if env.admissible_commands() != adm {
        return Err(format!("reset admissible\n  ours: {:?}\n  real: {:?}", env.admissible_commands(), adm));
    }
    for (i, step) in case["steps"].as_array().ok_or("no steps")?.iter().enumerate() {
        let cmd = step["command"].as_str().unwrap_or_default();
        let r = env.step(cmd);
        let want = step["observation"].as_str().unwrap_or_default();
        if r.observation != want {
            return Err(format!("step {} {cmd:?}: observation\n  ours: {:?}\n  real: {:?}", i + 1, r.observation, want));
        }
        let adm = strings(&step["admissible_commands"]);
        let ours = env.admissible_commands();
        if ours != adm {
            let extra: Vec<_> = ours.iter().filter(|c| !adm.contains(c)).collect();
            let missing: Vec<_> = adm.iter().filter(|c| !ours.contains(c)).collect();
            return Err(format!("step {} {cmd:?}: admissible differ; extra {extra:?}, missing {missing:?}", i + 1));
        }
        let won = step["won"].as_bool().unwrap_or(false);
        if env.won() != won || r.done != won {
            return Err(format!("step {} {cmd:?}: won ours {}, real {won}", i + 1, env.won()));
        }
        if r.valid != adm_contains_before(case, i, cmd) {
            return Err(format!("step {} {cmd:?}: valid flag {} is wrong", i + 1, r.valid));
        }
    }
    Ok(())
}

/// Whether `cmd` (stripped) was admissible before step `i`.
fn adm_contains_before(case: &Value, i: usize, cmd: &str) -> bool {
    let before = if i == 0 { &case["initial_admissible_commands"] } else { &case["steps"][i - 1]["admissible_commands"] };
    strings(before).iter().any(|c| c == learnact::env::alfworld::python_strip(cmd))
}

fn run_traces(traces: &Path) -> (usize, Vec<String>) {
    let dir = traces.parent().expect("traces dir");
    let text = std::fs::read_to_string(traces).expect("read traces");
    let mut passed = 0;
    let mut failures = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let case: Value = serde_json::from_str(line).expect("trace line is JSON");
        match replay(dir, &case) {
            Ok(()) => passed += 1,
            Err(e) => failures.push(format!("{}: {e}", case["case_id"].as_str().unwrap_or("?"))),
        }
    }
    (passed, failures)
}

fn check(traces: PathBuf) {
    let (passed, failures) = run_traces(&traces);
    println!("{}: {passed} of {} cases identical", traces.display(), passed + failures.len());
    assert!(failures.is_empty(), "{} cases differ:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn public_traces_replay_identically() {
    check(super::support::data("fidelity/alfworld-public/traces.jsonl"));
}

#[test]
fn own_traces_replay_identically() {
    check(super::support::data("alfworld/traces.jsonl"));
}

/// Extra traces given by path, e.g. a freshly recorded set:
/// `LEARNACT_ALFWORLD_TRACES=/tmp/out/traces.jsonl cargo test --test all extra_traces -- --ignored`.
#[test]
#[ignore = "opt-in: set LEARNACT_ALFWORLD_TRACES to a traces.jsonl file and run with --ignored"]
fn extra_traces_replay_identically() {
    let path = std::env::var_os("LEARNACT_ALFWORLD_TRACES").expect("LEARNACT_ALFWORLD_TRACES names the traces to replay");
    check(PathBuf::from(path));
}

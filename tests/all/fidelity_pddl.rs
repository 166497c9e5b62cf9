//! Differential test against traces recorded from the original LearnAct PDDL environment
//! (vendored in `tests/data/fidelity/learnact-pddl`): every observation, validity flag, progress value and
//! done flag must be identical in the `learnact` dialect.

use std::path::{Path, PathBuf};

use learnact::env::catalog::{self, Selection};
use learnact::env::Dialect;
use serde::Deserialize;

#[derive(Deserialize)]
struct Case {
    case_id: String,
    domain: String,
    problem: String,
    initial_observation: String,
    goal: String,
    steps: Vec<Step>,
}

#[derive(Deserialize)]
struct Step {
    python: Option<String>,
    command: String,
    observation: String,
    valid: bool,
    progress: f64,
    done: bool,
}

/// The vendored copies of the traces and of AgentBoard's problem files (`tests/data`).
fn shared() -> Option<PathBuf> {
    Some(super::support::data(""))
}

fn cases(shared: &Path) -> Vec<Case> {
    let path = shared.join("fidelity/learnact-pddl/public.jsonl");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    text.lines().filter(|l| !l.trim().is_empty()).map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn replays_every_public_trace_identically() {
    let Some(shared) = shared() else { return };
    let cases = cases(&shared);
    assert_eq!(cases.len(), 90, "the public trace file has 90 cases");
    let mut failures = Vec::new();
    for case in &cases {
        let data = shared.join("agentboard-pddl").join(&case.domain);
        let opened = catalog::open(&Selection {
            env: Some(case.domain.clone()),
            domain: Some(data.join("domain.pddl").to_string_lossy().into_owned()),
            problem: Some(data.join(&case.problem).to_string_lossy().into_owned()),
            dialect: Dialect::Learnact,
            grammar: None,
        })
        .unwrap_or_else(|e| panic!("{}: {e}", case.case_id));
        let mut env = opened.environment();
        let start = env.reset();
        if start.observation != case.initial_observation || start.goal != case.goal {
            failures.push(format!(
                "{} reset:\n  want {:?} / {:?}\n  got  {:?} / {:?}",
                case.case_id, case.initial_observation, case.goal, start.observation, start.goal
            ));
            continue;
        }
        for (i, step) in case.steps.iter().enumerate() {
            let action = step.python.as_deref().unwrap_or(&step.command);
            let got = env.step(action);
            if got.observation != step.observation || got.valid != step.valid || (got.progress - step.progress).abs() > 1e-9 || got.done != step.done {
                failures.push(format!(
                    "{} step {} ({action:?}, command {:?}):\n  want {:?} valid={} progress={} done={}\n  got  {:?} valid={} progress={} done={}",
                    case.case_id,
                    i + 1,
                    step.command,
                    step.observation,
                    step.valid,
                    step.progress,
                    step.done,
                    got.observation,
                    got.valid,
                    got.progress,
                    got.done
                ));
                break;
            }
        }
    }
    assert!(failures.is_empty(), "{} of {} cases differ:\n{}", failures.len(), cases.len(), failures.join("\n"));
}

#[test]
fn raw_commands_replay_identically_too() {
    // The same traces driven by the raw command text instead of the Python call.
    let Some(shared) = shared() else { return };
    for case in cases(&shared).iter().filter(|c| c.case_id.ends_with("/random")) {
        let data = shared.join("agentboard-pddl").join(&case.domain);
        let opened = catalog::open(&Selection {
            env: Some(case.domain.clone()),
            domain: Some(data.join("domain.pddl").to_string_lossy().into_owned()),
            problem: Some(data.join(&case.problem).to_string_lossy().into_owned()),
            dialect: Dialect::Learnact,
            grammar: None,
        })
        .unwrap();
        let mut env = opened.environment();
        env.reset();
        for (i, step) in case.steps.iter().enumerate() {
            let got = env.step(&step.command);
            assert_eq!(
                (&got.observation, got.valid, got.done),
                (&step.observation, step.valid, step.done),
                "{} step {} {:?}",
                case.case_id,
                i + 1,
                step.command
            );
        }
    }
}

/// The command-line contract of the same traces: `learnact play --env D --domain F --problem F
/// --dialect learnact --json`, one action per line on stdin.
#[test]
fn the_binary_replays_every_public_trace_identically() {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let Some(shared) = shared() else { return };
    for case in cases(&shared) {
        let data = shared.join("agentboard-pddl").join(&case.domain);
        let mut child = Command::new(env!("CARGO_BIN_EXE_learnact"))
            .args(["play", "--env", &case.domain, "--dialect", "learnact", "--json", "--domain"])
            .arg(data.join("domain.pddl"))
            .arg("--problem")
            .arg(data.join(&case.problem))
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let input: String = case.steps.iter().map(|s| format!("{}\n", s.python.as_deref().unwrap_or(&s.command))).collect();
        child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
        let out = child.wait_with_output().unwrap();
        let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
        assert_eq!(lines.len(), case.steps.len() + 1, "{}", case.case_id);
        assert_eq!(lines[0]["observation"], case.initial_observation.as_str(), "{}", case.case_id);
        assert_eq!(lines[0]["goal"], case.goal.as_str(), "{}", case.case_id);
        for (i, (line, step)) in lines[1..].iter().zip(&case.steps).enumerate() {
            let got = (line["observation"].as_str().unwrap(), line["valid"].as_bool().unwrap(), line["done"].as_bool().unwrap());
            assert_eq!(got, (step.observation.as_str(), step.valid, step.done), "{} step {}", case.case_id, i + 1);
            assert!((line["progress"].as_f64().unwrap() - step.progress).abs() < 1e-9, "{} step {}", case.case_id, i + 1);
        }
    }
}

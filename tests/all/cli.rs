//! The `learnact` binary's command-line contract: `envs`, `play` in JSON-lines mode, and one
//! clear sentence on stderr for every kind of bad input.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn learnact(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_learnact"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary runs");
    child.stdin.take().unwrap().write_all(stdin.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

fn json_lines(out: &Output) -> Vec<serde_json::Value> {
    String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).expect("a JSON line")).collect()
}

/// A failed command prints exactly one line, starting with `learnact: error:`, and no panic.
fn assert_one_line_error(out: &Output, needle: &str) {
    assert!(!out.status.success(), "should fail");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line on stderr, got: {err}");
    assert!(err.starts_with("learnact: error: "), "{err}");
    assert!(err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn envs_lists_the_four_domains() {
    let out = learnact(&["envs"], "");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for name in ["blockworld", "gripper", "barman", "tyreworld"] {
        assert!(text.contains(name), "{text}");
    }
}

#[test]
fn envs_json_has_split_and_plan_lengths() {
    let out = learnact(&["envs", "--json"], "");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let envs: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let envs = envs.as_array().unwrap();
    assert!(envs.len() >= 4);
    for e in envs {
        let problems = e["problems"].as_u64().unwrap();
        assert!(problems >= 20, "{}", e["name"]);
        // Three training problems per task type: the whole household game has six types.
        let train = if e["name"] == "alfworld" { 18 } else { 3 };
        assert_eq!(e["train"].as_array().unwrap().len(), train);
        assert_eq!(e["test"].as_array().unwrap().len() as u64, problems - train as u64);
        for p in e["problem_details"].as_array().unwrap() {
            assert!(p["plan_length"].as_u64().unwrap() > 0, "{} {}", e["name"], p["name"]);
        }
    }
}

#[test]
fn play_json_lines_contract() {
    let out = learnact(&["play", "--env", "blockworld", "--problem", "p01", "--json"], "Fly('b1')\n\n:valid\n");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lines = json_lines(&out);
    assert_eq!(lines.len(), 4);
    let start = lines[0].as_object().unwrap();
    assert_eq!(start.keys().cloned().collect::<Vec<_>>(), ["goal", "observation", "step"]);
    assert_eq!(lines[0]["step"], 0);
    for (i, line) in lines[1..].iter().enumerate() {
        assert_eq!(line["step"], i as u64 + 1);
        assert_eq!(line["valid"], false);
        for key in ["action", "observation", "valid", "progress", "done"] {
            assert!(line.get(key).is_some(), "missing {key} in {line}");
        }
    }
    assert!(lines[1]["observation"].as_str().unwrap().contains("Unknown action 'Fly'"));
    assert!(lines[2]["observation"].as_str().unwrap().contains("empty"));
}

#[test]
fn play_solves_a_problem_with_the_planner_plan() {
    use learnact::env::catalog::{self, Selection};
    use learnact::env::pddl::planner;
    let opened = catalog::open(&Selection { env: Some("gripper".into()), problem: Some("p02".into()), ..Default::default() }).unwrap();
    let plan: Vec<String> = planner::plan(&opened.pddl().unwrap().task, 100_000).unwrap().into_iter().map(|a| opened.pddl().unwrap().call_text(a)).collect();
    let out = learnact(&["play", "--env", "gripper", "--problem", "p02"], &(plan.join("\n") + "\n"));
    let lines = json_lines(&out);
    assert_eq!(lines.len(), plan.len() + 1);
    assert!(lines[1..].iter().all(|l| l["valid"] == true));
    let last = lines.last().unwrap();
    assert_eq!(last["done"], true);
    assert_eq!(last["progress"], 1.0);
}

#[test]
fn bad_input_gets_one_clear_line() {
    assert_one_line_error(&learnact(&["play", "--env", "chess"], ""), "unknown environment 'chess'");
    assert_one_line_error(&learnact(&["play", "--env", "blockworld", "--problem", "p999"], ""), "no problem 'p999'");
    assert_one_line_error(&learnact(&["play", "--env", "blockworld", "--problem", "/nonexistent/x.pddl"], ""), "cannot read /nonexistent/x.pddl");
    let dir = std::env::temp_dir().join(format!("learnact-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.pddl");
    std::fs::write(&bad, "(define (domain d)\n  (:predicates (p ?x))\n  (:action a :parameters (?x) :precondition (q ?x) :effect (p ?x)))\n").unwrap();
    assert_one_line_error(
        &learnact(&["play", "--domain", bad.to_str().unwrap(), "--problem", bad.to_str().unwrap()], ""),
        "line 3, column 46: unknown predicate 'q'",
    );
    let unclosed = dir.join("unclosed.pddl");
    std::fs::write(&unclosed, "(define (problem p) (:domain blocksworld)\n (:objects a b)\n").unwrap();
    assert_one_line_error(
        &learnact(&["play", "--env", "blockworld", "--problem", unclosed.to_str().unwrap()], ""),
        "line 1, column 1: this '(' is never closed",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn play_reports_bad_actions_as_observations() {
    let actions = ["Pickup('b1', 'b2')", "Pickup(3)", "Pickup('zz')", "Pickup('b1') and more", "Pickup(b1)", "pickup b1"];
    let out = learnact(&["play", "--env", "blockworld", "--json"], &(actions.join("\n") + "\n"));
    assert!(out.status.success());
    let lines = json_lines(&out);
    let obs: Vec<&str> = lines[1..].iter().map(|l| l["observation"].as_str().unwrap()).collect();
    assert!(obs[0].contains("takes 1 argument, but 2 were given"), "{}", obs[0]);
    assert!(obs[1].contains("must be a string"), "{}", obs[1]);
    assert!(obs[2].contains("no object named 'zz'"), "{}", obs[2]);
    assert!(obs[3].contains("unexpected text after the call"), "{}", obs[3]);
    assert!(obs[4].contains("could not be read"), "{}", obs[4]);
    assert!(obs[5].contains("is not an action"), "{}", obs[5]);
    assert!(lines[1..].iter().all(|l| l["valid"] == false));
}

#[test]
fn play_with_learned_actions_reports_substeps() {
    let dir = std::env::temp_dir().join(format!("learnact-actions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("learned.py");
    std::fs::write(&path, "def restack(top, old, new):\n    \"\"\"Move top from old onto new.\"\"\"\n    Unstack(top, old)\n    Stack(top, new)\n").unwrap();
    let out = learnact(&["play", "--env", "blockworld", "--problem", "p01", "--actions", path.to_str().unwrap()], "restack('b3', 'b2', 'b1')\nPickup('b2')\n");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lines = json_lines(&out);
    let subs = lines[1]["substeps"].as_array().expect("a learned call lists its sub-steps");
    let actions: Vec<&str> = subs.iter().map(|s| s["action"].as_str().unwrap()).collect();
    assert_eq!(actions, ["Unstack('b3', 'b2')", "Stack('b3', 'b1')"]);
    assert!(subs.iter().all(|s| s["valid"] == true));
    assert!(lines[2].get("substeps").is_none(), "a basic action has no sub-steps");
    std::fs::write(&path, "def broken(:\n    pass\n").unwrap();
    let out = learnact(&["play", "--env", "blockworld", "--actions", path.to_str().unwrap()], "");
    assert_one_line_error(&out, "SyntaxError at line 1, column 12");
    let out = learnact(&["play", "--env", "blockworld", "--wall-ms", "18446744073709551615"], "");
    assert!(!out.status.success() && !String::from_utf8_lossy(&out.stderr).contains("panicked"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn zero_samples_are_refused() {
    for cmd in ["train", "bench"] {
        let out = learnact(&[cmd, "--samples", "0", "--headless"][..if cmd == "train" { 4 } else { 3 }], "");
        assert!(!out.status.success(), "{cmd} --samples 0 must fail");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--samples") && err.contains("'0'"), "{cmd}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

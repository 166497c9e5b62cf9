//! The household game's command-line contract, through the real binary:
//! `learnact play --env alfworld --problem GAME_FILE --dialect alfworld-0.3.5|alfworld-0.4.2
//! --json --admissible`, commands on stdin, compared with every public trace of the real engine.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

use serde_json::Value;

#[test]
fn every_public_trace_replays_identically_through_play() {
    let dir: PathBuf = super::support::data("fidelity/alfworld-public");
    let text = std::fs::read_to_string(dir.join("traces.jsonl")).unwrap_or_else(|e| panic!("cannot read the vendored traces in {}: {e}", dir.display()));
    let mut checked = 0;
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let case: Value = serde_json::from_str(line).unwrap();
        let id = case["case_id"].as_str().unwrap().to_string();
        let dialect = format!("alfworld-{}", case["grammar"].as_str().unwrap());
        let game = dir.join(case["game_file"].as_str().unwrap());
        let steps = case["steps"].as_array().unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_learnact"))
            .args(["play", "--env", "alfworld", "--problem", game.to_str().unwrap(), "--dialect", &dialect, "--json", "--admissible"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut input = String::new();
        for s in steps {
            input.push_str(s["command"].as_str().unwrap());
            input.push('\n');
        }
        child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(out.status.success(), "{id}: {}", String::from_utf8_lossy(&out.stderr));
        let lines: Vec<Value> = String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
        assert_eq!(lines.len(), steps.len() + 1, "{id}");
        assert_eq!(lines[0]["observation"], case["initial_observation_without_header"], "{id}: reset");
        assert_eq!(lines[0]["goal"], case["goal"], "{id}: goal");
        assert_eq!(lines[0]["admissible"], case["initial_admissible_commands"], "{id}: reset admissible");
        for (i, (ours, real)) in lines[1..].iter().zip(steps).enumerate() {
            assert_eq!(ours["observation"], real["observation"], "{id}: step {}", i + 1);
            assert_eq!(ours["admissible"], real["admissible_commands"], "{id}: step {} admissible", i + 1);
            assert_eq!(ours["done"], real["won"], "{id}: step {} won", i + 1);
        }
        checked += 1;
    }
    assert!(checked > 0);
}

#[test]
fn bad_household_input_is_one_clear_sentence() {
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_learnact")).args(args).stdin(Stdio::null()).output().unwrap();
    let out = run(&["play", "--env", "alfworld", "--problem", "no-such-scene", "--json"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("learnact: error: ") && !err.contains("panicked"), "{err}");
    let dir = std::env::temp_dir().join(format!("learnact-bad-game-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("game.tw-pddl");
    std::fs::write(&bad, "{\"pddl_domain\": \"(define (domain").unwrap();
    let out = run(&["play", "--env", "alfworld", "--problem", bad.to_str().unwrap(), "--json"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    let out = run(&["play", "--env", "blockworld", "--dialect", "alfworld-0.4.2", "--json"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--env alfworld"), "{err}");
}

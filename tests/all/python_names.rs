//! PDDL names that are not Python names, through the binary: learned functions calling basic
//! actions whose parameters are Python keywords or have hyphens (`?from`, `?in`, `?class`,
//! `?lambda`, `?loc-from`, `?new-open`), in real IPC domains (Sokoban, Openstacks) and in one
//! whose actions and predicates differ only by `-`/`_` (`tests/data/python-names`), by
//! `play --actions` and by a whole `train --domain` run that a person's library continues.

use std::io::Write;
use std::path::Path;
use std::process::{Output, Stdio};

use super::support::{data, fresh_dir, learnact_command, run_learnact};

fn play(domain: &Path, problem: &Path, actions: &Path, lines: &str) -> Vec<serde_json::Value> {
    let mut child = learnact_command()
        .args(["play", "--domain", s(domain), "--problem", s(problem), "--actions", s(actions), "--json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(lines.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    ok(&out);
    String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).expect("a JSON line")).collect()
}

fn ok(out: &Output) -> String {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).to_string()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The sub-steps of a learned call's line, as (call, valid).
fn substeps(line: &serde_json::Value) -> Vec<(String, bool)> {
    let subs = line["substeps"].as_array().unwrap_or_else(|| panic!("a learned call lists its sub-steps: {line}"));
    subs.iter().map(|s| (s["action"].as_str().unwrap().to_string(), s["valid"].as_bool().unwrap())).collect()
}

const NAMES_LIBRARY: &str = "def fetch(thing, room):
    \"\"\"Picks up a thing where it lies, by both pick actions.\"\"\"
    pick_up_2(thing, room)
    return pick_up(class_=thing, lambda_=room)
";

#[test]
fn learned_calls_work_when_parameters_are_keywords_and_actions_differ_only_by_hyphens() {
    let dir = fresh_dir("pynames", "play");
    let library = dir.join("library.py");
    std::fs::write(&library, NAMES_LIBRARY).unwrap();
    let domain = data("python-names/domain.pddl");
    let lines = play(&domain, &data("python-names/p3.pddl"), &library, "fetch('key-b', 'kitchen')\nmove(in_='key-b', from_='kitchen', loc_to='hall-1')\n");
    assert_eq!(substeps(&lines[1]), [("pick_up_2('key-b', 'kitchen')".to_string(), true), ("pick_up('key-b', 'kitchen')".to_string(), true)], "{}", lines[1]);
    // Observations keep the PDDL names of predicates and objects.
    let observation = lines[1]["observation"].as_str().unwrap();
    assert!(observation.contains("held-by(key-b, kitchen).") && observation.contains("held_by(key-b)."), "{observation}");
    assert_eq!(lines[2]["valid"], true, "a basic action called with its parameters' Python names: {}", lines[2]);
    assert_eq!(lines[2]["done"], true, "{}", lines[2]);
}

#[test]
fn learned_calls_work_in_real_ipc_domains_with_keyword_and_hyphenated_parameters() {
    let dir = fresh_dir("pynames", "ipc");
    // Sokoban: move(p, from_, to, dir).
    let walk = dir.join("walk.py");
    std::fs::write(&walk, "def walk(player, start, end, way):\n    return move(player, from_=start, to=end, dir=way)\n").unwrap();
    let lines = play(&data("ipc/sokoban/domain.pddl"), &data("ipc/sokoban/task01.pddl"), &walk, "walk('player-01', 'pos-5-5', 'pos-5-4', 'dir-up')\n");
    assert_eq!(substeps(&lines[1]), [("move('player-01', 'pos-5-5', 'pos-5-4', 'dir-up')".to_string(), true)], "{}", lines[1]);
    // Openstacks: open_new_stack(open, new_open), start_order(o, avail, new_avail).
    let stacks = dir.join("stacks.py");
    std::fs::write(&stacks, "def open_two(a, b, c):\n    open_new_stack(a, b)\n    return open_new_stack(open=b, new_open=c)\n").unwrap();
    let lines = play(
        &data("ipc/openstacks/domain.pddl"),
        &data("ipc/openstacks/task01.pddl"),
        &stacks,
        "open_two('n0', 'n1', 'n2')\nstart_order(o='o1', avail='n2', new_avail='n1')\n",
    );
    assert_eq!(substeps(&lines[1]), [("open_new_stack('n0', 'n1')".to_string(), true), ("open_new_stack('n1', 'n2')".to_string(), true)], "{}", lines[1]);
    assert_eq!(lines[2]["valid"], true, "{}", lines[2]);
}

#[test]
fn a_train_run_on_such_a_domain_shows_python_names_and_takes_a_library_that_calls_them() {
    let root = fresh_dir("pynames", "train");
    let problems = root.join("problems");
    std::fs::create_dir_all(&problems).unwrap();
    for e in std::fs::read_dir(data("python-names")).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), problems.join(e.file_name())).unwrap();
    }
    let domain = problems.join("domain.pddl");
    let parent = root.join("run");
    let args = [
        "train",
        "--review",
        "auto",
        "--domain",
        s(&domain),
        "--problems",
        s(&problems),
        "--model",
        "scripted",
        "--samples",
        "1",
        "--iterations",
        "1",
        "--headless",
        "--run-dir",
        s(&parent),
    ];
    ok(&run_learnact(&args));
    // The agent's prompt lists the actions by their Python names, and the scripted agent's
    // calls in those names solve the test problem.
    let transcript = ok(&run_learnact(&["export", s(&parent), "--transcripts", "md", "--out", s(&root.join("run.md"))]));
    let text = std::fs::read_to_string(root.join("run.md")).unwrap_or(transcript);
    for signature in ["move(in_, from_, loc_to)", "pick_up_2(class_, loc_from)", "pick_up(class_, lambda_)", "set_(i, r)"] {
        assert!(text.contains(signature), "the prompts show {signature}");
    }
    assert!(!text.contains("loc-to,") && !text.contains("(in, from"), "no PDDL parameter name in a signature");
    let results: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(parent.join("results.json")).unwrap()).unwrap();
    let problems_tested = results["problems"].as_array().unwrap();
    assert!(!problems_tested.is_empty() && problems_tested.iter().all(|p| p["success"] == true), "{results}");
    // A person's library for iteration 1: its test case calls the basic actions (by keyword
    // too) in the sandbox on a training problem before the fork is written.
    let library = root.join("library.py");
    std::fs::write(&library, format!("{NAMES_LIBRARY}\nfetch('key-a', 'hall-1')\n")).unwrap();
    let fork = root.join("fork");
    ok(&run_learnact(&["fork", s(&parent), "--iteration", "1", "--library", s(&library), "--run-dir", s(&fork), "--headless"]));
    let events = std::fs::read_to_string(fork.join("events.jsonl")).unwrap();
    assert!(events.contains("def fetch(thing, room)"), "the fork adopted the library");
    assert!(!events.contains("does not load") && !events.contains("SyntaxError"), "the library loads in every episode");
}

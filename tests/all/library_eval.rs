//! A library used with another agent: a run's learned library, and a person's edit of its
//! export, tested by `eval DIR --model M` and `bench --library DIR` with an agent behind our own
//! streaming test server. The results name the library and the agent, the agent's prompts show
//! the library (the edited descriptions, for the edit), and an edit that fails the code check
//! is refused with the reason.

use std::path::Path;

use learnact::run::events::{Event, Results};

use super::learner_replies::{events, serve};
use super::support::{fresh_dir, run_learnact, train_scripted};

/// The other agent: always the same first move, so every episode is short to serve.
fn agent_answer(_body: &serde_json::Value) -> String {
    "Action: Pickup('b1')".into()
}

fn ok(out: &std::process::Output) -> String {
    let text = format!("{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{text}");
    text
}

/// A learnact run of the offline model on blockworld, tested on two problems.
fn trained(root: &Path) -> std::path::PathBuf {
    let dir = root.join("learned");
    let d = dir.to_str().unwrap();
    ok(&train_scripted(&["--env", "blockworld", "--samples", "2", "--iterations", "1", "--test", "p01,p02", "--run-dir", d]));
    dir
}

fn results(dir: &Path) -> Results {
    serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap()
}

/// The agent prompts the server saw, as their user messages.
fn agent_prompts(bodies: &[String]) -> Vec<String> {
    bodies
        .iter()
        .filter_map(|b| serde_json::from_str::<serde_json::Value>(b).ok())
        .filter_map(|v| v["messages"].as_array().and_then(|m| m.iter().find(|m| m["role"] == "user")).and_then(|m| m["content"].as_str()).map(String::from))
        .filter(|p| p.contains("Now do the following task."))
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn eval_tests_a_runs_library_and_a_persons_edit_of_it_with_another_agent() {
    let (url, seen) = serve(agent_answer).await;
    let root = fresh_dir("library-eval", "eval");
    let learned = trained(&root);
    let run_id = learned.file_name().unwrap().to_str().unwrap().to_string();
    let adopted = learnact::run::store::RunDir::open(&learned).unwrap().final_library().unwrap();
    assert!(!adopted.actions.is_empty(), "the offline model learned functions");

    // The run's own library with another agent.
    let eval_dir = root.join("eval-run");
    let (l, e, u) = (learned.clone(), eval_dir.clone(), url.clone());
    let out = tokio::task::spawn_blocking(move || {
        run_learnact(&["eval", l.to_str().unwrap(), "--model", "other-agent", "--base-url", &u, "--run-dir", e.to_str().unwrap()])
    })
    .await
    .unwrap();
    let text = ok(&out);
    let r = results(&eval_dir);
    assert_eq!(r.library.as_deref(), Some(format!("run {run_id}").as_str()));
    assert!(r.model.contains("other-agent"), "{}", r.model);
    assert_eq!(r.problems.iter().map(|p| p.problem.as_str()).collect::<Vec<_>>(), ["p01", "p02"], "the run's test problems");
    assert!(text.contains(&format!("agent model: {}; library given: run {run_id}", r.model)), "{text}");
    let given = events(&eval_dir).into_iter().find_map(|e| if let Event::LibraryGiven { library, .. } = e { Some(library) } else { None });
    assert_eq!(given.as_ref(), Some(&adopted), "the run tests the library as it was adopted");
    let prompts = agent_prompts(&seen.lock().unwrap());
    // Every function with its description: an empty description is in every prompt, so it
    // would show nothing.
    for a in &adopted.actions {
        assert!(!a.description.trim().is_empty(), "{} has a description: {adopted:?}", a.name);
    }
    assert!(!prompts.is_empty(), "the other agent was asked");
    for p in &prompts {
        for a in &adopted.actions {
            assert!(p.contains(&a.name) && p.contains(a.description.trim()), "the other agent is shown {} and its description:\n{p}", a.name);
        }
    }

    // A person edits the exported module: a new description for the first function.
    let py = root.join("edited.py");
    ok(&run_learnact(&["export", learned.to_str().unwrap(), "--out", py.to_str().unwrap()]));
    let first = &adopted.actions[0];
    let module = std::fs::read_to_string(&py).unwrap().replace(first.description.trim(), "EDITED: call this when the arm is empty.");
    std::fs::write(&py, module).unwrap();
    seen.lock().unwrap().clear();
    let edit_dir = root.join("edit-run");
    let (l, p, e, u) = (learned.clone(), py.clone(), edit_dir.clone(), url.clone());
    let out = tokio::task::spawn_blocking(move || {
        run_learnact(&[
            "eval",
            l.to_str().unwrap(),
            "--library",
            p.to_str().unwrap(),
            "--model",
            "other-agent",
            "--base-url",
            &u,
            "--run-dir",
            e.to_str().unwrap(),
        ])
    })
    .await
    .unwrap();
    ok(&out);
    assert_eq!(results(&edit_dir).library.as_deref(), Some(py.to_str().unwrap()));
    let prompts = agent_prompts(&seen.lock().unwrap());
    assert!(
        !prompts.is_empty() && prompts.iter().all(|p| p.contains("EDITED: call this when the arm is empty.")),
        "the edited description is what the agent reads"
    );

    // An edit the check refuses: the run stops at once with one sentence that says why.
    std::fs::write(&py, format!("{}\n\ndef peek(b):\n    if Clear(b):\n        Pickup(b)\n        Putdown(b)\n", std::fs::read_to_string(&py).unwrap()))
        .unwrap();
    let bad_dir = root.join("bad-run");
    let out =
        run_learnact(&["eval", learned.to_str().unwrap(), "--library", py.to_str().unwrap(), "--model", "scripted", "--run-dir", bad_dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("does not pass the check") && err.contains("uses 'Clear'"), "{err}");
    assert!(!err.contains("panicked"), "{err}");

    // A library file without a run needs an environment.
    let out = run_learnact(&["eval", py.to_str().unwrap(), "--model", "scripted"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--env"), "{}", String::from_utf8_lossy(&out.stderr));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bench_tests_a_given_library_as_one_more_row_beside_the_methods() {
    let (url, _seen) = serve(agent_answer).await;
    let root = fresh_dir("library-eval", "bench");
    let learned = trained(&root);
    let run_id = learned.file_name().unwrap().to_str().unwrap().to_string();
    let split = root.join("split.toml");
    std::fs::write(&split, "train = [\"p04\"]\ntest = [\"p01\", \"p02\"]\n").unwrap();
    let runs = root.join("bench");
    let (l, s, r, u) = (learned.clone(), split.clone(), runs.clone(), url.clone());
    let out = tokio::task::spawn_blocking(move || {
        run_learnact(&[
            "bench",
            "--env",
            "blockworld",
            "--methods",
            "act",
            "--library",
            l.to_str().unwrap(),
            "--model",
            "other-agent",
            "--base-url",
            &u,
            "--split",
            s.to_str().unwrap(),
            "--runs-dir",
            r.to_str().unwrap(),
        ])
    })
    .await
    .unwrap();
    let text = ok(&out);
    assert!(text.contains("| act |") && text.contains(&format!("| library {run_id} |")), "{text}");
    assert!(text.contains("agent model: other-agent"), "{text}");
    let row =
        std::fs::read_dir(&runs).unwrap().filter_map(|e| e.ok()).map(|e| e.path()).find(|p| p.join("given-library.json").exists()).expect("the library's run");
    let r = results(&row);
    assert_eq!((r.library.as_deref(), r.problems.len()), (Some(format!("run {run_id}").as_str()), 2), "tested on the bench's problems");
}

/// `--usage-example` moves the library's usage example in the agent prompt: after the basic
/// example (`last`), or in its place (`only`), and the run records the choice.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_usage_example_goes_where_usage_example_puts_it() {
    let (url, seen) = serve(agent_answer).await;
    let root = fresh_dir("library-eval", "usage-place");
    let learned = trained(&root);
    let usage = learnact::run::store::RunDir::open(&learned).unwrap().final_library().unwrap().usage.trim().to_string();
    assert!(!usage.is_empty(), "the offline model wrote a usage example");
    let config = learnact::env::catalog::find("blockworld").unwrap().config.clone();
    let basic = config.example.trim().to_string();
    for place in ["first", "last", "only"] {
        seen.lock().unwrap().clear();
        let dir = root.join(format!("eval-{place}"));
        let (l, d, u) = (learned.clone(), dir.clone(), url.clone());
        let out = tokio::task::spawn_blocking(move || {
            run_learnact(&[
                "eval",
                l.to_str().unwrap(),
                "--model",
                "other-agent",
                "--base-url",
                &u,
                "--usage-example",
                place,
                "--problems",
                "p01",
                "--run-dir",
                d.to_str().unwrap(),
            ])
        })
        .await
        .unwrap();
        ok(&out);
        let toml = std::fs::read_to_string(dir.join("run.toml")).unwrap();
        assert!(toml.contains(&format!("usage_example = \"{place}\"")), "run.toml records the place: {toml}");
        let prompts = agent_prompts(&seen.lock().unwrap());
        assert!(!prompts.is_empty(), "the agent was asked");
        for p in &prompts {
            let at_usage = p.find(&usage).unwrap_or_else(|| panic!("{place}: the usage example is shown: {p}"));
            match (place, p.find(&basic)) {
                ("first", Some(at_basic)) => assert!(at_usage < at_basic, "first: the usage example comes before the basic one: {p}"),
                ("last", Some(at_basic)) => assert!(at_basic < at_usage, "last: the basic example comes before the usage one: {p}"),
                ("only", None) => {}
                (_, found) => panic!("{place}: the basic example is {}shown: {p}", if found.is_some() { "" } else { "not " }),
            }
        }
    }
}

/// The person-reviewed libraries of the Qwen measurement (`docs/measurements/qwen/<env>/
/// reviewed-library.json`, the README's "A small model made better"), loaded by `eval` as a
/// reader would evaluate them on the first test problem: `eval` takes each, and the agent is
/// shown every function with its description and the library's usage example.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_committed_reviewed_libraries_load_with_eval() {
    let (url, seen) = serve(agent_answer).await;
    let root = fresh_dir("library-eval", "reviewed");
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/measurements/qwen");
    for (env, problem) in [("blockworld", "p01"), ("gripper", "p01"), ("tyreworld", "p02")] {
        seen.lock().unwrap().clear();
        let library = docs.join(env).join("reviewed-library.json");
        let lib: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&library).unwrap()).unwrap();
        let dir = root.join(env);
        let (l, d, u) = (library.clone(), dir.clone(), url.clone());
        let out = tokio::task::spawn_blocking(move || {
            run_learnact(&[
                "eval",
                l.to_str().unwrap(),
                "--env",
                env,
                "--problems",
                problem,
                "--max-steps",
                "1",
                "--usage-example",
                "only",
                "--model",
                "other-agent",
                "--base-url",
                &u,
                "--run-dir",
                d.to_str().unwrap(),
            ])
        })
        .await
        .unwrap();
        ok(&out);
        assert_eq!(results(&dir).library.as_deref(), Some(library.to_str().unwrap()), "{env}");
        let prompts = agent_prompts(&seen.lock().unwrap());
        assert!(!prompts.is_empty(), "{env}: the agent was asked");
        let actions = lib["actions"].as_array().unwrap();
        assert!(!actions.is_empty(), "{env}: the library has functions");
        for a in actions {
            let (name, description) = (a["name"].as_str().unwrap(), a["description"].as_str().unwrap().trim());
            assert!(prompts[0].contains(name) && prompts[0].contains(description), "{env}: the agent is shown {name} and its description:\n{}", prompts[0]);
        }
        let usage = lib["usage"].as_str().unwrap().trim();
        assert!(!usage.is_empty() && prompts[0].contains(usage), "{env}: the agent is shown the usage example:\n{}", prompts[0]);
    }
}

/// The tyreworld library the reviewer wrote reaches every test problem's goal from its initial
/// state with the calls its descriptions say to write for the goal's sentences (what the
/// reviewer checked with `play --actions` before committing it).
#[test]
fn the_reviewed_tyreworld_library_reaches_each_test_goal_by_its_descriptions() {
    let library = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/measurements/qwen/tyreworld/reviewed-library.json");
    let lib: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(library).unwrap()).unwrap();
    let module: Vec<&str> = lib["actions"].as_array().unwrap().iter().map(|a| a["source"].as_str().unwrap()).collect();
    let root = fresh_dir("library-eval", "tyreworld-goals");
    let py = root.join("reviewed.py");
    std::fs::write(&py, module.join("\n\n")).unwrap();
    let cases: [(&str, &[&str]); 5] = [
        ("p02", &["put_wheel_on('r1', 'the-hub1')", "close_boot()"]),
        ("p03", &["inflate_wheel('r1')", "put_in_boot('w1')"]),
        ("p04", &["inflate_wheel('r1')", "close_boot()"]),
        ("p10", &["put_wheel_on('r2', 'the-hub2')", "close_boot()"]),
        ("p11", &["inflate_wheel('r1')", "inflate_wheel('r2')", "put_in_boot('w2')"]),
    ];
    for (problem, calls) in cases {
        use std::io::Write;
        let mut child = super::support::learnact_command()
            .args(["play", "--env", "tyreworld", "--problem", problem, "--actions", py.to_str().unwrap()])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        child.stdin.take().unwrap().write_all(format!("{}\n", calls.join("\n")).as_bytes()).unwrap();
        let out = child.wait_with_output().unwrap();
        let steps: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
        assert_eq!(steps.len(), calls.len() + 1, "{problem}: {steps:?}");
        assert!(steps[1..].iter().all(|s| s["valid"] == true), "{problem}: every call is valid: {steps:?}");
        let last = steps.last().unwrap();
        assert_eq!(last["done"], true, "{problem}: the goal holds after the last call: {last}");
    }
}

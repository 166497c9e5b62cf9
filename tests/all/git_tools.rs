//! `--env git-tools` against the real reference git MCP server (`mcp-server-git`, installed by
//! `scripts/git-tools-venv.sh` into `.ci/venv-git`, which `.ci/run` calls): every task's answer
//! solves it and replays identically, the tool list is what the instruction lists, the examples
//! replay, the offline model learns a function there, and a server killed mid-episode is a
//! failure naming it (the episode not scored, the run stopped to be resumed), never a hang.
//! Without the venv the tests fail under CI=true and are listed as skipped elsewhere.

use std::path::{Path, PathBuf};
use std::process::Command;

use learnact::env::catalog::{self, Selection};
use learnact::env::mcp_tools::McpToolsEnv;
use learnact::env::Environment;

use super::support::{data, fresh_dir, learnact_command, log_records, require};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The venv's server, when `scripts/git-tools-venv.sh` has installed it.
fn server(test: &str) -> Option<PathBuf> {
    let path = root().join(".ci/venv-git/bin/mcp-server-git");
    let what = "the git MCP server is not in .ci/venv-git (scripts/git-tools-venv.sh installs it; .ci/run calls it)";
    require(test, what, path.is_file()).then_some(path)
}

fn open(problem: &str) -> Box<dyn Environment> {
    let sel = Selection { env: Some("git-tools".into()), problem: Some(problem.into()), ..Default::default() };
    catalog::open(&sel).unwrap_or_else(|e| panic!("{problem}: {e}")).environment()
}

/// The scripted answers, by problem.
fn answers() -> Vec<(String, Vec<String>)> {
    let text = catalog::find("git-tools").unwrap().scripted.unwrap();
    let table: toml::Value = toml::from_str(text).unwrap();
    table["answer"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| (a["problem"].as_str().unwrap().to_string(), a["steps"].as_array().unwrap().iter().map(|s| s.as_str().unwrap().to_string()).collect()))
        .collect()
}

/// Plays `steps`, returning every observation (the reset's first).
fn play(env: &mut dyn Environment, steps: &[String]) -> Vec<String> {
    let mut seen = vec![env.reset().observation];
    for s in steps {
        let r = env.step(s);
        assert!(r.valid, "{s}: {}", r.observation);
        seen.push(r.observation);
    }
    seen
}

#[test]
fn every_task_is_solved_by_its_answer_on_the_real_server_and_not_before() {
    if server("git_tools::every_task_is_solved_by_its_answer_on_the_real_server_and_not_before").is_none() {
        return;
    }
    let b = catalog::find("git-tools").unwrap();
    let answers = answers();
    assert_eq!(b.problems.len(), 20, "twenty tasks");
    assert_eq!(answers.len(), 20, "an answer for each");
    for (problem, steps) in &answers {
        let mut env = open(problem);
        let start = env.reset();
        assert!(!env.success() && start.observation.contains("On branch"), "{problem} starts unsolved: {}", start.observation);
        for (i, s) in steps.iter().enumerate() {
            let r = env.step(s);
            assert!(r.valid, "{problem} step {s}: {}", r.observation);
            assert_eq!(r.done, i + 1 == steps.len(), "{problem}: solved exactly at the last step ({s})");
        }
        assert_eq!(env.progress(), 1.0, "{problem}");
        assert!(env.outside_failure().is_none());
    }
}

#[test]
fn an_episode_replays_identically_commit_hashes_included() {
    if server("git_tools::an_episode_replays_identically_commit_hashes_included").is_none() {
        return;
    }
    let (_, steps) = answers().into_iter().find(|(p, _)| p == "p10").unwrap();
    let first = play(open("p10").as_mut(), &steps);
    let again = play(open("p10").as_mut(), &steps);
    assert!(first[2].starts_with("Changes committed successfully with hash "), "{first:?}");
    assert_eq!(first, again, "the fixed author, committer and dates give the same hashes");
    // The working directory's path never shows.
    assert!(first.iter().all(|o| !o.contains(&std::env::temp_dir().display().to_string())), "{first:?}");
}

#[test]
fn the_tools_are_the_instructions_basic_actions_and_errors_are_invalid_steps() {
    if server("git_tools::the_tools_are_the_instructions_basic_actions_and_errors_are_invalid_steps").is_none() {
        return;
    }
    let b = catalog::find("git-tools").unwrap();
    let mut env = open("p01");
    let signatures: Vec<String> = env.basic_actions().iter().map(|a| a.signature()).collect();
    assert_eq!(signatures.len(), 12, "{signatures:?}");
    for s in &signatures {
        assert!(b.config.instruction.contains(&format!("{s}:")), "the instruction lists {s}");
    }
    assert!(signatures.contains(&"git_log(end_timestamp=None, max_count=10, start_timestamp=None)".to_string()), "{signatures:?}");
    assert!(!signatures.iter().any(|s| s.contains("repo_path")), "the fixed repo_path is hidden");
    env.reset();
    let r = env.step("git_commit('Nothing staged')");
    assert!(!r.valid && !r.done && r.observation.contains("No changes staged for commit"), "a tool error is an invalid step with its text: {r:?}");
    let r = env.step("git_checkout('no-such-branch')");
    assert!(!r.valid && r.observation.contains("no-such-branch"), "{r:?}");
    let r = env.step("git_add(paths=['README.md'])");
    assert!(!r.valid && r.observation.contains("unexpected keyword argument 'paths'"), "{r:?}");
    let r = env.step("git_push()");
    assert!(!r.valid && r.observation.contains("git_push is not one of the tools"), "{r:?}");
    assert!(env.step("git_log(max_count=1)").observation.starts_with("Commit history:"), "an optional parameter by name");
    assert!(env.state_text().contains("Initial commit"), "the observe command's text is the state");
    assert!(env.outside_failure().is_none(), "refusals are not failures of the server");
}

/// The agent's example and the Reflexion learner's failed attempt are real: replaying them on
/// the real server gives exactly their observations.
#[test]
fn the_examples_replay_on_the_real_server() {
    if server("git_tools::the_examples_replay_on_the_real_server").is_none() {
        return;
    }
    let b = catalog::find("git-tools").unwrap();
    let attempt = b.config.reflexion_example.trim().split("\nThe task was not completed.").next().unwrap().to_string();
    for (which, text, solves) in [("example", b.config.example.trim().to_string(), true), ("reflexion", attempt, false)] {
        let mut env = open(&b.config.example_problem);
        let start = env.reset();
        let mut expected = format!("Goal: {}\nObservation: {}", start.goal, start.observation);
        let actions: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("Action: ")).collect();
        for a in &actions {
            expected.push_str(&format!("\nAction: {a}\nObservation: {}", env.step(a).observation));
        }
        assert_eq!(text, expected, "{which} replays exactly");
        assert_eq!(env.success(), solves, "{which}");
    }
}

/// What done looks like for the issue: the offline model learns at least one function over the
/// real server, adopts it, and the test stage uses it.
#[test]
fn the_offline_model_learns_a_function_over_the_real_server_and_tests_it() {
    if server("git_tools::the_offline_model_learns_a_function_over_the_real_server_and_tests_it").is_none() {
        return;
    }
    let run = fresh_dir("git-tools", "train").join("run");
    let out = learnact_command()
        .args(["train", "--env", "git-tools", "--model", "scripted", "--review", "auto", "--headless", "--run-dir"])
        .arg(&run)
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    let library = std::fs::read_to_string(run.join("actions/v1.py")).unwrap();
    assert!(library.contains("def commit_files(paths, message):") || library.contains("def start_branch("), "{library}");
    let results: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(run.join("results.json")).unwrap()).unwrap();
    assert!(results["success_rate"].as_f64().unwrap() > 0.5, "{results}");
    let learned_calls =
        log_records(&run).iter().filter(|r| matches!(&r.event, learnact::run::events::Event::EpisodeStep { substeps, .. } if !substeps.is_empty())).count();
    assert!(learned_calls > 0, "learned functions ran over the server");
}

/// A task folder for the dying server: p03 with the proxy in front of the real server.
fn dying_tasks(dir: &Path, server: &Path, count_file: &Path) -> PathBuf {
    let tasks = dir.join("tasks");
    std::fs::create_dir_all(&tasks).unwrap();
    let p03 = catalog::find("git-tools").unwrap().problem("p03").unwrap().1;
    let server_table = format!(
        "\n[server]\ncommand = \"python3\"\nargs = [{:?}, {:?}, {:?}]\n",
        data("mcp_dying_proxy.py").display().to_string(),
        count_file.display().to_string(),
        server.display().to_string()
    );
    std::fs::write(tasks.join("k1.toml"), format!("{p03}{server_table}")).unwrap();
    std::fs::write(tasks.join("k2.toml"), format!("{p03}{server_table}")).unwrap();
    tasks
}

#[test]
fn a_server_killed_mid_episode_is_a_failure_that_names_it_never_a_hang() {
    if server("git_tools::a_server_killed_mid_episode_is_a_failure_that_names_it_never_a_hang").is_none() {
        return;
    }
    let opened = catalog::open(&Selection { env: Some("git-tools".into()), problem: Some("p01".into()), ..Default::default() }).unwrap();
    let catalog::World::McpTools(world) = &opened.world else { panic!("git-tools is MCP tools") };
    let mut env = McpToolsEnv::new(world.clone());
    env.reset();
    assert!(env.step("git_status()").valid);
    let pid = env.server_pid().expect("the episode's server runs");
    assert!(Command::new("kill").args(["-9", &pid.to_string()]).status().unwrap().success());
    let r = env.step("git_add(['README.md'])");
    assert!(!r.valid && r.done, "{r:?}");
    let why = env.outside_failure().expect("the server's death is a failure of the process");
    assert!(why.starts_with("the MCP server .ci/venv-git/bin/mcp-server-git failed the call of git_add"), "{why}");
    assert!(why.contains("signal: 9"), "how it exited: {why}");
    assert_eq!(env.step("git_status()").observation, why, "and it stays failed");
}

#[test]
fn a_run_whose_server_dies_stops_resumably_naming_it_and_the_resumed_run_finishes() {
    let Some(server) = server("git_tools::a_run_whose_server_dies_stops_resumably_naming_it_and_the_resumed_run_finishes") else { return };
    let dir = fresh_dir("git-tools", "dying");
    let count = dir.join("die-after");
    std::fs::write(&count, "1").unwrap();
    let tasks = dying_tasks(&dir, &server, &count);
    let run = dir.join("run");
    let out = learnact_command()
        .args(["train", "--env", "git-tools", "--problems"])
        .arg(&tasks)
        .args(["--train", "k1", "--test", "k2", "--model", "scripted", "--review", "auto", "--headless", "--run-dir"])
        .arg(&run)
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "the run stops: {stderr}");
    assert!(stderr.contains("the MCP server python3"), "names the server: {stderr}");
    assert!(stderr.contains("proxy: the git server was killed after 1 tool calls"), "and its last words: {stderr}");
    assert!(stderr.contains("the episode is not scored, and `learnact resume` runs it again"), "{stderr}");
    let not_scored = log_records(&run).iter().filter(|r| matches!(r.event, learnact::run::events::Event::EpisodeNotScored { .. })).count();
    assert!(not_scored >= 1, "the episode the server cut short is not scored");
    // The server is well again: the run resumes and finishes.
    std::fs::write(&count, "1000").unwrap();
    let resumed = learnact_command().arg("resume").arg(&run).stdin(std::process::Stdio::null()).output().unwrap();
    assert!(resumed.status.success(), "{}\n{}", String::from_utf8_lossy(&resumed.stdout), String::from_utf8_lossy(&resumed.stderr));
    let results: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(run.join("results.json")).unwrap()).unwrap();
    assert_eq!(results["success_rate"].as_f64(), Some(1.0), "{results}");
}

#[test]
fn a_malformed_task_file_is_refused_naming_the_file_and_the_field() {
    let dir = fresh_dir("git-tools", "malformed");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "setup = 'git init -q'\ncheck = 'true'\n").unwrap();
    let e = catalog::open(&Selection { env: Some("git-tools".into()), problem: Some(bad.display().to_string()), ..Default::default() }).err().unwrap();
    assert_eq!(e.to_string(), format!("the task file {} has no `goal` (the sentence the agent is given)", bad.display()));
    let e = catalog::open(&Selection { env: Some("mcp".into()), problem: Some(bad.display().to_string()), ..Default::default() }).err().unwrap();
    assert!(e.to_string().starts_with(&format!("the task file {} has no `server`", bad.display())), "a task file alone must name its server: {e}");
    std::fs::write(&bad, "goal = 'g'\ncheck = 'true'\n[server]\ncommand = 'srv'\ntimeout_secs = 'soon'\n").unwrap();
    let out = learnact_command().args(["train", "--env", "git-tools", "--problems"]).arg(&dir).args(["--model", "scripted", "--headless"]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && stderr.contains("bad.toml") && stderr.contains("timeout_secs"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn a_server_that_cannot_start_says_how_to_install_it() {
    let dir = fresh_dir("git-tools", "missing");
    let task = dir.join("t.toml");
    std::fs::write(&task, "goal = 'g'\ncheck = 'true'\n[server]\ncommand = './no/such/server'\n").unwrap();
    let e = catalog::open(&Selection { env: Some("git-tools".into()), problem: Some(task.display().to_string()), ..Default::default() }).err().unwrap();
    let e = e.to_string();
    assert!(e.starts_with("cannot start the MCP server ./no/such/server") && e.ends_with("install it with scripts/git-tools-venv.sh"), "{e}");
}

/// Learned code calls the tools as Python functions: an optional parameter left out takes its
/// default (the server's, for one whose default is `None`), a list passes as a list.
#[test]
fn learned_code_calls_tools_with_defaults_and_lists_in_the_sandbox() {
    if server("git_tools::learned_code_calls_tools_with_defaults_and_lists_in_the_sandbox").is_none() {
        return;
    }
    use learnact::python::runtime::{ActionRuntime, RuntimeConfig};
    let config = RuntimeConfig { worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()), ..RuntimeConfig::default() };
    let mut rt = ActionRuntime::new(open("p02"), learnact::env::Dialect::Clean, config);
    rt.reset();
    rt.load("def commit_two(a, b, message):\n    git_add([a, b])\n    git_log()\n    git_create_branch('side')\n    return git_commit(message)\n").unwrap();
    let out = rt.execute("commit_two('a.py', 'b.py', 'Fix parser')");
    assert!(out.valid && out.done && out.error.is_none(), "{out:?}");
    let steps: Vec<&str> = out.substeps.iter().map(|s| s.action.as_str()).collect();
    assert_eq!(steps, ["git_add(['a.py', 'b.py'])", "git_log(None, 10, None)", "git_create_branch('side', None)", "git_commit('Fix parser')"], "{out:?}");
    assert!(out.substeps[1].observation.starts_with("Commit history:"), "{:?}", out.substeps[1]);
    assert_eq!(out.substeps[2].observation, "Created branch 'side' from 'main'");
}

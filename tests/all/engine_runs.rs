//! The engine through the binary: a run for every method, `eval`, `export`, `runs`, and the
//! reliability contract — a run killed with SIGKILL at many points and resumed each time ends
//! with the same library, results and events as an uninterrupted run; a dead model server and a
//! torn log line leave a resumable run and a clear message.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use learnact::learn::emitter::canonical;
use learnact::run::events::{Event, Library};
use learnact::run::store::{read_log, RunDir};

use super::support::{learnact_command as bin, run_learnact as run, train_scripted};

fn temp(name: &str) -> PathBuf {
    super::support::fresh_dir("engine", name)
}

fn results(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).expect("results.json")).unwrap()
}

fn final_library(dir: &Path) -> Library {
    RunDir { path: dir.to_path_buf() }.final_library().unwrap()
}

/// The run's events as a multiset of identities, without the ones a resume adds.
fn event_multiset(dir: &Path) -> HashMap<String, usize> {
    let mut m = HashMap::new();
    for r in read_log(&dir.join("events.jsonl")).unwrap().records {
        match &r.event {
            Event::RunResumed { .. } | Event::RunFailed { .. } | Event::Notice { .. } => continue,
            // The run id is the folder's name; everything else must match.
            Event::RunStarted { .. } => {
                *m.entry("run_started".to_string()).or_insert(0) += 1;
                continue;
            }
            _ => {}
        }
        *m.entry(canonical(&r.event)).or_insert(0) += 1;
    }
    m
}

#[test]
fn every_method_trains_evaluates_and_exports() {
    let root = temp("methods");
    for method in ["learnact", "act", "react", "act+reflexion", "react+reflexion", "codeaspolicy", "voyager"] {
        let dir = root.join(method.replace('+', "-"));
        let dir_s = dir.to_str().unwrap();
        let out = train_scripted(&["--env", "blockworld", "--method", method, "--samples", "2", "--iterations", "1", "--run-dir", dir_s]);
        assert!(out.status.success(), "{method}: {}", String::from_utf8_lossy(&out.stderr));
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(stdout.contains("agent model: scripted"), "{method}: {stdout}");
        let r = results(&dir);
        assert_eq!(r["method"], method);
        assert_eq!(r["problems"].as_array().unwrap().len(), 17, "held-out problems only");
        let eval = run(&["eval", dir_s, "--json"]);
        assert!(eval.status.success(), "{method}: {}", String::from_utf8_lossy(&eval.stderr));
        let e: serde_json::Value = serde_json::from_slice(&eval.stdout).unwrap();
        assert_eq!(e["problems"].as_array().unwrap().len(), 17);
        assert_eq!(e["model"], "scripted");
    }
    let export = run(&["export", root.join("learnact").to_str().unwrap()]);
    let module = String::from_utf8_lossy(&export.stdout);
    assert!(module.contains("def ") && module.contains("\"\"\""), "{module}");
    learnact::python::source::analyze(&module, &[]).expect("the export is valid Python for the sandbox");
    let runs = run(&["runs", "--root", root.to_str().unwrap()]);
    let listing = String::from_utf8_lossy(&runs.stdout);
    assert!(listing.contains("finished") && listing.contains("voyager"), "{listing}");
}

fn train_args(dir: &str) -> Vec<String> {
    [
        "train",
        "--review",
        "auto",
        "--env",
        "gripper",
        "--model",
        "scripted",
        "--headless",
        "--samples",
        "3",
        "--iterations",
        "2",
        "--scripted-latency-ms",
        "3",
        "--run-dir",
        dir,
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn log_lines(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("events.jsonl")).map(|t| t.lines().count()).unwrap_or(0)
}

/// Starts `args`, kills it with SIGKILL once the log has `at` lines. Returns whether it was
/// killed: false when it finished first. A run that failed by itself fails the test, and so
/// does one that hung: its log stopped growing short of `at` lines for five minutes.
fn run_and_kill(args: &[String], dir: &Path, at: usize) -> bool {
    use std::os::unix::process::ExitStatusExt;
    let mut child = bin().args(args).stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    let stderr = |child: &mut std::process::Child| {
        let mut text = String::new();
        if let Some(mut e) = child.stderr.take() {
            use std::io::Read;
            let _ = e.read_to_string(&mut text);
        }
        text
    };
    // Not a limit on the run's speed: only a log that does not grow at all for this long.
    let stall = Duration::from_secs(300);
    let (mut lines, mut grew) = (log_lines(dir), Instant::now());
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let err = stderr(&mut child);
            assert!(status.success(), "the run failed by itself before it was killed ({status}): {err}");
            return false;
        }
        let now = log_lines(dir);
        if now >= at {
            child.kill().unwrap();
            let status = child.wait().unwrap();
            // It may have ended by itself between the look and the kill.
            if status.signal() == Some(libc::SIGKILL) {
                return true;
            }
            let err = stderr(&mut child);
            assert!(status.success(), "the run failed by itself before it was killed ({status}): {err}");
            return false;
        }
        if now != lines {
            (lines, grew) = (now, Instant::now());
        }
        if grew.elapsed() > stall {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("the run hung: its log stayed at {now} lines, short of {at}, for {} s: {}", stall.as_secs(), stderr(&mut child));
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}

#[test]
fn a_run_killed_anywhere_resumes_to_the_same_outcome() {
    let root = temp("crash");
    let reference = root.join("reference");
    let out = bin().args(train_args(reference.to_str().unwrap())).stdin(Stdio::null()).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let total = log_lines(&reference);
    assert!(total > 100, "a run of some length ({total} events)");
    let expected_events = event_multiset(&reference);
    let expected_library = final_library(&reference);
    let expected_results = results(&reference);

    let points: Vec<usize> = (1..=12).map(|i| i * total / 13).collect();
    let crashed = root.join("crashed");
    let crashed_s = crashed.to_str().unwrap().to_string();
    let mut killed = 0;
    // The first kill interrupts `train`; every later one interrupts a `resume`.
    let mut args = train_args(&crashed_s);
    for &at in &points {
        if run_and_kill(&args, &crashed, at) {
            killed += 1;
        }
        args = vec!["resume".into(), crashed_s.clone()];
    }
    assert!(killed >= 10, "killed at {killed} points");
    let out = run(&["resume", &crashed_s]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(final_library(&crashed), expected_library);
    assert_eq!(results(&crashed), expected_results);
    let got = event_multiset(&crashed);
    let missing: Vec<_> =
        expected_events.iter().filter(|(k, n)| got.get(*k) != Some(n)).map(|(k, _)| k.chars().take(160).collect::<String>()).take(3).collect();
    let extra: Vec<_> = got.iter().filter(|(k, n)| expected_events.get(*k) != Some(n)).map(|(k, _)| k.chars().take(160).collect::<String>()).take(3).collect();
    assert!(missing.is_empty() && extra.is_empty(), "lost or duplicated events: missing {missing:?}, extra {extra:?}");
    let seqs: Vec<u64> = read_log(&crashed.join("events.jsonl")).unwrap().records.iter().map(|r| r.seq).collect();
    assert!(seqs.iter().enumerate().all(|(i, s)| *s == i as u64), "sequence numbers without gaps");
}

#[test]
fn a_torn_last_event_is_dropped_on_resume() {
    let root = temp("torn");
    let dir = root.join("run");
    let dir_s = dir.to_str().unwrap().to_string();
    let args = train_args(&dir_s);
    assert!(run_and_kill(&args, &dir, 40), "the run was killed before its end, so its log has a last line to tear");
    use std::io::Write;
    let mut f = std::fs::OpenOptions::new().append(true).open(dir.join("events.jsonl")).unwrap();
    f.write_all(b"{\"seq\":99999,\"time_ms\":1,\"type\":\"episode_st").unwrap();
    drop(f);
    let out = run(&["resume", &dir_s]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(results(&dir)["problems"].as_array().is_some());
}

#[test]
fn a_dead_model_server_leaves_a_resumable_run_and_one_clear_message() {
    let root = temp("dead");
    let dir = root.join("run");
    let dir_s = dir.to_str().unwrap();
    // Nothing listens on port 9 (discard) on a test machine; connections are refused at once.
    let out = run(&[
        "train",
        "--review",
        "auto",
        "--env",
        "blockworld",
        "--model",
        "tiny-model",
        "--base-url",
        "http://127.0.0.1:9/v1",
        "--headless",
        "--run-dir",
        dir_s,
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    let last = err.lines().last().unwrap_or("");
    assert!(last.starts_with("learnact: error: ") && last.contains("learnact resume"), "{err}");
    assert!(last.contains("model"), "{last}");
    assert!(!err.contains("panicked"), "{err}");
    let log = read_log(&dir.join("events.jsonl")).unwrap();
    assert!(log.records.iter().any(|r| matches!(r.event, Event::RunFailed { .. })));
    let run_toml = std::fs::read_to_string(dir.join("run.toml")).unwrap();
    assert!(!run_toml.to_lowercase().contains("api_key"), "{run_toml}");
}

#[test]
fn replay_runs_from_the_cache_alone() {
    let root = temp("replay");
    let first = root.join("first");
    let out = train_scripted(&["--env", "blockworld", "--method", "act", "--test", "p01,p02", "--run-dir", first.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // A new run directory with the same settings and only the cache: every call is replayed.
    let again = root.join("again");
    std::fs::create_dir_all(&again).unwrap();
    std::fs::copy(first.join("run.toml"), again.join("run.toml")).unwrap();
    std::fs::copy(first.join("model-cache.jsonl"), again.join("model-cache.jsonl")).unwrap();
    let out = run(&["resume", again.to_str().unwrap(), "--replay"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(results(&again)["problems"], results(&first)["problems"]);
    // Without the cache, replay mode refuses to ask the model.
    let empty = root.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    std::fs::copy(first.join("run.toml"), empty.join("run.toml")).unwrap();
    let out = run(&["resume", empty.to_str().unwrap(), "--replay"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    let last = err.lines().last().unwrap_or("");
    assert!(last.starts_with("learnact: error: ") && last.contains("replay mode"), "{err}");
}

#[test]
fn bench_prints_a_table_with_the_spread_over_seeds() {
    let root = temp("bench");
    let out_file = root.join("table.json");
    let out = run(&[
        "bench",
        "--env",
        "blockworld,gripper",
        "--methods",
        "act,codeaspolicy",
        "--model",
        "scripted",
        "--seeds",
        "2",
        "--runs-dir",
        root.join("runs").to_str().unwrap(),
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("| method | blockworld | gripper | average |"), "{table}");
    assert!(table.contains("| act |") && table.contains("| codeaspolicy |") && table.contains(" ± "), "{table}");
    assert!(table.contains("agent model: scripted"), "{table}");
    let cells: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&out_file).unwrap()).unwrap();
    assert_eq!(cells.as_array().unwrap().len(), 4);
    assert!(cells.as_array().unwrap().iter().all(|c| c["success"].as_array().unwrap().len() == 2));
    let bad = run(&["bench", "--env", "blockworld", "--methods", "telepathy", "--model", "scripted"]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("unknown method 'telepathy'"));
}

/// A run goes on when its program file is replaced or deleted under it (a rebuild or an upgrade
/// during a long run): the sandbox workers it starts later come from the running image, not
/// from the path, which by then names another program or nothing.
#[test]
fn a_run_whose_program_file_is_deleted_still_starts_its_sandboxes() {
    let dir = temp("deleted-exe");
    let exe = dir.join("learnact-copy");
    // A hard link in the target directory (same file system as the binary): no copy to make.
    let linked = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("learnact-deleted-exe-{}", std::process::id()));
    let _ = std::fs::remove_file(&linked);
    let program = if std::fs::hard_link(env!("CARGO_BIN_EXE_learnact"), &linked).is_ok() {
        linked
    } else {
        std::fs::copy(env!("CARGO_BIN_EXE_learnact"), &exe).unwrap();
        exe
    };
    let run_dir = dir.join("run");
    let child = Command::new(&program)
        .args(["train", "--review", "auto", "--env", "blockworld", "--samples", "1", "--iterations", "1", "--headless", "--run-dir", run_dir.to_str().unwrap()])
        .env_remove("OPENAI_API_KEY")
        .env("XDG_CONFIG_HOME", "/nonexistent-learnact-test")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The process runs its image from here on; the file can go.
    std::fs::remove_file(&program).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let log = std::fs::read_to_string(run_dir.join("events.jsonl")).unwrap();
    assert!(log.contains("\"type\":\"run_finished\""));
    assert!(!log.contains("could not be started"), "a sandbox worker failed to start after the file was deleted");
    let learned_calls = read_log(&run_dir.join("events.jsonl"))
        .unwrap()
        .records
        .iter()
        .filter(|r| matches!(&r.event, Event::EpisodeStep { substeps, error: None, .. } if !substeps.is_empty()))
        .count();
    assert!(learned_calls > 0, "learned actions ran in sandboxes started after the file was gone");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// How many times each model call's start is logged, by call id.
fn call_starts(dir: &Path) -> HashMap<u64, usize> {
    let mut m = HashMap::new();
    for r in read_log(&dir.join("events.jsonl")).unwrap().records {
        if let Event::ModelCallStarted { call, .. } = r.event {
            *m.entry(call).or_insert(0) += 1;
        }
    }
    m
}

/// A run directory an older build left unfinished, which named the learner's calls by sample
/// (`create actions #0`, `learn #0`) where this build names them by proposal (`create actions
/// A`, `learn i1 B`), resumes without logging those calls again: a call is recognised by its
/// id (from its scope, sample and occurrence) and its messages, not by its name.
#[test]
fn a_run_whose_calls_an_older_build_named_resumes_without_logging_them_again() {
    let root = temp("old-purposes");
    let dir = root.join("run");
    let dir_s = dir.to_str().unwrap().to_string();
    // alfworld-cool, where the scripted agent fails and the learner is asked in both iterations.
    let args = [
        "train",
        "--review",
        "auto",
        "--env",
        "alfworld-cool",
        "--model",
        "scripted",
        "--headless",
        "--samples",
        "2",
        "--iterations",
        "2",
        "--run-dir",
        &dir_s,
    ];
    let out = bin().args(args).stdin(Stdio::null()).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let expected = call_starts(&dir);

    // As the older build left it: stopped before iteration 2's learner calls, its names the old ones.
    let log = dir.join("events.jsonl");
    let text = std::fs::read_to_string(&log).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let cut = lines.iter().position(|l| l.contains(r#""purpose":"learn i2 "#)).expect("iteration 2 asks the learner");
    let letter = |c: &str| c.as_bytes()[0] - b'A';
    let learn = regex::Regex::new(r#""purpose":"learn i\d+ ([A-Z])"#).unwrap();
    let create = regex::Regex::new(r#""purpose":"create actions ([A-Z])""#).unwrap();
    let old: Vec<String> = lines[..cut]
        .iter()
        .map(|l| {
            let l = learn.replace_all(l, |c: &regex::Captures| format!(r#""purpose":"learn #{}"#, letter(&c[1]) - 1));
            create.replace_all(&l, |c: &regex::Captures| format!(r#""purpose":"create actions #{}""#, letter(&c[1]))).into_owned()
        })
        .collect();
    assert!(old.iter().any(|l| l.contains(r#""purpose":"learn #0"#)) && old.iter().any(|l| l.contains(r#""purpose":"create actions #0""#)), "renamed");
    assert!(!old.iter().any(|l| l.contains(r#""purpose":"learn i1"#)), "every learn call renamed");
    std::fs::write(&log, old.join("\n") + "\n").unwrap();
    for f in ["results.json", "results.md", "learning-curve.svg"] {
        let _ = std::fs::remove_file(dir.join(f));
    }

    let out = run(&["resume", &dir_s, "--headless"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let twice: Vec<(u64, usize)> = call_starts(&dir).into_iter().filter(|(call, n)| expected.get(call) != Some(n)).collect();
    assert!(twice.is_empty(), "calls logged again (or lost) on resume: {twice:?}");
    assert!(results(&dir)["problems"].as_array().is_some(), "the resumed run finished");
}

//! What several test modules share: where the vendored data is, how our in-process HTTP servers
//! read a request, and prerequisites outside the crate (tmux, python3, the `fakellm` venv). A test whose prerequisite is missing fails under
//! `CI=true` with a sentence naming it; elsewhere it returns early and is listed by name as
//! SKIPPED at the end of the run, so a skip never looks like a pass.

// The skip report is registered with atexit.
#![allow(unsafe_code)]

use std::path::{Path, PathBuf};
use std::sync::Mutex;

static SKIPPED: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// One HTTP request read from `sock`: its head and its body (as long as Content-Length says).
/// `None` when the client went away first.
pub async fn read_http_request(sock: &mut tokio::net::TcpStream) -> Option<(String, String)> {
    use tokio::io::AsyncReadExt;
    let mut buf = Vec::new();
    let mut chunk = [0u8; 8192];
    loop {
        let n = sock.read(&mut chunk).await.ok()?;
        if n == 0 {
            return None;
        }
        buf.extend_from_slice(&chunk[..n]);
        if let Some(end) = buf.windows(4).position(|w| w == b"\r\n\r\n") {
            let head = String::from_utf8_lossy(&buf[..end]).to_string();
            let len =
                head.lines().find_map(|l| l.to_ascii_lowercase().strip_prefix("content-length:").map(|v| v.trim().parse::<usize>().unwrap_or(0))).unwrap_or(0);
            while buf.len() < end + 4 + len {
                let n = sock.read(&mut chunk).await.ok()?;
                if n == 0 {
                    break;
                }
                buf.extend_from_slice(&chunk[..n]);
            }
            return Some((head, String::from_utf8_lossy(&buf[end + 4..]).to_string()));
        }
    }
}

/// Answers a chat request on `sock` with `text` as a server's event stream: one delta, the stop,
/// and `[DONE]` (the socket is left open for the caller to shut).
pub async fn write_streamed_reply(sock: &mut tokio::net::TcpStream, text: &str) {
    use tokio::io::AsyncWriteExt;
    let _ = sock.write_all(b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nConnection: close\r\n\r\n").await;
    let delta = serde_json::json!({"choices": [{"index": 0, "delta": {"content": text}, "finish_reason": null}]});
    let stop = serde_json::json!({"choices": [{"index": 0, "delta": {}, "finish_reason": "stop"}]});
    for e in [delta.to_string(), stop.to_string(), "[DONE]".to_string()] {
        let _ = sock.write_all(format!("data: {e}\n\n").as_bytes()).await;
    }
}

/// The learnact binary with no API key and no user configuration, so that it runs offline.
pub fn learnact_command() -> std::process::Command {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_learnact"));
    c.env_remove("OPENAI_API_KEY").env("XDG_CONFIG_HOME", "/nonexistent-learnact-test");
    c
}

/// `learnact train` on gripper with one learning iteration, headless and with no terminal
/// (stdin is /dev/null, as under nohup), so that its reviews wait in the run directory.
pub fn headless_gripper(run: &Path, review: &str, samples: &str) -> std::process::Command {
    let mut c = learnact_command();
    c.args(["train", "--env", "gripper", "--headless", "--review", review, "--samples", samples, "--iterations", "1", "--run-dir"])
        .arg(run)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped());
    c
}

/// The records of a run's event log so far (none while it cannot be read).
pub fn log_records(run: &Path) -> Vec<learnact::run::events::EventRecord> {
    learnact::run::store::read_log(&run.join("events.jsonl")).map(|l| l.records).unwrap_or_default()
}

/// Runs the offline binary with `args` and no input.
pub fn run_learnact(args: &[&str]) -> std::process::Output {
    learnact_command().args(args).stdin(std::process::Stdio::null()).output().expect("binary runs")
}

/// `learnact train --review auto --model scripted --headless ARGS…`: a run of the offline
/// model that asks no one, the setup most command-line tests start from; `args` say the
/// environment, the method and the run directory.
pub fn train_scripted(args: &[&str]) -> std::process::Output {
    let mut all = vec!["train", "--review", "auto", "--model", "scripted", "--headless"];
    all.extend_from_slice(args);
    run_learnact(&all)
}

/// An engine context on `settings`, in this process: the offline model as agent (seed 3) and
/// learner (seed 4), learned code run in this build's sandbox worker, `reviewer` answering
/// reviews; the receiver gets every event the engine emits.
pub fn scripted_context(
    settings: learnact::learn::settings::RunSettings,
    reviewer: std::sync::Arc<dyn learnact::learn::review::Reviewer>,
) -> (learnact::learn::Context, tokio::sync::mpsc::UnboundedReceiver<learnact::run::events::EventRecord>) {
    use std::sync::Arc;
    let emitter = Arc::new(learnact::learn::emitter::Emitter::detached());
    let (tx, rx) = tokio::sync::mpsc::unbounded_channel();
    emitter.watch(tx);
    let runtime = learnact::python::runtime::RuntimeConfig { worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()), ..Default::default() };
    let scripted = |seed| Arc::new(learnact::llm::provider::Model::scripted(seed, Default::default()));
    let ctx = learnact::learn::Context::new(settings, scripted(3), scripted(4), emitter, reviewer, runtime).unwrap();
    (ctx, rx)
}

/// A fresh, empty temporary folder for one test (`area` and `name` keep parallel tests apart).
pub fn fresh_dir(area: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("learnact-{area}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("a temporary folder");
    d
}

/// `tests/data/<rel>`.
pub fn data(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(rel)
}

/// Whether the run is a CI run, where nothing may be skipped.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "0" && v != "false")
}

/// Returns true when `present`; otherwise fails the test under CI, or records `test` as
/// skipped for lack of `what` and returns false.
pub fn require(test: &str, what: &str, present: bool) -> bool {
    if present {
        return true;
    }
    assert!(!in_ci(), "{test} cannot run: {what} (under CI=true a missing prerequisite is a failure)");
    let mut skipped = SKIPPED.lock().unwrap_or_else(|p| p.into_inner());
    if skipped.is_empty() {
        // SAFETY: registering a plain extern "C" function with atexit has no preconditions.
        unsafe {
            libc::atexit(report_skips);
        }
    }
    skipped.push(format!("{test}: {what}"));
    eprintln!("SKIPPED {test}: {what}");
    false
}

/// Runs when the test binary exits, after libtest's summary, so the list is the last thing seen.
extern "C" fn report_skips() {
    let skipped = SKIPPED.lock().unwrap_or_else(|p| p.into_inner());
    if skipped.is_empty() {
        return;
    }
    eprintln!("\n{} test(s) were SKIPPED for missing prerequisites (they passed nothing):", skipped.len());
    for s in skipped.iter() {
        eprintln!("  SKIPPED {s}");
    }
    eprintln!("Run .ci/run to install them; under CI=true these are failures.");
}

/// Whether a program answers `--version` (or `-V`).
pub fn has_program(name: &str) -> bool {
    std::process::Command::new(name).arg("-V").stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null()).status().is_ok()
}

#[test]
fn a_missing_prerequisite_is_listed_by_name_or_fails_under_ci() {
    let me = std::env::current_exe().expect("the test binary");
    let run = |ci: Option<&str>| {
        let mut c = std::process::Command::new(&me);
        c.args(["terminal::interactive_play_in_a_terminal", "--exact", "--test-threads=1"]).env("PATH", "/nonexistent");
        match ci {
            Some(v) => c.env("CI", v),
            None => c.env_remove("CI"),
        };
        c.output().expect("the test binary runs")
    };
    let local = run(None);
    let err = String::from_utf8_lossy(&local.stderr);
    assert!(local.status.success(), "{err}");
    assert!(err.contains("SKIPPED terminal::interactive_play_in_a_terminal: tmux is not installed"), "{err}");
    let ci = run(Some("true"));
    let out = String::from_utf8_lossy(&ci.stdout);
    assert!(!ci.status.success(), "under CI the missing tmux fails the test:\n{out}");
    assert!(out.contains("terminal::interactive_play_in_a_terminal cannot run: tmux is not installed"), "{out}");
}

//! The command line among other programs: a reader that closes the pipe early ends a command
//! quietly (no panic, exit status 0, as git and rg), and `show` without a terminal prints the
//! run's summary instead of failing to open one.

use std::path::Path;
use std::process::{Output, Stdio};

use crate::support::{fresh_dir, learnact_command, run_learnact};

/// Runs learnact with a stdout whose reader is already gone, so that its first write fails.
fn with_closed_stdout(args: &[&str]) -> Output {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    learnact_command().args(args).stdin(Stdio::null()).stdout(writer).stderr(Stdio::piped()).output().unwrap()
}

fn assert_quiet(out: &Output, what: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{what} panicked: {stderr}");
    assert_eq!(out.status.code(), Some(0), "{what}: {stderr}");
}

fn train(dir: &Path) {
    let out = run_learnact(&[
        "train",
        "--review",
        "auto",
        "--env",
        "blockworld",
        "--headless",
        "--samples",
        "2",
        "--iterations",
        "1",
        "--run-dir",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn a_closed_stdout_ends_commands_quietly() {
    let root = fresh_dir("unix", "pipe");
    let run = root.join("run");
    train(&run);
    let run_s = run.to_str().unwrap();
    for args in [
        vec!["runs", "--root", root.to_str().unwrap()],
        vec!["runs", "--root", root.to_str().unwrap(), "--json"],
        vec!["export", run_s],
        vec!["export", run_s, "--transcripts", "md"],
        vec!["show", run_s],
        vec!["eval", run_s],
    ] {
        assert_quiet(&with_closed_stdout(&args), &args.join(" "));
    }
    for (name, json) in [("headless", false), ("json", true)] {
        let dir = root.join(name).to_str().unwrap().to_string();
        let mut args = vec!["train", "--review", "auto", "--env", "blockworld", "--headless", "--samples", "2", "--iterations", "1", "--run-dir", &dir];
        if json {
            args.push("--json");
        }
        assert_quiet(&with_closed_stdout(&args), &args.join(" "));
    }
}

#[test]
fn show_without_a_terminal_prints_the_summary() {
    let root = fresh_dir("unix", "show");
    let run = root.join("run");
    train(&run);
    let out = run_learnact(&["show", run.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.starts_with("# Run run\n"), "{stdout}");
    for needle in ["| environment | blockworld |", "| status | finished: ", "## Results", "**Success rate**", "## Learned library\n\n```python\n", "\ndef "] {
        assert!(stdout.contains(needle), "no {needle:?} in:\n{stdout}");
    }
}

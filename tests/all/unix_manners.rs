//! The command line among other programs: a reader that closes the pipe early ends a command
//! quietly (no panic, exit status 0, as git and rg), `play` included, whether its stdin is a
//! pipe or a terminal; a reader of stderr that went away loses the messages, not the command
//! (no panic, the status it would have had); and `show` without a terminal prints the run's
//! summary instead of failing to open one.

// The pseudo-terminal of interactive `play` is opened with libc.
#![allow(unsafe_code)]

use std::io::Write;
use std::os::fd::{FromRawFd, OwnedFd};
use std::path::Path;
use std::process::{Child, Output, Stdio};
use std::time::{Duration, Instant};

use crate::support::{fresh_dir, learnact_command, run_learnact};

/// Runs learnact with a stdout whose reader is already gone, so that its first write fails.
fn with_closed_stdout(args: &[&str]) -> Output {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    learnact_command().args(args).stdin(Stdio::null()).stdout(writer).stderr(Stdio::piped()).output().unwrap()
}

/// Feeds `input` to a started child's stdin (if it is a pipe) and waits for it, killing it and
/// failing when it does not end: a command whose output is gone must not wait for more input.
fn finish(mut child: Child, input: &[u8], what: &str) -> Output {
    if let Some(mut stdin) = child.stdin.take() {
        // The command may have ended already, and closed its end.
        let _ = stdin.write_all(input);
    }
    let stall = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if stall.elapsed() > Duration::from_secs(120) {
            child.kill().unwrap();
            let out = child.wait_with_output().unwrap();
            panic!("{what} did not end: {}", String::from_utf8_lossy(&out.stderr));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// A pseudo-terminal: the side a terminal emulator holds, and the side a program reads as its
/// terminal.
fn pty() -> (std::fs::File, OwnedFd) {
    // SAFETY: plain libc calls on a descriptor this function owns; ptsname_r writes at most
    // `name.len()` bytes.
    unsafe {
        let master = libc::posix_openpt(libc::O_RDWR | libc::O_NOCTTY);
        assert!(master >= 0, "posix_openpt: {}", std::io::Error::last_os_error());
        assert_eq!(libc::grantpt(master), 0, "grantpt: {}", std::io::Error::last_os_error());
        assert_eq!(libc::unlockpt(master), 0, "unlockpt: {}", std::io::Error::last_os_error());
        let mut name = [0 as libc::c_char; 128];
        assert_eq!(libc::ptsname_r(master, name.as_mut_ptr(), name.len()), 0, "ptsname_r");
        let path = std::ffi::CStr::from_ptr(name.as_ptr()).to_str().unwrap().to_string();
        let slave = std::fs::OpenOptions::new().read(true).write(true).open(&path).unwrap();
        (std::fs::File::from_raw_fd(master), OwnedFd::from(slave))
    }
}

/// `play` with a stdout whose reader is already gone, fed `input` on a pipe or typed on a
/// terminal (stdin the terminal's side, so that `play` is interactive).
fn play_with_closed_stdout(args: &[&str], input: &str, terminal: bool) -> Output {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let mut cmd = learnact_command();
    cmd.arg("play").args(args).stdout(writer).stderr(Stdio::piped());
    if terminal {
        let (mut master, slave) = pty();
        assert!(std::io::IsTerminal::is_terminal(&slave), "the pseudo-terminal is a terminal");
        let child = cmd.stdin(Stdio::from(slave)).spawn().unwrap();
        // Typed ahead: the terminal keeps it until the editor reads it (Enter is a carriage
        // return in the editor's raw mode).
        master.write_all(input.replace('\n', "\r").as_bytes()).unwrap();
        let out = finish(child, b"", "interactive play");
        drop(master);
        out
    } else {
        let child = cmd.stdin(Stdio::piped()).spawn().unwrap();
        finish(child, input.as_bytes(), "play")
    }
}

/// Runs learnact with a stderr whose reader is already gone, fed `input`.
fn with_closed_stderr(args: &[&str], input: &str) -> Output {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let child = learnact_command().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(writer).spawn().unwrap();
    finish(child, input.as_bytes(), &args.join(" "))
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
fn a_closed_stdout_ends_play_quietly_from_a_pipe_and_from_a_terminal() {
    let actions = "Unstack('b3', 'b2')\nPutdown('b3')\n:quit\n";
    let out = play_with_closed_stdout(&["--env", "blockworld", "--problem", "p01"], actions, false);
    assert_quiet(&out, "play with its actions on a pipe");
    let out = play_with_closed_stdout(&["--env", "blockworld", "--problem", "p01", "--json"], actions, false);
    assert_quiet(&out, "play --json");
    let out = play_with_closed_stdout(&["--env", "blockworld", "--problem", "p01"], actions, true);
    assert_quiet(&out, "play in a terminal");
}

/// A stderr nobody reads: the messages are lost, the command is not. No panic (a panic exits
/// with 101), and each command ends with the status it has with a stderr that is read.
#[test]
fn a_closed_stderr_loses_the_messages_not_the_command() {
    let root = fresh_dir("unix", "stderr");
    let run = root.join("run");
    train(&run);
    let run_s = run.to_str().unwrap();
    // An error: one sentence on stderr, then exit status 1.
    let out = with_closed_stderr(&["play", "--env", "chess"], "");
    assert_eq!(out.status.code(), Some(1), "an error still fails, without a panic");
    // Notices on stderr (here "wrote FILE") while the command goes on.
    let md = root.join("transcripts.md");
    let out = with_closed_stderr(&["export", run_s, "--transcripts", "md", "--out", md.to_str().unwrap()], "");
    assert_eq!(out.status.code(), Some(0), "export wrote its notice to a closed stderr");
    assert!(std::fs::read_to_string(&md).unwrap().contains("# "), "the transcript was written");
    // A whole headless run, which reports its progress on stderr.
    let dir = root.join("headless");
    let args = ["train", "--review", "auto", "--env", "blockworld", "--headless", "--samples", "2", "--iterations", "1", "--run-dir", dir.to_str().unwrap()];
    let out = with_closed_stderr(&args, "");
    assert_eq!(out.status.code(), Some(0), "train with a closed stderr: {}", String::from_utf8_lossy(&out.stdout));
    assert!(dir.join("results.json").exists(), "the run finished");
    // `play` on a pipe, whose refusals and answers go to stdout.
    let out = with_closed_stderr(&["play", "--env", "blockworld", "--problem", "p01"], "Fly('b1')\nUnstack('b3', 'b2')\n");
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 3, "the start and two steps");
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

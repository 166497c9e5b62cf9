//! The run outlives its terminal: `learnact train` in a terminal runs its engine in a process
//! of its own, so killing the terminal (tmux session) or quitting with "leave it running"
//! leaves the run going, and `learnact attach DIR` in a new terminal comes back to it, decides
//! its waiting review and sees it finish. Quitting with "stop" stops it, resumable.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use learnact::run::liveness::is_live;

fn tmux(args: &[&str]) -> String {
    let out = Command::new("tmux").args(args).output().expect("tmux runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn screen(session: &str) -> String {
    tmux(&["capture-pane", "-p", "-t", session])
}

fn wait_for(session: &str, needle: &str) -> String {
    let start = Instant::now();
    loop {
        let s = screen(session);
        if s.contains(needle) {
            return s;
        }
        assert!(start.elapsed() < Duration::from_secs(120), "timed out waiting for {needle:?}; screen:\n{s}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

const ENV: &str = "env -u OPENAI_API_KEY -u VISUAL XDG_CONFIG_HOME=/nonexistent TERM=xterm-256color";

fn prerequisites(test: &str) -> bool {
    crate::support::require(test, "tmux is not installed", crate::support::has_program("tmux"))
}

/// A session running `learnact ARGS` at 100×30, then printing its exit status.
fn start(session: &str, args: &str) {
    let bin = env!("CARGO_BIN_EXE_learnact");
    let cmd = format!("{ENV} {bin} {args}; echo EXITED-$?; sleep 60");
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", session, "-x", "100", "-y", "30", &cmd]).status().unwrap().success());
}

/// `learnact train` in a terminal with a review waiting on screen.
fn train_until_a_review_waits(session: &str, run: &Path) {
    start(session, &format!("train --env gripper --review best --samples 2 --iterations 1 --run-dir {}", run.display()));
    wait_for(session, "Review 1 of");
}

/// Accepts whatever is asked until the run finishes, then quits.
fn accept_until_finished(session: &str, run: &Path) {
    let start = Instant::now();
    loop {
        let s = screen(session);
        if s.contains("✔ finished") {
            break;
        }
        if s.contains("Review 1 of") {
            tmux(&["send-keys", "-t", session, "a", ""]);
            std::thread::sleep(Duration::from_millis(500));
        }
        assert!(start.elapsed() < Duration::from_secs(300), "the run did not finish; screen:\n{s}\nengine log:\n{}", engine_log(run));
        std::thread::sleep(Duration::from_millis(100));
    }
    tmux(&["send-keys", "-t", session, "q", ""]);
    let s = wait_for(session, "EXITED-");
    assert!(s.contains("EXITED-0"), "{s}");
    assert!(run.join("results.json").exists(), "the run finished its test stage");
}

fn engine_log(run: &Path) -> String {
    std::fs::read_to_string(run.join("engine.log")).unwrap_or_default()
}

fn fresh(name: &str) -> PathBuf {
    crate::support::fresh_dir("outlives", name).join("run")
}

#[test]
fn a_run_whose_terminal_is_killed_goes_on_and_attach_comes_back_to_it() {
    if !prerequisites("outlives_terminal::a_run_whose_terminal_is_killed_goes_on_and_attach_comes_back_to_it") {
        return;
    }
    let run = fresh("killed");
    let first = format!("learnact-outlives-killed-{}", std::process::id());
    train_until_a_review_waits(&first, &run);
    tmux(&["kill-session", "-t", &first]);
    std::thread::sleep(Duration::from_millis(500));
    assert!(is_live(&run), "the engine went down with its terminal:\n{}", engine_log(&run));
    let second = format!("learnact-outlives-attach-{}", std::process::id());
    start(&second, &format!("attach {}", run.display()));
    wait_for(&second, "Review 1 of");
    accept_until_finished(&second, &run);
    tmux(&["kill-session", "-t", &second]);
}

#[test]
fn quit_asks_and_leave_running_keeps_the_run_going() {
    if !prerequisites("outlives_terminal::quit_asks_and_leave_running_keeps_the_run_going") {
        return;
    }
    let run = fresh("leave");
    let first = format!("learnact-outlives-leave-{}", std::process::id());
    train_until_a_review_waits(&first, &run);
    tmux(&["send-keys", "-t", &first, "q", ""]);
    wait_for(&first, "The run is still going");
    tmux(&["send-keys", "-t", &first, "l", ""]);
    let s = wait_for(&first, "EXITED-");
    assert!(s.contains("EXITED-0") && s.contains("goes on in the background"), "{s}");
    assert!(is_live(&run), "leaving stopped the run:\n{}", engine_log(&run));
    tmux(&["kill-session", "-t", &first]);
    let second = format!("learnact-outlives-back-{}", std::process::id());
    start(&second, &format!("attach {}", run.display()));
    wait_for(&second, "Review 1 of");
    accept_until_finished(&second, &run);
    tmux(&["kill-session", "-t", &second]);
}

#[test]
fn quit_and_stop_stops_the_run_resumably() {
    if !prerequisites("outlives_terminal::quit_and_stop_stops_the_run_resumably") {
        return;
    }
    let run = fresh("stop");
    let session = format!("learnact-outlives-stop-{}", std::process::id());
    train_until_a_review_waits(&session, &run);
    tmux(&["send-keys", "-t", &session, "q", ""]);
    wait_for(&session, "The run is still going");
    tmux(&["send-keys", "-t", &session, "s", ""]);
    let s = wait_for(&session, "EXITED-");
    assert!(s.contains("EXITED-0") && s.contains("The run stopped"), "{s}");
    assert!(!is_live(&run), "the engine still runs");
    tmux(&["kill-session", "-t", &session]);
    let runs = crate::support::run_learnact(&["runs", "--root", run.parent().unwrap().to_str().unwrap()]);
    let listing = String::from_utf8_lossy(&runs.stdout);
    assert!(listing.contains("stopped while waiting for 1 review"), "{listing}");
}

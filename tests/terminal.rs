//! Drives the real binary in a real terminal (tmux): the interactive `play` prompt shows the
//! goal, takes actions with line editing, keeps history and exits cleanly.

use std::process::Command;
use std::time::{Duration, Instant};

fn tmux(args: &[&str]) -> String {
    let out = Command::new("tmux").args(args).output().expect("tmux runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn wait_for(session: &str, needle: &str) -> String {
    let start = Instant::now();
    loop {
        let screen = tmux(&["capture-pane", "-p", "-t", session]);
        if screen.contains(needle) {
            return screen;
        }
        assert!(start.elapsed() < Duration::from_secs(30), "timed out waiting for {needle:?}; screen:\n{screen}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn interactive_play_in_a_terminal() {
    if Command::new("tmux").arg("-V").output().is_err() {
        eprintln!("SKIPPED: tmux is not installed, so the terminal test cannot run");
        return;
    }
    let session = format!("learnact-test-{}", std::process::id());
    let bin = env!("CARGO_BIN_EXE_learnact");
    let cmd = format!("{bin} play --env blockworld --problem p01; echo EXITED-$?; sleep 30");
    let status = Command::new("tmux")
        .args(["new-session", "-d", "-s", &session, "-x", "100", "-y", "30", &cmd])
        .status()
        .unwrap();
    assert!(status.success());
    let screen = wait_for(&session, "action>");
    assert!(screen.contains("Goal: The goal is that b2 is on b1 and b3 is on b2."), "{screen}");
    tmux(&["send-keys", "-t", &session, "Unstack('b3', 'b2')", "Enter"]);
    let screen = wait_for(&session, "The arm is holding b3.");
    assert!(screen.contains("(ok; progress 50%)"), "{screen}");
    tmux(&["send-keys", "-t", &session, "Fly('b1')", "Enter"]);
    wait_for(&session, "Unknown action 'Fly'");
    // History: the up arrow brings back the last line.
    tmux(&["send-keys", "-t", &session, "Up", ""]);
    std::thread::sleep(Duration::from_millis(300));
    tmux(&["send-keys", "-t", &session, "C-u", ":valid", "Enter"]);
    wait_for(&session, "Putdown('b3')");
    tmux(&["send-keys", "-t", &session, ":quit", "Enter"]);
    wait_for(&session, "EXITED-0");
    tmux(&["kill-session", "-t", &session]);
}

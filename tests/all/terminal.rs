//! Drives the real binary in a real terminal (tmux): the interactive `play` prompt shows the
//! goal, takes actions with line editing, keeps history and exits cleanly; and the TUI's
//! offline default starts a run, asks for a review, finishes after it is accepted, and quits
//! with the terminal restored.

use std::process::Command;
use std::time::{Duration, Instant};

fn tmux(args: &[&str]) -> String {
    let out = Command::new("tmux").args(args).output().expect("tmux runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn wait_for(session: &str, needle: &str) -> String {
    wait_for_any(session, &[needle]).1
}

/// Waits until one of the needles is on screen; returns which one and the screen.
fn wait_for_any(session: &str, needles: &[&str]) -> (usize, String) {
    let start = Instant::now();
    loop {
        let screen = tmux(&["capture-pane", "-p", "-t", session]);
        if let Some(i) = needles.iter().position(|n| screen.contains(n)) {
            return (i, screen);
        }
        assert!(start.elapsed() < Duration::from_secs(120), "timed out waiting for {needles:?}; screen:\n{screen}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn interactive_play_in_a_terminal() {
    if !super::support::require("terminal::interactive_play_in_a_terminal", "tmux is not installed", super::support::has_program("tmux")) {
        return;
    }
    let session = format!("learnact-test-{}", std::process::id());
    let bin = env!("CARGO_BIN_EXE_learnact");
    let cmd = format!("{bin} play --env blockworld --problem p01; echo EXITED-$?; sleep 30");
    let status = Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "100", "-y", "30", &cmd]).status().unwrap();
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

#[test]
fn the_offline_default_runs_with_a_review_and_restores_the_terminal() {
    if !super::support::require(
        "terminal::the_offline_default_runs_with_a_review_and_restores_the_terminal",
        "tmux is not installed",
        super::support::has_program("tmux"),
    ) {
        return;
    }
    let session = format!("learnact-tui-{}", std::process::id());
    let dir = std::env::temp_dir().join(format!("learnact-tui-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let bin = env!("CARGO_BIN_EXE_learnact");
    // No API key and no configuration: the home screen must offer the offline model.
    let cmd = format!(
        "cd {} && env -u OPENAI_API_KEY XDG_CONFIG_HOME=/nonexistent TERM=xterm-256color {bin}; echo EXITED-$?; echo TTY:$(stty -a | tr ' ' '\\n' | grep -E -x -- '-?(icanon|echo)' | tr '\\n' ,); sleep 60",
        dir.display()
    );
    let status = Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "80", "-y", "24", &cmd]).status().unwrap();
    assert!(status.success());
    let home = wait_for(&session, "Start the run");
    assert!(home.contains("scripted"), "{home}");
    assert!(home.contains("offline"), "the screen says the model is offline: {home}");
    tmux(&["send-keys", "-t", &session, "Enter", ""]);
    // The default review mode (each) asks about every proposal before it enters the pool.
    let review = wait_for(&session, "a accept");
    assert!(review.contains("Review"), "{review}");
    tmux(&["send-keys", "-t", &session, "a", ""]);
    // Accept whatever else is asked until the run finishes. After a decision the overlay's
    // key line gives way to what was decided, so a waiting review is known by its title too.
    let mut titles = vec![review.lines().find(|l| l.contains("Review ")).unwrap_or_default().to_string()];
    loop {
        let (which, screen) = wait_for_any(&session, &["finished", "a accept", "Review "]);
        if which == 0 {
            break;
        }
        titles.extend(screen.lines().filter(|l| l.contains("Review ")).map(str::to_string));
        tmux(&["send-keys", "-t", &session, "a", ""]);
        std::thread::sleep(Duration::from_millis(300));
    }
    // The demo shows the whole loop: the person was shown an Update and a Plan proposal.
    for kind in ["· Update `", "· Plan `"] {
        assert!(titles.iter().any(|t| t.contains(kind)), "no review titled {kind:?} on screen; titles seen: {titles:#?}");
    }
    tmux(&["send-keys", "-t", &session, "q", ""]);
    let screen = wait_for(&session, "TTY:");
    // Restored: the shell's own output is visible, the alternate screen is gone, and the tty
    // is back in cooked mode with echo.
    assert!(screen.contains("EXITED-0"), "{screen}");
    assert!(!screen.contains("Episodes"), "{screen}");
    assert!(screen.contains("TTY:icanon,echo,"), "{screen}");
    let runs: Vec<_> = std::fs::read_dir(dir.join("runs")).unwrap().collect();
    assert_eq!(runs.len(), 1, "the run was written to ./runs");
    let run = runs[0].as_ref().unwrap().path();
    let log = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    assert!(log.contains("\"type\":\"review_decided\""), "the decision was recorded");
    assert!(log.contains("\"type\":\"run_finished\""));
    // ... creation, a failing sub-step, Update and Plan proposals asked about, and a test stage.
    let events: Vec<serde_json::Value> = log.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let asked: Vec<&str> = events.iter().filter(|e| e["type"] == "review_requested").filter_map(|e| e["request"]["kind"].as_str()).collect();
    for kind in ["creation", "update", "plan"] {
        assert!(asked.contains(&kind), "the default run asked about no {kind} proposal; asked: {asked:?}");
    }
    assert!(events.iter().any(|e| e["type"] == "error_case_selected" && e["substep"].is_u64()), "a failing sub-step was chosen");
    assert!(events.iter().any(|e| e["type"] == "phase_started" && e["phase"] == "test"), "the run reached its test stage");
    // ... and learning helped: a library adopted in a learning round scores above the first.
    let adopted: Vec<(u64, f64)> =
        events.iter().filter(|e| e["type"] == "library_adopted").filter_map(|e| Some((e["iteration"].as_u64()?, e["mu"].as_f64()?))).collect();
    let first = adopted.iter().find(|(i, _)| *i == 0).map(|(_, mu)| *mu).expect("creation adopted a library");
    assert!(adopted.iter().any(|(i, mu)| *i > 0 && *mu > first), "no learning round adopted a library above the first (μ {first}): {adopted:?}");
    tmux(&["kill-session", "-t", &session]);
}

/// The whole pane with its scrollback, so that lines which scrolled away still count.
fn history(session: &str) -> String {
    tmux(&["capture-pane", "-p", "-J", "-S", "-5000", "-t", session])
}

#[test]
fn the_console_reviewer_asks_and_reports_in_sentences() {
    if !super::support::require("terminal::the_console_reviewer_asks_and_reports_in_sentences", "tmux is not installed", super::support::has_program("tmux")) {
        return;
    }
    let session = format!("learnact-console-{}", std::process::id());
    let dir = std::env::temp_dir().join(format!("learnact-console-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bin = env!("CARGO_BIN_EXE_learnact");
    let cmd = format!(
        "env -u OPENAI_API_KEY XDG_CONFIG_HOME=/nonexistent {bin} train --env gripper --headless --review best --samples 2 --iterations 1 --run-dir {}; echo EXITED-$?; sleep 60",
        dir.join("run").display()
    );
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "120", "-y", "40", &cmd]).status().unwrap().success());
    // The part every prompt has: in `best` mode a winner's also offers `s` (an edit adopted
    // without scoring), one that failed its check does not.
    let prompt = "[a]ccept, [r]eject, [e]dit";
    let (mut answered, start) = (0, Instant::now());
    let screen = loop {
        let screen = history(&session);
        if screen.contains("EXITED-") {
            break screen;
        }
        if screen.matches(prompt).count() > answered {
            if answered == 0 {
                // The status line's spinner redraws every 120 ms; the question must outlast
                // several redraws, not only be caught between two.
                std::thread::sleep(Duration::from_millis(600));
                let later = history(&session);
                assert!(later.matches(prompt).count() > answered, "the question left the screen while it waited:\n{later}");
            }
            tmux(&["send-keys", "-t", &session, "a", "Enter"]);
            answered += 1;
        }
        assert!(start.elapsed() < Duration::from_secs(300), "the run did not finish; screen:\n{screen}");
        std::thread::sleep(Duration::from_millis(100));
    };
    tmux(&["kill-session", "-t", &session]);
    assert!(answered >= 1, "the reviewer was asked: {screen}");
    assert!(screen.contains("EXITED-0"), "{screen}");
    // Each review is named by its proposal, not by its 64-bit id.
    assert!(screen.contains("── review of iteration ") && screen.contains(": console accepted the proposal."), "{screen}");
    assert!(!screen.contains("review #"), "{screen}");
    for debug in [": Accept", "Edit {", "Creation proposal", "Update proposal", "Incumbent proposal"] {
        assert!(!screen.contains(debug), "a Rust Debug form ({debug}) reached the user:\n{screen}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn resume_opens_the_ui_in_a_terminal_and_stays_headless_when_asked() {
    if !super::support::require(
        "terminal::resume_opens_the_ui_in_a_terminal_and_stays_headless_when_asked",
        "tmux is not installed",
        super::support::has_program("tmux"),
    ) {
        return;
    }
    let dir = std::env::temp_dir().join(format!("learnact-resume-tui-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bin = env!("CARGO_BIN_EXE_learnact");
    let run = dir.join("run");
    // An unfinished run: train headless and stop it once its log has some events.
    let mut child = Command::new(bin)
        .args([
            "train",
            "--review",
            "auto",
            "--env",
            "blockworld",
            "--headless",
            "--samples",
            "1",
            "--iterations",
            "1",
            "--scripted-latency-ms",
            "200",
            "--run-dir",
        ])
        .arg(&run)
        .env("XDG_CONFIG_HOME", "/nonexistent")
        .env_remove("OPENAI_API_KEY")
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while std::fs::read_to_string(run.join("events.jsonl")).map(|t| t.lines().count()).unwrap_or(0) < 20 {
        assert!(child.try_wait().unwrap().is_none(), "the run ended before it could be interrupted");
        assert!(start.elapsed() < Duration::from_secs(120), "the run wrote no events");
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();

    let session = format!("learnact-resume-{}", std::process::id());
    let cmd = format!("env -u OPENAI_API_KEY XDG_CONFIG_HOME=/nonexistent TERM=xterm-256color {bin} resume {}; echo EXITED-$?; sleep 60", run.display());
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "80", "-y", "24", &cmd]).status().unwrap().success());
    // The live view: its screen tabs and, at the end, the finished run.
    let screen = wait_for(&session, "finished");
    assert!(screen.contains("Episodes"), "{screen}");
    tmux(&["send-keys", "-t", &session, "q", ""]);
    let screen = wait_for(&session, "EXITED-");
    assert!(screen.contains("EXITED-0"), "{screen}");
    tmux(&["kill-session", "-t", &session]);
    assert!(std::fs::read_to_string(run.join("events.jsonl")).unwrap().contains("\"type\":\"run_resumed\""));

    // `--headless` on a terminal prints the results instead of opening the UI.
    let session = format!("learnact-resume-headless-{}", std::process::id());
    let cmd = format!("env -u OPENAI_API_KEY XDG_CONFIG_HOME=/nonexistent {bin} resume {} --headless; echo EXITED-$?; sleep 60", run.display());
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "120", "-y", "40", &cmd]).status().unwrap().success());
    let screen = wait_for(&session, "EXITED-");
    tmux(&["kill-session", "-t", &session]);
    assert!(screen.contains("EXITED-0") && screen.contains("Run directory:"), "{screen}");
    assert!(!screen.contains("Episodes"), "{screen}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The demo of docs/remote-review: a run started headless under nohup (no terminal), a
/// reviewer attached from a second terminal who edits the first proposal and accepts the rest,
/// and a spectator in a third who sees the decisions arrive. The edited function is what the
/// run adopts and exports.
#[test]
fn a_headless_run_is_reviewed_from_another_terminal_while_a_spectator_watches() {
    if !super::support::require(
        "terminal::a_headless_run_is_reviewed_from_another_terminal_while_a_spectator_watches",
        "tmux is not installed",
        super::support::has_program("tmux"),
    ) {
        return;
    }
    let session = format!("learnact-remote-{}", std::process::id());
    let dir = std::env::temp_dir().join(format!("learnact-remote-tmux-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = dir.join("run");
    let bin = env!("CARGO_BIN_EXE_learnact");
    // The reviewer's "editor" adds a comment under the first function's signature.
    let editor = dir.join("edit.sh");
    std::fs::write(&editor, "#!/bin/sh\nsed -i '0,/^def .*:$/s//&\\n    # checked by ann/' \"$1\"\n").unwrap();
    std::fs::set_permissions(&editor, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let env = "env -u OPENAI_API_KEY -u VISUAL XDG_CONFIG_HOME=/nonexistent TERM=xterm-256color";
    let engine = format!(
        "{env} nohup {bin} train --env gripper --headless --review best --samples 2 --iterations 1 --run-dir {} < /dev/null > {} 2>&1; echo ENGINE-EXITED-$?; sleep 120",
        run.display(),
        dir.join("engine.log").display()
    );
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "120", "-y", "80", &engine]).status().unwrap().success());
    let (engine_pane, reviewer_pane, spectator_pane) = (format!("{session}:0.0"), format!("{session}:0.1"), format!("{session}:0.2"));
    // The run directory exists once the engine has started.
    let start = Instant::now();
    while !run.join("events.jsonl").exists() {
        assert!(start.elapsed() < Duration::from_secs(120), "the engine did not start");
        std::thread::sleep(Duration::from_millis(100));
    }
    let reviewer = format!("{env} EDITOR={} {bin} show --follow {} --review --as ann; sleep 120", editor.display(), run.display());
    let spectator = format!("{env} {bin} show --follow {}; sleep 120", run.display());
    assert!(Command::new("tmux").args(["split-window", "-v", "-t", &engine_pane, "-l", "70", &reviewer]).status().unwrap().success());
    assert!(Command::new("tmux").args(["split-window", "-v", "-t", &reviewer_pane, "-l", "35", &spectator]).status().unwrap().success());

    // The first proposal reaches both viewers; only the reviewer may decide.
    wait_for(&reviewer_pane, "Review 1 of");
    wait_for(&spectator_pane, "Review 1 of");
    tmux(&["send-keys", "-t", &spectator_pane, "a", ""]);
    wait_for(&spectator_pane, "read-only: attach with");
    tmux(&["send-keys", "-t", &reviewer_pane, "e", ""]);
    wait_for(&reviewer_pane, "Edited and checked");
    tmux(&["send-keys", "-t", &reviewer_pane, "a", ""]);
    wait_for(&spectator_pane, "decided by ann");
    // Accept whatever else is asked until the engine finishes.
    let start = Instant::now();
    loop {
        let engine_screen = tmux(&["capture-pane", "-p", "-t", &engine_pane]);
        if engine_screen.contains("ENGINE-EXITED-") {
            assert!(engine_screen.contains("ENGINE-EXITED-0"), "{engine_screen}\n{}", std::fs::read_to_string(dir.join("engine.log")).unwrap_or_default());
            break;
        }
        let screen = tmux(&["capture-pane", "-p", "-t", &reviewer_pane]);
        if screen.contains("Review 1 of") && !screen.contains("Edited and checked") {
            tmux(&["send-keys", "-t", &reviewer_pane, "a", ""]);
            std::thread::sleep(Duration::from_millis(500));
        }
        assert!(start.elapsed() < Duration::from_secs(300), "the run did not finish; reviewer:\n{screen}");
        std::thread::sleep(Duration::from_millis(100));
    }
    // The spectator catches up with the end of the log.
    wait_for(&spectator_pane, "✔ finished");
    tmux(&["kill-session", "-t", &session]);
    let export = Command::new(bin).args(["export"]).arg(&run).output().unwrap();
    let module = String::from_utf8_lossy(&export.stdout);
    assert!(module.contains("# checked by ann"), "the edited function was adopted:\n{module}");
    let log = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    assert!(log.contains("\"reviewer\":\"ann\""), "the decision is recorded under the reviewer's name");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `A` on the first review of a `--review each` run: one question, then every proposal of
/// the iteration is accepted, each as a decision of its own that the engine records and the
/// History lists, and the run finishes without asking again.
#[test]
fn accepting_all_proposals_of_an_iteration_asks_once_and_decides_each() {
    if !super::support::require(
        "terminal::accepting_all_proposals_of_an_iteration_asks_once_and_decides_each",
        "tmux is not installed",
        super::support::has_program("tmux"),
    ) {
        return;
    }
    let session = format!("learnact-accept-all-{}", std::process::id());
    let dir = super::support::fresh_dir("terminal", "accept-all");
    let run = dir.join("run");
    let bin = env!("CARGO_BIN_EXE_learnact");
    // Gripper's creation gives three proposals, all of iteration 0, asked one after another.
    let cmd = format!(
        "env -u OPENAI_API_KEY XDG_CONFIG_HOME=/nonexistent TERM=xterm-256color {bin} train --env gripper --model scripted --review each --samples 3 --iterations 1 --run-dir {}; echo EXITED-$?; sleep 60",
        run.display()
    );
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "140", "-y", "40", &cmd]).status().unwrap().success());
    let screen = wait_for(&session, "A all");
    assert!(screen.contains("iteration 0 · candidate A"), "{screen}");
    tmux(&["send-keys", "-t", &session, "A", ""]);
    let screen = wait_for(&session, "? y/n");
    assert!(screen.contains("accept all 3 remaining proposals of iteration 0? y/n"), "{screen}");
    tmux(&["send-keys", "-t", &session, "y", ""]);
    wait_for(&session, "finished");
    tmux(&["send-keys", "-t", &session, "6", ""]);
    let screen = wait_for(&session, "Run history");
    assert_eq!(screen.matches("accepting all of iteration 0").count(), 3, "one History line per proposal:\n{screen}");
    // The other new keys, in the real terminal: History's search, the failed episodes, an
    // opened candidate.
    tmux(&["send-keys", "-t", &session, "/", ""]);
    tmux(&["send-keys", "-t", &session, "-l", "accepting all"]);
    tmux(&["send-keys", "-t", &session, "Enter", ""]);
    wait_for(&session, "Run history · /accepting all: 3 of ");
    let log = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    let finished: Vec<&str> = log.lines().filter(|l| l.contains("\"type\":\"episode_finished\"")).collect();
    let (episodes, failed) = (finished.len(), finished.iter().filter(|l| l.contains("\"success\":false")).count());
    tmux(&["send-keys", "-t", &session, "1", ""]);
    tmux(&["send-keys", "-t", &session, "F", ""]);
    wait_for(&session, &format!("Episodes · failed {failed} of {episodes}"));
    tmux(&["send-keys", "-t", &session, "3", ""]);
    tmux(&["send-keys", "-t", &session, "Enter", ""]);
    wait_for(&session, "diff against the current library");
    tmux(&["send-keys", "-t", &session, "Escape", ""]);
    wait_for(&session, "Candidates (★ adopted");
    tmux(&["send-keys", "-t", &session, "q", ""]);
    let screen = wait_for(&session, "EXITED-");
    tmux(&["kill-session", "-t", &session]);
    assert!(screen.contains("EXITED-0"), "{screen}");
    let log = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    let decided: Vec<&str> = log.lines().filter(|l| l.contains("\"type\":\"review_decided\"")).collect();
    assert_eq!(decided.len(), 3, "the engine received one decision per proposal:\n{}", decided.join("\n"));
    assert!(decided.iter().all(|l| l.contains("\"decision\":\"accept\"")), "{decided:#?}");
    assert!(!log.contains("\"reviewer\":\"auto\""), "decided by the person, not the automatic reviewer");
    let _ = std::fs::remove_dir_all(&dir);
}

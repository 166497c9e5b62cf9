//! The order of requests on a server that serves one request at a time. The test server here
//! acts like llama.cpp's: one request at a time and one prompt cache, so each request re-reads
//! whatever its prompt does not share with the request before. Three test episodes run side by
//! side; in arrival order they take turns and every step re-reads another episode's history,
//! while the default cache-aware order sends each episode's steps back to back. A lane keeps
//! the turn only so long between its steps (3 s unless `[limits] turn_hold_secs` says
//! otherwise); here it is a day, so that a step slowed down by a busy machine cannot hand the
//! turn on and the order is the engine's, not the clock's.

use std::sync::{Arc, Mutex};

use tokio::io::AsyncWriteExt;
use tokio::net::TcpListener;

use learnact::run::events::{Event, EventRecord};

const REPLY: &str = "Pickup('b1')";

/// What the server saw: each request's prompt, and how many of its characters the cache held.
#[derive(Default)]
struct Seen {
    prompts: Vec<String>,
    reread_chars: usize,
    total_chars: usize,
}

fn prompt_text(body: &serde_json::Value) -> String {
    let messages = body["messages"].as_array().into_iter().flatten();
    messages.map(|m| format!("{}\n{}", m["role"].as_str().unwrap_or(""), m["content"].as_str().unwrap_or(""))).collect::<Vec<_>>().join("\n")
}

/// One slot, one cache: the characters a prompt shares with the one before are not re-read.
async fn serve_one_slot() -> (String, Arc<Mutex<Seen>>) {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let seen = Arc::new(Mutex::new(Seen::default()));
    let state = seen.clone();
    tokio::spawn(async move {
        // Requests are served one after another, on this one task.
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            let Some((head, body)) = super::support::read_http_request(&mut sock).await else { continue };
            if !head.contains("/chat/completions") {
                // The tokenizer probe and anything else: this server has none of it.
                let _ = sock.write_all(b"HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n").await;
                continue;
            }
            let request: serde_json::Value = serde_json::from_str(&body).unwrap_or_default();
            let prompt = prompt_text(&request);
            {
                let mut s = state.lock().unwrap();
                // The cache holds the last prompt and the reply written after it.
                let before = s.prompts.last().map(|p| format!("{p} {REPLY}")).unwrap_or_default();
                let shared = before.chars().zip(prompt.chars()).take_while(|(a, b)| a == b).count();
                s.reread_chars += prompt.chars().count() - shared;
                s.total_chars += prompt.chars().count();
                s.prompts.push(prompt);
            }
            let text = REPLY;
            super::support::write_streamed_reply(&mut sock, text).await;
            let _ = sock.shutdown().await;
        }
    });
    (url, seen)
}

/// Runs the test stage of `act` on three blockworld problems against a fresh one-slot server;
/// returns what the server saw and the run's events.
async fn act_run(order: &str) -> (Seen, Vec<Event>) {
    let (url, seen) = serve_one_slot().await;
    let dir = super::support::fresh_dir("request-order", order);
    let run = dir.join("run");
    let config = dir.join("config.toml");
    std::fs::write(&config, "[limits]\nturn_hold_secs = 86400\n").unwrap();
    let args: Vec<String> = [
        "train",
        "--config",
        config.to_str().unwrap(),
        "--method",
        "act",
        "--env",
        "blockworld",
        "--model",
        "one-slot",
        "--base-url",
        &url,
        "--max-concurrent",
        "1",
        "--request-order",
        order,
        "--test",
        "p01,p02,p03",
        "--max-steps",
        "8",
        "--headless",
        "--run-dir",
        run.to_str().unwrap(),
    ]
    .map(String::from)
    .to_vec();
    let out =
        tokio::task::spawn_blocking(move || super::support::learnact_command().args(args).stdin(std::process::Stdio::null()).output().unwrap()).await.unwrap();
    assert!(out.status.success(), "train failed: {}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    let events = std::fs::read_to_string(run.join("events.jsonl"))
        .unwrap()
        .lines()
        .filter_map(|l| serde_json::from_str::<EventRecord>(l).ok())
        .map(|r| r.event)
        .collect();
    let seen = std::mem::take(&mut *seen.lock().unwrap());
    (seen, events)
}

/// The episode of each request, told apart by its goal: the task's goal is the last "Goal:"
/// line (the in-context example's comes before it).
fn goals(prompts: &[String]) -> Vec<String> {
    prompts.iter().map(|p| p.lines().rfind(|l| l.starts_with("Goal:")).unwrap_or("").to_string()).collect()
}

/// How often consecutive requests came from different episodes.
fn episode_switches(prompts: &[String]) -> usize {
    goals(prompts).windows(2).filter(|w| w[0] != w[1]).count()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_one_slot_server_gets_each_episodes_steps_back_to_back_and_rereads_far_less() {
    let (arrival, _) = act_run("arrival").await;
    let (aware, events) = act_run("cache-aware").await;
    assert_eq!(arrival.prompts.len(), 24, "three episodes of eight steps");
    assert_eq!(aware.prompts.len(), 24, "the same calls in either order");
    eprintln!("re-read characters: arrival {} of {}, cache-aware {} of {}", arrival.reread_chars, arrival.total_chars, aware.reread_chars, aware.total_chars);
    // The goals are told apart, or the switches below count nothing.
    assert!(episode_switches(&arrival.prompts) >= 12, "side by side, the episodes take turns: {} switches", episode_switches(&arrival.prompts));
    // Cache-aware: each episode's eight steps back to back, so two switches and no more, with
    // three different goals.
    let aware_goals = goals(&aware.prompts);
    let mut runs: Vec<(&String, usize)> = Vec::new();
    for g in &aware_goals {
        match runs.last_mut() {
            Some((last, n)) if *last == g => *n += 1,
            _ => runs.push((g, 1)),
        }
    }
    assert_eq!(runs.iter().map(|r| r.1).collect::<Vec<_>>(), [8, 8, 8], "cache-aware: each episode's steps back to back: {runs:?}");
    assert!(runs[0].0 != runs[1].0 && runs[1].0 != runs[2].0 && runs[0].0 != runs[2].0, "three episodes: {runs:?}");
    assert!(
        aware.reread_chars * 2 <= arrival.reread_chars,
        "cache-aware re-read {} characters of {}, arrival order {} of {}",
        aware.reread_chars,
        aware.total_chars,
        arrival.reread_chars,
        arrival.total_chars
    );
    // The run counts what the server's cache could take, and says so in its results.
    let cached: u64 =
        events.iter().filter_map(|e| if let Event::ModelCallFinished { cached_prompt_tokens, .. } = e { Some(*cached_prompt_tokens) } else { None }).sum();
    assert!(cached > 0, "the calls record the prompt tokens a one-cache server reuses");
}

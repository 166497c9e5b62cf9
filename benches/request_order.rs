//! Request order on a real one-slot server, both orders side by side in one run: the Act test
//! stage on blockworld with `--request-order arrival` (side-by-side episodes take turns) and
//! with the default `cache-aware` (each episode's steps back to back). Prints, per agent step,
//! the prompt tokens the server re-read and the seconds a step took, and the ratios.
//!
//! It needs a server, so it runs only as a benchmark:
//!
//! ```sh
//! url=$(LOCAL_LLM_MODEL=qwen ../shared/tools/local-llm/serve.sh)
//! LEARNACT_BENCH_BASE_URL=$url LEARNACT_BENCH_MODEL=qwen \
//!   LEARNACT_BENCH_SERVER_LOG=~/.cache/learnact-local-llm/server-qwen.log \
//!   cargo bench --bench request_order
//! ```
//!
//! With `LEARNACT_BENCH_SERVER_LOG` (llama-cpp-python's log) the re-read tokens are the
//! server's own ("prompt eval time = … / N tokens"); without it they are the run's count of
//! what each prompt does not share with the one before. `LEARNACT_BENCH_PROBLEMS`
//! (default `p01,p02,p03`) and `LEARNACT_BENCH_STEPS` (default 8) size the run;
//! `LEARNACT_BENCH_BIN` runs another learnact binary than the one cargo built.

// A measurement may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use learnact::run::events::{Event, EventRecord, ModelRole};

struct Measured {
    order: &'static str,
    steps: usize,
    wall_s: f64,
    server_s: f64,
    prompt_tokens: u64,
    cached_tokens: u64,
    /// From the server's log, when it was given.
    server_reread: Option<u64>,
    success: f64,
}

fn log_len(path: &Option<PathBuf>) -> u64 {
    path.as_ref().and_then(|p| std::fs::metadata(p).ok()).map_or(0, |m| m.len())
}

/// The prompt tokens llama-cpp-python says it read since `from` in its log.
fn server_reread(path: &Path, from: u64) -> u64 {
    let mut f = std::fs::File::open(path).unwrap();
    f.seek(SeekFrom::Start(from)).unwrap();
    let mut text = String::new();
    f.read_to_string(&mut text).unwrap();
    // `llama_perf_context_print: prompt eval time = 9330.78 ms / 141 tokens (…)`: the tokens it
    // read, after whatever prefix its cache held.
    text.lines()
        .filter_map(|l| l.split("prompt eval time").nth(1)?.split('/').nth(1))
        .filter_map(|rest| rest.split_whitespace().next()?.parse::<u64>().ok())
        .sum()
}

fn run(order: &'static str, url: &str, model: &str, problems: &str, steps: &str, server_log: &Option<PathBuf>) -> Measured {
    let dir = std::env::temp_dir().join(format!("learnact-bench-request-order-{order}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let from = log_len(server_log);
    let started = Instant::now();
    let bin = std::env::var("LEARNACT_BENCH_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_learnact").to_string());
    let out = Command::new(bin)
        .args(["train", "--method", "act", "--env", "blockworld", "--model", model, "--base-url", url, "--max-concurrent", "1"])
        .args(["--request-order", order, "--test", problems, "--max-steps", steps, "--headless", "--run-dir"])
        .arg(&dir)
        .env("XDG_CONFIG_HOME", "/nonexistent-learnact-bench")
        .output()
        .unwrap();
    let wall_s = started.elapsed().as_secs_f64();
    assert!(out.status.success(), "the {order} run failed: {}", String::from_utf8_lossy(&out.stderr));
    let events: Vec<Event> = std::fs::read_to_string(dir.join("events.jsonl"))
        .unwrap()
        .lines()
        .filter_map(|l| serde_json::from_str::<EventRecord>(l).ok())
        .map(|r| r.event)
        .collect();
    let agent_calls: std::collections::HashSet<u64> =
        events.iter().filter_map(|e| if let Event::ModelCallStarted { call, role: ModelRole::Agent, .. } = e { Some(*call) } else { None }).collect();
    let (mut n, mut server_ms, mut prompt, mut cached) = (0usize, 0u64, 0u64, 0u64);
    let mut success = 0.0;
    for e in &events {
        match e {
            Event::ModelCallFinished { call, duration_ms, prompt_tokens, cached_prompt_tokens, .. } if agent_calls.contains(call) => {
                n += 1;
                server_ms += duration_ms;
                prompt += prompt_tokens;
                cached += cached_prompt_tokens;
            }
            Event::RunFinished { results } => success = results.success_rate,
            _ => {}
        }
    }
    let server_reread = server_log.as_ref().map(|p| server_reread(p, from));
    Measured { order, steps: n, wall_s, server_s: server_ms as f64 / 1000.0, prompt_tokens: prompt, cached_tokens: cached, server_reread, success }
}

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        println!("request_order: a benchmark against a live one-slot server; run it with `cargo bench --bench request_order` (see its doc comment)");
        return;
    }
    let Ok(url) = std::env::var("LEARNACT_BENCH_BASE_URL") else {
        eprintln!("request_order: set LEARNACT_BENCH_BASE_URL (and LEARNACT_BENCH_MODEL) to a one-slot server, e.g. the local Qwen model");
        std::process::exit(2);
    };
    let model = std::env::var("LEARNACT_BENCH_MODEL").unwrap_or_else(|_| "qwen".into());
    let problems = std::env::var("LEARNACT_BENCH_PROBLEMS").unwrap_or_else(|_| "p01,p02,p03".into());
    let steps = std::env::var("LEARNACT_BENCH_STEPS").unwrap_or_else(|_| "8".into());
    let server_log = std::env::var("LEARNACT_BENCH_SERVER_LOG").ok().map(PathBuf::from);
    let results: Vec<Measured> = ["arrival", "cache-aware"].into_iter().map(|o| run(o, &url, &model, &problems, &steps, &server_log)).collect();
    println!("\nAct on blockworld {problems}, {steps} steps each, {model} at {url}, one request at a time\n");
    println!("| order | agent steps | prompt tokens re-read per step | s per call, waiting included | s per step (wall) | cache share | success |");
    println!("|---|---|---|---|---|---|---|");
    let per_step = |m: &Measured| {
        let reread = m.server_reread.unwrap_or(m.prompt_tokens.saturating_sub(m.cached_tokens));
        let n = m.steps.max(1) as f64;
        (reread as f64 / n, m.server_s / n, m.wall_s / n)
    };
    for m in &results {
        let (reread, server, wall) = per_step(m);
        let share = 100.0 * m.cached_tokens as f64 / m.prompt_tokens.max(1) as f64;
        println!("| {} | {} | {reread:.0} | {server:.2} | {wall:.2} | {share:.0}% | {:.0}% |", m.order, m.steps, 100.0 * m.success);
    }
    let (a, c) = (per_step(&results[0]), per_step(&results[1]));
    println!(
        "\narrival / cache-aware: {:.1}x the prompt tokens re-read per step, {:.1}x the time per step (wall)",
        a.0 / c.0.max(f64::EPSILON),
        a.2 / c.2.max(f64::EPSILON)
    );
    println!(
        "re-read tokens: {}",
        if server_log.is_some() { "the server's own count (its log)" } else { "counted here: what each prompt does not share with the one before" }
    );
}

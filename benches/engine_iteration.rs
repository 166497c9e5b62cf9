//! One LearnAct learning iteration (creation, SolveProblem on every candidate × training
//! problem, ActionLearn, SolveProblem again) with the scripted model answering after a fixed
//! simulated latency, compared with the iteration's critical path: the longest chain of model
//! calls that must happen one after another, times the latency, plus the same iteration's
//! wall time with no latency. Target: wall time at most 1.2 × the critical path.

// Measurement and test code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use learnact::learn::emitter::Emitter;
use learnact::learn::review::AutoReviewer;
use learnact::learn::settings::{Method, Preset, RunSettings};
use learnact::learn::{learnact::learn, Context};
use learnact::llm::provider::Model;
use learnact::python::runtime::RuntimeConfig;
use learnact::run::events::{Event, EventRecord};

const WORKER: &str = env!("CARGO_BIN_EXE_learnact");
const LATENCY_MS: u64 = 50;

fn context(latency: Duration) -> (Context, tokio::sync::mpsc::UnboundedReceiver<EventRecord>) {
    let all: Vec<String> = (1..=20).map(|i| format!("p{i:02}")).collect();
    let mut s = RunSettings::new("bench".into(), "gripper", Method::Learnact, Preset::Improved, vec!["p06".into(), "p10".into(), "p16".into()], &all);
    s.iterations = 1;
    s.samples = 4;
    let emitter = Arc::new(Emitter::detached());
    let (tx, rx) = tokio::sync::mpsc::unbounded_channel();
    emitter.watch(tx);
    let runtime = RuntimeConfig { worker_exe: Some(WORKER.into()), ..RuntimeConfig::default() };
    let ctx = Context::new(s, Arc::new(Model::scripted(0, latency)), Arc::new(Model::scripted(1, latency)), emitter, Arc::new(AutoReviewer), runtime).unwrap();
    (ctx, rx)
}

/// The longest chain of dependent model calls in a finished iteration, from its events.
fn critical_calls(events: &[EventRecord]) -> u64 {
    let mut purpose_of: HashMap<u64, String> = HashMap::new();
    let mut per_episode: HashMap<u64, u64> = HashMap::new();
    let mut tries: HashMap<String, u64> = HashMap::new();
    let mut phase_solve_max: Vec<u64> = Vec::new();
    let mut episodes_in_phase: Vec<u64> = Vec::new();
    for r in events {
        match &r.event {
            Event::PhaseStarted { .. } if !episodes_in_phase.is_empty() => {
                phase_solve_max.push(episodes_in_phase.iter().map(|e| per_episode[e]).max().unwrap_or(0));
                episodes_in_phase.clear();
            }
            Event::EpisodeStarted { episode, .. } => {
                per_episode.insert(*episode, 0);
                episodes_in_phase.push(*episode);
            }
            Event::EpisodeStep { episode, .. } => *per_episode.get_mut(episode).unwrap() += 1,
            Event::ModelCallStarted { call, purpose, .. } => {
                purpose_of.insert(*call, purpose.clone());
                let chain = purpose.trim_end_matches(" fix").to_string();
                if chain.starts_with("create actions") || chain.starts_with("learn #") {
                    *tries.entry(chain).or_insert(0) += 1;
                }
            }
            _ => {}
        }
    }
    if !episodes_in_phase.is_empty() {
        phase_solve_max.push(episodes_in_phase.iter().map(|e| per_episode[e]).max().unwrap_or(0));
    }
    let longest = |prefix: &str| tries.iter().filter(|(k, _)| k.starts_with(prefix)).map(|(_, n)| *n).max().unwrap_or(0);
    // Each chain of code tries is followed by one wave of descriptions and one usage example.
    let create = longest("create actions") + 2;
    let learn = longest("learn #") + 2;
    create + learn + phase_solve_max.iter().sum::<u64>()
}

fn run_once(rt: &tokio::runtime::Runtime, latency: Duration) -> (Duration, Vec<EventRecord>) {
    let (ctx, mut rx) = context(latency);
    let start = Instant::now();
    rt.block_on(learn(&ctx)).expect("the iteration runs");
    let elapsed = start.elapsed();
    let mut events = Vec::new();
    while let Ok(e) = rx.try_recv() {
        events.push(e);
    }
    (elapsed, events)
}

fn iteration(c: &mut Criterion) {
    let rt = tokio::runtime::Builder::new_multi_thread().enable_all().build().unwrap();
    let latency = Duration::from_millis(LATENCY_MS);
    let (no_latency, events) = run_once(&rt, Duration::ZERO);
    let calls = critical_calls(&events);
    let critical = no_latency + latency * calls as u32;
    let (wall, _) = run_once(&rt, latency);
    let waiting = latency * calls as u32;
    eprintln!(
        "engine iteration: wall {:.2} s with {LATENCY_MS} ms per call; critical path {:.2} s = {calls} calls in a row ({:.2} s of waiting) + {:.2} s of work; ratio {:.2} to the critical path, {:.2} to the waiting alone (target ≤ 1.2)",
        wall.as_secs_f64(),
        critical.as_secs_f64(),
        waiting.as_secs_f64(),
        no_latency.as_secs_f64(),
        wall.as_secs_f64() / critical.as_secs_f64(),
        wall.as_secs_f64() / waiting.as_secs_f64()
    );
    let mut group = c.benchmark_group("engine");
    group.sample_size(10);
    group.bench_function("learning_iteration_50ms_calls", |b| {
        b.iter_custom(|iters| (0..iters).map(|_| run_once(&rt, latency).0).sum());
    });
    group.finish();
}

criterion_group!(benches, iteration);
criterion_main!(benches);

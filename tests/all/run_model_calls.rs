//! Model calls in whole runs of the real binary, against a counting server of ours: a new
//! iteration that sends the same prompt asks the model again (the cache answers a call at its
//! own place in the run only), a resumed run asks nothing it had asked, one call that the
//! server refuses costs its sample or its episode, not the run, and a server that fails leaves
//! its episodes not scored and the run stopped, to be resumed.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use learnact::run::events::{Event, EventRecord};
use tokio::io::AsyncWriteExt;
use tokio::net::TcpListener;

/// gripper functions of which `carry_two_balls` forgets to walk: its drops fail, so ActionLearn
/// gets the same error case again while nothing better is learned.
const CREATED: &str = "```python
def carry_two_balls(ball1, ball2, from_room, to_room):
    pick(ball1, from_room, 'left')
    pick(ball2, from_room, 'right')
    drop(ball1, to_room, 'left')
    drop(ball2, to_room, 'right')
```";

const UNREADABLE: &str = "I am not sure what went wrong.";

/// What the server does with one request.
enum Answer {
    Text(String),
    Status(u16),
    /// A stream of `[DONE]` alone: no choices at all.
    DoneOnly,
}

type Policy = dyn Fn(&serde_json::Value) -> Answer + Send + Sync;

/// The last user message of a request.
fn prompt(body: &serde_json::Value) -> &str {
    body["messages"].as_array().and_then(|m| m.iter().rev().find(|m| m["role"] == "user")).and_then(|m| m["content"].as_str()).unwrap_or("")
}

/// The learner's replies: created functions, a description, and nothing readable for ActionLearn.
fn learner(body: &serde_json::Value) -> Answer {
    let p = prompt(body);
    if p.contains("## Task: write high-level actions") {
        Answer::Text(CREATED.into())
    } else if p.contains("## Task: describe a high-level action") {
        Answer::Text("Moves two balls with both grippers.".into())
    } else {
        Answer::Text(UNREADABLE.into())
    }
}

/// Serves chat completions by `policy`; returns the base URL and every request body seen.
async fn serve(policy: Arc<Policy>) -> (String, Arc<Mutex<Vec<serde_json::Value>>>) {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let seen = Arc::new(Mutex::new(Vec::new()));
    let seen2 = seen.clone();
    tokio::spawn(async move {
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            let (seen, policy) = (seen2.clone(), policy.clone());
            tokio::spawn(async move {
                let Some((head, body)) = super::support::read_http_request(&mut sock).await else { return };
                if !head.contains("/chat/completions") {
                    let _ = sock.write_all(b"HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n").await;
                    return;
                }
                let request: serde_json::Value = serde_json::from_str(&body).unwrap_or_default();
                let answer = policy(&request);
                seen.lock().unwrap().push(request);
                match answer {
                    Answer::Status(code) => {
                        let body = r#"{"error":{"message":"this request is refused"}}"#;
                        let head =
                            format!("HTTP/1.1 {code} Refused\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n", body.len());
                        let _ = sock.write_all(head.as_bytes()).await;
                        let _ = sock.write_all(body.as_bytes()).await;
                    }
                    Answer::Text(text) => {
                        super::support::write_streamed_reply(&mut sock, &text).await;
                    }
                    Answer::DoneOnly => {
                        let _ = sock.write_all(b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nConnection: close\r\n\r\ndata: [DONE]\n\n").await;
                    }
                }
                let _ = sock.shutdown().await;
            });
        }
    });
    (url, seen)
}

fn events(dir: &Path) -> Vec<Event> {
    std::fs::read_to_string(dir.join("events.jsonl")).unwrap().lines().filter_map(|l| serde_json::from_str::<EventRecord>(l).ok()).map(|r| r.event).collect()
}

/// Runs the binary with `args` off the test's threads (the server runs on them).
async fn learnact(args: Vec<String>) -> std::process::Output {
    tokio::task::spawn_blocking(move || super::support::learnact_command().args(args).env("NO_COLOR", "1").output().unwrap()).await.unwrap()
}

fn config(root: &Path, section: &str, url: &str) -> String {
    let path = root.join(format!("{section}.toml"));
    std::fs::write(&path, format!("[{section}]\nbase_url = \"{url}\"\nseed = 1\n")).unwrap();
    path.display().to_string()
}

fn train_args(config: &str, dir: &Path, samples: u32, extra: &[&str]) -> Vec<String> {
    let samples = samples.to_string();
    let mut args: Vec<String> = [
        "train",
        "--review",
        "auto",
        "--env",
        "gripper",
        "--model",
        "scripted",
        "--learner-model",
        "counting",
        "--config",
        config,
        "--samples",
        &samples,
        "--iterations",
        "2",
        "--test",
        "p02",
        "--headless",
        "--run-dir",
    ]
    .map(String::from)
    .to_vec();
    args.push(dir.display().to_string());
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

fn succeeded(out: &std::process::Output) -> bool {
    if !out.status.success() {
        eprintln!("{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    }
    out.status.success()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_new_iteration_asks_again_and_a_resumed_run_asks_nothing_it_had_asked() {
    let root = super::support::fresh_dir("run-model-calls", "fresh");
    let (url, seen) = serve(Arc::new(learner)).await;
    let config = config(&root, "learner", &url);

    // Uninterrupted: two ActionLearn rounds with the same error case send the same prompt.
    let whole: PathBuf = root.join("whole");
    assert!(succeeded(&learnact(train_args(&config, &whole, 1, &[])).await), "the run finishes");
    let asked: Vec<serde_json::Value> = seen.lock().unwrap().clone();
    let learn_prompts: Vec<&serde_json::Value> =
        asked.iter().filter(|b| prompt(b).contains("## Task: improve the high-level actions")).map(|b| &b["messages"]).collect();
    assert!(!learn_prompts.is_empty(), "ActionLearn asked the learner");
    let repeated = learn_prompts.iter().filter(|m| **m == learn_prompts[0]).count();
    assert_eq!(repeated, 2, "iteration 2 asked the same ActionLearn prompt again instead of taking iteration 1's sample from the cache");
    let adopted = events(&whole).iter().filter(|e| matches!(e, Event::LibraryAdopted { .. })).count();
    assert!(adopted >= 1);

    // Stopped by its budget part way, then resumed: between them they ask exactly what the
    // whole run asked, so the resumed process asked nothing the first had asked.
    seen.lock().unwrap().clear();
    let part: PathBuf = root.join("part");
    let stopped = learnact(train_args(&config, &part, 1, &["--max-model-calls", "12"])).await;
    assert!(!stopped.status.success(), "the budget stops the run");
    assert!(events(&part).iter().any(|e| matches!(e, Event::BudgetReached { .. })));
    let before = seen.lock().unwrap().len();
    assert!(before > 0 && before < asked.len(), "the stop came part way: {before} of {} requests", asked.len());
    let resumed =
        learnact(["resume", &part.display().to_string(), "--config", &config, "--headless", "--max-model-calls", "100000"].map(String::from).to_vec()).await;
    assert!(succeeded(&resumed), "the resumed run finishes");
    let after = seen.lock().unwrap().len() - before;
    assert_eq!(before + after, asked.len(), "the resumed run asked {after} requests; with the {before} before the stop that should be the whole run's");
    assert!(events(&part).iter().any(|e| matches!(e, Event::RunFinished { .. })));
    let _ = std::fs::remove_dir_all(&root);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_learner_sample_the_server_refuses_is_discarded_and_the_run_finishes() {
    let root = super::support::fresh_dir("run-model-calls", "refused-sample");
    // Sample 1 of creation (seed 1 + 1) gets a 400, as for a prompt the server will not take.
    let policy = |body: &serde_json::Value| {
        if prompt(body).contains("## Task: write high-level actions") && body["seed"] == 2 {
            Answer::Status(400)
        } else {
            learner(body)
        }
    };
    let (url, _) = serve(Arc::new(policy)).await;
    let config = config(&root, "learner", &url);
    let dir = root.join("run");
    let out = learnact(train_args(&config, &dir, 2, &[])).await;
    assert!(succeeded(&out), "the run finishes");
    let events = events(&dir);
    let reason = events.iter().find_map(|e| match e {
        Event::ProposalDiscarded { iteration: 0, candidate: 1, reason, .. } => Some(reason.clone()),
        _ => None,
    });
    let reason = reason.expect("creation sample 1 was discarded");
    assert!(reason.contains("HTTP 400") && reason.contains("this request is refused"), "{reason}");
    assert!(events.iter().any(|e| matches!(e, Event::CandidateAdded { iteration: 0, candidate: 0, .. })), "sample 0 went on");
    assert!(events.iter().any(|e| matches!(e, Event::RunFinished { .. })));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_agent_call_the_server_refuses_fails_its_episode_and_the_run_finishes() {
    let root = super::support::fresh_dir("run-model-calls", "refused-step");
    // The agent's fourth request is refused; every other one moves.
    let count = Arc::new(Mutex::new(0));
    let policy = move |_: &serde_json::Value| {
        let mut n = count.lock().unwrap();
        *n += 1;
        if *n == 4 {
            Answer::Status(400)
        } else {
            Answer::Text(" move('rooma', 'roomb')".into())
        }
    };
    let (url, seen) = serve(Arc::new(policy)).await;
    let config = config(&root, "agent", &url);
    let dir = root.join("run");
    let out = learnact(act_args(&config, &dir)).await;
    assert!(succeeded(&out), "the run finishes");
    assert!(seen.lock().unwrap().len() > 4, "the other episode went on asking");
    let events = events(&dir);
    let failures: Vec<String> = events
        .iter()
        .filter_map(|e| match e {
            Event::EpisodeFinished { failure: Some(why), success: false, .. } => Some(why.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(failures.len(), 1, "{failures:?}");
    assert!(failures[0].contains("HTTP 400"), "{}", failures[0]);
    let results = events.iter().find_map(|e| match e {
        Event::RunFinished { results } => Some(results.clone()),
        _ => None,
    });
    assert_eq!(results.expect("the run finished").problems.len(), 2, "both problems have a result");
    let _ = std::fs::remove_dir_all(&root);
}

fn act_args(config: &str, dir: &Path) -> Vec<String> {
    [
        "train",
        "--review",
        "auto",
        "--method",
        "act",
        "--env",
        "gripper",
        "--model",
        "counting",
        "--config",
        config,
        "--test",
        "p01,p02",
        "--max-steps",
        "4",
        "--headless",
        "--run-dir",
    ]
    .map(String::from)
    .into_iter()
    .chain([dir.display().to_string()])
    .collect()
}

/// A server that answers every stream with `[DONE]` alone fails the agent's calls: that is the
/// server's failure, not the agent's. The episodes are not scored, no rate is reported, the run
/// stops resumably naming the failure; resumed against a good server it ends as a run that
/// never met the failure.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn episodes_the_server_failed_are_not_scored_and_a_resumed_run_equals_one_without_the_failure() {
    use std::sync::atomic::{AtomicBool, Ordering};
    let root = super::support::fresh_dir("run-model-calls", "server-failed");
    let broken = Arc::new(AtomicBool::new(true));
    let switch = broken.clone();
    let policy = move |_: &serde_json::Value| if switch.load(Ordering::SeqCst) { Answer::DoneOnly } else { Answer::Text(" move('rooma', 'roomb')".into()) };
    let (url, _) = serve(Arc::new(policy)).await;
    let config = config(&root, "agent", &url);

    let dir = root.join("failed");
    let out = learnact(act_args(&config, &dir)).await;
    let printed = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(!out.status.success(), "the run stops: {printed}");
    assert!(!printed.contains("Success rate"), "no rate is reported: {printed}");
    assert!(printed.contains("the model server failed") && printed.contains("the answer has no choices"), "{printed}");
    let log = events(&dir);
    let not_scored = log.iter().filter(|e| matches!(e, Event::EpisodeNotScored { .. })).count();
    assert_eq!(not_scored, 2, "both episodes are not scored");
    assert!(!log.iter().any(|e| matches!(e, Event::EpisodeFinished { .. } | Event::RunFinished { .. })), "nothing was scored or finished");
    assert!(log.iter().any(|e| matches!(e, Event::RunFailed { error } if error.contains("the model server failed"))));
    let results: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    assert_eq!(results["not_scored"].as_array().map(Vec::len), Some(2), "{results}");
    assert!(results["success_rate"].is_null(), "no rate is computed: {results}");
    let md = std::fs::read_to_string(dir.join("results.md")).unwrap();
    assert!(md.contains("not scored: the model server failed") && !md.contains("Success rate"), "{md}");

    broken.store(false, Ordering::SeqCst);
    let resumed = learnact(["resume", &dir.display().to_string(), "--config", &config, "--headless"].map(String::from).to_vec()).await;
    assert!(succeeded(&resumed), "the resumed run finishes");
    let whole = root.join("whole");
    assert!(succeeded(&learnact(act_args(&config, &whole)).await), "a run that never met the failure finishes");
    let finished = |dir: &Path| {
        events(dir).into_iter().find_map(|e| match e {
            Event::RunFinished { results } => Some(results),
            _ => None,
        })
    };
    let (resumed, whole) = (finished(&dir).expect("the resumed run finished"), finished(&whole).expect("finished"));
    assert_eq!(resumed.problems, whole.problems, "the resumed run ends as the uninterrupted one");
    assert_eq!((resumed.success_rate, resumed.not_scored.len()), (whole.success_rate, 0));
    let _ = std::fs::remove_dir_all(&root);
}

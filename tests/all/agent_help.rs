//! Help for small agents, through the binary against in-process servers of ours: the repeat
//! guard's warning and count, the action grammar on a server that honours it and on one that
//! ignores it (the probe decides, the run says so), the valid actions in the latest observation,
//! a bench row that switches help on, and a run started as the README's local-model commands,
//! without `--max-concurrent`, that finds a one-slot server (answering like llama-cpp-python)
//! and never sends it two requests at once.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use tokio::io::AsyncWriteExt;
use tokio::net::TcpListener;

use learnact::run::events::{Event, Results};

/// How a test server behaves.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Answers every agent turn with a call that is always refused.
    Stubborn,
    /// Lifts b1 and puts it down again, turn after turn: every step valid, none of them progress.
    BackAndForth,
    /// Holds replies to their grammar (llama.cpp's `grammar` field): the probe gets its fixed
    /// text, the agent the first valid action its prompt lists.
    Honours,
    /// Ignores grammars, as servers ignore unknown fields.
    Ignores,
    /// llama-cpp-python: one request at a time, its model list owned by `me`, a token counter;
    /// replies stream slowly so that requests sent side by side would overlap.
    OneSlotPython,
}

struct Server {
    url: String,
    /// Every chat request's body.
    bodies: Arc<Mutex<Vec<serde_json::Value>>>,
    /// The most requests (of any kind) the server held at once.
    most_at_once: Arc<AtomicUsize>,
}

fn user_text(body: &serde_json::Value) -> String {
    body["messages"].as_array().into_iter().flatten().filter(|m| m["role"] == "user").filter_map(|m| m["content"].as_str()).collect::<Vec<_>>().join("\n")
}

fn has_grammar(body: &serde_json::Value) -> bool {
    ["grammar", "structured_outputs", "guided_grammar"].iter().any(|f| body.get(*f).is_some())
}

/// The calls of a "Valid actions now: A(..), B(.., ..)" list.
fn calls(list: &str) -> Vec<String> {
    let parts: Vec<&str> = list.split("), ").collect();
    let n = parts.len();
    parts.iter().enumerate().map(|(i, p)| if i + 1 < n { format!("{p})") } else { p.to_string() }).collect()
}

fn reply(kind: Kind, body: &serde_json::Value) -> String {
    let prompt = user_text(body);
    let probe = body.get("grammar").and_then(|g| g.as_str()).is_some_and(|g| g.contains("learnact-grammar-probe"));
    match kind {
        Kind::Honours if probe => "learnact-grammar-probe".into(),
        Kind::Honours => {
            let offered = prompt.lines().rev().find_map(|l| l.strip_prefix("Valid actions now: ")).unwrap_or("Pickup('b1')");
            format!("Action: {}", calls(offered).first().cloned().unwrap_or_default())
        }
        Kind::Ignores if has_grammar(body) && prompt.contains("is the sky blue") => "Yes.".into(),
        Kind::BackAndForth => {
            let episode = prompt.rsplit("Now do the following task.").next().unwrap_or("");
            let last = episode.lines().rev().find(|l| l.starts_with("Action: "));
            if last == Some("Action: Pickup('b1')") { "Action: Putdown('b1')" } else { "Action: Pickup('b1')" }.into()
        }
        Kind::Stubborn | Kind::Ignores | Kind::OneSlotPython => "Action: Pickup('nowhere')".into(),
    }
}

async fn respond(sock: &mut tokio::net::TcpStream, status: &str, body: &str) {
    let head = format!("HTTP/1.1 {status}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n", body.len());
    let _ = sock.write_all(format!("{head}{body}").as_bytes()).await;
}

async fn serve(kind: Kind) -> Server {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let bodies = Arc::new(Mutex::new(Vec::new()));
    let most_at_once = Arc::new(AtomicUsize::new(0));
    let in_flight = Arc::new(AtomicUsize::new(0));
    let (bodies2, most2) = (bodies.clone(), most_at_once.clone());
    tokio::spawn(async move {
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            let (bodies, most, in_flight) = (bodies2.clone(), most2.clone(), in_flight.clone());
            tokio::spawn(async move {
                let Some((head, body)) = super::support::read_http_request(&mut sock).await else { return };
                let now = in_flight.fetch_add(1, Ordering::SeqCst) + 1;
                most.fetch_max(now, Ordering::SeqCst);
                let python = kind == Kind::OneSlotPython;
                // Counted out before the last bytes go: the client ends its request only after
                // them, so a request it sends next can never look like an overlap.
                let out = || {
                    in_flight.fetch_sub(1, Ordering::SeqCst);
                };
                if head.starts_with("GET /v1/models ") && python {
                    out();
                    respond(&mut sock, "200 OK", r#"{"object":"list","data":[{"id":"qwen","object":"model","owned_by":"me","permissions":[]}]}"#).await;
                } else if head.starts_with("POST /extras/tokenize/count ") && python {
                    out();
                    respond(&mut sock, "200 OK", r#"{"count": 5}"#).await;
                } else if head.contains("/chat/completions") {
                    let request: serde_json::Value = serde_json::from_str(&body).unwrap_or_default();
                    let text = reply(kind, &request);
                    bodies.lock().unwrap().push(request);
                    if python {
                        // Slowly, in two parts: a request that arrived meanwhile would overlap.
                        let _ = sock.write_all(b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nConnection: close\r\n\r\n").await;
                        let (a, b) = text.split_at(text.len() / 2);
                        for part in [a, b] {
                            tokio::time::sleep(Duration::from_millis(60)).await;
                            let delta = serde_json::json!({"choices": [{"index": 0, "delta": {"content": part}, "finish_reason": null}]});
                            let _ = sock.write_all(format!("data: {delta}\n\n").as_bytes()).await;
                        }
                        out();
                        let stop = serde_json::json!({"choices": [{"index": 0, "delta": {}, "finish_reason": "stop"}]});
                        let _ = sock.write_all(format!("data: {stop}\n\ndata: [DONE]\n\n").as_bytes()).await;
                    } else {
                        out();
                        super::support::write_streamed_reply(&mut sock, &text).await;
                    }
                } else {
                    out();
                    respond(&mut sock, "404 Not Found", "").await;
                }
                let _ = sock.shutdown().await;
            });
        }
    });
    Server { url, bodies, most_at_once }
}

/// Runs `learnact ARGS` with the run directory `run`; panics with its output when it fails.
async fn learnact(args: Vec<String>) -> std::process::Output {
    let out =
        tokio::task::spawn_blocking(move || super::support::learnact_command().args(args).stdin(std::process::Stdio::null()).output().unwrap()).await.unwrap();
    assert!(out.status.success(), "learnact failed: {}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    out
}

fn act_on(url: &str, run: &std::path::Path, steps: &str, extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> =
        ["train", "--method", "act", "--env", "blockworld", "--model", "small", "--base-url", url, "--test", "p01", "--max-steps", steps, "--headless"]
            .map(String::from)
            .to_vec();
    args.extend(extra.iter().map(|s| s.to_string()));
    args.extend(["--run-dir".to_string(), run.display().to_string()]);
    args
}

fn events(run: &std::path::Path) -> Vec<Event> {
    super::support::log_records(run).into_iter().map(|r| r.event).collect()
}

fn results(run: &std::path::Path) -> Results {
    serde_json::from_str(&std::fs::read_to_string(run.join("results.json")).unwrap()).unwrap()
}

fn observations(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::EpisodeStep { observation, .. } => Some(observation.clone()),
            _ => None,
        })
        .collect()
}

fn notices(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::Notice { message } => Some(message.clone()),
            _ => None,
        })
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_second_refusal_of_a_line_says_why_and_later_ones_are_counted() {
    let server = serve(Kind::Stubborn).await;
    let run = super::support::fresh_dir("agent-help", "guard").join("run");
    learnact(act_on(&server.url, &run, "5", &["--repeat-guard", "on", "--max-concurrent", "1"])).await;
    let obs = observations(&events(&run));
    assert_eq!(obs.len(), 5, "{obs:?}");
    assert!(!obs[0].starts_with("You already tried"), "a first refusal is the environment's own: {}", obs[0]);
    for o in &obs[1..] {
        assert_eq!(o, &format!("You already tried Pickup('nowhere') and it was refused: {} Try a different action.", obs[0]));
    }
    let bodies = server.bodies.lock().unwrap().clone();
    assert!(user_text(&bodies[2]).contains("You already tried Pickup('nowhere')"), "the agent reads the warning");
    let r = results(&run);
    assert_eq!(r.problems[0].repeats, 3, "the third, fourth and fifth refusals");
    assert_eq!(r.help.as_ref().map(|h| (h.repeat_guard, h.repeats)), Some((true, 3)));
    let md = std::fs::read_to_string(run.join("results.md")).unwrap();
    assert!(md.contains("**Agent help:** repeat guard on (3 refusals past its warning) · action grammar off") && md.contains("| 3 |"), "{md}");
    assert!(std::fs::read_to_string(run.join("run.toml")).unwrap().contains("repeat_guard = true"));

    // Without the guard, every refusal is the environment's own and nothing is counted.
    let server = serve(Kind::Stubborn).await;
    let plain = super::support::fresh_dir("agent-help", "no-guard").join("run");
    learnact(act_on(&server.url, &plain, "3", &["--max-concurrent", "1"])).await;
    assert!(observations(&events(&plain)).iter().all(|o| !o.starts_with("You already tried")));
    assert!(results(&plain).help.is_none() && !std::fs::read_to_string(plain.join("results.md")).unwrap().contains("Agent help"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_step_back_to_an_earlier_state_is_noted_with_the_guard_on_and_not_without() {
    let server = serve(Kind::BackAndForth).await;
    let run = super::support::fresh_dir("agent-help", "state-note").join("run");
    learnact(act_on(&server.url, &run, "4", &["--repeat-guard", "on", "--max-concurrent", "1"])).await;
    let obs = observations(&events(&run));
    assert_eq!(obs.len(), 4, "{obs:?}");
    assert!(!obs[0].contains("This is the state"), "a new state gets no note: {}", obs[0]);
    assert!(obs[1].ends_with("This is the state you started in: your last 2 actions undid each other and brought the goal no nearer. Choose an action that makes a fact of the goal true."), "{}", obs[1]);
    assert!(obs[2].contains("This is the state you were in after step 1: your last 2 actions undid each other"), "{}", obs[2]);
    let bodies = server.bodies.lock().unwrap().clone();
    assert!(user_text(&bodies[2]).contains("This is the state you started in"), "the agent reads the note");

    let server = serve(Kind::BackAndForth).await;
    let plain = super::support::fresh_dir("agent-help", "no-state-note").join("run");
    learnact(act_on(&server.url, &plain, "4", &["--max-concurrent", "1"])).await;
    let obs = observations(&events(&plain));
    assert_eq!(obs.len(), 4, "{obs:?}");
    assert!(obs.iter().all(|o| !o.contains("This is the state")), "{obs:?}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_the_goal_left_shown_each_observation_ends_with_the_goal_not_yet_reached() {
    // p01: the goal is that b2 is on b1 and b3 is on b2; b3 already stands on b2, and lifting
    // b1 or refusing a line changes neither.
    let server = serve(Kind::BackAndForth).await;
    let run = super::support::fresh_dir("agent-help", "goal-left").join("run");
    learnact(act_on(&server.url, &run, "3", &["--goal-left", "on", "--max-concurrent", "1"])).await;
    let obs = observations(&events(&run));
    assert_eq!(obs.len(), 3, "{obs:?}");
    for o in &obs {
        assert!(o.ends_with(". Still to reach: b2 is on b1."), "{o}");
    }
    let bodies = server.bodies.lock().unwrap().clone();
    assert!(user_text(&bodies[1]).contains("Still to reach: b2 is on b1."), "the agent reads it");
    assert!(std::fs::read_to_string(run.join("run.toml")).unwrap().contains("goal_left = true"));
    assert!(std::fs::read_to_string(run.join("results.md")).unwrap().contains("goal left shown on"));

    let server = serve(Kind::Stubborn).await;
    let refused = super::support::fresh_dir("agent-help", "goal-left-refused").join("run");
    learnact(act_on(&server.url, &refused, "2", &["--goal-left", "on", "--max-concurrent", "1"])).await;
    let obs = observations(&events(&refused));
    assert!(obs.iter().all(|o| o.starts_with("There is no object named 'nowhere'") && o.ends_with("Still to reach: b2 is on b1.")), "{obs:?}");

    let server = serve(Kind::BackAndForth).await;
    let plain = super::support::fresh_dir("agent-help", "no-goal-left").join("run");
    learnact(act_on(&server.url, &plain, "2", &["--max-concurrent", "1"])).await;
    assert!(observations(&events(&plain)).iter().all(|o| !o.contains("Still to reach")));
}

/// A library of one function, as `export` writes it.
fn one_function_library(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("library.json");
    let source = "def lift(block):\n    Pickup(block)\n";
    let library = serde_json::json!({"actions": [{"name": "lift", "source": source, "description": "Lift a clear block off the table.", "notes": []}], "usage": "", "policy": []});
    std::fs::write(&path, library.to_string()).unwrap();
    path
}

fn eval_on(url: &str, library: &std::path::Path, run: &std::path::Path, extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> =
        ["eval", &library.display().to_string(), "--env", "blockworld", "--problems", "p01", "--model", "small", "--base-url", url].map(String::from).to_vec();
    args.extend(["--max-steps", "2", "--max-concurrent", "1", "--run-dir"].map(String::from));
    args.push(run.display().to_string());
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_learned_calls_only_a_basic_line_is_not_run_and_the_grammar_offers_only_learned_calls() {
    // The server answers Pickup('b1'), a valid basic action on p01, unless a grammar holds it.
    let server = serve(Kind::Honours).await;
    let dir = super::support::fresh_dir("agent-help", "learned-only");
    let library = one_function_library(&dir);
    let run = dir.join("run");
    learnact(eval_on(&server.url, &library, &run, &["--learned-only", "on", "--action-grammar", "on"])).await;
    let obs = observations(&events(&run));
    assert_eq!(obs.len(), 2, "{obs:?}");
    for o in &obs {
        assert_eq!(
            o,
            "Pickup('b1') was not run: with this library each action is a call of a high-level action (lift(block)), which takes the basic actions for you."
        );
    }
    let bodies = server.bodies.lock().unwrap().clone();
    let grammars: Vec<String> =
        bodies.iter().filter_map(|b| b["grammar"].as_str()).filter(|g| !g.contains("learnact-grammar-probe")).map(String::from).collect();
    assert!(!grammars.is_empty(), "the agent's lines were held to a grammar");
    for g in &grammars {
        assert!(g.contains("learned0 ::= \"lift(\" object \")\"") && !g.contains("basic0"), "only the learned call: {g}");
    }
    let r = results(&run);
    assert_eq!(r.help.as_ref().map(|h| h.learned_only), Some(true));
    assert!(std::fs::read_to_string(run.join("results.md")).unwrap().contains("learned calls only on"));

    // Without it the same line runs.
    let server = serve(Kind::Honours).await;
    let plain = dir.join("plain");
    learnact(eval_on(&server.url, &library, &plain, &[])).await;
    let obs = observations(&events(&plain));
    assert!(obs[0].ends_with("The arm is holding b1."), "{obs:?}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_server_that_honours_grammars_holds_the_line_to_the_valid_actions_offered() {
    let server = serve(Kind::Honours).await;
    let run = super::support::fresh_dir("agent-help", "honours").join("run");
    learnact(act_on(&server.url, &run, "3", &["--action-grammar", "on", "--valid-actions", "on", "--max-concurrent", "1"])).await;
    let bodies = server.bodies.lock().unwrap().clone();
    let probe = &bodies[0];
    assert_eq!(probe["grammar"].as_str(), Some("root ::= \"learnact-grammar-probe\"\n"), "the probe allows one fixed reply: {probe}");
    let agent: Vec<&serde_json::Value> = bodies.iter().filter(|b| user_text(b).contains("Now do the following task.")).collect();
    assert_eq!(agent.len(), 3);
    for body in &agent {
        let prompt = user_text(body);
        assert_eq!(prompt.matches("Valid actions now: ").count(), 1, "offered after the latest observation only: {prompt}");
        let tail: Vec<&str> = prompt.lines().rev().take(2).collect();
        assert!(tail[0] == "Action:" && tail[1].starts_with("Valid actions now: "), "{tail:?}");
        let grammar = body["grammar"].as_str().unwrap();
        assert!(grammar.starts_with("root ::= \"Action: \" call\ncall ::= "), "{grammar}");
        let offered = tail[1].strip_prefix("Valid actions now: ").unwrap();
        for call in calls(offered) {
            assert!(grammar.contains(&format!("\"{call}\"")), "{call} is in the grammar: {grammar}");
        }
    }
    let obs = observations(&events(&run));
    assert!(obs.iter().all(|o| !o.contains("not possible")), "every line held to the valid actions was taken: {obs:?}");
    assert!(notices(&events(&run)).iter().any(|n| n.contains("honours grammars (the `grammar` field)")));
    let md = std::fs::read_to_string(run.join("results.md")).unwrap();
    assert!(md.contains("action grammar on, honoured by the server (the `grammar` field) · valid actions offered on"), "{md}");
    assert_eq!(results(&run).problems[0].valid_steps, 3);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_server_that_ignores_grammars_gets_plain_requests_and_the_run_says_so() {
    let server = serve(Kind::Ignores).await;
    let run = super::support::fresh_dir("agent-help", "ignores").join("run");
    learnact(act_on(&server.url, &run, "2", &["--action-grammar", "on", "--max-concurrent", "1"])).await;
    let bodies = server.bodies.lock().unwrap().clone();
    let probes: Vec<&serde_json::Value> = bodies.iter().filter(|b| has_grammar(b)).collect();
    assert_eq!(probes.len(), 3, "one probe per field a server may read");
    assert!(probes[1]["structured_outputs"]["grammar"].is_string() && probes[2]["guided_grammar"].is_string());
    let agent: Vec<&serde_json::Value> = bodies.iter().filter(|b| user_text(b).contains("Now do the following task.")).collect();
    assert!(agent.len() == 2 && agent.iter().all(|b| !has_grammar(b)), "plain requests from then on");
    assert!(notices(&events(&run)).iter().any(|n| n.contains("ignored by the server: plain requests")), "{:?}", notices(&events(&run)));
    let md = std::fs::read_to_string(run.join("results.md")).unwrap();
    assert!(md.contains("action grammar on, ignored by the server: plain requests"), "{md}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_offline_model_keeps_working_with_every_switch_on_and_a_bench_row_switches_help() {
    let dir = super::support::fresh_dir("agent-help", "scripted");
    let run = dir.join("run");
    let args: Vec<String> = [
        "train",
        "--method",
        "act",
        "--env",
        "blockworld",
        "--model",
        "scripted",
        "--test",
        "p01,p02",
        "--headless",
        "--repeat-guard",
        "on",
        "--action-grammar",
        "on",
        "--valid-actions",
        "on",
        "--run-dir",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([run.display().to_string()])
    .collect();
    learnact(args).await;
    let r = results(&run);
    assert!(r.success_rate > 0.0, "the scripted model still solves problems: {r:?}");
    let help = r.help.unwrap();
    assert_eq!(help.grammar.as_deref(), Some("not sent (the scripted model ignores grammars): plain requests"));
    let runs = dir.join("bench");
    let out = learnact(
        ["bench", "--env", "blockworld", "--methods", "act,act+repeat-guard+valid-actions", "--model", "scripted", "--runs-dir"]
            .iter()
            .map(|s| s.to_string())
            .chain([runs.display().to_string()])
            .collect(),
    )
    .await;
    let table = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(table.contains("| act |") && table.contains("| act+repeat-guard+valid-actions |"), "{table}");
    let settings = |slug: &str| std::fs::read_to_string(runs.join(format!("blockworld-{slug}-s0")).join("run.toml")).unwrap();
    let helped = settings("act-repeat-guard-valid-actions");
    assert!(helped.contains("repeat_guard = true") && helped.contains("valid_actions = true") && helped.contains("action_grammar = false"), "{helped}");
    assert!(settings("act").contains("repeat_guard = false"));
}

/// The README's local-model command (`train --env blockworld --model qwen --base-url URL
/// --samples 2 … --headless --review auto`), without `--max-concurrent`, against a server that
/// answers like llama-cpp-python: the run asks what the server is, learns it serves one request
/// at a time, and never sends two at once (creation's two samples, the test episodes and the
/// token counts included).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_run_without_max_concurrent_sends_a_one_slot_server_one_request_at_a_time() {
    let server = serve(Kind::OneSlotPython).await;
    let run = super::support::fresh_dir("agent-help", "one-slot").join("run");
    let args: Vec<String> = [
        "train",
        "--env",
        "blockworld",
        "--model",
        "qwen",
        "--base-url",
        &server.url,
        "--samples",
        "2",
        "--iterations",
        "1",
        "--train",
        "p04",
        "--test",
        "p01,p02",
        "--max-steps",
        "3",
        "--headless",
        "--review",
        "auto",
        "--run-dir",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([run.display().to_string()])
    .collect();
    learnact(args).await;
    let events = events(&run);
    assert!(
        notices(&events).iter().any(|n| n.contains("is llama-cpp-python, which serves one request at a time")),
        "the run says what it found: {:?}",
        notices(&events)
    );
    let chats = server.bodies.lock().unwrap().len();
    assert!(chats >= 8, "creation, training and test calls were made: {chats}");
    assert_eq!(server.most_at_once.load(Ordering::SeqCst), 1, "the server never held two requests at once");
    assert!(!events.iter().any(|e| matches!(e, Event::ModelCallRetried { .. })), "no stream was cut, so nothing was asked again");
}

//! The OpenAI-compatible client against an in-process server of ours that misbehaves on
//! purpose: rate limits with Retry-After, server errors, stalled and truncated streams, garbled
//! JSON, empty choices, content filtering, a refused key, a dead port. Each case ends in the
//! right answer after retries or in one clear error, never a hang.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use learnact::llm::openai::{ClientConfig, OpenAiClient};
use learnact::llm::{ChatRequest, LlmError, Message, Sampling, StreamEvent};
use tokio::io::AsyncWriteExt;
use tokio::net::{TcpListener, TcpStream};

#[derive(Clone)]
enum Reply {
    /// A plain response with a status, extra headers and a body.
    Status(u16, Vec<(&'static str, &'static str)>, String),
    /// An SSE stream of `data:` payloads; `stall` keeps the connection open and silent after
    /// them, otherwise it closes.
    Stream { events: Vec<String>, stall: bool },
}

/// What the server saw of one request.
#[derive(Debug, Clone)]
struct Seen {
    head: String,
    body: String,
}

struct Server {
    url: String,
    seen: Arc<Mutex<Vec<Seen>>>,
}

async fn read_request(sock: &mut TcpStream) -> Option<Seen> {
    let (head, body) = super::support::read_http_request(sock).await?;
    Some(Seen { head, body })
}

async fn serve(replies: Vec<Reply>) -> Server {
    serve_counting(replies, None).await
}

/// [`serve`] with llama-cpp-python's token counting endpoint, which counts every text as
/// `count` tokens.
async fn serve_counting(replies: Vec<Reply>, count: Option<u64>) -> Server {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let queue = Arc::new(Mutex::new(VecDeque::from(replies)));
    let seen = Arc::new(Mutex::new(Vec::new()));
    let seen2 = seen.clone();
    tokio::spawn(async move {
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            let queue = queue.clone();
            let seen = seen2.clone();
            tokio::spawn(async move {
                let Some(req) = read_request(&mut sock).await else { return };
                // Only chat requests are answered from the queue: anything else (the probe for
                // a tokenizer endpoint) is not found here.
                if !req.head.contains("/chat/completions") {
                    match count {
                        Some(n) if req.head.starts_with("POST /extras/tokenize/count ") && req.body.contains("\"input\"") => {
                            let body = format!("{{\"count\": {n}}}");
                            let head =
                                format!("HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n", body.len());
                            let _ = sock.write_all(format!("{head}{body}").as_bytes()).await;
                        }
                        _ => {
                            let _ = sock.write_all(b"HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n").await;
                        }
                    }
                    return;
                }
                seen.lock().unwrap().push(req);
                let reply = queue.lock().unwrap().pop_front();
                match reply {
                    None => {
                        let _ = sock.write_all(b"HTTP/1.1 500 Internal Server Error\r\nContent-Length: 8\r\nConnection: close\r\n\r\nno reply").await;
                    }
                    Some(Reply::Status(code, headers, body)) => {
                        let mut head =
                            format!("HTTP/1.1 {code} X\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n", body.len());
                        for (k, v) in headers {
                            head.push_str(&format!("{k}: {v}\r\n"));
                        }
                        head.push_str("\r\n");
                        let _ = sock.write_all(head.as_bytes()).await;
                        let _ = sock.write_all(body.as_bytes()).await;
                    }
                    Some(Reply::Stream { events, stall }) => {
                        let _ = sock.write_all(b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nConnection: close\r\n\r\n").await;
                        for e in events {
                            let _ = sock.write_all(format!("data: {e}\n\n").as_bytes()).await;
                            let _ = sock.flush().await;
                        }
                        if stall {
                            tokio::time::sleep(Duration::from_secs(30)).await;
                        }
                    }
                }
                let _ = sock.shutdown().await;
            });
        }
    });
    Server { url, seen }
}

fn delta(index: usize, text: &str) -> String {
    serde_json::json!({"choices": [{"index": index, "delta": {"content": text}, "finish_reason": null}]}).to_string()
}

fn finish(index: usize, reason: &str) -> String {
    serde_json::json!({"choices": [{"index": index, "delta": {}, "finish_reason": reason}]}).to_string()
}

fn good_stream(text: &str) -> Reply {
    let (a, b) = text.split_at(text.len() / 2);
    Reply::Stream {
        events: vec![
            delta(0, a),
            delta(0, b),
            finish(0, "stop"),
            serde_json::json!({"choices": [], "usage": {"prompt_tokens": 11, "completion_tokens": 3}}).to_string(),
            "[DONE]".into(),
        ],
        stall: false,
    }
}

/// A client for answers that arrive: its timeout is far above any scheduling delay of a busy
/// machine, so a slow test thread never looks like a stalled server.
fn client(url: &str) -> OpenAiClient {
    client_waiting(url, Duration::from_secs(20))
}

/// A client for the stall tests: the stalled server sleeps 30 s, so anything well below that
/// tells a stall from an answer.
fn client_waiting(url: &str, first_token_timeout: Duration) -> OpenAiClient {
    let mut c = ClientConfig::new(url, "test-model");
    c.api_key = Some(learnact::llm::secret::ApiKey::new("sk-secret-key"));
    c.first_token_timeout = first_token_timeout;
    c.total_timeout = Duration::from_secs(20);
    c.max_retries = 2;
    c.backoff_base = Duration::from_millis(10);
    c.backoff_max = Duration::from_millis(50);
    OpenAiClient::new(c).unwrap()
}

fn request(n: u32) -> ChatRequest {
    ChatRequest {
        messages: vec![Message::system("You plan."), Message::user("Goal: b1 on b2.")],
        sampling: Sampling { stop: vec!["\n".into()], seed: Some(7), ..Sampling::default() },
        n,
        grammar: None,
    }
}

async fn run(client: &OpenAiClient, req: &ChatRequest, stream: bool) -> (Result<learnact::llm::ChatResponse, LlmError>, Vec<String>) {
    let mut events = Vec::new();
    let mut on = |e: StreamEvent| match e {
        StreamEvent::Delta { index, text } => events.push(format!("{index}:{text}")),
        StreamEvent::Retry { attempt, .. } => events.push(format!("retry{attempt}")),
    };
    let r = client.chat(req, stream, &mut on).await;
    (r, events)
}

#[tokio::test]
async fn streams_tokens_as_they_arrive() {
    let server = serve(vec![good_stream("Action: Pickup('b1')")]).await;
    let c = client(&server.url);
    let (r, events) = run(&c, &request(1), true).await;
    let r = r.unwrap();
    assert_eq!(r.completions[0].text, "Action: Pickup('b1')");
    assert_eq!(r.completions[0].finish_reason.as_deref(), Some("stop"));
    assert_eq!((r.usage.prompt_tokens, r.usage.completion_tokens, r.attempts), (11, 3, 1));
    assert_eq!(events, ["0:Action: Pi", "0:ckup('b1')"]);
    let seen = server.seen.lock().unwrap().clone();
    assert!(seen[0].head.starts_with("POST /v1/chat/completions"), "{}", seen[0].head);
    assert!(seen[0].head.to_ascii_lowercase().contains("authorization: bearer sk-secret-key"));
    let body: serde_json::Value = serde_json::from_str(&seen[0].body).unwrap();
    assert_eq!(body["stream"], true);
    assert_eq!(body["stop"], serde_json::json!(["\n"]));
    assert_eq!(body["seed"], 7);
    assert_eq!(body["messages"][1]["role"], "user");
}

#[tokio::test]
async fn rate_limits_and_server_errors_are_retried() {
    let server = serve(vec![
        Reply::Status(429, vec![("Retry-After", "0")], r#"{"error":{"message":"slow down"}}"#.into()),
        Reply::Status(503, vec![], "busy".into()),
        good_stream("ok!"),
    ])
    .await;
    let (r, events) = run(&client(&server.url), &request(1), true).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.attempts), ("ok!", 3));
    assert_eq!(&events[..2], ["retry1", "retry2"]);
}

#[tokio::test]
async fn a_stalled_stream_times_out_and_is_retried() {
    let server = serve(vec![Reply::Stream { events: vec![delta(0, "Act")], stall: true }, good_stream("done")]).await;
    let (r, events) = run(&client_waiting(&server.url, Duration::from_secs(3)), &request(1), true).await;
    assert_eq!(r.unwrap().completions[0].text, "done");
    assert_eq!(events[..2], ["0:Act", "retry1"], "the caller is told that the partial text is void");
}

#[tokio::test]
async fn a_stream_that_always_stalls_ends_in_one_clear_error() {
    let stall = Reply::Stream { events: vec![], stall: true };
    let server = serve(vec![stall.clone(), stall.clone(), stall]).await;
    let (r, _) = run(&client_waiting(&server.url, Duration::from_secs(2)), &request(1), true).await;
    let e = r.unwrap_err();
    assert!(matches!(e, LlmError::GaveUp { attempts: 3, .. }), "{e}");
    assert!(e.to_string().contains("stalled") || e.to_string().contains("no response"), "{e}");
}

#[tokio::test]
async fn a_truncated_stream_is_retried() {
    let server = serve(vec![Reply::Stream { events: vec![delta(0, "Act")], stall: false }, good_stream("whole")]).await;
    let (r, _) = run(&client(&server.url), &request(1), true).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.attempts), ("whole", 2));
}

#[tokio::test]
async fn malformed_json_is_one_clear_error() {
    let server = serve(vec![Reply::Stream { events: vec!["{not json".into()], stall: false }]).await;
    let (r, _) = run(&client(&server.url), &request(1), true).await;
    assert!(matches!(r.unwrap_err(), LlmError::BadResponse(m) if m.contains("not JSON")));
    assert_eq!(server.seen.lock().unwrap().len(), 1, "garbled answers are not retried");
}

#[tokio::test]
async fn empty_choices_and_content_filter_are_errors() {
    let server = serve(vec![
        Reply::Status(200, vec![], r#"{"choices": []}"#.into()),
        Reply::Status(200, vec![], r#"{"choices": [{"index": 0, "message": {"content": ""}, "finish_reason": "content_filter"}]}"#.into()),
        Reply::Status(
            200,
            vec![],
            r#"{"choices": [{"index": 0, "message": {"content": "hi"}, "finish_reason": "stop"}], "usage": {"prompt_tokens": 2, "completion_tokens": 1}}"#
                .into(),
        ),
    ])
    .await;
    let c = client(&server.url);
    assert!(matches!(run(&c, &request(1), false).await.0.unwrap_err(), LlmError::BadResponse(m) if m.contains("no choices")));
    assert_eq!(run(&c, &request(1), false).await.0.unwrap_err(), LlmError::ContentFilter);
    let ok = run(&c, &request(1), false).await.0.unwrap();
    assert_eq!(ok.completions[0].text, "hi");
}

#[tokio::test]
async fn a_refused_key_is_not_retried_and_the_key_is_never_shown() {
    let server = serve(vec![Reply::Status(401, vec![], r#"{"error":{"message":"bad key sk-secret-key"}}"#.into())]).await;
    let c = client(&server.url);
    let e = run(&c, &request(1), true).await.0.unwrap_err();
    assert_eq!(e, LlmError::Auth(401));
    assert!(!e.to_string().contains("sk-secret"));
    assert!(!format!("{:?}", c.config()).contains("sk-secret"));
    assert_eq!(server.seen.lock().unwrap().len(), 1);
}

#[tokio::test]
async fn a_dead_server_gives_up_with_a_clear_error() {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    drop(listener);
    let e = run(&client(&url), &request(1), true).await.0.unwrap_err();
    assert!(matches!(e, LlmError::GaveUp { attempts: 3, .. }), "{e}");
    assert!(e.to_string().contains("cannot reach"), "{e}");
}

#[tokio::test]
async fn samples_come_from_separate_requests_when_n_is_unsupported() {
    let server = serve(vec![good_stream("first"), good_stream("second")]).await;
    let mut cfg = ClientConfig::new(server.url.clone(), "m");
    cfg.supports_n = false;
    let c = OpenAiClient::new(cfg).unwrap();
    let (r, events) = run(&c, &request(2), true).await;
    let texts: Vec<String> = r.unwrap().completions.into_iter().map(|c| c.text).collect();
    assert_eq!(texts, ["first", "second"]);
    assert!(events.iter().any(|e| e.starts_with("1:")), "deltas of the second sample are numbered 1: {events:?}");
    assert_eq!(server.seen.lock().unwrap().len(), 2);
}

#[tokio::test]
async fn azure_requests_use_deployments_and_the_api_key_header() {
    let server = serve(vec![good_stream("az")]).await;
    let base = server.url.trim_end_matches("/v1").to_string();
    let mut cfg = ClientConfig::new(base, "my-deployment");
    cfg.api_key = Some(learnact::llm::secret::ApiKey::new("azure-key"));
    cfg.azure_api_version = Some("2024-06-01".into());
    let c = OpenAiClient::new(cfg).unwrap();
    assert_eq!(run(&c, &request(1), true).await.0.unwrap().completions[0].text, "az");
    let head = server.seen.lock().unwrap()[0].head.clone();
    assert!(head.starts_with("POST /openai/deployments/my-deployment/chat/completions?api-version=2024-06-01"), "{head}");
    assert!(head.to_ascii_lowercase().contains("api-key: azure-key"), "{head}");
}

/// A stream as llama-cpp-python's server sends it: text and a finish reason, never any usage,
/// whatever `stream_options` asked for.
fn stream_without_usage(text: &str, reason: &str) -> Reply {
    Reply::Stream { events: vec![delta(0, text), finish(0, reason), "[DONE]".into()], stall: false }
}

fn http_model(url: &str, label: &str) -> learnact::llm::provider::Model {
    use learnact::llm::config::{default_price, Limits};
    use learnact::llm::limits::Gate;
    use learnact::llm::provider::{Backend, Model};
    let mut cfg = ClientConfig::new(url, label.rsplit('/').next().unwrap());
    cfg.total_timeout = Duration::from_secs(20);
    let gate = Arc::new(Gate::new(Limits::default()));
    Model::new(label, Backend::Http(OpenAiClient::new(cfg).unwrap()), gate, default_price(label))
}

fn agent_request() -> ChatRequest {
    ChatRequest {
        messages: vec![Message::system("You act."), Message::user("Goal: b1 on b2.\nObservation: b1 is clear.\nAction:")],
        sampling: Sampling { max_tokens: Some(256), stop: vec!["\nObservation".into()], ..Sampling::default() },
        n: 1,
        grammar: None,
    }
}

#[tokio::test]
async fn a_stream_without_usage_is_counted_and_marked_so() {
    use learnact::llm::UsageSource;
    let server = serve(vec![stream_without_usage(" Stack('b1', 'b2')", "stop"), stream_without_usage(" Stack('b1', 'b2')", "stop")]).await;
    let gpt = http_model(&server.url, "openai/gpt-4o");
    let answer = gpt.sample(&agent_request(), "test/step/0", 0, &mut |_| {}).await.unwrap();
    assert_eq!(answer.completion.text, " Stack('b1', 'b2')");
    assert_eq!(answer.usage.source, UsageSource::Counted);
    assert!(answer.usage.prompt_tokens > 10 && answer.usage.completion_tokens > 3, "{:?}", answer.usage);
    assert!(answer.cost_usd > 0.0, "costs come from the counted tokens");
    let body: serde_json::Value = serde_json::from_str(&server.seen.lock().unwrap()[0].body).unwrap();
    assert_eq!(body["stream_options"]["include_usage"], true);
    assert_eq!((body["max_tokens"].as_u64(), body["stop"][0].as_str()), (Some(256), Some("\nObservation")));

    let local = http_model(&server.url, "local-llama");
    let answer = local.sample(&agent_request(), "test/step/0", 0, &mut |_| {}).await.unwrap();
    assert_eq!(answer.usage.source, UsageSource::Estimated, "no tokenizer is known for this name");
    assert!(answer.usage.prompt_tokens > 0 && answer.usage.completion_tokens > 0);
}

#[tokio::test]
async fn a_server_with_a_tokenizer_counts_what_its_stream_left_out() {
    use learnact::llm::UsageSource;
    let server = serve_counting(vec![stream_without_usage(" Stack('b1', 'b2')", "stop")], Some(42)).await;
    let answer = http_model(&server.url, "local-llama").sample(&agent_request(), "test/step/0", 0, &mut |_| {}).await.unwrap();
    assert_eq!(answer.usage.source, UsageSource::CountedByServer);
    assert_eq!(answer.usage.source.label(), "counted by server");
    // Two messages' texts in one count, with the chat format's tokens around each message.
    assert_eq!((answer.usage.prompt_tokens, answer.usage.completion_tokens), (42 + learnact::llm::tokens::chat_overhead(2), 42));
}

#[tokio::test]
async fn reported_usage_is_kept_with_its_cached_tokens_and_a_cut_reply_says_so() {
    use learnact::llm::UsageSource;
    let usage = serde_json::json!({"choices": [], "usage": {"prompt_tokens": 40, "completion_tokens": 256, "prompt_tokens_details": {"cached_tokens": 32}}})
        .to_string();
    let cut = Reply::Stream { events: vec![delta(0, " Stack('b1', 'b2')\nObs"), finish(0, "length"), usage, "[DONE]".into()], stall: false };
    let server = serve(vec![cut]).await;
    let answer = http_model(&server.url, "openai/gpt-4o").sample(&agent_request(), "test/step/0", 0, &mut |_| {}).await.unwrap();
    assert_eq!(answer.usage.source, UsageSource::Reported);
    assert_eq!((answer.usage.prompt_tokens, answer.usage.completion_tokens, answer.usage.cached_prompt_tokens), (40, 256, 32));
    assert_eq!(answer.completion.finish_reason.as_deref(), Some("length"));
}

fn role_only() -> String {
    serde_json::json!({"choices": [{"index": 0, "delta": {"role": "assistant"}, "finish_reason": null}]}).to_string()
}

/// llama-cpp-python's server ends a stream it gives up for another request with a role chunk
/// and [DONE]: that is no answer, not an empty reply; it is asked again, and every time it
/// happens again the request ends in one clear error that names it.
#[tokio::test]
async fn a_stream_cut_off_for_another_request_is_asked_again_not_taken_for_an_empty_reply() {
    let cut = Reply::Stream { events: vec![role_only(), "[DONE]".into()], stall: false };
    let server = serve(vec![cut.clone(), good_stream("late")]).await;
    let (r, events) = run(&client(&server.url), &request(1), true).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.attempts), ("late", 2));
    assert_eq!(events.first().map(String::as_str), Some("retry1"), "{events:?}");

    let server = serve(vec![cut.clone(), cut.clone(), cut]).await;
    let e = run(&client(&server.url), &request(1), true).await.0.unwrap_err();
    assert_eq!(e, LlmError::GaveUp { attempts: 3, last: Box::new(LlmError::BadResponse(learnact::llm::openai::INTERRUPTED.into())) });
    assert!(e.is_server_failure() && !e.is_call_failure(), "a reply cut every time is the server's failure: the run stops, to be resumed");
}

/// A server that serves one request at a time, as llama-cpp-python's does: a request that
/// arrives while another streams takes the model, and the one under way is cut off in the
/// middle of its reply (its first word, then [DONE] with no finish reason). The order is kept by
/// what happens, not by the clock: the request `first` streams its first word and waits until
/// another request arrives, which cuts it off; the first request `busy` is held until the
/// endpoint has turned serial and then gets a 503 with `Retry-After: 1`; every other request
/// finishes once the endpoint is serial, after a pause in which any request arriving alongside
/// would be seen (and would cut it off).
struct OneSlotServer {
    url: String,
    /// Each request as it arrived: its text (`busy`, `first`, `second`) and how many requests
    /// the server held at that moment, itself included (a 503 holds none).
    arrivals: Arc<Mutex<Vec<(String, usize)>>>,
    /// Signalled when the server first holds `busy`, and when `first` is streaming.
    busy_held: Arc<tokio::sync::Notify>,
    first_streaming: Arc<tokio::sync::Notify>,
}

async fn one_slot_server(gate: Arc<learnact::llm::limits::Gate>) -> OneSlotServer {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let arrivals = Arc::new(Mutex::new(Vec::new()));
    let (busy_held, first_streaming) = (Arc::new(tokio::sync::Notify::new()), Arc::new(tokio::sync::Notify::new()));
    let in_flight = Arc::new(AtomicUsize::new(0));
    let generation = Arc::new(AtomicUsize::new(0));
    let (busy_once, first_once) = (Arc::new(AtomicBool::new(false)), Arc::new(AtomicBool::new(false)));
    let (arrivals2, busy_held2, first_streaming2) = (arrivals.clone(), busy_held.clone(), first_streaming.clone());
    tokio::spawn(async move {
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            let (arrivals, in_flight, generation, busy_once, first_once, busy_held, first_streaming, gate) = (
                arrivals2.clone(),
                in_flight.clone(),
                generation.clone(),
                busy_once.clone(),
                first_once.clone(),
                busy_held2.clone(),
                first_streaming2.clone(),
                gate.clone(),
            );
            tokio::spawn(async move {
                let Some(Seen { head, body }) = read_request(&mut sock).await else { return };
                if !head.contains("/chat/completions") {
                    let _ = sock.write_all(b"HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n").await;
                    return;
                }
                let request: serde_json::Value = serde_json::from_str(&body).unwrap();
                let text = request["messages"].as_array().and_then(|m| m.last()).and_then(|m| m["content"].as_str()).unwrap_or("").to_string();
                let serial = || async {
                    while !gate.is_serial() {
                        tokio::time::sleep(Duration::from_millis(5)).await;
                    }
                };
                if text == "busy" && !busy_once.swap(true, Ordering::SeqCst) {
                    arrivals.lock().unwrap().push((text, 0));
                    busy_held.notify_one();
                    serial().await;
                    let _ = sock.write_all(b"HTTP/1.1 503 Busy\r\nRetry-After: 1\r\nContent-Length: 4\r\nConnection: close\r\n\r\nbusy").await;
                    return;
                }
                let now = in_flight.fetch_add(1, Ordering::SeqCst) + 1;
                arrivals.lock().unwrap().push((text.clone(), now));
                // This request takes the model: whichever streams now loses it.
                let mine = generation.fetch_add(1, Ordering::SeqCst) + 1;
                let _ = sock.write_all(b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nConnection: close\r\n\r\n").await;
                let _ = sock.write_all(format!("data: {}\n\n", role_only()).as_bytes()).await;
                // The first word at once, so that a request arriving meanwhile cuts this one in
                // the middle of its reply, not only before its first word.
                let _ = sock.write_all(format!("data: {}\n\n", delta(0, "Action:")).as_bytes()).await;
                let lost = || generation.load(Ordering::SeqCst) != mine;
                if text == "first" && !first_once.swap(true, Ordering::SeqCst) {
                    first_streaming.notify_one();
                    while !lost() {
                        tokio::time::sleep(Duration::from_millis(5)).await;
                    }
                } else {
                    serial().await;
                    // Time for a request sent alongside to arrive; one that does cuts this off.
                    tokio::time::sleep(Duration::from_millis(300)).await;
                }
                let cut = lost();
                if !cut {
                    let _ = sock.write_all(format!("data: {}\n\n", delta(0, " Pickup('b1')")).as_bytes()).await;
                }
                // Counted out before the last chunks: the client ends its request only after them.
                in_flight.fetch_sub(1, Ordering::SeqCst);
                if !cut {
                    let _ = sock.write_all(format!("data: {}\n\n", finish(0, "stop")).as_bytes()).await;
                }
                let _ = sock.write_all(b"data: [DONE]\n\n").await;
                let _ = sock.shutdown().await;
            });
        }
    });
    OneSlotServer { url, arrivals, busy_held, first_streaming }
}

fn one_slot_model(url: &str, gate: Arc<learnact::llm::limits::Gate>) -> learnact::llm::provider::Model {
    use learnact::llm::provider::{Backend, Model};
    let mut cfg = ClientConfig::new(url, "local");
    cfg.total_timeout = Duration::from_secs(120);
    cfg.backoff_base = Duration::from_millis(20);
    cfg.backoff_max = Duration::from_millis(100);
    Model::new("local/one-slot", Backend::Http(OpenAiClient::new(cfg).unwrap()), gate, None)
}

fn asking(text: &str) -> ChatRequest {
    ChatRequest { messages: vec![Message::user(text)], sampling: Sampling::default(), n: 1, grammar: None }
}

/// Two requests side by side on a one-slot server: the second cuts the first off, the model
/// puts the endpoint's requests one at a time and asks again, and both get their answer. A
/// third request whose first try was under way when the switch came (and got a 503) takes its
/// turn too. Each request is asked again exactly as often as it was refused or cut (busy once,
/// first once, second never), and apart from the second's arrival, which cut the first off,
/// no request (a retry included) ever arrived while another was under way.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_one_slot_server_is_asked_one_request_at_a_time_once_it_cuts_a_stream_off() {
    use learnact::llm::config::Limits;
    use learnact::llm::limits::Gate;
    let gate = Arc::new(Gate::new(Limits::default()));
    let server = one_slot_server(gate.clone()).await;
    let model = Arc::new(one_slot_model(&server.url, gate.clone()));
    let ask = |text: &'static str| {
        let model = model.clone();
        tokio::spawn(async move {
            let mut retries = 0;
            let mut on = |e: StreamEvent| retries += u32::from(matches!(e, StreamEvent::Retry { .. }));
            let answer = model.sample(&asking(text), text, 0, &mut on).await;
            (answer.map(|a| a.completion.text), retries)
        })
    };
    // The busy request is held by the server; the first streams; the second cuts it off.
    let busy = ask("busy");
    server.busy_held.notified().await;
    let first = ask("first");
    server.first_streaming.notified().await;
    let second = ask("second");
    let mut retried = Vec::new();
    for (name, task) in [("busy", busy), ("first", first), ("second", second)] {
        let (answer, retries) = task.await.unwrap();
        assert_eq!(answer.as_deref(), Ok("Action: Pickup('b1')"), "{name}");
        retried.push((name, retries));
    }
    assert!(gate.is_serial(), "the cut made the endpoint serial");
    assert_eq!(retried, [("busy", 1), ("first", 1), ("second", 0)], "asked again once for the 503 and once for the cut, and no more");
    let arrivals = server.arrivals.lock().unwrap().clone();
    let names: Vec<&str> = arrivals.iter().map(|(t, _)| t.as_str()).collect();
    assert_eq!(names.len(), 5, "busy twice, first twice, second once: {arrivals:?}");
    assert_eq!(&names[..3], ["busy", "first", "second"], "{arrivals:?}");
    let alongside: Vec<&(String, usize)> = arrivals.iter().skip(3).filter(|(_, n)| *n != 1).collect();
    assert_eq!(arrivals[2], ("second".to_string(), 2), "the second arrived while the first streamed");
    assert!(alongside.is_empty(), "after the cut the server never held two requests at once: {arrivals:?}");
}

/// A stream that ends with `[DONE]` after some text and no finish reason.
fn cut_mid_reply(text: &str) -> Reply {
    Reply::Stream { events: vec![role_only(), delta(0, text), "[DONE]".into()], stall: false }
}

/// Measured on a server that cut a reply: `Action: Unsta` then `[DONE]`. That is part of a
/// reply, not the reply: it is asked again, and the whole reply is the one used.
#[tokio::test]
async fn a_reply_cut_in_the_middle_is_asked_again_not_taken_whole() {
    let server = serve(vec![cut_mid_reply("Action: Unsta"), good_stream("Action: Unstack('b1', 'b2')")]).await;
    let (r, events) = run(&client(&server.url), &request(1), true).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.attempts), ("Action: Unstack('b1', 'b2')", 2));
    assert!(events.iter().any(|e| e == "retry1"), "{events:?}");

    // Cut on every try at an endpoint that is known to send finish reasons: one clear error,
    // the server's failure.
    let server = serve(vec![good_stream("fine"), cut_mid_reply("Act"), cut_mid_reply("Action: Pi"), cut_mid_reply("Action: Pick")]).await;
    let c = client(&server.url);
    assert!(run(&c, &request(1), true).await.0.is_ok());
    assert!(c.finish_reasons().sent());
    let e = run(&c, &request(1), true).await.0.unwrap_err();
    assert_eq!(e, LlmError::GaveUp { attempts: 3, last: Box::new(LlmError::BadResponse(learnact::llm::openai::CUT_MID_REPLY.into())) });
    assert!(e.is_server_failure() && !e.is_call_failure(), "{e}");
}

/// Some servers never send a finish reason, even on whole replies. Such a reply is asked again
/// once; the same reply twice in a row proves the server sends none, and from then on its
/// replies are taken whole at once. A server that cuts at a different place each time and
/// never ends a reply with a finish reason is taken to send none after a cut on every try.
#[tokio::test]
async fn a_server_that_never_sends_a_finish_reason_is_not_asked_again_for_it_forever() {
    let whole = |t: &str| Reply::Stream { events: vec![delta(0, t), "[DONE]".into()], stall: false };
    let server = serve(vec![whole("Action: Pickup('b1')"), whole("Action: Pickup('b1')"), whole("Action: Stack('b1', 'b2')")]).await;
    let c = client(&server.url);
    let (r, _) = run(&c, &request(1), true).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.attempts), ("Action: Pickup('b1')", 2), "the repeated reply proved it");
    assert!(c.finish_reasons().never_sent());
    let (r, _) = run(&c, &request(1), true).await;
    assert_eq!(r.unwrap().attempts, 1, "known now: taken at once");
    assert_eq!(server.seen.lock().unwrap().len(), 3);

    let server = serve(vec![whole("a"), whole("ab"), whole("abc")]).await;
    let c = client(&server.url);
    let (r, _) = run(&c, &request(1), true).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.attempts), ("abc", 3), "the last try of a call cut on every try is taken");
    assert!(c.finish_reasons().never_sent());
}

/// Failed and cut attempts are paid for, though the server reports nothing for them: what
/// they consumed is counted apart, and an attempt the server refused outright costs nothing.
#[tokio::test]
async fn what_cut_attempts_consumed_is_counted_as_spent_on_retries() {
    let busy = Reply::Status(503, vec![("Retry-After", "0")], "{\"error\": {\"message\": \"busy\"}}".into());
    let server = serve(vec![busy, cut_mid_reply(" Stack('b1', 'b2')\nObs"), stream_without_usage(" Stack('b1', 'b2')", "stop")]).await;
    let gpt = http_model(&server.url, "openai/gpt-4o");
    let (answer, spent) = gpt.sample_spending(&agent_request(), "test/step/0", 0, &mut |_| {}).await;
    let answer = answer.unwrap();
    assert_eq!(answer.completion.text, " Stack('b1', 'b2')");
    assert_eq!(spent.attempts, 1, "the refused attempt took nothing; the cut one did: {spent:?}");
    assert_eq!(spent.prompt_tokens, answer.usage.prompt_tokens, "the cut attempt took the same prompt");
    assert!(spent.completion_tokens > 0 && spent.cost_usd > 0.0, "{spent:?}");
    assert!(answer.cost_usd > 0.0);
}

/// A reasoning model (o-series, GPT-5-class) as OpenAI's API documents it. No key and no
/// network are used: the server is ours, and the request and response pairs are transcribed
/// from the API's documentation (the streamed `chat.completion.chunk` objects, with usage that
/// counts hidden reasoning in `completion_tokens_details.reasoning_tokens`, as the reasoning
/// guide shows it). The agent's 256-token cap gets the reasoning allowance on top under
/// `max_completion_tokens`; o4-mini takes no `stop` (the reference: "Not supported with latest
/// reasoning models o3 and o4-mini"), so the reply is cut at the stop here.
#[tokio::test]
async fn a_reasoning_model_gets_room_to_reason_and_its_reply_ends_at_the_stop() {
    let chunk = |delta: serde_json::Value, finish: Option<&str>| {
        serde_json::json!({
            "id": "chatcmpl-123", "object": "chat.completion.chunk", "created": 1694268190, "model": "o4-mini-2025-04-16",
            "system_fingerprint": "fp_44709d6fcb",
            "choices": [{"index": 0, "delta": delta, "logprobs": null, "finish_reason": finish}]
        })
        .to_string()
    };
    let usage = serde_json::json!({
        "id": "chatcmpl-123", "object": "chat.completion.chunk", "created": 1694268190, "model": "o4-mini-2025-04-16", "choices": [],
        "usage": {
            "prompt_tokens": 75, "completion_tokens": 1186, "total_tokens": 1261,
            "prompt_tokens_details": {"cached_tokens": 0, "audio_tokens": 0},
            "completion_tokens_details": {"reasoning_tokens": 1024, "audio_tokens": 0, "accepted_prediction_tokens": 0, "rejected_prediction_tokens": 0}
        }
    })
    .to_string();
    let events = vec![
        chunk(serde_json::json!({"role": "assistant", "content": ""}), None),
        chunk(serde_json::json!({"content": " Stack('b1', 'b2')"}), None),
        chunk(serde_json::json!({"content": "\nObservation: b1 is on b2."}), None),
        chunk(serde_json::json!({}), Some("stop")),
        usage,
        "[DONE]".into(),
    ];
    let server = serve(vec![Reply::Stream { events, stall: false }]).await;
    let o4 = http_model(&server.url, "openai/o4-mini");
    let answer = o4.sample(&agent_request(), "test/step/0", 0, &mut |_| {}).await.unwrap();
    assert_eq!(answer.completion.text, " Stack('b1', 'b2')", "cut where the stop begins");
    assert_eq!((answer.usage.prompt_tokens, answer.usage.completion_tokens), (75, 1186), "reasoning is billed as completion");
    let body: serde_json::Value = serde_json::from_str(&server.seen.lock().unwrap()[0].body).unwrap();
    let room = 256 + u64::from(learnact::llm::openai::DEFAULT_REASONING_ALLOWANCE);
    assert_eq!(body["max_completion_tokens"].as_u64(), Some(room), "{body}");
    for refused in ["max_tokens", "stop", "temperature", "top_p"] {
        assert!(body.get(refused).is_none(), "o4-mini refuses {refused}: {body}");
    }

    // The chat completion object of the API reference, asked without streaming.
    let whole = serde_json::json!({
        "id": "chatcmpl-B9MHDbslfkBeAs8l4bebGdFOJ6PeG", "object": "chat.completion", "created": 1741570283, "model": "o3-mini-2025-01-31",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": "Action: Pickup('b1')", "refusal": null, "annotations": []}, "logprobs": null, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 1117, "completion_tokens": 46, "total_tokens": 1163,
                  "prompt_tokens_details": {"cached_tokens": 0, "audio_tokens": 0},
                  "completion_tokens_details": {"reasoning_tokens": 32, "audio_tokens": 0, "accepted_prediction_tokens": 0, "rejected_prediction_tokens": 0}},
        "service_tier": "default", "system_fingerprint": "fp_fc9f1d7035"
    })
    .to_string();
    let server = serve(vec![Reply::Status(200, vec![], whole)]).await;
    let mut cfg = ClientConfig::new(server.url.as_str(), "o3-mini");
    cfg.reasoning_allowance = 4000;
    let (r, _) = run(&OpenAiClient::new(cfg).unwrap(), &request(1), false).await;
    let r = r.unwrap();
    assert_eq!((r.completions[0].text.as_str(), r.usage.completion_tokens), ("Action: Pickup('b1')", 46));
    let body: serde_json::Value = serde_json::from_str(&server.seen.lock().unwrap()[0].body).unwrap();
    assert_eq!(body["stop"][0].as_str(), Some("\n"), "o3-mini takes the stop: {body}");
    assert!(body.get("max_completion_tokens").is_none() && body.get("seed").is_none(), "no cap asked, none sent; no seed: {body}");
}
